// Training views: how witnesses described known persons; the learned search methods train on them.
import { type FormEvent, useState } from "react";
import { call } from "../api";
import { deleteView, importViews, listViews } from "../client/sdk.gen";
import { CsvImport } from "../CsvImport";
import { ErrorMessage, formatDate, Loading, Pager, PageTitle, TableWrap, useAsync } from "../ui";
import { dialogueAttributes, useVocabulary, valueLabel } from "../vocabulary";

const PAGE = 25;

export function ViewsPage() {
  const { vocabulary } = useVocabulary();
  const attributes = dialogueAttributes(vocabulary);
  const [person, setPerson] = useState("");
  const [condition, setCondition] = useState<"" | "viewed" | "forensic">("");
  const [applied, setApplied] = useState<{ person: string; condition: string }>({ person: "", condition: "" });
  const [offset, setOffset] = useState(0);
  const [importing, setImporting] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const views = useAsync(
    () =>
      call(
        listViews({
          query: {
            offset,
            limit: PAGE,
            ...(applied.person ? { person_external_id: applied.person } : {}),
            ...(applied.condition ? { condition: applied.condition as "viewed" | "forensic" } : {}),
          },
        }),
      ),
    [offset, applied],
  );
  const apply = (event: FormEvent) => {
    event.preventDefault();
    setOffset(0);
    setApplied({ person, condition });
  };
  const remove = async (id: number) => {
    setError(null);
    try {
      await call(deleteView({ path: { view_id: id } }));
      views.reload();
    } catch (err) {
      setError(err);
    }
  };
  const columns = ["person_external_id", ...vocabulary.csv_columns.filter((c) => c !== "external_id")];

  return (
    <section>
      <PageTitle
        actions={
          <button type="button" onClick={() => setImporting((i) => !i)} aria-expanded={importing}>
            Import CSV
          </button>
        }
      >
        Training views
      </PageTitle>
      <p className="muted">Descriptions of known persons given by witnesses; the learned search methods train on them at the next search.</p>
      {importing ? (
        <CsvImport
          id="views-import"
          title="Import training views"
          columns={columns}
          note="Optional columns: condition (viewed or forensic), witness. An empty cell is an unknown answer."
          run={(csv) => call(importViews({ body: csv }))}
          onImported={() => views.reload()}
        />
      ) : null}
      <form className="filters card" onSubmit={apply} aria-label="Filter training views">
        <label>
          Person (external id)
          <input value={person} onChange={(e) => setPerson(e.target.value)} maxLength={64} />
        </label>
        <label>
          Condition
          <select value={condition} onChange={(e) => setCondition(e.target.value as typeof condition)}>
            <option value="">any</option>
            <option value="viewed">viewed</option>
            <option value="forensic">forensic</option>
          </select>
        </label>
        <div className="buttons">
          <button type="submit" className="primary">
            Filter
          </button>
        </div>
      </form>
      <ErrorMessage error={views.error ?? error} />
      {views.loading && !views.data ? <Loading what="training views" /> : null}
      {views.data ? (
        <>
          <TableWrap label="Training views">
            <table>
              <caption className="sr-only">Training views</caption>
              <thead>
                <tr>
                  <th scope="col">Person</th>
                  <th scope="col">Condition</th>
                  <th scope="col">Witness</th>
                  {attributes.map((a) => (
                    <th scope="col" key={a.key}>
                      {a.label}
                    </th>
                  ))}
                  <th scope="col">Added</th>
                  <th scope="col">
                    <span className="sr-only">Actions</span>
                  </th>
                </tr>
              </thead>
              <tbody>
                {views.data.items.map((v) => (
                  <tr key={v.id}>
                    <th scope="row">{v.person_external_id}</th>
                    <td>{v.condition}</td>
                    <td>{v.witness}</td>
                    {attributes.map((a) => (
                      <td key={a.key}>{valueLabel(vocabulary, a.key, v.description[a.key])}</td>
                    ))}
                    <td>{formatDate(v.created_at)}</td>
                    <td>
                      <button type="button" onClick={() => void remove(v.id)} aria-label={`Delete view ${v.id} of ${v.person_external_id}`}>
                        Delete
                      </button>
                    </td>
                  </tr>
                ))}
              </tbody>
            </table>
          </TableWrap>
          {views.data.items.length === 0 ? <p>No training view matches.</p> : null}
          <Pager offset={offset} limit={PAGE} total={views.data.total} onChange={setOffset} label="Pages of training views" />
        </>
      ) : null}
    </section>
  );
}
