// The symbolic criminal database: browse and filter records; analysts create, import and export. A
// record's own page (RecordPage) is where it is read in full, edited, deleted and restored.
import { type FormEvent, useState } from "react";
import { call } from "../api";
import type { PersonOut } from "../client/types.gen";
import { addPersonPhoto, createPerson, importPersons, listPersons, updatePerson } from "../client/sdk.gen";
import { CsvImport } from "../CsvImport";
import { useSession } from "../session";
import { Link } from "../router";
import { DataTable, ErrorMessage, FilterForm, FormButtons, formatDate, Loaded, Pager, PageTitle, ToggleButton, useAsync, useFilters } from "../ui";
import { type Attribute, dialogueAttributes, useVocabulary, valueLabel, wordsFor } from "../vocabulary";

const PAGE = 25;
type Filters = Record<string, string>;

export function RecordsPage() {
  const { can } = useSession();
  const { vocabulary } = useVocabulary();
  const attributes = dialogueAttributes(vocabulary);
  const coded = attributes.filter((a) => a.kind !== "interval");
  const { filters, set, applied, offset, setOffset, apply, clear } = useFilters<Filters>();
  const [sort, setSort] = useState("external_id");
  const [includeDeleted, setIncludeDeleted] = useState(false);
  const [panel, setPanel] = useState<"none" | "new" | "import">("none");

  const page = useAsync(() => {
    const query: Record<string, unknown> = { offset, limit: PAGE, sort, include_deleted: includeDeleted };
    for (const [k, v] of Object.entries(applied)) if (v) query[k] = /^-?\d+(\.\d+)?$/.test(v) ? Number(v) : v;
    return call(listPersons({ query: query as never }));
  }, [applied, offset, sort, includeDeleted]);
  const toggle = (which: "new" | "import") => (open: boolean) => setPanel(open ? which : "none");

  return (
    <section>
      <PageTitle
        actions={
          can("analyst") ? (
            <>
              <ToggleButton open={panel === "new"} onToggle={toggle("new")}>
                New record
              </ToggleButton>
              <ToggleButton open={panel === "import"} onToggle={toggle("import")}>
                Import CSV
              </ToggleButton>
              <a className="button" href="/api/persons/export" download="persons.csv">
                Export CSV
              </a>
            </>
          ) : null
        }
      >
        Records
      </PageTitle>
      <p className="muted">The symbolic database of known persons that searches rank.</p>
      {panel === "new" ? (
        <RecordForm
          title="New record"
          onCancel={() => setPanel("none")}
          onSaved={() => {
            setPanel("none");
            page.reload();
          }}
        />
      ) : null}
      {panel === "import" ? (
        <CsvImport
          id="persons-import"
          title="Import records"
          columns={vocabulary.csv_columns}
          note="One record per row; an empty cell is an unknown value. A file with any bad row imports nothing."
          run={(csv) => call(importPersons({ body: csv }))}
          onImported={() => page.reload()}
        />
      ) : null}

      <FilterForm label="Filter records" onFilter={apply} onClear={clear}>
        <label>
          External id contains
          <input value={filters.search ?? ""} onChange={(e) => set("search", e.target.value)} maxLength={64} />
        </label>
        <label>
          Age from
          <input type="number" min={0} max={150} value={filters.age_min ?? ""} onChange={(e) => set("age_min", e.target.value)} />
        </label>
        <label>
          Age to
          <input type="number" min={0} max={150} value={filters.age_max ?? ""} onChange={(e) => set("age_max", e.target.value)} />
        </label>
        <label>
          Height from (cm)
          <input type="number" min={0} max={300} value={filters.height_min ?? ""} onChange={(e) => set("height_min", e.target.value)} />
        </label>
        <label>
          Height to (cm)
          <input type="number" min={0} max={300} value={filters.height_max ?? ""} onChange={(e) => set("height_max", e.target.value)} />
        </label>
        {coded.map((a) => (
          <label key={a.key}>
            {a.label}
            <ValueSelect attribute={a} empty="any" value={filters[a.key] ?? ""} onChange={(v) => set(a.key, v)} />
          </label>
        ))}
        <label>
          Sort by
          <select value={sort} onChange={(e) => setSort(e.target.value)}>
            <option value="external_id">external id</option>
            <option value="-updated_at">last changed</option>
            <option value="age">age, youngest first</option>
            <option value="-age">age, oldest first</option>
          </select>
        </label>
        {can("analyst") ? (
          <label className="check">
            <input type="checkbox" checked={includeDeleted} onChange={(e) => setIncludeDeleted(e.target.checked)} />
            include deleted records
          </label>
        ) : null}
      </FilterForm>

      <Loaded state={page} what="records">
        {(data) => (
          <>
            <DataTable
              label="Records"
              caption={`Records, page ${Math.floor(offset / PAGE) + 1}`}
              className="records"
              columns={["External id", ...attributes.map((a) => a.label), "Photo", "Changed"]}
            >
              {data.items.map((p) => (
                <RecordRow key={p.id} person={p} attributes={attributes} />
              ))}
            </DataTable>
            {data.items.length === 0 ? <p>No record matches these filters.</p> : null}
            <Pager offset={offset} limit={PAGE} total={data.total} onChange={setOffset} label="Pages of records" />
          </>
        )}
      </Loaded>
    </section>
  );
}

