"""``witness_model``: a probabilistic model of what witnesses say about a person, learned from views.

The score is the posterior P(p | answers) under a uniform prior over the gallery: in [0, 1], summing
to 1. A coded attribute goes through a latent "perceived" value (how the face reads to lay witnesses,
learned with the witness confusion by EM from the training views grouped by person), which several
witnesses share instead of counting as independent; age and height have Gaussian error models with a
per-person offset. It assumes the suspect is in the gallery and the attributes independent given the
person: read it as relative weight, not a calibrated probability. The model, its shrinkage, the
vectorised evaluation and the explanation: docs/search.md (witness_model).
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from app import vocabulary as vocab
from app.search.gallery import (
    ATTRIBUTE_KEYS,
    CATEGORICAL_KEYS,
    CATEGORICAL_SIZES,
    CONFIDENCE_LABELS,
    GENDER_LABELS,
    EncodedDescription,
    Gallery,
    TrainingViews,
    age_bands_of,
    height_bands_of,
)
from app.search.methods.base import Method, Ranking, check_arguments, top_k_order

Perception = Literal["latent", "dirichlet", "none"]
_ORDINAL = {"face_tone"}
_GRID = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 1e6)  # Dirichlet strengths tried by LOO
_PSEUDO = 8.0  # latent model: strength of every shrinkage, in pseudo-observations
_Q_PRIOR = 0.8  # latent model: prior chance that a face reads as labelled
_BAND_PSEUDO_VIEWS = 10.0
_MIN_VARIANCE = 0.25  # (0.5 year or 0.5 cm)^2
_EM_ITERATIONS = 200
_EM_TOLERANCE = 1e-7  # relative change of the log-likelihood
AGE_GRID = np.arange(vocab.AGE.minimum, vocab.AGE.maximum + 1, dtype=np.float64)  # 1 year
# 0.1 cm: the records' resolution; at 0.5 cm the grid moved log-likelihoods by up to 0.33 once the
# calibrated witnesses' height error (SD ~2 cm) made the density steep (bench_search).
HEIGHT_STEP = 0.1
HEIGHT_GRID = np.arange(vocab.HEIGHT.minimum, vocab.HEIGHT.maximum + HEIGHT_STEP / 2, HEIGHT_STEP)
_GH_NODES, _GH_WEIGHTS = np.polynomial.hermite.hermgauss(9)
_N_COND = 3  # table index: 0 = condition not stated (pooled), 1 = viewed, 2 = forensic
# Attributes gathered together (one joint lookup table each, 2,646 / 3,780 / 101,384 entries, small enough
# to stay in cache): 3 gathers over the gallery per search instead of 10.
_GROUPS: tuple[tuple[str, ...], ...] = (("gender", "face_type", "face_tone", "special_mark"),
                                        ("eye_shape", "eyebrow", "lip", "nose"), ("age", "height_cm"))


def _index_size(key: str) -> int:
    """Length of an attribute's likelihood column (index 0 = unknown record value)."""
    if key == "age":
        return len(AGE_GRID) + 1
    if key == "height_cm":
        return len(HEIGHT_GRID) + 1
    return CATEGORICAL_SIZES[CATEGORICAL_KEYS.index(key)] + 1


# (answer code or value, condition index, confidence code); an age or height said as a range has the
# value (low, high): its likelihood is the probability of an answer within the range (``_Interval``).
Answer = tuple[int | float | tuple[float, float], int, int]


def _cond_index(condition):
    return np.asarray(condition).astype(np.int64) + 1 if isinstance(condition, np.ndarray) else int(condition) + 1


def _normalise_rows(m: np.ndarray) -> np.ndarray:
    s = m.sum(axis=-1, keepdims=True)
    return np.divide(m, s, out=np.zeros_like(m, dtype=np.float64), where=s > 0)


def _logit(p):
    p = np.clip(p, 1e-6, 1 - 1e-6)
    return np.log(p) - np.log1p(-p)


def _sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


def _off_diagonal_prior(size: int, ordinal: bool) -> np.ndarray:
    """(K+1, K+1) rows v -> answer a != v, the shape errors take with no data."""
    codes = np.arange(1, size + 1)
    p = np.zeros((size + 1, size + 1))
    p[1:, 1:] = np.exp(-np.abs(codes[:, None] - codes[None, :])) if ordinal else 1.0
    np.fill_diagonal(p, 0.0)
    return _normalise_rows(p)


# ---------------------------------------------------------------------------------------------------
# Coded attributes, latent perception


@dataclass
class _Latent:
    key: str
    size: int
    Q: np.ndarray  # (K+1, K+1) record r -> perceived v; row 0 = training-frequency mixture
    T: np.ndarray  # (3, 3, K+1, K+1) [condition, confidence] perceived v -> answer a
    weights: np.ndarray  # (m, K+1) float32 posterior over v of each person with views
    iterations: int
    log_likelihood: float

    def over_v(self, answers: Sequence[Answer]) -> np.ndarray:
        """prod_w T(a_w | v) for every v (index 0 = 0)."""
        t = np.ones(self.size + 1)
        for a, c, s in answers:
            t *= self.T[c, s, :, int(a)]
        t[0] = 0.0
        return t

    def column(self, answers: Sequence[Answer]) -> np.ndarray:
        return self.Q @ self.over_v(answers)

    def personal(self, answers: Sequence[Answer], slots: np.ndarray, _records: np.ndarray) -> np.ndarray:
        t = self.over_v(answers).astype(np.float32)
        if len(slots) == len(self.weights):  # every person with views is in the gallery: no gather
            return (self.weights @ t)[slots].astype(np.float64)
        return (self.weights[slots] @ t).astype(np.float64)


