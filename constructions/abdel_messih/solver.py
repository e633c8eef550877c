"""``monge solve abdel-messih``: the projective nets of Abdel-Messih, corrected for distortion.

For each image radius r′ the ellipse of the map net (steps i)–v) of §III in the map-scale form,
map cm), built with the corrected radius r′ − exaggerate·Δr′(r′) (§IV: to the displaced circle
k′ of radius r′ corresponds the ellipse of the undisplaced circle of radius r′ − Δr′), and for
each map ray angle θ its image angle θ′ (eq. 5). Defaults: the paper's Fig. 3 data (c = 20 cm,
h = 100,000 cm, ν = 45°, n = 1/2, so the map is at 1:10,000), no distortion.

Choices: ``radii`` defaults to 1, 2, …, 9 cm — all inside c·cot ν = 20 cm, where the maps are
ellipses, and inside the shipped calibration tables (12.9 cm and 15 cm). ``rays`` are half-lines
from H, default θ = 0°, 10°, …, 350°: the net is drawn on every side of H, and although
θ + 180° maps to θ′ + 180° (so 0°–170° would determine the rest), a drawing program should not
have to know that. ``exaggerate`` multiplies Δr′ so that micrometre distortions become visible
on a plate; it must be stated on the plate.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.abdel_messih import analytic
from constructions.abdel_messih.params import DESCRIPTION as DESCRIPTION
from constructions.abdel_messih.params import NAME as NAME
from constructions.abdel_messih.params import SPECS as SPECS
from constructions.abdel_messih.params import map_scale_text
from constructions.abdel_messih.validate import corrected_radii, distortion_of
from constructions.abdel_messih.validate import validate as validate


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The net: ellipses per radius and rays per angle, JSON-ready, lengths in map/image cm."""
    c, h, n = values["c"], values["h"], values["n"]
    nu = math.radians(values["nu"])
    ellipses = []
    for r, rc in corrected_radii(values, distortion_of(values)):
        e = analytic.axes_map(c, nu, n, rc)
        ellipses.append(
            {
                "r_image": r,
                "r_corrected": rc,
                "yA1": e.yA1,
                "yA2": e.yA2,
                "yM": e.yM,
                "yM_image": e.yM_image,
                "xB_image": e.xB_image,
                "a": e.a,
                "b": e.b,
                "conic": e.conic,
            }
        )
    rays = [
        {"theta_map_deg": t, "theta_image_deg": math.degrees(analytic.eq5_image_angle(math.radians(t), nu))}
        for t in values["rays"]
    ]
    return {
        "ellipses": ellipses,
        "rays": rays,
        "map_scale": map_scale_text(c, h, n),
    }


def _cell(v: Any, digits: int = 5) -> str:
    if v is None:
        return "—"
    if isinstance(v, float):
        # −0.00000 (a vertex on the nadir, up to rounding) reads as a sign error: print 0.
        return f"{0.0 if abs(v) < 0.5 * 10**-digits else v:.{digits}f}"
    return str(v)


def _aligned(header: list[str], rows: list[list[str]]) -> str:
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    out = [header, ["-" * w for w in widths], *rows]
    return "\n".join("  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)) for r in out)


def table(result: Mapping[str, Any]) -> str:
    """Ellipses and rays as two aligned tables (map and image lengths in cm)."""
    keys = ["r_image", "r_corrected", "yA1", "yA2", "yM", "yM_image", "xB_image", "a", "b", "conic"]
    head = ["r′", "r′−Δr′", "y_A1", "y_A2", "y_M", "y′_M′", "x′_B′", "a (y)", "b (x)", "conic"]
    digits = {"r_corrected": 7}
    ell = [[_cell(e[k], digits.get(k, 5)) for k in keys] for e in result["ellipses"]]
    rays = [[_cell(r["theta_map_deg"], 1), _cell(r["theta_image_deg"], 5)] for r in result["rays"]]
    return (
        f"Abdel-Messih, projective nets: map scale {result['map_scale']} (lengths in cm)\n\n"
        f"{_aligned(head, ell)}\n\n{_aligned(['θ [deg]', 'θ′ [deg]'], rays)}"
    )
