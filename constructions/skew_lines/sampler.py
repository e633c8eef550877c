"""Random well-conditioned configurations of ``skew-lines`` (worksheets, property tests).

Both lines at least 40 units long and at least 20° apart, at least 8 units apart, the feet M and
N of their common perpendicular near the given segments; the recall lines that carry N back
cross CD's projections at 10° at least (in the base view, and in the first auxiliary view);
every point in the first dihedral; the whole construction fits A3 at 1:1.
"""

from __future__ import annotations

import math
import random
from typing import Any

import numpy as np


def _point(rng: random.Random) -> tuple[float, float, float]:
    return (round(rng.uniform(5, 55), 1), round(rng.uniform(-60, 40), 1), round(rng.uniform(5, 50), 1))


def _sin(p: np.ndarray, q: np.ndarray) -> float:
    return float(abs(p[0] * q[1] - p[1] * q[0]) / (np.linalg.norm(p) * np.linalg.norm(q)))


def _cos(p: np.ndarray, q: np.ndarray) -> float:
    return float(abs(p @ q) / (np.linalg.norm(p) * np.linalg.norm(q)))


def conditioned(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray) -> bool:
    """The checks of the module docstring, short of the fit."""
    u, w = B - A, D - C
    if min(np.linalg.norm(u), np.linalg.norm(w)) < 40:
        return False
    n = np.cross(u, w)
    sin_uw = np.linalg.norm(n) / (np.linalg.norm(u) * np.linalg.norm(w))
    if sin_uw < math.sin(math.radians(20)):
        return False
    r = A - C
    a, b, c, d_, e = u @ u, u @ w, w @ w, u @ r, w @ r
    det = a * c - b * b
    s, t = (b * e - c * d_) / det, (a * e - b * d_) / det
    M, N = A + s * u, C + t * w
    if np.linalg.norm(N - M) < 8 or not (-0.2 <= s <= 1.2 and -0.2 <= t <= 1.2):
        return False
    if min(M[0], M[2], N[0], N[2]) < 0:
        return False
    sin10 = math.sin(math.radians(10))
    plan, elev = _cos(u[[0, 1]], w[[0, 1]]), _cos(u[[1, 2]], w[[1, 2]])
    base = (0, 1) if plan >= elev else (1, 2)  # as the construction chooses
    if max(plan, elev) < sin10:  # the recall line from view 1 would run along C′D′
        return False
    if min(np.linalg.norm(u[list(base)]), np.linalg.norm(w[list(base)])) < 0.3 * 40:
        return False
    # the first auxiliary view looks along the horizontal (or frontal) perpendicular to AB's base view
    look = np.zeros(3)
    look[base[0]], look[base[1]] = -u[base[1]], u[base[0]]
    look /= np.linalg.norm(look)
    e1 = u / np.linalg.norm(u)
    e2 = np.cross(look, e1)
    w1 = np.array([w @ e1, w @ e2])
    return _sin(np.array([1.0, 0.0]), w1) >= sin10


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid values A, B, C, D (see the module docstring): redrawn until they are."""
    from constructions.protocol import sample_points
    from constructions.skew_lines import SKEW_LINES

    return sample_points(rng, "ABCD", _point, conditioned, SKEW_LINES.fits)
