"""``monge build PLATE --tile A4``: the plate at its full scale (1:1 for the constructions) printed
over as many A4 (or A3) pages as it needs, to be trimmed, laid edge to edge and glued: a
development cut out and folded into its model.

Each page shows a window of the drawing (:func:`drawing_region`: its line work, labels and step
numbers; not the tables and the title block) at the plate's scale, unscaled: one sheet millimetre is one millimetre on the page, so that a page printed at 100 %
("actual size", no "fit to page") is at the plate's scale. Around the window:

- **overlap**: neighbouring windows share a strip of :data:`OVERLAP_MM`; its inner edge is drawn
  on each page as a thin dashed trim line, so one page is trimmed along it and laid over the
  next up to it;
- **registration marks**: a circle with a cross at sheet points in the middle of every shared
  strip (at its ends and where strips cross): the same sheet point on both pages, so the marks
  lie on each other when the pages are in place;
- **page number** and its place in the grid ("page 2 of 6, row 1, column 2"), with the plate's
  name and scale, in the strip under the window;
- **a 100 mm scale bar** in that strip on every page, 10 mm divisions, to check the printer: it
  must measure 100 mm, like the plate's own.

Pages run row by row from the top left. The page's orientation is the one that needs fewer pages
(portrait on a tie). The PDF is drawn straight from the render model with reportlab, as
:mod:`drafting.render.pdf` draws a plate (the same painter, clipped and shifted per page), and is
the same bytes on every run.
"""

from __future__ import annotations

import io
import math
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from drafting.core.errors import UserError
from drafting.core.record import record
from drafting.sheet import SIZES, Rect

if TYPE_CHECKING:
    from drafting.sheet.plate import Plate
    from plates.catalogue import PlateDef
    from plates.options import Options

#: the pages a plate may be tiled onto
TILE_SIZES = ("A4", "A3")
#: the page margin printers leave blank, mm
MARGIN_MM = 10.0
#: the strip under the window: page number, scale bar
STRIP_MM = 14.0
#: how far neighbouring windows overlap, mm
OVERLAP_MM = 12.0
#: a registration mark's radius, mm
MARK_MM = 3.0
#: the scale bar's length on the page, mm
BAR_MM = 100.0
#: the margin kept round the drawing's line work and labels, mm
REGION_PAD_MM = 6.0


@record
class Tiling:
    """How a sheet region is cut into pages: the page (w, h) in mm, the window (w, h) each page
    shows, the region of the sheet tiled, and the grid."""

    page: tuple[float, float]
    window: tuple[float, float]
    region: Rect
    cols: int
    rows: int

    @property
    def step(self) -> tuple[float, float]:
        """How far one window's sheet region is from the next's: the window less the overlap."""
        return self.window[0] - OVERLAP_MM, self.window[1] - OVERLAP_MM

    def tile(self, col: int, row: int) -> Rect:
        """The sheet region that page (col, row) shows."""
        sx, sy = self.step
        return Rect(self.region.x + col * sx, self.region.y + row * sy, self.window[0], self.window[1])

    def pages(self) -> Iterator[tuple[int, int]]:
        """(col, row) of every page, row by row from the top left."""
        for row in range(self.rows):
            for col in range(self.cols):
                yield col, row

    def marks(self) -> list[tuple[float, float]]:
        """The registration marks' sheet points: the middle lines of the shared strips, at their
        ends and where they cross."""
        sx, sy = self.step
        r = self.region
        xs = [r.x + i * sx + OVERLAP_MM / 2 for i in range(1, self.cols)]
        ys = [r.y + j * sy + OVERLAP_MM / 2 for j in range(1, self.rows)]
        x_ends = [r.x + OVERLAP_MM / 2, r.x + (self.cols - 1) * sx + self.window[0] - OVERLAP_MM / 2]
        y_ends = [r.y + OVERLAP_MM / 2, r.y + (self.rows - 1) * sy + self.window[1] - OVERLAP_MM / 2]
        pts = {(x, y) for x in xs for y in [*ys, *y_ends]} | {(x, y) for y in ys for x in [*xs, *x_ends]}
        return sorted(pts)


def _count(length: float, window: float) -> int:
    return max(1, math.ceil((length - OVERLAP_MM) / (window - OVERLAP_MM) - 1e-9))


