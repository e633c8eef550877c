"""The house's corners from its given data (plain arithmetic, no numpy): shared by the analytic
solution, the validation and the sampler. Never imported by :mod:`.construction`, which lays
the corners off with the set square and the scale.

The house is a box ABCD·A₁B₁C₁D₁ on the ground with a gable roof: its ridge EF parallel to AB at
the height ``h + roof``, over the middle of the width (E over the midpoint of AD, F over that of
BC); the gables stand over AD and BC, the two roof faces slope from the eaves A₁B₁ and D₁C₁ up
to the ridge.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.perspective.topology import EDGES, FACES, NAMES

__all__ = ["EDGES", "FACES", "NAMES", "corners"]

Vec3 = tuple[float, float, float]


def corners(values: Mapping[str, Any]) -> dict[str, Vec3]:
    """The ten corners: D = A + w·n, C = B + w·n with n the horizontal unit normal of AB on the
    side away from the station point; the eaves h above the base; E, F the ridge's ends, roof
    above the midpoints of A₁D₁ and B₁C₁."""
    (xa, ya), (xb, yb) = (float(v) for v in values["A"]), (float(v) for v in values["B"])
    w, h, roof = float(values["w"]), float(values["h"]), float(values["roof"])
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
    ridge = {
        "E": (xa + 0.5 * w * nx, ya + 0.5 * w * ny, h + roof),
        "F": (xb + 0.5 * w * nx, yb + 0.5 * w * ny, h + roof),
    }
    return {**base, **top, **ridge}
