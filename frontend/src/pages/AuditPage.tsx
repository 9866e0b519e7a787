// The append-only audit trail (admins): who did what to which object, filterable, with a chain check.
import { useState } from "react";
import { call } from "../api";
import type { ChainOut } from "../client/types.gen";
import { listAuditEvents, listUsers, verifyAuditChain } from "../client/sdk.gen";
import { Link } from "../router";
import { DataTable, ErrorMessage, FilterForm, formatDate, Loaded, Pager, PageTitle, useAsync, useFilters } from "../ui";

const PAGE = 50;

/**
 * The kinds of event the service writes (app/**: audit `record(...)` calls), in words for the filter. The
 * filter matches an action exactly; an action missing here still shows under "any action".
 */
export const AUDIT_ACTIONS: [string, string][] = [
  ["auth.login", "Sign-in"],
  ["auth.logout", "Sign-out"],
  ["account.create", "Account created"],
  ["account.update", "Account changed"],
  ["case.create", "Case opened"],
  ["case.update", "Case changed"],
  ["case.view", "Case viewed"],
  ["statement.create", "Statement taken"],
  ["statement.correct", "Statement corrected"],
  ["statement.view", "Statement viewed"],
  ["statement.list", "Statements listed"],
  ["search.run", "Search run"],
  ["search.view", "Past search reopened"],
  ["search.lineup", "Line-up fillers chosen"],
  ["search.list", "Searches listed"],
  ["person.view", "Record viewed"],
  ["person.list", "Records listed"],
  ["person.create", "Record created"],
  ["person.update", "Record changed"],
  ["person.delete", "Record deleted"],
  ["person.restore", "Record restored"],
  ["person.import", "Records imported"],
  ["person.export", "Records exported"],
  ["person.history", "Record history viewed"],
  ["person.appearances", "Record's searches viewed"],
  ["person.photo_add", "Photo added"],
  ["person.photo_view", "Photo viewed"],
  ["person.photo_face_view", "Photo's faces viewed"],
  ["person.composite_view", "Record composite viewed"],
  ["view.create", "Training view added"],
  ["view.import", "Training views imported"],
  ["view.delete", "Training view deleted"],
  ["view.list", "Training views listed"],
  ["sketch.create", "Sketch started"],
  ["sketch.cancel", "Sketch cancelled"],
  ["sketch.done", "Sketch finished"],
  ["face.enrol", "Face enrolled from a photo"],
  ["face.search", "Search by photo"],
  ["liveness.challenge", "Liveness check issued"],
  ["liveness.answer", "Liveness check answered"],
  ["liveness.preview", "Liveness preview frame"],
  ["liveness.stereo", "Stereo liveness check"],
];
const OUTCOMES = ["success", "denied", "failed", "error"];
/** The object types the service's audit events name (app/**: `object_type=` of its `record(...)` calls). */
const OBJECT_TYPES = ["case", "statement", "person", "search", "view", "sketch", "user", "face_search",
  "liveness_challenge", "liveness_stereo"];

/** One of the filter's choices: a labelled select with "any" first. */
function FilterSelect({ label, any, value, options, onChange }: {
  label: string; any: string; value: string | undefined; options: [string, string][]; onChange: (value: string) => void;
}) {
  return (
    <label>
      {label}
      <select aria-label={label} value={value ?? ""} onChange={(e) => onChange(e.target.value)}>
        <option value="">{any}</option>
        {options.map(([code, words]) => (
          <option key={code} value={code}>
            {words}
          </option>
        ))}
      </select>
    </label>
  );
}

type Filters = Record<"username" | "action" | "outcome" | "object_type" | "object_id" | "since" | "until", string>;

/** An event's detail as one short line ("method: query · results: 30"), never a wall of JSON. */
export function detailLine(detail: Record<string, unknown>): string {
  return Object.entries(detail)
    .map(([k, v]) => {
      let text: string;
      if (v === null || v === undefined) text = "–";
      else if (Array.isArray(v)) text = v.length <= 4 && v.every((x) => typeof x !== "object") ? v.join(", ") : `${v.length} items`;
      else if (typeof v === "object") text = `${Object.keys(v).length} fields`;
      else text = String(v);
      return `${k.replace(/_/g, " ")}: ${text.length > 60 ? `${text.slice(0, 57)}…` : text}`;
    })
    .join(" · ");
}