def _witness_tables(acc: np.ndarray, err: np.ndarray) -> np.ndarray:
    """T[c, s] = diag(acc[c, s]) + (1 - acc[c, s]) E[c]."""
    size1 = err.shape[-1]
    T = (1 - acc)[..., :, None] * err[:, None, :, :]
    idx = np.arange(size1)
    T[..., idx, idx] += acc
    T[..., 0, :] = 0.0
    return T


class _Groups:
    """The training views' (condition, confidence, answer) groups, once per fit: every sum the witness
    M-step needs is a sum of these groups' responsibility rows, so each EM iteration reads the (views,
    K+1) responsibilities once instead of once per cell and answer value. ``order`` sorts the views
    by group; the fit keeps them in that order, so the groups are consecutive rows."""

    def __init__(self, ci: np.ndarray, s: np.ndarray, a: np.ndarray, K1: int):
        key = (ci * 3 + s) * K1 + a
        self.order = np.argsort(key, kind="stable")
        ordered = key[self.order]
        self.starts = (np.flatnonzero(np.r_[True, ordered[1:] != ordered[:-1]]) if len(key)
                       else np.zeros(0, np.int64))
        first = ordered[self.starts]
        self.cond, self.conf, self.answer = first // (3 * K1), (first // K1) % 3, first % K1
        self.K1 = K1

    def sums(self, resp: np.ndarray) -> np.ndarray:
        """G[c, s, a] = the sum of the responsibility rows (views in ``order``) of the views in condition
        c, confidence s, answer a (conditions and confidences as coded: 0 = not stated)."""
        G = np.zeros((_N_COND, 3, self.K1, self.K1))
        if len(self.starts):
            G[self.cond, self.conf, self.answer] = np.add.reduceat(resp, self.starts, axis=0)
        return G


def _cell_sums(G: np.ndarray, cell: tuple[int, int]) -> np.ndarray:
    """(answer, perceived) sums over the views counted in ``cell`` (condition, confidence; 0 = "any")."""
    c, s_ = cell
    part = G if c == 0 else G[c:c + 1]
    part = part.sum(axis=0)
    return part.sum(axis=0) if s_ == 0 else part[s_]


def _fit_latent(k: int, r_person: np.ndarray, slot: np.ndarray, a: np.ndarray, ci: np.ndarray,
                s: np.ndarray) -> _Latent:
    key, size = CATEGORICAL_KEYS[k], CATEGORICAL_SIZES[k]
    m, K1 = len(r_person), size + 1
    known = a > 0
    slot, a = slot[known], a[known].astype(np.int64)
    ci, s = ci[known].astype(np.int64), s[known].astype(np.int64)
    groups = _Groups(ci, s, a, K1)
    slot, a, ci, s = slot[groups.order], a[groups.order], ci[groups.order], s[groups.order]
    r_view = r_person[slot].astype(np.int64)
    cells = [(c, s_) for c in range(_N_COND) for s_ in range(3)]
    parents = {(c, s_): ((c, 0) if s_ > 0 else (0, 0)) for c in range(_N_COND) for s_ in range(3)}
    e_prior = _off_diagonal_prior(size, key in _ORDINAL)

    # Start: accuracy and errors from answers against the records, everyone read as labelled (q = 0.8).
    resp = np.zeros((len(a), K1))
    resp[np.arange(len(a)), r_view] = 1.0
    resp[r_view == 0] = 0.0
    q = np.full(K1, _Q_PRIOR)
    record_freq = np.bincount(r_person.astype(np.int64), minlength=K1)[:K1].astype(np.float64)
    record_freq[0] = 0
    record_freq = (record_freq + 1e-9) / (record_freq.sum() + 1e-9 * K1)
    previous = -np.inf
    iterations = 0
    log_lik = 0.0
    w = None
    for iterations in range(1, _EM_ITERATIONS + 1):
        # M-step from the current responsibilities (at first: every face read as labelled).
        acc, err = _m_step_witness(groups.sums(resp), cells, parents, e_prior, K1)
        q, F = (q, err[0].copy()) if w is None else _m_step_perception(w, r_person, err[0], K1)
        Q = q[:, None] * np.eye(K1) + (1 - q)[:, None] * F
        Q[0] = record_freq @ Q
        T = _witness_tables(acc, err)
        # E-step: posterior over the perceived value of each person.
        log_w = np.log(np.maximum(Q[r_person.astype(np.int64)], 1e-300))
        # (the logarithm of the small table, then gathered per perceived value: (K+1, views) rows)
        log_t = np.moveaxis(np.log(np.maximum(T, 1e-300)), 2, 0)[:, ci, s, a]
        for j in range(1, K1):
            log_w[:, j] += np.bincount(slot, weights=log_t[j], minlength=m)
        log_w[:, 0] = -np.inf
        top = log_w.max(axis=1, keepdims=True)
        w = np.exp(log_w - top)
        total = w.sum(axis=1, keepdims=True)
        log_lik = float(np.sum(np.log(total) + top))
        w /= total
        resp = w[slot]
        if abs(log_lik - previous) <= _EM_TOLERANCE * max(abs(log_lik), 1.0):
            break
        previous = log_lik
    if w is None:
        w = np.zeros((m, K1))
    return _Latent(key, size, Q, T, w.astype(np.float32), iterations, log_lik)


