// Possible matches for a case's statements, with why each one matched; answers can be changed and the
// search run again without taking the statement again (the thesis's refinement loop).
import { type FormEvent, useEffect, useMemo, useState } from "react";
import { call, isMissingEndpoint } from "../api";
import type { CaseSearchIn, PersonOut, SearchIn, SearchMethodOut, SearchOut, SearchResult, StatementOut, StoredSearchOut } from "../client/types.gen";
import { correctStatement, getCase, getSearch, listSearchMethods, listStatements, search as searchDescriptions, searchCase } from "../client/sdk.gen";
import { CONFIDENCE_LABELS } from "../dialogue/state";
import { createSketch, personComposite } from "../sketches";
import { Link, navigate, useLocation } from "../router";
import { type Async, ErrorMessage, formatDate, Loading, PageTitle, TableWrap, useAsync } from "../ui";
import { type Attribute, type Choice, choicesFor, saidKey, dialogueAttributes, labelOf, useVocabulary, valueLabel, type Vocabulary } from "../vocabulary";

const PAGE_SIZES = [10, 20, 30];
const FETCH_LIMIT = 100;
const DEFAULT_DISCLAIMER = "Possible matches are leads for an investigator to check; they say nothing certain about anyone.";
const PREFERRED_METHOD = "witness_model";

type Description = Record<string, unknown>;

