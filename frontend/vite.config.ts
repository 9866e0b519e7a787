import { defineConfig } from "vite";

// No React plugin: Vite's own transformer compiles TSX (fast refresh is not needed for this console).
export default defineConfig({
  oxc: { jsx: { runtime: "automatic", importSource: "react" } },
  build: { outDir: "dist", assetsDir: "assets", sourcemap: false, chunkSizeWarningLimit: 600 },
  // `npm run dev` talks to a local `python -m app serve` (same origin for the cookie and the CSP).
  server: { proxy: { "/api": "http://127.0.0.1:8000" } },
});
