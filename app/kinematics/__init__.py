"""NAO V5 right-arm kinematics: chain data, FK/Jacobian, numeric and closed-form IK, board placement.

Pure numpy, torso frame, metres and radians; joint order ``nao.JOINT_NAMES``. The end effector is
``r_gripper`` unless a ``tool_offset`` (a point of the r_wrist frame, e.g. a pen tip) is given.
"""

from app.kinematics.closed_form import solve_ik_closed_form
from app.kinematics.common import DRAWING_POSTURE, POSITION_TOLERANCE, IKResult
from app.kinematics.fk import fk, fk_and_jacobian, jacobian, link_frames
from app.kinematics.ik import max_reach, solve_ik
from app.kinematics.nao import (
    GRIPPER_OFFSET,
    JOINT_NAMES,
    LINK_NAMES,
    LOWER,
    RIGHT_ARM,
    UPPER,
    VELOCITY_LIMIT,
    Joint,
)
from app.kinematics.placement import (
    DEFAULT_BOARD,
    Board,
    Placement,
    Region,
    place_drawing,
    reachable_region,
    tool_tilt,
)

__all__ = [
    "DEFAULT_BOARD", "DRAWING_POSTURE", "GRIPPER_OFFSET", "JOINT_NAMES", "LINK_NAMES", "LOWER",
    "POSITION_TOLERANCE", "RIGHT_ARM", "UPPER", "VELOCITY_LIMIT", "Board", "IKResult", "Joint",
    "Placement", "Region", "fk", "fk_and_jacobian", "jacobian", "link_frames", "max_reach", "place_drawing",
    "reachable_region", "solve_ik", "solve_ik_closed_form", "tool_tilt",
]
