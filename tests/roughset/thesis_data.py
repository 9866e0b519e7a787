"""Table 3.3.14 of the thesis: 10 objects, conditional attributes a1..a10, decision D.

a1 (gender) is coded M = 1, F = 0; the other codes are as printed. Object o_k is row k - 1.
"""

import numpy as np

ROWS = """
M 2 4 3 1 1 3 5 1 1 2
M 2 4 2 1 2 3 5 1 1 2
F 3 3 1 1 1 3 6 3 8 3
M 2 4 2 3 1 2 4 2 1 1
F 3 3 4 1 1 4 7 3 8 3
M 2 4 2 1 2 3 5 1 1 2
M 2 4 2 3 1 2 4 2 1 1
F 3 3 1 1 1 3 6 3 8 3
M 2 4 4 3 1 2 5 2 1 1
F 3 3 1 1 1 3 6 3 8 3
"""

_parsed = [line.split() for line in ROWS.strip().splitlines()]
RAW = [[row[0]] + [int(v) for v in row[1:]] for row in _parsed]
X = np.array([[1 if row[0] == "M" else 0] + row[1:10] for row in RAW], dtype=np.int64)
D = np.array([row[10] for row in RAW], dtype=np.int64)
NAMES = [f"a{k}" for k in range(1, 11)]


def o(*numbers: int) -> set[int]:
    """Objects by their thesis numbers (o1 = row 0)."""
    return {k - 1 for k in numbers}


def a(*numbers: int) -> tuple[int, ...]:
    """Attributes by their thesis numbers (a1 = column 0)."""
    return tuple(sorted(k - 1 for k in numbers))
