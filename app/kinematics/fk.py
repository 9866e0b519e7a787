"""Forward kinematics and the end-effector Jacobian of the NAO V5 right arm (thesis section 4.4.2).

The chain is the URDF's, not the thesis's DH Table 4.4.1 (which drops the 15 mm elbow offset, the
12.13 mm hand drop and the shoulder offset, see ``nao.py``):

    p = s + Ry(q1) Rz(q2) [e + Rx(q3) Rz(q4) [w + Rx(q5) g]]

with s the shoulder origin in the torso, e the elbow offset, w the lower arm and g the end-effector
point in the r_wrist frame: by default ``GRIPPER_OFFSET`` (the contract's ``r_gripper``), or any
``tool_offset`` (a pen tip is GRIPPER_OFFSET plus the pen, app/simulation/mjcf.Pen.tool_offset).
Everything is vectorised over a batch of joint vectors (N, 5) and written out component by
component, because the numeric IK calls it once per iteration on whole drawing paths.
"""

from __future__ import annotations

import numpy as np

from app.kinematics.nao import GRIPPER_OFFSET, LINK_NAMES, RIGHT_ARM

_S = RIGHT_ARM[0].parent_offset
_E = RIGHT_ARM[2].parent_offset
_W = RIGHT_ARM[4].parent_offset
_G: tuple[float, float, float] = tuple(float(c) for c in GRIPPER_OFFSET)

# The closed-form expressions below hard-code the URDF's axes and zero offsets; fail loudly if the
# chain data ever changes shape.
assert [j.axis for j in RIGHT_ARM] == [(0, 1, 0), (0, 0, 1), (1, 0, 0), (0, 0, 1), (1, 0, 0)]
assert RIGHT_ARM[1].parent_offset == RIGHT_ARM[3].parent_offset == (0.0, 0.0, 0.0)
assert _W[1] == _W[2] == _E[2] == 0.0


def as_tool(tool_offset) -> tuple[float, float, float]:
    """The end-effector point in the r_wrist frame as three floats (default ``GRIPPER_OFFSET``)."""
    if tool_offset is None:
        return _G
    g = np.asarray(tool_offset, dtype=float)
    if g.shape != (3,) or not np.all(np.isfinite(g)):
        raise ValueError(f"tool_offset must be 3 finite numbers (m, r_wrist frame), got {g.shape}")
    return float(g[0]), float(g[1]), float(g[2])


def _as_batch(angles) -> tuple[np.ndarray, bool]:
    q = np.asarray(angles, dtype=float)
    if q.shape[-1] != 5 or q.ndim not in (1, 2):
        raise ValueError(f"angles must have shape (5,) or (N, 5), got {q.shape}")
    return np.atleast_2d(q), q.ndim == 1


def fk_components(q1, q2, q3, q4, q5, *, jacobian: bool = True, tool: tuple[float, float, float] = _G):
    """End-effector position (px, py, pz) and, if asked, the 3x5 Jacobian as a nested list of arrays.

    Inputs are 1-D arrays of equal length (one per joint); J[r][c] is d p_r / d q_c. ``tool`` is the
    end-effector point (gx, gy, gz) in the r_wrist frame, as ``as_tool`` gives it.
    """
    c1, s1 = np.cos(q1), np.sin(q1)
    c2, s2 = np.cos(q2), np.sin(q2)
    c3, s3 = np.cos(q3), np.sin(q3)
    c4, s4 = np.cos(q4), np.sin(q4)
    c5, s5 = np.cos(q5), np.sin(q5)
    gx, gy, gz = tool

    # v = w + Rx(q5) g, in the forearm frame
    vx = _W[0] + gx
    vy = gy * c5 - gz * s5
    vz = gy * s5 + gz * c5
    # u4 = Rz(q4) v
    u4x = c4 * vx - s4 * vy
    u4y = s4 * vx + c4 * vy
    # t = Rx(q3) u4 (the lower arm + hand seen from the elbow, bicep frame)
    ty = c3 * u4y - s3 * vz
    tz = s3 * u4y + c3 * vz
    # u2 = Rz(q2) (e + t)
    u3x = _E[0] + u4x
    u3y = _E[1] + ty
    u2x = c2 * u3x - s2 * u3y
    u2y = s2 * u3x + c2 * u3y
    u2z = tz
    # p = s + Ry(q1) u2
    rx = c1 * u2x + s1 * u2z
    rz = c1 * u2z - s1 * u2x
    px = _S[0] + rx
    py = _S[1] + u2y
    pz = _S[2] + rz
    if not jacobian:
        return (px, py, pz), None

    def r12(x, y, z):  # Ry(q1) Rz(q2) applied to a bicep-frame vector
        a = c2 * x - s2 * y
        b = s2 * x + c2 * y
        return c1 * a + s1 * z, b, c1 * z - s1 * a

    # Each column is (joint axis) x (lever), rotated into the torso frame.
    j1 = (rz, np.zeros_like(rz), -rx)  # y x r
    j2 = (-c1 * u2y, u2x, s1 * u2y)  # Ry(q1) (z x u2)
    j3 = r12(np.zeros_like(tz), -tz, ty)  # x x t
    # z x u4, then Rx(q3)
    j4 = r12(-u4y, c3 * u4x, s3 * u4x)
    # x x (Rx(q5) g) = (0, -vz, vy), then Rz(q4), Rx(q3)
    b5 = -vz
    c5_ = vy
    a4, b4 = -s4 * b5, c4 * b5
    j5 = r12(a4, c3 * b4 - s3 * c5_, s3 * b4 + c3 * c5_)
    J = [[j1[r], j2[r], j3[r], j4[r], j5[r]] for r in range(3)]
    return (px, py, pz), J


