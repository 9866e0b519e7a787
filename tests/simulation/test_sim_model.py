"""The MuJoCo model is the arm of nao.py: ranges in radians, masses, inertias, efforts, geometry."""

from __future__ import annotations

import itertools

import mujoco
import numpy as np
import pytest

from app.kinematics import nao
from app.simulation.board import DEFAULT_DRAWING_AREA, BoardPlacement
from app.simulation.mjcf import (
    BOARD_GEOM,
    GRIPPER_SITE,
    PEN_TIP_GEOM,
    Pen,
    build_mjcf,
    build_model,
    joint_effort,
    joint_qpos_indices,
    pen_tilt_deg,
    site_positions,
)
from app.kinematics import link_frames
from app.simulation.plan import PEN_DRAWING_POSTURE, pen_ik


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return build_model()


def test_radian_compiler_and_joint_ranges_equal_nao_limits(model):
    assert '<compiler angle="radian"' in build_mjcf()
    for joint in nao.RIGHT_ARM:
        jid = model.joint(joint.name).id
        assert model.jnt_limited[jid]
        np.testing.assert_allclose(model.jnt_range[jid], [joint.lower, joint.upper], rtol=0, atol=1e-9)
        aid = model.actuator(joint.name).id
        np.testing.assert_allclose(model.actuator_ctrlrange[aid], [joint.lower, joint.upper], atol=1e-9)
    # The degrees pitfall would leave every range under 0.05 rad wide.
    assert (np.diff(model.jnt_range[joint_qpos_indices(model)], axis=1) > 0.5).all()


def test_masses_inertias_and_efforts_come_from_nao(model):
    for joint in nao.RIGHT_ARM:
        bid = model.body(joint.child_link).id
        assert model.body_mass[bid] == pytest.approx(joint.child_mass, abs=1e-9)
        np.testing.assert_allclose(model.body_ipos[bid], joint.child_com, atol=1e-9)
        inertia = getattr(joint, "child_inertia", None)
        if inertia is not None and any(inertia):
            ixx, ixy, ixz, iyy, iyz, izz = inertia
            full = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
            np.testing.assert_allclose(np.sort(model.body_inertia[bid]), np.sort(np.linalg.eigvalsh(full)),
                                       rtol=1e-6)
        aid = model.actuator(joint.name).id
        effort = joint_effort(joint)
        np.testing.assert_allclose(model.actuator_forcerange[aid], [-effort, effort])
        np.testing.assert_allclose(model.jnt_actfrcrange[model.joint(joint.name).id], [-effort, effort])
    if hasattr(nao, "EFFORT_LIMIT") and np.all(nao.EFFORT_LIMIT > 0):
        np.testing.assert_allclose([joint_effort(j) for j in nao.RIGHT_ARM], nao.EFFORT_LIMIT)


def test_zero_pose_pen_tip_is_the_chain_offsets_plus_the_pen(model):
    pen = Pen()
    # At zero angles every link frame is parallel to the torso: the offsets just add up.
    gripper = sum(np.asarray(j.parent_offset) for j in nao.RIGHT_ARM) + np.asarray(nao.GRIPPER_OFFSET)
    np.testing.assert_allclose(site_positions(model, np.zeros(5), GRIPPER_SITE)[0], gripper, atol=1e-9)
    np.testing.assert_allclose(site_positions(model, np.zeros(5))[0], gripper + pen.tip_offset, atol=1e-9)
    np.testing.assert_allclose(pen.tool_offset, np.asarray(nao.GRIPPER_OFFSET) + pen.tip_offset)


def test_gripper_site_matches_the_kinematics_fk_at_random_poses(model):
    fk = pytest.importorskip("app.kinematics.fk").fk
    rng = np.random.default_rng(3)
    q = rng.uniform(nao.LOWER, nao.UPPER, size=(50, 5))
    np.testing.assert_allclose(site_positions(model, q, GRIPPER_SITE), fk(q), atol=1e-9)


