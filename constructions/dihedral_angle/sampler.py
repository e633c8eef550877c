"""Random well-conditioned configurations of ``dihedral-angle`` (worksheets, property tests).

The edge AB at least 40 units long; C and D at least 15 units off it; the dihedral angle
between 20° and 160°; the edge's longer projection at least 30 units long (the first fold is
drawn parallel to it); every point in the first dihedral; the whole construction fits A3 at 1:1.
"""

from __future__ import annotations

import math
import random
from typing import Any

import numpy as np


def _point(rng: random.Random) -> tuple[float, float, float]:
    return (round(rng.uniform(5, 60), 1), round(rng.uniform(-60, 45), 1), round(rng.uniform(5, 55), 1))


def conditioned(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray) -> bool:
    """The checks of the module docstring, short of the fit."""
    u = B - A
    L = float(np.linalg.norm(u))
    if L < 40 or max(math.hypot(u[0], u[1]), math.hypot(u[1], u[2])) < 30:
        return False
    e = u / L
    c, d = C - A, D - A
    c, d = c - (c @ e) * e, d - (d @ e) * e
    if min(np.linalg.norm(c), np.linalg.norm(d)) < 15:
        return False
    angle = math.degrees(math.acos(float(c @ d / (np.linalg.norm(c) * np.linalg.norm(d)))))
    return 20 <= angle <= 160


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid values A, B, C, D (see the module docstring): redrawn until they are."""
    from constructions.dihedral_angle import DIHEDRAL_ANGLE
    from constructions.protocol import sample_points

    return sample_points(rng, "ABCD", _point, conditioned, DIHEDRAL_ANGLE.fits)
