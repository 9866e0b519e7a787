// "Search by photo" in a case: a probe photo (dropped or chosen), the faces found on it drawn over it (choose
// among several), possible matches side by side with the probe, what each face component contributed, and
// the record opened beside them.
import { type DragEvent, type FormEvent, useEffect, useMemo, useState } from "react";
import { call } from "../api";
import { getCase, getPerson, listFaceMethods, searchFaces } from "../client/sdk.gen";
import type { FaceResult, FaceSearchOut, PersonOut } from "../client/types.gen";
import { Link } from "../router";
import { ErrorMessage, Loading, PageTitle, useAsync } from "../ui";
import { labelOf, useVocabulary, valueLabel } from "../vocabulary";

const COMPONENTS: [string, string][] = [
  ["left_half", "Left half"],
  ["right_half", "Right half"],
  ["whole_face", "Whole face"],
  ["eyes", "Eyes"],
  ["nose", "Nose"],
  ["mouth", "Mouth"],
];

type Box = number[];

function ProbeWithFaces({ url, size, faces, chosen, onChoose }: {
  url: string;
  size: { width: number; height: number } | null;
  faces: Box[];
  chosen: number;
  onChoose: (index: number) => void;
}) {
  return (
    <figure className="face-probe">
      <div style={{ position: "relative", display: "inline-block" }}>
        <img src={url} alt="The probe photo" style={{ maxWidth: "100%", maxHeight: 360, display: "block" }} />
        {size && faces.length > 0 && (
          <svg viewBox={`0 0 ${size.width} ${size.height}`} preserveAspectRatio="none"
               style={{ position: "absolute", inset: 0, width: "100%", height: "100%" }} aria-label="Faces found">
            {faces.map((b, i) => (
              <rect key={i} x={b[0]} y={b[1]} width={b[2]} height={b[3]} fill="transparent"
                    stroke={i === chosen ? "#1a7f37" : "#d4a72c"} strokeWidth={Math.max(1.5, size.width / 150)}
                    style={{ cursor: faces.length > 1 ? "pointer" : "default" }} onClick={() => onChoose(i)}>
                <title>{i === chosen ? "The face searched with" : `Face ${i + 1}: search with this one`}</title>
              </rect>
            ))}
          </svg>
        )}
      </div>
      {faces.length > 1 && (
        <figcaption>
          {faces.length} faces found.{" "}
          {faces.map((_, i) => (
            <button key={i} type="button" className={i === chosen ? "primary" : ""} aria-pressed={i === chosen}
                    onClick={() => onChoose(i)}>
              Face {i + 1}
            </button>
          ))}
        </figcaption>
      )}
    </figure>
  );
}

function Contributions({ explanation }: { explanation: Record<string, unknown> }) {
  const parts = (explanation.components ?? {}) as Record<string, number | null>;
  const fusion = explanation.fusion as Record<string, unknown> | undefined;
  return (
    <table className="face-components">
      <caption className="sr-only">What each part of the face contributed</caption>
      <tbody>
        {COMPONENTS.map(([key, label]) => {
          const v = parts[key];
          return (
            <tr key={key}>
              <th scope="row">{label}</th>
              <td>
                {v === null || v === undefined ? (
                  <span className="muted">hidden on the probe</span>
                ) : (
                  <>
                    <meter min={0} max={1} value={v} /> {v.toFixed(2)}
                  </>
                )}
              </td>
            </tr>
          );
        })}
        {typeof parts.embedding_distance === "number" && (
          <tr>
            <th scope="row">Embedding distance</th>
            <td>{parts.embedding_distance.toFixed(3)} <span className="muted">(same person usually below 0.6)</span></td>
          </tr>
        )}
        {fusion && (
          <tr>
            <th scope="row">Fused</th>
            <td>
              face {Number(fusion.face_score).toFixed(2)}, description {Number(fusion.description_score).toFixed(2)} (
              {String(fusion.description_method)}, {String(fusion.witnesses)} witness(es))
            </td>
          </tr>
        )}
      </tbody>
    </table>
  );
}

function RecordPanel({ personId, onClose }: { personId: number; onClose: () => void }) {
  const { vocabulary } = useVocabulary();
  const record = useAsync(() => call(getPerson({ path: { person_id: personId } })), [personId]);
  const person = record.data as PersonOut | undefined;
  return (
    <aside className="card face-record" aria-label="Record">
      <h2>Record {person?.external_id ?? personId}</h2>
      <ErrorMessage error={record.error} />
      {person ? (
        <>
          <dl>
            {vocabulary.attributes.map((a) => (
              <div key={a.key}>
                <dt>{labelOf(vocabulary, a.key)}</dt>
                <dd>{valueLabel(vocabulary, a.key, (person as unknown as Record<string, unknown>)[a.key])}</dd>
              </div>
            ))}
          </dl>
          <div className="face-record-photos">
            {person.photos?.map((p) => <img key={p.id} src={p.url} alt={`Photo ${p.id} of ${person.external_id}`} height={140} />)}
          </div>
        </>
      ) : record.loading ? (
        <Loading what="the record" />
      ) : null}
      <button type="button" onClick={onClose}>Close the record</button>
    </aside>
  );
}

