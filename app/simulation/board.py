"""The drawing board placed in the torso frame (the thesis's board frame, section 4.3.3).

A board is a flat rectangle. Its board frame (as in app/calibration/geometry.py) has the origin at
one corner of the drawing surface, x and y in the surface and z along the surface normal, out of the
board on the side the pen lifts to. `matrix` is the homogeneous board-to-torso transform H of
eq. 4.6/4.7, so a calibration result can be turned into a placement with `BoardPlacement.from_matrix`.

The default placement (`BoardPlacement()`) is a horizontal table in front of the right arm, as in
the thesis's set-up (Table 4.3.1's end-effector heights stay within 4 mm over the drawing area),
chosen for the default 4 cm pen (mjcf.Pen) as follows.

* Height. With RElbowYaw = RWristYaw = 0 the arm is planar and the pen hangs exactly vertical when
  RShoulderPitch = 0 (plan.py): the hand then moves in the shoulder's horizontal plane (torso
  z = 10 cm) and the pen-tip centre 12.13 mm (hand drop) + 40 mm (pen) below it, at z = 4.79 cm.
  The paper is 1 mm above the tip centre (tip radius), so `TABLE_HEIGHT` = 4.9 cm: where the
  planar arm draws with the pen vertical over the widest band. (The band is an annulus about the
  shoulder's vertical, 14.6 to 21.9 cm out: RElbowRoll's 88.5 degree bend limit sets the inner
  radius, the stretched arm the outer.) Scanning table heights 3.5-5.5 cm with
  app.kinematics.placement.place_drawing (pen tip as the end effector) changes the largest face by
  under 1 mm, but the pen tilts more away from 4.9 cm; the thesis's table at torso z = 0 gives a
  7.8 x 9.7 cm face at the same limits with the pen tilted 17 degrees on average. A board tilted
  about the shoulder's y axis gains nothing (RShoulderPitch turns the whole arm about
  that axis, so every such plane at the same distance from the shoulder has the same reachable
  region).
* Orientation. No rectangle 10 cm deep (radially) fits in that band with the pen near vertical,
  but one 8 cm deep and 10 cm across nearly does: the face lies sideways, its height across the
  robot's front. Board x runs along torso +x (away from NAO), board y along torso +y (to NAO's left), the
  normal is torso +z: the face's top points to NAO's left and reads upright to someone standing at
  NAO's right, beside the drawing arm.
* Drawing area. `FACE_DRAWING_AREA` = `DEFAULT_DRAWING_AREA`, 7.8 x 10.14 cm, the face frame's
  200:260 aspect, so a face fills it: torso x 13.15-20.95 cm, y -15.0..-4.86 cm (7.6 cm clear of
  the chest front at x = 5.5 cm; the elbow stays outside y = -9 cm). It is the largest such
  rectangle, found with place_drawing, in which every pen-tip target on the paper and 10 mm above
  it (the pen-up height) is reached, with a 3 mm ring around it reached too and the pen within 30
  degrees of vertical on that ring (an 8:10 rectangle comes out 7.9 x 9.9 cm). Inside the area the
  pen is vertical at the median point (0.04 degrees), tilts 1.8 degrees on average, 14.5 at the
  95th percentile and 24.4 at the very corners (a face's outline stays clear of them); the
  drawing metrics report `pen_tilt_max_deg`. The r_gripper point stays 3.5 cm or more above the
  paper. tests/simulation check these.

Known limits: the arm's reach is the bound, not the board. Without a tilt limit the largest face
would be 10.4 x 13 cm, with the pen leaning up to 80 degrees; a 7 cm pen (table 3 cm lower) would
give 8.8 x 11 cm at the same limits.
Self-collision is not modelled beyond keeping the drawing in front of the chest.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


TABLE_HEIGHT = 0.049  # m, torso-frame z of the default board's surface (see above)
# (x_min, y_min, x_max, y_max) in the default board's frame (m): a portrait 7.8 x 10.14 cm face area.
FACE_DRAWING_AREA: tuple[float, float, float, float] = (0.0155, 0.013, 0.0935, 0.1144)
DEFAULT_DRAWING_AREA = FACE_DRAWING_AREA


@dataclass(frozen=True)
class BoardPlacement:
    origin: tuple[float, float, float] = (0.116, -0.163, TABLE_HEIGHT)  # board-frame origin, torso frame (m)
    x_axis: tuple[float, float, float] = (1.0, 0.0, 0.0)  # board x in torso coordinates
    y_axis: tuple[float, float, float] = (0.0, 1.0, 0.0)  # board y in torso coordinates
    width: float = 0.11  # extent along board x (m)
    height: float = 0.13  # extent along board y (m)
    thickness: float = 0.01  # the box lies behind the surface, along -normal (m)
    rotation: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        x = np.asarray(self.x_axis, dtype=float)
        y = np.asarray(self.y_axis, dtype=float)
        x = x / np.linalg.norm(x)
        # Gram-Schmidt, so a slightly skewed calibration still gives a proper rotation.
        y = y - x * (x @ y)
        y = y / np.linalg.norm(y)
        object.__setattr__(self, "rotation", np.column_stack([x, y, np.cross(x, y)]))

    @classmethod
    def from_matrix(cls, matrix: np.ndarray, width: float, height: float,
                    thickness: float = 0.01) -> BoardPlacement:
        """A placement from a 4x4 board-to-torso transform (eq. 4.7), e.g. a calibration result."""
        h = np.asarray(matrix, dtype=float)
        return cls(origin=tuple(h[:3, 3]), x_axis=tuple(h[:3, 0]), y_axis=tuple(h[:3, 1]),
                   width=width, height=height, thickness=thickness)

    @property
    def normal(self) -> np.ndarray:
        return self.rotation[:, 2].copy()

    @property
    def matrix(self) -> np.ndarray:
        """H of eq. 4.7: torso point = H @ [x, y, z, 1] of a board point."""
        h = np.eye(4)
        h[:3, :3] = self.rotation
        h[:3, 3] = self.origin
        return h

    @property
    def centre(self) -> np.ndarray:
        """Centre of the drawing surface, in board coordinates (x, y)."""
        return np.array([self.width / 2, self.height / 2])

    def to_torso(self, points: np.ndarray) -> np.ndarray:
        """Board points (N, 2) or (N, 3) (z = height above the surface) to torso points (N, 3)."""
        p = np.atleast_2d(np.asarray(points, dtype=float))
        if p.shape[1] == 2:
            p = np.column_stack([p, np.zeros(len(p))])
        return p @ self.rotation.T + np.asarray(self.origin)

    def to_board(self, points: np.ndarray) -> np.ndarray:
        """Torso points (N, 3) to board coordinates (N, 3): x, y in the surface, z height above it."""
        p = np.atleast_2d(np.asarray(points, dtype=float))
        return (p - np.asarray(self.origin)) @ self.rotation

    def contains(self, points_board: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Whether board points (N, 2+) lie on the surface, at least `margin` from its edges."""
        p = np.atleast_2d(np.asarray(points_board, dtype=float))
        return ((p[:, 0] >= margin) & (p[:, 0] <= self.width - margin)
                & (p[:, 1] >= margin) & (p[:, 1] <= self.height - margin))
