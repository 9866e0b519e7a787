// One attribute, asked as NAO asked it: the question, numbered pictures (or ranges), and the number the
// witness says, types or clicks; a number outside the range is asked again. An age or a height is said
// as years or centimetres, a numbered range as "range 4" (intervals.ts): a bare number that fits both
// is asked back.
import { type FormEvent, type KeyboardEvent, type ReactElement, useEffect, useRef, useState } from "react";
import { canListen, listenOnce, spokenNumber } from "../speech";
import { type Attribute, type Choice, saidKey, useVocabulary, valueLabel } from "../vocabulary";
import { intervalHelp, type Reading, readInterval, spokenInterval } from "./intervals";
import { Robot } from "./Robot";
import type { Answer, Confidence } from "./state";

interface Props {
  attribute: Attribute;
  choices: Choice[];
  position: number;
  total: number;
  answer: Answer | undefined;
  onAnswer: (answer: Answer) => void;
  onNext: () => void;
  onBack: () => void;
  nextLabel: string;
}

function rangeText(choices: Choice[]): { min: number; max: number; text: string } {
  const numbers = choices.map((c) => c.number);
  const min = Math.min(...numbers);
  const max = Math.max(...numbers);
  return { min, max, text: `a number from ${min} to ${max}` };
}

export function questionFor(attribute: Attribute, choices: Choice[], position: number, total: number): string {
  const { text } = rangeText(choices);
  const lead = `Question ${position} of ${total}. ${attribute.question}`;
  if (attribute.kind === "interval") return `${lead} Say ${intervalHelp(attribute, choices)}.`;
  if (choices.length <= 3) return `${lead} Say ${choices.map((c) => `${c.number} for ${c.label}`).join(", or ")}.`;
  return `${lead} Say the number of the closest picture, ${text}.`;
}

/** True when a key press belongs to a field (typing there is not an answer said to the robot). */
function typingIn(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target instanceof HTMLInputElement) return !["radio", "checkbox", "button", "submit"].includes(target.type);
  return target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement || target.isContentEditable;
}

