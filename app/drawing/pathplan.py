"""Pen path planning: strokes in, strokes out in the order and direction that cuts pen-up travel.

Steps (each optional by its tolerance):
1. merge strokes whose endpoints touch (within ``merge_tol``), reversing strokes as needed;
2. simplify every stroke by Ramer-Douglas-Peucker within ``simplify_tol``;
3. order: greedy nearest neighbour from ``start``, free to enter a stroke at either end (a flip),
   and to enter a closed stroke at any of its vertices (the loop is rotated);
4. improve the order by 2-opt moves (reverse a run of strokes, flipping each one) and or-opt moves
   (move one stroke elsewhere, either way round), until no move helps or ``time_limit_s`` runs out.
   Both only ever accept a move that shortens the pen-up travel, so the result is never worse than
   the greedy order; a closed loop is finally re-entered at its best vertex for its neighbours.

Pen-up length counts the move from ``start`` to the first stroke and between strokes (not a return
to ``start``). vpype's ``pen_up_length`` counts only between strokes; both figures are in PlanStats.
The thesis (ch. 4) draws the boundary points in image order and does not plan the pen path.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from app.drawing.geometry import Stroke, rdp, stroke_length


@dataclass(frozen=True)
class PlanStats:
    strokes: int
    points: int
    pen_down: float
    pen_up: float              # from start, then between strokes
    pen_up_between: float      # between strokes only (vpype's pen_up_length)

    def as_dict(self) -> dict[str, float | int]:
        return {"strokes": self.strokes, "points": self.points, "pen_down": self.pen_down,
                "pen_up": self.pen_up, "pen_up_between": self.pen_up_between}


@dataclass
class PlanResult:
    strokes: list[Stroke]
    before: PlanStats
    after: PlanStats
    greedy_pen_up: float       # pen-up travel of the greedy order, before 2-opt / or-opt
    merges: int                # strokes joined into a neighbour
    flips: int                 # strokes drawn in the reverse of their given direction
    rotations: int             # closed strokes entered at another vertex than their first
    improvement_moves: int     # accepted 2-opt and or-opt moves
    seconds: float


def stats(strokes: Sequence[Stroke], start: Sequence[float] = (0.0, 0.0)) -> PlanStats:
    strokes = [np.asarray(s, float) for s in strokes if len(s)]
    between = sum(float(np.hypot(*(b[0] - a[-1]))) for a, b in zip(strokes[:-1], strokes[1:]))
    first = float(np.hypot(*(strokes[0][0] - np.asarray(start, float)))) if strokes else 0.0
    return PlanStats(strokes=len(strokes), points=sum(len(s) for s in strokes),
                     pen_down=sum(stroke_length(s) for s in strokes), pen_up=first + between,
                     pen_up_between=between)


# ---------------------------------------------------------------------------------------------
# 1. merging
# ---------------------------------------------------------------------------------------------

class _EndpointGrid:
    """Endpoints in a uniform grid of cell size tol, for 'is any endpoint within tol of p' queries."""

    def __init__(self, strokes: list[Stroke], tol: float):
        self.tol = tol
        self.cells: dict[tuple[int, int], set[tuple[int, int]]] = {}
        self.points = {}
        for i, s in enumerate(strokes):
            for end, p in ((0, s[0]), (1, s[-1])):
                self._add(i, end, p)

    def _key(self, p) -> tuple[int, int]:
        return int(np.floor(p[0] / self.tol)), int(np.floor(p[1] / self.tol))

    def _add(self, i: int, end: int, p) -> None:
        self.points[(i, end)] = p
        self.cells.setdefault(self._key(p), set()).add((i, end))

    def remove(self, i: int) -> None:
        for end in (0, 1):
            p = self.points.pop((i, end), None)
            if p is not None:
                self.cells[self._key(p)].discard((i, end))

    def nearest(self, p) -> tuple[int, int] | None:
        kx, ky = self._key(p)
        best, best_d = None, self.tol
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for item in self.cells.get((kx + dx, ky + dy), ()):
                    q = self.points[item]
                    d = float(np.hypot(q[0] - p[0], q[1] - p[1]))
                    if d <= best_d and (best is None or d < best_d or item < best):
                        best, best_d = item, d
        return best


def merge_strokes(strokes: list[Stroke], tol: float) -> tuple[list[Stroke], int, int]:
    """Join strokes end to end where endpoints are within tol. Returns (strokes, merges, flips)."""
    if tol <= 0 or len(strokes) < 2:
        return [s.copy() for s in strokes], 0, 0
    grid = _EndpointGrid(strokes, tol)
    used = np.zeros(len(strokes), dtype=bool)
    out: list[Stroke] = []
    merges = flips = 0

    def joined(chain_end, other: Stroke) -> Stroke:
        # drop the duplicate point where the two strokes meet exactly
        return other[1:] if np.allclose(other[0], chain_end) else other

    for i in range(len(strokes)):
        if used[i]:
            continue
        used[i] = True
        grid.remove(i)
        chain = [strokes[i]]
        closed = lambda: np.hypot(*(chain[-1][-1] - chain[0][0])) <= tol and sum(map(len, chain)) > 2  # noqa: E731
        # extend forward from the chain's end, then backward from its start
        while not closed():
            hit = grid.nearest(chain[-1][-1])
            if hit is None:
                break
            j, end = hit
            used[j] = True
            grid.remove(j)
            piece = strokes[j] if end == 0 else strokes[j][::-1]
            flips += end
            merges += 1
            chain.append(joined(chain[-1][-1], piece))
        while not closed():
            hit = grid.nearest(chain[0][0])
            if hit is None:
                break
            j, end = hit
            used[j] = True
            grid.remove(j)
            piece = strokes[j] if end == 1 else strokes[j][::-1]
            flips += 1 - end
            merges += 1
            chain.insert(0, joined(chain[0][0], piece[::-1])[::-1])
        out.append(np.vstack(chain))
    return out, merges, flips


# ---------------------------------------------------------------------------------------------
# 3. greedy order
# ---------------------------------------------------------------------------------------------

def _is_closed(stroke: Stroke, tol: float) -> bool:
    return len(stroke) > 3 and float(np.hypot(*(stroke[-1] - stroke[0]))) <= max(tol, 1e-9)


def _rotate_loop(stroke: Stroke, k: int) -> Stroke:
    """A closed stroke re-started at vertex k (still closed)."""
    ring = stroke[:-1] if np.allclose(stroke[0], stroke[-1]) else stroke
    ring = np.roll(ring, -k, axis=0)
    return np.vstack([ring, ring[:1]])


def greedy_order(strokes: list[Stroke], start, closed_tol: float) -> tuple[list[Stroke], list[bool], int]:
    """Nearest-neighbour order with flips and loop rotations. Returns (strokes, flipped, rotations)."""
    n = len(strokes)
    if n == 0:
        return [], [], 0
    starts = np.array([s[0] for s in strokes])
    ends = np.array([s[-1] for s in strokes])
    closed = np.array([_is_closed(s, closed_tol) for s in strokes])
    loop_ids = np.flatnonzero(closed)
    loop_points = [strokes[i][:-1] for i in loop_ids]
    loop_offsets = np.cumsum([0] + [len(p) for p in loop_points])
    all_loop_points = np.vstack(loop_points) if loop_points else np.zeros((0, 2))
    remaining = np.ones(n, dtype=bool)
    pos = np.asarray(start, float)
    order: list[Stroke] = []
    flipped: list[bool] = []
    rotations = 0
    for _ in range(n):
        d_start = np.hypot(*(starts - pos).T)
        d_end = np.hypot(*(ends - pos).T)
        d_end[closed] = np.inf
        best_loop_vertex = None
        if len(loop_ids):
            d_loop_all = np.hypot(*(all_loop_points - pos).T)
            d_loop = np.minimum.reduceat(d_loop_all, loop_offsets[:-1])
            d_start[loop_ids] = d_loop
            best_loop_vertex = d_loop_all
        d_start[~remaining] = np.inf
        d_end[~remaining] = np.inf
        i_s, i_e = int(np.argmin(d_start)), int(np.argmin(d_end))
        if d_end[i_e] < d_start[i_s]:
            stroke = strokes[i_e][::-1]
            chosen = i_e
        else:
            chosen = i_s
            stroke = strokes[chosen]
            if closed[chosen]:
                slot = int(np.searchsorted(loop_ids, chosen))
                lo, hi = loop_offsets[slot], loop_offsets[slot + 1]
                k = int(np.argmin(best_loop_vertex[lo:hi]))
                if k:
                    stroke = _rotate_loop(stroke, k)
                    rotations += 1
        remaining[chosen] = False
        order.append(stroke)
        flipped.append(bool(d_end[i_e] < d_start[i_s]))
        pos = stroke[-1]
    return order, flipped, rotations


# ---------------------------------------------------------------------------------------------
# 4. 2-opt and or-opt on the order (pen-up edges only; pen-down length never changes)
# ---------------------------------------------------------------------------------------------

def _pen_up(entry: np.ndarray, exit_: np.ndarray, start: np.ndarray) -> float:
    prev = np.vstack([start, exit_[:-1]])
    return float(np.hypot(*(entry - prev).T).sum())


def improve_order(strokes: list[Stroke], start, *, time_limit_s: float = 2.0,
                  max_passes: int = 50) -> tuple[list[Stroke], int, np.ndarray, np.ndarray]:
    """2-opt with flips and or-opt with flips.

    Returns (strokes, accepted moves, order, reversed): the new sequence as indices into the given
    one, and which of them now run backwards.
    """
    n = len(strokes)
    if n < 2:
        return list(strokes), 0, np.arange(n), np.zeros(n, dtype=bool)
    start = np.asarray(start, float)
    order = np.arange(n)
    reversed_ = np.zeros(n, dtype=bool)
    first = np.array([s[0] for s in strokes])
    last = np.array([s[-1] for s in strokes])
    deadline = time.perf_counter() + time_limit_s
    eps = 1e-9
    moves = 0

    def endpoints():
        entry = np.where(reversed_[:, None], last[order], first[order])
        exit_ = np.where(reversed_[:, None], first[order], last[order])
        return entry, exit_

    for _ in range(max_passes):
        improved = False
        # --- 2-opt: reverse order[i..j] and flip each stroke in it
        entry, exit_ = endpoints()
        for i in range(n):
            if time.perf_counter() > deadline:
                break
            a = start if i == 0 else exit_[i - 1]
            j = np.arange(i, n)
            nxt = np.vstack([entry[i + 1:], np.full((1, 2), np.nan)])
            old_next = np.hypot(*(exit_[i:] - nxt).T)
            new_next = np.hypot(*(entry[i] - nxt).T)
            old_next[-1] = new_next[-1] = 0.0
            delta = (np.hypot(*(exit_[i:] - a).T) + new_next) - (np.hypot(*(entry[i] - a)) + old_next)
            k = int(np.argmin(delta))
            if delta[k] < -eps:
                jj = j[k]
                order[i:jj + 1] = order[i:jj + 1][::-1].copy()
                reversed_[i:jj + 1] = ~reversed_[i:jj + 1][::-1]
                entry, exit_ = endpoints()
                moves += 1
                improved = True
        # --- or-opt: take one stroke out and put it back elsewhere, either way round
        for i in range(n):
            if time.perf_counter() > deadline:
                break
            entry, exit_ = endpoints()
            prev = start if i == 0 else exit_[i - 1]
            nxt = entry[i + 1] if i + 1 < n else None
            removed_gain = np.hypot(*(entry[i] - prev)) + (np.hypot(*(nxt - exit_[i])) if nxt is not None else 0)
            bridge = np.hypot(*(nxt - prev)) if nxt is not None else 0.0
            gain = removed_gain - bridge
            # candidate gaps between positions p-1 and p in the sequence without i
            keep = np.r_[0:i, i + 1:n]
            e_in, x_out = entry[keep], exit_[keep]
            before = np.vstack([start, x_out])            # exit before gap g (g = 0..n-1)
            after = np.vstack([e_in, np.full((1, 2), np.nan)])
            gap_old = np.hypot(*(after - before).T)
            gap_old[-1] = 0.0
            best = None
            for flip in (False, True):
                s_in, s_out = (exit_[i], entry[i]) if flip else (entry[i], exit_[i])
                cost = np.hypot(*(before - s_in).T) + np.hypot(*(after - s_out).T)
                cost[-1] = np.hypot(*(before[-1] - s_in))
                delta = cost - gap_old - gain
                g = int(np.argmin(delta))
                if delta[g] < -eps and (best is None or delta[g] < best[0]):
                    best = (float(delta[g]), g, flip)
            if best is not None:
                _, g, flip = best
                item, rev = order[i], reversed_[i] ^ flip
                order = np.insert(np.delete(order, i), g, item)
                reversed_ = np.insert(np.delete(reversed_, i), g, rev)
                moves += 1
                improved = True
        if not improved or time.perf_counter() > deadline:
            break
    out = [strokes[k][::-1] if r else strokes[k] for k, r in zip(order, reversed_)]
    return out, moves, order, reversed_


def _reenter_loops(strokes: list[Stroke], start, closed_tol: float) -> int:
    """Re-start each closed stroke at the vertex closest to its neighbours (in place)."""
    rotations = 0
    for i, s in enumerate(strokes):
        if not _is_closed(s, closed_tol):
            continue
        prev = np.asarray(start, float) if i == 0 else strokes[i - 1][-1]
        ring = s[:-1]
        cost = np.hypot(*(ring - prev).T)
        if i + 1 < len(strokes):
            cost = cost + np.hypot(*(ring - strokes[i + 1][0]).T)
        k = int(np.argmin(cost))
        if k and cost[k] < cost[0] - 1e-9:
            strokes[i] = _rotate_loop(s, k)
            rotations += 1
    return rotations


def plan(strokes: Sequence[Stroke], *, merge_tol: float = 0.5, simplify_tol: float = 0.2,
         start: Sequence[float] = (0.0, 0.0), time_limit_s: float = 2.0, improve: bool = True) -> PlanResult:
    """Merge, simplify and order strokes (units are the strokes' own; tolerances in the same units)."""
    t0 = time.perf_counter()
    given = [np.asarray(s, float) for s in strokes if len(s)]
    before = stats(given, start)
    merged, merges, merge_flips = merge_strokes(given, merge_tol)
    simplified = [rdp(s, simplify_tol) for s in merged]
    closed_tol = max(merge_tol, 1e-9)
    ordered, flipped, rotations = greedy_order(simplified, start, closed_tol)
    greedy_pen_up = stats(ordered, start).pen_up
    moves = 0
    if improve:
        remaining = max(time_limit_s - (time.perf_counter() - t0), 0.05)
        ordered, moves, order, reversed_ = improve_order(ordered, start, time_limit_s=remaining)
        flipped = [flipped[k] ^ bool(r) for k, r in zip(order, reversed_)]
        rotations += _reenter_loops(ordered, start, closed_tol)
    # a closed stroke has no direction worth counting; an open one drawn from its other end is a flip
    flips = merge_flips + sum(f for f, s in zip(flipped, ordered) if not _is_closed(s, closed_tol))
    return PlanResult(strokes=ordered, before=before, after=stats(ordered, start), greedy_pen_up=greedy_pen_up,
                      merges=merges, flips=flips, rotations=rotations, improvement_moves=moves,
                      seconds=time.perf_counter() - t0)
