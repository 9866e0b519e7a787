"""The thesis's calibration pairs (Table 4.3.1) and its reported error figures (Tables 4.3.3-4.3.6).

Table 4.3.1 lists 16 rows although the text says 15 points: the row number 5 appears twice
((25, 10) and (32, 11)); both rows are kept here. Board z is the unspecified constant K; every
method's predictions on the board plane are independent of K (only the 4x4 matrix's translation
column changes with it), so callers pick it, 0 by default.

The robot coordinates (x' 13-19 cm forward, y' -6..-17 cm to the right, z' ~31.7 cm up) are
called "NAO end effector" in the torso frame by the thesis; z' = 31.7 cm above the torso origin
would be above NAO's head, so they look like NAOqi FRAME_ROBOT (origin between the feet) instead.
Nothing here depends on which.
"""

from __future__ import annotations

import numpy as np

# columns: x', y', z' (NAO end effector, cm), x, y (board, cm); board z = K
TABLE_4_3_1_CM = np.array([
    [13.43, -6.05, 31.73, 21, 10],
    [13.41, -7.11, 31.69, 22, 10],
    [13.26, -8.13, 31.73, 23, 10],
    [13.08, -9.11, 31.72, 24, 10],
    [13.16, -10.24, 31.67, 25, 10],
    [12.97, -17.02, 31.65, 32, 11],  # the second row numbered 5
    [13.19, -16.05, 31.65, 31, 11],
    [13.39, -15.28, 31.65, 30, 11],
    [13.49, -14.33, 31.64, 29, 11],
    [13.69, -13.33, 31.61, 28, 11],
    [15.95, -6.77, 31.39, 21, 12],
    [15.79, -7.76, 31.50, 22, 12],
    [15.55, -8.90, 31.54, 23, 12],
    [15.38, -9.80, 31.56, 24, 12],
    [15.26, -10.72, 31.57, 25, 12],
    [18.53, -7.13, 31.70, 21, 15],
], dtype=float)


def table_4_3_1(k: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Return (board, robot), each (16, 3) in metres, with board z = ``k`` metres."""
    m = TABLE_4_3_1_CM / 100.0
    board = np.column_stack([m[:, 3], m[:, 4], np.full(len(m), float(k))])
    robot = m[:, :3].copy()
    return board, robot


# Reported in cm on the thesis's 60 points (not published); rows: mean, std, variance, "MSE".
# Tables 4.3.3/4.3.4 give statistics of absolute errors, Table 4.3.6 of signed errors (its means
# are negative on y and z). In all three the "MSE" column equals mean^2 + variance * 59/60, i.e. a
# true mean of squared errors over n = 60 with an n-1 variance, not eq. 4.32's root of a sum.
THESIS_ERROR_TABLES_CM = {
    "fundamental": {  # Table 4.3.3
        "mean": (1.4508, 1.0057, 1.3379), "std": (0.63264, 0.23652, 0.29779),
        "variance": (0.40023, 0.05594, 0.08868), "mse": (2.4984, 1.0664, 1.8771)},
    "four_point": {  # Table 4.3.4
        "mean": (0.49288, 0.38818, 0.089551), "std": (0.44217, 0.32692, 0.061755),
        "variance": (0.19552, 0.10688, 0.0038137), "mse": (0.4352, 0.2558, 0.0118)},
    "ann": {  # Table 4.3.6 (signed errors)
        "mean": (0.0079, -0.0089, -0.0025), "std": (0.0922, 0.1175, 0.0636),
        "variance": (0.0085, 0.0138, 0.0040), "mse": (0.0084, 0.0137, 0.0040)},
}
THESIS_SAMPLE_COUNT = 60

# Average CPU time to establish the matrix, 50 runs, Core i5 2.5 GHz, Windows 7 32-bit (section 4.3.7).
THESIS_FIT_TIME_S = {"four_point": 0.3441, "fundamental": 0.3559, "ann": 1.1256}
