"""Board -> torso calibration (thesis section 4.3.3-4.3.6): fit the 4x4 matrix T2 of eq. 4.3.

``calibrate(method, board, robot)`` fits board points (N, 3) to the robot end-effector points
measured for them (N, 3, metres) and returns a :class:`Calibration`: the 4x4 homogeneous matrix,
``transform(points)``, per-axis residuals on the fitted pairs and per-axis leave-one-out errors
(each pair predicted by a fit made without it, the honest figure for a new board point).

Methods (``METHODS``):

- ``least_squares``: the affine map x' = A x + t by least squares over all pairs (eqs. 4.15-4.17's
  twelve coefficients solved jointly). Chosen as ``least_squares`` over ``rigid`` because it is
  exact for any affine relation, so it also absorbs the scale and shear errors of the robot's own
  kinematics (on Table 4.3.1 its in-plane scales are 0.98 and 1.06), and no affine map has smaller
  residuals. With few, noisy pairs ``rigid`` (6 parameters instead of 9) generalises a little
  better: leave-one-out on Table 4.3.1, 1.55/1.57/0.84 mm against 1.73/1.73/0.88 mm.
- ``rigid``: rotation + translation (eqs. 4.7-4.9, the thesis's own model: "scaling will not play
  any role") by the Kabsch/Umeyama SVD, with the reflection check (det = -1 -> flip the weakest
  axis, giving the best proper rotation).
- ``four_point`` (section 4.3.5): eq. 4.18 solved from four pairs. The thesis inverts the 4x4 of
  rows [x y z 1], which is singular because every board point has z = K (the z column is K times
  the ones column). Here the four rows are [a b 1] in the board plane's coordinates: four
  equations, three unknowns per axis, solved by least squares; the z column is completed from the
  plane normal (geometry.py). When the board points are not coplanar the literal 4x4 system is
  solved. With more than four pairs the four used are the D-optimal ones (largest
  det(X^T X) of their design rows: the best-conditioned fit), found by greedy choice plus point
  exchange; ``indices=[...]`` overrides. Residuals are evaluated on all pairs.
- ``fundamental`` (section 4.3.4, Algorithm 1): see :func:`fit_fundamental` for what the thesis's
  algorithm gets wrong and what is computed instead (a Hartley-normalised DLT of the projective
  4x4 transform).
- ``ann`` (section 4.3.6): see ann.py.

Every fit works in the board plane's own coordinates and completes the unobservable z column from
the plane normal (geometry.py), so each method returns a proper invertible 4x4.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .ann import fit_ann
from .geometry import PLANAR_TOL, BoardFrame, apply_matrix, check_pairs, fit_affine

Predict = Callable[[np.ndarray], np.ndarray]
SQRT3 = float(np.sqrt(3.0))


# ---------------------------------------------------------------- the methods

def fit_least_squares(board: np.ndarray, robot: np.ndarray) -> tuple[np.ndarray, Predict, dict]:
    matrix = fit_affine(board, robot)
    return matrix, _matrix_predict(matrix), {"model": "affine"}


def fit_rigid(board: np.ndarray, robot: np.ndarray) -> tuple[np.ndarray, Predict, dict]:
    """Kabsch/Umeyama: the rotation R and translation t minimising sum |R b + t - r|^2."""
    BoardFrame.of(board)  # rejects collinear points, for which the rotation is not determined
    cb, cr = board.mean(axis=0), robot.mean(axis=0)
    u, s, vt = np.linalg.svd((robot - cr).T @ (board - cb))
    d = 1.0 if np.linalg.det(u @ vt) > 0 else -1.0
    rotation = u @ np.diag([1.0, 1.0, d]) @ vt
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = cr - rotation @ cb
    # On coplanar data the third singular value is 0 and the flip is free, not a reflection.
    reflection = bool(d < 0 and s[2] > PLANAR_TOL * s[0])
    return matrix, _matrix_predict(matrix), {"model": "rigid", "reflection_corrected": reflection}


def fit_four_point(board: np.ndarray, robot: np.ndarray, *,
                   indices: list[int] | None = None) -> tuple[np.ndarray, Predict, dict]:
    if indices is None:
        chosen = select_spread(board)
    else:
        chosen = np.asarray(indices, dtype=int)
        if (chosen.ndim != 1 or len(set(chosen.tolist())) != 4
                or chosen.min() < 0 or chosen.max() >= len(board)):
            raise ValueError(f"four_point: indices must be 4 distinct pair indices in [0, {len(board)})")
    matrix = fit_affine(board[chosen], robot[chosen])  # eq. 4.18 in plane coordinates
    return matrix, _matrix_predict(matrix), {"model": "affine", "indices": sorted(chosen.tolist())}


def select_spread(board: np.ndarray, k: int = 4) -> np.ndarray:
    """Indices of the k board points whose affine design rows maximise det(X^T X) (D-optimal).

    Greedy start (each step adds the point maximising the pseudo-determinant), then the best
    single-point exchange while one improves; ties go to the lowest index, so it is deterministic.
    """
    frame = BoardFrame.of(board)
    n = len(board)
    if n < k:
        raise ValueError(f"need at least {k} board points, got {n}")
    design = np.column_stack([frame.to_local(board)[:, : frame.dims], np.ones(n)])
    design /= np.abs(design).max(axis=0)  # comparable columns; the determinant ratio is unchanged
    rank = design.shape[1]

    def volumes(sets: np.ndarray) -> np.ndarray:  # (M, size) index sets -> pseudo-determinants
        s = np.linalg.svd(design[sets], compute_uv=False)[:, : min(sets.shape[1], rank)]
        return np.prod(s**2, axis=1)

    chosen = [int(np.argmax(np.linalg.norm(design[:, :-1], axis=1)))]
    while len(chosen) < k:
        v = volumes(np.column_stack([np.tile(chosen, (n, 1)), np.arange(n)]))
        v[chosen] = -1.0
        chosen.append(int(np.argmax(v)))
    chosen_arr = np.array(chosen)
    best = float(volumes(chosen_arr[None, :])[0])
    while True:
        trials = np.tile(chosen_arr, (k * n, 1))
        trials[np.arange(k * n), np.repeat(np.arange(k), n)] = np.tile(np.arange(n), k)
        v = volumes(trials)
        v[np.isin(np.tile(np.arange(n), k), chosen_arr)] = -1.0  # swapping in a chosen point
        i = int(np.argmax(v))
        if v[i] <= best * (1.0 + 1e-12):
            return np.sort(chosen_arr)
        chosen_arr, best = trials[i], float(v[i])


def fit_fundamental(board: np.ndarray, robot: np.ndarray) -> tuple[np.ndarray, Predict, dict]:
    """Hartley-normalised DLT of the projective transform x' ~ H x (what Algorithm 1 can mean).

    Where the thesis's section 4.3.4 / Algorithm 1 is wrong:

    - Eq. 4.11, P'^T F P = 0, is the epipolar (bilinear) constraint of stereo vision: it says P'
      lies on the plane F P, it does not map P to P'. It even contradicts eq. 4.10: if P' = F P then
      P'^T F P = |P'|^2 >= 1 (homogeneous, last coordinate 1), never 0. So the F of eqs. 4.13-4.14
      cannot serve as the point mapping T2; a point mapping needs x' ~ H x, 3 equations per pair:
      x'_k (h_4 . x) - h_k . x = 0, k = 1..3.
    - Step 3 takes norms of the raw points; they must be of the centred points of step 2.
    - Step 6 builds T^beta with Scale^eta; it must use Scale^beta.
    - Step 8's row has 13 entries: it drops z_i and 1 of eq. 4.14 (16 unknowns), and one row
      per pair is the epipolar equation, not the three point-mapping equations.
    - Steps 9-10 take eigenvectors of the non-square N x 16 matrix A; it is the right singular
      vector of A for the smallest singular value (eigenvector of A^T A).
    - Steps 12-13 force rank 3, as one does for a 3x3 fundamental matrix (whose epipole makes it
      rank 2); a point mapping must be invertible (rank 4), and step 13's U x [l1 l2 l3 0]^T x
      Psi^t is a rank-1 outer product anyway. Dropped.
    - Step 14, F <- T^beta F T^eta, misses the inverse and has the order wrong: with
      x'_n = T^eta x' and x_n = T^beta x, x' ~ (T^eta)^-1 H_n T^beta x.
    - With all board points at z = K the 16-column system is rank-deficient (z-columns are K
      times the others), so its null vector is not unique: the same coplanar degeneracy as the
      four-point method. Here the DLT is done in the board plane's coordinates (a 4x3 projective
      map of the plane, 11 unknowns, >= 4 pairs) and the normal column is completed from the
      Jacobian of the fitted map at the centroid (exact for affine maps).
    - The complexity of the SVD of an N x 16 matrix is O(N 16^2), linear in N, not N^3.

    Normalisation follows steps 1-7 correctly: each side centred on its centroid and scaled so
    the mean distance to it is sqrt(3). With N = 4 coplanar pairs there are 12 equations for 11
    unknowns; a second near-zero singular value means the points are degenerate (e.g. three
    collinear) and raises.

    Caution: the projective model has 2 more degrees of freedom than an affine one and uses them
    on noise. On Table 4.3.1 it fits the pairs best (leave-one-out 1.25/1.53/0.89 mm) but with a
    27 % change of w across the data, and at the unsampled corner (32, 15) cm of the drawing
    rectangle it departs 13 mm from the rigid fit. ``info["perspective"]`` reports that change.
    """
    frame = BoardFrame.of(board)
    dims = frame.dims
    local = frame.to_local(board)[:, :dims]  # centred: steps 1-2
    s_b = SQRT3 / np.mean(np.linalg.norm(local, axis=1))  # steps 3-5
    c_r = robot.mean(axis=0)
    s_r = SQRT3 / np.mean(np.linalg.norm(robot - c_r, axis=1))
    if not np.isfinite(s_r):
        raise ValueError("fundamental: robot points coincide")
    x = np.column_stack([local * s_b, np.ones(len(local))])  # step 7
    xr = (robot - c_r) * s_r
    m = dims + 1
    needed = 4 * m - 1  # unknowns up to scale
    if 3 * len(board) < needed:
        raise ValueError(f"fundamental needs at least {-(-needed // 3)} pairs here, got {len(board)}")
    a = np.zeros((3 * len(board), 4 * m))
    for k in range(3):  # x'_k (h_4 . x) - h_k . x = 0
        a[k::3, k * m:(k + 1) * m] = -x
        a[k::3, 3 * m:] = xr[:, k:k + 1] * x
    if len(a) < a.shape[1]:  # 4m - 1 equations: pad so the reduced SVD keeps the null vector
        a = np.vstack([a, np.zeros((a.shape[1] - len(a), a.shape[1]))])
    _, s, vt = np.linalg.svd(a, full_matrices=False)
    if s[needed - 1] <= 1e-8 * s[0]:
        raise ValueError("fundamental: degenerate pairs (e.g. three collinear), "
                         "the DLT has no unique solution")
    hn = vt[-1].reshape(4, m)
    if frame.planar:  # complete the normal column from the map's Jacobian at the centroid
        x0, w0 = hn[:3, 2], hn[3, 2]
        if abs(w0) <= 1e-12 * np.abs(hn).max():
            raise ValueError("fundamental: the fit maps the board centroid to infinity")
        ja = (hn[:3, 0] * w0 - x0 * hn[3, 0]) / w0**2
        jb = (hn[:3, 1] * w0 - x0 * hn[3, 1]) / w0**2
        n = np.cross(ja, jb)
        norm = float(np.linalg.norm(n))
        if norm == 0.0:
            raise ValueError("fundamental: robot points are collinear")
        hn = np.column_stack([hn[:, 0], hn[:, 1], np.append(n / np.sqrt(norm) * w0, 0.0), hn[:, 2]])
    t_board = np.eye(4)
    t_board[:3, :3] = s_b * frame.basis.T
    t_board[:3, 3] = -s_b * frame.basis.T @ frame.origin
    t_robot_inv = np.eye(4)
    t_robot_inv[:3, :3] *= 1.0 / s_r
    t_robot_inv[:3, 3] = c_r
    matrix = t_robot_inv @ hn @ t_board  # step 14, with the inverse
    if abs(matrix[3, 3]) > 1e-9 * np.abs(matrix).max():
        matrix = matrix / matrix[3, 3]  # the usual scale: last row [0 0 0 1] for an affine map
    else:  # the board origin maps to infinity: fix the scale at the centroid instead
        matrix = matrix / (matrix[3] @ np.append(frame.origin, 1.0))
    extent = float(np.max(np.linalg.norm(board - frame.origin, axis=1)))
    w_centroid = float(matrix[3] @ np.append(frame.origin, 1.0))
    # relative change of w from the centroid to the farthest pair: 0 for an affine map
    perspective = float(np.linalg.norm(matrix[3, :3]) * extent / abs(w_centroid))
    return matrix, _matrix_predict(matrix), {"model": "projective", "perspective": perspective}


def _matrix_predict(matrix: np.ndarray) -> Predict:
    return lambda points: apply_matrix(matrix, points)


# ---------------------------------------------------------------- registry and calibrate()

@dataclass(frozen=True)
class _Method:
    description: str
    min_pairs: int
    fit: Callable[..., tuple[np.ndarray, Predict, dict]]
    options: tuple[str, ...] = ()


_REGISTRY: dict[str, _Method] = {
    "four_point": _Method(
        "Four-point calibration (thesis 4.3.5): eq. 4.18 solved from the 4 best-spread pairs in "
        "board-plane coordinates (the thesis's 4x4 is singular for z = K), z column from the plane normal.",
        4, fit_four_point, ("indices",)),
    "fundamental": _Method(
        "Thesis 4.3.4 / Algorithm 1 done correctly: Hartley-normalised DLT of the projective 4x4 "
        "x' ~ H x (the thesis's epipolar x'^T F x = 0 does not map points).",
        4, fit_fundamental),
    "ann": _Method(
        "Thesis 4.3.6: 10-sigmoid-neuron network trained by Levenberg-Marquardt with early stopping; "
        "transform() uses the network, the matrix is the affine map that best fits it.",
        10, fit_ann, ("hidden", "seed", "val_fraction", "test_fraction", "max_epochs", "mu",
                      "max_fail", "goal", "grid")),
    "least_squares": _Method(
        "Affine least squares over all pairs (eqs. 4.15-4.17 jointly), z column from the plane normal.",
        3, fit_least_squares),
    "rigid": _Method(
        "Rotation + translation only (eqs. 4.7-4.9) by the Kabsch/Umeyama SVD with reflection check.",
        3, fit_rigid),
}

METHODS: dict[str, str] = {name: m.description for name, m in _REGISTRY.items()}
MIN_PAIRS: dict[str, int] = {name: m.min_pairs for name, m in _REGISTRY.items()}


@dataclass(frozen=True)
class Residuals:
    """Per-axis errors (x, y, z) of predicted minus measured robot points, metres."""

    mean_abs: np.ndarray
    rmse: np.ndarray
    max_abs: np.ndarray

    @classmethod
    def of(cls, errors: np.ndarray) -> Residuals:
        return cls(mean_abs=np.mean(np.abs(errors), axis=0), rmse=np.sqrt(np.mean(errors**2, axis=0)),
                   max_abs=np.max(np.abs(errors), axis=0))


@dataclass(frozen=True)
class Calibration:
    method: str
    matrix: np.ndarray  # (4, 4) board -> robot, homogeneous
    residuals: Residuals  # on the fitted pairs
    errors: np.ndarray  # (N, 3) predicted - measured on the fitted pairs
    loo_mean_abs: np.ndarray | None  # (3,), None when the method cannot refit with N - 1 pairs
    loo_errors: np.ndarray | None  # (N, 3) leave-one-out predicted - measured
    info: dict = field(default_factory=dict)
    _predict: Predict = field(default=None, repr=False, compare=False)

    def transform(self, points: object) -> np.ndarray:
        """Board points (N, 3) or (3,) -> robot points, by the fitted method (the network for ann)."""
        p = np.asarray(points, dtype=float)
        single = p.ndim == 1
        out = self._predict(np.atleast_2d(p))
        return out[0] if single else out

    def to_dict(self) -> dict:
        """The contract's response body (plus ``max_abs``), plain lists of floats."""
        return {
            "method": self.method,
            "matrix": self.matrix.tolist(),
            "residuals": {"mean_abs": self.residuals.mean_abs.tolist(), "rmse": self.residuals.rmse.tolist(),
                          "max_abs": self.residuals.max_abs.tolist()},
            "loo_mean_abs": None if self.loo_mean_abs is None else self.loo_mean_abs.tolist(),
        }


