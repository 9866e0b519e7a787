"""Path planning: same drawing, less pen-up travel, never worse than greedy, flips and merges used."""

from __future__ import annotations

import numpy as np
import pytest

from app.drawing.composite import composite_strokes
from app.drawing.geometry import point_segment_distance, stroke_length
from app.drawing.pathplan import greedy_order, merge_strokes, plan, stats


def random_strokes(seed: int, n: int = 150) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    return [np.cumsum(rng.normal(0, 2, size=(rng.integers(2, 12), 2)), axis=0) + rng.uniform(0, 200, 2)
            for _ in range(n)]


def drawings():
    yield "random", random_strokes(1)
    yield "composite", composite_strokes({"face_type": 3, "face_tone": 5, "eye_shape": 4, "special_mark": 5,
                                          "nose": 9, "lip": 2, "eyebrow": 4})[0]
    # short pieces of one spiral, given shuffled and half of them reversed: merging rebuilds it
    t = np.linspace(0, 6 * np.pi, 600)
    spiral = np.column_stack([100 + t * 5 * np.cos(t), 100 + t * 5 * np.sin(t)])
    pieces = [spiral[i:i + 21] for i in range(0, 580, 20)]
    rng = np.random.default_rng(2)
    yield "pieces", [p[::-1] if rng.random() < 0.5 else p for p in (pieces[i] for i in rng.permutation(len(pieces)))]


@pytest.mark.parametrize("name,strokes", list(drawings()))
def test_plan_draws_the_same_points_within_the_tolerances(name, strokes):
    merge_tol, simplify_tol = 0.5, 0.3
    result = plan(strokes, merge_tol=merge_tol, simplify_tol=simplify_tol, kicks=3)
    out = np.vstack(result.strokes)
    given = np.vstack(strokes)
    # every given point is drawn (within the simplification and merge tolerances) ...
    reach = np.min([point_segment_distance(given, s) for s in result.strokes], axis=0)
    assert reach.max() <= simplify_tol + merge_tol + 1e-9
    # ... and every drawn vertex is a given point
    nearest = np.min(np.hypot(*(out[:, None, :] - given[None, :, :]).transpose(2, 0, 1)), axis=1)
    assert nearest.max() < 1e-9
    # pen-down length kept, up to what simplification cuts off and merge gaps add
    assert result.after.pen_down == pytest.approx(result.before.pen_down, rel=0.03)


@pytest.mark.parametrize("name,strokes", list(drawings()))
def test_pen_up_travel_is_cut_and_improvement_never_worse_than_greedy(name, strokes):
    result = plan(strokes, merge_tol=0.5, simplify_tol=0.3, kicks=3)
    assert result.after.pen_up <= result.before.pen_up
    assert result.after.pen_up <= result.greedy_pen_up + 1e-9
    assert result.after == stats(result.strokes)


@pytest.mark.parametrize("seed", range(5))
def test_two_opt_improves_on_greedy_for_scattered_strokes(seed):
    strokes = random_strokes(seed, 120)
    greedy = plan(strokes, merge_tol=0, simplify_tol=0, improve=False)
    improved = plan(strokes, merge_tol=0, simplify_tol=0, kicks=0, time_limit_s=30)
    assert greedy.after.pen_up == pytest.approx(greedy.greedy_pen_up)
    assert improved.after.pen_up < greedy.after.pen_up
    assert improved.improvement_moves > 0
    # restarts from kicked orders only replace the plan when they are shorter
    kicked = plan(strokes, merge_tol=0, simplify_tol=0, kicks=5, time_limit_s=30)
    assert kicked.after.pen_up <= improved.after.pen_up + 1e-9


def test_flips_are_used_for_parallel_lines_drawn_one_way():
    lines = [np.array([[0.0, 10.0 * i], [100.0, 10.0 * i]]) for i in range(10)]
    result = plan(lines, merge_tol=0, simplify_tol=0, kicks=0)
    assert result.flips >= 4
    # drawn as a zigzag: every pen-up move is one line spacing
    assert result.after.pen_up_between == pytest.approx(90.0)
    assert result.before.pen_up_between == pytest.approx(9 * np.hypot(100, 10))


def test_merge_joins_touching_strokes_reversing_as_needed():
    a = np.array([[0.0, 0.0], [10.0, 0.0]])
    b = np.array([[20.0, 0.0], [10.2, 0.0]])    # touches a's end with its own end: must be reversed
    c = np.array([[20.0, 0.0], [20.0, 10.0]])
    far = np.array([[50.0, 50.0], [60.0, 50.0]])
    merged, merges, flips = merge_strokes([a, b, c, far], tol=0.5)
    assert len(merged) == 2 and merges == 2 and flips >= 1
    joined = max(merged, key=len)
    assert stroke_length(joined) == pytest.approx(10 + 0.2 + 9.8 + 10)
    assert np.allclose(joined[[0, -1]], [[0, 0], [20, 10]]) or np.allclose(joined[[0, -1]], [[20, 10], [0, 0]])


def test_closed_loops_are_entered_at_the_nearest_vertex():
    square = np.array([[50, 50], [60, 50], [60, 60], [50, 60], [50, 50]], dtype=float)
    ordered, _, rotations = greedy_order([square], start=(61, 61), closed_tol=0.1)
    assert rotations == 1 and np.allclose(ordered[0][0], [60, 60]) and np.allclose(ordered[0][-1], [60, 60])


def test_empty_and_single_inputs():
    empty = plan([], merge_tol=0.5, simplify_tol=0.2)
    assert empty.strokes == [] and empty.after.pen_up == 0
    one = plan([np.array([[3.0, 4.0], [6.0, 8.0]])], start=(0, 0))
    assert one.after.pen_up == pytest.approx(5.0) and one.after.pen_up_between == 0


def test_pieces_of_one_curve_merge_back_into_one_stroke():
    name, pieces = list(drawings())[2]
    result = plan(pieces, merge_tol=0.5, simplify_tol=0.3, kicks=0)
    assert result.after.strokes == 1 and result.merges == len(pieces) - 1
    assert result.after.pen_up_between == 0
