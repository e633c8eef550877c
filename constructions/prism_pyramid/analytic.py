"""The exact penetration line of the prism and the pyramid (plain vector algebra): every edge of
one solid against every face of the other, then the points joined in the order of
:func:`.topology.chains`. Never imported by :mod:`.construction`."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.prism_pyramid.topology import BASE_EDGES, FACES, LATERAL, VERTICALS, WALLS, Key, chains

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


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The points I1, I2 … of the penetration line in its order, each [X, Y, Z]; ``keys``: which
    edge pierces which face at each; ``count``: how many."""
    pts = piercings(values)
    order = [k for chain in chains(list(pts)) for k in chain]
    out: dict[str, Any] = {f"I{i + 1}": list(pts[k]) for i, k in enumerate(order)}
    out["keys"] = ["×".join(k) for k in order]
    out["count"] = len(order)
    return out