def _m_step_witness(G, cells, parents, e_prior, K1):
    """Accuracy per (condition, confidence, perceived value) and error rows per condition, from the
    group sums ``G`` (``_Groups.sums``)."""
    acc = np.zeros((_N_COND, 3, K1))
    err = np.zeros((_N_COND, K1, K1))
    overall = {}
    sums = {cell: _cell_sums(G, cell) for cell in cells}
    for cell in sorted(cells, key=lambda x: (x != (0, 0), x[1] > 0)):  # parents first
        mass = sums[cell].sum(axis=0)  # responsibility of each perceived value
        hits = np.diagonal(sums[cell]).copy()  # ... that the answer equals it
        parent = parents[cell]
        if cell == (0, 0):
            mean = (hits.sum() + 1.0) / (mass.sum() + 2.0)
            target = np.full(K1, mean)
        else:
            p_mean = overall[parent]
            mean = _sigmoid(_logit((hits.sum() + _PSEUDO * p_mean) / (mass.sum() + _PSEUDO)))
            target = _sigmoid(_logit(acc[parent]) + _logit(mean) - _logit(p_mean))
        overall[cell] = mean
        acc[cell] = (hits + _PSEUDO * target) / (mass + _PSEUDO)
    for c in range(_N_COND):
        off = sums[(c, 0)].T.copy()  # [perceived, answer]
        off[:, 0] = 0.0
        off[np.arange(K1), np.arange(K1)] = 0.0
        parent = e_prior if c == 0 else err[0]
        err[c] = _normalise_rows(off + _PSEUDO * parent)
        err[c, 0] = 0.0
    acc[:, :, 0] = 0.0
    return acc, err


def _m_step_perception(person_resp, r_person, e_pooled, K1):
    """Stay rate q(r) and shift rows F(. | r) from the persons' posteriors over perceived values."""
    r = r_person.astype(np.int64)
    labelled = r > 0
    stay = np.bincount(r[labelled], weights=person_resp[labelled, r[labelled]], minlength=K1)[:K1]
    n_r = np.bincount(r[labelled], minlength=K1)[:K1].astype(np.float64)
    q_mean = (stay.sum() + _PSEUDO * _Q_PRIOR) / (n_r.sum() + _PSEUDO)
    q = (stay + _PSEUDO * q_mean) / (n_r + _PSEUDO)
    shift = np.zeros((K1, K1))
    for value in range(1, K1):
        sel = labelled & (r == value)
        if sel.any():
            shift[value] = person_resp[sel].sum(axis=0)
    shift[np.arange(K1), np.arange(K1)] = 0.0
    F = _normalise_rows(shift + _PSEUDO * e_pooled)
    q[0] = q_mean
    return q, F


# ---------------------------------------------------------------------------------------------------
# Coded attributes, Dirichlet tables (the brief's model, for comparison)


def _prior(size: int, ordinal: bool) -> np.ndarray:
    p = np.zeros((size + 1, size + 1))
    codes = np.arange(1, size + 1)
    if ordinal:
        p[1:, 1:] = np.exp(-np.abs(codes[:, None] - codes[None, :]))
    else:
        p[1:, 1:] = 0.5 / size + 0.5 * np.eye(size)
    p[0, 1:] = 1.0
    return _normalise_rows(p)


def _loo_strength(counts: np.ndarray, target: np.ndarray, r: np.ndarray, a: np.ndarray) -> float:
    """Dirichlet strength maximising sum log (N(r,a) - 1 + s T(r,a)) / (N(r) - 1 + s) over the views."""
    if len(r) == 0:
        return 8.0
    n_ra, n_r, t = counts[r, a], counts.sum(axis=1)[r], target[r, a]
    scores = [np.sum(np.log(np.maximum(n_ra - 1 + g * t, 1e-300)) - np.log(n_r - 1 + g)) for g in _GRID]
    return _GRID[int(np.argmax(scores))]


@dataclass
class _Dirichlet:
    key: str
    size: int
    tables: np.ndarray  # (3, 3, K+1, K+1) record r -> answer a
    strengths: dict[str, float]
    counts: np.ndarray | None = None  # (m, K+1) uint8 answers per person with views
    totals: np.ndarray | None = None
    kappa: float = float("inf")

    def column(self, answers: Sequence[Answer]) -> np.ndarray:
        col = np.ones(self.size + 1)
        for a, c, s in answers:
            col *= self.tables[c, s, :, int(a)]
        return col

    def personal(self, answers: Sequence[Answer], slots: np.ndarray, records: np.ndarray) -> np.ndarray:
        if self.counts is None:
            return self.column(answers)[records]
        out = np.ones(len(slots))
        n = self.totals[slots].astype(np.float64)  # type: ignore[index]
        for a, c, s in answers:
            n_a = self.counts[slots, int(a)].astype(np.float64)
            out *= (n_a + self.kappa * self.tables[c, s, records, int(a)]) / (n + self.kappa)
        return out


def _fit_dirichlet(k: int, r: np.ndarray, a: np.ndarray, ci: np.ndarray, s: np.ndarray) -> _Dirichlet:
    key, size = CATEGORICAL_KEYS[k], CATEGORICAL_SIZES[k]
    K1 = size + 1
    known = a > 0
    r, a, ci, s = r[known].astype(np.int64), a[known].astype(np.int64), ci[known], s[known].astype(np.int64)
    n = np.zeros((_N_COND, 3, K1, K1))
    np.add.at(n, (ci, s, r, a), 1.0)
    prior = _prior(size, key in _ORDINAL)
    pooled_counts = n.sum(axis=(0, 1))
    alpha = _loo_strength(pooled_counts, prior, r, a)
    pooled = _normalise_rows(pooled_counts + alpha * prior)
    stated = ci > 0
    beta = _loo_strength(n[1:].sum(axis=1).reshape(-1, K1), np.tile(pooled, (2, 1)),
                         (ci[stated] - 1) * K1 + r[stated], a[stated])
    base = [pooled] + [_normalise_rows(n[c].sum(axis=0) + beta * pooled) for c in (1, 2)]
    # "unsure" shrinks towards the tempered table: with no confidence data it counts half.
    targets = [[b, b, _normalise_rows(np.sqrt(b))] for b in base]
    cell_counts = [n[c, s_] if c > 0 else n[:, s_].sum(axis=0) for c in range(3) for s_ in (1, 2)]
    rated = s > 0
    cell = ci[rated] * 2 + (s[rated] - 1)
    gamma = _loo_strength(np.concatenate(cell_counts), np.concatenate([targets[c][s_] for c in range(3)
                                                                       for s_ in (1, 2)]),
                          cell * K1 + r[rated], a[rated])
    tables = np.zeros((_N_COND, 3, K1, K1))
    for c in range(3):
        tables[c, 0] = base[c]
        for i, s_ in enumerate((1, 2)):
            tables[c, s_] = _normalise_rows(cell_counts[c * 2 + i] + gamma * targets[c][s_])
    return _Dirichlet(key, size, tables, {"alpha": alpha, "beta": beta, "gamma": gamma})


