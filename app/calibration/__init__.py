"""Calibration from image to board to torso (thesis section 4.3): pure numpy, no web or ORM code."""

from .geometry import apply_matrix
from .image_board import board_rect_from_corners, image_to_board, image_to_board_matrix
from .methods import METHODS, MIN_PAIRS, Calibration, Residuals, calibrate, error_table

__all__ = [
    "METHODS", "MIN_PAIRS", "Calibration", "Residuals", "apply_matrix", "board_rect_from_corners",
    "calibrate", "error_table", "image_to_board", "image_to_board_matrix",
]
