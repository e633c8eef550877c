"""The exact traces of line AB and the quadrants it passes through (numpy). Never imported by
:mod:`.construction`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from constructions.line_traces.params import QUADRANTS

#: two trace parameters closer than this (relative to |AB|) are one point of the ground line
SAME = 1e-9


def quadrant(p: np.ndarray) -> str:
    return QUADRANTS[(1 if p[0] > 0 else -1, 1 if p[2] > 0 else -1)]


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """H (Z = 0) and V (X = 0) on the line A + t(B − A), their parameters t, and the quadrants
    the line passes through, in the order from A's side to B's (t from −∞ to +∞); a line through
    the ground line (H = V) passes through two."""
    a = np.asarray(values["A"], dtype=float)
    b = np.asarray(values["B"], dtype=float)
    ab = b - a
    tH = float(-a[2] / ab[2])
    tV = float(-a[0] / ab[0])
    H, V = a + tH * ab, a + tV * ab
    H[2], V[0] = 0.0, 0.0  # on the planes exactly
    lo, hi = sorted((tH, tV))
    probes = [lo - 1.0, hi + 1.0] if hi - lo <= SAME else [lo - 1.0, 0.5 * (lo + hi), hi + 1.0]
    return {
        "H": [float(v) for v in H],
        "V": [float(v) for v in V],
        "quadrants": [quadrant(a + t * ab) for t in probes],
        "t_H": tH,
        "t_V": tV,
    }
