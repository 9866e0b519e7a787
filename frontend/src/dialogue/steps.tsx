// The dialogue's other steps: who the witness is, free recall, how the person was seen, and the review.
import { type FormEvent, type KeyboardEvent, useEffect, useRef, useState } from "react";
import { call } from "../api";
import { compositeSvg } from "../client/sdk.gen";
import { canListen, listenOnce } from "../speech";
import { DataTable, ErrorMessage } from "../ui";
import { type Choice, choiceOf, dialogueAttributes, useVocabulary, valueLabel } from "../vocabulary";
import { Robot } from "./Robot";
import { CONFIDENCE_LABELS, type DialogueState, toStatement } from "./state";

interface StepProps {
  state: DialogueState;
  update: (patch: Partial<DialogueState>) => void;
  onNext: () => void;
  onBack?: () => void;
  nextLabel: string;
}

function useFocusFirst<T extends HTMLElement>() {
  const ref = useRef<T>(null);
  useEffect(() => ref.current?.focus(), []);
  return ref;
}

function Nav({ onBack, nextLabel, disabled }: { onBack?: () => void; nextLabel: string; disabled?: boolean }) {
  return (
    <div className="step-nav">
      {onBack ? (
        <button type="button" onClick={onBack}>
          Back
        </button>
      ) : (
        <span />
      )}
      <button type="submit" className="primary" disabled={disabled}>
        {nextLabel}
      </button>
    </div>
  );
}

/** Enter on a radio button answers the step, as Enter in a text field does. */
function submitOnEnterInRadio(event: KeyboardEvent<HTMLFormElement>) {
  const target = event.target as HTMLElement;
  if (event.key === "Enter" && target instanceof HTMLInputElement && target.type === "radio") {
    event.preventDefault();
    event.currentTarget.requestSubmit();
  }
}

export function WitnessStep({ state, update, onNext, nextLabel }: StepProps) {
  const input = useFocusFirst<HTMLInputElement>();
  const submit = (event: FormEvent) => {
    event.preventDefault();
    if (state.witness.trim()) onNext();
  };
  return (
    <div className="step">
      <Robot
        sayKey="witness"
        says="Hello. I am going to ask you about the person you saw, one thing at a time. Take your time. If you are not sure, say so; and “I don't know” is a good answer too."
      />
      <form onSubmit={submit}>
        <h2 className="question">Who is giving this statement?</h2>
        <label>
          Witness label (as it will appear in the case file)
          <input ref={input} value={state.witness} onChange={(e) => update({ witness: e.target.value })} required maxLength={100} />
        </label>
        <p className="muted">Several witnesses of the same person each give their own statement; label each one (Witness A, Witness B…).</p>
        <Nav nextLabel={nextLabel} disabled={!state.witness.trim()} />
      </form>
    </div>
  );
}

export function RecallStep({ state, update, onNext, onBack, nextLabel }: StepProps) {
  const area = useFocusFirst<HTMLTextAreaElement>();
  const [hint, setHint] = useState("");
  const dictate = () => {
    setHint("Listening…");
    listenOnce()
      .result.then(({ transcripts }) => {
        setHint("");
        if (transcripts[0]) update({ free_recall: `${state.free_recall}${state.free_recall ? " " : ""}${transcripts[0]}` });
      })
      .catch((error: Error) => setHint(error.message));
  };
  return (
    <div className="step">
      <Robot sayKey="recall" says="Tell me everything you remember about the person." />
      <form
        onSubmit={(e) => {
          e.preventDefault();
          onNext();
        }}
      >
        <h2 className="question">Free recall</h2>
        <label>
          What the witness said, in their own words
          <textarea
            ref={area}
            rows={6}
            maxLength={10000}
            value={state.free_recall}
            onChange={(e) => update({ free_recall: e.target.value })}
            onKeyDown={(e) => {
              if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) {
                e.preventDefault();
                onNext();
              }
            }}
            aria-describedby="recall-help"
          />
        </label>
        <small id="recall-help">Ctrl+Enter goes on to the next question. Nothing here is interpreted: the questions follow.</small>
        <div className="answer-row">
          <button type="button" onClick={dictate} disabled={!canListen()}>
            Dictate
          </button>
          {!canListen() ? <small className="muted">Speech recognition is not available in this browser.</small> : null}
          {hint ? <small role="status">{hint}</small> : null}
        </div>
        <Nav onBack={onBack} nextLabel={nextLabel} />
      </form>
    </div>
  );
}

