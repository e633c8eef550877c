"""Cross-parameter checks of ``sphere-section``: the sphere in the first dihedral, the plane
drawable by its traces (shared with ``cone-section``), and the plane cutting the sphere — each
failure one named :class:`ParamError`. Pure Python, no analytic module."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.cone_section.validate import check_plane, plane_normal, plane_points
from drafting.core import vec3 as v3
from drafting.core.errors import ParamError

#: relative tolerance of the tangency decision, as the drawing's
TANGENT_TOL = 1e-9


def centre_offset(values: Mapping[str, Any]) -> float:
    """The signed distance of the centre O from α."""
    M = plane_points(values)[0]
    return v3.dot(plane_normal(values), v3.sub(tuple(float(t) for t in values["O"]), M))


def validate(values: Mapping[str, Any]) -> None:
    """The sphere lies in front of V and above H; α cuts it in a circle."""
    O = values["O"]
    R = values["R"]
    if not O[0] > R:
        raise ParamError(
            "O",
            O,
            f"the sphere must lie in front of the vertical plane: X_O = {O[0]:g} must exceed R = {R:g}",
        )
    if not O[2] > R:
        raise ParamError(
            "O", O, f"the sphere must lie above the horizontal plane: Z_O = {O[2]:g} must exceed R = {R:g}"
        )
    check_plane(values)
    dist = abs(centre_offset(values))
    if abs(dist - R) <= TANGENT_TOL * R:
        raise ParamError(
            "V",
            values["V"],
            f"α touches the sphere (its distance from O is R = {R:g}): the section is a point; move a trace",
        )
    if dist > R:
        raise ParamError(
            "V",
            values["V"],
            f"α misses the sphere: its distance from O is {dist:.4g} > R = {R:g}; move the traces closer to O",
        )
