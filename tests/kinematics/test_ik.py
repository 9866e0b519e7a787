"""Numeric and closed-form IK: round trips, limits, unreachable points, paths, agreement with ikpy."""

import warnings

import numpy as np
import pytest

from app.kinematics import DRAWING_POSTURE, fk, solve_ik, solve_ik_closed_form
from app.kinematics.nao import LOWER, UPPER

TOL = 1e-5


def _random_reachable(n, seed):
    """Targets made by FK from random joint vectors within the limits: reachable by construction."""
    q = np.random.default_rng(seed).uniform(LOWER, UPPER, (n, 5))
    return fk(q)


def _within_limits(q):
    return np.all((q >= LOWER) & (q <= UPPER))


def _drawing_targets(n, seed):
    """Points around the default board's middle (z = 0 table, x 10-19 cm, y -14..-5 cm)."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(0.10, 0.185, n), rng.uniform(-0.14, -0.055, n), np.zeros(n)])


def test_round_trip_over_the_whole_workspace():
    p = _random_reachable(1500, seed=10)
    r = solve_ik(p, warm_start=False)
    assert r.angles.shape == (1500, 5) and r.position_error.shape == (1500,)
    assert _within_limits(r.angles)
    err = np.linalg.norm(fk(r.angles) - p, axis=1)
    np.testing.assert_allclose(err, r.position_error, atol=1e-12)  # the reported error is the true one
    assert np.mean(r.reachable) >= 0.999
    assert np.all(err[r.reachable] <= TOL)


def test_round_trip_on_the_drawing_area_and_posture():
    p = _drawing_targets(500, seed=11)
    r = solve_ik(p, warm_start=False)
    assert r.reachable.all() and _within_limits(r.angles)
    assert np.all(np.linalg.norm(fk(r.angles) - p, axis=1) <= TOL)
    # The redundancy goes to the posture: the yaws stay near its values over the board's middle.
    inner = np.all(np.abs(p[:, :2] - [0.1425, -0.0975]) < 0.025, axis=1)
    assert np.max(np.abs(r.angles[inner][:, [2, 4]] - DRAWING_POSTURE[[2, 4]])) < 0.5


def test_posture_term_pulls_toward_the_given_posture():
    p = _drawing_targets(100, seed=12)
    a = solve_ik(p, warm_start=False, posture=[0.9, -0.4, 1.0, 1.1, 0.5])
    b = solve_ik(p, warm_start=False, posture=[0.5, -0.5, -0.5, 1.1, -0.5])
    assert a.reachable.all() and b.reachable.all()
    assert np.mean(a.angles[:, 2]) > np.mean(b.angles[:, 2]) + 0.5


def test_unreachable_points_are_flagged_not_clipped():
    p = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.1], [0.3, -0.1, 0.1], [0.14, -0.1, 0.0]])
    r = solve_ik(p, warm_start=False)
    assert r.reachable.tolist() == [False, False, False, True]
    assert _within_limits(r.angles)
    # The residual is the distance left at the returned angles, at least the gap beyond full reach.
    reach = np.linalg.norm([0.105, -0.015]) + np.linalg.norm([0.1137, -0.01213])
    shoulder = np.array([0.0, -0.098, 0.1])
    gap = np.linalg.norm(p[:3] - shoulder, axis=1) - reach
    assert np.all(r.position_error[:3] >= gap - 1e-9)
    assert np.all(r.position_error[:3] <= gap + 0.005)  # and the arm did stretch toward it
    np.testing.assert_allclose(r.position_error, np.linalg.norm(fk(r.angles) - p, axis=1), atol=1e-12)


def test_point_near_the_shoulder_is_unreachable():
    # RElbowRoll bends at most 88.5 deg, so the gripper cannot come back to the shoulder.
    r = solve_ik([0.0, -0.098, 0.1], warm_start=False)
    assert not r.reachable and r.position_error > 0.05


def test_single_point_and_empty_shapes():
    r = solve_ik([0.14, -0.1, 0.0])
    assert r.angles.shape == (5,) and np.ndim(r.position_error) == 0 and bool(r.reachable)
    for solver in (solve_ik, solve_ik_closed_form):
        empty = solver(np.zeros((0, 3)))
        assert empty.angles.shape == (0, 5) and empty.reachable.shape == (0,)
    with pytest.raises(ValueError):
        solve_ik([[0.1, 0.0, np.nan]])


def test_warm_started_path_is_continuous():
    t = np.linspace(0, 2 * np.pi, 400)
    path = np.column_stack([0.143 + 0.035 * np.cos(t), -0.097 + 0.035 * np.sin(t), np.zeros_like(t)])
    r = solve_ik(path, seed=DRAWING_POSTURE)
    assert r.reachable.all() and _within_limits(r.angles)
    step = np.linalg.norm(np.diff(path, axis=0), axis=1).max()
    assert np.abs(np.diff(r.angles, axis=0)).max() < 60 * step  # no branch jumps along the stroke


def test_explicit_seeds_are_used():
    p = _drawing_targets(20, seed=13)
    exact = solve_ik(p, warm_start=False)
    again = solve_ik(p, seed=exact.angles, warm_start=False)
    assert again.reachable.all()
    assert np.abs(again.angles - exact.angles).max() < 0.01  # started at converged answers, stayed
    assert again.iterations.sum() < exact.iterations.sum()
    with pytest.raises(ValueError):
        solve_ik(p, seed=np.zeros((3, 5)))


def test_frozen_joint_weight_keeps_it_fixed_and_limits_hold():
    p = _drawing_targets(50, seed=14)
    seed = np.tile(DRAWING_POSTURE, (50, 1))
    seed[:, 2] = 0.4  # away from the posture's elbow yaw, which would pull on it
    r = solve_ik(p, seed=seed, warm_start=False, weights=[1, 1, 0, 1, 1])
    ok = r.reachable
    assert ok.mean() > 0.8 and _within_limits(r.angles)
    np.testing.assert_allclose(r.angles[ok, 2], 0.4, atol=1e-12)


def test_closed_form_round_trip_for_many_yaws():
    rng = np.random.default_rng(20)
    for elbow_yaw, wrist_yaw in [(0.0, 0.0), (1.0, 0.0), (-1.3, 0.7), (2.0, -1.5)]:
        q = rng.uniform(LOWER, UPPER, (3000, 5))
        q[:, 2], q[:, 4] = elbow_yaw, wrist_yaw
        p = fk(q)
        r = solve_ik_closed_form(p, elbow_yaw=elbow_yaw, wrist_yaw=wrist_yaw)
        assert r.reachable.all()
        assert np.abs(fk(r.angles) - p).max() < 1e-12
        assert _within_limits(r.angles)
        np.testing.assert_array_equal(r.angles[:, [2, 4]], np.broadcast_to([elbow_yaw, wrist_yaw], (3000, 2)))


def test_closed_form_picks_the_branch_nearest_the_reference():
    q = np.array([[0.3, -0.4, 0.0, 0.9, 0.0]])
    p = fk(q)
    r = solve_ik_closed_form(p, elbow_yaw=0.0, wrist_yaw=0.0, reference=q[0])
    np.testing.assert_allclose(r.angles, q, atol=1e-9)


def test_closed_form_reports_unreachable_points():
    # Targets the 5-DOF arm reaches that need other yaws than RElbowYaw = RWristYaw = 0, and one
    # out of reach altogether.
    p = _random_reachable(300, seed=21)
    first = solve_ik_closed_form(p, elbow_yaw=0.0, wrist_yaw=0.0)
    missed = p[~first.reachable]
    assert 0 < len(missed) < len(p)
    p = np.vstack([missed, [[1.0, 0.0, 0.0]]])
    r = solve_ik_closed_form(p, elbow_yaw=0.0, wrist_yaw=0.0)
    assert not r.reachable.any()
    assert np.all(r.position_error > TOL) and _within_limits(r.angles)
    np.testing.assert_allclose(r.position_error, np.linalg.norm(fk(r.angles) - p, axis=1), atol=1e-12)
    assert solve_ik(missed, warm_start=False).reachable.mean() > 0.99  # the numeric IK uses the yaws


def test_closed_form_rejects_yaws_outside_limits():
    with pytest.raises(ValueError):
        solve_ik_closed_form([0.14, -0.1, 0.0], elbow_yaw=3.0)


@pytest.fixture(scope="module")
def ikpy_chain(tmp_path_factory):
    ikpy_chain = pytest.importorskip("ikpy.chain")
    from app.kinematics.urdf import right_arm_urdf

    path = tmp_path_factory.mktemp("urdf") / "right_arm.urdf"
    path.write_text(right_arm_urdf())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return ikpy_chain.Chain.from_urdf_file(str(path), base_elements=["torso"],
                                               active_links_mask=[False] + [True] * 5 + [False])


def test_fk_agrees_with_ikpy(ikpy_chain):
    q = np.random.default_rng(30).uniform(LOWER, UPPER, (25, 5))
    for row in q:
        full = np.zeros(7)
        full[1:6] = row
        np.testing.assert_allclose(ikpy_chain.forward_kinematics(full)[:3, 3], fk(row), atol=1e-12)


def test_ik_agrees_with_ikpy(ikpy_chain):
    p = _drawing_targets(6, seed=31)
    ours = solve_ik(p, warm_start=False)
    start = np.zeros(7)
    start[1:6] = DRAWING_POSTURE
    for target, q, err in zip(p, ours.angles, ours.position_error, strict=True):
        theirs = ikpy_chain.inverse_kinematics(target, initial_position=start)[1:6]
        their_err = np.linalg.norm(fk(theirs) - target)
        assert their_err < 1e-4 and err <= TOL
        # Both put the gripper on the target; ours is within the limits too.
        assert _within_limits(q)


def test_warm_start_repairs_a_branch_jump_along_a_stroke():
    t = np.linspace(0, 2 * np.pi, 300)
    path = np.column_stack([0.143 + 0.035 * np.cos(t), -0.097 + 0.035 * np.sin(t), np.zeros_like(t)])
    seeds = solve_ik_closed_form(path, elbow_yaw=0.0, wrist_yaw=0.0).angles
    odd = solve_ik_closed_form(path[10], elbow_yaw=1.0, wrist_yaw=0.0)
    assert odd.reachable
    seeds[10] = odd.angles  # another exact answer for that point, 1 rad of elbow yaw away
    free = np.zeros(5)  # no posture pull: each point would stay on whatever branch it starts on
    cold = solve_ik(path, seed=seeds, warm_start=False, posture_weights=free)
    assert cold.reachable.all() and np.abs(np.diff(cold.angles, axis=0)).max() > 0.5
    warm = solve_ik(path, seed=seeds, warm_start=True, posture_weights=free)
    assert warm.reachable.all() and np.abs(np.diff(warm.angles, axis=0)).max() < 0.05