/** A coded attribute's values ("3: Round"), after an empty choice that reads `empty`. */
function ValueSelect({ attribute, empty, value, onChange }: { attribute: Attribute; empty: string; value: string; onChange: (value: string) => void }) {
  return (
    <select value={value} onChange={(e) => onChange(e.target.value)}>
      <option value="">{empty}</option>
      {attribute.values.map((v) => (
        <option key={String(v.code)} value={String(v.code)}>
          {typeof v.code === "number" ? `${v.code}: ` : ""}
          {wordsFor(attribute.key, v.code, v.label)}
        </option>
      ))}
    </select>
  );
}

/** One record's row: its id links to the record's page, where it is edited, deleted and explained. */
function RecordRow({ person, attributes }: { person: PersonOut; attributes: Attribute[] }) {
  const { vocabulary } = useVocabulary();
  const deleted = !!person.deleted_at;
  const record = person as unknown as Record<string, unknown>;
  return (
    <tr className={deleted ? "deleted" : ""}>
      <th scope="row">
        <Link href={`/records/${person.id}`}>{person.external_id}</Link>
        {deleted ? <span className="badge failed">deleted</span> : null}
      </th>
      {attributes.map((a) => (
        <td key={a.key}>{valueLabel(vocabulary, a.key, record[a.key])}</td>
      ))}
      <td>
        {person.photos?.length ? (
          <img src={person.photos[0].url} alt={`Photo of ${person.external_id}`} width={40} height={52} className="thumb" />
        ) : (
          <span className="muted">none</span>
        )}
      </td>
      <td>{formatDate(person.updated_at)}</td>
    </tr>
  );
}

export function RecordForm({ title, person, onCancel, onSaved }: { title: string; person?: PersonOut; onCancel: () => void; onSaved: () => void }) {
  const { vocabulary } = useVocabulary();
  const attributes = dialogueAttributes(vocabulary);
  const start: Record<string, string> = {};
  const record = (person ?? {}) as Record<string, unknown>;
  for (const a of attributes) start[a.key] = record[a.key] === null || record[a.key] === undefined ? "" : String(record[a.key]);
  const [values, setValues] = useState(start);
  const [externalId, setExternalId] = useState(person?.external_id ?? "");
  const [notes, setNotes] = useState(person?.notes ?? "");
  const [reason, setReason] = useState("");
  const [photo, setPhoto] = useState<File | null>(null);
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);

  const parse = (a: Attribute, raw: string): unknown => {
    if (raw === "") return null;
    if (a.kind === "interval") return Number(raw);
    const v = a.values.find((x) => String(x.code) === raw);
    return v ? v.code : raw;
  };

  const submit = async (event: FormEvent) => {
    event.preventDefault();
    setBusy(true);
    setError(null);
    try {
      const body: Record<string, unknown> = {};
      for (const a of attributes) if (!person || values[a.key] !== start[a.key]) body[a.key] = parse(a, values[a.key]);
      let saved: PersonOut;
      if (person) {
        if (notes !== person.notes) body.notes = notes;
        saved = await call(updatePerson({ path: { person_id: person.id }, body: { ...body, reason } as never }));
      } else {
        saved = await call(createPerson({ body: { ...body, external_id: externalId, notes } as never }));
      }
      if (photo) await call(addPersonPhoto({ path: { person_id: saved.id }, body: { photo } }));
      onSaved();
    } catch (err) {
      setError(err);
      setBusy(false);
    }
  };

  return (
    <form className="card form-grid" onSubmit={submit} aria-label={title}>
      <h2 className="wide">{title}</h2>
      {!person ? (
        <label>
          External id
          <input value={externalId} onChange={(e) => setExternalId(e.target.value)} required maxLength={64} autoFocus />
        </label>
      ) : null}
      {attributes.map((a) => (
        <label key={a.key}>
          {a.label}
          {a.kind === "interval" ? (
            <input
              type="number"
              min={a.minimum ?? undefined}
              max={a.maximum ?? undefined}
              step={a.unit === "years" ? 1 : 0.1}
              value={values[a.key]}
              onChange={(e) => setValues({ ...values, [a.key]: e.target.value })}
              aria-describedby={`${a.key}-unit`}
            />
          ) : (
            <ValueSelect attribute={a} empty="unknown" value={values[a.key]} onChange={(v) => setValues({ ...values, [a.key]: v })} />
          )}
          {a.unit ? <small id={`${a.key}-unit`}>{a.unit}</small> : null}
        </label>
      ))}
      <label className="wide">
        Notes
        <textarea rows={2} value={notes} onChange={(e) => setNotes(e.target.value)} maxLength={10000} />
      </label>
      <label>
        Add a photo
        <input type="file" accept="image/jpeg,image/png,image/webp" onChange={(e) => setPhoto(e.target.files?.[0] ?? null)} />
      </label>
      {person ? (
        <label>
          Reason for the change (kept in the history)
          <input value={reason} onChange={(e) => setReason(e.target.value)} maxLength={2000} />
        </label>
      ) : null}
      <ErrorMessage error={error} title="The record was not saved" />
      <FormButtons submit={busy ? "Saving…" : "Save"} busy={busy} onCancel={onCancel} />
    </form>
  );
}
