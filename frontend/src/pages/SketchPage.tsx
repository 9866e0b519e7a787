// A sketch job: progress while the simulated NAO arm draws, then the composite, the drawing, its
// figures and the recorded 3-D view.
import { useEffect, useState } from "react";
import { cancelSketch, getSketch, type SketchOut, sketchFile } from "../sketches";
import { Link } from "../router";
import { ErrorMessage, formatDate, Loading, PageTitle, TableWrap } from "../ui";

const POLL_MS = 1000;
const UNITS: Record<string, string> = { mm: "mm", _s: "s", _deg: "°", _rad: "rad" };

function unitOf(key: string): string {
  for (const [suffix, unit] of Object.entries(UNITS)) if (key.endsWith(suffix)) return ` ${unit}`;
  return "";
}

export function SketchPage({ sketchId }: { sketchId: string }) {
  const [job, setJob] = useState<SketchOut | null>(null);
  const [error, setError] = useState<unknown>(null);
  const [cancelling, setCancelling] = useState(false);

  useEffect(() => {
    let live = true;
    let timer: number | undefined;
    const poll = async () => {
      try {
        const next = await getSketch(Number(sketchId));
        if (!live) return;
        setJob(next);
        setError(null);
        if (next.status === "queued" || next.status === "running") timer = window.setTimeout(poll, POLL_MS);
      } catch (err) {
        if (!live) return;
        setError(err);
        timer = window.setTimeout(poll, POLL_MS * 5);
      }
    };
    void poll();
    return () => {
      live = false;
      window.clearTimeout(timer);
    };
  }, [sketchId]);

  if (!job) return error ? <ErrorMessage error={error} title="The sketch could not be read" /> : <Loading what="the sketch" />;

  const active = job.status === "queued" || job.status === "running";
  const files = new Set(job.files ?? []);
  const has = (name: string) => files.size === 0 ? job.status === "done" : files.has(name);
  const cancel = async () => {
    setCancelling(true);
    try {
      setJob(await cancelSketch(job.id));
    } catch (err) {
      setError(err);
    } finally {
      setCancelling(false);
    }
  };

  return (
    <section className="sketch">
      <p className="crumbs">
        <Link href="/">Cases</Link>
        {job.case_id ? (
          <>
            {" "}
            › <Link href={`/cases/${job.case_id}`}>case {job.case_id}</Link>
          </>
        ) : null}{" "}
        › sketch {String(job.id)}
      </p>
      <PageTitle>{`Sketch ${job.id}`}</PageTitle>
      <div className="card sketch-status">
        <p>
          <span className={`badge ${job.status}`}>{job.status}</span> {job.stage ? <span>{job.stage}</span> : null}{" "}
          {job.created_at ? <span className="muted">started {formatDate(job.created_at)}</span> : null}
        </p>
        <p className="muted">
          {job.kind === "photo" ? "Drawn from an uploaded photo." : job.statement_id ? `Drawn from statement ${job.statement_id}.` : "Drawn from a description."}
          {job.attempts && job.attempts > 1 ? ` Attempt ${job.attempts}.` : ""}
        </p>
        {active ? (
          <label className="progress">
            Progress {Math.round((job.progress ?? 0) * 100)}%
            <progress max={1} value={job.progress ?? 0} />
          </label>
        ) : null}
        {active ? (
          <button type="button" onClick={cancel} disabled={cancelling}>
            {cancelling ? "Cancelling…" : "Cancel the sketch"}
          </button>
        ) : null}
        {job.status === "failed" ? (
          <p className="error" role="alert">
            The sketch failed: {job.error || "no reason given"}
          </p>
        ) : null}
        {job.status === "cancelled" ? <p>The sketch was cancelled.</p> : null}
        <ErrorMessage error={error} />
      </div>
      {job.status === "done" ? (
        <>
          <div className="sketch-pictures">
            {has("composite.svg") ? (
              <figure className="card">
                <img src={sketchFile(job.id, "composite.svg")} alt="Composite sketch built from the chosen prototypes" width={300} height={390} />
                <figcaption>Composite (the chosen prototypes)</figcaption>
              </figure>
            ) : null}
            {has("drawing.png") || has("drawing.svg") ? (
              <figure className="card">
                <img
                  src={sketchFile(job.id, has("drawing.png") ? "drawing.png" : "drawing.svg")}
                  alt="The drawing the simulated NAO arm made with its pen"
                  width={300}
                  height={390}
                />
                <figcaption>
                  What the arm drew{has("drawing.png") ? " (cropped to the ink)" : " (the whole board, true to scale)"}
                </figcaption>
              </figure>
            ) : null}
            {has("strokes.svg") ? (
              <figure className="card">
                <img src={sketchFile(job.id, "strokes.svg")} alt="The planned pen strokes, in drawing order" width={300} height={390} />
                <figcaption>Planned strokes</figcaption>
              </figure>
            ) : null}
          </div>
          <Metrics metrics={job.metrics} />
          {has("scene.html") ? (
            <>
              <h2>3-D view of the arm drawing</h2>
              <iframe className="scene" src={sketchFile(job.id, "scene.html")} title="Recorded 3-D view of the simulated NAO arm drawing the sketch (play button and time slider inside)" />
            </>
          ) : null}
          <h2>Files</h2>
          <ul className="files">
            {["trajectory.json", "drawing.png", "drawing.svg", "composite.svg", "strokes.svg"].filter(has).map((name) => (
              <li key={name}>
                <a href={sketchFile(job.id, name)} download>
                  {name}
                </a>
                {name === "trajectory.json" ? <span className="muted"> – joint names, times and angles for NAOqi ALMotion.angleInterpolation</span> : null}
              </li>
            ))}
          </ul>
        </>
      ) : null}
    </section>
  );
}

