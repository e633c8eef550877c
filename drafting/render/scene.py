"""A plate laid out into the render model (:mod:`drafting.render.model`): labels, tables and
notes placed once (:func:`layout_plate`, shared by every page of a step series), then every
element turned into its primitive with its line class's style (:func:`scene`).

What the model holds, and so every backend draws:
- An Inkscape-style layer per step, with a sub-layer per line class and one for the step's
  labels and step numbers; a layer for the sheet (frame, title block), one for the scale bar,
  tables and notes.
- A point is a small cross; a result point also gets a small ring. A labelled point carries
  ``data-label``, ``data-x``, ``data-y`` (sheet mm). ``DIMENSION`` elements are readings: a
  segment with arrowheads at both ends, an arc (an angle arc) with arrowheads at both ends, an
  open polyline (a leader) with an arrowhead at its last point. A polyline element with a
  ``fill`` (:attr:`Element.fill`) is a filled area without stroke.
- Labels are lettering (:mod:`drafting.sheet.lettering`) centred where :mod:`drafting.sheet.labels` placed
  them, with ``data-text`` and ``data-bbox`` and a leader where they stand off their element.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

from drafting.core.clipping import clip_line
from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment
from drafting.core.record import record
from drafting.render import model as m
from drafting.render.nodes import label_node as label_node
from drafting.render.style import (
    ARROW_HALF_ANGLE,
    ARROW_LENGTH,
    CLASS_ORDER,
    COLOURS,
    HIGHLIGHT,
    LABEL_COLOUR,
    MARKER_RADIUS,
    dash_array,
    weight,
)
from drafting.sheet import (
    Box,
    Group,
    Prim,
    Rect,
    Sheet,
    Stroke,
    frame,
    freetext,
    scale_bar,
    scale_bar_extent,
    title_block,
    title_block_rect,
)
from drafting.sheet.labels import (
    LabelRequest,
    Obstacles,
    PlacedLabel,
    request_for,
    shape_coords,
)
from drafting.sheet.markers import place_together
from drafting.sheet.plate import Plate, StepMarker, Table
from drafting.tools.steps import Element, LineClass, Step

if TYPE_CHECKING:
    from drafting.sheet.detail_plan import DetailPlan

_MARKER_R = MARKER_RADIUS
_ID_BAD = re.compile(r"[^A-Za-z0-9_.-]")


class Ids:
    """Stable, unique XML ids for one document."""

    def __init__(self) -> None:
        self.seen: dict[str, int] = {}

    def __call__(self, raw: str, prefix: str = "e-") -> str:
        base = prefix + _ID_BAD.sub("_", raw)
        n = self.seen.get(base, 0)
        self.seen[base] = n + 1
        return base if n == 0 else f"{base}-{n + 1}"


def _f3(v: float) -> str:
    """A coordinate: rounded to 0.001 mm, trailing zeros dropped."""
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


# --- layout: labels, tables, notes ---------------------------------------------------------


@record
class Placement:
    """Positions computed for a plate, shared by every page of a step series."""

    labels: dict[str, PlacedLabel]
    tables: tuple[Rect, ...]
    notes: Rect | None
    keep_out: tuple[Rect, ...]
    #: the detail views (:class:`drafting.sheet.detail_plan.DetailPlan`), and the view's step numbers
    #: when details took some (``None``: the plate's)
    details: tuple[DetailPlan, ...] = ()
    step_numbers: tuple[StepMarker, ...] | None = None
    #: the letters of the details' marks on the view (placed with the view's labels)
    marks: tuple[PlacedLabel, ...] = ()


def _line_h(h: float) -> float:
    return 1.6 * h


_NOTE_H = 3.5
_PAD = 1.2
_TITLE_ROW = 3.5 + 2 * _PAD + 1.2  #: a table's title line: room for its descenders


def table_size(table: Table) -> tuple[float, float, list[float]]:
    """Width, height (mm) of a table and its column widths."""
    h = table.height
    ncols = max((len(r) for r in table.rows), default=0)
    cols = [0.0] * ncols
    for row in table.rows:
        for j, cell in enumerate(row):
            cols[j] = max(cols[j], freetext.advance(cell, h) + 2 * _PAD)
    w = max(sum(cols), freetext.advance(table.title, 3.5) + 2 * _PAD if table.title else 0.0)
    if cols and sum(cols) < w:
        cols[-1] += w - sum(cols)
    title_h = _TITLE_ROW if table.title else 0.0
    return w, title_h + len(table.rows) * (h + 2 * _PAD), cols


def notes_size(notes: Sequence[str]) -> tuple[float, float]:
    w = max((freetext.advance(n, _NOTE_H) for n in notes), default=0.0)
    return w, _NOTE_H + (len(notes) - 1) * _line_h(_NOTE_H) + 1.2


def _extent(obst: Sequence[Sequence[tuple[float, float]]], area: Rect) -> Rect:
    xs = [p[0] for pl in obst for p in pl]
    ys = [p[1] for pl in obst for p in pl]
    if not xs:
        return Rect(area.x + area.w / 2, area.y + area.h / 2, 0.0, 0.0)
    return Rect(min(xs), min(ys), max(xs) - min(xs), max(ys) - min(ys))


def _auto_place(w: float, h: float, ext: Rect, area: Rect, obstacles: Obstacles, taken: list[Rect]) -> Rect:
    """A w × h rectangle beside the drawing (right, left, below, above) or in a corner of the area."""
    g = 8.0
    cands = [
        (ext.right + g, ext.y),
        (ext.x - g - w, ext.y),
        (ext.x, ext.bottom + g),
        (ext.x, ext.y - g - h),
        (area.right - w, area.y),
        (area.x, area.y),
        (area.right - w, area.bottom - h),
        (area.x, area.bottom - h),
    ]
    # slide down the right and left sides past earlier tables
    for t in taken:
        cands.insert(0, (t.x, t.bottom + 4.0))
    rects = [Rect(x, y, w, h) for x, y in cands]
    ok = [r for r in rects if area.contains(r) and not any(r.intersects(t) for t in taken)]
    if not ok:
        return rects[4]
    hits = obstacles.hits([(r.x - 1, r.y - 1, r.right + 1, r.bottom + 1) for r in ok])
    return ok[min(range(len(ok)), key=lambda i: (hits[i], i))]


def _scale_bar_rect(plate: Plate) -> Rect | None:
    b = plate.scale_bar
    if b is None:
        return None
    r = scale_bar_extent(b, plate.scale)
    return Rect(r.x - 1.0, r.y - 1.0, r.w + 2.0, r.h + 2.0)


def centring_keep_out(sheet: Sheet) -> list[Rect]:
    """The parts of the four centring marks that reach into the frame: no label may sit on them."""
    f = sheet.frame
    cx, cy = sheet.width / 2, sheet.height / 2
    reach, half = 5.0 + 0.5, 1.0
    return [
        Rect(f.x, cy - half, reach, 2 * half),
        Rect(f.right - reach, cy - half, reach, 2 * half),
        Rect(cx - half, f.y, 2 * half, reach),
        Rect(cx - half, f.bottom - reach, 2 * half, reach),
    ]


def _marker_rect(x: float, y: float) -> Rect:
    r = _MARKER_R + 2.0  # 2 mm between a step number and any label: "⑦ Γ1", never "⑦Γ1"
    return Rect(x - r, y - r, 2 * r, 2 * r)


_MARKER_R = 3.0


def layout_plate(plate: Plate, labels: bool = True) -> Placement:
    """Place tables, notes and labels for ``plate`` (all its steps). ``labels=False``: the tables
    and notes only (where a caller looks for room for one more table: the labels are placed
    after the tables, round them, in the plate's own layout); no label, the step numbers where
    the plate has them, no detail view."""
    area = plate.area
    sheet = plate.sheet
    elements = [e for s in plate.steps for e in s.elements]
    for e in elements:
        _check_finite(e)
    requests: list[LabelRequest] = []
    for e in elements:
        req = request_for(e, plate.label_height, area)
        if req is not None:
            requests.append(req)
    auto = any(t.at == "auto" for t in plate.tables) or (plate.notes and plate.notes_at is None)
    keep: list[Rect] = [title_block_rect(sheet), *centring_keep_out(sheet)]
    sb = _scale_bar_rect(plate)
    if sb is not None:
        keep.append(sb)
    base_keep = list(keep)
    keep += [_marker_rect(m.x, m.y) for m in plate.step_numbers]
    polylines: list[list[tuple[float, float]]] = []
    if requests or auto:  # the line work is needed only to keep labels and tables off it
        for e in elements:
            polylines.extend(shape_coords(e.shape, area))
    view_lines = list(polylines)
    polylines.extend([list(mk.leader) for mk in plate.step_numbers if mk.leader])
    obstacles = Obstacles(polylines, keep)
    ext = _extent(polylines, area) if auto else area
    tables: list[Rect] = []
    for t in plate.tables:
        w, h, _ = table_size(t)
        r = (
            Rect(t.at[0], t.at[1], w, h)
            if t.at != "auto"
            else _auto_place(w, h, ext, area, obstacles, tables)
        )
        tables.append(r)
    notes = None
    if plate.notes:
        w, h = notes_size(plate.notes)
        if plate.notes_at is not None:
            notes = Rect(plate.notes_at[0], plate.notes_at[1], w, h)
        else:
            notes = _auto_place(w, h, ext, area, obstacles, tables)
    keep += tables
    if notes is not None:
        keep.append(notes)
    obstacles.keep_out = tuple(keep)
    if not labels:
        return Placement({}, tuple(tables), notes, tuple(keep), (), plate.step_numbers, ())
    frame_box = sheet.frame.inset(1.0)
    markers = plate.step_numbers
    details: tuple[DetailPlan, ...] = ()
    placed: list[PlacedLabel] | None = None
    if requests and plate.details != "none":
        from drafting.sheet.detail_plan import with_details

        furniture = [*base_keep, *tables, *([notes] if notes is not None else [])]
        details, markers, placed, keep = with_details(
            plate, elements, requests, view_lines, furniture, frame_box, _marker_rect
        )
    if placed is None:
        if requests or markers:
            # the labels and the step numbers by one search: a step number stands where a label
            # leaves room, and no leader of one crosses the other's
            furniture = [*base_keep, *tables, *([notes] if notes is not None else [])]
            placed, markers = place_together(requests, markers, view_lines, furniture, frame_box)
            keep = [*furniture, *(_marker_rect(mk.x, mk.y) for mk in markers)]
        else:
            placed = []
    return Placement(
        {p.id: p for p in placed if not p.id.startswith(MARK_PREFIX)},
        tuple(tables),
        notes,
        tuple(keep),
        details,
        markers,
        tuple(p for p in placed if p.id.startswith(MARK_PREFIX)),
    )


#: the id prefix of a detail mark's letter among the view's labels
MARK_PREFIX = "detail-"


def _check_finite(e: Element) -> None:
    s = e.shape
    if isinstance(s, Polyline):
        vals = [v for p in s.points for v in (p.x, p.y)]
    elif isinstance(s, Point):
        vals = [s.x, s.y]
    elif isinstance(s, (Segment, Line)):
        vals = [s.p.x, s.p.y, s.q.x, s.q.y]
    elif isinstance(s, Ray):
        vals = [s.origin.x, s.origin.y, s.through.x, s.through.y]
    elif isinstance(s, Ellipse):
        vals = [s.center.x, s.center.y, *s.u, *s.v]
    else:
        vals = [s.center.x, s.center.y, s.radius, getattr(s, "start_deg", 0.0), getattr(s, "sweep_deg", 0.0)]
    if not math.isfinite(sum(vals)):
        raise ValueError(
            f"element {e.id} (step {e.step}, label {e.label!r}) has a non-finite coordinate: {s}"
        )


# --- elements -------------------------------------------------------------------------------


def arrowhead(
    tip: tuple[float, float], toward: tuple[float, float], length: float = ARROW_LENGTH
) -> tuple[m.XY, m.XY, m.XY]:
    """A closed arrowhead at ``tip``, pointing from ``toward`` to ``tip``: tip and base corners."""
    dx, dy = tip[0] - toward[0], tip[1] - toward[1]
    n = math.hypot(dx, dy) or 1.0
    ux, uy = dx / n, dy / n
    w = length * math.tan(math.radians(ARROW_HALF_ANGLE))
    bx, by = tip[0] - length * ux, tip[1] - length * uy
    return (tip, (bx - w * uy, by + w * ux), (bx + w * uy, by - w * ux))


def _meta(e: Element) -> m.Meta:
    if not e.label:
        return ()
    if isinstance(e.shape, Point):
        return (("data-label", e.label), ("data-x", _f3(e.shape.x)), ("data-y", _f3(e.shape.y)))
    return (("data-label", e.label),)


def element_node(e: Element, eid: str, area: Rect, thin: float, colour: str) -> object | None:
    """One element as its render-model primitive (``None``: a line wholly outside ``area``)."""
    s = e.shape
    meta = _meta(e)
    if isinstance(s, Point):
        return m.Mark(eid, meta, s.x, s.y, e.cls is LineClass.RESULT, thin)
    dim = e.cls is LineClass.DIMENSION
    if isinstance(s, (Line, Ray)):
        seg = clip_line(s, area)
        if seg is None:
            return None
        s = seg
    if isinstance(s, Segment):
        body = m.Line("", (), (s.p.x, s.p.y), (s.q.x, s.q.y))
        if dim and s.length > 0:
            al = min(ARROW_LENGTH, s.length / 3)
            heads = (arrowhead(body.p, body.q, al), arrowhead(body.q, body.p, al))
            return m.Reading(eid, meta, body, heads, colour)
        return m.Line(eid, meta, body.p, body.q)
    if isinstance(s, Circle):
        return m.Circle(eid, meta, (s.center.x, s.center.y), s.radius)
    if isinstance(s, Arc):
        arc = m.Arc(eid, meta, (s.center.x, s.center.y), s.radius, s.start_deg, s.sweep_deg)
        if dim and s.sweep_deg != 0:
            pts = shape_coords(s, area)[0]
            al = min(ARROW_LENGTH, s.radius * math.radians(abs(s.sweep_deg)) / 3)
            heads = (arrowhead(pts[0], pts[1], al), arrowhead(pts[-1], pts[-2], al))
            return m.Reading(eid, meta, m.Arc("", (), arc.center, arc.r, arc.start, arc.sweep), heads, colour)
        return arc
    if isinstance(s, Ellipse):
        a, b, ang = s.axes()
        return m.Ellipse(eid, meta, (s.center.x, s.center.y), a, b, ang)
    if isinstance(s, Polyline):
        chain = tuple((p.x, p.y) for p in s.points)
        if e.fill is not None:  # a shaded area (e.g. a plane's light grey): filled, not stroked
            return m.Poly(eid, meta, chain, True, e.fill)
        if s.closed:
            return m.Poly(eid, meta, chain, True)
        if dim:
            head = arrowhead(chain[-1], chain[-2])
            return m.Reading(eid, meta, m.Poly("", (), chain), (head,), colour)
        return m.Poly(eid, meta, chain)
    raise TypeError(f"cannot draw a {type(s).__name__}")


def _short(text: str, n: int = 60) -> str:
    text = " ".join(text.split())
    return text if len(text) <= n else text[: n - 1].rstrip() + "…"


def step_layer(
    step: Step, plate: Plate, layout: Placement, ids: Ids, highlighted: bool, merge: bool
) -> m.Layer:
    """A step's layer: a sub-layer per line class (in draw order), then its labels and numbers."""
    area = plate.area
    lw = plate.line_width
    thin = lw / 2
    sid = ids(str(step.number), "step-")
    title = f"Step {step.number} — {_short(step.text)}" if step.text else f"Step {step.number}"
    attrs: list[tuple[str, str]] = [("id", sid), ("class", "step"), ("data-step", str(step.number))]
    if highlighted:
        attrs.append(("data-highlight", "true"))
    by_class: dict[LineClass, list[Element]] = {}
    for e in step.elements:
        by_class.setdefault(e.cls, []).append(e)
    layers: list[object] = []
    for cls in CLASS_ORDER:
        els = by_class.get(cls)
        if not els:
            continue
        colour = HIGHLIGHT if highlighted else COLOURS[cls]
        items: list[object] = []
        merged: list[tuple[m.XY, m.XY]] = []
        for e in els:
            if merge and type(e.shape) is Segment and not e.label and cls is not LineClass.DIMENSION:
                p, q = e.shape.p, e.shape.q
                merged.append(((p.x, p.y), (q.x, q.y)))
                continue
            node = element_node(e, ids(e.id), area, thin, colour)
            if node is not None:
                items.append(node)
        if merged:
            items.append(m.Merged(f"{sid}-{cls.value}-segments", tuple(merged)))
        layers.append(
            m.Layer(
                "class",
                (
                    ("id", f"{sid}-{cls.value}"),
                    ("class", cls.value),
                ),
                tuple(items),
                m.Style(colour, weight(cls, lw), dash_array(cls, lw)),
                step.number,
                cls.value,
                title=f"Step {step.number} · {cls.value}",
            )
        )
    labs = [layout.labels[e.id] for e in step.elements if e.label and e.id in layout.labels]
    shown = layout.step_numbers if layout.step_numbers is not None else plate.step_numbers
    markers = [mk for mk in shown if mk.step == step.number]
    if labs or markers:
        colour = HIGHLIGHT if highlighted else LABEL_COLOUR
        items = [label_node(lab, ids(lab.id, "label-"), colour) for lab in labs]
        for k, mk in enumerate(markers):
            mid = ids(f"{step.number}-{k + 1}", "step-number-")
            items.append(m.Marker(mid, step.number, mk.x, mk.y, _MARKER_R, thin, mk.leader))
        layers.append(
            m.Layer(
                "labels",
                (
                    ("id", f"{sid}-labels"),
                    ("class", "labels"),
                ),
                tuple(items),
                m.Style(colour),
                step.number,
                title=f"Step {step.number} · labels",
            )
        )
    return m.Layer("step", tuple(attrs), tuple(layers), step=step.number, title=title)


def _table_prims(table: Table, rect: Rect, tid: str) -> Group:
    w, _h, cols = table_size(table)
    x0, y = rect.x, rect.y
    items: list[Prim] = []
    th = table.height
    if table.title:
        items.append(freetext.letter(table.title, x0 + _PAD, y + _PAD + 3.5, 3.5))
        y += _TITLE_ROW
    top = y
    rh = th + 2 * _PAD
    for i, row in enumerate(table.rows):
        x = x0
        for j, cell in enumerate(row):
            if freetext.needs_outlines(cell) and freetext.is_rtl(cell):  # right to left: flush right
                items.append(freetext.set_text(cell, x + cols[j] - _PAD, y + _PAD + th, th, "end"))
            else:
                items.append(freetext.letter(cell, x + _PAD, y + _PAD + th, th))
            x += cols[j]
        y += rh
        if i == 0 and table.header:
            items.append(Stroke(((x0, y), (x0 + w, y)), 0.25))
    items.append(Box(x0, top, w, y - top, stroke_width=0.25))
    x = x0
    for c in cols[:-1]:
        x += c
        items.append(Stroke(((x, top), (x, y)), 0.25))
    return Group(tid, "table", tuple(items), label=table.title or "Table")


def _notes_prims(notes: Sequence[str], rect: Rect) -> Group:
    items: list[Prim] = []
    y = rect.y + _NOTE_H
    for n in notes:
        items.append(freetext.letter(n, rect.x, y, _NOTE_H))
        y += _line_h(_NOTE_H)
    return Group("notes", "notes", tuple(items), label="Notes")


def _name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_-]", "-", name) or "view"


