"""The degenerate cases of ``prism-pyramid-intersection``, each a one-line
:class:`~drafting.core.errors.ParamError`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.prism_pyramid.analytic import piercings
from constructions.prism_pyramid.topology import chains
from drafting.core.errors import ParamError

#: the smallest plan angle (degrees) of a triangle, and of an edge with the recall lines
MIN_ANGLE_DEG = 10.0


def _angles(P: list[tuple[float, float]]) -> list[float]:
    out = []
    for i in range(3):
        a, b, c = P[i], P[(i + 1) % 3], P[(i + 2) % 3]
        u, v = (b[0] - a[0], b[1] - a[1]), (c[0] - a[0], c[1] - a[1])
        out.append(math.degrees(math.atan2(abs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1])))
    return out


def validate(values: Mapping[str, Any]) -> None:
    """Two proper triangles, the apex above the ground and below the prism's top, the lateral
    edges off the profile planes (recall lines carry their points), and a penetration line."""
    xy = {k: (float(values[k][0]), float(values[k][1])) for k in "ABCDEF"}
    V = tuple(float(x) for x in values["V"])
    for names in ("ABC", "DEF"):
        if min(_angles([xy[n] for n in names])) < MIN_ANGLE_DEG:
            raise ParamError(
                names[2],
                values[names[2]],
                f"the triangle {names} has an angle under {MIN_ANGLE_DEG:g}° in the plan: give a proper triangle",
            )
    if not V[2] > 0:
        raise ParamError("V", values["V"], "the apex must stand above the ground (Z_V > 0)")
    if not float(values["k"]) > V[2]:
        raise ParamError("k", values["k"], f"the prism must stand taller than the apex (k > Z_V = {V[2]:g})")
    for n in "ABC":
        dx, dy = xy[n][0] - V[0], xy[n][1] - V[1]
        length = math.hypot(dx, dy, V[2])
        if abs(dy) < math.sin(math.radians(MIN_ANGLE_DEG)) * length:
            raise ParamError(
                n,
                values[n],
                f"the edge V{n} runs within {MIN_ANGLE_DEG:g}° of a profile plane: recall lines cannot carry "
                f"its points between the views; move {n} in Y",
            )
    pts = piercings(values)
    if len(pts) < 2:
        raise ParamError(
            "D", values["D"], "the prism and the pyramid do not penetrate: move the prism onto the pyramid"
        )
    try:
        chains(list(pts))
    except ValueError as exc:
        raise ParamError(
            "D", values["D"], f"the solids are not in general position ({exc}): move the prism a little"
        ) from None
