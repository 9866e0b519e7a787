import { type FormEvent, useState } from "react";
import { call } from "../api";
import { createCase, listCases } from "../client/sdk.gen";
import { Link, navigate } from "../router";
import { useSession } from "../session";
import { ErrorMessage, formatDate, Loading, PageTitle, TableWrap, useAsync } from "../ui";

export function CasesPage() {
  const { can } = useSession();
  const [status, setStatus] = useState<"open" | "closed" | "">("open");
  const cases = useAsync(() => call(listCases({ query: status ? { status } : {} })), [status]);
  const [creating, setCreating] = useState(false);

  return (
    <section>
      <PageTitle
        actions={
          <button type="button" className="primary" onClick={() => setCreating((c) => !c)} aria-expanded={creating}>
            New case
          </button>
        }
      >
        Cases
      </PageTitle>
      <p className="muted">{can("analyst") ? "All cases." : "The cases you opened."} Open one to take statements, search possible matches and draw sketches.</p>
      {creating && <NewCaseForm onCancel={() => setCreating(false)} />}
      <div className="toolbar">
        <label>
          Show
          <select value={status} onChange={(e) => setStatus(e.target.value as typeof status)}>
            <option value="open">open cases</option>
            <option value="closed">closed cases</option>
            <option value="">all cases</option>
          </select>
        </label>
      </div>
      <ErrorMessage error={cases.error} />
      {cases.loading && !cases.data ? <Loading what="cases" /> : null}
      {cases.data && cases.data.length === 0 ? <p>No cases yet. Use “New case” to open one.</p> : null}
      {cases.data && cases.data.length > 0 ? (
        <TableWrap label="Cases">
          <table>
            <caption className="sr-only">Cases</caption>
            <thead>
              <tr>
                <th scope="col">Reference</th>
                <th scope="col">Title</th>
                <th scope="col">Status</th>
                <th scope="col">Statements</th>
                <th scope="col">Opened by</th>
                <th scope="col">Opened</th>
              </tr>
            </thead>
            <tbody>
              {cases.data.map((c) => (
                <tr key={c.id}>
                  <td>
                    <Link href={`/cases/${c.id}`}>{c.reference}</Link>
                  </td>
                  <td>{c.title}</td>
                  <td>
                    <span className={`badge ${c.status}`}>{c.status}</span>
                  </td>
                  <td>{c.statement_count ?? 0}</td>
                  <td>{c.created_by}</td>
                  <td>{formatDate(c.created_at)}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </TableWrap>
      ) : null}
    </section>
  );
}

function NewCaseForm({ onCancel }: { onCancel: () => void }) {
  const [reference, setReference] = useState("");
  const [title, setTitle] = useState("");
  const [notes, setNotes] = useState("");
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const submit = async (event: FormEvent) => {
    event.preventDefault();
    setBusy(true);
    setError(null);
    try {
      const created = await call(createCase({ body: { reference, title, notes } }));
      navigate(`/cases/${created.id}`);
    } catch (err) {
      setError(err);
      setBusy(false);
    }
  };
  return (
    <form className="card form-grid" onSubmit={submit} aria-labelledby="new-case-title">
      <h2 id="new-case-title">New case</h2>
      <label>
        Reference
        <input value={reference} onChange={(e) => setReference(e.target.value)} required maxLength={64} pattern={"[A-Za-z0-9][A-Za-z0-9._\\/\\-]*"} placeholder="e.g. 2026-0142" autoFocus aria-describedby="ref-help" />
        <small id="ref-help">Letters, digits and . _ / - (starting with a letter or digit).</small>
      </label>
      <label>
        Title
        <input value={title} onChange={(e) => setTitle(e.target.value)} required maxLength={200} />
      </label>
      <label className="wide">
        Notes
        <textarea value={notes} onChange={(e) => setNotes(e.target.value)} rows={3} maxLength={10000} />
      </label>
      <ErrorMessage error={error} title="The case was not created" />
      <div className="buttons wide">
        <button type="submit" className="primary" disabled={busy}>
          Open case
        </button>
        <button type="button" onClick={onCancel}>
          Cancel
        </button>
      </div>
    </form>
  );
}
