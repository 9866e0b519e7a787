// The robot's voice (speechSynthesis) and ears (SpeechRecognition), both optional in a browser.
// The mute switch lives in memory only: nothing is written to localStorage or sessionStorage.
import { useSyncExternalStore } from "react";

let muted = false;
const listeners = new Set<() => void>();

export function setMuted(value: boolean): void {
  muted = value;
  if (muted) window.speechSynthesis?.cancel();
  listeners.forEach((l) => l());
}

export function useMuted(): boolean {
  return useSyncExternalStore(
    (l) => {
      listeners.add(l);
      return () => listeners.delete(l);
    },
    () => muted,
  );
}

export const canSpeak = (): boolean => typeof window !== "undefined" && "speechSynthesis" in window;

/** Says `text` aloud unless muted or unavailable; a new sentence cuts the one still playing. */
export function speak(text: string): void {
  if (muted || !canSpeak()) return;
  try {
    window.speechSynthesis.cancel();
    const utterance = new SpeechSynthesisUtterance(text);
    utterance.lang = "en-GB";
    utterance.rate = 0.95;
    window.speechSynthesis.speak(utterance);
  } catch {
    // A browser without voices throws here; the question is on screen anyway.
  }
}

export function stopSpeaking(): void {
  if (canSpeak()) window.speechSynthesis.cancel();
}

// --- listening ------------------------------------------------------------------------------------

interface RecognitionResultEvent {
  results: ArrayLike<ArrayLike<{ transcript: string; confidence: number }>>;
}

interface Recognition {
  lang: string;
  interimResults: boolean;
  maxAlternatives: number;
  onresult: ((event: RecognitionResultEvent) => void) | null;
  onerror: ((event: { error: string }) => void) | null;
  onend: (() => void) | null;
  start(): void;
  abort(): void;
}

type RecognitionConstructor = new () => Recognition;

function recognitionClass(): RecognitionConstructor | null {
  const w = window as unknown as { SpeechRecognition?: RecognitionConstructor; webkitSpeechRecognition?: RecognitionConstructor };
  return w.SpeechRecognition ?? w.webkitSpeechRecognition ?? null;
}

export const canListen = (): boolean => typeof window !== "undefined" && recognitionClass() !== null;

export interface Heard {
  transcripts: string[];
}

/**
 * Listens once. Resolves with what was heard (best alternatives first) or rejects with a sentence a
 * witness can read. `stop()` aborts.
 */
export function listenOnce(): { result: Promise<Heard>; stop: () => void } {
  const Klass = recognitionClass();
  if (!Klass) {
    return {
      result: Promise.reject(new Error("Speech recognition is not available in this browser: type the number or click a picture.")),
      stop: () => undefined,
    };
  }
  const recognition = new Klass();
  recognition.lang = "en-GB";
  recognition.interimResults = false;
  recognition.maxAlternatives = 5;
  let settled = false;
  const result = new Promise<Heard>((resolve, reject) => {
    recognition.onresult = (event) => {
      settled = true;
      const alternatives = event.results[0] ?? [];
      resolve({ transcripts: Array.from(alternatives, (a) => a.transcript.trim()).filter(Boolean) });
    };
    recognition.onerror = (event) => {
      if (settled) return;
      settled = true;
      const reasons: Record<string, string> = {
        "not-allowed": "The microphone is not allowed for this page.",
        "service-not-allowed": "Speech recognition is not allowed here.",
        "no-speech": "I did not hear anything.",
        "audio-capture": "No microphone was found.",
        network: "Speech recognition needs a network service that is not reachable.",
        aborted: "Listening stopped.",
      };
      reject(new Error(reasons[event.error] ?? `Speech recognition failed (${event.error}).`));
    };
    recognition.onend = () => {
      if (!settled) {
        settled = true;
        reject(new Error("I did not hear anything."));
      }
    };
  });
  try {
    recognition.start();
  } catch (error) {
    return { result: Promise.reject(error instanceof Error ? error : new Error(String(error))), stop: () => undefined };
  }
  return { result, stop: () => recognition.abort() };
}

const WORDS: Record<string, number> = {
  zero: 0, oh: 0, nought: 0, one: 1, won: 1, two: 2, to: 2, too: 2, three: 3, tree: 3, four: 4, for: 4, fore: 4,
  five: 5, six: 6, sicks: 6, seven: 7, eight: 8, ate: 8, nine: 9, ten: 10, eleven: 11, twelve: 12,
  thirteen: 13, fourteen: 14, fifteen: 15, sixteen: 16, seventeen: 17, eighteen: 18, nineteen: 19, twenty: 20,
};

/** The number in what was heard: digits ("14"), a word ("fourteen") or "number three"; null if none. */
export function spokenNumber(transcript: string): number | null {
  const text = transcript.toLowerCase().replace(/[^a-z0-9 ]/g, " ");
  const digits = text.match(/\d+/);
  if (digits) return Number(digits[0]);
  const words = text.split(/\s+/).filter(Boolean);
  for (let i = 0; i < words.length; i++) {
    const w = words[i];
    if (w === "twenty" && words[i + 1] && WORDS[words[i + 1]] !== undefined && WORDS[words[i + 1]] < 10) {
      return 20 + WORDS[words[i + 1]];
    }
    // "to", "for" and "too" count only when they are all that was said.
    if (["to", "too", "for", "fore", "won", "ate", "oh", "tree", "sicks"].includes(w) && words.length > 1) continue;
    if (WORDS[w] !== undefined) return WORDS[w];
  }
  return null;
}
