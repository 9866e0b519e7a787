// The append-only audit trail (admins): who did what to which object, filterable, with a chain check.
import { type FormEvent, useState } from "react";
import { call } from "../api";
import type { ChainOut } from "../client/types.gen";
import { listAuditEvents, verifyAuditChain } from "../client/sdk.gen";
import { ErrorMessage, formatDate, Loading, Pager, PageTitle, TableWrap, useAsync } from "../ui";

const PAGE = 50;
const FIELDS = [
  ["username", "User"],
  ["action", "Action"],
  ["object_type", "Object type"],
  ["object_id", "Object id"],
  ["outcome", "Outcome"],
] as const;

type Filters = Partial<Record<(typeof FIELDS)[number][0] | "since" | "until", string>>;

export function AuditPage() {
  const [filters, setFilters] = useState<Filters>({});
  const [applied, setApplied] = useState<Filters>({});
  const [offset, setOffset] = useState(0);
  const [chain, setChain] = useState<ChainOut | null>(null);
  const [chainError, setChainError] = useState<unknown>(null);
  const events = useAsync(() => {
    const query: Record<string, unknown> = { offset, limit: PAGE };
    for (const [k, v] of Object.entries(applied)) {
      if (!v) continue;
      query[k] = k === "since" || k === "until" ? new Date(v).toISOString() : v;
    }
    return call(listAuditEvents({ query: query as never }));
  }, [applied, offset]);

  const apply = (event: FormEvent) => {
    event.preventDefault();
    setOffset(0);
    setApplied({ ...filters });
  };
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
      <form className="filters card" onSubmit={apply} aria-label="Filter the audit trail">
        {FIELDS.map(([key, label]) => (
          <label key={key}>
            {label}
            <input value={filters[key] ?? ""} onChange={(e) => setFilters({ ...filters, [key]: e.target.value })} />
          </label>
        ))}
        <label>
          From
          <input type="datetime-local" value={filters.since ?? ""} onChange={(e) => setFilters({ ...filters, since: e.target.value })} />
        </label>
        <label>
          Until
          <input type="datetime-local" value={filters.until ?? ""} onChange={(e) => setFilters({ ...filters, until: e.target.value })} />
        </label>
        <div className="buttons">
          <button type="submit" className="primary">
            Filter
          </button>
          <button
            type="button"
            onClick={() => {
              setFilters({});
              setApplied({});
              setOffset(0);
            }}
          >
            Clear
          </button>
        </div>
      </form>
      <ErrorMessage error={events.error} />
      {events.loading && !events.data ? <Loading what="the audit trail" /> : null}
      {events.data ? (
        <>
          <TableWrap label="Audit events">
            <table className="audit">
              <caption className="sr-only">Audit events, newest first</caption>
              <thead>
                <tr>
                  <th scope="col">When</th>
                  <th scope="col">User</th>
                  <th scope="col">Action</th>
                  <th scope="col">Object</th>
                  <th scope="col">Outcome</th>
                  <th scope="col">Address</th>
                  <th scope="col">Detail</th>
                </tr>
              </thead>
              <tbody>
                {events.data.items.map((e) => (
                  <tr key={e.id}>
                    <td>{formatDate(e.at)}</td>
                    <td>{e.username}</td>
                    <td>
                      <code>{e.action}</code>
                    </td>
                    <td>
                      {e.object_type}
                      {e.object_id ? ` ${e.object_id}` : ""}
                    </td>
                    <td>
                      <span className={`badge ${e.outcome}`}>{e.outcome}</span>
                    </td>
                    <td>{e.client_ip}</td>
                    <td className="detail">
                      <code>{Object.keys(e.detail).length ? JSON.stringify(e.detail) : ""}</code>
                    </td>
                  </tr>
                ))}
              </tbody>
            </table>
          </TableWrap>
          {events.data.items.length === 0 ? <p>No event matches.</p> : null}
          <Pager offset={offset} limit={PAGE} total={events.data.total} onChange={setOffset} label="Pages of audit events" />
        </>
      ) : null}
    </section>
  );
}