export function ConditionStep({ state, update, onNext, onBack, nextLabel }: StepProps) {
  const first = useFocusFirst<HTMLInputElement>();
  const [asked, setAsked] = useState(0);
  const submit = (event: FormEvent) => {
    event.preventDefault();
    if (state.viewing_condition) onNext();
    else setAsked((n) => n + 1);
  };
  const question = "How are you describing the person? Can you see them now, in person or on a photo, or are you describing them from memory?";
  return (
    <div className="step">
      <Robot sayKey={`condition-${asked}`} says={asked ? `Please choose one: in view, or from memory. ${question}` : question} />
      <form onSubmit={submit} onKeyDown={submitOnEnterInRadio}>
        <h2 className="question">Viewing condition</h2>
        <fieldset className="condition">
          <legend>How the witness describes the person</legend>
          <label className={state.viewing_condition === "viewed" ? "chosen" : ""}>
            <input ref={first} type="radio" name="viewing_condition" value="viewed" checked={state.viewing_condition === "viewed"} onChange={() => update({ viewing_condition: "viewed" })} />
            <strong>Viewed</strong> – the person is in view, or on a photo, while described
          </label>
          <label className={state.viewing_condition === "forensic" ? "chosen" : ""}>
            <input type="radio" name="viewing_condition" value="forensic" checked={state.viewing_condition === "forensic"} onChange={() => update({ viewing_condition: "forensic" })} />
            <strong>Forensic</strong> – from memory
          </label>
        </fieldset>
        <label>
          Notes on how the person was seen (distance, light, how long…)
          <textarea rows={3} maxLength={2000} value={state.condition_notes} onChange={(e) => update({ condition_notes: e.target.value })} />
        </label>
        <Nav onBack={onBack} nextLabel={nextLabel} />
      </form>
    </div>
  );
}

