// How a typed or spoken age or height is read. An age is typed as years and a height as centimetres; a
// numbered range of Table 3.3.2 only as "range 4" (or by clicking it); a range of the witness's own as
// "31-35". A bare number that could be either a value or a range number is asked back, never guessed:
// the ranges are numbered 0-17 (age) and 0-8 (height), and "17" once silently meant "96-100 years".
import { type Attribute, type Choice, isRange, type Range, type Said } from "../vocabulary";

/** One way of understanding what was said, offered back when more than one (or only a range) fits. */
export interface Reading {
  value: Said;
  number: number | null;
  exact: boolean;
  /** How the reading is offered: "An age of 17 years", "Range 17: 96-100 years". */
  label: string;
}

export type Heard =
  | { kind: "answer"; reading: Reading }
  | { kind: "ask"; readings: Reading[]; says: string }
  | { kind: "again"; says: string };

const NUMBER = String.raw`(\d+(?:[.,]\d+)?)`;
const UNIT = String.raw`(?:\s*(?:years?|yrs?|y|cm|centimet(?:er|re)s?))`;

function num(text: string): number {
  return Number(text.replace(",", "."));
}

export function unitWord(attribute: Attribute): string {
  return attribute.unit === "years" ? "an age in years" : "a height in centimetres";
}

/** What the robot asks for, at the end of the question and in every re-ask. */
export function intervalHelp(attribute: Attribute, choices: Choice[]): string {
  const codes = choices.map((c) => c.number);
  const value = attribute.unit === "years" ? "the age in years" : "the height in centimetres";
  return `${value}, from ${attribute.minimum} to ${attribute.maximum}, or “range” and the number of the range, from ${Math.min(...codes)} to ${Math.max(...codes)}`;
}

export function readInterval(raw: string, attribute: Attribute, choices: Choice[]): Heard {
  const text = raw.trim().toLowerCase().replace(/\s+/g, " ");
  const min = attribute.minimum ?? 0;
  const max = attribute.maximum ?? Infinity;
  const years = attribute.unit === "years";
  const unit = attribute.unit ?? "";
  const help = intervalHelp(attribute, choices);
  const inDomain = (v: number) => Number.isFinite(v) && v >= min && v <= max && (!years || Number.isInteger(v));
  const exact = (v: number): Reading => ({
    value: years ? v : Math.round(v * 10) / 10,
    number: null,
    exact: true,
    label: years ? `An age of ${v} years` : `A height of ${v} cm`,
  });
  const band = (n: number): Reading | null => {
    const choice = choices.find((c) => c.number === n);
    return choice ? { value: choice.value, number: n, exact: false, label: `Range ${n}: ${choice.label}` } : null;
  };

  let m = text.match(/^(?:range|r|#|band|number|no\.?)\s*(\d+)$/);
  if (m) {
    const b = band(Number(m[1]));
    return b ? { kind: "answer", reading: b } : { kind: "again", says: `There is no range ${m[1]}; please say ${help}.` };
  }
  m = text.match(new RegExp(String.raw`^${NUMBER}${UNIT}?\s*(?:-|–|to)\s*${NUMBER}${UNIT}?$`));
  if (m) {
    const from = num(m[1]);
    const to = num(m[2]);
    if (!inDomain(from) || !inDomain(to) || from > to) {
      return { kind: "again", says: `I heard ${from} to ${to}; a range of ${unit} goes from ${min} to ${max}, lower first. Please say ${help}.` };
    }
    const range: Range = { from, to };
    const same = choices.find((c) => isRange(c.value) && c.value.from === from && c.value.to === to);
    return { kind: "answer", reading: { value: range, number: same?.number ?? null, exact: false, label: `${from}-${to} ${unit}` } };
  }
  m = text.match(new RegExp(String.raw`^${NUMBER}(${UNIT})?$`));
  if (m) {
    const v = num(m[1]);
    const withUnit = Boolean(m[2]);
    const asValue = inDomain(v) ? exact(v) : null;
    const asRange = !withUnit && Number.isInteger(v) ? band(v) : null;
    if (asValue && !asRange) return { kind: "answer", reading: asValue };
    if (asValue && asRange) {
      return {
        kind: "ask",
        readings: [asValue, asRange],
        says: `I heard ${v}. Is that ${years ? `an age of ${v} years` : `${v} centimetres`}, or range ${v} (${asRange.label.replace(/^Range \d+: /, "")})?`,
      };
    }
    if (asRange) {
      return {
        kind: "ask",
        readings: [asRange],
        says: `I heard ${v}, which is not ${unitWord(attribute)} from ${min} to ${max}. Did you mean range ${v} (${asRange.label.replace(/^Range \d+: /, "")})? Otherwise please say ${help}.`,
      };
    }
    return { kind: "again", says: `I heard ${v}; please say ${help}.` };
  }
  return { kind: "again", says: `I heard “${raw.trim()}”; please say ${help}.` };
}

/** A spoken answer: "range four", "thirty three", "thirty to thirty five" as the recogniser wrote them. */
export function spokenInterval(transcript: string, spokenNumber: (t: string) => number | null): string {
  const text = transcript.toLowerCase();
  const n = spokenNumber(text);
  if (/\b(range|band|number)\b/.test(text) && n !== null) return `range ${n}`;
  const digits = text.match(/\d+(?:[.,]\d+)?/g);
  if (digits && digits.length === 2 && /\b(to|and|-)\b|–|-/.test(text)) return `${digits[0]}-${digits[1]}`;
  return n === null ? transcript : String(n);
}