const CONTRACT_FIRST = ["strokes", "pen_down_mm", "pen_up_mm", "ik_max_error_mm", "trace_mean_error_mm", "trace_max_error_mm", "draw_time_s"];

function Metrics({ metrics }: { metrics?: Record<string, unknown> }) {
  if (!metrics || !Object.keys(metrics).length) return null;
  const keys = Object.keys(metrics).sort((a, b) => rank(a) - rank(b));
  const simple = keys.filter((k) => typeof metrics[k] !== "object" || metrics[k] === null);
  const nested = keys.filter((k) => !simple.includes(k));
  return (
    <div className="card">
      <h2>Figures</h2>
      <TableWrap label="Figures of the drawing">
        <table className="metrics">
          <caption className="sr-only">Figures of the simulated drawing</caption>
          <tbody>
            {simple.map((k) => (
              <tr key={k}>
                <th scope="row">{k.replace(/_/g, " ")}</th>
                <td>{metricText(k, metrics[k])}</td>
              </tr>
            ))}
          </tbody>
        </table>
      </TableWrap>
      {nested.map((k) => (
        <details key={k}>
          <summary>{k.replace(/_/g, " ")}</summary>
          <Nested value={metrics[k]} />
        </details>
      ))}
    </div>
  );
}

function rank(key: string): number {
  const i = CONTRACT_FIRST.indexOf(key);
  return i < 0 ? CONTRACT_FIRST.length : i;
}

function metricText(key: string, v: unknown): string {
  if (typeof v === "number") return `${Number.isInteger(v) ? v : v.toFixed(2)}${unitOf(key)}`;
  if (v === null || v === undefined) return "–";
  return String(v);
}

function Nested({ value }: { value: unknown }) {
  if (value === null || typeof value !== "object") return <span>{String(value)}</span>;
  const entries = Object.entries(value as Record<string, unknown>);
  if (!entries.length) return <span className="muted">none</span>;
  return (
    <dl className="details">
      {entries.map(([k, v]) => (
        <div key={k}>
          <dt>{k.replace(/_/g, " ")}</dt>
          <dd>{typeof v === "object" && v !== null ? <Nested value={v} /> : metricText(k, v)}</dd>
        </div>
      ))}
    </dl>
  );
}
