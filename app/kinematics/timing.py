"""Joint-velocity limits for time-parameterising a joint path (URDF limits of ``nao.py``)."""

from __future__ import annotations

import numpy as np

from app.kinematics.nao import VELOCITY_LIMIT


def min_segment_durations(angles, *, speed_fraction: float = 1.0) -> np.ndarray:
    """Shortest time (s) for each step of a joint path (N, 5) -> (N - 1,), no joint above its limit.

    ``speed_fraction`` in (0, 1] scales every URDF velocity limit (NAOqi's fractionMaxSpeed).
    """
    q = np.asarray(angles, dtype=float)
    if q.ndim != 2 or q.shape[1] != len(VELOCITY_LIMIT):
        raise ValueError(f"angles must have shape (N, {len(VELOCITY_LIMIT)})")
    if not 0 < speed_fraction <= 1:
        raise ValueError("speed_fraction must be in (0, 1]")
    return np.max(np.abs(np.diff(q, axis=0)) / (VELOCITY_LIMIT * speed_fraction), axis=1)