def root_data(plate: Plate) -> list[tuple[str, str]]:
    """The plate's data attributes of the document root (scale, sheet, views' placement), as
    names and plain values."""
    from drafting import __version__

    sheet = plate.sheet
    root = [
        ("data-scale", plate.scale.text),
        ("data-model-per-mm", repr(plate.scale.model_per_mm)),
        ("data-sheet", sheet.size),
        ("data-orientation", sheet.orientation),
        ("data-line-width", _f3(plate.line_width)),
        ("data-generator", f"Monge {__version__}"),
    ]
    if plate.name:
        root.append(("data-plate", plate.name))
    if plate.steps:
        root.append(("data-steps", ",".join(str(s.number) for s in plate.steps)))
    if plate.highlight_step is not None:
        root.append(("data-highlight-step", str(plate.highlight_step)))
    for v in plate.views:
        n = _name(v.name)
        root.append((f"data-view-{n}-origin", f"{_f3(v.origin[0])},{_f3(v.origin[1])}"))
        if v.axes:
            root.append((f"data-view-{n}-axes", ",".join(v.axes)))
        if v.ground_line_y is not None:
            root.append((f"data-view-{n}-ground-line-y", _f3(v.ground_line_y)))
    return root


def scene(plate: Plate, layout: Placement | None = None, *, merge_strokes: bool = False) -> m.Doc:
    """The plate as a render-model document; ``layout`` defaults to :func:`layout_plate`.

    ``merge_strokes``: the unlabelled segments of each step and line class as one
    :class:`~drafting.render.model.Merged` node (no per-element id): the raster backends use it.
    """
    if layout is None:
        layout = layout_plate(plate)
    sheet = plate.sheet
    ids = Ids()
    tb = plate.title_block
    layers = [
        m.Layer(
            "sheet",
            (("id", "sheet"),),
            (frame(sheet), title_block(sheet, tb, plate.scale.text)),
            tail="\n",
            title="Sheet",
        )
    ]
    for step in plate.steps:
        layer = step_layer(step, plate, layout, ids, plate.highlight_step == step.number, merge_strokes)
        layers.append(
            m.Layer(
                layer.kind, layer.attrs, layer.items, layer.style, layer.step, tail="\n", title=layer.title
            )
        )
    if layout.details:
        from drafting.render.detail_scene import detail_layer, mark_layer

        for plan in layout.details:
            layers.append(mark_layer(plan, plate, layout))
            layers.append(detail_layer(plan, plate, layout))
    extras: list[Prim] = []
    if plate.scale_bar is not None:
        extras.append(scale_bar(plate.scale_bar, plate.scale))
    for k, (t, r) in enumerate(zip(plate.tables, layout.tables, strict=True)):
        extras.append(_table_prims(t, r, t.id or f"table-{k + 1}"))
    if plate.notes and layout.notes is not None:
        extras.append(_notes_prims(plate.notes, layout.notes))
    if extras:
        layers.append(
            m.Layer(
                "annotations",
                (("id", "annotations"),),
                tuple(extras),
                tail="\n",
                title="Scale bar, tables, notes",
            )
        )
    desc = " — ".join(t for t in (tb.construction, tb.source) if t)
    return m.Doc(sheet.width, sheet.height, tuple(root_data(plate)), tb.title, desc, tuple(layers))
