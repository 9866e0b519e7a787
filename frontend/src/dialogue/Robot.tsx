// The robot persona (after the NAO of thesis section 3.3.1): a face, a speech bubble read by screen
// readers as it changes, its voice, and the mute switch.
import { useEffect } from "react";
import { canSpeak, setMuted, speak, useMuted } from "../speech";

export function Robot({ says, sayKey }: { says: string; sayKey: string }) {
  const muted = useMuted();
  // Speak each new line once (sayKey changes with the step and with each re-ask).
  useEffect(() => {
    speak(says);
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [sayKey]);

  return (
    <div className="robot">
      <RobotFace />
      <div className="bubble">
        <p className="says" aria-live="polite" aria-atomic="true" id="robot-says">
          {says}
        </p>
        <div className="robot-controls">
          <button type="button" onClick={() => speak(says)} disabled={muted || !canSpeak()}>
            Repeat the question
          </button>
          <button type="button" aria-pressed={muted} onClick={() => setMuted(!muted)} title={canSpeak() ? "" : "This browser cannot speak"}>
            {muted ? "Voice off" : "Voice on"}
          </button>
        </div>
      </div>
    </div>
  );
}

function RobotFace() {
  return (
    <svg className="robot-face" viewBox="0 0 100 110" role="img" aria-label="The interview robot">
      <rect x="14" y="18" width="72" height="66" rx="26" fill="#e8edf3" stroke="#4a5a6e" strokeWidth="3" />
      <line x1="50" y1="18" x2="50" y2="6" stroke="#4a5a6e" strokeWidth="3" />
      <circle cx="50" cy="5" r="4" fill="#2f7d6d" />
      <circle cx="36" cy="46" r="9" fill="#fff" stroke="#4a5a6e" strokeWidth="2.5" />
      <circle cx="64" cy="46" r="9" fill="#fff" stroke="#4a5a6e" strokeWidth="2.5" />
      <circle cx="36" cy="46" r="4" fill="#2f7d6d" />
      <circle cx="64" cy="46" r="4" fill="#2f7d6d" />
      <path d="M38 66 Q50 74 62 66" fill="none" stroke="#4a5a6e" strokeWidth="3" strokeLinecap="round" />
      <rect x="30" y="88" width="40" height="18" rx="6" fill="#e8edf3" stroke="#4a5a6e" strokeWidth="3" />
    </svg>
  );
}