def test_only_the_pen_tip_and_the_board_can_touch(model):
    def can_collide(a: int, b: int) -> bool:
        return bool((model.geom_contype[a] & model.geom_conaffinity[b])
                    or (model.geom_contype[b] & model.geom_conaffinity[a]))

    pairs = {frozenset((model.geom(a).name, model.geom(b).name))
             for a, b in itertools.combinations(range(model.ngeom), 2) if can_collide(a, b)}
    assert pairs == {frozenset((PEN_TIP_GEOM, BOARD_GEOM))}
    assert model.npair == 0 and model.nexclude == 0


def test_board_surface_is_where_the_placement_says():
    board = BoardPlacement(origin=(0.1, 0.05, -0.03), x_axis=(0, -1, 0), y_axis=(1, 0, 0), width=0.2,
                           height=0.1)
    model = build_model(board)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    gid = model.geom(BOARD_GEOM).id
    # The box's top face centre is the surface centre; its half-height is along the normal.
    top = data.geom_xpos[gid] + data.geom_xmat[gid].reshape(3, 3) @ [0, 0, model.geom_size[gid, 2]]
    np.testing.assert_allclose(top, board.to_torso([[0.1, 0.05, 0.0]])[0], atol=1e-9)
    np.testing.assert_allclose(board.to_board(board.to_torso([[0.03, 0.07, 0.01]])), [[0.03, 0.07, 0.01]])


def test_servos_hold_a_pose_against_gravity(model):
    data = mujoco.MjData(model)
    idx = joint_qpos_indices(model)
    q = np.array([0.3, -0.4, 0.8, 1.0, -0.3])
    data.qpos[idx] = q
    data.ctrl[:] = q
    for _ in range(500):  # 1 s
        mujoco.mj_step(model, data)
    assert np.abs(data.qpos[idx] - q).max() < 1e-4
    assert data.ncon == 0  # pen far above the board in this pose


def test_drawing_posture_holds_the_pen_vertical_over_the_area_centre(model):
    board = BoardPlacement()
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    target = board.to_torso([[(x0 + x1) / 2, (y0 + y1) / 2, Pen().tip_radius - 0.002]])[0]
    assert pen_tilt_deg(model, PEN_DRAWING_POSTURE, board)[0] < 0.1
    np.testing.assert_allclose(site_positions(model, PEN_DRAWING_POSTURE)[0], target, atol=1e-3)
    # Zero yaws: the planar arm of plan.py, whose pen is vertical where RShoulderPitch is 0.
    assert PEN_DRAWING_POSTURE[2] == PEN_DRAWING_POSTURE[4] == 0.0


@pytest.mark.parametrize("pen", [Pen(), Pen(length=0.07), Pen(axis=(0.3, -0.2, -1.0), length=0.05),
                                 Pen(spring=0.0)], ids=["default", "long", "slanted", "rigid"])
def test_pen_tool_offset_is_the_compiled_models_pen_tip_site(pen):
    """The kinematics' FK with Pen.tool_offset and MuJoCo's pen_tip site agree at random poses."""
    fk = pytest.importorskip("app.kinematics").fk
    model = build_model(pen=pen)
    q = np.random.default_rng(7).uniform(nao.LOWER, nao.UPPER, size=(300, 5))
    np.testing.assert_allclose(site_positions(model, q), fk(q, pen.tool_offset), atol=1e-9)


def test_pen_ik_puts_the_mujoco_pen_tip_on_the_targets(model):
    board = BoardPlacement()
    rng = np.random.default_rng(8)
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    targets = board.to_torso(np.column_stack([rng.uniform(x0, x1, 400), rng.uniform(y0, y1, 400),
                                              rng.uniform(-0.001, 0.011, 400)]))
    result = pen_ik(targets)
    assert result.reachable.all()
    np.testing.assert_allclose(site_positions(model, result.angles), targets, atol=1e-5)
    assert np.all((result.angles >= nao.LOWER) & (result.angles <= nao.UPPER))


