"""Random well-conditioned ``cone-section`` data: ellipses, parabolas and hyperbolas, cut by
frontal-projecting and by general planes, that fit an A3 sheet at 1:1 (worksheets, property tests).

The plane is drawn through a point of the cone's axis with a chosen strike (the direction of
h_α) and inclination α: clearly below the generators' φ (ellipse), exactly φ (parabola), or
clearly above (hyperbola); its traces' points M, H, V follow. Values that fail validation, put a
vertex near the base or the apex, or do not fit the sheet at 1:1 are drawn again.
"""

from __future__ import annotations

import math
import random
from typing import Any

from drafting.core.errors import GeometryError, UserError

KINDS = ("ellipse", "parabola", "hyperbola")


def plane_through(
    point: tuple[float, float, float], strike_deg: float, alpha_deg: float, rises: float, z_v: float
) -> dict[str, Any]:
    """M, H, V of the plane through ``point`` whose horizontal trace makes ``strike_deg`` with the
    X axis (0: frontal-projecting), inclined ``alpha_deg``, rising on the side ``rises`` (±1) of
    h_α; V is taken at the height ``z_v``."""
    x0, y0, z0 = point
    th = math.radians(strike_deg)
    ux, uy = -rises * math.sin(th), rises * math.cos(th)  # the horizontal direction of steepest rise
    k = math.tan(math.radians(alpha_deg))
    m = y0 + (-z0 / k + x0 * ux) / uy
    x_h = x0 + 10.0
    y_h = m if strike_deg == 0 else y0 + (-z0 / k - (x_h - x0) * ux) / uy
    y_v = y0 + ((z_v - z0) / k + x0 * ux) / uy
    return {"M": m, "H": (x_h, y_h), "V": (y_v, z_v)}


def _draw(rng: random.Random) -> dict[str, Any]:
    frontal = rng.random() < 0.5
    size = 1.0 if frontal else 0.7  # an auxiliary view needs room: a smaller cone
    r = size * rng.uniform(18.0, 32.0)
    zs = size * rng.uniform(55.0, 80.0)
    xs = rng.uniform(r + 6.0, r + 20.0)
    ys = rng.uniform(0.0, 40.0)
    kind = rng.choice(KINDS)
    phi = math.degrees(math.atan2(zs, r))
    if kind == "ellipse":
        alpha = rng.uniform(0.3, 0.75) * phi
    elif kind == "parabola":
        alpha = phi
    else:
        alpha = phi + rng.uniform(0.2, 0.55) * (90.0 - phi)
    strike = 0.0 if frontal else rng.choice((-1, 1)) * rng.uniform(20.0, 55.0)
    z0 = rng.uniform(0.3, 0.6) * zs
    plane = plane_through((xs, ys, z0), strike, alpha, rng.choice((-1.0, 1.0)), rng.uniform(0.4, 0.9) * zs)
    return {"S": (xs, ys, zs), "r": r, **plane, "levels": rng.randint(3, 8)}


def conditioned(values: dict[str, Any]) -> bool:
    """The vertices clear of the base and the apex, the hyperbola's far vertex not too far."""
    from constructions.cone_section.validate import kind_of, vertex_heights

    zs = values["S"][2]
    heights = vertex_heights(values)
    kind = kind_of(values)
    if kind == "ellipse":
        return 0.08 * zs < heights[0] and heights[1] < 0.92 * zs
    if kind == "parabola":
        return 0.15 * zs < heights[0] < 0.85 * zs
    return 0.15 * zs < heights[0] < 0.85 * zs and heights[1] < 1.7 * zs


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid, well-conditioned values that fit A3 at 1:1; see the module docstring."""
    from constructions.cone_section import CONE_SECTION
    from constructions.cone_section.validate import validate
    from drafting.sheet import Scale

    for _ in range(500):
        values = _draw(rng)
        try:
            validate(values)
        except UserError:
            continue
        if not conditioned(values):
            continue
        try:
            CONE_SECTION.place(values, scale=Scale(1.0, "1:1"))
        except (UserError, GeometryError):
            continue
        return values
    raise RuntimeError("no well-conditioned cone-section values in 500 draws")
