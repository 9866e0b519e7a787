// A sketch job: progress while the simulated NAO arm draws, then the composite, the drawing, its
// figures and the recorded 3-D view.
import { useEffect, useState } from "react";
import { call } from "../api";
import { getCase } from "../client/sdk.gen";
import { cancelSketch, getSketch, type SketchOut, sketchFile } from "../sketches";
import { Link } from "../router";
import { ErrorMessage, formatDate, Loading, PageTitle, TableWrap, useAsync } from "../ui";

/** The job's state in words: one status, and while it runs the stage it is at ("done done" no more). */
const STATUS_WORDS: Record<string, string> = {
  queued: "Waiting for a worker",
  running: "Drawing",
  done: "Done",
  failed: "Failed",
  cancelled: "Cancelled",
};
const STAGE_WORDS: Record<string, string> = {
  queued: "",
  starting: "starting",
  strokes: "building the strokes",
  planning: "planning the pen's path",
  simulating: "simulating the arm drawing",
  outputs: "writing the drawing",
  "3-D view": "recording the 3-D view",
  retrying: "waiting to try again",
  requeued: "waiting to try again",
};

export function statusLine(job: Pick<SketchOut, "status" | "stage">): string {
  const status = STATUS_WORDS[job.status] ?? job.status;
  const active = job.status === "queued" || job.status === "running";
  const stage = job.stage && active && job.stage !== job.status ? STAGE_WORDS[job.stage] ?? job.stage : "";
  return stage ? `${status}: ${stage}` : status;
}

// Twice a second while it runs: a job takes a few seconds, and the bar should move as the worker writes it.
const POLL_MS = 500;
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

  const caseId = job?.case_id ?? null;
  const theCase = useAsync(() => (caseId ? call(getCase({ path: { case_id: caseId } })) : Promise.resolve(null)), [caseId]);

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
            › <Link href={`/cases/${job.case_id}`}>{theCase.data?.reference ?? "the case"}</Link>
          </>
        ) : null}{" "}
        › sketch {String(job.id)}
      </p>
      <PageTitle>{`Sketch ${job.id}`}</PageTitle>
      <div className="card sketch-status">
        <p>
          <span className={`badge ${job.status}`} data-status={job.status}>
            {statusLine(job)}
          </span>{" "}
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
                  What the arm drew{has("drawing.png") ? " (cropped to the ink)" : " (the whole board, true to scale)"}; a pen shows the skin tone by hatching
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
          {has("scene.html") ? (
            <>
              <h2>3-D view of the arm drawing</h2>
              <p className="muted">
                {replayNote(job.metrics)}
              </p>
              <iframe className="scene" src={sketchFile(job.id, "scene.html")} title="Recorded 3-D view of the simulated NAO arm drawing the sketch (play button and time slider inside)" />
            </>
          ) : null}
          <Metrics metrics={job.metrics} />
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

function replayNote(metrics?: Record<string, unknown>): string {
  const speed = Number(metrics?.replay_speed);
  const drawn = Number(metrics?.draw_time_s);
  const took = Number.isFinite(drawn) ? ` (the arm took ${Math.round(drawn)} s to draw it)` : "";
  return Number.isFinite(speed) && speed > 1
    ? `Played back ${speed}× faster than the arm drew${took}; the time slider reaches every moment.`
    : `Played back in real time${took}.`;
}

/** The figures of the drawing: the seven that say how well it went, the rest (robotics detail) folded away. */
function Metrics({ metrics }: { metrics?: Record<string, unknown> }) {
  if (!metrics || !Object.keys(metrics).length) return null;
  const keys = Object.keys(metrics).sort((a, b) => rank(a) - rank(b));
  const main = keys.filter((k) => CONTRACT_FIRST.includes(k));
  const simple = keys.filter((k) => !main.includes(k) && (typeof metrics[k] !== "object" || metrics[k] === null));
  const nested = keys.filter((k) => !main.includes(k) && !simple.includes(k));
  return (
    <div className="card">
      <h2>Figures</h2>
      <TableWrap label="Figures of the drawing">
        <table className="metrics">
          <caption className="sr-only">Figures of the simulated drawing</caption>
          <tbody>
            <MetricRows keys={main} metrics={metrics} />
          </tbody>
        </table>
      </TableWrap>
      {simple.length || nested.length ? (
        <details className="more-figures">
          <summary>Details: {simple.length + nested.length} more figures of the simulation</summary>
          <table className="metrics">
            <caption className="sr-only">More figures of the simulated drawing</caption>
            <tbody>
              <MetricRows keys={simple} metrics={metrics} />
            </tbody>
          </table>
          {nested.map((k) => (
            <details key={k}>
              <summary>{k.replace(/_/g, " ")}</summary>
              <Nested value={metrics[k]} />
            </details>
          ))}
        </details>
      ) : null}
    </div>
  );
}

function MetricRows({ keys, metrics }: { keys: string[]; metrics: Record<string, unknown> }) {
  return (
    <>
      {keys.map((k) => (
        <tr key={k}>
          <th scope="row">{k.replace(/_/g, " ")}</th>
          <td>{metricText(k, metrics[k])}</td>
        </tr>
      ))}
    </>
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