export function SearchPage({ caseId }: { caseId: number }) {
  const { query } = useLocation();
  const { vocabulary, pictures } = useVocabulary();
  const theCase = useAsync(() => call(getCase({ path: { case_id: caseId } })), [caseId]);
  const statements = useAsync(() => call(listStatements({ path: { case_id: caseId }, query: { current_only: true } })), [caseId]);
  const methods = useAsync(() => call(listSearchMethods()), []);
  const wanted = query.get("statement");
  // A past search of the case, reopened from the case page (?search=ID): its stored possible matches.
  const pastId = Number(query.get("search")) || null;
  const past = useAsync(() => (pastId ? call(getSearch({ path: { search_id: pastId } })) : Promise.resolve(null)), [pastId]);

  const [selected, setSelected] = useState<number[] | null>(null);
  const [method, setMethod] = useState("");
  const [pageSize, setPageSize] = useState(10);
  const [page, setPage] = useState(0);
  const [edits, setEdits] = useState<Record<number, Description>>({});
  const [trustedOnly, setTrustedOnly] = useState(false);
  const [result, setResult] = useState<SearchOut | null>(null);
  const [refined, setRefined] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const [notice, setNotice] = useState("");

  const current = useMemo(() => statements.data ?? [], [statements.data]);
  useEffect(() => {
    if (!statements.data || selected) return;
    const one = current.find((s) => String(s.id) === wanted);
    setSelected(one ? [one.id] : current.map((s) => s.id));
  }, [statements.data, current, wanted, selected]);
  // A learned method trains in the background: its state is shown, and refreshed while one trains.
  const training = (methods.data ?? []).some((m) => m.state === "training");
  useEffect(() => {
    if (!training) return;
    const timer = window.setInterval(methods.reload, 3000);
    return () => window.clearInterval(timer);
  }, [training, methods.reload]);
  useEffect(() => {
    if (!method && methods.data?.length) setMethod(methods.data.find((m) => m.name === PREFERRED_METHOD)?.name ?? methods.data[0].name);
  }, [methods.data, method]);

  const attributes = dialogueAttributes(vocabulary);
  const chosen = current.filter((s) => selected?.includes(s.id));
  const described = (s: StatementOut): Description => ({ ...s.description, ...(edits[s.id] ?? {}) });
  const changed = chosen.some((s) => Object.keys(edits[s.id] ?? {}).some((k) => saidKey(edits[s.id][k]) !== saidKey(s.description[k])));

  const search = async (event?: FormEvent) => {
    event?.preventDefault();
    if (!chosen.length || !method) return;
    setBusy(true);
    setError(null);
    try {
      const trusted = trustedOnly
        ? attributes.filter((a) => chosen.every((s) => (s.confidences[a.key] ?? "sure") === "sure")).map((a) => a.key)
        : undefined;
      const edited = chosen.filter((s) => Object.keys(edits[s.id] ?? {}).length > 0);
      let out: SearchOut;
      if (edited.length === 0 || chosen.length === 1) {
        // The case's own statements; a change to one statement's answers rides along as overrides.
        const body: CaseSearchIn = { method: method as CaseSearchIn["method"], limit: FETCH_LIMIT, statement_ids: chosen.map((s) => s.id) };
        if (trusted) body.trusted = trusted;
        if (edited.length) body.overrides = edits[chosen[0].id];
        out = await call(searchCase({ path: { case_id: caseId }, body }));
      } else {
        // Several witnesses with changed answers: each statement's description as changed, fused.
        const body: SearchIn = {
          descriptions: chosen.map(described) as SearchIn["descriptions"],
          confidences: chosen.map((s) => s.confidences as Record<string, "sure" | "unsure" | "unknown">),
          method: method as SearchIn["method"],
          limit: FETCH_LIMIT,
          case_id: caseId,
        };
        if (trusted) body.trusted = trusted;
        out = await call(searchDescriptions({ body }));
      }
      setResult(out);
      setRefined(changed);
      setPage(0);
    } catch (err) {
      setError(err);
    } finally {
      setBusy(false);
    }
  };

  if (theCase.error) return <ErrorMessage error={theCase.error} title="The case could not be opened" />;
  if (!theCase.data || !statements.data) return <Loading what="the case's statements" />;
  const c = theCase.data;
  const unavailable = isMissingEndpoint(methods.error);

  return (
    <section className="search">
      <p className="crumbs">
        <Link href="/">Cases</Link> › <Link href={`/cases/${caseId}`}>{c.reference}</Link> › possible matches
      </p>
      <PageTitle>Possible matches</PageTitle>
      {unavailable ? <p className="notice">The search service is not available yet.</p> : <ErrorMessage error={methods.error} />}
      {current.length === 0 ? (
        <p>
          This case has no statement yet. <Link href={`/cases/${caseId}/statement`}>Take a statement</Link> first.
        </p>
      ) : (
        <form className="card search-form" onSubmit={search}>
          <fieldset>
            <legend>Statements to search with</legend>
            {current.map((s) => (
              <label key={s.id} className="check">
                <input
                  type="checkbox"
                  checked={selected?.includes(s.id) ?? false}
                  onChange={(e) => setSelected((sel) => (e.target.checked ? [...(sel ?? []), s.id] : (sel ?? []).filter((id) => id !== s.id)))}
                />
                {s.witness} <span className="muted">(version {s.version}, {s.viewing_condition})</span>
              </label>
            ))}
            {chosen.length > 1 ? <p className="muted">Several witnesses of one person: their statements are fused into one ranking.</p> : null}
          </fieldset>
          <div className="form-row">
            <label>
              Method
              <select value={method} onChange={(e) => setMethod(e.target.value)} aria-describedby="method-help">
                {(methods.data ?? []).map((m) => (
                  <option key={m.name} value={m.name}>
                    {methodWords(m).label}
                    {m.state === "training" ? " (training)" : ""}
                  </option>
                ))}
              </select>
            </label>
            <label>
              Possible matches per page
              <select value={pageSize} onChange={(e) => { setPageSize(Number(e.target.value)); setPage(0); }}>
                {PAGE_SIZES.map((n) => (
                  <option key={n} value={n}>
                    {n}
                  </option>
                ))}
              </select>
            </label>
            <label className="check">
              <input type="checkbox" checked={trustedOnly} onChange={(e) => setTrustedOnly(e.target.checked)} />
              Compare only the answers the witness was sure of (trusted attributes)
            </label>
          </div>
          <HowItWorks method={methods.data?.find((m) => m.name === method)} />
          <MethodState method={methods.data?.find((m) => m.name === method)} />
          <Refine vocabulary={vocabulary} attributes={attributes} statements={chosen} edits={edits} setEdits={setEdits} choices={(a) => choicesFor(vocabulary, pictures, a)} />
          {changed && chosen.length === 1 ? (
            <Correct
              statement={chosen[0]}
              description={described(chosen[0])}
              onStored={(stored) => {
                setNotice(`Stored as version ${stored.version} of ${stored.witness}'s statement; the earlier version is kept.`);
                setEdits({});
                setSelected([stored.id]);
                statements.reload();
              }}
            />
          ) : null}
          <div className="buttons">
            <button type="submit" className="primary" disabled={busy || !chosen.length || !method}>
              {busy ? "Searching…" : result ? "Search again" : "Search"}
            </button>
            {changed ? (
              <button type="button" onClick={() => setEdits({})}>
                Undo the changed answers
              </button>
            ) : null}
            {chosen.length === 1 ? <SketchButton caseId={caseId} statement={chosen[0]} description={described(chosen[0])} /> : null}
          </div>
        </form>
      )}
      {notice ? (
        <p className="success" role="status">
          {notice}
        </p>
      ) : null}
      <ErrorMessage error={error} title="The search failed" />
      {result?.model && !result.model.current ? (
        <p className="notice" role="status">
          These possible matches come from the model trained on {result.model.views ?? 0} training views
          {result.model.trained_at ? ` (${new Date(result.model.trained_at).toLocaleString()})` : ""}; a model of the
          current views is being trained. Search again in a moment for it.
        </p>
      ) : null}
      {!result && pastId ? <PastSearch state={past} methods={methods.data ?? []} page={page} pageSize={pageSize} setPage={setPage} /> : null}
      {result ? (
        <Results
          result={result}
          page={page}
          pageSize={pageSize}
          setPage={setPage}
          refined={refined}
          methodLabel={methodWords(methods.data?.find((m) => m.name === result.method) ?? { name: result.method, description: "" }).label}
        />
      ) : null}
    </section>
  );
}

