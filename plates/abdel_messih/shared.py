"""What the Abdel-Messih plates share: their keys, units and scales, number formats, the rays
table and the notes on what a net could not show."""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from typing import Any

from constructions.abdel_messih import construction as cn
from constructions.abdel_messih import params as am_params
from constructions.abdel_messih.nets import DENSE_RAYS, NetRays, given_deg
from constructions.params import Spec
from drafting.core.errors import UserError
from drafting.sheet import PREFERRED, Scale
from drafting.sheet.plate import Table

NET_MARGIN = 12.0  #: room (mm) kept around a net for its labels

#: the plates' keys: the solver's, ``image_rays`` (the given pencil of the nets unless ``rays``
#: is set, see the package docstring) and ``overlay`` (the image net for film)
SPECS: tuple[Spec, ...] = (
    *am_params.SPECS,
    Spec(
        "image_rays",
        "floats",
        cn.EVERY_10,
        "image ray angles θ′ at H′ from the y′ axis: the nets' given rays (unless rays is set)",
        "deg",
    ),
    Spec("overlay", "bool", False, "image net for printing on film: no tables, transparent background"),
)


def cm_scale(scale: Scale) -> Scale:
    """The plate's scale in model cm per sheet mm, for a frame scale in model mm per sheet mm."""
    return Scale(scale.model_per_mm / 10.0, scale.text)


def largest_fitting(w_mm: float, h_mm: float, room_w: float, room_h: float) -> Scale:
    """The largest ISO 5455 scale, 1:1 at most, at which a w × h mm (model) extent fits the room."""
    for model_per_mm, text in PREFERRED:
        if model_per_mm < 1.0:
            continue  # a net is never enlarged: 1:1 is the paper's image scale
        if w_mm / model_per_mm <= room_w and h_mm / model_per_mm <= room_h:
            return Scale(model_per_mm, text)
    raise UserError(f"a net of {w_mm:.0f} × {h_mm:.0f} mm fits no scale on this sheet")


def fmt(v: float | None, n: int = 4) -> str:
    """A value read, to ``n`` decimals (— for none; −0 printed as 0)."""
    if v is None:
        return "—"
    return f"{0.0 if abs(v) < 0.5 * 10**-n else v:.{n}f}".replace("-", "−")


def exaggeration_note(values: Mapping[str, Any]) -> list[str]:
    """The lines stating the exaggeration factor (none when it is 1)."""
    k = float(values.get("exaggerate", 1.0))
    if k == 1.0:
        return []
    return [f"Δr′ exaggerated ×{k:g}:", f"corrected with r′ − {k:g}·Δr′(r′)."]


def pencil_text(angles: Sequence[float]) -> str:
    """``every 10° from 0°`` for a regular pencil, else the count of rays."""
    steps = {round(b - a, 9) for a, b in itertools.pairwise(angles)}
    if len(angles) > 2 and len(steps) == 1:
        return f"every {given_deg(steps.pop())} from {given_deg(angles[0])}"
    return f"{len(angles)} ray{'s' if len(angles) > 1 else ''}"


def ray_table(rays: NetRays, at: tuple[float, float], height: float = 2.5) -> Table:
    """The given angle and the one read for it (θ′ given, θ read; or θ given, θ′ read), in three
    pairs of columns."""
    if rays.given == "image":
        given, read, head = rays.image, rays.map, ("θ′", "θ read")
        title = "Rays: image θ′ given, map θ read (degrees)"
    else:
        given, read, head = rays.map, rays.image, ("θ", "θ′ read")
        title = "Rays: map θ given, image θ′ read (degrees)"
    rows: list[tuple[str, ...]] = [head * 3]
    per = math.ceil(len(given) / 3)
    for i in range(per):
        row: list[str] = []
        for j in range(3):
            k = i + j * per
            row += [given_deg(given[k]), fmt(read[k], 3) + "°"] if k < len(given) else ["", ""]
        rows.append(tuple(row))
    return Table(title, tuple(rows), at=at, height=height, id="rays")


def crowded_note(skipped: int) -> list[str]:
    if not skipped:
        return []
    return [f"{skipped} ray{'s' if skipped > 1 else ''} not lettered where the rays crowd at the frame."]


def radii_note(radii: Sequence[float], rays: int) -> list[str]:
    """In a dense net the radii are stated instead of lettered."""
    if rays <= DENSE_RAYS or not radii:
        return []
    rs = sorted(radii)
    steps = {round(b - a, 9) for a, b in itertools.pairwise(rs)}
    every = f", every {steps.pop():g} cm" if len(steps) == 1 else ""
    return [f"{len(rs)} circles r′ = {rs[0]:g} … {rs[-1]:g} cm{every}, from H′ outwards (not lettered)."]


def outside_note(outside: Sequence[float]) -> list[str]:
    if not outside:
        return []
    rs = ", ".join(f"{r:g}" for r in outside)
    return [f"r′ = {rs} cm: outside the photograph frame, not drawn."]
