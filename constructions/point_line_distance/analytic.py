"""The exact solution of ``point-line-distance`` with numpy vectors: the foot F of the
perpendicular from P to the line AB and the distance |PF|. Never imported by the drafting."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """F = A + ((P − A)·u) u with u the unit direction of AB; |PF|. JSON-ready."""
    A, B, P = (np.asarray(values[k], dtype=float) for k in "ABP")
    u = (B - A) / np.linalg.norm(B - A)
    t = float(np.dot(P - A, u))
    F = A + t * u
    return {
        "distance": float(np.linalg.norm(P - F)),
        "F": [float(x) for x in F],
        "t": t / float(np.linalg.norm(B - A)),  #: F = A + t (B − A)
    }
