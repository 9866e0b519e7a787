// Taking a statement as a dialogue (thesis section 3.3.1): free recall, the viewing condition, then one
// attribute at a time with numbered pictures; a review; then the immutable statement. Every answer is
// saved to the server-side draft at once, so a reload resumes where the witness was.
import { useCallback, useEffect, useMemo, useRef, useState } from "react";
import { call } from "../api";
import type { StatementOut } from "../client/types.gen";
import { createStatement, deleteDraft, getCase, getDraft, listStatements, saveDraft } from "../client/sdk.gen";
import { Link } from "../router";
import { stopSpeaking } from "../speech";
import { ErrorMessage, formatDate, Loading, PageTitle, Status, useAsync } from "../ui";
import { attributeOf, type Choice, choicesFor, dialogueAttributes, useVocabulary } from "../vocabulary";
import { AttributeStep } from "./AttributeStep";
import { type Answer, type DialogueState, initialState, restoreState, stepsOf, toStatement } from "./state";
import { ConditionStep, RecallStep, ReviewStep, WitnessStep } from "./steps";

type SaveState = { state: "idle" } | { state: "saving" } | { state: "saved"; at: string } | { state: "failed"; error: unknown };

function nextWitnessLabel(statements: StatementOut[]): string {
  const taken = new Set(statements.map((s) => s.witness));
  for (let i = 0; i < 26; i++) {
    const label = `Witness ${String.fromCharCode(65 + i)}`;
    if (!taken.has(label)) return label;
  }
  return `Witness ${taken.size + 1}`;
}

