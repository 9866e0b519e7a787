"""From board strokes to the arm's moves: pen-tip targets, inverse kinematics of the pen, moves.

Pen-tip targets. A stroke point (x, y) of the board frame becomes the pen-tip target
(x, y, tip_radius - press_depth) in board coordinates: the tip ball's centre is aimed `press_depth`
below the surface, so the pen slides that far back into its compliant grip (mjcf.Pen.spring) and
presses on the paper with ~0.1 N, and small tracking errors normal to the board neither lift the
pen nor bend the arm. Pen-up moves lift `lift` metres straight up the normal, travel at that height with
keyframes every `travel_spacing` metres (a straight joint-space move between far-apart keyframes
would bow towards the board) and come straight down onto the next stroke.

IK of the pen tip. The kinematics API (`app.kinematics.ik.solve_ik`) solves the r_gripper
position only; the pen tip is the fixed point `Pen.tool_offset` of the hand. Until the API takes
a tool offset, `pen_ik` reaches the tip by a fixed-point iteration on top of it: solve r_gripper for
(tip target - R(q) pen offset), take R(q) from the MuJoCo model's forward kinematics, correct the
gripper target by the remaining tip error, repeat. It converges in a few rounds wherever the
orientation changes smoothly with the target (the IK's posture term sees to that) and is reported
per point (`position_error`, `reachable`), never silently. The null-space posture is
`PEN_DRAWING_POSTURE`: the pen vertical over the default drawing area's centre.
Known limit: close to the arm's shortest reach (RElbowRoll at its 1.545 rad limit) the r_gripper IK
switches between two wrist solutions from one round to the next and the iteration does not settle;
such targets come back unreachable (DEFAULT_DRAWING_AREA keeps clear of them). A tool offset in
the kinematics IK itself (the r_gripper offset replaced by Pen.tool_offset, whose y is 0 as
fk.py's closed forms need) would solve the tip directly and remove this adapter.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from app.simulation.board import BoardPlacement
from app.simulation.mjcf import GRIPPER_SITE, Pen, site_frames
from app.simulation.trajectory import Move

# The pen vertical (tilt 0.02 degree) with its tip 2 mm into the paper at the centre of the default
# drawing area, torso (0.165, -0.095, -0.001) m, for the default Pen; found once by a position +
# pen-direction least-squares solve (tests/simulation check it still holds).
PEN_DRAWING_POSTURE = np.array([0.601, -0.476, 0.519, 1.219, -0.565])
IK_TOLERANCE = 1e-5  # m, iteration target, as the kinematics API's POSITION_TOLERANCE
REACH_TOLERANCE = 1e-4  # m, a target counts as reached within this (a tenth of the ink's tolerance)


@dataclass(frozen=True)
class PenIKResult:
    angles: np.ndarray  # (N, 5) rad
    position_error: np.ndarray  # (N,) m, |pen tip - target|
    reachable: np.ndarray  # (N,) bool
    rounds: int


def _default_solver():
    from app.kinematics.ik import solve_ik

    return solve_ik


def pen_tip_positions(model: mujoco.MjModel, angles: np.ndarray, pen: Pen) -> np.ndarray:
    pos, rot = site_frames(model, angles, GRIPPER_SITE)
    return pos + rot @ pen.tip_offset


def pen_ik(targets: np.ndarray, model: mujoco.MjModel, pen: Pen | None = None,
           posture: np.ndarray | None = None, solve_ik: Callable | None = None,
           seed: np.ndarray | None = None, tolerance: float = IK_TOLERANCE,
           max_rounds: int = 30) -> PenIKResult:
    """Joint angles (N, 5) putting the pen tip on `targets` (N, 3), torso frame, in path order."""
    pen = pen or Pen()
    solve = solve_ik or _default_solver()
    posture = PEN_DRAWING_POSTURE if posture is None else np.asarray(posture, dtype=float)
    tips = np.atleast_2d(np.asarray(targets, dtype=float))
    n = len(tips)
    _, rot0 = site_frames(model, posture, GRIPPER_SITE)
    gripper = tips - rot0[0] @ pen.tip_offset
    step = np.ones(n)
    best_q = np.zeros((n, 5))
    best_err = np.full(n, np.inf)
    angles = None
    rounds = 0
    active = np.ones(n, dtype=bool)
    for rounds in range(1, max_rounds + 1):
        if angles is None:
            result = solve(gripper, posture=posture, seed=seed, warm_start=True)
            q = np.asarray(result.angles, dtype=float)
            idx = np.arange(n)
        else:
            # Later rounds start each point from its own last answer: no path jumps possible.
            idx = np.flatnonzero(active)
            result = solve(gripper[idx], posture=posture, seed=angles[idx], warm_start=False)
            q = angles.copy()
            q[idx] = np.asarray(result.angles, dtype=float)
        angles = q
        error = tips[idx] - pen_tip_positions(model, q[idx], pen)
        dist = np.linalg.norm(error, axis=1)
        better = dist < best_err[idx]
        best_err[idx[better]] = dist[better]
        best_q[idx[better]] = q[idx[better]]
        # A round that made a point worse halves its correction (joint limits make the map kink).
        step[idx[~better]] *= 0.5
        gripper[idx] += step[idx, None] * error
        active[idx] = (dist > tolerance) & (step[idx] > 1e-3)
        if not active.any():
            break
    return PenIKResult(angles=best_q, position_error=best_err, reachable=best_err <= REACH_TOLERANCE,
                       rounds=rounds)


@dataclass(frozen=True)
class DrawingPlan:
    moves: list[Move]
    strokes: list[np.ndarray]  # the board strokes (x, y) actually planned, in drawing order
    ik_error: np.ndarray  # (N,) m, pen-tip IK error of every target, in planning order
    unreachable: int  # targets whose IK error exceeds the tolerance


def _resample(a: np.ndarray, b: np.ndarray, spacing: float) -> np.ndarray:
    """Points from a to b (both included), at most `spacing` apart."""
    n = max(1, int(np.ceil(np.linalg.norm(b - a) / spacing)))
    return a + np.linspace(0.0, 1.0, n + 1)[:, None] * (b - a)


def pen_targets(strokes: Sequence[np.ndarray], board: BoardPlacement, pen: Pen, lift: float,
                press_depth: float, travel_spacing: float
                ) -> tuple[np.ndarray, list[tuple[bool, slice]]]:
    """Board-frame pen-tip targets (N, 3) of a whole drawing and the (pen_down, slice) of each move.

    Consecutive moves share one target (the end of one is the start of the next).
    """
    contact_z = pen.tip_radius - press_depth
    hover_z = pen.tip_radius + lift
    moves: list[tuple[bool, np.ndarray]] = []
    previous_end = None
    for stroke in strokes:
        s = np.asarray(stroke, dtype=float)[:, :2]
        down = np.column_stack([s, np.full(len(s), contact_z)])
        start_air = np.array([*s[0], hover_z])
        if previous_end is None:
            moves.append((False, np.vstack([start_air, down[0]])))
        else:
            air = _resample(np.array([*previous_end[:2], hover_z]), start_air, travel_spacing)
            moves.append((False, np.vstack([previous_end, air, down[0]])))
        moves.append((True, down))
        previous_end = down[-1]
    moves.append((False, np.vstack([previous_end, [*previous_end[:2], hover_z]])))

    chunks, spans, start = [], [], 0
    for i, (pen_down, points) in enumerate(moves):
        chunks.append(points if i == 0 else points[1:])
        spans.append((pen_down, slice(start, start + len(points))))
        start += len(points) - 1
    return np.vstack(chunks), spans


def plan_drawing(strokes: Sequence[np.ndarray], board: BoardPlacement, model: mujoco.MjModel,
                 pen: Pen | None = None, lift: float = 0.010, press_depth: float = 0.002,
                 travel_spacing: float = 0.02, posture: np.ndarray | None = None,
                 solve_ik: Callable | None = None, seed: np.ndarray | None = None) -> DrawingPlan:
    """Moves for `strokes` (board-frame polylines (k, 2), metres, in drawing order)."""
    pen = pen or Pen()
    kept = [np.asarray(s, dtype=float) for s in strokes if len(s) >= 2]
    if not kept:
        raise ValueError("no stroke with at least two points")
    board_targets, spans = pen_targets(kept, board, pen, lift, press_depth, travel_spacing)
    torso_targets = board.to_torso(board_targets)
    ik = pen_ik(torso_targets, model, pen, posture=posture, solve_ik=solve_ik, seed=seed)
    moves = [Move(ik.angles[span], pen_down=down, points=torso_targets[span]) for down, span in spans]
    return DrawingPlan(moves=moves, strokes=kept, ik_error=ik.position_error,
                       unreachable=int((~ik.reachable).sum()))
