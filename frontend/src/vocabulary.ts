// The attribute vocabulary as GET /api/vocabulary serves it (thesis Tables 3.3.1-3.3.10). The dialogue,
// the forms and the tables are all built from it: no attribute, code or label is written in the console.
// Its types are the generated client's, from the API's own schema.
import { createContext, useContext } from "react";
import type { AttributeOut, ValueOut, VocabularyOut } from "./client/types.gen";

export type Vocabulary = VocabularyOut;
export type Attribute = AttributeOut;
export type Code = ValueOut["code"];

/** A range of years or centimetres as the witness said it (contract: `{"from", "to"}`, inclusive). */
export interface Range {
  from: number;
  to: number;
}

/** An answer as said: a code, an exact age or height, or a range. */
export type Said = Code | Range;

export function isRange(value: unknown): value is Range {
  return typeof value === "object" && value !== null && "from" in value && "to" in value;
}

/** One key per answer, for comparing answers and for select options ("3", "33", "31-35"). */
export function saidKey(value: unknown): string {
  if (value === null || value === undefined) return "";
  return isRange(value) ? `${value.from}-${value.to}` : String(value);
}

/** One numbered answer the witness can give: the number said, the value stored, what it shows. */
export interface Choice {
  number: number;
  value: Said;
  label: string;
  picture?: string;
}

/** attribute key -> code (as a string) -> picture URL, from GET /api/prototypes. */
export type Pictures = Record<string, Record<string, string>>;

export interface VocabularyInfo {
  vocabulary: Vocabulary;
  pictures: Pictures;
}

export const VocabularyContext = createContext<VocabularyInfo | null>(null);

export function useVocabulary(): VocabularyInfo {
  const info = useContext(VocabularyContext);
  if (!info) throw new Error("useVocabulary outside the signed-in console");
  return info;
}

export function checkVocabulary(data: unknown): Vocabulary {
  const v = data as Partial<Vocabulary>;
  if (!v || !Array.isArray(v.attributes) || !Array.isArray(v.dialogue_order)) {
    throw new Error("The service sent a vocabulary this console cannot read (no attributes or dialogue order).");
  }
  return {
    age_bands: [],
    height_bands: [],
    special_marks: [],
    quadrants: [],
    facial_keys: [],
    csv_columns: [],
    departures: [],
    von_luschan: [],
    ...v,
  } as Vocabulary;
}

/**
 * Words a witness understands, where the thesis's names are its own (a nose "Monroe", "Sean Penn"; a mark
 * in "quadrant 2"). The API keeps the thesis's codes and labels; only the console's wording changes.
 */
const WITNESS_WORDS: Record<string, Record<string, string>> = {
  nose: {
    "2": "Small, with a turned-up tip",
    "8": "Long, with a bump near the top",
  },
};

/** How the console names one coded value: the witness's words, else the API's label. */
export function wordsFor(key: string, code: Code, label: string): string {
  const own = WITNESS_WORDS[key]?.[String(code)];
  if (own) return own;
  // "Mole, quadrant 2 (upper right)" -> "Mole, upper right of the face"
  return label.replace(/,?\s*quadrant \d+ \(([^)]+)\)/i, ", $1 of the face");
}

export function attributeOf(vocabulary: Vocabulary, key: string): Attribute {
  const found = vocabulary.attributes.find((a) => a.key === key);
  if (!found) throw new Error(`The vocabulary has no attribute ${key}`);
  return found;
}

/** The attributes in the order the robot asks them (thesis section 3.3.1). */
export function dialogueAttributes(vocabulary: Vocabulary): Attribute[] {
  const known = vocabulary.dialogue_order.filter((k) => vocabulary.attributes.some((a) => a.key === k));
  const rest = vocabulary.attributes.filter((a) => !known.includes(a.key)).map((a) => a.key);
  return [...known, ...rest].map((k) => attributeOf(vocabulary, k));
}

/** A band of Table 3.3.2 as the API serves it: `range` is what to send when it is picked, `said` its words. */
export interface Band {
  code: number;
  low: number;
  high: number;
  label: string;
  range?: Range;
  said?: string;
}

export function bandsOf(vocabulary: Vocabulary, attribute: Attribute): Band[] {
  if (attribute.kind !== "interval") return [];
  const extra = (b: object) => b as { range?: Range; said?: string };
  if (attribute.unit === "years") return vocabulary.age_bands.map((b) => ({ ...b, range: extra(b).range, said: extra(b).said }));
  return vocabulary.height_bands.map((b) => ({ code: b.code, low: b.low_cm, high: b.high_cm, label: b.label, range: extra(b).range, said: extra(b).said }));
}

