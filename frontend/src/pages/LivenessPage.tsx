// Is a live person in front of the camera? (thesis chapter 6.2) The server draws the actions, this page asks
// for them one by one (a picture and the robot's voice), records the camera and uploads the recording; the
// DECISION is the server's, from its own analysis of the frames. The face box on the preview is a guide only.
import { useEffect, useRef, useState } from "react";
import { call } from "../api";
import type { ChallengeOut, VerdictOut } from "../client/types.gen";
import { answerLivenessChallenge, createLivenessChallenge, previewLivenessFace } from "../client/sdk.gen";
import { Robot } from "../dialogue/Robot";
import { Link, navigate } from "../router";
import { ErrorMessage, PageTitle } from "../ui";

type Action = ChallengeOut["actions"][number];

// The recording's schedule: a countdown before it starts, a neutral lead, then one slot per action.
export const COUNTDOWN_S = 3;
export const LEAD_S = 1;
export const SLOT_S = 3;
export const TAIL_S = 0.5;
const PREVIEW_EVERY_MS = 1000;
const PREVIEW_WIDTH = 320;

const PROMPTS: Record<Action, string> = {
  blink: "Blink once.",
  open_mouth: "Open your mouth wide, then close it.",
  turn_left: "Turn your head to your left, then back to the camera.",
  turn_right: "Turn your head to your right, then back to the camera.",
};
const NAMES: Record<Action, string> = {
  blink: "Blink",
  open_mouth: "Open your mouth",
  turn_left: "Turn to your left",
  turn_right: "Turn to your right",
};

type Phase =
  | { kind: "intro" }
  | { kind: "camera" }
  | { kind: "no-camera"; why: "refused" | "absent" | "busy"; message: string }
  | { kind: "countdown"; left: number }
  | { kind: "recording"; index: number }
  | { kind: "sending" }
  | { kind: "done"; verdict: VerdictOut }
  | { kind: "failed"; error: unknown };

type Box = { x: number; y: number; w: number; h: number; of: number } | null;

const sleep = (s: number) => new Promise<void>((resolve) => window.setTimeout(resolve, s * 1000));

function recorderType(): string | undefined {
  if (typeof MediaRecorder === "undefined") return undefined;
  return ["video/webm;codecs=vp8", "video/webm;codecs=vp9", "video/webm", "video/mp4"].find((t) => MediaRecorder.isTypeSupported(t));
}

function cameraProblem(error: unknown): Phase {
  const name = error instanceof DOMException ? error.name : "";
  if (name === "NotAllowedError" || name === "SecurityError")
    return { kind: "no-camera", why: "refused", message: "The camera was refused, so the check cannot be done now." };
  if (name === "NotReadableError" || name === "AbortError")
    return { kind: "no-camera", why: "busy", message: "The camera is in use by another program, or could not be started." };
  return { kind: "no-camera", why: "absent", message: "No camera was found on this device." };
}

