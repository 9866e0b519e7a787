"""A URDF of the right arm alone (torso -> r_gripper), written from ``nao.py``'s numbers.

For tools that read URDF (ikpy in the tests and benchmark, a viewer); the MuJoCo model may use it
too (remember ``<compiler angle="radian"/>``). The finger-closing RHand joint is written as a fixed
``r_gripper_joint``: it does not move the r_gripper origin.
"""

from __future__ import annotations

from app.kinematics.nao import GRIPPER_MASS, GRIPPER_OFFSET, RIGHT_ARM, TORSO_COM, TORSO_INERTIA, TORSO_MASS


def _inertial(mass: float, com, inertia) -> str:
    ixx, ixy, ixz, iyy, iyz, izz = inertia
    return (f'    <inertial>\n      <mass value="{mass!r}"/>\n'
            f'      <origin rpy="0 0 0" xyz="{com[0]!r} {com[1]!r} {com[2]!r}"/>\n'
            f'      <inertia ixx="{ixx!r}" ixy="{ixy!r}" ixz="{ixz!r}" '
            f'iyy="{iyy!r}" iyz="{iyz!r}" izz="{izz!r}"/>\n'
            '    </inertial>\n')


def right_arm_urdf() -> str:
    """The URDF text (SI units, radians)."""
    out = ['<?xml version="1.0"?>\n<robot name="NaoV50RightArm">\n',
           '  <link name="torso">\n', _inertial(TORSO_MASS, TORSO_COM, TORSO_INERTIA), '  </link>\n']
    parent = "torso"
    for j in RIGHT_ARM:
        x, y, z = j.parent_offset
        ax = " ".join(repr(float(a)) for a in j.axis)
        out.append(f'  <joint name="{j.name}" type="revolute">\n    <parent link="{parent}"/>\n'
                   f'    <child link="{j.child_link}"/>\n    <origin rpy="0 0 0" xyz="{x!r} {y!r} {z!r}"/>\n'
                   f'    <axis xyz="{ax}"/>\n    <limit effort="{j.effort!r}" lower="{j.lower!r}" '
                   f'upper="{j.upper!r}" velocity="{j.velocity!r}"/>\n  </joint>\n')
        out += [f'  <link name="{j.child_link}">\n', _inertial(j.child_mass, j.child_com, j.child_inertia),
                '  </link>\n']
        parent = j.child_link
    gx, gy, gz = GRIPPER_OFFSET
    out.append(f'  <joint name="r_gripper_joint" type="fixed">\n    <parent link="{parent}"/>\n'
               f'    <child link="r_gripper"/>\n    <origin rpy="0 0 0" xyz="{gx!r} {gy!r} {gz!r}"/>\n'
               '  </joint>\n')
    tiny = (1.1e-09, 0, 0, 1.1e-09, 0, 1.1e-09)  # the URDF's placeholder inertia of r_gripper
    out += ['  <link name="r_gripper">\n', _inertial(GRIPPER_MASS, (0.0, 0.0, 0.0), tiny),
            '  </link>\n</robot>\n']
    return "".join(out)