/** A stored search, as it answered then (records deleted since are said, not silently dropped). */
function PastSearch({ state, methods, page, pageSize, setPage }: {
  state: Async<StoredSearchOut | null>;
  methods: SearchMethodOut[];
  page: number;
  pageSize: number;
  setPage: (p: number) => void;
}) {
  if (state.error) return <ErrorMessage error={state.error} title="The past search could not be opened" />;
  if (!state.data) return <Loading what="the past search" />;
  const s = state.data;
  const kept = s.results.filter((r) => r.person !== null);
  const gone = s.results.length - kept.length;
  const changed = kept.filter((r) => r.changed_since).length;
  const asOut = {
    method: s.method,
    disclaimer: s.disclaimer,
    search_id: s.id,
    top_ties: s.top_ties,
    carrying_weight: s.carrying_weight,
    weight_rule: s.weight_rule,
    results: kept.map((r) => ({ ...r, person: r.person as PersonOut, explanation: {} })),
  } as SearchOut;
  const m = methods.find((x) => x.name === s.method);
  return (
    <>
      <p className="notice past-search" role="status">
        A past search, reopened: run by {s.created_by} on {formatDate(s.created_at)}, possible matches as they were then.
        {gone ? ` ${gone} record${gone === 1 ? " has" : "s have"} been deleted since.` : ""}
        {changed ? ` ${changed} record${changed === 1 ? " has" : "s have"} changed since.` : ""} Search again for today's ranking.
      </p>
      <Results result={asOut} page={page} pageSize={pageSize} setPage={setPage} refined={false} methodLabel={s.label || (m ? methodWords(m).label : s.method)} />
    </>
  );
}

/** A method in words (issue 19's `label`, `how_it_works`, `score_meaning`), its code name kept for experts. */
export function methodWords(m: SearchMethodOut): { label: string; how: string; score: string } {
  const w = m as SearchMethodOut & { label?: string; how_it_works?: string; score_meaning?: string };
  return { label: w.label || m.name, how: w.how_it_works || m.description, score: w.score_meaning || "" };
}

function HowItWorks({ method }: { method: SearchMethodOut | undefined }) {
  if (!method) return null;
  const words = methodWords(method);
  return (
    <details className="how-it-works" id="method-help">
      <summary>How “{words.label}” works</summary>
      <p>{words.how}</p>
      {words.score ? <p>{words.score}</p> : null}
      <p className="muted">
        Method name in the API: <code>{method.name}</code>
      </p>
    </details>
  );
}

