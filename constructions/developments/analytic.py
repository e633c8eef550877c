"""The exact developments, with 3D vectors: the cut points of the edges (generators) by the plane
α, their true lengths below the cut, and the development's measures.

A base point P_i (i = 0 … n − 1) is O + r (−cos 2πi/n, … ) in the plan's turning sense: Y = Y_O +
r cos(π + 2πi/n), X = X_O − r sin(π + 2πi/n) (counter-clockwise as seen in the plan, whose X
runs down the sheet). α is the plane of M, P, V. Results, as the plate reads them:

- ``l1`` … ``ln``: the true length of edge (generator) i below the cut: the height of the cut
  point (prism, cylinder), or its distance from P_i along P_iS (pyramid, cone);
- prism ``perimeter`` = n · 2 r sin(π/n) (the base's sides laid off in a row); cylinder
  ``width`` = 2πr (the base circle rectified);
- pyramid ``edge`` = √(r² + H²), the lateral edges' true length; cone ``slant`` = √(r² + H²)
  and ``sector_deg`` = 360 r / √(r² + H²), the developed sector's angle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.developments.validate import base_points as base_points_of
from constructions.developments.validate import plane, validate
from drafting.core import vec3 as v3


def base_points(values: Mapping[str, Any]) -> list[tuple[float, float, float]]:
    """The base points P_i as 3D points."""
    n = int(values["n"])
    return base_points_of(values, False)[:n]


def cut_points(values: Mapping[str, Any], apex: bool) -> list[tuple[float, float, float]]:
    """Where α cuts the vertical edge over P_i, or the edge P_iS, as 3D points (line ∩ plane)."""
    ox, oy = (float(t) for t in values["O"])
    h = float(values["H"])
    M, n_vec = plane(values)
    out = []
    for p in base_points(values):
        top = (ox, oy, h) if apex else (p[0], p[1], h)
        d = v3.sub(top, p)
        t = v3.dot(n_vec, v3.sub(M, p)) / v3.dot(n_vec, d)
        out.append(v3.add(p, v3.mul(t, d)))
    return out


def _lengths(values: Mapping[str, Any], apex: bool) -> dict[str, float]:
    cuts = cut_points(values, apex)
    return {
        f"l{i + 1}": v3.norm(v3.sub(k, p))
        for i, (p, k) in enumerate(zip(base_points(values), cuts, strict=True))
    }


def solve_prism(values: Mapping[str, Any]) -> dict[str, Any]:
    validate(values, "prism")
    r, n = float(values["r"]), int(values["n"])
    return {**_lengths(values, False), "perimeter": n * 2 * r * math.sin(math.pi / n)}


def solve_cylinder(values: Mapping[str, Any]) -> dict[str, Any]:
    validate(values, "cylinder")
    return {**_lengths(values, False), "width": 2 * math.pi * float(values["r"])}


def solve_pyramid(values: Mapping[str, Any]) -> dict[str, Any]:
    validate(values, "pyramid")
    r, h = float(values["r"]), float(values["H"])
    return {**_lengths(values, True), "edge": math.hypot(r, h)}


def solve_cone(values: Mapping[str, Any]) -> dict[str, Any]:
    validate(values, "cone")
    r, h = float(values["r"]), float(values["H"])
    slant = math.hypot(r, h)
    return {**_lengths(values, True), "slant": slant, "sector_deg": 360.0 * r / slant}
