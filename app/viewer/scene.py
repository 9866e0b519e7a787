"""Recorded 3-D view of a finished drawing job: one self-contained HTML page (viser playback).

The torso-frame scene (board, planned strokes, arm, pen, growing ink) is a viser scene tree mirroring
app/kinematics/nao.py's chain, so each frame posts five joint rotations. A viser server on 127.0.0.1
and port 0 (concurrent jobs never collide) records it; the page embeds the recording with its own
playback bar and no external assets. viser's rich console is kept quiet while any recording runs
(`record_scene`); frames are capped (`max_frames`), so the page stays near viser's ~0.8 MB client
(docs/simulation.md).
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

import numpy as np
import rich
import viser
import viser.transforms as vtf

from app.kinematics import nao
from app.simulation.board import BoardPlacement
from app.simulation.mjcf import LINK_RADIUS, Pen
from app.simulation.simulate import SimulationResult

ARM_COLOR = (205, 208, 216)
JOINT_COLOR = (120, 124, 135)
PEN_COLOR = (30, 60, 200)
INK_COLOR = (10, 10, 10)
PLANNED_COLOR = (170, 170, 170)
BOARD_COLOR = (245, 245, 240)
INK_LIFT = 0.0003  # m above the paper, so the ink is not hidden in the board's surface


def _quat_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """wxyz of the shortest rotation taking unit vector a to unit vector b."""
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    axis = np.cross(a, b)
    s = np.linalg.norm(axis)
    c = float(a @ b)
    if s < 1e-12:
        if c > 0:
            return np.array([1.0, 0.0, 0.0, 0.0])
        perpendicular = np.cross(a, [1.0, 0.0, 0.0])
        if np.linalg.norm(perpendicular) < 1e-6:
            perpendicular = np.cross(a, [0.0, 1.0, 0.0])
        return vtf.SO3.exp(np.pi * perpendicular / np.linalg.norm(perpendicular)).wxyz
    return vtf.SO3.exp(axis / s * np.arctan2(s, c)).wxyz


def _joint_wxyz(axis: tuple[float, float, float], angle: float) -> np.ndarray:
    return vtf.SO3.exp(np.asarray(axis, dtype=float) * angle).wxyz


def _add_rod(scene, name: str, start: np.ndarray, end: np.ndarray, radius: float, color) -> None:
    """A cylinder from start to end (parent coordinates), with ball ends."""
    seg = np.asarray(end, float) - np.asarray(start, float)
    length = float(np.linalg.norm(seg))
    if length > 1e-6:
        scene.add_cylinder(name, radius=radius, height=length, color=color,
                           wxyz=_quat_between(np.array([0.0, 0.0, 1.0]), seg),
                           position=tuple(np.asarray(start, float) + seg / 2), radial_segments=20)
    scene.add_icosphere(name + "_end", radius=radius, color=color, position=tuple(np.asarray(end, float)),
                        subdivisions=2)


_quiet_lock = threading.Lock()
_quiet_count = 0
_quiet_before = False


@contextmanager
def quiet_viser() -> Iterator[None]:
    """Silence viser's rich prints for the duration (re-entrant and thread-safe; docs/simulation.md)."""
    global _quiet_count, _quiet_before
    console = rich.get_console()
    with _quiet_lock:
        if _quiet_count == 0:
            _quiet_before = console.quiet
            console.quiet = True
        _quiet_count += 1
    try:
        yield
    finally:
        with _quiet_lock:
            _quiet_count -= 1
            if _quiet_count == 0:
                console.quiet = _quiet_before


def frame_times(result: SimulationResult, fps: float, max_frames: int) -> np.ndarray:
    """Frame instants over the simulated run: `fps`, lowered if needed to stay within `max_frames`."""
    t0, t1 = float(result.times[0]), float(result.times[-1])
    count = int(np.floor((t1 - t0) * fps)) + 1
    count = max(2, min(count, max_frames))
    return np.linspace(t0, t1, count)


def _thin(points: np.ndarray, spacing: float) -> np.ndarray:
    """Keep points at least `spacing` apart along the polyline, and its last point."""
    if len(points) <= 2:
        return points
    keep = [0]
    for i in range(1, len(points) - 1):
        if np.linalg.norm(points[i] - points[keep[-1]]) >= spacing:
            keep.append(i)
    keep.append(len(points) - 1)
    return points[keep]


def record_scene(result: SimulationResult, board: BoardPlacement, pen: Pen | None = None,
                 fps: float = 25.0, max_frames: int = 1500, ink_spacing: float = 0.0003,
                 title: str | None = None, dark_mode: bool = False, speed: float = 1.0,
                 progress: Callable[[float], None] | None = None) -> str:
    """The recorded 3-D playback of a simulated drawing, as one standalone HTML page.

    ``speed`` plays it back that many times faster than the arm drew (the frames are the same, the
    pauses between them shorter); ``progress`` is told the share of frames recorded so far.
    """
    pen = pen or Pen()
    times = frame_times(result, fps, max_frames)
    angles = np.column_stack([np.interp(times, result.times, result.angles[:, j])
                              for j in range(result.angles.shape[1])])
    frame_of_sample = np.searchsorted(times, result.times, side="left")

    with quiet_viser():
        return _record(result, board, pen, times, angles, frame_of_sample, ink_spacing, title, dark_mode,
                       max(speed, 1e-3), progress)