def _fit_dirichlet_personal(model: _Dirichlet, slot: np.ndarray, m: int, a: np.ndarray, r_person: np.ndarray,
                            ci: np.ndarray, s: np.ndarray) -> None:
    a = a.astype(np.int64)
    counts = np.zeros((m, model.size + 1), dtype=np.int64)
    np.add.at(counts, (slot, a), 1)
    counts[:, 0] = 0
    totals = counts.sum(axis=1)
    known = (a > 0) & (totals[slot] >= 2)
    t = model.tables[ci[known], s[known].astype(np.int64), r_person[slot[known]].astype(np.int64), a[known]]
    n_a, n = counts[slot[known], a[known]], totals[slot[known]]
    scores = [np.sum(np.log(n_a - 1 + g * t) - np.log(n - 1 + g)) for g in _GRID]
    model.kappa = _GRID[int(np.argmax(scores))] if known.any() else float("inf")
    model.counts = np.minimum(counts, 255).astype(np.uint8)
    model.totals = np.minimum(totals, 255).astype(np.uint8)


# ---------------------------------------------------------------------------------------------------
# Age and height


@dataclass
class _Interval:
    key: str
    grid: np.ndarray
    grid_bands: np.ndarray
    mu: np.ndarray  # (3 conditions, B bands) bias of the answer
    within: np.ndarray  # (3, B) witness noise variance
    tau2: float  # between-person variance of the perceived offset
    factor2: np.ndarray  # (3 conditions, 3 confidences) noise variance factor
    eps: np.ndarray  # (3,) outlier share
    span: float  # width of the attribute's range: the outlier density is eps / span
    bands_of: Any
    delta: np.ndarray | None = None  # (m,) posterior mean offset of each person with views
    delta_var: np.ndarray | None = None  # (m,) its posterior variance

    def _one(self, answer: Answer, t, b, shift):
        value, c, s = answer
        var = self.within[c, b] * self.factor2[c, s]
        return self._log_answer(value, c, t + self.mu[c, b] + shift, var)

    def _log_answer(self, value, c: int, mean, var):  # noqa: ANN001
        """log of the answer's density (an exact value) or probability mass per unit (a range: the
        chance that the witness's answer lay within it, the answers being whole years or centimetres,
        so the range [a, b] is [a - 0.5, b + 0.5], divided by its width so a range and an exact answer
        weigh alike; the outlier part is uniform over the attribute's span)."""
        if isinstance(value, tuple):
            low, high = value[0] - 0.5, value[1] + 0.5
            sd = np.sqrt(var)
            mass = _normal_cdf((high - mean) / sd) - _normal_cdf((low - mean) / sd)
            return np.log(np.maximum((1 - self.eps[c]) * mass / (high - low) + self.eps[c] / self.span, 1e-300))
        z = value - mean
        return np.log((1 - self.eps[c]) * np.exp(-0.5 * z * z / var) / np.sqrt(2 * math.pi * var)
                      + self.eps[c] / self.span)

    def log_density(self, answers: Sequence[Answer], t: np.ndarray, bands: np.ndarray,
                    delta: np.ndarray | float = 0.0, delta_var: np.ndarray | float | None = None) -> np.ndarray:
        """log P(answers | true value t), the shared offset integrated out."""
        b = np.maximum(bands, 0)
        var_p = self.tau2 if delta_var is None else delta_var
        if len(answers) == 1:  # closed form: one Gaussian of variance noise + offset
            value, c, s = answers[0]
            var = self.within[c, b] * self.factor2[c, s] + var_p
            return self._log_answer(value, c, t + self.mu[c, b] + delta, var)
        terms = []
        for x, w in zip(_GH_NODES, _GH_WEIGHTS):  # E over delta ~ N(delta, var_p): Gauss-Hermite
            shift = delta + np.sqrt(2 * np.asarray(var_p)) * x
            terms.append(math.log(w / math.sqrt(math.pi)) + sum(self._one(ans, t, b, shift) for ans in answers))
        stacked = np.stack(terms)
        top = stacked.max(axis=0)
        return top + np.log(np.exp(stacked - top).sum(axis=0))


def _robust(e: np.ndarray) -> tuple[np.ndarray, float]:
    """Residuals with gross errors clipped to +-4 robust SD, and the share of such gross errors."""
    if len(e) < 5:
        return e, 0.02
    med = np.median(e)
    sd = 1.4826 * np.median(np.abs(e - med)) or float(np.std(e)) or 1.0
    outlying = np.abs(e - med) > 4 * sd
    return np.clip(e, med - 4 * sd, med + 4 * sd), float(np.mean(outlying)) + 0.005