export function ReviewStep({ state, choicesOf, onChange, onBack, onSubmit, busy, error }: {
  state: DialogueState;
  choicesOf: (key: string) => Choice[];
  onChange: (step: string) => void;
  onBack: () => void;
  onSubmit: () => void;
  busy: boolean;
  error: unknown;
}) {
  const { vocabulary } = useVocabulary();
  const attributes = dialogueAttributes(vocabulary);
  const missing = attributes.filter((a) => !state.answers[a.key]);
  // The heading takes the focus, never Submit: Enter pressed twice on the last question must not store an
  // immutable statement. Submitting needs the read-back box ticked first.
  const heading = useFocusFirst<HTMLHeadingElement>();
  const [readBack, setReadBack] = useState(false);
  const composite = useComposite(JSON.stringify(toStatement(state, vocabulary).description));
  return (
    <div className="step">
      <Robot sayKey="review" says="Thank you. Here is everything you told me. Please check each answer before the statement is submitted." />
      <h2 className="question" tabIndex={-1} ref={heading}>
        Review the statement
      </h2>
      <div className="review-layout">
      <DataTable
        label="Answers to review"
        caption={`Answers of ${state.witness}`}
        className="review"
        columns={["Question", "Answer", "How sure", <span className="sr-only">Change</span>]}
      >
        <tr>
          <th scope="row">Witness</th>
          <td colSpan={2}>{state.witness}</td>
          <td>
            <button type="button" onClick={() => onChange("witness")} aria-label="Change the witness label">
              Change
            </button>
          </td>
        </tr>
        <tr>
          <th scope="row">Free recall</th>
          <td colSpan={2} className="recall">
            {state.free_recall || <span className="muted">nothing said</span>}
          </td>
          <td>
            <button type="button" onClick={() => onChange("recall")} aria-label="Change the free recall">
              Change
            </button>
          </td>
        </tr>
        <tr>
          <th scope="row">Viewing condition</th>
          <td colSpan={2}>
            {state.viewing_condition === "viewed" ? "Viewed" : state.viewing_condition === "forensic" ? "Forensic (from memory)" : <span className="muted">not given</span>}
            {state.condition_notes ? <span className="muted"> – {state.condition_notes}</span> : null}
          </td>
          <td>
            <button type="button" onClick={() => onChange("condition")} aria-label="Change the viewing condition">
              Change
            </button>
          </td>
        </tr>
        {attributes.map((a) => {
          const answer = state.answers[a.key];
          const choices = choicesOf(a.key);
          const choice = answer && answer.value !== null ? choiceOf(vocabulary, a, choices, answer.value) : undefined;
          return (
            <tr key={a.key} data-attribute={a.key}>
              <th scope="row">{a.label}</th>
              <td>
                {!answer ? (
                  <span className="muted">not asked yet</span>
                ) : answer.value === null ? (
                  <span className="muted">don't know</span>
                ) : (
                  <span className="review-answer">
                    {choice?.picture ? <img src={choice.picture} alt="" width={48} height={62} /> : null}
                    <span>
                      {a.kind === "interval"
                        ? `${valueLabel(vocabulary, a.key, answer.value)}${answer.exact ? " (exact)" : answer.number !== null ? ` (range ${answer.number})` : " (a range)"}`
                        : `${choice?.number ?? answer.number}: ${choice?.label ?? String(answer.value)}`}
                    </span>
                  </span>
                )}
              </td>
              <td>{answer ? CONFIDENCE_LABELS[answer.value === null ? "unknown" : answer.confidence] : ""}</td>
              <td>
                <button type="button" onClick={() => onChange(a.key)} aria-label={`Change ${a.label.toLowerCase()}`}>
                  Change
                </button>
              </td>
            </tr>
          );
        })}
      </DataTable>
      {composite ? (
        <figure className="card review-composite">
          <img src={composite} alt="Composite face built from the answers above" width={200} height={260} />
          <figcaption>The composite of these answers (unknown ones drawn neutral)</figcaption>
        </figure>
      ) : null}
      </div>
      {missing.length > 0 ? (
        <p className="notice">
          Not asked yet: {missing.map((a) => a.label).join(", ")}. They will be stored as unknown.
        </p>
      ) : null}
      {!state.viewing_condition ? <p className="notice">The viewing condition is missing: “Change” it before submitting.</p> : null}
      <ErrorMessage error={error} title="The statement was not submitted" />
      <label className="check read-back">
        <input type="checkbox" checked={readBack} onChange={(e) => setReadBack(e.target.checked)} onKeyDown={(e) => e.key === "Enter" && e.preventDefault()} />
        I have read these answers back to the witness, and the witness agrees with them
      </label>
      <div className="step-nav">
        <button type="button" onClick={onBack}>
          Back
        </button>
        <button type="button" className="primary" onClick={onSubmit} disabled={busy || !readBack || !state.viewing_condition || !state.witness.trim()}>
          {busy ? "Submitting…" : "Submit the statement"}
        </button>
      </div>
      <p className="muted">Once submitted, a statement cannot be edited: a correction is stored as a new version.</p>
    </div>
  );
}

/** An object URL of the composite SVG for a description (POST /api/composite.svg); null while unknown. */
function useComposite(descriptionJson: string): string | null {
  const [url, setUrl] = useState<string | null>(null);
  useEffect(() => {
    let live = true;
    let made: string | null = null;
    call(compositeSvg({ body: JSON.parse(descriptionJson), parseAs: "blob" }))
      .then((blob) => {
        if (!live) return;
        made = URL.createObjectURL(blob as Blob);
        setUrl(made);
      })
      .catch(() => live && setUrl(null));
    return () => {
      live = false;
      if (made) URL.revokeObjectURL(made);
    };
  }, [descriptionJson]);
  return url;
}