export function LivenessPage({ personId, caseId }: { personId?: number; caseId?: number }) {
  const [phase, setPhase] = useState<Phase>({ kind: "intro" });
  const [challenge, setChallenge] = useState<ChallengeOut | null>(null);
  const [box, setBox] = useState<Box>(null);
  const video = useRef<HTMLVideoElement>(null);
  const overlay = useRef<HTMLCanvasElement>(null);
  const stream = useRef<MediaStream | null>(null);
  const cancelled = useRef(false);
  const previewTimer = useRef<number | undefined>(undefined);

  const stopCamera = () => {
    window.clearInterval(previewTimer.current);
    stream.current?.getTracks().forEach((t) => t.stop());
    stream.current = null;
  };
  useEffect(() => {
    cancelled.current = false;
    return () => {
      cancelled.current = true;
      stopCamera();
    };
  }, []);

  // The face box, drawn over the (mirrored) preview in the preview's own pixels.
  useEffect(() => {
    const canvas = overlay.current;
    const v = video.current;
    if (!canvas || !v) return;
    canvas.width = v.videoWidth || 640;
    canvas.height = v.videoHeight || 360;
    const g = canvas.getContext("2d");
    if (!g) return;
    g.clearRect(0, 0, canvas.width, canvas.height);
    if (!box) return;
    const k = canvas.width / box.of;
    g.strokeStyle = "#2f7d6d";
    g.lineWidth = 4;
    g.strokeRect(box.x * k, box.y * k, box.w * k, box.h * k);
  }, [box]);

  const previewLoop = (id: string) => {
    const still = document.createElement("canvas");
    let busy = false;
    previewTimer.current = window.setInterval(() => {
      const v = video.current;
      if (busy || !v || !v.videoWidth) return;
      busy = true;
      still.width = PREVIEW_WIDTH;
      still.height = Math.round((PREVIEW_WIDTH * v.videoHeight) / v.videoWidth);
      still.getContext("2d")?.drawImage(v, 0, 0, still.width, still.height);
      still.toBlob(async (blob) => {
        try {
          if (!blob) return;
          const found = await call(previewLivenessFace({ path: { challenge_id: id }, body: { frame: blob } }));
          if (!cancelled.current)
            setBox(found.box ? { x: found.box[0], y: found.box[1], w: found.box[2], h: found.box[3], of: found.width } : null);
        } catch {
          // The box is a guide only: a missed preview changes nothing.
        } finally {
          busy = false;
        }
      }, "image/jpeg", 0.8);
    }, PREVIEW_EVERY_MS);
  };

  const run = async () => {
    setPhase({ kind: "camera" });
    setBox(null);
    if (!navigator.mediaDevices?.getUserMedia || typeof MediaRecorder === "undefined") {
      setPhase({ kind: "no-camera", why: "absent", message: "This browser gives no access to a camera (or cannot record one)." });
      return;
    }
    let media: MediaStream;
    try {
      media = await navigator.mediaDevices.getUserMedia({ video: { width: { ideal: 640 }, height: { ideal: 360 }, facingMode: "user" }, audio: false });
    } catch (error) {
      setPhase(cameraProblem(error));
      return;
    }
    if (cancelled.current) return media.getTracks().forEach((t) => t.stop());
    stream.current = media;
    try {
      // the challenge is asked for while the camera starts: its clock runs from the issue
      const issuing = call(createLivenessChallenge({ body: personId ? { person_id: personId } : {} }));
      if (video.current) {
        video.current.srcObject = media;
        await video.current.play().catch(() => undefined);
      }
      const issued = await issuing;
      setChallenge(issued);
      previewLoop(issued.id);
      for (let left = COUNTDOWN_S; left > 0; left--) {
        setPhase({ kind: "countdown", left });
        await sleep(1);
        if (cancelled.current) return;
      }
      const type = recorderType();
      const recorder = new MediaRecorder(media, type ? { mimeType: type } : undefined);
      const chunks: Blob[] = [];
      recorder.ondataavailable = (e) => e.data.size && chunks.push(e.data);
      const stopped = new Promise<void>((resolve) => (recorder.onstop = () => resolve()));
      recorder.start(500);
      await sleep(LEAD_S);
      for (let i = 0; i < issued.actions.length; i++) {
        setPhase({ kind: "recording", index: i });
        await sleep(SLOT_S);
        if (cancelled.current) return recorder.stop();
      }
      await sleep(TAIL_S);
      recorder.stop();
      await stopped;
      stopCamera();
      setPhase({ kind: "sending" });
      const blob = new Blob(chunks, { type: recorder.mimeType || type || "video/webm" });
      const verdict = await call(answerLivenessChallenge({ path: { challenge_id: issued.id }, body: { video: blob } }));
      if (!cancelled.current) setPhase({ kind: "done", verdict });
    } catch (error) {
      stopCamera();
      if (!cancelled.current) setPhase({ kind: "failed", error });
    }
  };

  const later = () => navigate(caseId ? `/cases/${caseId}` : "/records");
  const here = window.location.pathname + window.location.search;
  const showCamera = phase.kind === "camera" || phase.kind === "countdown" || phase.kind === "recording";
  const action = phase.kind === "recording" && challenge ? challenge.actions[phase.index] : null;
  const says =
    phase.kind === "countdown"
      ? `Look at the camera. We start in ${phase.left}.`
      : action
        ? PROMPTS[action]
        : phase.kind === "sending"
          ? "Thank you. The service is checking the recording."
          : "Look at the camera and do what I ask, one action at a time.";

  return (
    <section className="liveness">
      <PageTitle>Liveness check</PageTitle>
      <p className="muted">
        {caseId ? <><Link href={`/cases/${caseId}`}>Back to the case</Link> · </> : null}
        {personId ? <>Compared with record {personId} · </> : null}
        The person follows a few actions the service chooses; the service decides from the recording itself.
      </p>

      {phase.kind === "intro" && (
        <div className="card">
          <p>The check needs the camera. The recording is sent once, checked, and not kept.</p>
          <button type="button" className="primary" onClick={() => void run()}>
            Start the check
          </button>
        </div>
      )}

      {phase.kind === "no-camera" && (
        <div className="card notice" role="alert">
          <h2>No camera</h2>
          <p>{phase.message}</p>
          <p>
            {phase.why === "refused"
              ? "Allow the camera for this site in the browser's address bar, then try again, or do the check later."
              : "Connect a camera or use another device, then try again, or do the check later."}{" "}
            The check can be started at any time from <Link href={here}>this page</Link> (Liveness check in the menu).
          </p>
          <div className="actions">
            <button type="button" className="primary" onClick={() => void run()}>
              Try again
            </button>
            <button type="button" onClick={later}>
              Do the check later
            </button>
          </div>
        </div>
      )}

      <div className="liveness-stage" hidden={!showCamera}>
        <div className="liveness-preview mirror">
          <video ref={video} muted playsInline aria-label="Camera preview" />
          <canvas ref={overlay} aria-hidden="true" />
        </div>
        <div className="liveness-prompt">
          <Robot says={says} sayKey={`${phase.kind}-${phase.kind === "recording" ? phase.index : phase.kind === "countdown" ? phase.left : ""}`} />
          {action && (
            <figure className="liveness-action" data-action={action}>
              <ActionPicture action={action} />
              <figcaption>
                <strong>{NAMES[action]}</strong> ({(phase as { index: number }).index + 1} of {challenge?.actions.length})
              </figcaption>
            </figure>
          )}
          {phase.kind === "recording" && <p className="recording" role="status">● Recording</p>}
          <p className="muted" role="status">{box ? "Face found." : "Place your face inside the picture."}</p>
        </div>
      </div>

      {phase.kind === "sending" && <p className="loading" role="status">Checking the recording…</p>}
      {phase.kind === "failed" && (
        <>
          <ErrorMessage error={phase.error} title="The check could not be completed" />
          <button type="button" onClick={() => void run()}>
            Start a new check
          </button>
        </>
      )}
      {phase.kind === "done" && <VerdictView verdict={phase.verdict} onAgain={() => void run()} />}
    </section>
  );
}

