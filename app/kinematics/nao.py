"""NAO V5 (H25) right-arm chain data, from the ros-naoqi ``nao_description`` naoV50 URDF.

The single source of the arm's geometry for forward/inverse kinematics, the MuJoCo model and the
3-D view. Lengths in metres, angles in radians, torso frame: x forward, y left, z up.
Checked against the thesis's DH Table 4.4.1 (upper arm 10.5 cm, lower arm 5.595 cm, hand 5.775 cm);
the thesis drops the 15 mm elbow offset and the 12.13 mm hand drop that the URDF has.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Joint:
    name: str
    parent_offset: tuple[float, float, float]  # joint origin in the parent link frame (m)
    axis: tuple[float, float, float]
    lower: float  # rad
    upper: float  # rad
    velocity: float  # rad/s (URDF velocity limit)
    child_link: str
    child_mass: float  # kg (URDF inertial mass of the child link)
    child_com: tuple[float, float, float]  # centre of mass in the child link frame (m)


# Joint order of the contract: RShoulderPitch, RShoulderRoll, RElbowYaw, RElbowRoll, RWristYaw.
RIGHT_ARM: tuple[Joint, ...] = (
    Joint("RShoulderPitch", (0.0, -0.098, 0.100), (0, 1, 0), -2.08567, 2.08567, 8.26797,
          "RShoulder", 0.09304, (-0.00165, 0.02663, 0.00014)),
    Joint("RShoulderRoll", (0.0, 0.0, 0.0), (0, 0, 1), -1.32645, 0.314159, 7.19448,
          "RBicep", 0.15777, (0.02455, -0.00563, 0.0033)),
    Joint("RElbowYaw", (0.105, -0.015, 0.0), (1, 0, 0), -2.08567, 2.08567, 8.26797,
          "RElbow", 0.06483, (-0.02744, 0.0, -0.00014)),
    Joint("RElbowRoll", (0.0, 0.0, 0.0), (0, 0, 1), 0.0349066, 1.54462, 7.19448,
          "RForeArm", 0.07761, (0.02556, -0.00281, 0.00076)),
    Joint("RWristYaw", (0.05595, 0.0, 0.0), (1, 0, 0), -1.82387, 1.82387, 24.6229,
          "r_wrist", 0.18533, (0.03434, 0.00088, 0.00308)),
)
JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in RIGHT_ARM)
# r_gripper: fixed frame past the wrist (the contract's end-effector point).
GRIPPER_OFFSET: tuple[float, float, float] = (0.05775, 0.0, -0.01213)
TORSO_MASS = 1.0496

LOWER = np.array([j.lower for j in RIGHT_ARM])
UPPER = np.array([j.upper for j in RIGHT_ARM])
VELOCITY_LIMIT = np.array([j.velocity for j in RIGHT_ARM])