export function DialoguePage({ caseId }: { caseId: number }) {
  const { vocabulary, pictures } = useVocabulary();
  const theCase = useAsync(() => call(getCase({ path: { case_id: caseId } })), [caseId]);
  const [state, setState] = useState<DialogueState | null>(null);
  const [resumedAt, setResumedAt] = useState<string | null>(null);
  const [loadError, setLoadError] = useState<unknown>(null);
  const [save, setSave] = useState<SaveState>({ state: "idle" });
  const [submitting, setSubmitting] = useState(false);
  const [submitError, setSubmitError] = useState<unknown>(null);
  const [submitted, setSubmitted] = useState<StatementOut | null>(null);

  const steps = useMemo(() => stepsOf(vocabulary), [vocabulary]);
  const attributes = useMemo(() => dialogueAttributes(vocabulary), [vocabulary]);
  const choices = useMemo(() => {
    const out: Record<string, Choice[]> = {};
    for (const a of attributes) out[a.key] = choicesFor(vocabulary, pictures, a);
    return out;
  }, [attributes, vocabulary, pictures]);

  // --- autosave: answers and step changes at once, typing after a pause; one request at a time ---
  const pending = useRef<DialogueState | null>(null);
  const inflight = useRef<Promise<void> | null>(null);
  const timer = useRef<number | undefined>(undefined);
  const closed = useRef(false);

  const flush = useCallback((): Promise<void> => {
    window.clearTimeout(timer.current);
    if (inflight.current) return inflight.current.then(() => (pending.current ? flush() : undefined));
    if (!pending.current || closed.current) return Promise.resolve();
    const run = (async () => {
      while (pending.current && !closed.current) {
        const data = pending.current;
        pending.current = null;
        setSave({ state: "saving" });
        try {
          const saved = await call(saveDraft({ path: { case_id: caseId }, body: { data: data as unknown as Record<string, unknown> } }));
          setSave({ state: "saved", at: saved.updated_at });
        } catch (error) {
          setSave({ state: "failed", error });
          pending.current ??= data;
          break;
        }
      }
    })();
    inflight.current = run.finally(() => {
      inflight.current = null;
    });
    return inflight.current;
  }, [caseId]);

  // Handlers may chain (answer, then next): each change starts from the latest state, not a render's copy.
  const latest = useRef<DialogueState | null>(null);
  const change = useCallback(
    (edit: (s: DialogueState) => DialogueState, immediate: boolean) => {
      if (!latest.current) return;
      const next = edit(latest.current);
      latest.current = next;
      setState(next);
      pending.current = next;
      window.clearTimeout(timer.current);
      if (immediate) void flush();
      else timer.current = window.setTimeout(() => void flush(), 700);
    },
    [flush],
  );
  const reset = useCallback((next: DialogueState) => {
    latest.current = next;
    setState(next);
  }, []);

  useEffect(() => () => window.clearTimeout(timer.current), []);

  // Load the draft (resume) or start a new dialogue with the next free witness label.
  useEffect(() => {
    let live = true;
    (async () => {
      const [draft, statements] = await Promise.all([
        call(getDraft({ path: { case_id: caseId } })),
        call(listStatements({ path: { case_id: caseId }, query: { current_only: true } })),
      ]);
      const restored = draft ? restoreState(draft.data, vocabulary) : null;
      if (!live) return;
      if (restored) {
        reset(restored);
        setResumedAt(draft!.updated_at);
        setSave({ state: "saved", at: draft!.updated_at });
      } else reset(initialState(nextWitnessLabel(statements)));
    })().catch((error) => live && setLoadError(error));
    return () => {
      live = false;
      stopSpeaking();
    };
  }, [caseId, vocabulary, reset]);


  if (loadError) return <ErrorMessage error={loadError} title="The dialogue could not start" />;
  if (!state || !theCase.data) return <Loading what="the dialogue" />;

  const c = theCase.data;
  const index = steps.indexOf(state.step);
  const update = (patch: Partial<DialogueState>) => change((s) => ({ ...s, ...patch }), false);
  // The "Resumed" notice is shown on the step the dialogue resumed at, once: moving on dismisses it.
  const go = (step: string, fromReview = false) => {
    setResumedAt(null);
    change((s) => ({ ...s, step, from_review: fromReview }), true);
  };
  const move = (by: number) => {
    setResumedAt(null);
    change((s) => {
      if (s.from_review && by > 0) return { ...s, step: "review", from_review: false };
      const at = steps.indexOf(s.step);
      return { ...s, step: steps[Math.min(Math.max(at + by, 0), steps.length - 1)], from_review: false };
    }, true);
  };
  const next = () => move(1);
  const back = () => move(-1);
  const nextLabel = state.from_review ? "Back to the review" : index === steps.length - 2 ? "Review the answers" : "Next";
  const answer = (key: string, value: Answer) => change((s) => ({ ...s, answers: { ...s.answers, [key]: value } }), true);

  const startOver = async () => {
    window.clearTimeout(timer.current);
    pending.current = null;
    await inflight.current;
    try {
      await call(deleteDraft({ path: { case_id: caseId } }));
    } catch (error) {
      setSave({ state: "failed", error });
      return;
    }
    setResumedAt(null);
    setSave({ state: "idle" });
    reset(initialState(state.witness));
  };

  const submit = async () => {
    setSubmitting(true);
    setSubmitError(null);
    try {
      await flush();
      closed.current = true;
      const statement = await call(createStatement({ path: { case_id: caseId }, body: toStatement(latest.current ?? state, vocabulary) }));
      stopSpeaking();
      setSubmitted(statement);
    } catch (error) {
      closed.current = false;
      setSubmitError(error);
    } finally {
      setSubmitting(false);
    }
  };

  const another = async () => {
    try {
      const statements = await call(listStatements({ path: { case_id: caseId }, query: { current_only: true } }));
      closed.current = false;
      setResumedAt(null);
      setSave({ state: "idle" });
      reset(initialState(nextWitnessLabel(statements)));
      setSubmitted(null);
    } catch (error) {
      setSubmitError(error);
    }
  };

  if (submitted) return <Submitted caseId={caseId} reference={c.reference} statement={submitted} onAnother={another} error={submitError} />;

  const position = attributes.findIndex((a) => a.key === state.step);
  let body;
  if (state.step === "witness") body = <WitnessStep state={state} update={update} onNext={next} nextLabel={nextLabel} />;
  else if (state.step === "recall") body = <RecallStep state={state} update={update} onNext={next} onBack={back} nextLabel={nextLabel} />;
  else if (state.step === "condition") body = <ConditionStep state={state} update={update} onNext={next} onBack={back} nextLabel={nextLabel} />;
  else if (state.step === "review")
    body = (
      <ReviewStep state={state} choicesOf={(k) => choices[k] ?? []} onChange={(step) => go(step, true)} onBack={back} onSubmit={submit} busy={submitting} error={submitError} />
    );
  else {
    const attribute = attributeOf(vocabulary, state.step);
    body = (
      <AttributeStep
        key={attribute.key}
        attribute={attribute}
        choices={choices[attribute.key]}
        position={position + 1}
        total={attributes.length}
        answer={state.answers[attribute.key]}
        onAnswer={(a) => answer(attribute.key, a)}
        onNext={next}
        onBack={back}
        nextLabel={nextLabel}
      />
    );
  }

  return (
    <section className="dialogue">
      <p className="crumbs">
        <Link href="/">Cases</Link> › <Link href={`/cases/${caseId}`}>{c.reference}</Link> › statement
      </p>
      <PageTitle>{`Statement of ${state.witness || "a witness"}`}</PageTitle>
      <div className="dialogue-status">
        <label className="progress">
          Step {index + 1} of {steps.length}
          <progress max={steps.length} value={index + 1} />
        </label>
        <SaveIndicator save={save} onRetry={() => void flush()} />
      </div>
      {resumedAt ? (
        <p className="notice">
          Resumed the statement in progress (saved {formatDate(resumedAt)}).{" "}
          <button type="button" className="link" onClick={() => void startOver()}>
            Discard it and start over
          </button>
        </p>
      ) : null}
      {body}
    </section>
  );
}

function SaveIndicator({ save, onRetry }: { save: SaveState; onRetry: () => void }) {
  if (save.state === "failed")
    return (
      <span className="save failed" role="alert">
        Not saved: <ErrorMessage error={save.error} title="Draft" />{" "}
        <button type="button" onClick={onRetry}>
          Try again
        </button>
      </span>
    );
  return (
    <Status>
      {save.state === "saving" ? "Saving…" : save.state === "saved" ? `Saved ${new Date(save.at).toLocaleTimeString()}` : "Not saved yet"}
    </Status>
  );
}

function Submitted({ caseId, reference, statement, onAnother, error }: {
  caseId: number;
  reference: string;
  statement: StatementOut;
  onAnother: () => void;
  error: unknown;
}) {
  return (
    <section className="dialogue">
      <PageTitle>Statement submitted</PageTitle>
      <div className="robot-done card" role="status">
        <p>
          Thank you. The statement of <strong>{statement.witness}</strong> is stored in case {reference} (statement {statement.id}, version{" "}
          {statement.version}).
        </p>
      </div>
      <div className="buttons">
        <Link className="button primary" href={`/cases/${caseId}/search?statement=${statement.id}`}>
          Search possible matches
        </Link>
        <button type="button" onClick={onAnother}>
          Take another witness's statement
        </button>
        <Link className="button" href={`/cases/${caseId}`}>
          Back to the case
        </Link>
      </div>
      <ErrorMessage error={error} />
    </section>
  );
}
