"""Forward kinematics and Jacobian of the right arm against poses worked out by hand from the offsets."""

import itertools

import numpy as np
import pytest

from app.kinematics import fk, jacobian, link_frames
from app.kinematics.fk import fk_and_jacobian
from app.kinematics.nao import LINK_NAMES, LOWER, UPPER

H = np.pi / 2
# Offsets, typed from the URDF (mm -> m): shoulder, elbow, lower arm, r_gripper.
SHOULDER = np.array([0.0, -0.098, 0.100])
ELBOW = np.array([0.105, -0.015, 0.0])
HAND = 0.05595 + 0.05775  # lower arm + gripper x
DROP = -0.01213


def test_zero_pose_is_the_contract_point():
    np.testing.assert_allclose(fk(np.zeros(5)), [0.2187, -0.113, 0.08787], atol=1e-12)


@pytest.mark.parametrize("q, expected", [
    # RShoulderPitch +90 deg: Ry(90) maps (x, y, z) -> (z, y, -x); the arm points down and the hand
    # drop points backwards.
    ((H, 0, 0, 0, 0), (DROP, -0.098 - 0.015, 0.100 - (0.105 + HAND))),
    # RShoulderRoll -90 deg: Rz(-90) maps (x, y, z) -> (y, -x, z); the arm points to the right.
    ((0, -H, 0, 0, 0), (-0.015, -0.098 - (0.105 + HAND), 0.100 + DROP)),
    # RElbowRoll +90 deg: the lower arm turns from +x to +y at the elbow.
    ((0, 0, 0, H, 0), (0.105, -0.098 - 0.015 + HAND, 0.100 + DROP)),
    # RElbowYaw +90 deg then RElbowRoll +90 deg: Rx(90) takes that +y lower arm to +z, the drop to +y.
    ((0, 0, H, H, 0), (0.105, -0.098 - 0.015 - DROP, 0.100 + HAND)),
    # RWristYaw +90 deg: only the 12.13 mm drop turns, from -z to +y.
    ((0, 0, 0, 0, H), (0.105 + HAND, -0.098 - 0.015 - DROP, 0.100)),
    # RShoulderPitch -90 deg: Ry(-90) maps (x, y, z) -> (-z, y, x); the arm points up.
    ((-H, 0, 0, 0, 0), (-DROP, -0.113, 0.100 + 0.105 + HAND)),
])
def test_hand_computed_poses(q, expected):
    np.testing.assert_allclose(fk(np.array(q, dtype=float)), expected, atol=1e-12)


def test_batch_matches_single_and_keeps_shape():
    q = np.random.default_rng(0).uniform(LOWER, UPPER, (50, 5))
    batch = fk(q)
    assert batch.shape == (50, 3)
    np.testing.assert_allclose(batch, np.array([fk(row) for row in q]), atol=1e-15)
    assert jacobian(q).shape == (50, 3, 5) and jacobian(q[0]).shape == (3, 5)


def test_bad_shape_is_rejected():
    with pytest.raises(ValueError):
        fk(np.zeros(4))


def test_link_frames_chain_the_offsets():
    q = np.random.default_rng(1).uniform(LOWER, UPPER, (20, 5))
    F = link_frames(q)
    assert F.shape == (20, len(LINK_NAMES), 4, 4)
    np.testing.assert_allclose(F[:, -1, :3, 3], fk(q), atol=1e-14)
    # Shoulder joints sit at the shoulder, elbow joints 10.6 cm from it, the wrist 5.595 cm further.
    np.testing.assert_allclose(F[:, 0, :3, 3], np.broadcast_to(SHOULDER, (20, 3)), atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(F[:, 2, :3, 3] - SHOULDER, axis=1), np.linalg.norm(ELBOW))
    np.testing.assert_allclose(np.linalg.norm(F[:, 4, :3, 3] - F[:, 3, :3, 3], axis=1), 0.05595)
    R = F[:, :, :3, :3]
    np.testing.assert_allclose(R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=1e-12)


