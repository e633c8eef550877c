"""The plate model: everything a renderer needs to draw one printable sheet, as plain data.

A :class:`Plate` holds the sheet, the title block's fields, the scale, the construction's steps
(elements already in sheet millimetres at their final position, y down), the views' placement
on the sheet (so that a reader of the SVG can re-measure any result), tables, notes, the scale
bar and the circled step numbers. Nothing here draws or measures; the renderers in
:mod:`drafting.render` do. Building a plate::

    from drafting.sheet.plate import Plate, Sheet, TitleBlock, ViewInfo
    from drafting.sheet import default_scale_bar, parse_scale

    sheet = Sheet("A3", "landscape")
    scale = parse_scale("1:5")
    plate = Plate(
        sheet=sheet,
        title_block=TitleBlock(title="True length of a segment", source="Monge (1799), §12"),
        scale=scale,
        steps=tuple(steps),
        views=(ViewInfo("plan", (60.0, 150.0), ("Y:+x", "X:+y"), 150.0),),
        scale_bar=default_scale_bar(sheet, scale, unit="mm"),
    )
"""

from __future__ import annotations

from typing import Literal

from drafting.core.record import record, replace
from drafting.sheet import Rect, Scale, ScaleBar, Sheet, TitleBlock, drawing_area
from drafting.tools.steps import Step

__all__ = [
    "Figure",
    "Plate",
    "Rect",
    "Scale",
    "ScaleBar",
    "Sheet",
    "StepMarker",
    "Table",
    "TitleBlock",
    "ViewInfo",
]


@record
class ViewInfo:
    """A view's placement: its ``origin`` on the sheet (mm), its axes, its ground line's y.

    ``axes`` say how model axes run on the sheet, e.g. ``("Y:+x", "Z:-y")``: model Y along sheet
    +x, model Z along sheet −y (up). ``name`` is used in SVG attribute names
    (``data-view-NAME-origin``): letters, digits, ``-`` and ``_``.
    """

    name: str
    origin: tuple[float, float]
    axes: tuple[str, ...] = ()
    ground_line_y: float | None = None


@record
class Table:
    """A small text table printed in the drawing area.

    ``rows`` are rows of cells (the first row is a header when ``header``). ``at`` is the table's
    top-left corner in sheet mm, or ``"auto"``: beside the drawing, where it meets no line work.
    ``height`` is the cell lettering height (≥ 2.5 mm).
    """

    title: str
    rows: tuple[tuple[str, ...], ...]
    at: tuple[float, float] | Literal["auto"] = "auto"
    height: float = 2.5
    header: bool = True
    id: str = ""  #: stable id; empty: ``table-K`` by position in :attr:`Plate.tables`
    #: per row, the step whose reading fills it (0: known from the start); the value cells (from
    #: ``read_column`` on) of a row a step series has not read yet show "…" (see :meth:`upto`)
    row_steps: tuple[int, ...] = ()
    read_column: int = 1

    def upto(self, k: int) -> Table:
        """The table as it stands after step ``k``: rows read in later steps show "…" in every
        value column — the graphical reading not yet taken, and the analytic and the paper's
        value, which would give the answer away before the step that reads it."""
        if not self.row_steps:
            return self
        rows = tuple(
            row if step <= k else tuple("…" if i >= self.read_column and c else c for i, c in enumerate(row))
            for row, step in zip(self.rows, self.row_steps, strict=True)
        )
        return replace(self, rows=rows)


@record
class Figure:
    """A plate that is a pictorial figure (:mod:`drafting.render.figure`): no sheet furniture,
    cropped to its line work and labels plus ``margin`` mm.

    ``width_mm``: the figure's width on the page, for a book's column; the geometry is scaled to
    it while line weights and lettering keep their sizes (``None``: its natural size).
    ``projection``: what projection it is drawn in (``data-projection``). The plate's ``sheet`` is
    not used.
    """

    width_mm: float | None = None
    projection: str = ""
    margin: float = 1.5


@record
class StepMarker:
    """A circled step number drawn at (x, y) on the sheet, in that step's layer, with a thin
    ``leader`` (from the circle to the element the step drew) unless it stands right beside it."""

    step: int
    x: float
    y: float
    leader: tuple[tuple[float, float], tuple[float, float]] | None = None
    #: the point of the element it stands for (sheet mm), when known
    anchor: tuple[float, float] | None = None
    #: the points of that element it may stand by (sheet mm): where the layout may move it
    anchors: tuple[tuple[float, float], ...] = ()
    #: how many of them (the first) are the element's own; the others are the rest of its step's
    #: drawing, where it stands only when its element has no room (0: all its own)
    own: int = 0


@record
class Plate:
    """One printable plate.

    ``scale``: model units per sheet mm and its ratio text (see :class:`~drafting.sheet.Scale`).
    ``highlight_step``: the step drawn highlighted (the newest one in a step series).
    ``notes``: short texts printed in the drawing area (at ``notes_at``, their top-left corner,
    or, when ``None``, placed like an ``"auto"`` table). ``drawing_area``: ``None`` means
    :func:`drafting.sheet.drawing_area` of the sheet. ``line_width``: the wide line (ISO 128:
    0.5 or 0.7 mm); thin lines are half of it. ``label_height``: lettering height of labels.
    ``name``: the plate's catalogue name, used in metadata.
    """

    sheet: Sheet
    title_block: TitleBlock
    scale: Scale
    steps: tuple[Step, ...] = ()
    highlight_step: int | None = None
    views: tuple[ViewInfo, ...] = ()
    tables: tuple[Table, ...] = ()
    notes: tuple[str, ...] = ()
    notes_at: tuple[float, float] | None = None
    scale_bar: ScaleBar | None = None
    step_numbers: tuple[StepMarker, ...] = ()
    drawing_area: Rect | None = None
    line_width: float = 0.5
    label_height: float = 3.5
    name: str = ""
    transparent: bool = False  #: PNG without the white background (a net printed on film)
    figure: Figure | None = None  #: a pictorial figure without a sheet (see :class:`Figure`)
    #: the part of the drawing area the drawing was fitted into (beside its table); ``None``: all
    room: Rect | None = None
    #: the sheet point (mm) that is the model's origin in a CAD export (DXF): model (x, y) =
    #: scale × (sheet x − x₀, y₀ − sheet y), e.g. a map's nadir N, so that the model is in ground
    #: units; ``None``: the sheet's lower-left corner
    model_origin: tuple[float, float] | None = None
    #: ISO detail views of crowded regions: ``"auto"`` (where labels crowd) or ``"none"``
    details: str = "auto"

    @property
    def area(self) -> Rect:
        """The drawing area in sheet mm."""
        return self.drawing_area if self.drawing_area is not None else drawing_area(self.sheet)

    def prefix(self, k: int) -> Plate:
        """Plate ``k`` of the step series: steps 1..k, step k highlighted, sheet k of n."""
        n = len(self.steps)
        if not 1 <= k <= n:
            raise ValueError(f"a step series of {n} steps has no plate {k}")
        shown = self.steps[:k]
        numbers = {s.number for s in shown}
        return replace(
            self,
            steps=shown,
            highlight_step=shown[-1].number,
            step_numbers=tuple(m for m in self.step_numbers if m.step in numbers),
            title_block=replace(self.title_block, sheet_k=k, sheet_n=n),
            tables=tuple(t.upto(shown[-1].number) for t in self.tables),
        )
