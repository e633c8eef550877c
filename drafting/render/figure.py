"""Figures: a plate without a sheet (:attr:`Plate.figure`), cropped to its drawing, for a book.

A figure has no frame, title block, scale bar or tables: its SVG is as large as its line work
and labels plus a margin (:attr:`Figure.margin`), in mm, with a ``viewBox`` from (0, 0). With
:attr:`Figure.width_mm` (``monge build … --width 120mm``) the *geometry* is scaled so that the
figure is exactly that wide, line weights and lettering keeping their sizes (a figure set in a
book's column keeps 0.5/0.25 mm lines and legible labels); its ``data-scale`` then says the
scale it was drawn at.

Labels are placed with :mod:`drafting.sheet.labels` under the plates' rules (the same candidates, the
same gap between labels, the same lettering), inside a frame 40 mm around the line work; the
figure's box then includes them. A figure keeps its labels twice as far from line work as a
plate (:data:`FIGURE_CLEARANCE`) and off the result points' rings, its own point's too: its
2.5 mm lettering, set in a column, reads as touching a line closer than that.

Elements and labels are drawn by :mod:`drafting.render.svg`'s own element and label writers, one
Inkscape layer per step, so a figure's SVG reads like a plate's: ``class="label"`` groups with
``data-text`` and ``data-bbox``, labelled points with ``data-x``, ``data-y``. The root carries
``data-figure="true"`` and ``data-projection``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence

from drafting import __version__
from drafting.core.errors import UserError
from drafting.core.geometry import Point
from drafting.core.record import record, replace
from drafting.pictorial import extent, transform_steps, translate_label
from drafting.render import model as m
from drafting.render.scene import Ids, Placement, step_layer
from drafting.render.style import RESULT_RING, weight
from drafting.render.svg import emit, num
from drafting.sheet import Rect, Scale, parse_scale
from drafting.sheet.labels import Obstacles, PlacedLabel, request_for, shape_coords
from drafting.sheet.placer import place_labels
from drafting.sheet.plate import Figure, Plate
from drafting.tools.steps import LineClass, Step

#: Room (mm) around the line work where labels may go.
LABEL_ROOM = 40.0
#: Room (mm) kept around the line work's sampled extent for stroke widths, point rings, arrowheads.
INK_PAD = 1.0
#: Clearance (mm) between a figure's label box and its line work, beyond the strokes' half-width:
#: twice the plates' (:data:`drafting.sheet.labels.CLEARANCE`). A figure's 2.5 mm lettering set in a
#: column at 150 dpi reads as touching a line 0.4 mm away (issue 13: "P₁ on the cylinder").
FIGURE_CLEARANCE = 0.8

_WIDTH_RE = re.compile(r"\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)\s*(mm|cm|in)?\s*")
_PER_UNIT = {"mm": 1.0, "cm": 10.0, "in": 25.4}


def parse_width(text: str) -> float:
    """``"120mm"``, ``"12cm"``, ``"4.7in"`` or ``"120"`` (mm) → millimetres.

    Raises :class:`~drafting.core.errors.UserError` naming the value and the allowed forms.
    """
    m = _WIDTH_RE.fullmatch(text)
    if not m:
        raise UserError(f"figure width {text!r}: give a length such as 120mm, 12cm or 4.7in")
    mm = float(m.group(1)) * _PER_UNIT[m.group(2) or "mm"]
    if not 20.0 <= mm <= 1000.0:
        raise UserError(f"figure width {text!r}: a figure must be 20 mm to 1000 mm wide")
    return mm


def with_width(plate: Plate, width_mm: float) -> Plate:
    """The figure ``plate`` set to be ``width_mm`` wide; a plate on a sheet has no width to set."""
    if plate.figure is None:
        raise UserError(
            f"a figure width applies to figures drawn without a sheet; {plate.name or 'this plate'} is a plate on a sheet"
        )
    return replace(plate, figure=replace(plate.figure, width_mm=float(width_mm)))


# --- layout --------------------------------------------------------------------------------


@record
class FigureLayout:
    """A figure ready to draw: ``plate`` moved (and scaled) so that its box is 0 0 ``width``
    ``height``, with its labels placed (``layout``)."""

    plate: Plate
    layout: Placement
    width: float
    height: float


def _ring(x: float, y: float) -> list[tuple[float, float]]:
    """The ring drawn around a result point, as a polyline (a 24-gon outside the circle)."""
    r = RESULT_RING / math.cos(math.pi / 24)
    return [
        (x + r * math.cos(2 * math.pi * i / 24), y + r * math.sin(2 * math.pi * i / 24)) for i in range(25)
    ]


def _place(
    steps: Sequence[Step], label_height: float, line_width: float
) -> tuple[list[PlacedLabel], tuple[float, float, float, float]]:
    """Labels placed around the line work (:data:`FIGURE_CLEARANCE` clear of the widest strokes,
    the result lines of ``line_width``, and of the result points' rings), and the box (x0, y0, x1, y1) of line work and
    labels."""
    x0, y0, x1, y1 = extent(steps)
    frame = Rect(x0 - LABEL_ROOM, y0 - LABEL_ROOM, x1 - x0 + 2 * LABEL_ROOM, y1 - y0 + 2 * LABEL_ROOM)
    elements = [e for s in steps for e in s.elements]
    requests = [r for r in (request_for(e, label_height, frame) for e in elements) if r is not None]
    lines: list[Sequence[tuple[float, float]]] = []
    for e in elements:
        lines.extend(shape_coords(e.shape, frame))
        if isinstance(e.shape, Point) and e.cls is LineClass.RESULT:
            lines.append(_ring(e.shape.x, e.shape.y))  # the result point's ring, its own label's too
    widest = weight(LineClass.RESULT, line_width)  # the result lines, extra wide
    obstacles = Obstacles(lines, reach=widest / 2 + FIGURE_CLEARANCE)
    placed = place_labels(requests, obstacles, frame) if requests else []
    bx0, by0, bx1, by1 = x0 - INK_PAD, y0 - INK_PAD, x1 + INK_PAD, y1 + INK_PAD
    for lab in placed:
        x, y, w, h = lab.bbox
        bx0, by0, bx1, by1 = min(bx0, x), min(by0, y), max(bx1, x + w), max(by1, y + h)
    return placed, (bx0, by0, bx1, by1)


def _scale_text(model_per_mm: float) -> str:
    if model_per_mm >= 1:
        return f"1:{model_per_mm:.6g}"
    return f"{1 / model_per_mm:.6g}:1"


def layout_figure(plate: Plate) -> FigureLayout:
    """Scale the figure to its width (if it has one), place its labels and crop it."""
    fig = plate.figure if plate.figure is not None else Figure()
    margin = fig.margin
    h = plate.label_height

    def attempt(
        k: float,
    ) -> tuple[float, tuple[Step, ...], list[PlacedLabel], tuple[float, float, float, float]]:
        steps = plate.steps if k == 1.0 else transform_steps(plate.steps, k)
        placed, box = _place(steps, h, plate.line_width)
        return box[2] - box[0] + 2 * margin, steps, placed, box

    k = 1.0
    w, steps, placed, box = attempt(k)
    W = fig.width_mm
    if W is not None:
        best = None  # the widest attempt that is not wider than W
        ka, wa = k, w
        kb = k * W / w
        for _ in range(16):
            wb, sb, pb, bb = attempt(kb)
            if wb <= W + 1e-9 and (best is None or wb > best[1]):
                best = (kb, wb, sb, pb, bb)
            if abs(wb - W) < 0.02 and wb <= W + 1e-9:
                break
            # secant step on the width as a function of the scale (a plain ratio if it did not move)
            knew = kb * W / wb if wb == wa else kb + (W - wb) * (kb - ka) / (wb - wa)
            if not knew > 0:
                knew = kb * 0.5
            ka, wa, kb = kb, wb, knew
        while best is None:  # the label placement jumped above W each time: shrink until it fits
            kb *= 0.97
            wb, sb, pb, bb = attempt(kb)
            if wb <= W + 1e-9:
                best = (kb, wb, sb, pb, bb)
        k, w, steps, placed, box = best
    width = W if W is not None else w
    height = box[3] - box[1] + 2 * margin
    # move the box to (0, 0); the slack of a width that labels could not fill exactly is centred
    dx = round(margin - box[0] + (width - w) / 2, 3)
    dy = round(margin - box[1], 3)
    moved = transform_steps(steps, 1.0, dx, dy)
    labels = {lab.id: translate_label(lab, dx, dy) for lab in placed}
    scale = plate.scale
    if k != 1.0:
        ratio = parse_scale(plate.scale.text)  # 1 : N as drawn, whatever the model's unit
        n = ratio.model_per_mm / k if ratio is not None else plate.scale.model_per_mm / k
        scale = Scale(plate.scale.model_per_mm / k, _scale_text(n))
    width, height = round(width, 3), round(height, 3)
    out = replace(plate, steps=moved, scale=scale, drawing_area=Rect(0.0, 0.0, width, height))
    return FigureLayout(out, Placement(labels, (), None, ()), width, height)


# --- SVG -----------------------------------------------------------------------------------


def figure_doc(plate: Plate, fl: FigureLayout | None = None, *, merge_strokes: bool = False) -> m.Doc:
    """The figure as a render-model document; ``fl`` defaults to :func:`layout_figure` of ``plate``."""
    if fl is None:
        fl = layout_figure(plate)
    p = fl.plate
    tb = p.title_block
    projection = p.figure.projection if p.figure is not None else ""
    root = [
        ("data-figure", "true"),
        ("data-scale", p.scale.text),
        ("data-model-per-mm", repr(p.scale.model_per_mm)),
        ("data-line-width", num(p.line_width)),
        ("data-generator", f"Monge {__version__}"),
    ]
    if projection:
        root.append(("data-projection", projection))
    if p.name:
        root.append(("data-plate", p.name))
    if p.steps:
        root.append(("data-steps", ",".join(str(s.number) for s in p.steps)))
    ids = Ids()
    layers = []
    for step in p.steps:
        layer = step_layer(step, p, fl.layout, ids, False, merge_strokes)
        layers.append(
            m.Layer(
                layer.kind, layer.attrs, layer.items, layer.style, layer.step, tail="\n", title=layer.title
            )
        )
    desc = " — ".join(t for t in (tb.construction, tb.source, projection) if t)
    return m.Doc(fl.width, fl.height, tuple(root), tb.title, desc, tuple(layers), figure=True)


def render_figure(plate: Plate, fl: FigureLayout | None = None, *, merge_strokes: bool = False) -> str:
    """The figure as an SVG document; ``fl`` defaults to :func:`layout_figure` of ``plate``."""
    return emit(figure_doc(plate, fl, merge_strokes=merge_strokes))


def figure_outputs(
    plate: Plate, stem: str, formats: Iterable[str], *, dpi: float = 150
) -> dict[str, bytes | str]:
    """File name → content of a figure: ``STEM.svg``, ``STEM.pdf``, ``STEM.png`` as asked."""
    fmts = list(formats)
    fl = layout_figure(plate)
    files: dict[str, bytes | str] = {}
    if "svg" in fmts:
        files[f"{stem}.svg"] = render_figure(plate, fl)
    if "pdf" in fmts or "png" in fmts:
        doc = figure_doc(plate, fl, merge_strokes=True)
        if "pdf" in fmts:
            from drafting.render.pdf import docs_to_pdf, plate_metadata

            files[f"{stem}.pdf"] = docs_to_pdf([doc], **plate_metadata(plate))
        if "png" in fmts:
            from drafting.render.png import svg_to_png

            files[f"{stem}.png"] = svg_to_png(emit(doc), dpi)
    return files
