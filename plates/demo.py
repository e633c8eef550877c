"""Plate ``demo``: the kernel demo construction (:mod:`constructions.monge_demo`) on a sheet,
with the readings taken on it."""

from __future__ import annotations

from typing import Any

from constructions.monge_demo import DEMO
from drafting.sheet import Scale, Sheet, TitleBlock, default_scale_bar, drawing_area
from drafting.sheet.layout import monge_views
from drafting.sheet.markers import step_markers
from drafting.sheet.plate import Plate, Table


def build(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """The demo plate (it takes no parameters)."""
    area = drawing_area(sheet)
    placed = DEMO.place(values, sheet, scale)
    frame = placed.frame
    res: dict[str, float] = placed.result  # type: ignore[assignment]
    rows = (
        ("reading", "on the sheet"),
        ("|AB|", f"{res['AB']:.3f}"),
        ("|QI|", f"{res['QI']:.3f}"),
        ("|(M)(I)|", f"{res['(M)(I)']:.3f}"),
    )
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=placed.scale,
        steps=placed.steps,
        views=monge_views(frame),
        tables=(Table("Readings", rows, id="readings"),),
        scale_bar=default_scale_bar(sheet, placed.scale),
        step_numbers=step_markers(placed.steps, {1: "v_α", 2: "[AB]", 3: "I″", 4: "(V)", 5: "Q″"}, area),
        name="demo",
    )