export function AuditPage() {
  const { filters, set, applied, offset, setOffset, apply, clear } = useFilters<Filters>();
  const [chain, setChain] = useState<ChainOut | null>(null);
  const [chainError, setChainError] = useState<unknown>(null);
  const users = useAsync(() => call(listUsers()), []);
  const actionWords = new Map(AUDIT_ACTIONS);
  const events = useAsync(() => {
    const query: Record<string, unknown> = { offset, limit: PAGE };
    for (const [k, v] of Object.entries(applied)) {
      if (!v) continue;
      query[k] = k === "since" || k === "until" ? new Date(v).toISOString() : v;
    }
    return call(listAuditEvents({ query: query as never }));
  }, [applied, offset]);

  const verify = async () => {
    setChainError(null);
    try {
      setChain(await call(verifyAuditChain()));
    } catch (err) {
      setChainError(err);
    }
  };

  return (
    <section>
      <PageTitle
        actions={
          <button type="button" onClick={verify}>
            Check the hash chain
          </button>
        }
      >
        Audit trail
      </PageTitle>
      {chain ? (
        <p className={chain.ok ? "success" : "error"} role="status">
          {chain.ok ? `The chain is intact (${chain.checked} events checked).` : `The chain is broken at event ${chain.first_bad_id}: ${chain.problem}`}
        </p>
      ) : null}
      <ErrorMessage error={chainError} />
      <FilterForm label="Filter the audit trail" onFilter={apply} onClear={clear}>
        <FilterSelect label="Action" any="any action" value={filters.action} onChange={(v) => set("action", v)}
          options={AUDIT_ACTIONS.map(([code, words]): [string, string] => [code, `${words} (${code})`])} />
        <FilterSelect label="User" any="anyone" value={filters.username} onChange={(v) => set("username", v)}
          options={(users.data ?? []).map((u): [string, string] => [u.username, `${u.username} (${u.role})`])} />
        <FilterSelect label="Outcome" any="any outcome" value={filters.outcome} onChange={(v) => set("outcome", v)}
          options={OUTCOMES.map((o): [string, string] => [o, o])} />
        <FilterSelect label="Object type" any="any" value={filters.object_type} onChange={(v) => set("object_type", v)}
          options={OBJECT_TYPES.map((o): [string, string] => [o, o.replace(/_/g, " ")])} />
        <label>
          Object id
          <input value={filters.object_id ?? ""} onChange={(e) => set("object_id", e.target.value)} inputMode="numeric" size={8} />
        </label>
        <label>
          From (date and time)
          <input type="datetime-local" value={filters.since ?? ""} onChange={(e) => set("since", e.target.value)} />
        </label>
        <label>
          Until (date and time)
          <input type="datetime-local" value={filters.until ?? ""} onChange={(e) => set("until", e.target.value)} />
        </label>
      </FilterForm>
      <Loaded state={events} what="the audit trail">
        {(data) => (
          <>
            <DataTable label="Audit events" caption="Audit events, newest first" className="audit" columns={["When", "User", "Action", "Object", "Outcome", "Address", "Detail"]}>
              {data.items.map((e) => (
                <tr key={e.id}>
                  <td>{formatDate(e.at)}</td>
                  <td>{e.username}</td>
                  <td>
                    <span title={e.action}>{actionWords.get(e.action) ?? e.action}</span>
                  </td>
                  <td>
                    {e.object_type === "person" && e.object_id ? (
                      <Link href={`/records/${e.object_id}`}>record {e.object_id}</Link>
                    ) : e.object_type === "case" && e.object_id ? (
                      <Link href={`/cases/${e.object_id}`}>case {e.object_id}</Link>
                    ) : (
                      <>
                        {e.object_type}
                        {e.object_id ? ` ${e.object_id}` : ""}
                      </>
                    )}
                  </td>
                  <td>
                    <span className={`badge ${e.outcome}`}>{e.outcome}</span>
                  </td>
                  <td>{e.client_ip}</td>
                  <td className="detail" title={Object.keys(e.detail).length ? JSON.stringify(e.detail) : undefined}>
                    <span className="clamp">{detailLine(e.detail)}</span>
                  </td>
                </tr>
              ))}
            </DataTable>
            {data.items.length === 0 ? <p>No event matches.</p> : null}
            <Pager offset={offset} limit={PAGE} total={data.total} onChange={setOffset} label="Pages of audit events" />
          </>
        )}
      </Loaded>
    </section>
  );
}
