// Training views: how witnesses described known persons; the learned search methods train on them.
import { useState } from "react";
import { call } from "../api";
import { deleteView, importViews, listViews } from "../client/sdk.gen";
import type { ViewCreate } from "../client/types.gen";
import { CsvImport } from "../CsvImport";
import { Link } from "../router";
import { DataTable, FilterForm, Loaded, Pager, PageTitle, ToggleButton, useAsync, useFilters } from "../ui";
import { dialogueAttributes, useVocabulary, valueLabel } from "../vocabulary";

const PAGE = 25;

type Condition = NonNullable<ViewCreate["condition"]>;
type Filters = { person: string; condition: Condition | "" };

export function ViewsPage() {
  const { vocabulary } = useVocabulary();
  const attributes = dialogueAttributes(vocabulary);
  const { filters, set, applied, offset, setOffset, apply } = useFilters<Filters>();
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
            ...(applied.condition ? { condition: applied.condition } : {}),
          },
        }),
      ),
    [offset, applied],
  );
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
          <ToggleButton open={importing} onToggle={setImporting}>
            Import CSV
          </ToggleButton>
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
      <FilterForm label="Filter training views" onFilter={apply}>
        <label>
          Person (external id)
          <input value={filters.person ?? ""} onChange={(e) => set("person", e.target.value)} maxLength={64} />
        </label>
        <label>
          Condition
          <select value={filters.condition ?? ""} onChange={(e) => set("condition", e.target.value)}>
            <option value="">any</option>
            <option value="viewed">viewed</option>
            <option value="forensic">forensic</option>
          </select>
        </label>
      </FilterForm>
      <Loaded state={views} what="training views" error={error}>
        {(data) => (
          <>
            <DataTable
              label="Training views"
              caption="Training views"
              className="views"
              columns={["Person", "Witness, condition", ...attributes.map((a) => a.label), "Added", <span className="sr-only">Actions</span>]}
            >
              {data.items.map((v) => (
                <tr key={v.id}>
                  <th scope="row">
                    <Link href={`/records/${v.person_id}`}>{v.person_external_id}</Link>
                  </th>
                  <td>
                    {v.witness || <span className="muted">unnamed</span>}
                    <br />
                    <small className="muted">{v.condition}</small>
                  </td>
                  {attributes.map((a) => (
                    <td key={a.key}>{valueLabel(vocabulary, a.key, v.description[a.key])}</td>
                  ))}
                  <td>{new Date(v.created_at).toLocaleDateString()}</td>
                  <td>
                    <button type="button" onClick={() => void remove(v.id)} aria-label={`Delete view ${v.id} of ${v.person_external_id}`}>
                      Delete
                    </button>
                  </td>
                </tr>
              ))}
            </DataTable>
            {data.items.length === 0 ? <p>No training view matches.</p> : null}
            <Pager offset={offset} limit={PAGE} total={data.total} onChange={setOffset} label="Pages of training views" />
          </>
        )}
      </Loaded>
    </section>
  );
}