/** A learned method's training state, in words: instead of a search that seems to hang. */
function MethodState({ method }: { method: SearchMethodOut | undefined }) {
  if (!method?.learned) return null;
  if (method.status === "failed") {
    return <p className="notice" role="status">Its last training failed ({method.error}); the next search tries again.</p>;
  }
  if (method.state === "training") {
    const since = method.training_since ? ` since ${new Date(method.training_since).toLocaleTimeString()}` : "";
    const views = method.training_views ? ` on ${method.training_views} training views` : "";
    const meanwhile = method.trained_on
      ? `Searches answer meanwhile from the model trained on ${method.trained_on} views.`
      : "Searches with it answer once it is ready; the query method answers meanwhile.";
    return <p className="notice" role="status">It is being trained{views}{since}. {meanwhile}</p>;
  }
  return method.trained_on != null ? <p className="muted">Trained on {method.trained_on} training views.</p> : null;
}

function Refine({ vocabulary, attributes, statements, edits, setEdits, choices }: {
  vocabulary: Vocabulary;
  attributes: Attribute[];
  statements: StatementOut[];
  edits: Record<number, Description>;
  setEdits: (e: Record<number, Description>) => void;
  choices: (a: Attribute) => Choice[];
}) {
  if (!statements.length) return null;
  return (
    <details className="refine">
      <summary>Change answers and search again</summary>
      <p className="muted">A changed answer is used for this search only; the statement itself stays as the witness gave it.</p>
      <TableWrap label="Answers used by the search">
        <table>
          <thead>
            <tr>
              <th scope="col">Attribute</th>
              {statements.map((s) => (
                <th scope="col" key={s.id}>
                  {s.witness}
                </th>
              ))}
            </tr>
          </thead>
          <tbody>
            {attributes.map((a) => {
              const options = choices(a);
              return (
                <tr key={a.key}>
                  <th scope="row">{a.label}</th>
                  {statements.map((s) => {
                    const value = edits[s.id]?.[a.key] !== undefined ? edits[s.id][a.key] : s.description[a.key];
                    const original = s.description[a.key];
                    const isEdited = edits[s.id]?.[a.key] !== undefined && saidKey(edits[s.id][a.key]) !== saidKey(original);
                    // The answer as said is always one of the options (an exact age, a range of its own).
                    const asSaid = value !== null && value !== undefined && !options.some((o) => saidKey(o.value) === saidKey(value));
                    return (
                      <td key={s.id} className={isEdited ? "edited" : ""}>
                        <select
                          aria-label={`${a.label} for ${s.witness}`}
                          value={saidKey(value)}
                          onChange={(e) => {
                            const raw = e.target.value;
                            const choice = options.find((o) => saidKey(o.value) === raw);
                            const next = raw === "" ? null : choice ? choice.value : saidKey(value) === raw ? value : raw;
                            setEdits({ ...edits, [s.id]: { ...(edits[s.id] ?? {}), [a.key]: next } });
                          }}
                        >
                          <option value="">unknown</option>
                          {asSaid ? <option value={saidKey(value)}>{valueLabel(vocabulary, a.key, value)}</option> : null}
                          {options.map((o) => (
                            <option key={saidKey(o.value)} value={saidKey(o.value)}>
                              {a.kind === "interval" ? `range ${o.number}` : o.number}: {o.label}
                            </option>
                          ))}
                        </select>
                        {s.confidences[a.key] && s.confidences[a.key] !== "sure" ? (
                          <small className="muted"> {CONFIDENCE_LABELS[String(s.confidences[a.key])]}</small>
                        ) : null}
                        {isEdited ? <small className="edited-note"> changed (was {valueLabel(vocabulary, a.key, original)})</small> : null}
                      </td>
                    );
                  })}
                </tr>
              );
            })}
          </tbody>
        </table>
      </TableWrap>
    </details>
  );
}

function SketchButton({ caseId, statement, description }: { caseId: number; statement: StatementOut; description: Description }) {
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const start = async () => {
    setBusy(true);
    setError(null);
    try {
      const job = await createSketch({ description, case_id: caseId, statement_id: statement.id });
      navigate(`/sketches/${job.id}`);
    } catch (err) {
      setError(err);
      setBusy(false);
    }
  };
  return (
    <>
      <button type="button" onClick={start} disabled={busy}>
        {busy ? "Starting…" : "Draw a sketch of this description"}
      </button>
      <ErrorMessage error={error} title="The sketch could not start" />
    </>
  );
}

