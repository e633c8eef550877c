"""The exact piercing point of line DE and the plane ABC (numpy), and where it lies. Never
imported by :mod:`.construction`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np


def barycentric(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> tuple[float, float, float]:
    """The barycentric coordinates of a point p of the plane abc."""
    v0, v1, v2 = b - a, c - a, p - a
    d00, d01, d11 = float(v0 @ v0), float(v0 @ v1), float(v1 @ v1)
    d20, d21 = float(v2 @ v0), float(v2 @ v1)
    den = d00 * d11 - d01 * d01
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    return 1.0 - v - w, v, w


def pierce(
    d: np.ndarray, e: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray
) -> tuple[np.ndarray, float]:
    """Line de ∩ plane abc and its parameter t along d → e (t = 0 at d, 1 at e)."""
    n = np.cross(b - a, c - a)
    t = float((a - d) @ n / ((e - d) @ n))
    return d + t * (e - d), t


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """I = DE ∩ plane ABC; ``t``: its parameter along D → E; ``inside``: whether I lies inside the
    triangle, ``on_segment``: between D and E; the barycentric coordinates of I in ABC."""
    a, b, c, d, e = (np.asarray(values[k], dtype=float) for k in "ABCDE")
    i, t = pierce(d, e, a, b, c)
    bary = barycentric(i, a, b, c)
    return {
        "I": [float(v) for v in i],
        "t": t,
        "inside": bool(min(bary) > 0),
        "on_segment": bool(0 < t < 1),
        "barycentric": list(bary),
    }
