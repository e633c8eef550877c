"""The exact principal point, principal distance, tilt and swing from three vanishing points
(plain vector algebra). Never imported by :mod:`.construction`.

For vanishing points V₁, V₂, V₃ of three mutually perpendicular directions, the rays OV₁, OV₂,
OV₃ from the centre of projection O are mutually perpendicular; O's foot H on the image plane
is therefore the orthocentre of V₁V₂V₃, and (Vᵢ − H)·(Vⱼ − H) = −c² for i ≠ j. With V₃ the
vertical's vanishing point (the nadir), the tilt t (the camera axis from the vertical) has
tan t = |HV₃| / c; the horizon is the line V₁V₂. The swing κ is the angle, counter-clockwise in
the image, from the image's −y direction to the ray H→V₃ (κ = 0: the nadir straight below H, as
in a positive held upright).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

Vec2 = tuple[float, float]


def orthocentre(a: Vec2, b: Vec2, c: Vec2) -> Vec2:
    """The orthocentre of the triangle abc: (h − c)·(b − a) = 0 and (h − a)·(c − b) = 0."""
    u = (b[0] - a[0], b[1] - a[1])
    v = (c[0] - b[0], c[1] - b[1])
    r1 = c[0] * u[0] + c[1] * u[1]
    r2 = a[0] * v[0] + a[1] * v[1]
    det = u[0] * v[1] - u[1] * v[0]
    return ((r1 * v[1] - r2 * u[1]) / det, (u[0] * r2 - v[0] * r1) / det)


def camera(V1: Vec2, V2: Vec2, V3: Vec2) -> dict[str, float]:
    """H, c, tilt and swing (degrees) from the three vanishing points."""
    hx, hy = orthocentre(V1, V2, V3)
    c2 = -((V1[0] - hx) * (V2[0] - hx) + (V1[1] - hy) * (V2[1] - hy))
    c = math.sqrt(c2)
    vx, vy = V3[0] - hx, V3[1] - hy
    return {
        "c": c,
        "H.x": hx,
        "H.y": hy,
        "tilt_deg": math.degrees(math.atan2(math.hypot(vx, vy), c)),
        "swing_deg": math.degrees(math.atan2(vx, -vy)),
    }


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """See the module docstring; also the horizon V₁V₂'s distance from H (``horizon``) and that
    of the nadir (``nadir``), c·cot t and c·tan t."""
    V1, V2, V3 = (tuple(float(x) for x in values[k]) for k in ("V1", "V2", "V3"))
    out: dict[str, Any] = camera(V1, V2, V3)  # type: ignore[arg-type]
    hx, hy = out["H.x"], out["H.y"]
    ux, uy = V2[0] - V1[0], V2[1] - V1[1]
    out["horizon"] = abs(ux * (hy - V1[1]) - uy * (hx - V1[0])) / math.hypot(ux, uy)
    out["nadir"] = math.hypot(V3[0] - hx, V3[1] - hy)
    return out
