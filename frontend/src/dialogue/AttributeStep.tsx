// One attribute, asked as NAO asked it: the question, numbered pictures (or bands), and the number the
// witness says, types or clicks; a number outside the range is asked again.
import { type FormEvent, type KeyboardEvent, type ReactElement, useEffect, useRef, useState } from "react";
import { canListen, listenOnce, spokenNumber } from "../speech";
import { type Attribute, type Choice, choiceOf, useVocabulary } from "../vocabulary";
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
  if (choices.length <= 3) return `${lead} Say ${choices.map((c) => `${c.number} for ${c.label}`).join(", or ")}.`;
  const what = attribute.kind === "interval" ? "the number of the range" : "the number of the closest picture";
  return `${lead} Say ${what}, ${text}.`;
}

export function AttributeStep({ attribute, choices, position, total, answer, onAnswer, onNext, onBack, nextLabel }: Props) {
  const { vocabulary } = useVocabulary();
  const question = questionFor(attribute, choices, position, total);
  const range = rangeText(choices);
  const [line, setLine] = useState({ text: question, key: 0 });
  const [typed, setTyped] = useState("");
  const [exact, setExact] = useState(answer?.exact && answer.value !== null ? String(answer.value) : "");
  const [listening, setListening] = useState<null | (() => void)>(null);
  const [hint, setHint] = useState("");
  const reasked = useRef(answer?.reasked ?? 0);
  const numberInput = useRef<HTMLInputElement>(null);
  const confidence: Confidence = answer?.confidence ?? "sure";
  const selected = answer && answer.value !== null ? answer.number : null;
  const interval = attribute.kind === "interval";
  const marks = vocabulary.special_marks;
  const markGrid = marks.length > 0 && marks.every((m) => choices.some((c) => c.value === m.code));

  useEffect(() => {
    numberInput.current?.focus();
    return () => listening?.();
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);

  const say = (text: string) => setLine((l) => ({ text, key: l.key + 1 }));

  const choose = (choice: Choice, how: Confidence = confidence === "unknown" ? "sure" : confidence) => {
    onAnswer({ value: choice.value, number: choice.number, confidence: how, reasked: reasked.current });
    setExact("");
  };

  /** What the witness said or typed: a valid number answers and moves on; any other is asked again. */
  const heard = (raw: string, number: number | null): boolean => {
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
    if (answer && (answer.value !== null || answer.confidence === "unknown")) {
      onNext();
      return;
    }
    say(`Please say ${range.text}, or choose “don't know”.`);
    numberInput.current?.focus();
  };

  const setConfidence = (value: Confidence) => {
    if (value === "unknown") onAnswer({ value: null, number: null, confidence: "unknown", reasked: reasked.current });
    else if (answer && answer.value !== null) onAnswer({ ...answer, confidence: value });
    else onAnswer({ value: null, number: null, confidence: value, reasked: reasked.current });
  };

  const useExact = (event: FormEvent) => {
    event.preventDefault();
    const v = Number(exact);
    const min = attribute.minimum ?? -Infinity;
    const max = attribute.maximum ?? Infinity;
    if (!exact || !Number.isFinite(v) || v < min || v > max) {
      say(`I heard ${exact || "nothing"}; please give a number from ${attribute.minimum} to ${attribute.maximum} ${attribute.unit ?? ""}.`.replace(/\s+\./, "."));
      return;
    }
    const value = attribute.unit === "years" ? Math.round(v) : Math.round(v * 10) / 10;
    const band = choiceOf(vocabulary, attribute, choices, value);
    onAnswer({ value, number: band?.number ?? null, confidence: confidence === "unknown" ? "sure" : confidence, exact: true, reasked: reasked.current });
    onNext();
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
        const numbers = transcripts.map(spokenNumber);
        const valid = numbers.find((n) => n !== null && choices.some((c) => c.number === n));
        heard(transcripts[0] ?? "", valid ?? numbers.find((n) => n !== null) ?? null);
      })
      .catch((error: Error) => setHint(error.message))
      .finally(() => setListening(null));
  };

  // A digit typed anywhere on the step goes to the number field, as if said to the robot.
  const onKeyDown = (event: KeyboardEvent<HTMLDivElement>) => {
    const target = event.target as HTMLElement;
    const typing = target instanceof HTMLInputElement && target.type !== "radio" || target instanceof HTMLTextAreaElement;
    if (!typing && /^\d$/.test(event.key) && !event.ctrlKey && !event.metaKey && !event.altKey) {
      event.preventDefault();
      setTyped(event.key);
      numberInput.current?.focus();
    } else if (event.key === "Enter" && target instanceof HTMLInputElement && target.type === "radio") {
      event.preventDefault();
      target.form?.requestSubmit();
    }
  };

  const card = (choice: Choice, label = choice.label) => (
    <label key={String(choice.value)} className={`choice${selected === choice.number ? " chosen" : ""}`}>
      <input
        type="radio"
        name={`choice-${attribute.key}`}
        value={choice.number}
        checked={selected === choice.number}
        onChange={() => choose(choice)}
        className="sr-only"
      />
      <span className="number" aria-hidden="true">
        {choice.number}
      </span>
      {choice.picture ? <img src={choice.picture} alt="" width={120} height={156} /> : null}
      <span className="label">
        <span className="sr-only">{choice.number}: </span>
        {label}
      </span>
    </label>
  );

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
        <fieldset className={`choices${interval ? " bands" : ""}${markGrid ? " marks" : ""}`}>
          <legend>
            {interval ? "Ranges" : "Pictures"}, numbered {range.min} to {range.max}
          </legend>
          {markGrid ? (
            <MarkGrid choices={choices} card={card} />
          ) : (
            <div className="grid">{choices.map((c) => card(c))}</div>
          )}
        </fieldset>
        <div className="answer-row">
          <label className="number-field">
            Number said by the witness
            <input
              ref={numberInput}
              inputMode="numeric"
              autoComplete="off"
              value={typed}
              onChange={(e) => setTyped(e.target.value)}
              aria-describedby="number-help"
              size={4}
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
            Type {range.text} and press Enter, click a {interval ? "range" : "picture"}, or use the microphone.
          </small>
        </div>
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
      {interval ? (
        <form className="exact" onSubmit={useExact}>
          <label>
            Or the exact {attribute.label.toLowerCase()} ({attribute.unit}), if the witness knows it
            <input type="number" min={attribute.minimum ?? undefined} max={attribute.maximum ?? undefined} step={attribute.unit === "years" ? 1 : 0.5} value={exact} onChange={(e) => setExact(e.target.value)} />
          </label>
          <button type="submit">Use this {attribute.unit === "years" ? "age" : "height"}</button>
        </form>
      ) : null}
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
    : [...new Set(marks.map((m) => m.quadrant))].map((q) => ({ quadrant: q, label: `quadrant ${q}` }));
  return (
    <>
      <div className="grid">{others.map((c) => card(c))}</div>
      <table className="mark-grid">
        <caption className="sr-only">Marks by place on the face and kind</caption>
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
                {q.label} <span className="muted">(quadrant {q.quadrant})</span>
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
