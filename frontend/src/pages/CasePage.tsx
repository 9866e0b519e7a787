import { type FormEvent, useState } from "react";
import { call, isMissingEndpoint } from "../api";
import type { StatementOut } from "../client/types.gen";
import { getCase, getDraft, listCaseSearches, listSearchMethods, listStatements, updateCase } from "../client/sdk.gen";
import { methodWords } from "./SearchPage";
import { createSketch, createSketchFromPhoto, listSketches } from "../sketches";
import { Link, navigate } from "../router";
import { DataTable, ErrorMessage, formatDate, Loading, PageTitle, useAsync } from "../ui";
import { dialogueAttributes, useVocabulary, valueLabel } from "../vocabulary";
import { CONFIDENCE_LABELS } from "../dialogue/state";

export function CasePage({ caseId }: { caseId: number }) {
  const theCase = useAsync(() => call(getCase({ path: { case_id: caseId } })), [caseId]);
  const statements = useAsync(() => call(listStatements({ path: { case_id: caseId } })), [caseId]);
  const draft = useAsync(() => call(getDraft({ path: { case_id: caseId } })), [caseId]);
  const [error, setError] = useState<unknown>(null);

  if (theCase.error) return <ErrorMessage error={theCase.error} title="The case could not be opened" />;
  if (!theCase.data) return <Loading what="the case" />;
  const c = theCase.data;
  const current = (statements.data ?? []).filter((s) => s.is_current !== false);

  const toggleStatus = async () => {
    setError(null);
    try {
      theCase.setData(await call(updateCase({ path: { case_id: caseId }, body: { status: c.status === "open" ? "closed" : "open" } })));
    } catch (err) {
      setError(err);
    }
  };

  return (
    <section>
      <p className="crumbs">
        <Link href="/">Cases</Link> › {c.reference}
      </p>
      <PageTitle
        actions={
          <>
            <Link className="button primary" href={`/cases/${caseId}/statement`}>
              {draft.data ? "Resume the statement in progress" : "Take a statement"}
            </Link>
            {current.length > 0 && (
              <Link className="button" href={`/cases/${caseId}/search`}>
                Search possible matches
              </Link>
            )}
            <Link className="button" href={`/cases/${caseId}/faces`}>
              Search by photo
            </Link>
            <Link className="button" href={`/liveness?case=${caseId}`}>
              Liveness check
            </Link>
            <button type="button" onClick={toggleStatus}>
              {c.status === "open" ? "Close case" : "Reopen case"}
            </button>
          </>
        }
      >
        {`${c.reference}: ${c.title}`}
      </PageTitle>
      <p className="muted">
        <span className={`badge ${c.status}`}>{c.status}</span> Opened by {c.created_by} on {formatDate(c.created_at)}.
      </p>
      {c.notes ? <p className="notes">{c.notes}</p> : null}
      <ErrorMessage error={error} />
      {draft.data ? (
        <p className="notice" role="status">
          A statement is in progress (saved {formatDate(draft.data.updated_at)}).{" "}
          <Link href={`/cases/${caseId}/statement`}>Resume it</Link>.
        </p>
      ) : null}

      <h2>Statements</h2>
      <ErrorMessage error={statements.error} />
      {statements.loading && !statements.data ? <Loading what="statements" /> : null}
      {statements.data && statements.data.length === 0 ? (
        <p>No statement yet. “Take a statement” starts the robot's dialogue with a witness.</p>
      ) : null}
      <ul className="statements">
        {current.map((s) => (
          <StatementCard key={s.id} statement={s} caseId={caseId} all={statements.data ?? []} />
        ))}
      </ul>

      <CaseSearches caseId={caseId} />
      <CaseSketches caseId={caseId} />
    </section>
  );
}

