"""ISO/IEC 30107-3 figures for each liveness method (``python -m app evaluate-liveness``).

Bona fide trials: real segments of the shared videos where one action happens (picked by eye from the
frames, listed in SEGMENTS), put together in a challenge's order, one person per trial; each also under
two capture changes (darker, smaller). Attack trials answer the same challenges with the species below,
made from the same real frames. APCER per species = accepted attacks / attack trials; BPCER = rejected
bona fide / bona fide trials. Material: ../shared/datasets/video (py-feat test data, Pexels) and ORL.
"""

from __future__ import annotations

import itertools
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from app.liveness import attacks, thesis
from app.liveness.analysis import analyse, default_tracker
from app.liveness.challenge import acceptable
from app.liveness.decision import Limits, decide
from app.liveness.video import Video, read_video

DATASETS = Path(os.environ.get("EYEWITNESS_DATASETS", Path(__file__).resolve().parents[3] / "shared" / "datasets"))

# (video, first frame, end frame) per person and action; "lead" is a neutral stretch to start on.
SEGMENTS: dict[str, dict[str, list[tuple[int, int]]]] = {
    "WolfgangLanger_Pexels.mp4": {  # 24 fps; eyes open and hand gone from frame 229 on
        "lead": [(229, 246)],
        "blink": [(240, 259), (379, 397)],
        "open_mouth": [(262, 287)],
    },
    "head_turns.gif": {  # 10 fps; the nose moves to the image's right first (turn_left), then to its left
        "lead": [(29, 34)],
        "turn_left": [(0, 17)],
        "turn_right": [(17, 31)],
    },
}
VARIANTS = ("", "darker", "smaller", "mirrored")
SPECIES = ("photo", "photo_warped", "photo_bent", "eye_cutout", "mouth_cutout", "eye_mouth_cutout",
           "video_reversed", "video_reordered", "second_challenge", "face_swap", "no_face")
THESIS_SPECIES = tuple(s for s in SPECIES if s != "photo_bent")


@dataclass
class Trial:
    person: str
    actions: tuple[str, ...]
    video: Video
    species: str | None = None  # None: bona fide
    variant: str = ""


@dataclass
class MethodResult:
    name: str
    bona_fide: list[bool] = field(default_factory=list)  # accepted?
    attacks: dict[str, list[bool]] = field(default_factory=dict)
    failures: list[str] = field(default_factory=list)

    def bpcer(self) -> tuple[float, int, int]:
        rejected = sum(not a for a in self.bona_fide)
        return rejected / max(len(self.bona_fide), 1), rejected, len(self.bona_fide)

    def apcer(self, species: str) -> tuple[float, int, int]:
        accepted = sum(self.attacks.get(species, []))
        n = len(self.attacks.get(species, []))
        return accepted / max(n, 1), accepted, n


_CACHE: dict[str, Video] = {}


def _source(name: str) -> Video:
    if name not in _CACHE:
        _CACHE[name] = read_video(DATASETS / "video" / name)
    return _CACHE[name]


def _assemble(name: str, actions: tuple[str, ...], pick: int = 0) -> list[np.ndarray]:
    src, seg = _source(name), SEGMENTS[name]
    frames: list[np.ndarray] = []
    a, b = seg["lead"][0]
    frames += src.frames[a:b]
    lead = src.frames[a:b]
    for k, action in enumerate(actions):
        options = seg[action]
        a, b = options[(pick + k) % len(options)]
        frames += src.frames[a:b] + lead  # back to the neutral face before the next prompt
    return frames


def _variant(frames: list[np.ndarray], variant: str) -> list[np.ndarray]:
    import cv2

    if variant == "darker":
        return [cv2.convertScaleAbs(f, alpha=0.7, beta=0) for f in frames]
    if variant == "mirrored":
        return [cv2.flip(f, 1) for f in frames]
    if variant == "smaller":
        return [cv2.resize(f, None, fx=0.75, fy=0.75, interpolation=cv2.INTER_AREA) for f in frames]
    return frames


