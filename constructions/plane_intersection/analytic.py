"""The exact common segment MN of two crossing triangles (numpy). Never imported by
:mod:`.construction`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from constructions.plane_intersection.validate import crossings


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """M and N: where the two edges that pierce the other triangle do so (in the order AB, BC,
    CA, DE, EF, FD), the names of those edges, the unit direction of the planes' common line and
    the length of MN."""
    found = crossings(values)
    pts = []
    for edge, t, _ in found[:2]:
        p, q = (np.asarray(values[k], dtype=float) for k in edge)
        pts.append(p + t * (q - p))
    a, b, c, d, e, f = (np.asarray(values[k], dtype=float) for k in "ABCDEF")
    u = np.cross(np.cross(b - a, c - a), np.cross(e - d, f - d))
    u = u / np.linalg.norm(u)
    M, N = pts
    return {
        "M": [float(v) for v in M],
        "N": [float(v) for v in N],
        "edges": [edge for edge, _, _ in found[:2]],
        "direction": [float(v) for v in u],
        "length": float(np.linalg.norm(N - M)),
    }