/** Issue 19's readable fields of a search answer (SearchOut), read defensively: older services lack them. */
interface GridCell {
  key: string;
  label: string;
  said?: unknown[];
  record?: unknown;
  said_text: string;
  record_text: string;
  verdict: "agrees" | "disagrees" | "not_compared";
}
interface Readable {
  relative_score?: number;
  tie_group?: number;
  tied?: boolean;
  grid?: GridCell[];
}
interface ReadableOut {
  top_ties?: number;
  carrying_weight?: number;
  weight_rule?: string;
  unranked?: { person_id: number; external_id: string; reason: string }[];
  unranked_total?: number;
}

/** "a result carries … score (relative_score >= 0.1)" -> "A result carries … score." (the field name is for experts) */
function sentence(text: string): string {
  const plain = text.replace(/\s*\([^)]*\)\s*$/, "").trim();
  return plain ? `${plain[0].toUpperCase()}${plain.slice(1)}${plain.endsWith(".") ? "" : "."}` : "";
}

/** How a result's score reads: against the top result's, and ties said as ties. */
export function scoreWords(result: SearchResult & Readable, top: number, tiedWith: number): string {
  const relative = result.relative_score ?? (top > 0 ? result.score / top : 0);
  if (tiedWith > 1 && relative >= 0.9999) return result.rank === 1 ? `top score, tied ${tiedWith} ways` : `tied with the top (${tiedWith} share it)`;
  if (relative >= 0.9999) return "top score";
  const percent = relative * 100;
  const text = percent >= 10 ? `${Math.round(percent)} %` : percent >= 1 ? `${percent.toFixed(1)} %` : "under 1 %";
  return `${text} of the top score${tiedWith > 1 ? `, tied ${tiedWith} ways` : ""}`;
}

export function Results({ result, page, pageSize, setPage, refined, methodLabel }: {
  result: SearchOut;
  page: number;
  pageSize: number;
  setPage: (p: number) => void;
  refined: boolean;
  methodLabel?: string;
}) {
  const [expert, setExpert] = useState(false);
  const extra = result as SearchOut & ReadableOut;
  const total = result.results.length;
  const pages = Math.max(1, Math.ceil(total / pageSize));
  const shown = result.results.slice(page * pageSize, page * pageSize + pageSize);
  const top = result.results[0]?.score ?? 0;
  // Ties: the API's tie groups, else equal scores.
  const groupOf = (r: SearchResult & Readable) => r.tie_group ?? r.score;
  const sizes = new Map<number, number>();
  for (const r of result.results as (SearchResult & Readable)[]) sizes.set(groupOf(r), (sizes.get(groupOf(r)) ?? 0) + 1);
  const topTies = extra.top_ties ?? (result.results.length ? sizes.get(groupOf(result.results[0] as SearchResult & Readable)) ?? 1 : 0);
  const weight = extra.carrying_weight;
  return (
    <section className="results" aria-labelledby="results-title">
      <h2 id="results-title">
        {weight !== undefined ? (
          <>
            {weight} possible match{weight === 1 ? "" : "es"} carr{weight === 1 ? "ies" : "y"} real weight{" "}
            <span className="muted">
              (of {total} listed{refined ? ", with changed answers" : ""})
            </span>
          </>
        ) : (
          <>
            {total} possible match{total === 1 ? "" : "es"} {refined ? <span className="muted">(with changed answers)</span> : null}
          </>
        )}
      </h2>
      <p className="result-summary">
        Ranked by <strong>{methodLabel ?? result.method}</strong>.{" "}
        {extra.weight_rule ? <span>{sentence(extra.weight_rule)} </span> : null}
        {topTies > 1 ? <strong>{topTies} records share the top score: the method cannot tell them apart. </strong> : null}
      </p>
      <p className="disclaimer" role="note">
        {result.disclaimer || DEFAULT_DISCLAIMER}
      </p>
      <label className="check expert">
        <input type="checkbox" checked={expert} onChange={(e) => setExpert(e.target.checked)} />
        Show the method's internals (for experts)
      </label>
      {expert ? <Stats stats={result.stats} /> : null}
      {total === 0 ? <p>No possible match. Change an answer and search again, or draw a sketch of the description.</p> : null}
      <ol className="matches" start={page * pageSize + 1}>
        {shown.map((r) => (
          <MatchCard key={`${r.rank}-${r.person?.id}`} result={r} top={top} tiedWith={sizes.get(groupOf(r as SearchResult & Readable)) ?? 1} expert={expert} />
        ))}
      </ol>
      {pages > 1 ? (
        <nav className="pager" aria-label="Pages of possible matches">
          <button type="button" onClick={() => setPage(page - 1)} disabled={page === 0}>
            Previous {pageSize}
          </button>
          <span aria-live="polite">
            Page {page + 1} of {pages}
          </span>
          <button type="button" onClick={() => setPage(page + 1)} disabled={page + 1 >= pages}>
            Next {pageSize}
          </button>
        </nav>
      ) : null}
      {extra.unranked && extra.unranked.length ? (
        <details className="unranked">
          <summary>
            {extra.unranked_total ?? extra.unranked.length} record{(extra.unranked_total ?? extra.unranked.length) === 1 ? "" : "s"} this method cannot rank
          </summary>
          <ul>
            {extra.unranked.map((u) => (
              <li key={u.person_id}>
                <Link href={`/records/${u.person_id}`}>{u.external_id}</Link> <span className="muted">– {u.reason}</span>
              </li>
            ))}
          </ul>
          {(extra.unranked_total ?? 0) > extra.unranked.length ? <p className="muted">and {(extra.unranked_total ?? 0) - extra.unranked.length} more.</p> : null}
        </details>
      ) : null}
    </section>
  );
}