export function AttributeStep({ attribute, choices, position, total, answer, onAnswer, onNext, onBack, nextLabel }: Props) {
  const question = questionFor(attribute, choices, position, total);
  const range = rangeText(choices);
  const interval = attribute.kind === "interval";
  const help = interval ? intervalHelp(attribute, choices) : range.text;
  const [line, setLine] = useState({ text: question, key: 0 });
  const [typed, setTyped] = useState("");
  const [asking, setAsking] = useState<Reading[] | null>(null);
  const [listening, setListening] = useState<null | (() => void)>(null);
  const [hint, setHint] = useState("");
  const reasked = useRef(answer?.reasked ?? 0);
  const numberInput = useRef<HTMLInputElement>(null);
  const { vocabulary } = useVocabulary();
  const confidence: Confidence = answer?.confidence ?? "sure";
  const selected = answer && answer.value !== null ? answer.number : null;
  const marks = vocabulary.special_marks;
  const markGrid = marks.length > 0 && marks.every((m) => choices.some((c) => c.value === m.code));

  useEffect(() => {
    numberInput.current?.focus();
    return () => listening?.();
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);

  // A digit typed anywhere on the page (after a click on blank space too) goes to the number field, as if
  // said to the robot: focus on <main> or <body> must not swallow it silently.
  useEffect(() => {
    const onKey = (event: globalThis.KeyboardEvent) => {
      if (event.defaultPrevented || event.ctrlKey || event.metaKey || event.altKey || typingIn(event.target)) return;
      if (!/^\d$/.test(event.key)) return;
      event.preventDefault();
      setTyped((t) => (document.activeElement === numberInput.current ? t + event.key : event.key));
      numberInput.current?.focus();
    };
    document.addEventListener("keydown", onKey);
    return () => document.removeEventListener("keydown", onKey);
  }, []);

  const say = (text: string) => setLine((l) => ({ text, key: l.key + 1 }));

  const record = (reading: Reading, how: Confidence = confidence === "unknown" ? "sure" : confidence) => {
    onAnswer({ value: reading.value, number: reading.number, confidence: how, exact: reading.exact, reasked: reasked.current });
    setAsking(null);
  };

  const choose = (choice: Choice, how: Confidence = confidence === "unknown" ? "sure" : confidence) => {
    onAnswer({ value: choice.value, number: choice.number, confidence: how, exact: false, reasked: reasked.current });
    setAsking(null);
  };

  /** What the witness said or typed: a clear answer answers and moves on; any other is asked again. */
  const heard = (raw: string, number: number | null): boolean => {
    if (interval) {
      const out = readInterval(raw, attribute, choices);
      if (out.kind === "answer") {
        record(out.reading);
        onNext();
        return true;
      }
      reasked.current += 1;
      setAsking(out.kind === "ask" ? out.readings : null);
      say(out.says);
      return false;
    }
    const choice = number === null ? undefined : choices.find((c) => c.number === number);
    if (choice) {
      choose(choice);
      onNext();
      return true;
    }
    reasked.current += 1;
    say(number === null ? `I heard “${raw}”; please say ${range.text}.` : `I heard ${number}; please say ${range.text}.`);
    return false;
  };

  const submit = (event: FormEvent) => {
    event.preventDefault();
    const text = typed.trim();
    if (text) {
      setTyped("");
      const number = /^-?\d+$/.test(text) ? Number(text) : null;
      heard(text, number);
      numberInput.current?.focus();
      return;
    }
    if (!asking && answer && (answer.value !== null || answer.confidence === "unknown")) {
      onNext();
      return;
    }
    say(asking ? `Please choose which the witness meant, or say ${help}.` : `Please say ${help}, or choose “don't know”.`);
    numberInput.current?.focus();
  };

  const setConfidence = (value: Confidence) => {
    if (value === "unknown") onAnswer({ value: null, number: null, confidence: "unknown", reasked: reasked.current });
    else if (answer && answer.value !== null) onAnswer({ ...answer, confidence: value });
    else onAnswer({ value: null, number: null, confidence: value, reasked: reasked.current });
  };

  const listen = () => {
    if (listening) {
      listening();
      return;
    }
    setHint("Listening…");
    const { result, stop } = listenOnce();
    setListening(() => stop);
    result
      .then(({ transcripts }) => {
        setHint("");
        const said = transcripts.join(" ").toLowerCase();
        if (/don'?t know|do not know|no idea/.test(said)) {
          setConfidence("unknown");
          onNext();
          return;
        }
        if (interval) {
          const readings = transcripts.map((t) => spokenInterval(t, spokenNumber));
          const clear = readings.find((r) => readInterval(r, attribute, choices).kind === "answer");
          heard(clear ?? readings[0] ?? "", null);
          return;
        }
        const numbers = transcripts.map(spokenNumber);
        const valid = numbers.find((n) => n !== null && choices.some((c) => c.number === n));
        heard(transcripts[0] ?? "", valid ?? numbers.find((n) => n !== null) ?? null);
      })
      .catch((error: Error) => setHint(error.message))
      .finally(() => setListening(null));
  };

  // Enter on a picture's radio answers the step, as Enter in the number field does.
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    const target = event.target as HTMLElement;
    if (event.key === "Enter" && target instanceof HTMLInputElement && target.type === "radio") {
      event.preventDefault();
      target.form?.requestSubmit();
    }
  };

  const card = (choice: Choice, label = choice.label) => (
    <label key={saidKey(choice.value)} className={`choice${selected === choice.number ? " chosen" : ""}`}>
      <input
        type="radio"
        name={`choice-${attribute.key}`}
        value={choice.number}
        checked={selected === choice.number}
        onChange={() => choose(choice)}
        className="sr-only"
      />
      <span className="number" aria-hidden="true">
        {interval ? <small>range </small> : null}
        {choice.number}
      </span>
      {choice.picture ? <img src={choice.picture} alt="" width={150} className={`picture-${attribute.key}`} /> : null}
      <span className="label">
        <span className="sr-only">{interval ? `Range ${choice.number}` : choice.number}: </span>
        {label}
      </span>
    </label>
  );

  const fieldLabel = interval ? `${attribute.label} said by the witness` : "Number said by the witness";
  const recorded = interval && answer && answer.value !== null ? valueLabel(vocabulary, attribute.key, answer.value) : null;

  return (
    <div className="step" onKeyDown={onKeyDown}>
      <Robot says={line.text} sayKey={`${attribute.key}-${line.key}`} />
      <form onSubmit={submit} aria-labelledby={`q-${attribute.key}`}>
        <h2 id={`q-${attribute.key}`} className="question">
          <span className="muted">
            {position} / {total} ·{" "}
          </span>
          {attribute.label}
        </h2>
        <div className="answer-row">
          <label className={`number-field${interval ? " interval" : ""}`}>
            {fieldLabel}
            <input
              ref={numberInput}
              inputMode={interval ? "text" : "numeric"}
              autoComplete="off"
              value={typed}
              onChange={(e) => setTyped(e.target.value)}
              aria-describedby="number-help"
              size={interval ? 10 : 4}
            />
          </label>
          <button type="button" onClick={listen} disabled={!canListen()} aria-pressed={listening !== null}>
            {listening ? "Stop listening" : "Listen for the number"}
          </button>
          {!canListen() ? <small className="muted">Speech recognition is not available in this browser.</small> : null}
          {hint ? (
            <small role="status" className="hint">
              {hint}
            </small>
          ) : null}
          <small id="number-help" className="help">
            {interval
              ? `Type ${attribute.unit === "years" ? "the age in years (33)" : "the height in centimetres (178)"}, a range of the witness's own (${attribute.unit === "years" ? "31-35" : "174-183"}), or “range” and a number below (range 4); or click a range. Press Enter.`
              : `Type ${range.text} and press Enter, click a picture, or use the microphone.`}
          </small>
          {recorded ? (
            <p className="recorded" role="status">
              Recorded: <strong>{recorded}</strong>
              {answer?.exact ? " (exact)" : " (a range)"}
            </p>
          ) : null}
        </div>
        {asking ? (
          <div className="ask-back" role="group" aria-labelledby="ask-back-title">
            <p id="ask-back-title">
              <strong>Which did the witness mean?</strong> Nothing is recorded until you choose.
            </p>
            <div className="buttons">
              {asking.map((r) => (
                <button
                  key={r.label}
                  type="button"
                  onClick={() => {
                    record(r);
                    onNext();
                  }}
                >
                  {r.label}
                </button>
              ))}
            </div>
          </div>
        ) : null}
        <fieldset className={`choices${interval ? " bands" : ""}${markGrid ? " marks" : ""}`}>
          <legend>
            {interval ? `Numbered ranges, ${range.min} to ${range.max} (say “range” and the number)` : `Pictures, numbered ${range.min} to ${range.max}`}
          </legend>
          {markGrid ? (
            <MarkGrid choices={choices} card={card} />
          ) : (
            <div className="grid">{choices.map((c) => card(c))}</div>
          )}
        </fieldset>
        <fieldset className="confidence">
          <legend>How sure is the witness?</legend>
          {(["sure", "unsure", "unknown"] as const).map((value) => (
            <label key={value} className={answer && confidence === value ? "chosen" : ""}>
              <input type="radio" name={`confidence-${attribute.key}`} value={value} checked={!!answer && confidence === value} onChange={() => setConfidence(value)} />
              {value === "sure" ? "Sure" : value === "unsure" ? "Not sure" : "Don't know"}
            </label>
          ))}
        </fieldset>
        <div className="step-nav">
          <button type="button" onClick={onBack}>
            Back
          </button>
          <button type="submit" className="primary">
            {nextLabel}
          </button>
        </div>
      </form>
    </div>
  );
}