def challenges(person: str, length: int = 3) -> list[tuple[str, ...]]:
    """Every order of this person's recorded actions, `length` long (repeats allowed, never twice running)."""
    mine = [a for a in SEGMENTS[person] if a != "lead"]
    return [seq for seq in itertools.product(mine, repeat=length)
            if not any(x == y for x, y in itertools.pairwise(seq))]


_MIRROR = {"turn_left": "turn_right", "turn_right": "turn_left"}


def bona_fide_trials(variants: tuple[str, ...] = VARIANTS) -> list[Trial]:
    """Each person's challenges of 3 and 4 actions, each segment choice, under each capture variant (a
    mirrored capture swaps which way a turn goes)."""
    trials = []
    for person in SEGMENTS:
        fps = _source(person).fps
        picks = max(len(v) for k, v in SEGMENTS[person].items() if k != "lead")
        for actions in challenges(person, 3) + challenges(person, 4):
            for pick in range(picks):
                frames = _assemble(person, actions, pick=pick)
                for v in variants:
                    said = tuple(_MIRROR.get(a, a) for a in actions) if v == "mirrored" else actions
                    trials.append(Trial(person, said, Video(_variant(frames, v), fps), None, v))
    return trials


def _other_person(person: str) -> list[np.ndarray]:
    return _source("single_face.mp4" if person != "single_face.mp4" else "head_turns.gif").frames


def attack_trials(base: list[Trial], species: tuple[str, ...] = SPECIES) -> list[Trial]:
    tracker = default_tracker()
    no_face = _source("no_face.mp4").frames
    out: list[Trial] = []
    for trial in base:
        frames, fps, actions = trial.video.frames, trial.video.fps, trial.actions
        faces = tracker.track(frames)
        first = next(i for i, f in enumerate(faces) if f is not None)
        still, still_face = frames[first], faces[first]
        h, w = still.shape[:2]
        made: dict[str, list[np.ndarray]] = {}
        if "photo" in species:
            made["photo"] = attacks.held_photo(still, len(frames), fps)
        if "photo_warped" in species:
            made["photo_warped"] = attacks.warped_photo(still, list(actions), fps)
        if "photo_bent" in species:
            made["photo_bent"] = attacks.warped_photo(still, list(actions), fps, bend=0.6)
        for name, eyes, mouth in (("eye_cutout", True, False), ("mouth_cutout", False, True),
                                  ("eye_mouth_cutout", True, True)):
            if name in species:
                made[name] = attacks.cutout(still, still_face, frames, faces, eyes, mouth)
        if "video_reversed" in species:
            made["video_reversed"] = frames[::-1]
        if "face_swap" in species:
            half = len(frames) // 2
            other = _other_person(trial.person)
            made["face_swap"] = attacks.spliced(frames[:half], other[: len(frames) - half])
        if "no_face" in species:
            import cv2

            made["no_face"] = [cv2.resize(f, (w, h)) for f in no_face[: len(frames)]]
        for name, attack_frames in made.items():
            out.append(Trial(trial.person, actions, Video(attack_frames, fps), name))
        if "video_reordered" in species:
            # the same person's segments, recorded for another order, answered to this challenge
            other = next((p for p in itertools.permutations(actions) if p != actions), None)
            if other is not None:
                out.append(Trial(trial.person, actions, Video(_assemble(trial.person, other), fps), "video_reordered"))
        if "second_challenge" in species:
            # this trial's recording answered to a fresh challenge (one different from the one it answered)
            # (an issuable one for an issuable trial: the service never issues the others)
            pool = challenges(trial.person) + challenges(trial.person, 4)
            if acceptable(actions):
                pool = [c for c in pool if acceptable(c)]
            others = [c for c in pool if c != actions]
            pick = others[pool.index(actions) % len(others)] if actions in pool else others[0]
            out.append(Trial(trial.person, pick, trial.video, "second_challenge"))
    return out


