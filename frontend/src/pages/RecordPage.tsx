// One record's page (/records/:id): its photos and composite, every attribute, and, as the role allows,
// its history, its training views and the searches and cases it appeared in. Every possible match and
// every row of the records table links here.
import { useState } from "react";
import { call, isMissingEndpoint } from "../api";
import { deletePerson, getPerson, listSearchMethods, listViews, personAppearances, personHistory, restorePerson } from "../client/sdk.gen";
import { Link } from "../router";
import { useSession } from "../session";
import { personComposite } from "../sketches";
import { DataTable, ErrorMessage, formatDate, Loaded, Loading, PageTitle, useAsync } from "../ui";
import { dialogueAttributes, useVocabulary, valueLabel } from "../vocabulary";
import { RecordForm } from "./RecordsPage";
import { methodWords } from "./SearchPage";

export function RecordPage({ personId }: { personId: number }) {
  const { can } = useSession();
  const { vocabulary } = useVocabulary();
  const person = useAsync(() => call(getPerson({ path: { person_id: personId } })), [personId]);
  const [editing, setEditing] = useState(false);
  const [error, setError] = useState<unknown>(null);

  if (person.error) return <ErrorMessage error={person.error} title="The record could not be opened" />;
  if (!person.data) return <Loading what="the record" />;
  const p = person.data;
  const record = p as unknown as Record<string, unknown>;
  const deleted = !!p.deleted_at;

  const remove = async () => {
    const reason = window.prompt(`Why is record ${p.external_id} deleted? (kept in its history)`);
    if (reason === null) return;
    try {
      await call(deletePerson({ path: { person_id: p.id }, query: { reason } }));
      person.reload();
    } catch (err) {
      setError(err);
    }
  };
  const restore = async () => {
    try {
      await call(restorePerson({ path: { person_id: p.id }, query: { reason: "restored from the console" } }));
      person.reload();
    } catch (err) {
      setError(err);
    }
  };

  return (
    <section className="record-page">
      <p className="crumbs">
        <Link href="/records">Records</Link> › {p.external_id}
      </p>
      <PageTitle
        actions={
          can("analyst") ? (
            <>
              {!deleted ? (
                <button type="button" onClick={() => setEditing((e) => !e)} aria-expanded={editing}>
                  Edit
                </button>
              ) : null}
              {deleted ? (
                <button type="button" onClick={() => void restore()}>
                  Restore
                </button>
              ) : (
                <button type="button" onClick={() => void remove()}>
                  Delete
                </button>
              )}
            </>
          ) : null
        }
      >
        {`Record ${p.external_id}`}
      </PageTitle>
      {deleted ? <p className="notice">This record was deleted on {formatDate(p.deleted_at)}; searches no longer rank it.</p> : null}
      <ErrorMessage error={error} />
      {editing ? (
        <RecordForm
          title={`Edit record ${p.external_id}`}
          person={p}
          onCancel={() => setEditing(false)}
          onSaved={() => {
            setEditing(false);
            person.reload();
          }}
        />
      ) : null}
      <div className="record-top">
        <div className="record-pictures">
          {(p.photos ?? []).map((photo) => (
            <figure key={photo.id} className="card">
              <img src={photo.url} alt={`Photo of record ${p.external_id}`} width={200} height={Math.round((200 * photo.height) / Math.max(photo.width, 1))} />
              <figcaption>Photo</figcaption>
            </figure>
          ))}
          <figure className="card">
            <img src={personComposite(p.id)} alt={`Composite drawn from record ${p.external_id}`} width={200} height={260} />
            <figcaption>Composite of its attributes</figcaption>
          </figure>
        </div>
        <div className="card record-attributes">
          <h2>Attributes</h2>
          <dl className="answers">
            {dialogueAttributes(vocabulary).map((a) => (
              <div key={a.key}>
                <dt>{a.label}</dt>
                <dd>{valueLabel(vocabulary, a.key, record[a.key])}</dd>
              </div>
            ))}
          </dl>
          {p.notes ? <p className="notes">{p.notes}</p> : null}
          <p className="muted">Last changed {formatDate(p.updated_at)}.</p>
        </div>
      </div>
      <RecordAppearances personId={p.id} />
      {can("analyst") ? <RecordViews externalId={p.external_id} /> : null}
      {can("analyst") ? <RecordHistory key={`${p.version}-${p.deleted_at ?? ""}`} personId={p.id} /> : null}
    </section>
  );
}

