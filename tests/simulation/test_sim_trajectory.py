"""Time parameterisation: speed and acceleration limits, times, pen flags, NAOqi export."""

from __future__ import annotations

import json

import numpy as np
import pytest

from app.kinematics.nao import JOINT_NAMES, LOWER, UPPER, VELOCITY_LIMIT
from app.simulation.trajectory import Limits, Move, time_parameterize, to_naoqi


def random_moves(seed: int = 0, count: int = 12) -> list[Move]:
    rng = np.random.default_rng(seed)
    q = np.array([0.6, -0.5, 0.5, 1.2, -0.5])
    p = np.zeros(3)
    moves = []
    for i in range(count):
        n = int(rng.integers(2, 30))
        steps = rng.normal(0.0, rng.choice([0.002, 0.02, 0.2]), size=(n - 1, 5))
        path = np.clip(np.vstack([q, q + np.cumsum(steps, axis=0)]), LOWER, UPPER)
        points = np.vstack([p, p + np.cumsum(rng.normal(0, 0.002, size=(n - 1, 3)), axis=0)])
        moves.append(Move(path, pen_down=i % 2 == 1, points=points))
        q, p = path[-1], points[-1]
    return moves


@pytest.mark.parametrize("fraction", [0.3, 0.1])
def test_joint_speeds_stay_within_the_fraction_of_the_velocity_limit(fraction):
    limits = Limits(safety_fraction=fraction, draw_speed=None, travel_speed=None)
    traj = time_parameterize(random_moves(1), limits)
    ratio = np.abs(traj.piece_velocities()) / (VELOCITY_LIMIT * fraction)
    assert ratio.max() <= 1 + 1e-9
    assert ratio.max() > 0.5  # the fast random moves do use the allowance


def test_accelerations_are_bounded_and_moves_start_and_end_at_rest():
    limits = Limits(acceleration=5.0, draw_speed=None, travel_speed=None)
    moves = random_moves(2)
    traj = time_parameterize(moves, limits)
    assert np.abs(traj.keyframe_accelerations()).max() <= 5.0 * (1 + 1e-9)
    # Rest at every move boundary: the velocity ramps from zero within the first piece.
    velocities = traj.piece_velocities()
    dt = np.diff(traj.times)
    starts = np.flatnonzero(np.diff(traj.move_index) != 0)
    for k in starts:
        assert np.all(np.abs(velocities[k]) / (dt[k] / 2) <= 5.0 * (1 + 1e-9))


def test_times_strictly_increase_from_zero_and_keyframes_keep_the_path():
    moves = random_moves(3)
    traj = time_parameterize(moves)
    assert traj.times[0] == 0.0
    assert np.all(np.diff(traj.times) > 0)
    np.testing.assert_allclose(traj.angles[0], moves[0].angles[0])
    np.testing.assert_allclose(traj.angles[-1], moves[-1].angles[-1])
    # Every original keyframe is on the timed path (subdivision only inserts points between them).
    for move in moves:
        for q in move.angles:
            assert np.min(np.abs(traj.angles - q).max(axis=1)) < 1e-12


def test_pen_flags_follow_the_moves():
    moves = random_moves(4, count=6)
    traj = time_parameterize(moves)
    for i, move in enumerate(moves):
        frames = np.flatnonzero(traj.move_index == i)  # the first is shared with the previous move
        if move.pen_down:  # a stroke's keyframes, both ends included, are on the paper
            assert traj.pen_down[frames].all()
        else:  # a pen-up move leaves the paper after its first keyframe (a stroke's end)
            assert not traj.pen_down[frames[1:]].any()
            assert traj.pen_down[frames[0]] == (i > 0 and moves[i - 1].pen_down)


def test_pen_speed_on_paper_is_capped():
    limits = Limits(draw_speed=0.02, travel_speed=0.05)
    traj = time_parameterize(random_moves(5), limits)
    speed = np.linalg.norm(np.diff(traj.points, axis=0), axis=1) / np.diff(traj.times)
    down = traj.pen_down[:-1] & traj.pen_down[1:] & (traj.move_index[:-1] == traj.move_index[1:])
    assert speed[down].max() <= 0.02 * (1 + 1e-9)
    assert speed[~down].max() <= 0.05 * (1 + 1e-9)


def test_lower_limits_make_a_slower_trajectory():
    moves = random_moves(6)
    # With ample acceleration the velocity limit sets the pace, so halving it about doubles the time.
    fast = time_parameterize(moves, Limits(0.3, acceleration=500.0, draw_speed=None, travel_speed=None))
    slow = time_parameterize(moves, Limits(0.15, acceleration=500.0, draw_speed=None, travel_speed=None))
    assert 1.6 < slow.duration / fast.duration < 2.05


def test_moves_must_connect():
    a = Move(np.zeros((3, 5)), pen_down=False)
    b = Move(np.full((3, 5), 0.1), pen_down=True)
    with pytest.raises(ValueError):
        time_parameterize([a, b])
    c = Move(np.zeros((3, 5)), pen_down=True, points=np.ones((3, 3)))
    d = Move(np.zeros((3, 5)), pen_down=True, points=np.zeros((3, 3)))
    with pytest.raises(ValueError):
        time_parameterize([c, d])


def test_naoqi_json_is_angle_interpolation_ready():
    traj = time_parameterize(random_moves(7))
    doc = json.loads(json.dumps(to_naoqi(traj, lead_in=1.5, min_interval=0.02)))
    assert doc["names"] == list(JOINT_NAMES)
    assert doc["isAbsolute"] is True
    assert len(doc["angleLists"]) == len(doc["timeLists"]) == 5
    times = np.array(doc["timeLists"][0])
    for angles, joint_times in zip(doc["angleLists"], doc["timeLists"]):
        assert len(angles) == len(joint_times) == len(times)
        assert all(isinstance(a, float) for a in angles) and all(isinstance(t, float) for t in joint_times)
        assert joint_times == doc["timeLists"][0]
    assert times[0] == pytest.approx(1.5)
    assert np.all(np.diff(times) > 0)
    angles = np.array(doc["angleLists"]).T
    assert np.all(angles >= LOWER - 1e-12) and np.all(angles <= UPPER + 1e-12)
    np.testing.assert_allclose(angles[-1], traj.angles[-1])
    assert times[-1] == pytest.approx(traj.duration + 1.5)
    # Dropped keyframes only where they were closer than the ALMotion cycle to the kept one.
    assert len(times) <= len(traj.times)
    assert len(doc["pen_down"]) == len(times)
    with pytest.raises(ValueError):
        to_naoqi(traj, lead_in=0.0)
