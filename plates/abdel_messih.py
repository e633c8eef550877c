"""Plates of Abdel-Messih's projective nets: the axis construction and the two nets.

- ``abdel-messih-axes``: steps i)–v) of §III for one circle k′ (the middle one of ``radii``; pass
  ``--param radii=R`` for another), and one ray with its image (the ray of ``rays`` nearest
  45°), drafted in the side view, the revolved picture plane and the map; a table of the
  results read on the sheet beside the analytic ones. Step series with ``--steps``.
- ``abdel-messih-image-net``: the image at 1:1 — the 23 × 23 cm photograph frame, H′, the circles
  r′ of ``radii`` and the images of the map rays (θ′ drafted and read, eq. 5). With
  ``--param overlay=true`` the same net for printing on film (see :func:`build_image_net`).
- ``abdel-messih-map-net``: the map at the scale the paper derives, 1 : h/(n·c): N, H, the map
  rays θ through H, the ellipses (each placed from the axes drafted for it), the footprint of
  the photograph frame; with ``distortion=`` the uncorrected ellipses dashed, the corrected ones
  solid and a plot of Δr′(r′).

Units and scales (one convention for the three plates)
------------------------------------------------------
The paper's model unit is the cm (image cm at 1:1, map cm at the map scale); the sheet is in mm.
A plate's :class:`~drafting.sheet.Scale` counts **model cm per sheet mm**: "1:1" is
``Scale(0.1, "1:1")`` — 1 cm of the model is 10 mm on the sheet — and the scale bar is in cm, so
its ``data-model-length / data-length-mm`` is 0.1 × the ratio of ``data-scale`` (cm against
mm; plate-lint accepts that factor). ``--scale 1:2`` draws 1 cm as 5 mm. The construction frames
(:class:`~drafting.monge.MongeFrame`) keep the project's convention of model *mm* per sheet mm,
which is what :func:`drafting.layout.place_monge` and :func:`drafting.sheet.choose_scale` expect.

The map net is a map: its ``data-scale`` is the terrain scale 1 : N·k, where N = h/(n·c) is the
paper's map scale (10,000 for the defaults) and k the sheet scale of the map cm (k = 1: one map
cm is 10 mm, as the paper's second set of equations means it); ``--scale`` there names the
terrain scale (``--scale 1:20000`` draws the default map at k = 2). Its scale bar is in terrain
metres (``data-model-length / data-length-mm`` = 0.001 × the ratio: m against mm).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

from constructions.abdel_messih import construction as cn
from constructions.abdel_messih import distortion as dist
from constructions.abdel_messih import solver
from drafting.errors import UserError
from drafting.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Segment
from drafting.instruments import Drafter
from drafting.layout import place_monge
from drafting.monge import MongeFrame
from drafting.params import Spec
from drafting.plate import Plate, StepMarker, Table, ViewInfo
from drafting.sheet import (
    AREA_INSET,
    PREFERRED,
    SCALE_BAR_STRIP,
    Rect,
    Scale,
    ScaleBar,
    Sheet,
    TitleBlock,
    default_scale_bar,
    drawing_area,
    round_length,
    scale_bar_slot,
    title_block_rect,
)
from drafting.steps import LineClass, Step

C = LineClass
#: the photograph format (cm): a 23 × 23 cm aerial photograph
FORMAT = 23.0
TABLE_W = 130.0  #: room (mm) kept beside the axis construction for its results table

#: ``--param overlay=true`` for the image net: the solver's keys and this one
SPECS: tuple[Spec, ...] = (
    *solver.SPECS,
    Spec("overlay", "bool", False, "image net for printing on film: no tables, transparent background"),
)


def _cm(scale: Scale) -> Scale:
    """The plate's scale in model cm per sheet mm, for a frame scale in model mm per sheet mm."""
    return Scale(scale.model_per_mm / 10.0, scale.text)


def _table(values: dict[str, Any]) -> dist.DistortionTable | None:
    name = values.get("distortion")
    return None if name is None else dist.load(name)


def _dr(values: dict[str, Any], table: dist.DistortionTable | None, r: float) -> float:
    """Δr′(r′) times the exaggeration factor (cm): given data, read from the calibration table."""
    return 0.0 if table is None else float(values.get("exaggerate", 1.0)) * table(r)


def _fmt(v: float | None, n: int = 4) -> str:
    if v is None:
        return "—"
    return f"{0.0 if abs(v) < 0.5 * 10**-n else v:.{n}f}".replace("-", "−")


def _exaggeration_note(values: dict[str, Any]) -> list[str]:
    """The lines stating the exaggeration factor (none when it is 1)."""
    k = float(values.get("exaggerate", 1.0))
    if k == 1.0:
        return []
    return [f"Δr′ exaggerated ×{k:g}:", f"corrected with r′ − {k:g}·Δr′(r′)."]


# ==============================================================================================
# abdel-messih-axes


