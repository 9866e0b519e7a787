"""Tool offsets: any point of the r_wrist frame as the end effector (FK, Jacobian, both IKs, placement)."""

import numpy as np
import pytest

from app.kinematics import GRIPPER_OFFSET, Board, fk, jacobian, link_frames, place_drawing, reachable_region
from app.kinematics import solve_ik, solve_ik_closed_form
from app.kinematics.ik import MAX_REACH, max_reach
from app.kinematics.nao import LOWER, RIGHT_ARM, UPPER
from app.kinematics.placement import tool_tilt

TOL = 1e-5
PEN_TIP = np.add(GRIPPER_OFFSET, (0.0, 0.0, -0.04))  # a 4 cm pen straight out of the bottom of the fist
ODD_TOOL = np.array([0.03, 0.02, -0.05])  # with a sideways component, which r_gripper lacks


def _rot(axis, angle):
    """Rotation matrix about a coordinate axis, written out (independent of fk.py)."""
    c, s = np.cos(angle), np.sin(angle)
    return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def _fk_by_hand(q, tool):
    """p = s + Ry(q1) Rz(q2) [e + Rx(q3) Rz(q4) [w + Rx(q5) g]] with the URDF offsets typed in."""
    s, e, w = np.array([0, -0.098, 0.1]), np.array([0.105, -0.015, 0]), np.array([0.05595, 0, 0])
    inner = w + _rot("x", q[4]) @ tool
    return s + _rot("y", q[0]) @ _rot("z", q[1]) @ (e + _rot("x", q[2]) @ _rot("z", q[3]) @ inner)


def test_default_tool_is_the_gripper():
    q = np.random.default_rng(0).uniform(LOWER, UPPER, (40, 5))
    np.testing.assert_array_equal(fk(q, GRIPPER_OFFSET), fk(q))
    np.testing.assert_array_equal(jacobian(q, GRIPPER_OFFSET), jacobian(q))
    assert max_reach() == MAX_REACH == max_reach(GRIPPER_OFFSET)


@pytest.mark.parametrize("tool", [PEN_TIP, ODD_TOOL], ids=["pen", "sideways"])
def test_fk_with_a_tool_matches_the_chain_by_hand(tool):
    q = np.random.default_rng(1).uniform(LOWER, UPPER, (30, 5))
    np.testing.assert_allclose(fk(q, tool), np.array([_fk_by_hand(row, tool) for row in q]), atol=1e-14)
    np.testing.assert_allclose(link_frames(q, tool)[:, -1, :3, 3], fk(q, tool), atol=1e-14)
    # At the zero pose every frame is parallel to the torso: the tool just adds to the chain offsets.
    chain = sum(np.asarray(j.parent_offset) for j in RIGHT_ARM)
    np.testing.assert_allclose(fk(np.zeros(5), tool), chain + tool, atol=1e-15)


@pytest.mark.parametrize("tool", [PEN_TIP, ODD_TOOL], ids=["pen", "sideways"])
def test_jacobian_with_a_tool_matches_central_differences(tool):
    q = np.random.default_rng(2).uniform(LOWER, UPPER, (200, 5))
    h = 1e-6
    numeric = np.stack([(fk(q + h * e, tool) - fk(q - h * e, tool)) / (2 * h) for e in np.eye(5)], axis=-1)
    np.testing.assert_allclose(jacobian(q, tool), numeric, atol=1e-8)


@pytest.mark.parametrize("tool", [PEN_TIP, ODD_TOOL], ids=["pen", "sideways"])
def test_numeric_ik_round_trip_with_a_tool(tool):
    p = fk(np.random.default_rng(3).uniform(LOWER, UPPER, (1000, 5)), tool)
    r = solve_ik(p, tool_offset=tool, warm_start=False)
    assert np.all((r.angles >= LOWER) & (r.angles <= UPPER))
    err = np.linalg.norm(fk(r.angles, tool) - p, axis=1)
    np.testing.assert_allclose(err, r.position_error, atol=1e-12)
    assert r.reachable.mean() >= 0.998 and np.all(err[r.reachable] <= TOL)
    # The same targets taken as gripper points are a different problem: the answers differ.
    gripper = solve_ik(p[:50], warm_start=False)
    assert np.linalg.norm(fk(gripper.angles[gripper.reachable], tool) - p[:50][gripper.reachable],
                          axis=1).min() > 0.01


