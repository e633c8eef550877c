"""Cross-parameter checks of ``skew-lines``: two proper lines that are skew (neither parallel nor
intersecting). Pure Python."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core import vec3 as v
from drafting.core.errors import ParamError

#: relative tolerance below which a configuration counts as degenerate
EPS = 1e-9


def validate(values: Mapping[str, Any]) -> None:
    """A ≠ B, C ≠ D, and AB and CD skew."""
    A, B, C, D = (values[k] for k in "ABCD")
    u, w = v.sub(B, A), v.sub(D, C)
    size = max(v.norm(u), v.norm(w), v.norm(v.sub(C, A)), 1.0)
    if v.norm(u) <= EPS * size:
        raise ParamError("B", B, "coincides with A: two distinct points are needed for the line AB; move B")
    if v.norm(w) <= EPS * size:
        raise ParamError("D", D, "coincides with C: two distinct points are needed for the line CD; move D")
    n = v.cross(u, w)
    if v.norm(n) <= EPS * v.norm(u) * v.norm(w):
        raise ParamError(
            "D",
            D,
            "AB and CD are parallel: all their common perpendiculars have one length, "
            "the distance of a point from a line; turn CD",
        )
    dist = abs(v.dot(v.sub(C, A), v.unit(n)))
    if dist <= EPS * size:
        raise ParamError(
            "D",
            D,
            "AB and CD intersect: their shortest distance is 0 and they have no common "
            "perpendicular segment; move CD off AB",
        )
