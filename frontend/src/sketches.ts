// Sketch jobs through the generated client. One call steps outside the schema's types: POST
// /api/sketches also takes a photo as multipart (field `photo`), which the OpenAPI body (SketchIn,
// JSON) does not describe, so that call swaps the JSON serializer for the browser's FormData.
import { call } from "./api";
import {
  cancelSketch as cancelSketchCall,
  createSketch as createSketchCall,
  getSketch as getSketchCall,
  listSketches as listSketchesCall,
} from "./client/sdk.gen";
import type { SketchCreated, SketchIn, SketchOut } from "./client/types.gen";

export type { SketchOut };

export const createSketch = (body: SketchIn): Promise<SketchCreated> => call(createSketchCall({ body }));

export function createSketchFromPhoto(photo: File, caseId?: number): Promise<SketchCreated> {
  const form = new FormData();
  form.append("photo", photo);
  if (caseId !== undefined) form.append("case_id", String(caseId));
  // No Content-Type: the browser writes the multipart boundary itself.
  return call(
    createSketchCall({ body: form as unknown as SketchIn, bodySerializer: null, headers: { "Content-Type": null } }),
  );
}

export const getSketch = (id: number): Promise<SketchOut> => call(getSketchCall({ path: { job_id: id } }));
export const listSketches = (caseId: number): Promise<SketchOut[]> =>
  call(listSketchesCall({ query: { case_id: caseId } }));
export const cancelSketch = (id: number): Promise<SketchOut> => call(cancelSketchCall({ path: { job_id: id } }));

/** Result files are fetched by the browser itself (img, iframe, download links), with the session cookie. */
export const sketchFile = (id: number, name: string) => `/api/sketches/${id}/${name}`;
export const personComposite = (personId: number) => `/api/persons/${personId}/composite.svg`;
