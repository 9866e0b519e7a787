// The one place that configures the generated client and turns API errors into messages.
import { client } from "./client/client.gen";

export const CSRF_HEADER = { "X-Requested-With": "console" };

// Same origin, cookie session; the CSRF guard wants the header on every change (harmless on reads).
client.setConfig({ baseUrl: "", credentials: "same-origin", headers: CSRF_HEADER });

export { client };

/** A field-level problem from a 422 (`detail` of the API's error body). */
export interface FieldProblem {
  field: string;
  message: string;
}

/** An error answer of the API: `{"error", "message", "detail"}`, with its HTTP status. */
export class ApiError extends Error {
  readonly status: number;
  readonly code: string;
  readonly detail: unknown;
  /** The whole error body (a rejected CSV import carries `created` and `errors` beside the message). */
  readonly body: Record<string, unknown>;

  constructor(status: number, body: unknown) {
    const parsed = typeof body === "object" && body !== null ? (body as Record<string, unknown>) : {};
    const code = typeof parsed.error === "string" ? parsed.error : status === 0 ? "network" : `http_${status}`;
    super(messageFor(status, parsed, body));
    this.name = "ApiError";
    this.status = status;
    this.code = code;
    this.detail = parsed.detail;
    this.body = parsed;
  }

  /** The fields a 422 names, when it names any. */
  get fields(): FieldProblem[] {
    if (!Array.isArray(this.detail)) return [];
    return this.detail
      .filter((d): d is Record<string, unknown> => typeof d === "object" && d !== null && "message" in d)
      .map((d) => ({ field: String(d.field ?? ""), message: String(d.message) }));
  }
}

function messageFor(status: number, parsed: Record<string, unknown>, raw: unknown): string {
  if (typeof parsed.message === "string" && parsed.message) return parsed.message;
  if (status === 0) return "The service could not be reached. Check the connection and try again.";
  if (status === 401) return "Your session has ended. Please sign in again.";
  if (status === 403) return "Your account is not allowed to do this.";
  if (status === 404) return "Not found: it may have been removed, or the service does not offer it yet.";
  if (status === 413) return "The file is too large for the service.";
  if (status >= 500) return `The service failed (HTTP ${status}). Nothing was changed; try again later.`;
  if (typeof raw === "string" && raw && raw.length < 300) return raw;
  return `The request failed (HTTP ${status}).`;
}

type Result<T> = { data?: T; error?: unknown; response?: Response };

/** Awaits a generated SDK call and returns its data, or throws an ApiError with the status. */
export async function call<T>(request: Promise<Result<T>>): Promise<T> {
  let result: Result<T>;
  try {
    result = await request;
  } catch (error) {
    throw error instanceof ApiError ? error : new ApiError(0, { message: undefined });
  }
  if (result.error !== undefined || !result.response || !result.response.ok) {
    const status = result.response?.status ?? 0;
    if (status === 401) window.dispatchEvent(new Event("session-expired"));
    throw new ApiError(status, result.error);
  }
  return result.data as T;
}

/** A message for anything caught in the UI. */
export function errorText(error: unknown): string {
  if (error instanceof ApiError) return error.message;
  if (error instanceof Error) return error.message;
  return String(error);
}

/** True when the service has no such endpoint (yet): the console then hides that feature. */
export function isMissingEndpoint(error: unknown): boolean {
  if (!(error instanceof ApiError)) return false;
  return error.status === 405 || (error.status === 404 && /^no API route/.test(error.message));
}