function RecordAppearances({ personId }: { personId: number }) {
  const found = useAsync(() => call(personAppearances({ path: { person_id: personId } })), [personId]);
  const methods = useAsync(() => call(listSearchMethods()), []);
  const method = (name: string) => {
    const m = methods.data?.find((x) => x.name === name);
    return m ? methodWords(m).label : name;
  };
  if (isMissingEndpoint(found.error)) {
    return (
      <>
        <h2>Searches and cases</h2>
        <p className="muted">This service does not list where a record appeared.</p>
      </>
    );
  }
  return (
    <>
      <h2>Searches and cases</h2>
      <Loaded state={found} what="where the record appeared">
        {(data) => (
          <>
            {data.limited ? <p className="muted">Only your own cases' searches are shown.</p> : null}
            {data.cases.length ? (
              <p>
                Cases:{" "}
                {data.cases.map((c, i) => (
                  <span key={c.case_id}>
                    {i ? ", " : ""}
                    <Link href={`/cases/${c.case_id}`}>{c.reference}</Link> <span className="muted">{c.title}</span>
                  </span>
                ))}
              </p>
            ) : null}
            {data.searches.length === 0 ? <p>It has not been a possible match in any search you can see.</p> : (
              <DataTable label="Searches with this record" caption="Searches in which this record was a possible match" columns={["When", "Case", "Method", "Rank", "By"]}>
                {data.searches.map((s) => (
                  <tr key={s.search_id}>
                    <td>
                      {s.case_id ? <Link href={`/cases/${s.case_id}/search?search=${s.search_id}`}>{formatDate(s.created_at)}</Link> : formatDate(s.created_at)}
                    </td>
                    <td>{s.case_id ? <Link href={`/cases/${s.case_id}`}>{s.case_reference ?? `case ${s.case_id}`}</Link> : <span className="muted">no case</span>}</td>
                    <td>{method(s.method)}</td>
                    <td>#{s.rank}</td>
                    <td>{s.created_by}</td>
                  </tr>
                ))}
              </DataTable>
            )}
          </>
        )}
      </Loaded>
    </>
  );
}

function RecordViews({ externalId }: { externalId: string }) {
  const { vocabulary } = useVocabulary();
  const attributes = dialogueAttributes(vocabulary);
  const views = useAsync(() => call(listViews({ query: { person_external_id: externalId, limit: 100 } })), [externalId]);
  return (
    <>
      <h2>Training views</h2>
      <Loaded state={views} what="training views">
        {(data) =>
          data.items.length === 0 ? (
            <p>No witness has described this person for training.</p>
          ) : (
            <DataTable label="Training views of this record" caption="Training views of this record" className="compact" columns={["Witness", "Condition", ...attributes.map((a) => a.label)]}>
              {data.items.map((v) => (
                <tr key={v.id}>
                  <th scope="row">{v.witness || <span className="muted">unnamed</span>}</th>
                  <td>{v.condition}</td>
                  {attributes.map((a) => (
                    <td key={a.key}>{valueLabel(vocabulary, a.key, v.description[a.key])}</td>
                  ))}
                </tr>
              ))}
            </DataTable>
          )
        }
      </Loaded>
    </>
  );
}

function RecordHistory({ personId }: { personId: number }) {
  const { vocabulary } = useVocabulary();
  const versions = useAsync(() => call(personHistory({ path: { person_id: personId } })), [personId]);
  return (
    <>
      <h2>History</h2>
      <Loaded state={versions} what="the history">
        {(data) => (
          <ol className="history">
            {data.map((v) => (
              <li key={v.version}>
                <strong>
                  Version {v.version}: {v.change}
                </strong>{" "}
                by {v.changed_by} on {formatDate(v.changed_at)}
                {v.reason ? ` – ${v.reason}` : ""}
                <div className="muted">
                  {dialogueAttributes(vocabulary)
                    .map((a) => `${a.label}: ${valueLabel(vocabulary, a.key, v.data[a.key])}`)
                    .join(" · ")}
                </div>
              </li>
            ))}
          </ol>
        )}
      </Loaded>
    </>
  );
}