def test_pen_tip_path_is_solved_continuously():
    t = np.linspace(0, 2 * np.pi, 300)
    path = np.column_stack([0.17 + 0.03 * np.cos(t), -0.098 + 0.03 * np.sin(t), np.full_like(t, 0.048)])
    posture = np.array([0.0, -0.5, 0.0, 1.15, 0.0])
    r = solve_ik(path, tool_offset=PEN_TIP, posture=posture, seed=posture)
    assert r.reachable.all()
    np.testing.assert_allclose(fk(r.angles, PEN_TIP), path, atol=TOL)
    assert np.abs(np.diff(r.angles, axis=0)).max() < 0.05


@pytest.mark.parametrize("tool", [PEN_TIP, ODD_TOOL], ids=["pen", "sideways"])
def test_closed_form_with_a_tool(tool):
    rng = np.random.default_rng(4)
    for elbow_yaw, wrist_yaw in [(0.0, 0.0), (-1.0, 1.2), (1.5, -0.4)]:
        q = rng.uniform(LOWER, UPPER, (2000, 5))
        q[:, 2], q[:, 4] = elbow_yaw, wrist_yaw
        p = fk(q, tool)
        r = solve_ik_closed_form(p, elbow_yaw=elbow_yaw, wrist_yaw=wrist_yaw, tool_offset=tool)
        assert r.reachable.all()
        assert np.abs(fk(r.angles, tool) - p).max() < 1e-12


def test_bad_tool_offsets_are_rejected():
    for bad in ([0.1, 0.0], [0.0, np.nan, 0.0]):
        with pytest.raises(ValueError):
            fk(np.zeros(5), bad)
        with pytest.raises(ValueError):
            solve_ik([0.15, -0.1, 0.0], tool_offset=bad)


def test_max_reach_grows_with_the_tool_and_bounds_it():
    assert max_reach(PEN_TIP) == pytest.approx(np.hypot(0.105, 0.015) + np.linalg.norm([0.1137, 0, -0.05213]))
    q = np.random.default_rng(5).uniform(LOWER, UPPER, (5000, 5))
    assert np.linalg.norm(fk(q, PEN_TIP) - [0, -0.098, 0.1], axis=1).max() <= max_reach(PEN_TIP)
    # A point just beyond the gripper's reach but inside the pen's is reachable with the pen only.
    direction = np.array([0.6, -0.8, 0.0])
    p = np.array([0, -0.098, 0.1]) + (MAX_REACH + 0.003) * direction
    assert not solve_ik(p, warm_start=False).reachable
    assert solve_ik(p, tool_offset=PEN_TIP, warm_start=False).reachable


def test_tool_tilt_of_hand_poses():
    table = Board.table(0.0)  # normal up: a pen pointing straight down has no tilt
    pen_axis = (0.0, 0.0, -1.0)
    np.testing.assert_allclose(tool_tilt(np.zeros(5), table, pen_axis), [0.0], atol=1e-12)
    # RShoulderPitch turns the whole hand about torso y; RShoulderRoll and RElbowRoll about z
    # (at zero yaws), which leaves a vertical pen vertical.
    np.testing.assert_allclose(tool_tilt([0.3, 0, 0, 0, 0], table, pen_axis), [0.3], atol=1e-12)
    np.testing.assert_allclose(tool_tilt([0, -0.7, 0, 1.2, 0], table, pen_axis), [0.0], atol=1e-12)
    np.testing.assert_allclose(tool_tilt([0, 0, 0, 0, 0.4], table, pen_axis), [0.4], atol=1e-12)


def test_region_and_placement_with_the_pen_tip_and_a_tilt_limit():
    board = Board((0.0, 0.0, 0.048), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    posture = np.array([0.0, -0.5, 0.0, 1.15, 0.0])
    pen = dict(tool_offset=PEN_TIP, posture=posture, tool_axis=(0.0, 0.0, -1.0))
    free = reachable_region(board, step=0.01, **pen)
    strict = reachable_region(board, step=0.01, max_tilt=np.radians(10), **pen)
    assert strict.mask.sum() > 20
    assert np.all(free.mask[strict.mask]) and strict.mask.sum() < free.mask.sum()
    assert np.nanmax(strict.tilt[strict.mask]) <= np.radians(10)
    with pytest.raises(ValueError):
        reachable_region(board, max_tilt=0.1)

    pl = place_drawing((8.0, 10.0), board=board, step=0.01, max_tilt=np.radians(20), **pen)
    U, V = np.meshgrid(np.linspace(0, 8, 9), np.linspace(0, 10, 11))
    targets = pl.to_torso(np.column_stack([U.ravel(), V.ravel()]))
    r = solve_ik(targets, tool_offset=PEN_TIP, posture=posture, warm_start=False)
    assert r.reachable.all()
    assert tool_tilt(r.angles, board, pen["tool_axis"]).max() <= np.radians(20) + 1e-9
    assert pl.size[0] > 0.05
