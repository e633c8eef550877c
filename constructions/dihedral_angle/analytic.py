"""The exact solution of ``dihedral-angle`` with numpy vectors: the angle between the faces ABC
and ABD, i.e. between the components of AC and AD perpendicular to the edge AB. Never imported by
the drafting."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The dihedral angle in degrees, in (0°, 180°), and the angle between the faces' normals
    (its supplement). JSON-ready."""
    A, B, C, D = (np.asarray(values[k], dtype=float) for k in "ABCD")
    u = (B - A) / np.linalg.norm(B - A)
    c, d = C - A, D - A
    c, d = c - (c @ u) * u, d - (d @ u) * u
    cos = float(c @ d / (np.linalg.norm(c) * np.linalg.norm(d)))
    angle = float(np.degrees(np.arccos(max(-1.0, min(1.0, cos)))))
    return {
        "angle_deg": angle,
        "normals_angle_deg": 180.0 - angle,
        "C_from_edge": float(np.linalg.norm(c)),
        "D_from_edge": float(np.linalg.norm(d)),
    }