MARKER_AT = {1: "O", 2: "A₂′", 3: "A₁″", 4: "M", 5: "M′", 6: "(B′)", 7: "B", 8: "k", 9: "(R′)"}


def axes_given(values: dict[str, Any]) -> cn.Given:
    """The circle and the ray the axes plate draws: the middle radius, the ray nearest 45°."""
    radii = list(values["radii"])
    r = radii[len(radii) // 2]
    rays = list(values["rays"])
    theta = min(rays, key=lambda t: abs(t - 45.0))
    return cn.Given(
        float(values["c"]), float(values["nu"]), float(values["n"]), r, _dr(values, _table(values), r), theta
    )


def _axes_areas(sheet: Sheet) -> tuple[Rect, tuple[float, float]]:
    """The drawing's area and the table's corner: the table at the right of the drawing area."""
    area = drawing_area(sheet)
    return Rect(area.x, area.y, area.w - TABLE_W, area.h), (area.right - TABLE_W + 4.0, area.y)


def build_axes(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """Plate ``abdel-messih-axes``: steps i)–v) of §III and one ray, step by step."""
    given = axes_given(values)
    draw, table_at = _axes_areas(sheet)

    def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
        return cn.solve(given, frame)

    placed = place_monge(run, draw, scale, plan_views=(cn.MAP,))
    gr: dict[str, Any] = placed.result  # type: ignore[assignment]
    frame = placed.frame
    plate_scale = _cm(placed.scale)
    an = solver.solve({**values, "radii": (given.r,), "rays": (given.theta,)})
    rows = _axes_rows(values, given, gr, an)
    notes = [
        "Map-scale form of section III, in cm:",
        f"image 1:1, map {an['map_scale']} (= n·c/h);",
        f"O at n·c = {given.n * given.c:g} cm above N,",
        f"H′ at c = {given.c:g} cm from O.",
        "″ side view, ′ picture plane,",
        "( ) revolved about y′ into the sheet.",
        *_exaggeration_note(values),
    ]
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=plate_scale,
        steps=placed.steps,
        views=(
            ViewInfo("side", (frame.x0, frame.y_elev), ("y:+x", "z:-y"), frame.y_elev),
            ViewInfo("map", (frame.x0, frame.y_plan), ("y:+x", "x:+y"), frame.y_plan),
        ),
        tables=(Table("Results read on the sheet (cm)", rows, at=table_at, height=2.5, id="results"),),
        notes=tuple(notes),
        notes_at=(table_at[0], table_at[1] + 8.0 + 5.6 * (len(rows) + 1)),
        scale_bar=default_scale_bar(sheet, plate_scale, unit="cm"),
        step_numbers=_markers(placed.steps),
        name="abdel-messih-axes",
    )


def _axes_rows(
    values: dict[str, Any], given: cn.Given, gr: dict[str, Any], an: dict[str, Any]
) -> tuple[tuple[str, ...], ...]:
    e = an["ellipses"][0]
    rows: list[tuple[str, ...]] = [("", "graphical", "eqs. i)–v)")]
    names = (
        ("yA1", "y_A₁"),
        ("yA2", "y_A₂"),
        ("yM", "y_M"),
        ("yM_image", "y′_M′"),
        ("xB_image", "x′_B′"),
        ("a", "a"),
        ("b", "b = x_B"),
    )
    for key, name in names:
        rows.append((name, _fmt(gr[key]), _fmt(e[key])))
    if gr.get("theta_image_deg") is not None:
        rows.append(
            (
                f"θ′ (θ = {given.theta:g}°)",
                _fmt(gr["theta_image_deg"], 3) + "°",
                _fmt(an["rays"][0]["theta_image_deg"], 3) + "°",
            )
        )
    rows.append(("conic", str(gr["conic"]), str(e["conic"])))
    rows.append(("c, ν, n", f"{given.c:g} cm, {given.nu:g}°, {given.n:g}", ""))
    rc = given.r - given.dr
    rows.append(("r′", f"{given.r:g} cm" + (f" (r′ − Δr′ = {rc:.5f})" if given.dr else ""), ""))
    return tuple(rows)


def _markers(steps: tuple[Step, ...]) -> tuple[StepMarker, ...]:
    out = []
    for s in steps:
        want = MARKER_AT.get(s.number)
        for e in s.elements:
            if e.label == want:
                p = _anchor(e.shape)
                if p is not None:
                    out.append(StepMarker(s.number, p.x - 8.0, p.y - 8.0))
                break
    return tuple(out)


def _anchor(shape: object) -> Point | None:
    """A point of a drawn shape for its step marker: the point, a segment's end, a curve's 45° point."""
    if isinstance(shape, Point):
        return shape
    if isinstance(shape, Segment):
        return shape.q
    if isinstance(shape, Circle):
        return shape.at(45.0)
    if isinstance(shape, Ellipse):
        return shape.at(-math.pi / 4)
    return None