function VerdictView({ verdict, onAgain }: { verdict: VerdictOut; onAgain: () => void }) {
  const match = verdict.match;
  return (
    <div className={`card verdict ${verdict.live ? "live" : "not-live"}`} aria-live="polite">
      <h2 data-testid="liveness-verdict">{verdict.live ? "Check passed: a live person answered" : "Check not passed"}</h2>
      <table>
        <caption>The actions, as the service found them in the recording</caption>
        <thead>
          <tr>
            <th scope="col">Action</th>
            <th scope="col">Seen</th>
            <th scope="col">At</th>
          </tr>
        </thead>
        <tbody>
          {verdict.actions.map((a, i) => (
            <tr key={i}>
              <td>{NAMES[a.action]}</td>
              <td>{a.ok ? "yes" : "no"}</td>
              <td>{a.at_s != null ? `${a.at_s.toFixed(1)} s` : "–"}</td>
            </tr>
          ))}
        </tbody>
      </table>
      <p>Same face throughout: {verdict.same_face ? "yes" : "no"}</p>
      {match && (
        <p>
          {match.possible_match ? "Possible match" : "Not a possible match"} with record{" "}
          <strong>{String(match.person.external_id ?? match.person.id)}</strong> (score {match.score.toFixed(2)}, a possible match
          from {match.threshold.toFixed(2)}).
        </p>
      )}
      {verdict.reasons.length > 0 && (
        <>
          <h3>Why</h3>
          <ul className="reasons">
            {verdict.reasons.map((r, i) => (
              <li key={i}>{r}</li>
            ))}
          </ul>
        </>
      )}
      <button type="button" onClick={onAgain}>
        Do another check
      </button>
    </div>
  );
}

/** A picture of each action, drawn as the person sees themself in the mirrored preview. */
function ActionPicture({ action }: { action: Action }) {
  const turn = action === "turn_left" ? -1 : action === "turn_right" ? 1 : 0;
  const cx = 50 + turn * 10;
  return (
    <svg viewBox="0 0 100 100" className="action-picture" role="img" aria-label={NAMES[action]}>
      <ellipse cx={50} cy={52} rx={30} ry={38} fill="#f3e6d8" stroke="#4a5a6e" strokeWidth={3} />
      {action === "blink" ? (
        <>
          <path d={`M${cx - 19} 44 q7 5 14 0`} fill="none" stroke="#4a5a6e" strokeWidth={3} />
          <path d={`M${cx + 5} 44 q7 5 14 0`} fill="none" stroke="#4a5a6e" strokeWidth={3} />
        </>
      ) : (
        <>
          <circle cx={cx - 12} cy={43} r={4} fill="#4a5a6e" />
          <circle cx={cx + 12} cy={43} r={4} fill="#4a5a6e" />
        </>
      )}
      <path d={`M${cx} 50 l${turn * 5 || -3} 12 h${turn ? -turn * 5 : 6}`} fill="none" stroke="#4a5a6e" strokeWidth={2.5} />
      {action === "open_mouth" ? (
        <ellipse cx={cx} cy={74} rx={8} ry={9} fill="#7a2e2e" />
      ) : (
        <path d={`M${cx - 9} 73 q9 5 18 0`} fill="none" stroke="#4a5a6e" strokeWidth={3} />
      )}
      {turn !== 0 && (
        <path d={turn < 0 ? "M30 8 h-22 m8 -6 l-8 6 l8 6" : "M70 8 h22 m-8 -6 l8 6 l-8 6"} fill="none" stroke="#2f7d6d" strokeWidth={3} />
      )}
    </svg>
  );
}