function Stats({ stats }: { stats?: Record<string, unknown> }) {
  if (!stats || !Object.keys(stats).length) return null;
  return <Facts className="stats" summary="About this search" entries={Object.entries(stats)} />;
}

/** Name-value pairs the service sends as they are (snake_case names read with spaces), folded away. */
function Facts({ className, summary, entries }: { className?: string; summary: string; entries: [string, unknown][] }) {
  return (
    <details className={className}>
      <summary>{summary}</summary>
      <dl className="details">
        {entries.map(([k, v]) => (
          <div key={k}>
            <dt>{k.replace(/_/g, " ")}</dt>
            <dd>{short(v)}</dd>
          </div>
        ))}
      </dl>
    </details>
  );
}

function short(value: unknown): string {
  if (value === null || value === undefined) return "–";
  if (typeof value === "number") return Number.isInteger(value) ? String(value) : value.toFixed(3);
  if (typeof value === "string" || typeof value === "boolean") return String(value);
  return JSON.stringify(value);
}

const VERDICT_WORDS: Record<GridCell["verdict"], string> = { agrees: "agrees", disagrees: "disagrees", not_compared: "not compared" };

/** Each answer as said beside the record's value, with whether they agree. */
function MatchGrid({ grid, externalId }: { grid: GridCell[]; externalId: string }) {
  const { vocabulary } = useVocabulary();
  // The console's own words for a value (a nose "Small, with a turned-up tip", not "Monroe"), from the
  // raw answers; the API's texts where it sent none.
  const said = (c: GridCell) =>
    Array.isArray(c.said) ? c.said.map((v) => (v === null || v === undefined ? "–" : valueLabel(vocabulary, c.key, v))).join("; ") : c.said_text;
  const record = (c: GridCell) => ("record" in c ? (c.record === null || c.record === undefined ? "" : valueLabel(vocabulary, c.key, c.record)) : c.record_text);
  // Two half-tables side by side on a wide screen (five attributes each), one under the other on a phone.
  const half = Math.ceil(grid.length / 2);
  return (
    <div className="match-grids">
      {[grid.slice(0, half), grid.slice(half)].map((part, i) => (
        <table className="match-grid" key={i}>
          <caption className="sr-only">
            Answers beside record {externalId}
            {i ? ", continued" : ""}
          </caption>
          <thead>
            <tr>
              <th scope="col">Attribute</th>
              <th scope="col">Witness said</th>
              <th scope="col">Record</th>
              <th scope="col">
                <span className="sr-only">Comparison</span>
              </th>
            </tr>
          </thead>
          <tbody>
            {part.map((c) => (
              <tr key={c.key} className={c.verdict} data-attribute={c.key}>
                <th scope="row">{c.label}</th>
                <td>{said(c) || <span className="muted">–</span>}</td>
                <td>{record(c) || <span className="muted">unknown</span>}</td>
                <td className="verdict">
                  <span aria-hidden="true">{c.verdict === "agrees" ? "✓ " : c.verdict === "disagrees" ? "✗ " : "– "}</span>
                  <span className="word">{VERDICT_WORDS[c.verdict]}</span>
                </td>
              </tr>
            ))}
          </tbody>
        </table>
      ))}
    </div>
  );
}