def fk(angles, tool_offset=None) -> np.ndarray:
    """Torso-frame position (m) of the end effector: (N, 5) -> (N, 3), or (5,) -> (3,).

    tool_offset: the end-effector point in the r_wrist frame (m); default ``GRIPPER_OFFSET``,
    i.e. ``r_gripper``.
    """
    q, single = _as_batch(angles)
    (px, py, pz), _ = fk_components(*q.T, jacobian=False, tool=as_tool(tool_offset))
    p = np.stack([px, py, pz], axis=-1)
    return p[0] if single else p


def jacobian(angles, tool_offset=None) -> np.ndarray:
    """Analytic Jacobian of the end-effector position, d p / d q: (N, 5) -> (N, 3, 5), or (5,) -> (3, 5)."""
    q, single = _as_batch(angles)
    _, J = fk_components(*q.T, tool=as_tool(tool_offset))
    out = np.stack([np.stack(row, axis=-1) for row in J], axis=1)
    return out[0] if single else out


def fk_and_jacobian(angles, tool_offset=None) -> tuple[np.ndarray, np.ndarray]:
    q, single = _as_batch(angles)
    (px, py, pz), J = fk_components(*q.T, tool=as_tool(tool_offset))
    p = np.stack([px, py, pz], axis=-1)
    out = np.stack([np.stack(row, axis=-1) for row in J], axis=1)
    return (p[0], out[0]) if single else (p, out)


def _rotation(axis: tuple[float, float, float], q: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations about a unit coordinate axis (Rodrigues)."""
    k = np.asarray(axis, dtype=float)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    c, s = np.cos(q)[:, None, None], np.sin(q)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def link_frames(angles, tool_offset=None) -> np.ndarray:
    """Torso-frame poses of every link, for drawing the arm: (N, 5) -> (N, 6, 4, 4).

    Frames in ``nao.LINK_NAMES`` order: RShoulder, RBicep, RElbow, RForeArm, r_wrist, r_gripper;
    the origin of each is its joint (the last is the gripper point itself, or the ``tool_offset``
    point of the r_wrist frame if one is given; its axes are the r_wrist frame's either way).
    """
    q, single = _as_batch(angles)
    n = len(q)
    frames = np.empty((n, len(LINK_NAMES), 4, 4))
    T = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
    for i, joint in enumerate(RIGHT_ARM):
        T[:, :3, 3] += T[:, :3, :3] @ np.asarray(joint.parent_offset)
        T[:, :3, :3] = T[:, :3, :3] @ _rotation(joint.axis, q[:, i])
        frames[:, i] = T
    T[:, :3, 3] += T[:, :3, :3] @ np.asarray(as_tool(tool_offset))
    frames[:, -1] = T
    return frames[0] if single else frames
