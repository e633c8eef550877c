"""The degenerate cases of ``vanishing-points``, each a one-line :class:`~drafting.core.errors.ParamError`.

Three vanishing points of mutually perpendicular directions make an acute triangle (its
orthocentre, the principal point, lies inside it, and c² = −(V₁ − H)·(V₂ − H) > 0); a right or
obtuse angle, collinear or coincident points belong to no camera.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core.errors import ParamError

#: the smallest angle (degrees) of the triangle that can be drawn and read
MIN_ANGLE_DEG = 5.0


def angles(V: list[tuple[float, float]]) -> list[float]:
    """The triangle's angles at V1, V2, V3 (degrees)."""
    out = []
    for i in range(3):
        a, b, c = V[i], V[(i + 1) % 3], V[(i + 2) % 3]
        u, v = (b[0] - a[0], b[1] - a[1]), (c[0] - a[0], c[1] - a[1])
        out.append(math.degrees(math.atan2(abs(u[0] * v[1] - u[1] * v[0]), u[0] * v[0] + u[1] * v[1])))
    return out


def validate(values: Mapping[str, Any]) -> None:
    """See the module docstring."""
    keys = ("V1", "V2", "V3")
    V = [(float(values[k][0]), float(values[k][1])) for k in keys]
    for i in range(3):
        for j in range(i + 1, 3):
            if math.dist(V[i], V[j]) < 1.0:
                raise ParamError(
                    keys[j],
                    values[keys[j]],
                    f"lies within 1 mm of {keys[i]}: three distinct vanishing points are needed; move {keys[j]}",
                )
    A = angles(V)
    for k, a in enumerate(A):
        if a >= 90.0:
            raise ParamError(
                keys[k],
                values[keys[k]],
                f"the triangle V1V2V3 has an angle of {a:.1f}° ≥ 90° at {keys[k]}: the vanishing points "
                "of three perpendicular directions make an acute triangle (no real principal distance); "
                f"move {keys[k]} or check the directions",
            )
    for k, a in enumerate(A):
        if a < MIN_ANGLE_DEG:
            raise ParamError(
                keys[k],
                values[keys[k]],
                f"the triangle V1V2V3 has an angle of only {a:.2f}° at {keys[k]} (< {MIN_ANGLE_DEG:g}°): "
                "its altitudes cross too obliquely to be drawn; move the vanishing points apart",
            )