def _area_grid(margin: float = 0.0, n: tuple[int, int] = (17, 21)) -> np.ndarray:
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    xs = np.linspace(x0 - margin, x1 + margin, n[0])
    ys = np.linspace(y0 - margin, y1 + margin, n[1])
    return np.array([[x, y] for x in xs for y in ys])


def test_default_drawing_area_holds_a_portrait_face_and_sits_on_the_board():
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    assert x1 - x0 >= 0.078 and y1 - y0 >= 0.10  # width (board x) and height (board y)
    assert (x1 - x0) / (y1 - y0) == pytest.approx(200 / 260, rel=1e-3)  # the face frame's aspect
    board = BoardPlacement()
    corners = np.array([[x0, y0], [x1, y1]])
    assert board.contains(corners, margin=0.01).all()
    torso = board.to_torso(_area_grid())
    assert torso[:, 0].min() >= 0.07  # clear of the chest
    np.testing.assert_allclose(torso[:, 2], board.origin[2])  # a level table


def test_default_drawing_area_is_reachable_on_the_paper_and_at_lift_height(model):
    board = BoardPlacement()
    pen = Pen()
    for z in (pen.tip_radius - 0.002, pen.tip_radius + 0.010):
        points = board.to_torso(np.column_stack([_area_grid(), np.full(17 * 21, z)]))
        for point in points[::7]:  # each point on its own: no help from a path
            result = pen_ik(point[None], pen)
            assert result.position_error[0] <= 1e-5, point
        whole = pen_ik(points, pen)
        assert whole.reachable.all()
        np.testing.assert_allclose(site_positions(model, whole.angles), points, atol=1e-5)
        tilt = pen_tilt_deg(model, whole.angles, board)
        if z < 0:  # on the paper: vertical over most of the area, leaning toward its corners (board.py)
            assert np.median(tilt) < 1.0 and np.percentile(tilt, 95) < 20 and tilt.max() < 26
        else:  # lifted 10 mm, the arm pitches up a little
            assert np.median(tilt) < 5.0 and tilt.max() < 35
        # The hand stays well above the paper, the elbow beside the body.
        frames = link_frames(whole.angles)
        assert (board.to_board(frames[:, -1, :3, 3])[:, 2] > 0.03).all()
        assert (frames[:, 2, 1, 3] < -0.085).all()


def test_a_ring_around_the_default_drawing_area_is_reachable_too():
    board = BoardPlacement()
    ring = _area_grid(margin=0.003, n=(30, 36))
    inside = board.contains(ring, margin=0.0)
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    outer = ~((ring[:, 0] > x0) & (ring[:, 0] < x1) & (ring[:, 1] > y0) & (ring[:, 1] < y1))
    assert inside.all() and outer.sum() > 50
    points = board.to_torso(np.column_stack([ring[outer], np.full(outer.sum(), Pen().tip_radius - 0.002)]))
    assert pen_ik(points).reachable.all()


def test_default_drawing_area_is_what_place_drawing_finds_for_the_pen_tip():
    """board.py's recipe, rerun: the largest face-aspect rectangle with a 3 mm ring, pen within 30 deg."""
    from app.kinematics import Board, place_drawing

    board, pen = BoardPlacement(), Pen()
    contact = Board(board.to_torso([[0.0, 0.0, pen.tip_radius - 0.002]])[0], board.x_axis, board.y_axis)
    found = place_drawing((200.0, 260.0), board=contact, margin=0.003, step=0.0025,
                          tool_offset=pen.tool_offset, posture=PEN_DRAWING_POSTURE, tool_axis=pen.axis,
                          max_tilt=np.radians(30))
    x0, y0, x1, y1 = DEFAULT_DRAWING_AREA
    area = np.array([x1 - x0, y1 - y0])
    np.testing.assert_allclose(found.size, area, rtol=0.02)
    np.testing.assert_allclose(found.offset + found.size / 2, [(x0 + x1) / 2, (y0 + y1) / 2], atol=0.002)