def test_link_frames_at_zero_pose_are_translations():
    F = link_frames(np.zeros(5))
    np.testing.assert_allclose(F[:, :3, :3], np.broadcast_to(np.eye(3), (6, 3, 3)))
    np.testing.assert_allclose(F[3, :3, 3], SHOULDER + ELBOW, atol=1e-15)


def test_jacobian_matches_central_differences():
    q = np.random.default_rng(2).uniform(LOWER, UPPER, (200, 5))
    h = 1e-6
    numeric = np.stack([(fk(q + h * e) - fk(q - h * e)) / (2 * h) for e in np.eye(5)], axis=-1)
    np.testing.assert_allclose(jacobian(q), numeric, atol=1e-8)
    p, J = fk_and_jacobian(q)
    np.testing.assert_allclose(p, fk(q))
    np.testing.assert_allclose(J, jacobian(q))


def _dh(alpha, a, d, theta):  # eq. 4.38, modified DH
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    return np.array([[ct, -st, 0, a], [st * ca, ct * ca, -sa, -sa * d], [st * sa, ct * sa, ca, ca * d],
                     [0, 0, 0, 1]])


def _thesis_table(theta, alpha5):
    """Table 4.4.1 (in metres); alpha5 is its last row's twist (printed: +90 deg)."""
    d = np.pi / 180
    rows = [(0, 0, 0, theta[0]), (-90 * d, 0, 0, theta[1] - 90 * d), (-90 * d, 0, 0.105, theta[2]),
            (90 * d, 0, 0, theta[3]), (-90 * d, 0, 0.05595, theta[4]), (alpha5, 0, 0.05775, 0)]
    T = np.eye(4)
    for row in rows:
        T = T @ _dh(*row)
    return T[:3, 3]


def _urdf_without_offsets(q):
    """Our chain by hand, shoulder-relative, without the elbow offset and the hand drop."""
    def rx(a):
        return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])

    def ry(a):
        return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])

    def rz(a):
        return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])

    inner = np.array([0.05595, 0, 0]) + rx(q[4]) @ np.array([0.05775, 0, 0])
    return ry(q[0]) @ rz(q[1]) @ (np.array([0.105, 0, 0]) + rx(q[2]) @ rz(q[3]) @ inner)


def test_thesis_dh_table():
    """Table 4.4.1 is the URDF chain without its offsets, once its last twist is 0 (printed: +90)."""
    base = np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]])  # DH frame 0 -> torso axes (z0 = torso y)
    sign = np.array([1, -1, 1, -1, 1])
    qs = np.random.default_rng(3).uniform(LOWER, UPPER, (300, 5))
    corrected = np.array([base @ _thesis_table(sign * q, 0.0) for q in qs])
    printed = np.array([base @ _thesis_table(sign * q, np.pi / 2) for q in qs])
    no_offsets = np.array([_urdf_without_offsets(q) for q in qs])
    np.testing.assert_allclose(corrected, no_offsets, atol=1e-12)
    assert np.min(np.linalg.norm(printed - no_offsets, axis=1)) > 0.01  # the printed row is wrong
    # What the 15 mm elbow offset and the 12.13 mm hand drop change at the end-effector.
    real = fk(qs) - SHOULDER
    gap = np.linalg.norm(real - no_offsets, axis=1)
    assert 0.01 < np.median(gap) < 0.025 and gap.max() < 0.0275


def test_fk_is_periodic_and_continuous():
    q = np.random.default_rng(4).uniform(LOWER, UPPER, (30, 5))
    for k in range(5):
        shift = np.zeros(5)
        shift[k] = 2 * np.pi
        np.testing.assert_allclose(fk(q + shift), fk(q), atol=1e-12)
    for a, b in itertools.pairwise(np.linspace(LOWER, UPPER, 200)):
        assert np.linalg.norm(fk(b) - fk(a)) < 0.05