/**
 * The numbered choices for one attribute. A coded value is said by its own code (face type 3 =
 * Round, as on the thesis's numbered prototypes); a band by its band code; a value with a letter code
 * (gender M/F) by its place in the list, which is also Table 3.3.10's [1-2] coding.
 */
export function choicesFor(vocabulary: Vocabulary, pictures: Pictures, attribute: Attribute): Choice[] {
  const bands = bandsOf(vocabulary, attribute);
  if (bands.length) {
    return bands.map((b) => {
      // A band is stored as the range it is, never as one value inside it.
      const range = bandRange(attribute, b);
      const label = attribute.unit === "cm" ? `${b.label} (${Math.round(range.from)}-${Math.round(range.to)} cm)` : withUnit(b.label, attribute.unit);
      return { number: b.code, value: range, label };
    });
  }
  const numeric = attribute.values.every((v) => typeof v.code === "number");
  return attribute.values.map((v, i) => ({
    number: numeric ? Number(v.code) : i + 1,
    value: v.code,
    label: wordsFor(attribute.key, v.code, v.label),
    picture: pictures[attribute.key]?.[String(v.code)],
  }));
}

/** A band as a range: whole years; centimetres to the millimetre (Table 3.3.2's feet, converted). */
export function bandRange(attribute: Attribute, band: { low: number; high: number; range?: Range }): Range {
  if (band.range) return { from: band.range.from, to: band.range.to };
  const round = (v: number) => (attribute.unit === "years" ? Math.round(v) : Math.round(v * 10) / 10);
  return { from: round(band.low), to: round(band.high) };
}

/**
 * "15-20" -> "15-20 years". The thesis's notes on a band ("(below Table 3.3.2)") are for readers of the
 * thesis, not for a witness: they are left out.
 */
function withUnit(label: string, unit: string | null): string {
  const plain = label.replace(/\s*\((?:below|above)?\s*Table [\d.]+\)\s*/i, "").trim();
  if (!unit) return plain;
  const m = plain.match(/^([\d.\s\-–]+)(.*)$/);
  return m ? `${m[1].trim()} ${unit}${m[2] ? ` ${m[2].trim()}` : ""}` : `${plain} ${unit}`;
}

/** The choice a stored value belongs to (a band for an exact age or height). */
export function choiceOf(vocabulary: Vocabulary, attribute: Attribute, choices: Choice[], value: Said | null | undefined): Choice | undefined {
  if (value === null || value === undefined) return undefined;
  const bands = bandsOf(vocabulary, attribute);
  if (isRange(value)) return choices.find((c) => saidKey(c.value) === saidKey(value));
  if (bands.length) {
    const v = Number(value);
    const band = bands.find((b, i) => v >= b.low && (v < b.high || (i === bands.length - 1 && v <= b.high)))
      ?? bands.find((b) => v >= b.low && v <= b.high);
    return band ? choices.find((c) => c.number === band.code) : undefined;
  }
  return choices.find((c) => String(c.value) === String(value));
}

/** How a stored value reads: "Round (3)", "28 years", "Male". */
export function valueLabel(vocabulary: Vocabulary, key: string, value: unknown): string {
  if (value === null || value === undefined || value === "") return "unknown";
  const attribute = vocabulary.attributes.find((a) => a.key === key);
  if (!attribute) return String(value);
  if (attribute.kind === "interval") {
    if (isRange(value)) return rangeLabel(vocabulary, attribute, value);
    const n = Number(value);
    const shown = Number.isFinite(n) ? String(Math.round(n * 10) / 10) : String(value);
    return `${shown} ${attribute.unit ?? ""}`.trim();
  }
  const found = attribute.values.find((v) => String(v.code) === String(value));
  if (!found) return String(value);
  const words = wordsFor(key, found.code, found.label);
  return typeof found.code === "number" ? `${words} (${found.code})` : words;
}

/** A range as said: "31-35 years"; a height band as the witness said it, in feet, with its centimetres. */
export function rangeLabel(vocabulary: Vocabulary, attribute: Attribute, range: Range): string {
  const unit = attribute.unit ?? "";
  const band = bandsOf(vocabulary, attribute).find((b) => saidKey(bandRange(attribute, b)) === saidKey(range));
  const plain = `${range.from}-${range.to} ${unit}`.trim();
  if (band && attribute.unit === "cm") return `${band.said ?? band.label} (${plain})`;
  return band?.said ?? plain;
}

export function labelOf(vocabulary: Vocabulary, key: string): string {
  return vocabulary.attributes.find((a) => a.key === key)?.label ?? key;
}
