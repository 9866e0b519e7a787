"""One call for a sketch job: board strokes -> pen IK -> timed trajectory -> MuJoCo drawing -> metrics.

`simulate_drawing` returns everything a job stores: the contract's metrics (`strokes`, `pen_down_mm`,
`pen_up_mm`, `ik_max_error_mm`, `trace_mean_error_mm`, `trace_max_error_mm`, `draw_time_s`, plus
coverage, contact checks, pen tilt (largest and mean while drawing) and wall times),
trajectory.json (`to_naoqi`), drawing.svg / PNG (`app.simulation.output`) and, on request, the
recorded 3-D view (`app.viewer.scene.record_scene`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import mujoco
import numpy as np

from app.simulation.board import BoardPlacement
from app.simulation.mjcf import Pen, Servo, build_model, pen_tilt_deg
from app.simulation.plan import DrawingPlan, plan_drawing
from app.simulation.simulate import SimulationResult, simulate
from app.simulation.trajectory import Limits, Trajectory, time_parameterize, to_naoqi

PLAN_SHARE = 0.1  # part of the progress bar given to IK and timing (the simulation takes the rest)


@dataclass
class DrawingRun:
    board: BoardPlacement
    pen: Pen
    model: mujoco.MjModel
    plan: DrawingPlan
    trajectory: Trajectory
    result: SimulationResult
    metrics: dict = field(default_factory=dict)

    def trajectory_json(self, lead_in: float = 2.0) -> dict:
        return to_naoqi(self.trajectory, lead_in=lead_in)


def simulate_drawing(strokes: Sequence[np.ndarray], board: BoardPlacement | None = None,
                     pen: Pen | None = None, servo: Servo | None = None, limits: Limits | None = None,
                     timestep: float = 0.002, lift: float = 0.010, press_depth: float = 0.002,
                     posture: np.ndarray | None = None,
                     progress: Callable[[float], None] | None = None) -> DrawingRun:
    """Draw `strokes` (board-frame polylines (k, 2) in metres, in drawing order) with the simulated arm.

    progress, if given, is called with a fraction in [0, 1] (IK and timing, then the physics).
    """
    board = board or BoardPlacement()
    pen = pen or Pen()
    t0 = time.perf_counter()
    model = build_model(board, pen, servo, timestep=timestep)
    plan = plan_drawing(strokes, board, pen, lift=lift, press_depth=press_depth, posture=posture)
    t1 = time.perf_counter()
    trajectory = time_parameterize(plan.moves, limits)
    t2 = time.perf_counter()
    if progress is not None:
        progress(PLAN_SHARE)
    sim_progress = None if progress is None else (lambda f: progress(PLAN_SHARE + (1 - PLAN_SHARE) * f))
    result = simulate(model, trajectory, board, plan.strokes, progress=sim_progress)
    t3 = time.perf_counter()
    down = trajectory.pen_down
    tilt = pen_tilt_deg(model, trajectory.angles[down], board, pen) if down.any() else np.zeros(1)
    metrics = dict(result.metrics)
    metrics.update({
        "ik_max_error_mm": float(plan.ik_error.max() * 1e3),
        "ik_unreachable": plan.unreachable,
        "pen_tilt_max_deg": float(tilt.max()),
        "pen_tilt_mean_deg": float(tilt.mean()),
        "keyframes": len(trajectory.times),
        "ik_wall_s": t1 - t0,
        "timing_wall_s": t2 - t1,
        "simulation_wall_s": t3 - t2,
        "simulated_steps": len(result.times),
    })
    result.metrics = metrics
    return DrawingRun(board=board, pen=pen, model=model, plan=plan, trajectory=trajectory, result=result,
                      metrics=metrics)
