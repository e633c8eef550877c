"""Cross-parameter checks of ``dihedral-angle``: a proper edge AB, two proper faces ABC and ABD,
not in one plane. Pure Python (no analytic module)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core import vec3 as v
from drafting.core.errors import ParamError

#: relative tolerance below which a configuration counts as degenerate
EPS = 1e-9


def validate(values: Mapping[str, Any]) -> None:
    """A ≠ B; C and D off the line AB; D off the plane ABC."""
    A, B, C, D = (values[k] for k in "ABCD")
    u = v.sub(B, A)
    size = max(v.norm(u), v.norm(v.sub(C, A)), v.norm(v.sub(D, A)), 1.0)
    if v.norm(u) <= EPS * size:
        raise ParamError("B", B, "coincides with A: the common edge AB needs two distinct points; move B")
    e = v.unit(u)
    for key, P, face in (("C", C, "ABC"), ("D", D, "ABD")):
        if v.norm(v.cross(v.sub(P, A), e)) <= EPS * size:
            raise ParamError(
                key, P, f"lies on the edge AB: the face {face} is no triangle; move {key} off the line AB"
            )
    n = v.unit(v.cross(u, v.sub(C, A)))
    if abs(v.dot(v.sub(D, A), n)) <= EPS * size:
        raise ParamError(
            "D",
            D,
            "lies in the plane ABC: the two faces are coplanar (an angle of 0° or 180°); "
            "move D off the plane ABC",
        )
