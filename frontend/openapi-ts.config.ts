import { defineConfig } from "@hey-api/openapi-ts";

// The client is generated from the API's own schema (`python -m app openapi`), never written by hand.
export default defineConfig({
  input: "./openapi.json",
  output: { path: "./src/client" },
  plugins: ["@hey-api/client-fetch", "@hey-api/typescript", "@hey-api/sdk"],
});
