"""The exact points of the curve of intersection of the cone and the cylinder, plane by plane
(plain vector algebra). Never imported by :mod:`.construction`.

The plain vector algebra (the trace T of the line l through the apex, the division points Kₖ, the
roots Aₖ, Bₖ on the cone's base and the points Pₖa, Pₖb, with its conventions) is in
:mod:`.validate`, which checks the degenerate cases with it before drawing and so has to live
apart from this module.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.cone_cylinder.validate import cone_roots, division, meet, points, trace_T

__all__ = ["cone_roots", "division", "meet", "points", "solve", "trace_T"]


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The listed division points' curve points ``P{k}a``, ``P{k}b`` (each [X, Y, Z]), the trace
    T of the line l, and the number of points of the whole curve."""
    pts = points(values)
    out: dict[str, Any] = {}
    for k in sorted({int(x) for x in values["read"]}):
        for tag in "ab":
            if f"{k}{tag}" in pts:
                out[f"P{k}{tag}"] = list(pts[f"{k}{tag}"])
    out["T"] = list(trace_T(values))
    out["count"] = len(pts)
    return out