def tiling(region: Rect, size: str = "A4") -> Tiling:
    """The tiling of a sheet region onto pages of ``size``: the orientation that needs fewer."""
    if size not in TILE_SIZES:
        raise UserError(f"--tile {size}: allowed page sizes are {', '.join(TILE_SIZES)}")
    short, long_ = sorted(SIZES[size])
    best: Tiling | None = None
    for pw, ph in ((short, long_), (long_, short)):  # portrait first: it wins a tie
        ww, wh = pw - 2 * MARGIN_MM, ph - 2 * MARGIN_MM - STRIP_MM
        t = Tiling((pw, ph), (ww, wh), region, _count(region.w, ww), _count(region.h, wh))
        if best is None or t.cols * t.rows < best.cols * best.rows:
            best = t
    assert best is not None
    return best


def drawing_region(plate: Plate) -> Rect:
    """The part of the sheet the drawing takes: its line work, its labels and step numbers, with
    :data:`REGION_PAD_MM` round them, inside the frame (the tables and the title block are left
    out: what is cut out is the drawing)."""
    from drafting.render.scene import layout_plate
    from drafting.sheet.labels import shape_coords

    xs: list[float] = []
    ys: list[float] = []
    for s in plate.steps:
        for e in s.elements:
            for pl in shape_coords(e.shape, plate.area):
                xs += [p[0] for p in pl]
                ys += [p[1] for p in pl]
    for lab in layout_plate(plate).labels.values():
        bx, by, bw, bh = lab.bbox
        xs += [bx, bx + bw]
        ys += [by, by + bh]
    for mk in plate.step_numbers:
        xs += [mk.x - 4.0, mk.x + 4.0]
        ys += [mk.y - 4.0, mk.y + 4.0]
    f = plate.sheet.frame
    if not xs:
        return f
    x0, y0 = max(f.x, min(xs) - REGION_PAD_MM), max(f.y, min(ys) - REGION_PAD_MM)
    x1, y1 = min(f.right, max(xs) + REGION_PAD_MM), min(f.bottom, max(ys) + REGION_PAD_MM)
    return Rect(x0, y0, x1 - x0, y1 - y0)


def tile_pdf(plate: Plate, name: str, size: str = "A4") -> bytes:
    """The plate's drawing (:func:`drawing_region`) over pages of ``size`` (see the module
    docstring); the plate as it is, at its scale."""
    from reportlab import rl_config
    from reportlab.pdfgen.canvas import Canvas

    from drafting.render.pdf import CREATOR, PT_PER_MM, Painter, plate_metadata
    from drafting.render.scene import scene

    doc = scene(plate, merge_strokes=True)
    t = tiling(drawing_region(plate), size)
    rl_config.useA85 = 0
    buf = io.BytesIO()
    pw, ph = t.page
    c = Canvas(buf, pagesize=(pw * PT_PER_MM, ph * PT_PER_MM), invariant=1, pageCompression=1)
    meta = plate_metadata(plate)
    c.setTitle(f"{meta['title']} — tiled on {size}")
    c.setAuthor(meta["author"])
    c.setSubject(meta["subject"])
    c.setKeywords(meta["keywords"])
    c.setCreator(CREATOR)
    c.setProducer(CREATOR)
    marks = t.marks()
    total = t.cols * t.rows
    for k, (col, row) in enumerate(t.pages(), start=1):
        win = t.tile(col, row)
        c.saveState()
        c.transform(PT_PER_MM, 0, 0, -PT_PER_MM, 0, ph * PT_PER_MM)  # mm, y down
        c.setLineCap(1)
        c.setLineJoin(1)
        c.saveState()
        clip = c.beginPath()
        clip.rect(MARGIN_MM, MARGIN_MM, win.w, win.h)
        c.clipPath(clip, stroke=0, fill=0)
        c.translate(MARGIN_MM - win.x, MARGIN_MM - win.y)
        painter = Painter(c)
        for layer in doc.layers:
            painter.layer(layer)
        _marks(c, [p for p in marks if _inside(p, win)])
        c.restoreState()
        _frame(c, t, col, row)
        _strip(c, t, plate, name, k, total, col, row)
        c.restoreState()
        c.showPage()
    c.save()
    return buf.getvalue()


def _inside(p: tuple[float, float], r: Rect) -> bool:
    return r.x <= p[0] <= r.x + r.w and r.y <= p[1] <= r.y + r.h


