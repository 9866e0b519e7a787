// Endpoints announced by the lead but not yet in the OpenAPI schema. They go through the generated
// client (same config, same errors); each moves to its generated SDK function once the schema has it.
import { call, client } from "./api";

async function request<T>(method: "GET" | "POST", url: string, body?: unknown): Promise<T> {
  return call<T>(
    client.request({ method, url, body, headers: body === undefined ? {} : { "Content-Type": "application/json" } }) as Promise<{
      data?: T;
      error?: unknown;
      response?: Response;
    }>,
  );
}


// --- sketches -----------------------------------------------------------------------------------

export type SketchStatus = "queued" | "running" | "done" | "failed" | "cancelled";

export interface SketchOut {
  id: number;
  kind?: "description" | "photo";
  status: SketchStatus;
  stage?: string;
  progress?: number;
  error?: string | null;
  metrics?: Record<string, unknown>;
  description?: Record<string, unknown>;
  case_id?: number | null;
  statement_id?: number | null;
  attempts?: number;
  files?: string[];
  created_by?: string;
  created_at?: string;
  started_at?: string | null;
  finished_at?: string | null;
}

export const createSketch = (body: { description?: Record<string, unknown>; case_id?: number; statement_id?: number }) =>
  request<SketchOut>("POST", "/api/sketches", body);

export async function createSketchFromPhoto(photo: File, caseId?: number): Promise<SketchOut> {
  const form = new FormData();
  form.append("photo", photo);
  if (caseId !== undefined) form.append("case_id", String(caseId));
  // No Content-Type: the browser writes the multipart boundary itself.
  return call<SketchOut>(
    client.request({ method: "POST", url: "/api/sketches", body: form, bodySerializer: null, headers: { "Content-Type": null } }) as Promise<{
      data?: SketchOut;
      error?: unknown;
      response?: Response;
    }>,
  );
}

export const getSketch = (id: number | string) => request<SketchOut>("GET", `/api/sketches/${id}`);
export const listSketches = (caseId: number) => request<SketchOut[]>("GET", `/api/sketches?case_id=${caseId}`);
export const cancelSketch = (id: number | string) => request<SketchOut>("POST", `/api/sketches/${id}/cancel`);
export const sketchFile = (id: number | string, name: string) => `/api/sketches/${id}/${name}`;
export const personComposite = (personId: number) => `/api/persons/${personId}/composite.svg`;
