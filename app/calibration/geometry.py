"""Shared geometry of the board -> torso calibration: input checks, the board plane, affine fits.

Board frame: right-handed, metres, x and y in the board surface, z out of the board on the side
the pen lifts to (up off a table). The calibration pairs usually all lie on the board (z = K), so
the z column of any 3-D transform fitted to them is unobservable. Every method here therefore fits
in the board plane's own coordinates (a, b) and completes the missing column from the plane normal:
the image of the normal is the cross product of the images of the two in-plane axes, scaled to
their geometric-mean length. That is exact for rigid and similarity transforms (a rotation maps
u1 x u2 to R u1 x R u2) and gives a proper, invertible 4x4 for any non-degenerate affine one. It
assumes the torso frame is right-handed too (the mapping keeps orientation), which both are.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Relative singular-value thresholds of the centred board points.
COLLINEAR_TOL = 1e-3  # second/first below this: the points span a line, not a plane
PLANAR_TOL = 1e-5  # third/first below this: the points lie on one plane (the usual case)


def as_points(name: str, points: object) -> np.ndarray:
    """``points`` as a finite float (N, 3) array, or a ValueError naming ``name``."""
    try:
        arr = np.asarray(points, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric (N, 3) points") from exc
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise ValueError(f"{name} must have shape (N, 3), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinite values")
    return arr


def check_pairs(board: object, robot: object) -> tuple[np.ndarray, np.ndarray]:
    b = as_points("board", board)
    r = as_points("robot", robot)
    if b.shape != r.shape:
        raise ValueError(f"board {b.shape} and robot {r.shape} must hold the same number of points")
    return b, r


@dataclass(frozen=True)
class BoardFrame:
    """Centroid and principal axes of a set of board points.

    ``basis`` columns are u1, u2, u3 = u1 x u2 (right-handed); when ``planar`` the points lie in
    the plane spanned by u1, u2 and u3 is its normal.
    """

    origin: np.ndarray  # (3,)
    basis: np.ndarray  # (3, 3), columns
    planar: bool

    @classmethod
    def of(cls, board: np.ndarray) -> BoardFrame:
        origin = board.mean(axis=0)
        centred = board - origin
        _, s, vt = np.linalg.svd(centred, full_matrices=True)
        s = np.concatenate([s, np.zeros(3 - len(s))])
        if s[0] == 0.0 or s[1] <= COLLINEAR_TOL * s[0]:
            raise ValueError("board points are collinear (or coincide): they do not span the board plane")
        u1, u2 = vt[0], vt[1]
        basis = np.column_stack([u1, u2, np.cross(u1, u2)])
        return cls(origin=origin, basis=basis, planar=bool(s[2] <= PLANAR_TOL * s[0]))

    @property
    def dims(self) -> int:
        """Number of board coordinates the data determine: 2 on a plane, else 3."""
        return 2 if self.planar else 3

    def to_local(self, points: np.ndarray) -> np.ndarray:
        """Board points -> (a, b, c) along u1, u2, u3 from the centroid (c = offset off the plane)."""
        return (points - self.origin) @ self.basis

    def complete(self, m: np.ndarray, t: np.ndarray) -> np.ndarray:
        """4x4 board -> robot matrix from robot = m @ local[:dims] + t (m is 3 x dims).

        On a plane, m's missing third column is the normal's image, cross(m1, m2) / sqrt(|.|).
        """
        if self.planar:
            n = np.cross(m[:, 0], m[:, 1])
            norm = float(np.linalg.norm(n))
            # |m1 x m2| = |m1| |m2| sin(angle): near zero, the plane's image is a line
            if norm <= COLLINEAR_TOL * np.linalg.norm(m[:, 0]) * np.linalg.norm(m[:, 1]) or norm == 0.0:
                raise ValueError("robot points are collinear: the board plane maps to a line")
            m = np.column_stack([m[:, 0], m[:, 1], n / np.sqrt(norm)])
        a = m @ self.basis.T
        h = np.eye(4)
        h[:3, :3] = a
        h[:3, 3] = t - a @ self.origin
        return h


def apply_matrix(matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4x4 homogeneous transform to (N, 3) points, dividing by w (projective-safe)."""
    p = np.asarray(points, dtype=float)
    q = p @ matrix[:3, :3].T + matrix[:3, 3]
    w = p @ matrix[3, :3] + matrix[3, 3]
    return q / w[:, None]


def fit_affine(board: np.ndarray, robot: np.ndarray) -> np.ndarray:
    """Least-squares affine board -> robot 4x4 (eqs. 4.15-4.17 over all pairs), plane completed."""
    frame = BoardFrame.of(board)
    local = frame.to_local(board)[:, : frame.dims]
    design = np.column_stack([local, np.ones(len(local))])
    if len(board) < design.shape[1]:
        raise ValueError(f"an affine fit needs at least {design.shape[1]} pairs here, got {len(board)}")
    coef, *_ = np.linalg.lstsq(design, robot, rcond=None)
    return frame.complete(coef[:-1].T, coef[-1])
