"""Random well-conditioned given data for ``vanishing-points`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.vanishing_points.validate import angles


def vanishing_points(
    c: float, tilt_deg: float, azimuth_deg: float, swing_deg: float, H: tuple[float, float]
) -> tuple[tuple[float, float], ...]:
    """The vanishing points of a camera of principal distance c, principal point H, tilted
    ``tilt_deg`` from the nadir, with swing ``swing_deg``, of a horizontal direction at
    ``azimuth_deg`` to the principal plane, the horizontal one perpendicular to it and the
    vertical: before the swing the principal line is the y axis, the nadir at (0, −c tan t) and
    the horizon y = c cot t, on which a direction at α to the principal plane vanishes at
    x = (c / sin t) tan α."""
    t, a, k = math.radians(tilt_deg), math.radians(azimuth_deg), math.radians(swing_deg)
    of = c / math.sin(t)
    pts = ((of * math.tan(a), c / math.tan(t)), (-of / math.tan(a), c / math.tan(t)), (0.0, -c * math.tan(t)))
    cos, sin = math.cos(k), math.sin(k)
    return tuple((H[0] + x * cos - y * sin, H[1] + x * sin + y * cos) for x, y in pts)


def sample(rng: random.Random) -> dict[str, Any]:
    """A camera with c 30–70 mm, tilt 35°–65°, walls at 25°–65° to the principal plane, swing
    within ±20°, H within 8 mm of the fiducial centre; its vanishing points rounded to 0.1 mm,
    all within 110 mm of the centre, the drawing (the circle on V1V2 too) on A3 at 1:1, and the triangle's angles ≥ 20°."""
    while True:
        V = vanishing_points(
            rng.uniform(30, 70),
            rng.uniform(35, 65),
            rng.uniform(25, 65),
            rng.uniform(-20, 20),
            (rng.uniform(-8, 8), rng.uniform(-8, 8)),
        )
        pts = [(round(x, 1), round(y, 1)) for x, y in V]
        if max(abs(v) for p in pts for v in p) > 110 or min(angles(pts)) < 20:
            continue
        values = {"V1": pts[0], "V2": pts[1], "V3": pts[2]}
        if _fits(values):
            return values


def _fits(values: dict[str, Any]) -> bool:
    from constructions.vanishing_points import VANISHING_POINTS

    return VANISHING_POINTS.fits(values)
