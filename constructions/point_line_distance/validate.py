"""Cross-parameter checks of ``point-line-distance``: a proper line, P off it, and a line whose
perpendicular plane the construction by a horizontal and a frontal can draw. Pure Python."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.core import vec3 as v
from drafting.core.errors import ParamError
from drafting.dg.views import GLANCING

#: relative tolerance below which a configuration counts as degenerate
EPS = 1e-9


def validate(values: Mapping[str, Any]) -> None:
    """A ≠ B, AB neither vertical, nor perpendicular to V, nor a profile line; P not on AB."""
    A, B, P = values["A"], values["B"], values["P"]
    u = v.sub(B, A)
    size = max(v.norm(u), v.norm(v.sub(P, A)), 1.0)
    if v.norm(u) <= EPS * size:
        raise ParamError("B", B, "coincides with A: two distinct points are needed for the line AB; move B")
    X, Y, Z = u
    if math.hypot(X, Y) <= EPS * size:
        raise ParamError(
            "B",
            B,
            "AB is vertical: the plane through P perpendicular to it is horizontal and has no "
            "horizontal of its own to draw; the distance is read directly in the plan; tilt AB",
        )
    if math.hypot(Y, Z) <= EPS * size:
        raise ParamError(
            "B",
            B,
            "AB is perpendicular to the vertical plane: the plane through P perpendicular to it is "
            "frontal and has no frontal of its own; the distance is read in the elevation; turn AB",
        )
    if abs(Y) / math.hypot(X, Y) < GLANCING and abs(Y) / math.hypot(Y, Z) < GLANCING:
        raise ParamError(
            "B",
            B,
            "AB is (nearly) a profile line (Y_A = Y_B): both its projections run along the recall "
            "lines, so no projecting plane through it can be recalled; turn AB about a vertical",
        )
    if v.norm(v.cross(v.sub(P, A), v.unit(u))) <= EPS * size:
        raise ParamError("P", P, "lies on the line AB: its distance is 0; move P off the line")
