"""The SVG writer: a :class:`~drafting.plate.Plate` to an SVG document, at true scale in mm.

Plain string formatting, not svgwrite: the document is a fixed, small vocabulary (``g``,
``line``, ``path``, ``circle``, ``ellipse``, ``polyline``, ``rect``), so building it from
f-strings is about ten times faster than svgwrite (20,000 lines: 18 ms against 226 ms with its
default validation, measured here), it is linear in the number of elements (this writer, ids,
groups and all: about 2.5 µs an element, 50 ms for 20,000 segments), and every byte is under our
control: coordinates rounded to 0.001 mm, ids from :attr:`Element.id` (never svgwrite's
process-wide counter), attributes in a fixed order, no timestamp. svgwrite stays a dependency
of the project for other tools; this module does not import it, nor cairosvg.

What the document holds
-----------------------
- The root: ``width``/``height`` in mm, ``viewBox`` in mm (one user unit = 1 mm), ``data-scale``
  (e.g. ``1:5``), per view ``data-view-NAME-origin="x,y"``, ``data-view-NAME-axes="Y:+x,Z:-y"``
  and ``data-view-NAME-ground-line-y``; a ``<title>`` and ``<desc>``.
- An Inkscape layer per step (``inkscape:groupmode="layer"``, ``inkscape:label="Step 3 — …"``),
  with a sub-layer per line class and one for the step's labels; a layer for the sheet (frame,
  title block), one for the scale bar, tables and notes.
- Line work per ISO 128: two weights in a 2:1 ratio (:attr:`Plate.line_width`, thin half of
  it); given and result lines wide, construction, recall, auxiliary, reference and dimension
  lines thin; hidden lines thin dashed (dash 12d, gap 3d), axes thin long-dash–dot (24d, 3d, dot, 3d),
  the dash lengths corrected for the round caps. Greyscale: given black, result a mid-dark blue
  (about 70 % grey: wide and dark, yet lighter than the given lines; result points are ringed),
  construction dark grey and thin; the highlighted step dark red (about 78 % grey).
- A point is a small cross; a result point also gets a small ring. A labelled point carries
  ``data-label``, ``data-x``, ``data-y`` (sheet mm). ``DIMENSION`` elements are drawn as
  readings: a segment with arrowheads at both ends, an arc (an angle arc) with arrowheads at both
  ends, an open polyline (a leader) with an arrowhead at its last point. A polyline element with
  a ``fill`` (:attr:`Element.fill`) is a filled area without stroke (``class="fill"``).
- Lettering is paths (no ``<text>``) from :mod:`drafting.lettering`, searchable through
  ``aria-label`` and a ``<title>`` child. Each label is a ``<g class="label">`` with
  ``data-text`` and ``data-bbox="x,y,w,h"`` (sheet mm).
- No external references, no scripts; user text is XML-escaped.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from drafting import __version__, lettering
from drafting.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment
from drafting.labels import (
    LabelRequest,
    Obstacles,
    PlacedLabel,
    clip_line,
    place_labels,
    request_for,
    shape_coords,
)
from drafting.plate import Plate, Table
from drafting.sheet import (
    Box,
    Group,
    Lettering,
    Prim,
    Rect,
    Sheet,
    Stroke,
    frame,
    scale_bar,
    scale_bar_extent,
    title_block,
    title_block_rect,
)
from drafting.steps import Element, LineClass, Step

SVG_NS = "http://www.w3.org/2000/svg"
INKSCAPE_NS = "http://www.inkscape.org/namespaces/inkscape"

_ORDER = (
    "reference",
    "axis",
    "recall",
    "construction",
    "auxiliary",
    "hidden",
    "dimension",
    "given",
    "result",
)
#: Draw order of the line classes inside a step (wide lines last, on top); a class this module
#: does not know is drawn thin, after the thin ones it knows.
CLASS_ORDER = tuple(
    sorted(LineClass, key=lambda c: (_ORDER.index(c.value) if c.value in _ORDER else 6.5, c.value))
)
WIDE_CLASSES = frozenset({LineClass.GIVEN, LineClass.RESULT})
_COLOURS = {
    "given": "#000000",
    "result": "#1d56c4",
    "construction": "#3c3c3c",
    "recall": "#3c3c3c",
    "auxiliary": "#3c3c3c",
}
COLOURS = {c: _COLOURS.get(c.value, "#000000") for c in LineClass}
HIGHLIGHT = "#b0001e"  #: the newest step of a series: dark red, printing about 78 % grey
LABEL_COLOUR = "#000000"
ARROW_LENGTH = 3.0  #: mm, ISO 129 closed filled arrowhead
ARROW_HALF_ANGLE = 15.0  #: degrees
RESULT_RING = 1.3  #: mm, radius of the ring around a result point


def weight(cls: LineClass, line_width: float = 0.5) -> float:
    """The stroke width (mm) of a line class: wide, or thin = half of wide."""
    return line_width if cls in WIDE_CLASSES else line_width / 2


def dash_array(cls: LineClass, line_width: float = 0.5) -> tuple[float, ...]:
    """The ISO 128 dash pattern of a class, scaled to its weight d and corrected for round caps."""
    d = weight(cls, line_width)
    if cls is LineClass.HIDDEN:
        return (12 * d - d, 3 * d + d)
    if cls is LineClass.AXIS:
        # the dot: a dash of 0.1 d, drawn as a round dot by its caps (renderers drop 0-length dashes)
        return (24 * d - d, 3 * d + d, 0.1 * d, 3 * d + d)
    return ()


# --- formatting ----------------------------------------------------------------------------

_BAD_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")


def esc(text: str) -> str:
    """``text`` escaped for XML character data and attribute values (double-quoted)."""
    text = _BAD_XML.sub("\ufffd", text)
    return (
        text.replace("&", "&amp;")
        .replace("<", "&lt;")
        .replace(">", "&gt;")
        .replace('"', "&quot;")
        .replace("\n", "&#10;")
        .replace("\r", "&#13;")
        .replace("\t", "&#9;")
    )


def num(v: float) -> str:
    """A coordinate: rounded to 0.001 mm, trailing zeros dropped."""
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def _nums(vs: Iterable[float]) -> str:
    return " ".join(num(v) for v in vs)


_ID_BAD = re.compile(r"[^A-Za-z0-9_.-]")


class _Ids:
    """Stable, unique XML ids for one document."""

    def __init__(self) -> None:
        self.seen: dict[str, int] = {}

    def __call__(self, raw: str, prefix: str = "e-") -> str:
        base = prefix + _ID_BAD.sub("_", raw)
        n = self.seen.get(base, 0)
        self.seen[base] = n + 1
        return base if n == 0 else f"{base}-{n + 1}"


def _name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_-]", "-", name) or "view"


# --- layout: labels, tables, notes ---------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Layout:
    """Positions computed for a plate, shared by every page of a step series."""

    labels: dict[str, PlacedLabel]
    tables: tuple[Rect, ...]
    notes: Rect | None
    keep_out: tuple[Rect, ...]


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
            cols[j] = max(cols[j], lettering.advance(cell, h) + 2 * _PAD)
    w = max(sum(cols), lettering.advance(table.title, 3.5) + 2 * _PAD if table.title else 0.0)
    if cols and sum(cols) < w:
        cols[-1] += w - sum(cols)
    title_h = _TITLE_ROW if table.title else 0.0
    return w, title_h + len(table.rows) * (h + 2 * _PAD), cols


def notes_size(notes: Sequence[str]) -> tuple[float, float]:
    w = max((lettering.advance(n, _NOTE_H) for n in notes), default=0.0)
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


def _centring_keep_out(sheet: Sheet) -> list[Rect]:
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
    r = _MARKER_R + 0.5
    return Rect(x - r, y - r, 2 * r, 2 * r)


_MARKER_R = 3.0


def layout_plate(plate: Plate) -> Layout:
    """Place tables, notes and labels for ``plate`` (all its steps)."""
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
    keep: list[Rect] = [title_block_rect(sheet), *_centring_keep_out(sheet)]
    sb = _scale_bar_rect(plate)
    if sb is not None:
        keep.append(sb)
    keep += [_marker_rect(m.x, m.y) for m in plate.step_numbers]
    polylines: list[list[tuple[float, float]]] = []
    if requests or auto:  # the line work is needed only to keep labels and tables off it
        for e in elements:
            polylines.extend(shape_coords(e.shape, area))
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
    frame_box = sheet.frame.inset(1.0)
    placed = place_labels(requests, obstacles, frame_box) if requests else []
    return Layout({p.id: p for p in placed}, tuple(tables), notes, tuple(keep))


# --- primitives ----------------------------------------------------------------------------


def _lettering_el(
    text: str, x: float, y: float, h: float, anchor: lettering.Anchor, allow_small: bool = False
) -> str:
    d, _ = lettering.text_path(text, x, y, h, anchor, allow_small=allow_small)
    if not d:
        return ""
    t = esc(text)
    return f'<path class="lettering" aria-label="{t}" stroke-width="{num(lettering.stroke_width(h))}" d="{d}"><title>{t}</title></path>'


def _prim(p: Prim, out: list[str], ids: _Ids) -> None:
    if isinstance(p, Group):
        attrs = "".join(f' {k}="{esc(v)}"' for k, v in p.attrs)
        aria = f' aria-label="{esc(p.label)}"' if p.label else ""
        out.append(f'<g id="{ids(p.id, "")}" class="{esc(p.cls)}"{attrs}{aria}>')
        if p.label:
            out.append(f"<title>{esc(p.label)}</title>")
        for q in p.items:
            _prim(q, out, ids)
        out.append("</g>")
    elif isinstance(p, Stroke):
        pts = " ".join(f"{num(x)},{num(y)}" for x, y in p.points)
        dash = f' stroke-dasharray="{_nums(p.dash)}"' if p.dash else ""
        tag = "polygon" if p.closed else "polyline"
        if len(p.points) == 2 and not p.closed:
            (x1, y1), (x2, y2) = p.points
            out.append(
                f'<line x1="{num(x1)}" y1="{num(y1)}" x2="{num(x2)}" y2="{num(y2)}" '
                f'stroke-width="{num(p.width)}"{dash}/>'
            )
        else:
            out.append(f'<{tag} points="{pts}" stroke-width="{num(p.width)}"{dash}/>')
    elif isinstance(p, Box):
        fill = ' fill="#000000"' if p.fill else ""
        stroke = f' stroke-width="{num(p.stroke_width)}"' if p.stroke_width > 0 else ' stroke="none"'
        out.append(
            f'<rect x="{num(p.x)}" y="{num(p.y)}" width="{num(p.w)}" height="{num(p.h)}"{fill}{stroke}/>'
        )
    elif isinstance(p, Lettering):
        s = _lettering_el(p.text, p.x, p.y, p.height, p.anchor, p.allow_small)
        if s:
            out.append(s)
    else:  # pragma: no cover - exhaustive
        raise TypeError(f"unknown primitive {p!r}")


# --- elements ------------------------------------------------------------------------------


def arrowhead(tip: tuple[float, float], toward: tuple[float, float], length: float = ARROW_LENGTH) -> str:
    """Path data of a closed arrowhead at ``tip``, pointing from ``toward`` to ``tip``."""
    dx, dy = tip[0] - toward[0], tip[1] - toward[1]
    n = math.hypot(dx, dy) or 1.0
    ux, uy = dx / n, dy / n
    w = length * math.tan(math.radians(ARROW_HALF_ANGLE))
    bx, by = tip[0] - length * ux, tip[1] - length * uy
    return (
        f"M{num(tip[0])},{num(tip[1])}L{num(bx - w * uy)},{num(by + w * ux)}"
        f"L{num(bx + w * uy)},{num(by - w * ux)}Z"
    )


def angle_arc_path(center: tuple[float, float], radius: float, start_deg: float, sweep_deg: float) -> str:
    """Path data of an arc (sheet-counter-clockwise for ``sweep_deg`` > 0), split below 180°."""
    n = max(1, math.ceil(abs(sweep_deg) / 179.0))
    cx, cy = center

    def at(a: float) -> tuple[float, float]:
        t = math.radians(a)
        return cx + radius * math.cos(t), cy - radius * math.sin(t)

    x0, y0 = at(start_deg)
    parts = [f"M{num(x0)},{num(y0)}"]
    sweep_flag = 0 if sweep_deg > 0 else 1  # SVG's positive sweep turns clockwise on a y-down page
    for i in range(1, n + 1):
        x, y = at(start_deg + sweep_deg * i / n)
        parts.append(f"A{num(radius)},{num(radius)} 0 0 {sweep_flag} {num(x)},{num(y)}")
    return "".join(parts)


def _point_el(e: Element, p: Point, eid: str, thin: float, attrs: str) -> str:
    m = 1.0
    d = f"M{num(p.x - m)},{num(p.y)}h{num(2 * m)}M{num(p.x)},{num(p.y - m)}v{num(2 * m)}"
    if e.cls is LineClass.RESULT:
        r = RESULT_RING
        d += f"M{num(p.x + r)},{num(p.y)}A{num(r)},{num(r)} 0 1 0 {num(p.x - r)},{num(p.y)}A{num(r)},{num(r)} 0 1 0 {num(p.x + r)},{num(p.y)}"
    return f'<path id="{eid}" class="point"{attrs} stroke-width="{num(thin)}" d="{d}"/>'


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


def _element_el(e: Element, eid: str, area: Rect, thin: float, colour: str) -> str:
    """One element as SVG (ids and data attributes included)."""
    s = e.shape
    attrs = ""
    if e.label:
        attrs = f' data-label="{esc(e.label)}"'
        if isinstance(s, Point):
            attrs += f' data-x="{num(s.x)}" data-y="{num(s.y)}"'
    if isinstance(s, Point):
        return _point_el(e, s, eid, thin, attrs)
    dim = e.cls is LineClass.DIMENSION
    if isinstance(s, (Line, Ray)):
        seg = clip_line(s, area)
        if seg is None:
            return ""
        s = seg
    if isinstance(s, Segment):
        x1, y1, x2, y2 = s.p.x, s.p.y, s.q.x, s.q.y
        coords = f'x1="{x1:.3f}" y1="{y1:.3f}" x2="{x2:.3f}" y2="{y2:.3f}"'
        if dim and s.length > 0:
            al = min(ARROW_LENGTH, s.length / 3)
            heads = arrowhead((x1, y1), (x2, y2), al) + arrowhead((x2, y2), (x1, y1), al)
            return (
                f'<g id="{eid}"{attrs} class="reading"><line {coords}/>'
                f'<path class="arrowhead" fill="{colour}" stroke="none" d="{heads}"/></g>'
            )
        return f'<line id="{eid}"{attrs} {coords}/>'
    if isinstance(s, Circle):
        return (
            f'<circle id="{eid}"{attrs} cx="{num(s.center.x)}" cy="{num(s.center.y)}" r="{num(s.radius)}"/>'
        )
    if isinstance(s, Arc):
        d = angle_arc_path((s.center.x, s.center.y), s.radius, s.start_deg, s.sweep_deg)
        if dim and s.sweep_deg != 0:
            pts = shape_coords(s, area)[0]
            al = min(ARROW_LENGTH, s.radius * math.radians(abs(s.sweep_deg)) / 3)
            heads = arrowhead(pts[0], pts[1], al) + arrowhead(pts[-1], pts[-2], al)
            return (
                f'<g id="{eid}"{attrs} class="reading"><path d="{d}"/>'
                f'<path class="arrowhead" fill="{colour}" stroke="none" d="{heads}"/></g>'
            )
        return f'<path id="{eid}"{attrs} d="{d}"/>'
    if isinstance(s, Ellipse):
        a, b, ang = s.axes()
        rot = (
            f' transform="rotate({-ang:.4f} {num(s.center.x)} {num(s.center.y)})"' if abs(ang) > 1e-9 else ""
        )
        return (
            f'<ellipse id="{eid}"{attrs} cx="{num(s.center.x)}" cy="{num(s.center.y)}" '
            f'rx="{num(a)}" ry="{num(b)}"{rot}/>'
        )
    if isinstance(s, Polyline):
        chain = " ".join(f"{num(p.x)},{num(p.y)}" for p in s.points)
        if e.fill is not None:  # a shaded area (e.g. a plane's light grey): filled, not stroked
            return f'<polygon id="{eid}"{attrs} class="fill" points="{chain}" fill="{esc(e.fill)}" stroke="none"/>'
        if s.closed:
            return f'<polygon id="{eid}"{attrs} points="{chain}"/>'
        if dim:
            last, before = s.points[-1], s.points[-2]
            head = arrowhead((last.x, last.y), (before.x, before.y))
            return (
                f'<g id="{eid}"{attrs} class="reading"><polyline points="{chain}"/>'
                f'<path class="arrowhead" fill="{colour}" stroke="none" d="{head}"/></g>'
            )
        return f'<polyline id="{eid}"{attrs} points="{chain}"/>'
    raise TypeError(f"cannot draw a {type(s).__name__}")


def _label_el(lab: PlacedLabel, lid: str, colour: str) -> str:
    d, bbox = lettering.text_path(lab.text, lab.x, lab.y, lab.height, "c")
    t = esc(lab.text)
    bb = ",".join(num(v) for v in bbox)
    leader = ""
    if lab.leader:
        (x1, y1), (x2, y2) = lab.leader
        w = num(lettering.stroke_width(lab.height) if lab.height < 5 else 0.25)
        leader = f'<line class="leader" x1="{num(x1)}" y1="{num(y1)}" x2="{num(x2)}" y2="{num(y2)}" stroke-width="{w}"/>'
    return (
        f'<g id="{lid}" class="label" data-for="{esc(lab.id)}" data-text="{t}" data-bbox="{bb}" '
        f'aria-label="{t}" stroke="{colour}" stroke-width="{num(lettering.stroke_width(lab.height))}">'
        f'<title>{t}</title>{leader}<path d="{d}"/></g>'
    )


def _short(text: str, n: int = 60) -> str:
    text = " ".join(text.split())
    return text if len(text) <= n else text[: n - 1].rstrip() + "…"


def _step_layer(
    step: Step, plate: Plate, layout: Layout, ids: _Ids, out: list[str], highlighted: bool, merge: bool
) -> None:
    area = plate.area
    lw = plate.line_width
    thin = lw / 2
    sid = ids(str(step.number), "step-")
    title = f"Step {step.number} — {_short(step.text)}" if step.text else f"Step {step.number}"
    hl = ' data-highlight="true"' if highlighted else ""
    out.append(
        f'<g id="{sid}" class="step" data-step="{step.number}"{hl} '
        f'inkscape:groupmode="layer" inkscape:label="{esc(title)}">'
    )
    by_class: dict[LineClass, list[Element]] = {}
    for e in step.elements:
        by_class.setdefault(e.cls, []).append(e)
    for cls in CLASS_ORDER:
        els = by_class.get(cls)
        if not els:
            continue
        colour = HIGHLIGHT if highlighted else COLOURS[cls]
        dash = dash_array(cls, lw)
        dash_attr = f' stroke-dasharray="{_nums(dash)}"' if dash else ""
        out.append(
            f'<g id="{sid}-{cls.value}" class="{cls.value}" inkscape:groupmode="layer" '
            f'inkscape:label="Step {step.number} · {cls.value}" stroke="{colour}" '
            f'stroke-width="{num(weight(cls, lw))}"{dash_attr}>'
        )
        merged: list[str] = []
        for e in els:
            if merge and type(e.shape) is Segment and not e.label and cls is not LineClass.DIMENSION:
                p, q = e.shape.p, e.shape.q
                merged.append(f"M{p.x:.3f},{p.y:.3f}L{q.x:.3f},{q.y:.3f}")
                continue
            s = _element_el(e, ids(e.id), area, thin, colour)
            if s:
                out.append(s)
        if merged:
            out.append(f'<path id="{sid}-{cls.value}-segments" class="merged" d="{"".join(merged)}"/>')
        out.append("</g>")
    labs = [layout.labels[e.id] for e in step.elements if e.label and e.id in layout.labels]
    markers = [m for m in plate.step_numbers if m.step == step.number]
    if labs or markers:
        colour = HIGHLIGHT if highlighted else LABEL_COLOUR
        out.append(
            f'<g id="{sid}-labels" class="labels" inkscape:groupmode="layer" '
            f'inkscape:label="Step {step.number} · labels" stroke="{colour}">'
        )
        for lab in labs:
            out.append(_label_el(lab, ids(lab.id, "label-"), colour))
        for k, m in enumerate(markers):
            mid = ids(f"{step.number}-{k + 1}", "step-number-")
            out.append(
                f'<g id="{mid}" class="step-number" data-step="{step.number}" aria-label="Step {step.number}">'
                f'<circle cx="{num(m.x)}" cy="{num(m.y)}" r="{num(_MARKER_R)}" stroke-width="{num(thin)}"/>'
                f"{_lettering_el(str(step.number), m.x, m.y, 3.5, 'c')}</g>"
            )
        out.append("</g>")
    out.append("</g>")


def _table_prims(table: Table, rect: Rect, tid: str) -> Group:
    w, _h, cols = table_size(table)
    x0, y = rect.x, rect.y
    items: list[Prim] = []
    th = table.height
    if table.title:
        items.append(Lettering(table.title, x0 + _PAD, y + _PAD + 3.5, 3.5))
        y += _TITLE_ROW
    top = y
    rh = th + 2 * _PAD
    for i, row in enumerate(table.rows):
        x = x0
        for j, cell in enumerate(row):
            items.append(Lettering(cell, x + _PAD, y + _PAD + th, th))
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
        items.append(Lettering(n, rect.x, y, _NOTE_H))
        y += _line_h(_NOTE_H)
    return Group("notes", "notes", tuple(items), label="Notes")


def open_document(root: list[str], title: str, desc: str) -> list[str]:
    """The XML declaration, the ``<svg>`` start tag (``root`` attributes and the drawing
    defaults: no fill, black round-capped strokes, the title as ``aria-label``), ``<title>`` and
    ``<desc>`` (the title when ``desc`` is empty): the opening shared by plates and figures."""
    attrs = [
        *root,
        'fill="none"',
        'stroke="#000000"',
        'stroke-linecap="round"',
        'stroke-linejoin="round"',
        'role="img"',
        f'aria-label="{esc(title)}"',
    ]
    return [
        '<?xml version="1.0" encoding="UTF-8" standalone="no"?>\n',
        f"<svg {' '.join(attrs)}>\n",
        f"<title>{esc(title)}</title>\n",
        f"<desc>{esc(desc or title)}</desc>\n",
    ]


def render_svg(plate: Plate, layout: Layout | None = None, *, merge_strokes: bool = False) -> str:
    """The plate as an SVG document (a ``str``); ``layout`` defaults to :func:`layout_plate`.

    ``merge_strokes``: draw the unlabelled segments of each step and line class as one path
    (no per-element id). It looks the same and rasterises far faster with cairosvg (about
    0.1 ms per element otherwise); the PDF and PNG renderers use it.
    """
    if layout is None:
        layout = layout_plate(plate)
    sheet = plate.sheet
    W, H = sheet.width, sheet.height
    ids = _Ids()
    tb = plate.title_block
    root = [
        f'xmlns="{SVG_NS}"',
        f'xmlns:inkscape="{INKSCAPE_NS}"',
        'version="1.1"',
        f'width="{num(W)}mm"',
        f'height="{num(H)}mm"',
        f'viewBox="0 0 {num(W)} {num(H)}"',
        f'data-scale="{esc(plate.scale.text)}"',
        f'data-model-per-mm="{esc(repr(plate.scale.model_per_mm))}"',
        f'data-sheet="{sheet.size}"',
        f'data-orientation="{sheet.orientation}"',
        f'data-line-width="{num(plate.line_width)}"',
        f'data-generator="Monge {__version__}"',
    ]
    if plate.name:
        root.append(f'data-plate="{esc(plate.name)}"')
    if plate.steps:
        root.append(f'data-steps="{",".join(str(s.number) for s in plate.steps)}"')
    if plate.highlight_step is not None:
        root.append(f'data-highlight-step="{plate.highlight_step}"')
    for v in plate.views:
        n = _name(v.name)
        root.append(f'data-view-{n}-origin="{num(v.origin[0])},{num(v.origin[1])}"')
        if v.axes:
            root.append(f'data-view-{n}-axes="{esc(",".join(v.axes))}"')
        if v.ground_line_y is not None:
            root.append(f'data-view-{n}-ground-line-y="{num(v.ground_line_y)}"')
    out = open_document(root, tb.title, " — ".join(t for t in (tb.construction, tb.source) if t))

    out.append('<g id="sheet" inkscape:groupmode="layer" inkscape:label="Sheet">')
    _prim(frame(sheet), out, ids)
    _prim(title_block(sheet, tb, plate.scale.text), out, ids)
    out.append("</g>\n")

    for step in plate.steps:
        _step_layer(step, plate, layout, ids, out, plate.highlight_step == step.number, merge_strokes)
        out.append("\n")

    extras: list[Prim] = []
    if plate.scale_bar is not None:
        extras.append(scale_bar(plate.scale_bar, plate.scale))
    for k, (t, r) in enumerate(zip(plate.tables, layout.tables, strict=True)):
        extras.append(_table_prims(t, r, t.id or f"table-{k + 1}"))
    if plate.notes and layout.notes is not None:
        extras.append(_notes_prims(plate.notes, layout.notes))
    if extras:
        out.append(
            '<g id="annotations" inkscape:groupmode="layer" inkscape:label="Scale bar, tables, notes">'
        )
        for p in extras:
            _prim(p, out, ids)
        out.append("</g>\n")
    out.append("</svg>\n")
    return "".join(out)


def render_series(plate: Plate, *, merge_strokes: bool = False) -> list[str]:
    """One SVG per step prefix: page k shows steps 1..k with step k highlighted.

    Labels, tables and notes are laid out once, for the whole construction, so that nothing
    moves from one page to the next.
    """
    layout = layout_plate(plate)
    return [
        render_svg(plate.prefix(k), layout, merge_strokes=merge_strokes)
        for k in range(1, len(plate.steps) + 1)
    ]