def _marks(c: Any, points: list[tuple[float, float]]) -> None:
    """Registration marks in sheet mm: a circle and a cross through it."""
    c.setStrokeColorRGB(0, 0, 0)
    c.setLineWidth(0.18)
    c.setDash([], 0)
    for x, y in points:
        c.circle(x, y, MARK_MM, stroke=1, fill=0)
        c.line(x - 1.6 * MARK_MM, y, x + 1.6 * MARK_MM, y)
        c.line(x, y - 1.6 * MARK_MM, x, y + 1.6 * MARK_MM)


def _frame(c: Any, t: Tiling, col: int, row: int) -> None:
    """The window's edge, and the trim lines at the overlap's inner edge towards the next pages
    (the right and the lower neighbour are laid under this page)."""
    ww, wh = t.window
    c.setStrokeColorRGB(0.45, 0.45, 0.45)
    c.setLineWidth(0.18)
    c.setDash([], 0)
    c.rect(MARGIN_MM, MARGIN_MM, ww, wh, stroke=1, fill=0)
    c.setDash([3.0, 2.0], 0)
    if col + 1 < t.cols:
        x = MARGIN_MM + ww - OVERLAP_MM
        c.line(x, MARGIN_MM, x, MARGIN_MM + wh)
    if row + 1 < t.rows:
        y = MARGIN_MM + wh - OVERLAP_MM
        c.line(MARGIN_MM, y, MARGIN_MM + ww, y)
    c.setDash([], 0)


def _text(c: Any, x: float, y: float, h: float, text: str, anchor: str = "start") -> None:
    """The plate's stroke lettering at (x, y) on the base line, with its searchable copy."""
    from drafting.render.pdf import Painter

    c.setStrokeColorRGB(0, 0, 0)
    Painter(c).letters(text, x, y, h, anchor)


def _strip(c: Any, t: Tiling, plate: Plate, name: str, k: int, total: int, col: int, row: int) -> None:
    """Under the window: the page's number and place, the 100 mm scale bar, how to assemble."""
    y0 = MARGIN_MM + t.window[1]
    place = f"row {row + 1} of {t.rows}, column {col + 1} of {t.cols}"
    _text(c, MARGIN_MM, y0 + 4.0, 2.5, f"{name} · {plate.scale.text} · page {k} of {total} · {place}")
    c.setStrokeColorRGB(0, 0, 0)
    c.setLineWidth(0.2)
    c.setDash([], 0)
    top = y0 + 6.0
    for i in range(10):
        c.setFillColorRGB(*((0, 0, 0) if i % 2 == 0 else (1, 1, 1)))
        c.rect(MARGIN_MM + 10.0 * i, top, 10.0, 1.5, stroke=0, fill=1)
    c.rect(MARGIN_MM, top, BAR_MM, 1.5, stroke=1, fill=0)
    c.setFillColorRGB(0, 0, 0)
    _text(c, MARGIN_MM + BAR_MM + 2.0, top + 1.5, 2.5, f"{BAR_MM:g} mm: check the print")
    _text(
        c,
        MARGIN_MM,
        y0 + 12.0,
        2.5,
        "Print at 100 % (actual size). Trim along the dashed line; lay the marks on each other.",
    )


def tiled_files(
    pdef: PlateDef, plate: Plate, values: Mapping[str, Any], opts: Options, size: str
) -> dict[Path, bytes | str]:
    """``PLATE-tiles.pdf``: the plate at its full scale (rebuilt on the smallest sheet that holds
    it so, when it came out smaller) tiled on pages of ``size``."""
    from drafting.core.record import replace
    from drafting.sheet import Sheet
    from plates.sheet_choice import at_least, choose_sheet, full_scale

    if opts.sheet is None or not pdef.sheet:
        raise UserError(
            f"--tile: {pdef.name} is a figure without a sheet or scale to print at; build a plate"
        )
    full = full_scale(pdef, values)
    if not at_least(plate.scale, full):
        sheet = Sheet(opts.sheet.size, opts.sheet.orientation, zones=opts.sheet.zones)
        plate = choose_sheet(pdef, dict(values), replace(opts, sheet=sheet, scale=None), None).plate
    return {opts.out / f"{pdef.name}-tiles.pdf": tile_pdf(plate, pdef.name, size)}
