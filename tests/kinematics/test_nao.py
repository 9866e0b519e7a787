"""Chain data against the naoV50 URDF (values typed from nao_description's nao.urdf), URDF export, timing."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from app.kinematics import JOINT_NAMES, LOWER, RIGHT_ARM, UPPER, VELOCITY_LIMIT
from app.kinematics.nao import EFFORT_LIMIT, GRIPPER_OFFSET, LINK_NAMES
from app.kinematics.timing import min_segment_durations
from app.kinematics.urdf import right_arm_urdf

# name: (origin xyz, axis, lower, upper, velocity, effort, child mass) from the URDF's <joint>/<link>.
URDF = {
    "RShoulderPitch": ((0, -0.098, 0.1), (0, 1, 0), -2.08567, 2.08567, 8.26797, 1.329, 0.09304),
    "RShoulderRoll": ((0, 0, 0), (0, 0, 1), -1.32645, 0.314159, 7.19407, 1.783, 0.15777),
    "RElbowYaw": ((0.105, -0.015, 0), (1, 0, 0), -2.08567, 2.08567, 8.26797, 1.547, 0.06483),
    "RElbowRoll": ((0, 0, 0), (0, 0, 1), 0.0349066, 1.54462, 7.19407, 1.532, 0.07761),
    "RWristYaw": ((0.05595, 0, 0), (1, 0, 0), -1.82387, 1.82387, 24.6229, 0.4075, 0.18533),
}


def test_joint_order_is_the_contract_order():
    assert JOINT_NAMES == ("RShoulderPitch", "RShoulderRoll", "RElbowYaw", "RElbowRoll", "RWristYaw")
    assert LINK_NAMES == ("RShoulder", "RBicep", "RElbow", "RForeArm", "r_wrist", "r_gripper")


@pytest.mark.parametrize("joint", RIGHT_ARM, ids=lambda j: j.name)
def test_joint_matches_urdf(joint):
    origin, axis, lower, upper, velocity, effort, mass = URDF[joint.name]
    assert joint.parent_offset == pytest.approx(origin) and joint.axis == axis
    limits = (joint.lower, joint.upper, joint.velocity, joint.effort)
    assert limits == pytest.approx((lower, upper, velocity, effort))
    assert joint.child_mass == pytest.approx(mass)
    inertia = joint.inertia_matrix
    np.testing.assert_allclose(inertia, inertia.T)
    assert np.all(np.linalg.eigvalsh(inertia) > 0)  # a physical inertia tensor
    ev = np.sort(np.linalg.eigvalsh(inertia))
    assert ev[2] <= ev[0] + ev[1] + 1e-12  # triangle inequality of principal moments


def test_gripper_offset_and_arrays():
    assert GRIPPER_OFFSET == (0.05775, 0.0, -0.01213)
    for arr, field in ((LOWER, 2), (UPPER, 3), (VELOCITY_LIMIT, 4), (EFFORT_LIMIT, 5)):
        assert arr.shape == (5,)
        np.testing.assert_allclose(arr, [URDF[n][field] for n in JOINT_NAMES])
    assert np.all(LOWER < UPPER) and np.all(VELOCITY_LIMIT > 0)


def test_velocity_limits_time_a_joint_path():
    q = np.zeros((3, 5))
    q[1, 0] = 0.826797  # RShoulderPitch: 0.1 s at 8.26797 rad/s
    q[2] = q[1]
    q[2, 4] = 2.46229  # RWristYaw: 0.1 s at 24.6229 rad/s
    q[2, 3] = 1.438814  # RElbowRoll: 0.2 s at 7.19407 rad/s, the slowest joint of that step
    np.testing.assert_allclose(min_segment_durations(q), [0.1, 0.2])
    np.testing.assert_allclose(min_segment_durations(q, speed_fraction=0.5), [0.2, 0.4])
    with pytest.raises(ValueError):
        min_segment_durations(q, speed_fraction=0)


def test_exported_urdf_carries_the_same_numbers():
    root = ET.fromstring(right_arm_urdf())
    joints = {j.get("name"): j for j in root.iter("joint")}
    assert list(joints) == list(JOINT_NAMES) + ["r_gripper_joint"]
    for joint in RIGHT_ARM:
        el = joints[joint.name]
        xyz = [float(v) for v in el.find("origin").get("xyz").split()]
        assert xyz == pytest.approx(joint.parent_offset)
        limit = el.find("limit")
        assert float(limit.get("velocity")) == joint.velocity and float(limit.get("lower")) == joint.lower
    grip = [float(v) for v in joints["r_gripper_joint"].find("origin").get("xyz").split()]
    assert grip == pytest.approx(GRIPPER_OFFSET)
    masses = {link.get("name"): float(link.find("inertial/mass").get("value")) for link in root.iter("link")}
    assert masses["RBicep"] == pytest.approx(0.15777) and masses["torso"] == pytest.approx(1.04956)
