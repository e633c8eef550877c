"""Plate ``abdel-messih-axes``: steps i)–v) of §III for one circle and one ray, step by step,
with a table of the results read on the sheet (``monge check abdel-messih`` sets them beside
eqs. i)–v))."""

from __future__ import annotations

import math
from typing import Any

from constructions.abdel_messih import construction as cn
from constructions.abdel_messih.params import map_scale_text
from drafting.core.geometry import Circle, Ellipse, Point, Segment
from drafting.dg.monge import MongeFrame
from drafting.render.style import MARKER_RADIUS as MARKER_R
from drafting.sheet import Scale, Sheet, TitleBlock, default_scale_bar
from drafting.sheet.layout import monge_views, place_monge, tall_drawing_area
from drafting.sheet.markers import marker_leader
from drafting.sheet.plate import Plate, StepMarker, Table
from drafting.tools.steps import Step
from plates.abdel_messih.shared import cm_scale, exaggeration_note, fmt

TABLE_W = 130.0  #: room (mm) kept beside the axis construction for its results table
MARKER_AT = {1: "O", 2: "A₂′", 3: "A₁″", 4: "M", 5: "M′", 6: "(B′)", 7: "B", 8: "k", 9: "(R′)"}


def build_axes(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """Plate ``abdel-messih-axes``: steps i)–v) of §III and one ray, step by step.

    The side view over the map is a tall drawing: on a landscape sheet it takes the full height
    beside the title block (as Fig. 5 does), the table above the title block.
    """
    given = cn.plate_given(values)
    draw, table_at = tall_drawing_area(sheet, TABLE_W)

    def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
        return cn.solve(given, frame)

    placed = place_monge(run, draw, scale, plan_views=(cn.MAP,))
    gr: dict[str, Any] = placed.result  # type: ignore[assignment]
    frame = placed.frame
    plate_scale = cm_scale(placed.scale)
    rows = _axes_rows(given, gr)
    notes = [
        "Map-scale form of §III, in cm:",
        f"image 1:1, map {map_scale_text(given.c, float(values['h']), given.n)} (= n·c/h);",
        f"O at n·c = {given.n * given.c:g} cm above N,",
        f"H′ at c = {given.c:g} cm from O.",
        "″ side view, ′ picture plane,",
        "( ) revolved about y′ into the sheet.",
        *exaggeration_note(values),
    ]
    if gr["conic"] != "ellipse":
        notes += [
            f"r′ = {given.r:g} cm ≥ c·cot ν: O A₂′ does not",
            f"meet the ground; k is a {gr['conic']},",
            "A₁ its vertex; ii)–v) do not apply.",
        ]
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=plate_scale,
        steps=placed.steps,
        views=monge_views(frame, ("side", "map"), ("y", "z", "x")),
        tables=(Table("Results read on the sheet (cm)", rows, at=table_at, height=2.5, id="results"),),
        notes=tuple(notes),
        notes_at=(table_at[0], table_at[1] + 8.0 + 5.6 * (len(rows) + 1)),
        scale_bar=default_scale_bar(sheet, plate_scale, unit="cm"),
        step_numbers=_markers(placed.steps),
        name="abdel-messih-axes",
        room=draw,
    )


def _axes_rows(given: cn.Given, gr: dict[str, Any]) -> tuple[tuple[str, ...], ...]:
    """The results table: each value of steps i)–v) (and the ray's angle) read on the sheet."""
    rows: list[tuple[str, ...]] = [("", "graphical")]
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
        rows.append((name, fmt(gr[key])))
    if gr.get("theta_image_deg") is not None:
        rows.append((f"θ′ (θ = {given.theta:g}°)", fmt(gr["theta_image_deg"], 3) + "°"))
    if given.theta_image is not None:
        rows.append((f"θ (θ′ = {given.theta_image:g}°)", fmt(gr["theta_map_deg"], 3) + "°"))
    rows.append(("conic", str(gr["conic"])))
    rows.append(("c, ν, n", f"{given.c:g} cm, {given.nu:g}°, {given.n:g}"))
    rc = given.r - given.dr
    rows.append(("r′", f"{given.r:g} cm" + (f" (r′ − Δr′ = {rc:.5f})" if given.dr else "")))
    return tuple(rows)


def _markers(steps: tuple[Step, ...]) -> tuple[StepMarker, ...]:
    out = []
    for s in steps:
        want = MARKER_AT.get(s.number)
        for e in s.elements:
            if e.label == want:
                p = _anchor(e.shape)
                if p is not None:
                    x, y = p.x - 8.0, p.y - 8.0
                    out.append(StepMarker(s.number, x, y, marker_leader(x, y, p.x, p.y, MARKER_R)))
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
