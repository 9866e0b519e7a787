"""Shared result type and constants of the right-arm IK solvers."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Tolerance (m) on the gripper position under which a point counts as reached.
POSITION_TOLERANCE = 1e-5

# A comfortable drawing posture: the numeric IK's null-space target (by default only its two yaws
# are pulled on) and the closed form's branch reference and fixed yaws. It puts r_gripper at
# (0.143, -0.093, -0.002) m, the middle of the default board (placement.py), elbow out to the side
# and forearm across the front. RElbowYaw = 0 makes RShoulderRoll and RElbowRoll parallel, the
# planar case thesis section 4.5 assumes, and of the elbow yaws tried (-2..2 rad) it lets the closed
# form reach the largest share (88 %) of the default drawing square.
DRAWING_POSTURE = np.array([0.55, -0.5, 0.0, 1.15, 0.0])


@dataclass(frozen=True)
class IKResult:
    angles: np.ndarray  # (N, 5) rad, joint order of nao.JOINT_NAMES, always within the URDF limits
    position_error: np.ndarray  # (N,) m, |fk(angles) - target|
    reachable: np.ndarray  # (N,) bool, position_error <= tolerance
    iterations: np.ndarray  # (N,) int, solver iterations spent on each point (0 for the closed form)

    def __len__(self) -> int:
        return len(self.angles)


def as_points(points) -> tuple[np.ndarray, bool]:
    p = np.asarray(points, dtype=float)
    if p.shape[-1] != 3 or p.ndim not in (1, 2):
        raise ValueError(f"points must have shape (3,) or (N, 3), got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError("points must be finite")
    return np.atleast_2d(p), p.ndim == 1


def wrap(angle):
    """Angles into [-pi, pi)."""
    return (np.asarray(angle) + np.pi) % (2 * np.pi) - np.pi

