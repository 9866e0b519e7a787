// The dialogue's state: what is kept in the server-side draft after every answer, and what is submitted.
import type { StatementCreate } from "../client/types.gen";
import type { Said, Vocabulary } from "../vocabulary";
import { bandRange, bandsOf, dialogueAttributes, isRange } from "../vocabulary";

export type Confidence = "sure" | "unsure" | "unknown";

export const CONFIDENCE_LABELS: Record<string, string> = { sure: "sure", unsure: "not sure", unknown: "don't know" };

export interface Answer {
  /** The answer as said: a code, exact years / cm, or a range `{from, to}`; null when not known. */
  value: Said | null;
  confidence: Confidence;
  /** The number the witness gave (picture or band number), null for "don't know". */
  number: number | null;
  /** True when an exact age or height was given instead of a range. */
  exact?: boolean;
  /** Numbers heard that were out of range before this answer (NAO re-asked each time). */
  reasked?: number;
}

export const DRAFT_FORMAT = "eyewitness-dialogue/1";

export interface DialogueState {
  format: typeof DRAFT_FORMAT;
  witness: string;
  free_recall: string;
  viewing_condition: "viewed" | "forensic" | "";
  condition_notes: string;
  answers: Record<string, Answer>;
  /** The step on screen: "witness", "recall", "condition", an attribute key, or "review". */
  step: string;
  /** Set when a step was opened from the review page: "Next" goes back there. */
  from_review: boolean;
  started_at: string;
}

export const FIXED_BEFORE = ["witness", "recall", "condition"] as const;

export function stepsOf(vocabulary: Vocabulary): string[] {
  return [...FIXED_BEFORE, ...dialogueAttributes(vocabulary).map((a) => a.key), "review"];
}

export function initialState(witness: string): DialogueState {
  return {
    format: DRAFT_FORMAT,
    witness,
    free_recall: "",
    viewing_condition: "",
    condition_notes: "",
    answers: {},
    step: "witness",
    from_review: false,
    started_at: new Date().toISOString(),
  };
}

/** A draft read back from the server, or null when it is not one of ours (then a new dialogue starts). */
export function restoreState(data: unknown, vocabulary: Vocabulary): DialogueState | null {
  const d = data as Partial<DialogueState> | null;
  if (!d || d.format !== DRAFT_FORMAT || typeof d.answers !== "object" || d.answers === null) return null;
  const steps = stepsOf(vocabulary);
  // Drafts saved before ranges were kept as said held a picked range as its middle value: the range again.
  const answers = { ...d.answers } as Record<string, Answer>;
  for (const attribute of dialogueAttributes(vocabulary)) {
    const a = answers[attribute.key];
    const band = a && !a.exact && typeof a.value === "number" ? bandsOf(vocabulary, attribute).find((b) => b.code === a.number) : undefined;
    if (a && band && !isRange(a.value)) answers[attribute.key] = { ...a, value: bandRange(attribute, band) };
  }
  return {
    ...initialState(typeof d.witness === "string" ? d.witness : ""),
    ...d,
    answers,
    step: typeof d.step === "string" && steps.includes(d.step) ? d.step : "witness",
  } as DialogueState;
}

/** The statement the API stores (StatementCreate): every attribute, unknown ones as null. */
export function toStatement(state: DialogueState, vocabulary: Vocabulary): StatementCreate {
  const description: Record<string, Said | null> = {};
  const confidences: Record<string, Confidence> = {};
  for (const attribute of dialogueAttributes(vocabulary)) {
    const answer = state.answers[attribute.key];
    description[attribute.key] = answer ? answer.value : null;
    if (answer) confidences[attribute.key] = answer.value === null ? "unknown" : answer.confidence;
  }
  return {
    witness: state.witness.trim(),
    description: description as StatementCreate["description"],
    confidences,
    free_recall: state.free_recall,
    viewing_condition: (state.viewing_condition || "forensic") as StatementCreate["viewing_condition"],
    condition_notes: state.condition_notes,
  };
}
