"""The exact solution of ``skew-lines`` with numpy vectors: the common perpendicular MN of the
lines AB and CD (M on AB, N on CD) and its length. Never imported by the drafting."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """M = A + s u, N = C + t w with MN ⊥ u and MN ⊥ w (the 2 × 2 normal equations). JSON-ready."""
    A, B, C, D = (np.asarray(values[k], dtype=float) for k in "ABCD")
    u, w = B - A, D - C
    r = A - C
    a, b, c = float(u @ u), float(u @ w), float(w @ w)
    d_, e = float(u @ r), float(w @ r)
    det = a * c - b * b
    s = (b * e - c * d_) / det
    t = (a * e - b * d_) / det
    M, N = A + s * u, C + t * w
    n = np.cross(u, w)
    return {
        "distance": float(np.linalg.norm(N - M)),
        "M": [float(x) for x in M],
        "N": [float(x) for x in N],
        "s": s,  #: M = A + s (B − A)
        "t": t,  #: N = C + t (D − C)
        "angle_deg": float(np.degrees(np.arcsin(min(1.0, np.linalg.norm(n) / np.sqrt(a * c))))),
    }
