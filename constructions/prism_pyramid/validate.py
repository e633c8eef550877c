"""The degenerate cases of ``prism-pyramid-intersection``, each a one-line
:class:`~drafting.core.errors.ParamError`, and the plain vector algebra they need: where an edge
of one solid pierces a face of the other (:func:`piercings`, which :mod:`.analytic` shares).
``validate`` runs before drawing and under the guard, so it lives apart from the analytic
module (:mod:`constructions.guard`). Never imported by :mod:`.construction`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.prism_pyramid.topology import BASE_EDGES, FACES, LATERAL, VERTICALS, WALLS, Key, chains
from drafting.core.errors import ParamError

Vec3 = tuple[float, float, float]


def points3(values: Mapping[str, Any]) -> dict[str, Vec3]:
    """The solids' vertices in space."""
    P: dict[str, Vec3] = {"V": tuple(float(x) for x in values["V"])}  # type: ignore[dict-item]
    for k in ("A", "B", "C", "D", "E", "F"):
        P[k] = (float(values[k][0]), float(values[k][1]), 0.0)
    return P


def _side(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])


def crossing(
    p: tuple[float, float], q: tuple[float, float], a: tuple[float, float], b: tuple[float, float]
) -> tuple[float, float] | None:
    """The parameters (t along pq, u along ab) where the lines pq and ab cross (None: parallel)."""
    r = (q[0] - p[0], q[1] - p[1])
    s = (b[0] - a[0], b[1] - a[1])
    den = r[0] * s[1] - r[1] * s[0]
    if den == 0:
        return None
    w = (a[0] - p[0], a[1] - p[1])
    return (w[0] * s[1] - w[1] * s[0]) / den, (w[0] * r[1] - w[1] * r[0]) / den


def piercings(values: Mapping[str, Any]) -> dict[Key, Vec3]:
    """Every point where an edge of one solid pierces a face of the other."""
    P = points3(values)
    xy = {k: (v[0], v[1]) for k, v in P.items()}
    out: dict[Key, Vec3] = {}
    for edge in (*LATERAL, *BASE_EDGES):
        a, b = edge[0], edge[1]
        for wall in WALLS:
            c = crossing(xy[a], xy[b], xy[wall[0]], xy[wall[1]])
            if c is None or not (0 < c[0] < 1 and 0 < c[1] < 1):
                continue
            t = c[0]
            out[(edge, wall)] = tuple(P[a][i] + t * (P[b][i] - P[a][i]) for i in range(3))  # type: ignore[assignment]
    V = P["V"]
    for vert in VERTICALS:
        for face in FACES:
            x, y = face[1], face[2]
            s = [_side(xy[vert], xy[u], xy[w]) for u, w in (("V", x), (x, y), (y, "V"))]
            if not (all(v > 0 for v in s) or all(v < 0 for v in s)):
                continue
            # the height of the face's plane over D: barycentric coordinates in the plan
            total = _side(xy["V"], xy[x], xy[y])
            lv = _side(xy[vert], xy[x], xy[y]) / total
            out[(vert, face)] = (P[vert][0], P[vert][1], lv * V[2])
    return out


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
