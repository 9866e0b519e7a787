"""The sketch pipeline of thesis chapter 4, end to end, without storage: answers (or a photo) in, files out.

1. strokes: the composite of the witness's answers (Figure 4.1.1) or the edges of a photo (Figure 4.3.2),
   in the 200 x 260 face frame;
2. path planning: merge, simplify, order to cut pen-up travel;
3. placement image -> board (eqs. 4.4-4.5, aspect kept) into the region the arm reaches;
4. pen inverse kinematics, time parameterisation within the joint velocity limits, MuJoCo simulation;
5. outputs: strokes.svg, drawing.svg/png (what the arm drew), trajectory.json (NAOqi), scene.html (3-D view).
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from app.calibration import image_to_board
from app.drawing.composite import composite, composite_svg
from app.drawing.pathplan import plan
from app.drawing.photo import photo_strokes
from app.drawing.prototypes import FRAME_HEIGHT, FRAME_WIDTH
from app.drawing.svg import strokes_svg
from app.simulation.board import DEFAULT_DRAWING_AREA, BoardPlacement
from app.simulation.output import drawing_png, drawing_svg
from app.simulation.pipeline import simulate_drawing
from app.viewer.scene import record_scene

# Tolerances in millimetres on the board, converted to face-frame units per drawing.
MERGE_TOL_MM = 0.3
SIMPLIFY_TOL_MM = 0.1
PLAN_SECONDS = 1.0
# The 3-D view plays the drawing back this many times faster than the arm drew it (a 145 s drawing in
# about 18 s); its time slider still shows every frame.
SCENE_SPEED = 8.0
# Frames a second of the replay: the recording takes SCENE_REPLAY_FPS / SCENE_SPEED frames per second of
# drawing, so a faster replay is not a heavier one for the browser (or a bigger file).
SCENE_REPLAY_FPS = 30.0
SCENE_FPS = SCENE_REPLAY_FPS / SCENE_SPEED  # frames per second of drawing time
# Where each stage starts on the job's progress bar, by its measured share of a job's time (a description
# sketch here: planning 1 s, simulation 4-5 s, outputs 0.4 s, the 3-D view 2 s of 9 s), so the bar
# moves with the work instead of jumping from 0 to 88 %.
STAGE_AT = {"strokes": 0.0, "planning": 0.01, "simulating": 0.12, "outputs": 0.70, "3-D view": 0.75}
STAGE_END = 0.99


class Cancelled(Exception):
    """The job was cancelled (or taken over) while running."""


@dataclass
class PipelineOutput:
    files: dict[str, tuple[str, bytes]]
    metrics: dict[str, Any]
    notes: dict[str, Any] = field(default_factory=dict)


Progress = Callable[[float, str], None]


def _stage(progress: Progress | None, fraction: float, stage: str, should_stop: Callable[[], bool] | None) -> None:
    if should_stop is not None and should_stop():
        raise Cancelled(stage)
    if progress is not None:
        progress(fraction, stage)


def run(*, description: dict[str, Any] | None = None, photo: bytes | None = None,
        progress: Progress | None = None, should_stop: Callable[[], bool] | None = None,
        drawing_area: tuple[float, float, float, float] = DEFAULT_DRAWING_AREA,
        with_scene: bool = True) -> PipelineOutput:
    """Raises app.drawing.photo.PhotoError for an unusable photo, VocabularyGroupError for bad answers."""
    if (description is None) == (photo is None):
        raise ValueError("give either a description or a photo")
    started = time.perf_counter()
    files: dict[str, tuple[str, bytes]] = {}
    notes: dict[str, Any] = {}
    _stage(progress, STAGE_AT["strokes"], "strokes", should_stop)
    if description is not None:
        drawn = composite(description)
        strokes = drawn.strokes
        notes["used_defaults"] = drawn.used_defaults
        files["composite.svg"] = ("image/svg+xml", composite_svg(description).encode())
    else:
        found = photo_strokes(photo)  # type: ignore[arg-type]
        strokes = found.strokes
        notes["face_box"] = list(map(int, found.face_box))
    if not strokes:
        raise ValueError("nothing to draw: the strokes are empty")

    # Face frame units -> board millimetres: the frame is scaled into the drawing area, aspect kept.
    x0, y0, x1, y1 = drawing_area
    mm_per_unit = min((x1 - x0) / FRAME_WIDTH, (y1 - y0) / FRAME_HEIGHT) * 1000.0
    _stage(progress, STAGE_AT["planning"], "planning", should_stop)
    planned = plan(strokes, merge_tol=MERGE_TOL_MM / mm_per_unit, simplify_tol=SIMPLIFY_TOL_MM / mm_per_unit,
                   start=(0.0, FRAME_HEIGHT), time_limit_s=PLAN_SECONDS)
    ordered = [s for s in planned.strokes if len(s) >= 2]
    width_mm = FRAME_WIDTH * mm_per_unit
    files["strokes.svg"] = ("image/svg+xml", strokes_svg(
        ordered, width_mm=width_mm, height_mm=FRAME_HEIGHT * mm_per_unit,
        view_box=(0.0, 0.0, FRAME_WIDTH, FRAME_HEIGHT), title="Planned strokes").encode())

    # eqs. 4.4-4.5 with one scale: the whole face frame goes into the reachable rectangle.
    board_strokes = [image_to_board(s, drawing_area, image_rect=(0.0, 0.0, FRAME_WIDTH, FRAME_HEIGHT))[:, :2]
                     for s in ordered]
    _stage(progress, STAGE_AT["simulating"], "simulating", should_stop)

    def sim_progress(fraction: float) -> None:
        at, end = STAGE_AT["simulating"], STAGE_AT["outputs"]
        _stage(progress, at + (end - at) * fraction, "simulating", should_stop)

    board = BoardPlacement()
    drawing = simulate_drawing(board_strokes, board=board, progress=sim_progress)
    _stage(progress, STAGE_AT["outputs"], "outputs", should_stop)
    files["drawing.svg"] = ("image/svg+xml", drawing_svg(drawing.result, board).encode())
    files["drawing.png"] = ("image/png", drawing_png(drawing.result, board))
    trajectory = drawing.trajectory_json()
    files["trajectory.json"] = ("application/json", json.dumps(trajectory, separators=(",", ":")).encode())
    if with_scene:
        _stage(progress, STAGE_AT["3-D view"], "3-D view", should_stop)

        def scene_progress(fraction: float) -> None:
            at = STAGE_AT["3-D view"]
            _stage(progress, at + (STAGE_END - at) * fraction, "3-D view", should_stop)

        files["scene.html"] = ("text/html", record_scene(drawing.result, board, drawing.pen, fps=SCENE_FPS,
                                                         title="Simulated NAO drawing", speed=SCENE_SPEED,
                                                         progress=scene_progress).encode())
    metrics = {key: _plain(value) for key, value in drawing.metrics.items()}
    metrics.update({
        "strokes": planned.after.strokes,
        "pen_down_mm": planned.after.pen_down * mm_per_unit,
        "pen_up_mm": planned.after.pen_up * mm_per_unit,
        "planned": {"before": _scaled(planned.before.as_dict(), mm_per_unit),
                    "after": _scaled(planned.after.as_dict(), mm_per_unit),
                    "merges": planned.merges, "flips": planned.flips},
        "simulated_pen_up_mm": _plain(drawing.metrics.get("pen_up_mm")),
        "drawing_width_mm": width_mm,
        "job_wall_s": time.perf_counter() - started,
        "replay_speed": SCENE_SPEED if with_scene else None,
    })
    return PipelineOutput(files=files, metrics=metrics, notes=notes)


def _scaled(stats: dict[str, Any], mm_per_unit: float) -> dict[str, Any]:
    return {k: (v * mm_per_unit if k in ("pen_down", "pen_up", "pen_up_between") else v) for k, v in stats.items()}


def _plain(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value