function MatchCard({ result, top, tiedWith, expert }: { result: SearchResult; top: number; tiedWith: number; expert: boolean }) {
  const { vocabulary } = useVocabulary();
  const readable = result as SearchResult & Readable;
  const person = result.person as SearchResult["person"] & Record<string, unknown>;
  const photo = person.photos?.[0]?.url;
  const [pictureFailed, setPictureFailed] = useState(false);
  const rules = Array.isArray(result.explanation?.rules) ? (result.explanation.rules as { text?: string }[]).filter((r) => r.text) : [];
  return (
    <li className="card match" data-rank={result.rank}>
      <figure>
        {!pictureFailed ? (
          <img
            src={photo ?? personComposite(person.id)}
            alt={photo ? `Photo of record ${person.external_id}` : `Composite drawn from record ${person.external_id} (no photo on file)`}
            width={120}
            height={156}
            onError={() => setPictureFailed(true)}
          />
        ) : (
          <div className="no-picture">no picture</div>
        )}
        <figcaption>{photo ? "photo" : "composite"}</figcaption>
      </figure>
      <div className="match-body">
        <h3>
          <span className="rank">#{result.rank}</span> <Link href={`/records/${person.id}`}>{person.external_id}</Link>
          <span className={`score${tiedWith > 1 ? " tied" : ""}`}>{scoreWords(readable, top, tiedWith)}</span>
        </h3>
        {readable.grid?.length ? (
          <MatchGrid grid={readable.grid} externalId={person.external_id} />
        ) : (
          <>
            <p className="record-line">
              {dialogueAttributes(vocabulary)
                .map((a) => `${a.label}: ${valueLabel(vocabulary, a.key, person[a.key])}`)
                .join(" · ")}
            </p>
            <Explanation explanation={result.explanation} person={person} />
          </>
        )}
        {rules.length ? (
          <div className="rules">
            <strong>Rules that fired, on the witness's answers:</strong>
            <ul>
              {rules.slice(0, 5).map((r, i) => (
                <li key={i}>{r.text}</li>
              ))}
            </ul>
          </div>
        ) : null}
        {expert ? (
          <div className="internals">
            <p className="muted">Score as the method gives it: {formatScore(result.score)}</p>
            <Facts summary="Details" entries={Object.entries(result.explanation ?? {})} />
          </div>
        ) : null}
      </div>
    </li>
  );
}

const LIST_KEYS = ["agreed", "disagreed"] as const;

