"""The box's corners from its given data (plain arithmetic, no numpy): shared by the analytic
solution, the validation and the sampler. Never imported by :mod:`.construction`, which lays
the corners off with the set square and the scale."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

Vec3 = tuple[float, float, float]

#: the corners in drawing order: the base ABCD, then the top A₁B₁C₁D₁ above them
NAMES = ("A", "B", "C", "D", "A1", "B1", "C1", "D1")


def corners(values: Mapping[str, Any]) -> dict[str, Vec3]:
    """The eight corners: D = A + w·n, C = B + w·n with n the horizontal unit normal of AB on
    the side away from the station point; the top h above the base."""
    (xa, ya), (xb, yb) = (float(v) for v in values["A"]), (float(v) for v in values["B"])
    w, h = float(values["w"]), float(values["h"])
    xs, ys = float(values["S"][0]), float(values["S"][1])
    ux, uy = xb - xa, yb - ya
    n = math.hypot(ux, uy)
    nx, ny = -uy / n, ux / n
    if (xs - xa) * nx + (ys - ya) * ny > 0:
        nx, ny = -nx, -ny
    base = {
        "A": (xa, ya, 0.0),
        "B": (xb, yb, 0.0),
        "C": (xb + w * nx, yb + w * ny, 0.0),
        "D": (xa + w * nx, ya + w * ny, 0.0),
    }
    top = {f"{k}1": (x, y, h) for k, (x, y, _) in base.items()}
    return {**base, **top}
