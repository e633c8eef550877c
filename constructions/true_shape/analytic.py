"""The exact true shape of triangle ABC (numpy): sides, angles, area. Never imported by
:mod:`.construction`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np


def _angle(u: np.ndarray, v: np.ndarray) -> float:
    return math.degrees(math.atan2(float(np.linalg.norm(np.cross(u, v))), float(u @ v)))


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """Sides a = |BC|, b = |CA|, c = |AB|, the angles at A, B, C in degrees, the area, and the
    height h_c from C onto AB (the area is ½·c·h_c)."""
    a_, b_, c_ = (np.asarray(values[k], dtype=float) for k in "ABC")
    area = 0.5 * float(np.linalg.norm(np.cross(b_ - a_, c_ - a_)))
    c = float(np.linalg.norm(b_ - a_))
    return {
        "a": float(np.linalg.norm(c_ - b_)),
        "b": float(np.linalg.norm(a_ - c_)),
        "c": c,
        "A_deg": _angle(b_ - a_, c_ - a_),
        "B_deg": _angle(c_ - b_, a_ - b_),
        "C_deg": _angle(a_ - c_, b_ - c_),
        "area": area,
        "h_c": 2 * area / c,
    }