def calibrate(method: str, board: object, robot: object, *, loo: bool = True, **opts: object) -> Calibration:
    """Fit ``method`` to the pairs and evaluate it; ValueError on bad input or degenerate pairs."""
    if method not in _REGISTRY:
        raise ValueError(f"unknown calibration method {method!r}; choose one of {sorted(_REGISTRY)}")
    spec = _REGISTRY[method]
    unknown = sorted(set(opts) - set(spec.options))
    if unknown:
        raise ValueError(f"{method} does not take option(s) {unknown}; it takes {list(spec.options)}")
    b, r = check_pairs(board, robot)
    if len(b) < spec.min_pairs:
        raise ValueError(f"{method} needs at least {spec.min_pairs} pairs, got {len(b)}")
    matrix, predict, info = spec.fit(b, r, **opts)
    errors = predict(b) - r
    loo_errors = None
    if loo:
        loo_errors, note = _leave_one_out(spec, b, r, opts)
        if note:
            info["loo_note"] = note
    return Calibration(method=method, matrix=matrix, residuals=Residuals.of(errors), errors=errors,
                       loo_mean_abs=None if loo_errors is None else np.mean(np.abs(loo_errors), axis=0),
                       loo_errors=loo_errors, info=info, _predict=predict)


def _leave_one_out(spec: _Method, board: np.ndarray, robot: np.ndarray,
                   opts: dict) -> tuple[np.ndarray | None, str | None]:
    n = len(board)
    if n - 1 < spec.min_pairs:
        return None, f"leave-one-out needs at least {spec.min_pairs + 1} pairs"
    if "indices" in opts:  # fixed four-point indices cannot survive removing one of them
        opts = {k: v for k, v in opts.items() if k != "indices"}
    errors = np.empty_like(robot)
    keep = np.ones(n, dtype=bool)
    for i in range(n):
        keep[i] = False
        try:
            _, predict, _ = spec.fit(board[keep], robot[keep], **opts)
        except ValueError as exc:
            return None, f"leave-one-out refit without pair {i} failed: {exc}"
        finally:
            keep[i] = True
        errors[i] = predict(board[i:i + 1])[0] - robot[i]
    return errors, None


def error_table(errors: np.ndarray, *, signed: bool = False) -> dict[str, np.ndarray]:
    """The thesis's table rows per axis: mean, std and variance (n - 1) and MSE of the errors.

    Tables 4.3.3/4.3.4 summarise absolute errors (``signed=False``), Table 4.3.6 signed ones.
    """
    e = np.asarray(errors, dtype=float)
    v = e if signed else np.abs(e)
    return {"mean": v.mean(axis=0), "std": v.std(axis=0, ddof=1), "variance": v.var(axis=0, ddof=1),
            "mse": np.mean(e**2, axis=0)}
