"""Cross-parameter checks of the developments: each case that cannot be developed as drawn is one
named :class:`ParamError`. Pure Python (no numpy, no analytic module): ``monge solve`` and
``monge build`` call it before anything heavy is imported.

The cut heights here are the textbook's: α ⊥ V, so a point of α at Y has Z = k (Y − M) with
k = Z_V / (Y_V − M); a vertical edge at Y is cut at that height, an edge from a base point at Y
to the apex at the parameter t = k (Y − M) / (H − k (Y_O − Y)) (0 at the base, 1 at the apex).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from drafting.errors import ParamError


def slope(values: Mapping[str, Any]) -> float:
    """k of v_α: Z = k (Y − M)."""
    vy, vz = (float(t) for t in values["V"])
    return vz / (vy - float(values["M"]))


def base_ys(values: Mapping[str, Any], curved: bool) -> list[float]:
    """The Y of the base points to be cut: the n vertices (or parts) from the −Y end of the frontal
    line through O counter-clockwise as seen in the plan; for a curved solid also its two contour
    points, where the section reaches furthest."""
    r, n = float(values["r"]), int(values["n"])
    oy = float(values["O"][1])
    ys = [oy + r * math.cos(math.pi + 2 * math.pi * i / n) for i in range(n)]
    return [*ys, oy - r, oy + r] if curved else ys


def check_plane(values: Mapping[str, Any]) -> None:
    """α by its traces: not the horizontal plane, not a profile plane."""
    vy, vz = values["V"]
    m = values["M"]
    if vz == 0:
        raise ParamError("V", values["V"], "V lies on the ground line (Z = 0): v_α must leave it; give Z ≠ 0")
    if vy == m:
        raise ParamError(
            "V",
            values["V"],
            f"α is a profile plane (v_α ⊥ the ground line at Y = {m:g}): it cuts no edge at a slant; give V a Y other than M",
        )


def validate(values: Mapping[str, Any], solid: str) -> None:
    """The solid stands on H in front of V, and α cuts every edge (generator) between its base and
    its top (apex), so that the part below the cut is one piece with the whole section on it."""
    ox, oy = (float(t) for t in values["O"])
    r, h = float(values["r"]), float(values["H"])
    if not ox > r:
        raise ParamError(
            "O",
            values["O"],
            f"the base must lie in front of the vertical plane: X_O = {ox:g} must exceed r = {r:g}",
        )
    check_plane(values)
    k = slope(values)
    m = float(values["M"])
    apex = solid in ("pyramid", "cone")
    curved = solid in ("cylinder", "cone")
    what = "generator" if curved else "edge"
    for y in base_ys(values, curved):
        if apex:
            den = h - k * (oy - y)
            t = k * (y - m) / den if den > 0 else -1.0
            z = t * h
        else:
            z = k * (y - m)
        if not 0 < z < h:
            raise ParamError(
                "V",
                values["V"],
                f"α cuts the {what} at Y = {y:.4g} at Z = {z:.4g}, not between the base (Z = 0) and "
                f"{'the apex' if apex else 'the top'} (Z = {h:g}): move v_α (M or V) so that it crosses "
                f"every {what} above the base",
            )
