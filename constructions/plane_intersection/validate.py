"""The degenerate cases of ``plane-intersection``, each a one-line :class:`~drafting.core.errors.ParamError`.

Plain arithmetic on the given numbers (no numpy): ``monge params`` and ``monge solve`` stay quick.
:func:`crossings` is shared with :mod:`.analytic`: which edges pierce the other triangle.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.piercing_point.validate import EPS, Vec, check_triangle, cross, dot, norm, sub, vec
from drafting.core.errors import ParamError

#: the edges, in the order they are tried: those of ABC against DEF, then those of DEF against ABC
EDGES = ("AB", "BC", "CA", "DE", "EF", "FD")


def other(edge: str) -> str:
    return "DEF" if edge[0] in "ABC" else "ABC"


def crossings(values: Mapping[str, Any]) -> list[tuple[str, float, tuple[float, float, float]]]:
    """The edges that pierce the other triangle inside it, in the order of :data:`EDGES`: each
    with its parameter t along the edge (0 < t < 1) and the barycentric coordinates of the point
    in the other triangle (all > 0)."""
    out = []
    for edge in EDGES:
        p, q = vec(values[edge[0]]), vec(values[edge[1]])
        a, b, c = (vec(values[k]) for k in other(edge))
        n = cross(sub(b, a), sub(c, a))
        den = dot(sub(q, p), n)
        if abs(den) <= EPS * norm(n) * norm(sub(q, p)):
            continue
        t = dot(sub(a, p), n) / den
        if not 0.0 < t < 1.0:
            continue
        x: Vec = (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2]))
        nn = dot(n, n)
        bary = (
            dot(cross(sub(b, x), sub(c, x)), n) / nn,
            dot(cross(sub(c, x), sub(a, x)), n) / nn,
            dot(cross(sub(a, x), sub(b, x)), n) / nn,
        )
        if min(bary) > 0.0:
            out.append((edge, t, bary))
    return out


def validate(values: Mapping[str, Any]) -> None:
    """Two triangles whose planes meet, no edge a profile line, and crossing each other: exactly
    two edges pierce the other triangle (the ends M and N of the common segment)."""
    n1 = check_triangle(values, "ABC")
    n2 = check_triangle(values, "DEF")
    if norm(cross(n1, n2)) <= EPS * norm(n1) * norm(n2):
        raise ParamError(
            "F", values["F"], "the planes ABC and DEF are parallel: they have no common line; move F"
        )
    for edge in EDGES:
        p, q = vec(values[edge[0]]), vec(values[edge[1]])
        size = max(1.0, *(abs(x) for x in (*p, *q)))
        dX, dY, dZ = (abs(c) for c in sub(q, p))
        if dY <= EPS * size and dX > EPS * size and dZ > EPS * size:
            raise ParamError(
                edge[1],
                values[edge[1]],
                f"edge {edge} is a profile line (Y_{edge[0]} = Y_{edge[1]}): recall lines cannot carry "
                f"its points between the views; move {edge[1]} in Y",
            )
    found = crossings(values)
    if len(found) != 2:
        names = ", ".join(e for e, _, _ in found) or "none"
        raise ParamError(
            "F",
            values["F"],
            f"the triangles ABC and DEF do not cross each other: {len(found)} edges pierce the other "
            f"triangle ({names}), the ends of a common segment need 2; move a vertex",
        )
