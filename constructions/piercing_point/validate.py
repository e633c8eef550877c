"""The degenerate cases of ``piercing-point``, each a one-line :class:`~drafting.core.errors.ParamError`.

Plain arithmetic on the given numbers (no numpy): ``monge params`` and ``monge solve`` stay quick,
and :mod:`.analytic` reuses :func:`triangle_normal`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from drafting.core.errors import ParamError

#: relative size under which a length or an angle's sine counts as zero
EPS = 1e-9

Vec = tuple[float, float, float]


def vec(v: Sequence[Any]) -> Vec:
    return (float(v[0]), float(v[1]), float(v[2]))


def sub(a: Vec, b: Vec) -> Vec:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a: Vec, b: Vec) -> Vec:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a: Vec, b: Vec) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a: Vec) -> float:
    return math.sqrt(dot(a, a))


def triangle_normal(A: Vec, B: Vec, C: Vec) -> Vec:
    return cross(sub(B, A), sub(C, A))


def check_triangle(values: Mapping[str, Any], names: str = "ABC") -> Vec:
    """The triangle spans a plane that recall lines can carry (not a profile plane); returns its
    normal (AB × AC)."""
    A, B, C = (vec(values[k]) for k in names)
    size = max(1.0, *(abs(x) for p in (A, B, C) for x in p))
    n = triangle_normal(A, B, C)
    if norm(n) <= EPS * size * size:
        raise ParamError(
            names[2], values[names[2]], f"{names} are collinear: they span no plane; move {names[2]}"
        )
    if math.hypot(n[0], n[2]) <= EPS * norm(n):
        raise ParamError(
            names[2],
            values[names[2]],
            f"the plane {names} is a profile plane (perpendicular to the ground line): recall lines "
            f"cannot carry its points between the views; move {names[2]} in Y",
        )
    return n


def check_line(values: Mapping[str, Any], n: Vec, line: str = "DE", plane: str = "ABC") -> None:
    """The line is a line, not a profile line (its piercing point is carried by a recall line),
    and not parallel to the plane of normal ``n``."""
    D, E = vec(values[line[0]]), vec(values[line[1]])
    size = max(1.0, *(abs(x) for p in (D, E) for x in p))
    de = sub(E, D)
    key, value = line[1], values[line[1]]
    if norm(de) <= EPS * size:
        raise ParamError(
            key, value, f"coincides with {line[0]}: two distinct points are needed for a line; move {key}"
        )
    dX, dY, dZ = (abs(c) for c in de)
    if dY <= EPS * size and dX > EPS * size and dZ > EPS * size:
        raise ParamError(
            key,
            value,
            f"{line} is a profile line (Y_{line[0]} = Y_{line[1]}): recall lines cannot carry its points "
            f"between the views; move {key} in Y",
        )
    if abs(dot(n, de)) <= EPS * norm(n) * norm(de):
        raise ParamError(
            key,
            value,
            f"line {line} is parallel to the plane {plane}: they have no common point; move {line[0]} or {key}",
        )


def validate(values: Mapping[str, Any]) -> None:
    """See the module docstring: the triangle, then the line against its plane."""
    check_line(values, check_triangle(values))