def _fit_interval(key: str, t: np.ndarray, a: np.ndarray, ci: np.ndarray, s: np.ndarray, slot: np.ndarray, m: int,
                  default_sd: float, grid: np.ndarray, bands_of, n_bands: int, span: float,
                  personal: bool) -> _Interval:
    known = np.isfinite(t) & np.isfinite(a)
    t, a, ci, s, slot = t[known], a[known], ci[known], s[known].astype(np.int64), slot[known]
    bands = bands_of(t).astype(np.int64)
    e_raw = a - t
    e, eps_all = _robust(e_raw)
    k = _BAND_PSEUDO_VIEWS
    mu = np.zeros((_N_COND, n_bands))
    total = np.zeros((_N_COND, n_bands))
    eps = np.full(_N_COND, eps_all)
    g_mu = float(np.mean(e)) if len(e) else 0.0
    g_var = float(np.var(e)) if len(e) > 1 else default_sd ** 2
    for c in range(_N_COND):
        sel = np.ones(len(e), bool) if c == 0 else ci == c
        n_c = int(sel.sum())
        c_mu = (e[sel].sum() + k * g_mu) / (n_c + k)
        c_var = (((e[sel] - c_mu) ** 2).sum() + k * g_var) / (n_c + k)
        if c > 0 and n_c >= 5:
            eps[c] = _robust(e_raw[sel])[1]
        for b in range(n_bands):
            sb = sel & (bands == b)
            mu[c, b] = (e[sb].sum() + k * c_mu) / (int(sb.sum()) + k)
            total[c, b] = (((e[sb] - mu[c, b]) ** 2).sum() + k * c_var) / (int(sb.sum()) + k)
    resid = e - mu[ci, bands]
    tau2 = 0.0
    if len(resid):  # between-person variance from the persons' mean residuals (method of moments)
        count = np.bincount(slot, minlength=m)
        sums = np.bincount(slot, weights=resid, minlength=m)
        squares = np.bincount(slot, weights=resid ** 2, minlength=m)
        multi = count >= 2
        if multi.sum() >= 5:
            means = sums[multi] / count[multi]
            sigma_w2 = (squares[multi] - count[multi] * means ** 2).sum() / (count[multi] - 1).sum()
            tau2 = max(0.0, float(np.mean(means ** 2 - sigma_w2 / count[multi])))
    # Floor: answers are whole years / rounded centimetres, so no error model is sharper than that.
    within = np.maximum(np.maximum(total - tau2, 0.2 * total), _MIN_VARIANCE)
    factor2 = np.ones((_N_COND, 3))
    for c in range(_N_COND):
        sel_c = np.ones(len(e), bool) if c == 0 else ci == c
        base = float(np.mean(resid[sel_c] ** 2)) if sel_c.any() else 0.0
        for s_ in (1, 2):
            sel = sel_c & (s == s_)
            if base > 0:
                factor2[c, s_] = (np.sum(resid[sel] ** 2) / base + k) / (int(sel.sum()) + k)
    model = _Interval(key, grid, bands_of(grid).astype(np.int64), mu, within, tau2, factor2, eps, span, bands_of)
    if personal and m:
        var = within[ci, bands] * factor2[ci, s]
        precision = np.bincount(slot, weights=1.0 / var, minlength=m)
        weighted = np.bincount(slot, weights=resid / var, minlength=m)
        if tau2 > 0:
            post_var = 1.0 / (1.0 / tau2 + precision)
            model.delta, model.delta_var = (post_var * weighted).astype(np.float32), post_var.astype(np.float32)
        else:
            model.delta, model.delta_var = np.zeros(m, np.float32), np.zeros(m, np.float32)
    return model


# ---------------------------------------------------------------------------------------------------
# The method


@dataclass
class _GalleryCache:
    age_index: np.ndarray  # int16: 1 + index into AGE_GRID; 0 = unknown
    height_index: np.ndarray  # int16: 1 + index into HEIGHT_GRID; 0 = unknown
    code_frequency: list[np.ndarray]  # per coded attribute, (K+1,) share of each code in the gallery
    age_frequency: np.ndarray
    height_frequency: np.ndarray
    personal_rows: np.ndarray  # gallery row of each person with training views, -1 = not in this gallery
    present: np.ndarray  # slots whose person is in this gallery
    joint: list[np.ndarray] = field(default_factory=list)  # per _GROUPS entry: joint code of every row
    personal_inputs: dict[str, tuple[np.ndarray, ...]] = field(default_factory=dict)
    slot_of_row: dict[int, int] | None = None


