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


// --- search (POST /api/search, POST /api/cases/{id}/search) --------------------------------------

export interface SearchMethod {
  name: string;
  description: string;
}

export interface PhotoRef {
  id: number;
  url: string;
}

export interface MatchPerson {
  id: number;
  external_id: string;
  photos?: PhotoRef[];
  [attribute: string]: unknown;
}

export interface SearchResult {
  rank: number;
  score: number;
  person: MatchPerson;
  explanation: Record<string, unknown>;
}

export interface SearchOut {
  method: string;
  disclaimer?: string;
  search_id?: number | string;
  results: SearchResult[];
  stats?: Record<string, unknown>;
}

export interface SearchIn {
  description?: Record<string, unknown>;
  descriptions?: Record<string, unknown>[];
  method: string;
  limit: number;
  trusted?: string[];
  threshold?: number;
  confidences?: Record<string, string> | Record<string, string>[];
}

export interface SavedSearch {
  id: number | string;
  method: string;
  created_at?: string;
  created_by?: string;
  statement_ids?: number[];
  result_count?: number;
  [key: string]: unknown;
}

export const listSearchMethods = () => request<SearchMethod[]>("GET", "/api/search/methods");
export const runSearch = (body: SearchIn) => request<SearchOut>("POST", "/api/search", body);
export const runCaseSearch = (caseId: number, body: { method: string; limit: number; statement_ids?: number[] }) =>
  request<SearchOut>("POST", `/api/cases/${caseId}/search`, body);
export const listCaseSearches = (caseId: number) => request<SavedSearch[]>("GET", `/api/cases/${caseId}/searches`);

// --- sketches -----------------------------------------------------------------------------------

export type SketchStatus = "queued" | "running" | "done" | "failed" | "cancelled";

export interface SketchOut {
  id: number | string;
  status: SketchStatus;
  progress?: number;
  stage?: string | null;
  error?: string | null;
  metrics?: Record<string, unknown>;
  files?: string[];
  case_id?: number | null;
  statement_id?: number | null;
  created_at?: string;
  created_by?: string;
  source?: string;
}

export const createSketch = (body: { description: Record<string, unknown>; case_id?: number; statement_id?: number }) =>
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