/** Special marks (Table 3.3.9): "none", then a grid of face quadrant x kind of mark. */
function MarkGrid({ choices, card }: { choices: Choice[]; card: (c: Choice, label?: string) => ReactElement }) {
  const { vocabulary } = useVocabulary();
  const marks = vocabulary.special_marks;
  const others = choices.filter((c) => !marks.some((m) => m.code === c.value));
  const kinds = [...new Map(marks.map((m) => [m.kind, m.kind_label])).entries()];
  const quadrants = vocabulary.quadrants.length
    ? vocabulary.quadrants
    : [...new Set(marks.map((m) => m.quadrant))].map((q) => ({ quadrant: q, label: `part ${q} of the face` }));
  return (
    <>
      <div className="grid">{others.map((c) => card(c))}</div>
      <table className="mark-grid">
        <caption>Where on the face, as you look at the picture, and what kind of mark</caption>
        <thead>
          <tr>
            <td />
            {kinds.map(([kind, label]) => (
              <th scope="col" key={kind}>
                {label}
              </th>
            ))}
          </tr>
        </thead>
        <tbody>
          {quadrants.map((q) => (
            <tr key={q.quadrant}>
              <th scope="row">
                {q.label}
              </th>
              {kinds.map(([kind, kindLabel]) => {
                const mark = marks.find((m) => m.quadrant === q.quadrant && m.kind === kind);
                const choice = mark && choices.find((c) => c.value === mark.code);
                return <td key={kind}>{choice ? card(choice, `${kindLabel}, ${q.label}`) : null}</td>;
              })}
            </tr>
          ))}
        </tbody>
      </table>
    </>
  );
}
