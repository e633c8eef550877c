"""Assembling a figure: its plate, its natural scale and its title block (no paper's geometry).

A figure's :class:`~drafting.pictorial.Scene` is drawn at 1 model unit = 1 sheet unit;
:func:`figure_plate` scales it to the figure's scale and, on a sheet, centres it in the drawing
area with a note naming the projection and a scale bar.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from drafting.core.record import replace
from drafting.pictorial import Pictorial, extent, transform_steps
from drafting.sheet import Scale, Sheet, TitleBlock, choose_scale, default_scale_bar, drawing_area
from drafting.sheet.plate import Figure, Plate
from drafting.tools.steps import Step

#: the type area (mm) a figure's natural size fits
TYPE_AREA = (150.0, 200.0)
#: room (mm) kept around a figure on a sheet for its labels
SHEET_LABEL_ROOM = 15.0
SHADE = "#ececec"  #: light grey of the shaded planes
SHADE_2 = "#e2e2e2"  #: a second plane, a shade darker
LABEL_H = 2.5  #: a figure's lettering (ISO 3098's smallest height: a book's figure is small)
SHEET_LABEL_H = 3.5  #: on a sheet, as the plates
PLACEHOLDER = Sheet("A4", "portrait")  #: a figure's plate carries a sheet it does not draw
#: the steps of a figure's natural scale 1 : N, N = step × 10^k (ISO 5455's 1, 2, 5 and between)
NATURAL_STEPS = (1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)


def figure_plate(
    steps: tuple[Step, ...],
    proj: Pictorial,
    *,
    name: str,
    sheet: Sheet | None,
    scale: Scale | None,
    title: TitleBlock,
    unit_mm: float = 1.0,
    unit: str = "",
    notes: Sequence[str] = (),
) -> Plate:
    """The plate of a figure whose ``steps`` are drawn at 1 model unit = 1 sheet unit.

    ``unit_mm``: sheet mm of one model unit at 1 : 1 (1 for the unit-less lengths of Hashish &
    Shebl, 10 for Abdel-Messih's cm). Without a sheet: a :class:`~drafting.sheet.plate.Figure` at
    ``scale`` or its natural scale. With a sheet: fitted to its drawing area, centred.
    """
    x0, y0, x1, y1 = extent(steps)
    w, h = (x1 - x0) * unit_mm, (y1 - y0) * unit_mm
    if sheet is None:
        s = scale if scale is not None else natural_scale(w, h)
    else:
        area = drawing_area(sheet)
        room = (area.w - 2 * SHEET_LABEL_ROOM, area.h - 2 * SHEET_LABEL_ROOM)
        s = scale if scale is not None else choose_scale(w, h, *room)
    # s is 1 : N with N model mm per sheet mm, as --scale and choose_scale give it
    k = unit_mm / s.model_per_mm  # sheet mm per model unit
    plate_scale = Scale(s.model_per_mm / unit_mm, s.text)
    if sheet is None:
        return Plate(
            sheet=PLACEHOLDER,
            title_block=title,
            scale=plate_scale,
            steps=transform_steps(steps, k),
            label_height=LABEL_H,
            name=name,
            figure=Figure(projection=proj.describe()),
        )
    dx = area.x + area.w / 2 - k * (x0 + x1) / 2
    dy = area.y + area.h / 2 - k * (y0 + y1) / 2
    text = [f"Pictorial: {proj.describe()}.", *notes]
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=plate_scale,
        steps=transform_steps(steps, k, dx, dy),
        notes=tuple(text),
        notes_at=(area.x + 2.0, area.y + 4.0),
        scale_bar=default_scale_bar(sheet, plate_scale, unit=unit),
        label_height=SHEET_LABEL_H,
        name=name,
    )


def natural_scale(w_mm: float, h_mm: float, room: tuple[float, float] = TYPE_AREA) -> Scale:
    """The largest scale 1 : N (N of :data:`NATURAL_STEPS`) at which w × h mm at 1 : 1 fit ``room``."""
    need = max(w_mm / room[0], h_mm / room[1], 1e-9)
    k = math.floor(math.log10(need)) - 1
    while True:
        for m in NATURAL_STEPS:
            n = m * 10.0**k
            if n >= need * (1 - 1e-12):
                text = f"{n:.6g}"
                return Scale(n, f"1:{text}") if n >= 1 else Scale(n, f"{1 / n:.6g}:1")
        k += 1


def with_title(title: TitleBlock, text: str, source: str) -> TitleBlock:
    """The catalogue's title block, filled where the catalogue left it empty."""
    return replace(title, title=title.title or text, source=title.source or source)
