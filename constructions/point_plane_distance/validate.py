"""Cross-parameter checks of ``point-plane-distance``: a proper plane, P off it, and a plane the
construction by a horizontal and a frontal can handle. Pure Python (no analytic module)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core import vec3 as v
from drafting.core.errors import ParamError
from drafting.dg.views import GLANCING

#: relative tolerance below which a configuration counts as degenerate
EPS = 1e-9


def plane_normal(A: Any, B: Any, C: Any, key: str = "C") -> tuple[float, float, float]:
    """The unit normal of the plane ABC; a :class:`ParamError` if A, B, C are (nearly) collinear."""
    n = v.cross(v.sub(B, A), v.sub(C, A))
    size = max(v.norm(v.sub(B, A)), v.norm(v.sub(C, A)), v.norm(v.sub(C, B)))
    if size == 0 or v.norm(n) <= EPS * size * size:
        raise ParamError(key, C, "A, B and C lie on one line: they give no plane; move C off the line AB")
    return v.unit(n)


def check_plane(n: tuple[float, float, float], key: str, value: Any) -> None:
    """Planes the horizontal-and-frontal construction cannot draw: a horizontal or frontal plane
    (no horizontal or no frontal of its own) and a profile plane (perpendicular to the ground line)."""
    names = {
        0: "frontal (X_A = X_B = X_C): it has no frontal of its own",
        2: "horizontal (Z_A = Z_B = Z_C): it has no horizontal of its own",
        1: "a profile plane (perpendicular to the ground line): "
        "its horizontals and frontals are profile lines",
    }
    for axis, what in names.items():
        if abs(n[axis]) >= 1 - EPS:
            raise ParamError(key, value, f"the plane ABC is {what}; give a plane in general position")


def check_perpendicular(n: tuple[float, float, float], key: str, value: Any) -> None:
    """The perpendicular's projections must not both run along the recall lines: a plane parallel
    to the ground line has profile lines as its perpendiculars, which no projecting plane through
    them can pierce in the two views (:data:`drafting.dg.views.GLANCING`)."""
    in_plan = abs(n[1]) / math.hypot(n[0], n[1])
    in_elev = abs(n[1]) / math.hypot(n[1], n[2])
    if in_plan < GLANCING and in_elev < GLANCING:
        raise ParamError(
            key,
            value,
            "the plane ABC is (nearly) parallel to the ground line: its perpendiculars are profile lines, "
            "whose piercing point the plan and elevation cannot find; turn the plane about a vertical",
        )


def validate(values: Mapping[str, Any]) -> None:
    """A, B, C span a plane in general position, and P is not on it."""
    A, B, C, P = (values[k] for k in "ABCP")
    n = plane_normal(A, B, C)
    check_plane(n, "C", C)
    check_perpendicular(n, "C", C)
    dist = v.dot(v.sub(P, A), n)
    size = max(v.norm(v.sub(B, A)), v.norm(v.sub(C, A)), v.norm(v.sub(P, A)))
    if abs(dist) <= EPS * size:
        raise ParamError(
            "P",
            P,
            "lies in the plane ABC: its distance is 0 and the perpendicular has no foot "
            "apart from P; move P off the plane",
        )