/** Why a record is a possible match: the answers that agreed and disagreed, and what was not compared. */
function Explanation({ explanation, heading, person, expert }: { explanation: Record<string, unknown>; heading?: string; person: Record<string, unknown>; expert?: boolean }) {
  const { vocabulary } = useVocabulary();
  if (!explanation || typeof explanation !== "object") return null;
  const witnesses = Array.isArray(explanation.witnesses) ? (explanation.witnesses as Record<string, unknown>[]) : null;
  const notCompared = (explanation.not_compared ?? explanation.not_used) as Record<string, string> | undefined;
  const filters = explanation.filters as Record<string, { applied?: boolean; passed?: boolean; difference?: number; window?: number; reason?: string }> | undefined;
  const contributions = explanation.contributions as Record<string, unknown> | undefined;
  const rest = Object.entries(explanation).filter(
    ([k]) => !["witnesses", "not_compared", "not_used", "filters", "contributions", "compared", "rules", ...LIST_KEYS].includes(k),
  );
  return (
    <div className="explanation">
      {heading ? <h4>{heading}</h4> : null}
      {LIST_KEYS.map((key) => {
        const list = explanation[key];
        if (!Array.isArray(list)) return null;
        return (
          <p key={key} className={key}>
            <strong>{key === "agreed" ? "Agreed" : "Disagreed"}:</strong>{" "}
            {list.length ? list.map((k) => answerVsRecord(vocabulary, String(k), key === "agreed", person, contributions)).join(" · ") : "none"}
          </p>
        );
      })}
      {filters ? (
        <p className="filters">
          <strong>Filters:</strong>{" "}
          {Object.entries(filters)
            .map(([k, f]) =>
              `${labelOf(vocabulary, k)} ${!f.applied ? `not applied${f.reason ? ` (${f.reason})` : ""}` : f.passed ? "passed" : "failed"}${
                f.difference !== undefined ? ` (off by ${f.difference}, window ±${f.window})` : ""
              }`,
            )
            .join("; ")}
        </p>
      ) : null}
      {notCompared && Object.keys(notCompared).length ? (
        <p className="not-compared">
          <strong>Not compared:</strong>{" "}
          {Object.entries(notCompared)
            .map(([k, why]) => `${labelOf(vocabulary, k)} (${why})`)
            .join(", ")}
        </p>
      ) : null}
      {witnesses
        ? witnesses.map((w, i) => <Explanation key={i} explanation={w} heading={`Statement ${i + 1}`} person={person} expert={expert} />)
        : null}
      {rest.length && expert ? <Facts summary="Details" entries={rest} /> : null}
    </div>
  );
}

function answerVsRecord(vocabulary: Vocabulary, key: string, agreed: boolean, person: Record<string, unknown>,
                        contributions?: Record<string, unknown>): string {
  const c = contributions?.[key] as { answer?: unknown; record?: unknown } | undefined;
  const label = labelOf(vocabulary, key);
  if (!c || typeof c !== "object" || !("record" in c)) {
    // The method names the attribute only: the record's own value says what agreed or not.
    return key in person ? `${label}: ${agreed ? "" : "record "}${valueLabel(vocabulary, key, person[key])}` : label;
  }
  const answers = [...new Set((Array.isArray(c.answer) ? c.answer : [c.answer]).map((a) => valueLabel(vocabulary, key, a)))];
  const record = valueLabel(vocabulary, key, c.record);
  if (agreed && answers.length === 1 && answers[0] === record) return `${label}: ${record}`;
  return `${label}: said ${answers.join(" / ")}, record ${record}`;
}

/** Scores span several orders of magnitude for a posterior; three decimals would show them all as 0. */
export function formatScore(score: number): string {
  if (score === 0) return "0";
  if (Math.abs(score) >= 0.01) return score.toFixed(3);
  return score.toExponential(1);
}

/** Keeps the changed answers for good: a correction is a new version of the statement (the old one stays). */
function Correct({ statement, description, onStored }: { statement: StatementOut; description: Description; onStored: (s: StatementOut) => void }) {
  const [reason, setReason] = useState("");
  const [error, setError] = useState<unknown>(null);
  const store = async () => {
    setError(null);
    try {
      const stored = await call(
        correctStatement({
          path: { statement_id: statement.id },
          body: {
            witness: statement.witness,
            description: description as never,
            confidences: statement.confidences as Record<string, "sure" | "unsure" | "unknown">,
            free_recall: statement.free_recall,
            viewing_condition: statement.viewing_condition as "viewed" | "forensic",
            condition_notes: statement.condition_notes,
            reason,
          },
        }),
      );
      onStored(stored);
    } catch (err) {
      setError(err);
    }
  };
  return (
    <div className="correct">
      <label>
        Reason, to store the changed answers as a correction of {statement.witness}'s statement
        <input value={reason} onChange={(e) => setReason(e.target.value)} maxLength={2000} placeholder="e.g. the witness corrected the face shape" />
      </label>
      <button type="button" onClick={() => void store()} disabled={!reason.trim()}>
        Store as a correction
      </button>
      <ErrorMessage error={error} title="The correction was not stored" />
    </div>
  );
}