_FACES: dict[int, list] = {}
_STATES: dict[bytes, thesis.FrameState] = {}


def _ours(trial: Trial, limits: Limits) -> tuple[bool, list[str]]:
    analysis = analyse(trial.video)
    _FACES[id(trial)] = analysis.faces
    verdict = decide(analysis, trial.actions, limits)
    return verdict.live, verdict.reasons


def _theirs(trial: Trial, limits: Limits) -> tuple[bool, list[str]]:
    import hashlib

    faces = _FACES.pop(id(trial), None) or default_tracker().track(trial.video.frames)
    states = []
    for frame, face in zip(trial.video.frames, faces, strict=True):
        # trials share real frames (bona fide, replays): each frame's state is computed once
        key = hashlib.blake2b(frame.tobytes(), digest_size=16).digest() + repr(face.box if face else None).encode()
        if key not in _STATES:
            _STATES[key] = thesis.frame_state(frame, face)
        states.append(_STATES[key])
    verdict = thesis.decide_thesis(states, trial.video.fps, trial.actions, limits)
    return verdict.live, verdict.reasons


@dataclass
class Evaluation:
    methods: list[MethodResult]
    seconds: float
    notes: list[str]

    def to_json(self) -> dict:
        return {"seconds": round(self.seconds, 1), "notes": self.notes, "methods": [
            {"method": m.name,
             "bpcer": {"rate": m.bpcer()[0], "rejected": m.bpcer()[1], "trials": m.bpcer()[2]},
             "apcer": {s: {"rate": m.apcer(s)[0], "accepted": m.apcer(s)[1], "trials": m.apcer(s)[2]}
                       for s in m.attacks},
             "failures": m.failures[:20]} for m in self.methods]}

    def format_table(self) -> str:
        lines = []
        for m in self.methods:
            rate, bad, n = m.bpcer()
            lines.append(f"method {m.name}")
            lines.append(f"  {'BPCER (bona fide rejected)':32s} {100 * rate:6.1f} %  {bad:3d} / {n}")
            for s in m.attacks:
                rate, ok, n = m.apcer(s)
                lines.append(f"  APCER {s:26s} {100 * rate:6.1f} %  {ok:3d} / {n}")
            worst = max((m.apcer(s)[0] for s in m.attacks), default=0.0)
            lines.append(f"  {'APCER, worst species':32s} {100 * worst:6.1f} %")
            for f in m.failures[:8]:
                lines.append(f"    - {f}")
        lines.append(f"({self.seconds:.0f} s)")
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)