function ResultCard({ result, probeUrl, onOpen }: { result: FaceResult; probeUrl: string; onOpen: () => void }) {
  return (
    <li className="card face-result" data-testid="face-result">
      <div className="face-pair">
        <figure>
          <img src={probeUrl} alt="Probe" height={140} />
          <figcaption>Probe</figcaption>
        </figure>
        <figure>
          <img src={result.photo_url} alt={`Record photo of ${result.person.external_id}`} height={140} />
          <figcaption>Record photo {result.photo_id}</figcaption>
        </figure>
      </div>
      <div>
        <h3>
          {result.rank}. {result.person.external_id} <span className="muted">score {result.score.toFixed(3)}</span>
        </h3>
        <Contributions explanation={result.explanation} />
        <button type="button" onClick={onOpen}>Open the record</button>
      </div>
    </li>
  );
}

export function FaceSearchPage({ caseId }: { caseId: number }) {
  const theCase = useAsync(() => call(getCase({ path: { case_id: caseId } })), [caseId]);
  const methods = useAsync(() => call(listFaceMethods()), []);
  const [photo, setPhoto] = useState<File | null>(null);
  const [size, setSize] = useState<{ width: number; height: number } | null>(null);
  const [method, setMethod] = useState("");
  const [fuse, setFuse] = useState(false);
  const [answer, setAnswer] = useState<FaceSearchOut | null>(null);
  const [chosen, setChosen] = useState(0);
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const [open, setOpen] = useState<number | null>(null);
  const url = useMemo(() => (photo ? URL.createObjectURL(photo) : ""), [photo]);
  useEffect(() => () => { if (url) URL.revokeObjectURL(url); }, [url]);
  useEffect(() => {
    if (!url) return setSize(null);
    const image = new Image();
    image.onload = () => setSize({ width: image.naturalWidth, height: image.naturalHeight });
    image.src = url;
  }, [url]);

  const run = async (face?: number) => {
    if (!photo) return;
    setBusy(true);
    setError(null);
    try {
      const body = {
        photo,
        case_id: caseId,
        use_statements: fuse,
        ...(method ? { method } : {}),
        ...(face !== undefined ? { face } : {}),
      };
      const result = await call(searchFaces({ body }));
      setAnswer(result);
      setChosen(face ?? 0);
    } catch (err) {
      setAnswer(null);
      setError(err);
    } finally {
      setBusy(false);
    }
  };
  const submit = (event: FormEvent) => {
    event.preventDefault();
    void run();
  };
  const choose = (file: File | null | undefined) => {
    setPhoto(file ?? null);
    setAnswer(null);
    setError(null);
    setOpen(null);
  };
  const drop = (event: DragEvent) => {
    event.preventDefault();
    choose(event.dataTransfer.files?.[0]);
  };

  return (
    <section>
      <p className="crumbs">
        <Link href="/">Cases</Link> › <Link href={`/cases/${caseId}`}>{theCase.data?.reference ?? `Case ${caseId}`}</Link> ›
        Search by photo
      </p>
      <PageTitle>Search by photo</PageTitle>
      <p className="muted">
        The face on the photo is compared with the faces of the record photos. The probe may show only part of a face
        (one half, the eyes or the mouth covered, a small face). Results are possible matches for an investigator to
        check, not identifications.
      </p>
      <form onSubmit={submit} className="card" aria-label="Probe photo">
        <div className="dropzone" onDragOver={(e) => e.preventDefault()} onDrop={drop}
             style={{ border: "2px dashed var(--line)", padding: "1rem", borderRadius: 6 }}>
          <label>
            Photo (drop it here or choose it: JPEG, PNG or WebP)
            <input type="file" name="photo" accept="image/jpeg,image/png,image/webp"
                   onChange={(e) => choose(e.target.files?.[0])} />
          </label>
        </div>
        <label>
          Method
          <select value={method} onChange={(e) => setMethod(e.target.value)}>
            <option value="">The best (default)</option>
            {methods.data?.map((m) => (
              <option key={m.name} value={m.name} title={m.description}>{m.name}</option>
            ))}
          </select>
        </label>
        <label className="check">
          <input type="checkbox" checked={fuse} onChange={(e) => setFuse(e.target.checked)} /> Fuse with this case's
          witness statements
        </label>
        <button type="submit" className="primary" disabled={!photo || busy}>
          {busy ? "Searching…" : "Search possible matches"}
        </button>
      </form>
      <ErrorMessage error={error} title="The search did not run" />
      {photo && (
        <ProbeWithFaces url={url} size={size} faces={answer?.faces.map((f) => f.box) ?? []} chosen={chosen}
                        onChoose={(i) => void run(i)} />
      )}
      {answer && (
        <>
          <h2>Possible matches ({answer.results.length})</h2>
          <p className="muted">
            {answer.method} over {answer.gallery_photos} record photos
            {answer.probe_conditions.length ? `; on the probe: ${answer.probe_conditions.join(", ").replace(/_/g, " ")}` : ""}
            {answer.witnesses ? `; fused with ${answer.witnesses} description(s)` : ""}. {answer.disclaimer}
          </p>
          <div className="face-results-layout" style={{ display: "flex", gap: "1rem", alignItems: "flex-start" }}>
            <ol className="face-results" style={{ listStyle: "none", padding: 0, flex: 1 }}>
              {answer.results.map((r) => (
                <ResultCard key={r.person.id} result={r} probeUrl={url} onOpen={() => setOpen(r.person.id)} />
              ))}
            </ol>
            {open !== null && <RecordPanel personId={open} onClose={() => setOpen(null)} />}
          </div>
        </>
      )}
    </section>
  );
}