function StatementCard({ statement, caseId, all }: { statement: StatementOut; caseId: number; all: StatementOut[] }) {
  const { vocabulary } = useVocabulary();
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const earlier = all.filter((s) => s.witness === statement.witness && s.id !== statement.id && s.is_current === false);
  const sketch = async () => {
    setBusy(true);
    setError(null);
    try {
      const job = await createSketch({ case_id: caseId, statement_id: statement.id });
      navigate(`/sketches/${job.id}`);
    } catch (err) {
      setError(err);
      setBusy(false);
    }
  };
  return (
    <li className="card statement">
      <h3>
        {statement.witness} <span className="muted">version {statement.version}</span>
      </h3>
      <p className="muted">
        {statement.viewing_condition === "viewed" ? "Viewed (suspect in view or photo)" : "Forensic (from memory)"} · entered by{" "}
        {statement.entered_by} on {formatDate(statement.entered_at)}
        {statement.correction_reason ? ` · corrected: ${statement.correction_reason}` : ""}
      </p>
      {statement.free_recall ? <blockquote>{statement.free_recall}</blockquote> : null}
      <dl className="answers">
        {dialogueAttributes(vocabulary).map((a) => (
          <div key={a.key}>
            <dt>{a.label}</dt>
            <dd>
              {valueLabel(vocabulary, a.key, statement.description[a.key])}
              {statement.confidences[a.key] && statement.confidences[a.key] !== "sure" ? (
                <span className="muted"> ({CONFIDENCE_LABELS[String(statement.confidences[a.key])] ?? String(statement.confidences[a.key])})</span>
              ) : null}
            </dd>
          </div>
        ))}
      </dl>
      {earlier.length > 0 ? <p className="muted">Replaces {earlier.length} earlier version(s) of this witness's statement.</p> : null}
      <div className="buttons">
        <Link className="button" href={`/cases/${caseId}/search?statement=${statement.id}`}>
          Search with this statement
        </Link>
        <button type="button" onClick={sketch} disabled={busy}>
          {busy ? "Starting sketch…" : "Draw a sketch"}
        </button>
      </div>
      <ErrorMessage error={error} title="The sketch could not start" />
    </li>
  );
}

/** "3 of 100": the results whose score is at least a tenth of the top one's (the API's weight rule). */
function weighty(results: Record<string, unknown>[]): string {
  const scores = results.map((r) => Number(r.score)).filter(Number.isFinite);
  if (scores.length !== results.length || !scores.length) return String(results.length);
  const top = scores[0];
  return `${top > 0 ? scores.filter((x) => x >= 0.1 * top).length : 0} of ${results.length}`;
}

function CaseSearches({ caseId }: { caseId: number }) {
  const searches = useAsync(() => call(listCaseSearches({ path: { case_id: caseId } })), [caseId]);
  const methods = useAsync(() => call(listSearchMethods()), []);
  const method = (name: string) => {
    const m = methods.data?.find((x) => x.name === name);
    return m ? methodWords(m).label : name;
  };
  const missing = isMissingEndpoint(searches.error);
  return (
    <>
      <h2>Searches</h2>
      {missing ? <p className="muted">The service does not keep a search history yet.</p> : <ErrorMessage error={searches.error} />}
      {searches.data && searches.data.length === 0 ? <p>No search yet.</p> : null}
      {searches.data && searches.data.length > 0 ? (
        <DataTable
          label="Searches of this case"
          caption="Searches of this case"
          columns={["When", "Method", "By", "Statements", "Possible matches carrying weight (of listed)", "Ranked first"]}
        >
          {searches.data.map((s) => (
            <tr key={String(s.id)}>
              <td>
                <Link href={`/cases/${caseId}/search?search=${s.id}`} aria-label={`Reopen the search of ${formatDate(s.created_at)}`}>
                  {formatDate(s.created_at)}
                </Link>
              </td>
              <td>{method(s.method)}</td>
              <td>{s.created_by}</td>
              <td>{s.statement_ids.length || "description"}</td>
              <td>{weighty(s.results)}</td>
              <td>{String(s.results[0]?.external_id ?? "–")}</td>
            </tr>
          ))}
        </DataTable>
      ) : null}
    </>
  );
}

function CaseSketches({ caseId }: { caseId: number }) {
  const sketches = useAsync(() => listSketches(caseId), [caseId]);
  const [photo, setPhoto] = useState<File | null>(null);
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const missing = isMissingEndpoint(sketches.error);
  const upload = async (event: FormEvent) => {
    event.preventDefault();
    if (!photo) return;
    setBusy(true);
    setError(null);
    try {
      const job = await createSketchFromPhoto(photo, caseId);
      navigate(`/sketches/${job.id}`);
    } catch (err) {
      setError(err);
      setBusy(false);
    }
  };
  return (
    <>
      <h2>Sketches</h2>
      {missing ? <p className="muted">The sketch service is not available yet.</p> : <ErrorMessage error={sketches.error} />}
      {sketches.data && sketches.data.length === 0 ? <p>No sketch yet.</p> : null}
      {sketches.data && sketches.data.length > 0 ? (
        <ul className="sketch-list">
          {sketches.data.map((s) => (
            <li key={String(s.id)}>
              <Link href={`/sketches/${s.id}`}>Sketch {String(s.id)}</Link> <span className={`badge ${s.status}`}>{s.status}</span>{" "}
              <span className="muted">{formatDate(s.created_at)}</span>
            </li>
          ))}
        </ul>
      ) : null}
      {missing ? null : (
      <form className="inline-form" onSubmit={upload}>
        <label>
          Sketch from a photo
          <input type="file" accept="image/jpeg,image/png,image/webp" onChange={(e) => setPhoto(e.target.files?.[0] ?? null)} />
        </label>
        <button type="submit" disabled={!photo || busy}>
          {busy ? "Uploading…" : "Start sketch"}
        </button>
      </form>
      )}
      <ErrorMessage error={error} title="The sketch could not start" />
    </>
  );
}