def run(limits: Limits = Limits(), quick: bool = False, issued_only: bool = False) -> Evaluation:
    """`issued_only`: only the challenges the service can issue (app/liveness/challenge.py: a turn, never
    palindromic), which this material answers with head_turns.gif alone; fast, and without the thesis's
    method (its vocabulary has no turn)."""
    start = time.perf_counter()
    bona = bona_fide_trials(("",) if quick else VARIANTS)
    if issued_only:
        bona = [t for t in bona if acceptable(t.actions)]
    plain = [t for t in bona if t.variant == ""]
    # attacks from every capture variant when only the issuable trials run (few and short), else the plain ones
    attack = attack_trials(bona if issued_only else plain)
    issued = MethodResult("ours, challenges as the service issues them (a turn, never palindromic)")
    ours = MethodResult("ours, any order of each person's actions (no challenge rules)")
    theirs = MethodResult("thesis 6.2 (Haar eye band 65-75 %, teeth band 25-35 %)")

    def count(result: MethodResult, t: Trial, live: bool, reasons: list[str]) -> None:
        if t.species is None:
            result.bona_fide.append(live)
            if not live:
                result.failures.append(f"bona fide {t.person} {'/'.join(t.actions)} {t.variant}: {'; '.join(reasons)}")
        else:
            result.attacks.setdefault(t.species, []).append(live)
            if live:
                result.failures.append(f"{t.species} accepted: {t.person} {'/'.join(t.actions)}")

    for t in bona + attack:
        live, reasons = _ours(t, limits)
        if acceptable(t.actions):
            count(issued, t, live, reasons)
        if not issued_only:
            count(ours, t, live, reasons)
        if (not issued_only and (t.species is None or t.species in THESIS_SPECIES)
                and any(a in thesis.THESIS_ACTIONS for a in t.actions)):
            live, reasons = _theirs(t, limits)
            count(theirs, t, live, reasons)
        else:
            _FACES.pop(id(t), None)
    notes = [
        "bona fide material: 2 persons (Pexels clip: blink, open mouth; head_turns.gif: turns), 3- and "
        "4-action challenges of each person's recorded actions, each plain, 30 % darker, 75 % size and "
        "mirrored: not independent trials, so BPCER's confidence interval is wide",
        "no clip shows a clean mouth opening from a neutral face: the Pexels open_mouth segment is a "
        "partial opening into a smile (README of the video data)",
        "the thesis's method is run only on challenges with a blink or open mouth (its vocabulary)",
        "photo_bent is ours only (the thesis's vocabulary has no turn to fake)",
    ]
    if issued_only:
        notes.append("--issued: only the challenges the service issues; with this material they are head_turns.gif's "
                     "L-R-L-R and R-L-R-L (the Pexels clip has no turn, so none of its trials is issuable)")
    methods = [issued] if issued_only else [issued, ours, theirs]
    return Evaluation(methods, time.perf_counter() - start, notes)


@dataclass
class FullEvaluation:
    challenge: Evaluation
    stereo: list | None
    disparity_checks: list | None
    seconds: float

    def to_json(self) -> dict:
        from dataclasses import asdict

        return {"challenge_response": self.challenge.to_json(),
                "stereo_synthetic": [asdict(r) for r in self.stereo] if self.stereo is not None else None,
                "disparity_real_pair": ([asdict(c) for c in self.disparity_checks] if self.disparity_checks
                                        else "skipped: Middlebury Aloe not found (apt-get install opencv-doc)"),
                "seconds": round(self.seconds, 1)}

    def format_table(self) -> str:
        lines = ["== Challenge and response (section 6.2), real videos; ISO/IEC 30107-3", self.challenge.format_table()]
        if self.disparity_checks is not None:
            lines.append("== Disparity on a real pair with ground truth (Middlebury Aloe, half size)")
            if not self.disparity_checks:
                lines.append("  skipped: not found (apt-get install opencv-doc, or EYEWITNESS_STEREO_SAMPLES=dir)")
            for c in self.disparity_checks:
                lines.append(f"  {c.method:5s} bad > 2 px {100 * c.bad_2px:5.1f} %  median error {c.median_error_px:.2f} px"
                             f"  coverage {100 * c.coverage:5.1f} %  {c.seconds:.2f} s")
        if self.stereo is not None:
            lines.append("== Stereo (section 6.3) on SYNTHETIC rendered pairs (10 cm baseline; thesis: FAR 0-7.8 %, "
                         "FRR 6.7-10 %)")
            for r in self.stereo:
                lines.append(f"  {r.method:8s} FAR {100 * r.far:5.1f} % of {r.fakes} fakes   FRR {100 * r.frr:5.1f} % "
                             f"of {r.reals} real   ({r.protocol})")
        lines.append(f"({self.seconds:.0f} s in all)")
        return "\n".join(lines)


def run_all(quick: bool = False, stereo: bool = True, issued_only: bool = False) -> FullEvaluation:
    from app.liveness import stereo as st

    start = time.perf_counter()
    challenge = run(quick=quick, issued_only=issued_only)
    checks = results = None
    if stereo:
        checks = [c for c in (st.check_disparity("bm"), st.check_disparity("sgbm")) if c is not None]
        results = st.evaluate_stereo()
    return FullEvaluation(challenge, results, checks, time.perf_counter() - start)
