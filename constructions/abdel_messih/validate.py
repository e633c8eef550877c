"""The cross-parameter check of the Abdel-Messih constructions, apart from the analytic module
and the solver (validating a drawing's parameters imports nothing that knows its answer)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.abdel_messih import distortion
from drafting.core.errors import ParamError


def distortion_of(values: Mapping[str, Any]) -> distortion.DistortionTable | None:
    name = values["distortion"]
    return None if name is None else distortion.load(name)


def corrected_radii(
    values: Mapping[str, Any], table: distortion.DistortionTable | None
) -> list[tuple[float, float]]:
    """(r′, r′ − exaggerate·Δr′(r′)) per radius; ParamError if a radius is off the table."""
    out = []
    for r in values["radii"]:
        dr = 0.0 if table is None else table(r)
        out.append((r, r - values["exaggerate"] * dr))
    return out


def validate(values: Mapping[str, Any]) -> None:
    """The distortion table loads, covers every radius, and leaves every corrected radius > 0."""
    for r, rc in corrected_radii(values, distortion_of(values)):
        if rc <= 0:
            raise ParamError(
                "exaggerate",
                values["exaggerate"],
                f"makes the corrected radius r′ − exaggerate·Δr′ = {rc:g} cm ≤ 0 for r′ = {r:g} cm; "
                "choose a smaller factor",
            )


#: |c − r′ tan ν| within this fraction of c: the circle maps to a parabola (as the analytic module
#: classifies it), not an ellipse
PARABOLA_TOL = 1e-9
#: a point this close to the horizon (relative, in y′/(c·cot ν)) is refused (as the vectorised
#: transfer refuses it: its exact map runs off to infinity)
HORIZON_MARGIN = 1e-9


def validate_transfer(values: Mapping[str, Any]) -> None:
    """The parameters of ``abdel-messih-transfer``: at least three distinct image rays; the
    distortion table (if any) loads and covers the circles it corrects and the point; the point
    lies inside the nets (circles that do not map to ellipses end them, r′ − K·Δr′ ≤ 0 is
    refused), below the horizon once undistorted, in a cell narrower than 180°. The checks of the
    vectorised transfer (:func:`.rectify.solve_transfer`), made without it."""
    from constructions.abdel_messih import transfer_cell

    if len(transfer_cell.rays_of(values)) < 3:
        raise ParamError(
            "image_rays",
            values["image_rays"],
            f"the nets need at least 3 distinct rays (got {len(transfer_cell.rays_of(values))})",
        )
    name = values.get("distortion")
    table = None if name is None else distortion.load(name)
    k = float(values.get("exaggerate", 1.0))
    c, nu = float(values["c"]), math.radians(float(values["nu"]))
    rs = transfer_cell.radii_of(values)
    if table is not None and values.get("corrected", True):
        for r in rs:
            if r > table.r_max:
                raise ParamError(
                    "radii",
                    values["radii"],
                    f"circle r′ = {r:g} cm lies beyond the distortion table {table.source} "
                    f"(0 to {table.r_max:g} cm): choose radii within it",
                )
        eff = [r - k * table.curve(r) for r in rs]
    else:
        eff = list(rs)
    kept = 0
    for e in eff:
        d = c - e * math.tan(nu)
        if abs(d) <= PARABOLA_TOL * c or d < 0:
            break
        if e <= 0:
            raise ParamError(
                "exaggerate",
                k,
                f"makes the corrected radius r′ − exaggerate·Δr′ = {e:g} cm ≤ 0; choose a smaller factor",
            )
        kept += 1
    horizon = c / math.tan(nu)
    if not kept:
        raise ParamError(
            "radii",
            values["radii"],
            f"no circle of the net maps to an ellipse (r′ < c·cot ν = {horizon:.4g} cm): add smaller radii",
        )
    x, y = (float(v) for v in values["point"])
    r = math.hypot(x, y)
    if r > rs[kept - 1] * (1 + 1e-12):
        raise ParamError(
            "point",
            values["point"],
            f"lies outside the nets (r′ = {r:.4g} cm > {rs[kept - 1]:g} cm, the last circle that maps "
            "to an ellipse); give a point within them",
        )
    if not transfer_cell.cell(values).width < 180.0:
        raise ParamError(
            "point", values["point"], "lies in a cell of the nets 180° wide or wider: add image rays"
        )
    if table is not None:
        if r > table.r_max:
            raise ParamError(
                "point",
                values["point"],
                f"lies at r′ = {r:.4g} cm, beyond the distortion table {table.source} "
                f"(0 to {table.r_max:g} cm): keep points within it",
            )
        yu = y * (r - k * table.curve(r)) / r if r > 0 else y
    else:
        yu = y
    if not yu < horizon * (1.0 - HORIZON_MARGIN):
        raise ParamError(
            "point",
            values["point"],
            f"lies on or beyond the horizon y′ = c·cot ν = {horizon:.4g} cm: it does not see the ground",
        )