class WitnessModel(Method):
    name = "witness_model"
    description = ("Probabilistic witness model: witness confusion and age/height error models learned from "
                   "training views, per-person perception; score = posterior probability over the gallery.")
    learned = True
    label = "How likely this record is to be the person described"
    how_it_works = ("From stored descriptions that witnesses gave of known persons, the system learns how "
                    "witnesses tend to describe: which face features they confuse, how far off they are on age "
                    "and height, and how much being sure or unsure matters. For each record it weighs how "
                    "likely this witness's answers would be if the record were the person seen, and spreads "
                    "the chance over all records. Several witnesses are combined.")
    score_meaning = ("The chance, under this model, that the record is the person described, among all records: "
                     "the scores of all records add up to 1, so small numbers are normal when the database is "
                     "large; compare a result with the top one.")

    def __init__(self, *, perception: Perception = "latent", use_confidence: bool = True,
                 use_condition: bool = True, name: str | None = None):
        if perception not in ("latent", "dirichlet", "none"):
            raise ValueError(f"perception must be latent, dirichlet or none, got {perception!r}")
        self.perception = perception
        self.use_confidence = use_confidence
        self.use_condition = use_condition
        if name:
            self.name = name
        self._coded: list[_Latent | _Dirichlet] | None = None
        self._caches: weakref.WeakKeyDictionary[Gallery, _GalleryCache] = weakref.WeakKeyDictionary()
        self.training_size = 0

    @property
    def fitted(self) -> bool:
        return self._coded is not None

    def fit(self, gallery: Gallery, views: TrainingViews) -> None:
        if len(views) and (views.person.min() < 0 or views.person.max() >= len(gallery)):
            raise ValueError("training views refer to persons outside the gallery")
        persons, slot, view_counts = np.unique(views.person, return_inverse=True, return_counts=True)
        slot = slot.reshape(-1)
        m = len(persons)
        ci = _cond_index(views.condition) if self.use_condition else np.zeros(len(views), np.int64)
        conf = views.confidence.astype(np.int64) if self.use_confidence else np.zeros_like(views.confidence, np.int64)
        coded: list[_Latent | _Dirichlet] = []
        for k, key in enumerate(CATEGORICAL_KEYS):
            r_person = gallery.categorical_codes(k)[persons]
            a = views.categorical_codes(k)
            s = conf[:, ATTRIBUTE_KEYS.index(key)]
            if self.perception == "latent":
                coded.append(_fit_latent(k, r_person, slot, a, ci, s))
            else:
                model = _fit_dirichlet(k, r_person[slot], a, ci, s)
                if self.perception == "dirichlet" and m:
                    _fit_dirichlet_personal(model, slot, m, a, r_person, ci, s)
                coded.append(model)
        personal = self.perception != "none"
        age_t = np.where(gallery.age[views.person] >= 0, gallery.age[views.person], np.nan).astype(np.float64)
        age_a = np.where(views.age >= 0, views.age, np.nan).astype(np.float64)
        self._age = _fit_interval("age", age_t, age_a, ci, conf[:, ATTRIBUTE_KEYS.index("age")], slot, m, 6.0,
                                  AGE_GRID, age_bands_of, len(vocab.AGE_BANDS), 90.0, personal)
        self._height = _fit_interval("height_cm", gallery.height[views.person].astype(np.float64),
                                     views.height.astype(np.float64), ci, conf[:, ATTRIBUTE_KEYS.index("height_cm")],
                                     slot, m, 7.0, HEIGHT_GRID, height_bands_of, len(vocab.HEIGHT_BANDS), 110.0,
                                     personal)
        self._coded = coded
        self._personal_ids = gallery.ids[persons] if personal else np.zeros(0, np.int64)
        self._view_counts = view_counts.astype(np.int32)
        self._caches = weakref.WeakKeyDictionary()
        self.training_size = len(views)

    @property
    def nbytes(self) -> int:
        """Memory of the learned state that grows with the data (per-person parts)."""
        total = self._personal_ids.nbytes + self._view_counts.nbytes if self.fitted else 0
        for model in self._coded or []:
            for name in ("weights", "counts", "totals"):
                part = getattr(model, name, None)
                total += part.nbytes if part is not None else 0
        for model in (getattr(self, "_age", None), getattr(self, "_height", None)):
            if model is not None and model.delta is not None:
                total += model.delta.nbytes + model.delta_var.nbytes
        return total

    def summary(self) -> dict[str, Any]:
        """Learned parameters worth showing (accuracies, perception stay rates, error scales)."""
        out: dict[str, Any] = {"perception": self.perception, "training_views": self.training_size,
                               "persons_with_views": int(len(self._personal_ids))}
        for model in self._coded or []:
            if isinstance(model, _Latent):
                out[model.key] = {"em_iterations": model.iterations,
                                  "read_as_labelled": round(float(np.mean(np.diag(model.Q)[1:])), 3),
                                  "accuracy_viewed": round(float(np.mean(np.diag(model.T[1, 0])[1:])), 3),
                                  "accuracy_forensic": round(float(np.mean(np.diag(model.T[2, 0])[1:])), 3)}
            else:
                out[model.key] = dict(model.strengths, kappa=model.kappa)
        for model in (self._age, self._height):
            out[model.key] = {"noise_sd": np.sqrt(model.within.mean(axis=1)).round(2).tolist(),
                              "person_offset_sd": round(math.sqrt(model.tau2), 2),
                              "unsure_variance_factor": model.factor2[:, 2].round(2).tolist()}
        return out

    # ------------------------------------------------------------------ ranking
    def _cache(self, gallery: Gallery) -> _GalleryCache:
        cache = self._caches.get(gallery)
        if cache is None:
            age = gallery.age.astype(np.int32)
            age_index = np.where(age >= 0, np.clip(age - vocab.AGE.minimum, 0, len(AGE_GRID) - 1) + 1, 0)
            with np.errstate(invalid="ignore"):
                h = np.round((gallery.height - HEIGHT_GRID[0]) / HEIGHT_STEP)
            height_index = np.where(np.isfinite(h), np.clip(np.nan_to_num(h), 0, len(HEIGHT_GRID) - 1) + 1,
                                    0).astype(np.int64)
            n = max(len(gallery), 1)
            freq = [np.bincount(gallery.categorical_codes(k), minlength=size + 1)[: size + 1] / n
                    for k, size in enumerate(CATEGORICAL_SIZES)]
            rows = gallery.index_of(self._personal_ids) if len(self._personal_ids) else np.zeros(0, np.int64)
            cache = _GalleryCache(age_index.astype(np.int16), height_index.astype(np.int16), freq,
                                  np.bincount(age_index, minlength=len(AGE_GRID) + 1) / n,
                                  np.bincount(height_index, minlength=len(HEIGHT_GRID) + 1) / n,
                                  rows, np.flatnonzero(rows >= 0))
            for group in _GROUPS:  # joint code of each attribute group, intp so that take() need not convert
                joint = np.zeros(len(gallery), dtype=np.intp)
                for key in group:
                    joint *= _index_size(key)
                    joint += self._index(gallery, cache, key)
                cache.joint.append(joint)
            self._caches[gallery] = cache
        return cache

    def _answers(self, descriptions: list[EncodedDescription]) -> dict[str, list[Answer]]:
        """Per attribute, every witness's (answer, condition index, confidence) when known."""
        out: dict[str, list[Answer]] = {key: [] for key in ATTRIBUTE_KEYS}
        for d in descriptions:
            c = _cond_index(d.condition) if self.use_condition else 0
            for key in ATTRIBUTE_KEYS:
                s = int(d.confidence[ATTRIBUTE_KEYS.index(key)]) if self.use_confidence else 0
                if key in ("age", "height_cm") and d.known(key):
                    low, high = d.bounds(key)  # type: ignore[misc]
                    out[key].append(((low, high) if d.is_range(key) else low, c, s))
                elif key in CATEGORICAL_KEYS:
                    code = d.categorical_code(CATEGORICAL_KEYS.index(key))
                    if code > 0:
                        out[key].append((code, c, s))
        return {key: answers for key, answers in out.items() if answers}

    def _term(self, key: str, answers: list[Answer], cache: _GalleryCache):
        """(likelihood column over the gallery index, log background) for one attribute's answers."""
        if key in ("age", "height_cm"):
            model = self._age if key == "age" else self._height
            freq = cache.age_frequency if key == "age" else cache.height_frequency
            dens = model.log_density(answers, model.grid, model.grid_bands)
            p = np.exp(dens)
            known = freq[1:].sum()
            background = float(freq[1:] @ p / known) if known > 0 else float(p.mean())
            col = np.concatenate([[math.log(max(background, 1e-300))], dens])
        else:
            k = CATEGORICAL_KEYS.index(key)
            prob = self._coded[k].column(answers)  # type: ignore[index]
            freq = cache.code_frequency[k]
            known = freq[1:].sum()
            background = float(freq[1:] @ prob[1:] / known) if known > 0 else float(prob[1:].mean())
            prob[0] = background
            col = np.log(np.maximum(prob, 1e-300))
        return col.astype(np.float32), math.log(max(background, 1e-300))

    def _index(self, gallery: Gallery, cache: _GalleryCache, key: str) -> np.ndarray:
        if key == "age":
            return cache.age_index
        if key == "height_cm":
            return cache.height_index
        return gallery.categorical_codes(CATEGORICAL_KEYS.index(key))

    def _personal_inputs(self, gallery: Gallery, cache: _GalleryCache, key: str) -> tuple[np.ndarray, ...]:
        """Record values (and bands) of the persons with views, per attribute, cached per gallery."""
        if key not in cache.personal_inputs:
            rows = cache.personal_rows
            safe = np.maximum(rows, 0)
            if key in ("age", "height_cm"):
                model = self._age if key == "age" else self._height
                if key == "age":
                    t = np.where(gallery.age[safe] >= 0, gallery.age[safe], np.nan).astype(np.float64)
                else:
                    t = gallery.height[safe].astype(np.float64)
                known = np.isfinite(t)
                bands = np.zeros(len(t), dtype=np.int64)
                bands[known] = model.bands_of(t[known])
                cache.personal_inputs[key] = (t, bands, known)
            else:
                cache.personal_inputs[key] = (gallery.categorical_codes(CATEGORICAL_KEYS.index(key))[safe]
                                              .astype(np.int64),)
        return cache.personal_inputs[key]

    def _personal(self, gallery: Gallery, cache: _GalleryCache, key: str, answers: list[Answer], slots: np.ndarray,
                  col: np.ndarray) -> np.ndarray:
        """Log-likelihood of one attribute's answers for the persons with training views ``slots``."""
        inputs = self._personal_inputs(gallery, cache, key)
        if key in ("age", "height_cm"):
            model = self._age if key == "age" else self._height
            t, bands, known = (a[slots] for a in inputs)
            out = np.full(len(slots), float(col[0]))
            if known.any():
                s_known = slots[known]
                out[known] = model.log_density(answers, t[known], bands[known],
                                               model.delta[s_known].astype(np.float64),  # type: ignore[index]
                                               model.delta_var[s_known].astype(np.float64))  # type: ignore[index]
            return out
        k = CATEGORICAL_KEYS.index(key)
        records = inputs[0][slots]
        prob = self._coded[k].personal(answers, slots, records)  # type: ignore[index]
        unknown = records == 0
        if unknown.any():  # a record code unknown: the background, as for everyone else
            prob[unknown] = math.exp(float(col[0]))
        return np.log(np.maximum(prob, 1e-300))

    def rank(self, gallery: Gallery, descriptions: Sequence[EncodedDescription], *, limit: int = 30,
             trusted: Sequence[str] | None = None, threshold: float | None = None) -> Ranking:
        """``trusted``: only those answers are used. ``threshold``: keep persons whose posterior >= it."""
        descriptions, trusted_set = check_arguments(descriptions, limit, trusted, threshold)
        if not self.fitted:
            raise RuntimeError("witness_model is not fitted: call fit(gallery, views) first (views may be empty)")
        if trusted_set is not None:
            descriptions = [_only(d, trusted_set) for d in descriptions]
        n = len(gallery)
        if n == 0:
            return Ranking(self.name, np.zeros(0, np.int64), np.zeros(0), [], {"candidates": 0}, None)
        cache = self._cache(gallery)
        answers = self._answers(descriptions)
        ll = np.zeros(n, dtype=np.float32)
        tmp = np.empty(n, dtype=np.float32)
        slots = cache.present if self.perception != "none" else np.zeros(0, np.int64)
        prow = cache.personal_rows[slots]
        correction = np.zeros(len(slots))
        terms = {key: self._term(key, given, cache) for key, given in answers.items()}
        for group, index in zip(_GROUPS, cache.joint):
            used = [key for key in group if key in terms]
            if not used:
                continue
            # One gather per group of attributes: their log columns summed over the joint code grid.
            table = np.zeros(tuple(_index_size(key) for key in group), dtype=np.float32)
            for axis, key in enumerate(group):
                if key in terms:
                    shape = [1] * len(group)
                    shape[axis] = -1
                    table += terms[key][0].reshape(shape)
            np.take(table.reshape(-1), index, out=tmp)
            ll += tmp
        for key, given in answers.items():
            if len(slots):
                col = terms[key][0]
                correction += (self._personal(gallery, cache, key, given, slots, col)
                               - col[self._index(gallery, cache, key)[prow]])
        if len(slots):
            ll[prow] += correction.astype(np.float32)
        top_ll = float(ll.max())
        near = ll[ll > np.float32(top_ll - 40.0)]  # the rest adds less than 1e6 * e^-40 to the normaliser
        log_norm = top_ll + math.log(float(np.exp(near - np.float32(top_ll)).sum(dtype=np.float64)))
        order = top_k_order([-ll], limit)
        scores = np.exp(ll[order].astype(np.float64) - log_norm)
        if threshold is not None:
            keep = scores >= float(threshold)
            order, scores = order[keep], scores[keep]
        explanations = self._explanations(gallery, cache, order, answers, terms,
                                          ll[order].astype(np.float64) - log_norm)
        stats = {"candidates": n, "log_normaliser": log_norm, "witnesses": len(descriptions),
                 "answers_used": {key: len(v) for key, v in answers.items()},
                 "training_views": self.training_size, "persons_with_views": int(len(slots))}
        return Ranking(self.name, order, scores, explanations, stats, None)

    def _explanations(self, gallery: Gallery, cache: _GalleryCache, rows: np.ndarray,
                      answers: dict[str, list[Answer]], terms: dict, log_posterior: np.ndarray) -> list[dict[str, Any]]:
        """One explanation per ranked row; the log-likelihoods of all rows computed per attribute at once."""
        slots = np.full(len(rows), -1, dtype=np.int64)
        if len(cache.present) and self.perception != "none":
            if cache.slot_of_row is None:
                cache.slot_of_row = dict(zip(cache.personal_rows[cache.present].tolist(), cache.present.tolist()))
            slots = np.array([cache.slot_of_row.get(int(r), -1) for r in rows], dtype=np.int64)
        personal = slots >= 0
        ll = {}
        for key, given in answers.items():
            col = terms[key][0]
            values = col[self._index(gallery, cache, key)[rows]].astype(np.float64)
            if personal.any():
                values[personal] = self._personal(gallery, cache, key, given, slots[personal], col)
            ll[key] = values
        # Per attribute once, for all rows: the answer as shown, whether each record agrees, its ratio,
        # and the attribute's entry of every row's explanation; per row only the assembling (a search
        # builds 30 x 10 of these, docs/findings.md B13, B18).
        columns = gallery.columns(rows)
        keys: list[str] = []
        entries: list[list[dict[str, Any]]] = []
        agreements: list[list[bool | None]] = []
        ratios: list[np.ndarray] = []
        for key, given in answers.items():
            shown = [GENDER_LABELS[int(a) - 1] if key == "gender" else _shown(key, a) for a, _c, _s in given]
            confidence = (CONFIDENCE_LABELS[given[0][2]] if len(given) == 1
                          else [CONFIDENCE_LABELS[s] for _a, _c, s in given])
            values = columns[key]
            if key in ("age", "height_cm"):  # within the thesis's +-5 year / +-5 cm window, or the range
                low, high = -math.inf, math.inf  # within every answer's window: inside all of them
                for a, _c, _s in given:
                    a_low, a_high = a if isinstance(a, tuple) else (a - 5.0, a + 5.0)
                    low, high = max(low, a_low - 1e-3), min(high, a_high + 1e-3)
                agrees = [None if v is None else low <= v <= high for v in values]
            elif len(shown) == 1:
                only = shown[0]
                agrees = [None if v is None else v == only for v in values]
            else:
                agrees = [None if v is None else all(a == v for a in shown) for v in values]
            llr = np.round(ll[key] - terms[key][1], 4)  # one call per attribute, not a round() per value
            answer = shown[0] if len(shown) == 1 else shown
            said = "; ".join(vocab.said_text(key, a) for a in shown)  # quoted as the witnesses gave it
            keys.append(key)
            entries.append([{"answer": answer, "said": said, "record": v, "agrees": a, "llr": r,
                             "confidence": confidence}
                            for v, a, r in zip(values, agrees, llr.tolist(), strict=True)])
            agreements.append(agrees)
            ratios.append(llr)
        not_used = {k: "unknown or not trusted" for k in ATTRIBUTE_KEYS if k not in answers}
        posterior = np.round(log_posterior, 4).tolist()
        n = len(rows)
        by_row = list(zip(*entries, strict=True)) if keys else [()] * n
        agreed_by_row = list(zip(*agreements, strict=True)) if keys else [()] * n
        totals = np.round(np.sum(ratios, axis=0), 4).tolist() if keys else [0] * n
        out = []
        for i in range(n):
            agreed = agreed_by_row[i]
            out.append({
                "contributions": dict(zip(keys, by_row[i], strict=True)),
                "agreed": [key for key, a in zip(keys, agreed, strict=True) if a is True],
                "disagreed": [key for key, a in zip(keys, agreed, strict=True) if a is False],
                "not_used": dict(not_used),
                "llr_total": totals[i],
                "log_posterior": posterior[i],
                "personal_model": bool(personal[i]),
                "training_views_of_person": int(self._view_counts[slots[i]]) if personal[i] else 0,
            })
        return out


def _shown(key: str, value) -> Any:  # noqa: ANN001
    """An age or height answer as said: a range as {"from", "to"}, an exact age as an int."""
    if isinstance(value, tuple):
        low, high = (int(v) if float(v).is_integer() else v for v in value)
        return {"from": low, "to": high}
    return int(value) if key == "age" else value


def _normal_cdf(z):  # noqa: ANN001
    from scipy.special import ndtr

    return ndtr(z)


def _only(d: EncodedDescription, trusted: frozenset[str]) -> EncodedDescription:
    """The description with every answer outside ``trusted`` set to unknown."""
    codes = d.codes.copy()
    for j, key in enumerate(vocab.FACIAL_KEYS):
        if key not in trusted:
            codes[j] = 0
    nan = float("nan")
    age, height = "age" in trusted, "height_cm" in trusted
    return EncodedDescription(d.gender if "gender" in trusted else -1, d.age if age else -1,
                              d.height if height else nan, codes, d.confidence, d.condition,
                              d.age_low if age else nan, d.age_high if age else nan,
                              d.height_low if height else nan, d.height_high if height else nan,
                              {k: v for k, v in d.ranges.items() if k in trusted})