def _record(result: SimulationResult, board: BoardPlacement, pen: Pen, times: np.ndarray, angles: np.ndarray,
            frame_of_sample: np.ndarray, ink_spacing: float, title: str | None, dark_mode: bool,
            speed: float, progress: Callable[[float], None] | None) -> str:
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        scene = server.scene
        scene.set_up_direction("+z")
        # Frame the drawing and the arm above it: look from the robot's front right, down at the strokes.
        drawn_at = (np.vstack(result.planned_strokes).mean(axis=0) if result.planned_strokes
                    else board.centre)
        centre = board.to_torso(np.array([[*drawn_at[:2], 0.0]]))[0]
        server.initial_camera.position = tuple(centre + np.array([0.09, -0.17, 0.12]))
        server.initial_camera.look_at = tuple(centre + np.array([-0.04, 0.0, 0.03]))
        server.initial_camera.near = 0.005

        board_mid = board.to_torso(np.array([[board.width / 2, board.height / 2, -board.thickness / 2]]))[0]
        scene.add_box("/board", dimensions=(board.width, board.height, board.thickness), color=BOARD_COLOR,
                      wxyz=vtf.SO3.from_matrix(board.rotation).wxyz, position=tuple(board_mid))
        scene.add_box("/torso", dimensions=(0.09, 0.12, 0.18), color=ARM_COLOR, position=(-0.005, 0.0, 0.02))
        planned = [s for s in result.planned_strokes if len(s) >= 2]
        if planned:
            segs = np.concatenate([np.stack([s[:-1], s[1:]], axis=1) for s in planned])
            pts = board.to_torso(np.column_stack([segs.reshape(-1, 2),
                                                  np.full(len(segs) * 2, INK_LIFT / 2)]))
            scene.add_line_segments("/planned", points=pts.reshape(-1, 2, 3), colors=PLANNED_COLOR,
                                    thickness=0.0004)
        if title:
            scene.add_label("/title", title, position=tuple(board.to_torso(
                np.array([[0.0, board.height + 0.01, 0.0]]))[0]))

        # The arm: a frame per joint, nested like the chain, with the link drawn in its frame.
        joints = []
        path = ""
        for i, joint in enumerate(nao.RIGHT_ARM):
            path += f"/{joint.name}"
            handle = scene.add_frame(path, show_axes=False, position=tuple(map(float, joint.parent_offset)),
                                     wxyz=_joint_wxyz(joint.axis, float(angles[0, i])))
            joints.append(handle)
            end = (np.asarray(nao.RIGHT_ARM[i + 1].parent_offset, float) if i + 1 < len(nao.RIGHT_ARM)
                   else np.asarray(nao.GRIPPER_OFFSET, float))
            radius = LINK_RADIUS.get(joint.child_link, 0.02)
            scene.add_icosphere(path + "/joint", radius=radius * 1.05, color=JOINT_COLOR, subdivisions=2)
            if np.linalg.norm(end) > 1e-6:
                _add_rod(scene, path + "/link", np.zeros(3), end, radius * 0.9, ARM_COLOR)
        grip = np.asarray(nao.GRIPPER_OFFSET, float)
        tip = grip + pen.tip_offset
        _add_rod(scene, path + "/pen", grip - 0.015 * pen.unit_axis, tip, pen.radius, PEN_COLOR)
        scene.add_icosphere(path + "/pen_tip", radius=pen.tip_radius, color=INK_COLOR,
                            position=tuple(tip), subdivisions=1)

        serializer = server.get_scene_serializer()
        contact = result.contact
        ink_board = result.tip_board[:, :2]
        dt = (float(times[1] - times[0]) if len(times) > 1 else 0.0) / speed
        every = max(len(times) // 50, 1)
        for k in range(len(times)):
            if progress is not None and k % every == 0:
                progress(k / len(times))
            with server.atomic():
                for i, handle in enumerate(joints):
                    handle.wxyz = _joint_wxyz(nao.RIGHT_ARM[i].axis, float(angles[k, i]))
                # Ink laid down since the previous frame: consecutive contact samples.
                idx = np.flatnonzero(frame_of_sample == k)
                if len(idx):
                    lo = max(int(idx[0]) - 1, 0)
                    hi = int(idx[-1]) + 1
                    _add_ink(scene, f"/ink/{k:05d}", ink_board[lo:hi], contact[lo:hi], board, ink_spacing)
            if k + 1 < len(times):
                serializer.insert_sleep(dt)
        return serializer.as_html(dark_mode=dark_mode)
    finally:
        server.stop()


def _add_ink(scene, name: str, xy: np.ndarray, contact: np.ndarray, board: BoardPlacement,
             spacing: float) -> None:
    """Line segments along each run of contact in a window of samples."""
    segments = []
    f = np.concatenate([[False], contact, [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(f))
    for a, b in zip(edges[::2], edges[1::2]):
        run = _thin(xy[a:b], spacing)
        if len(run) >= 2:
            segments.append(np.stack([run[:-1], run[1:]], axis=1))
    if not segments:
        return
    segs = np.concatenate(segments)
    pts = board.to_torso(np.column_stack([segs.reshape(-1, 2), np.full(len(segs) * 2, INK_LIFT)]))
    scene.add_line_segments(name, points=pts.reshape(-1, 2, 3).astype(np.float32), colors=INK_COLOR,
                            thickness=0.0006)
