"""The exact solution of ``point-plane-distance`` with numpy vectors: the foot F of the
perpendicular from P to the plane ABC and the distance |PF|. Never imported by the drafting."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """F = P − ((P − A)·n) n with n the unit normal of ABC; |PF| = |(P − A)·n|. JSON-ready."""
    A, B, C, P = (np.asarray(values[k], dtype=float) for k in "ABCP")
    n = np.cross(B - A, C - A)
    n = n / np.linalg.norm(n)
    signed = float(np.dot(P - A, n))
    F = P - signed * n
    return {
        "distance": abs(signed),
        "F": [float(x) for x in F],
        "normal": [float(x) for x in n],
        "P_above_plane": bool(signed * n[2] > 0),
        "P_in_front_of_plane": bool(signed * n[0] > 0),
    }
