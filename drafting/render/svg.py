"""The SVG backend: the render model (:mod:`drafting.render.model`) of a plate written as an SVG
document, at true scale in mm.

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
- Line work per ISO 128 (:mod:`drafting.render.style`): wide and thin in a 2:1 ratio
  (:attr:`Plate.line_width`, thin half of it), results extra wide (1.4 × wide); given lines
  wide, construction, recall, auxiliary, reference and dimension lines thin; hidden lines thin
  dashed (dash 12d, gap 3d), axes thin long-dash–dot (24d, 3d, dot, 3d), auxiliary lines thin
  dotted, the dash lengths corrected for the round caps. Greyscale: the classes differ in weight
  or dash; given black, result a mid-dark blue (result points are ringed), construction mid
  grey; the highlighted step dark red, darker than that grey in a black-and-white print.
- A point is a small cross; a result point also gets a small ring. A labelled point carries
  ``data-label``, ``data-x``, ``data-y`` (sheet mm). ``DIMENSION`` elements are drawn as
  readings: a segment with arrowheads at both ends, an arc (an angle arc) with arrowheads at both
  ends, an open polyline (a leader) with an arrowhead at its last point. A polyline element with
  a ``fill`` (:attr:`Element.fill`) is a filled area without stroke (``class="fill"``).
- Lettering is paths (no ``<text>``) from :mod:`drafting.sheet.lettering`, searchable through
  ``aria-label`` and a ``<title>`` child. Each label is a ``<g class="label">`` with
  ``data-text`` and ``data-bbox="x,y,w,h"`` (sheet mm). Free text set in outlines
  (:mod:`drafting.sheet.freetext`: a name in Arabic, a title with ß) is a filled ``<path
  class="freetext">`` with the same ``aria-label`` and ``<title>``.
- No external references, no scripts; user text is XML-escaped.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable

from drafting.render import model as m
from drafting.render.scene import Ids as _Ids
from drafting.render.scene import Placement, layout_plate, scene, step_layer, table_size
from drafting.render.style import (
    ARROW_LENGTH,
    CLASS_ORDER,
    COLOURS,
    HIGHLIGHT,
    LABEL_COLOUR,
    RESULT_RING,
    WIDE_CLASSES,
    dash_array,
    weight,
)
from drafting.sheet import Box, Group, Lettering, Prim, Stroke, lettering
from drafting.sheet.paper import FilledPath
from drafting.sheet.plate import Plate
from drafting.tools.steps import Step

__all__ = [
    "ARROW_LENGTH",
    "CLASS_ORDER",
    "COLOURS",
    "HIGHLIGHT",
    "INKSCAPE_NS",
    "LABEL_COLOUR",
    "SVG_NS",
    "WIDE_CLASSES",
    "Placement",
    "dash_array",
    "emit",
    "esc",
    "filled_path_data",
    "layout_plate",
    "num",
    "open_document",
    "render_series",
    "render_svg",
    "table_size",
    "weight",
]

SVG_NS = "http://www.w3.org/2000/svg"
INKSCAPE_NS = "http://www.inkscape.org/namespaces/inkscape"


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


# --- nodes ---------------------------------------------------------------------------------


def _lettering_el(
    text: str, x: float, y: float, h: float, anchor: lettering.Anchor, allow_small: bool = False
) -> str:
    d, _ = lettering.text_path(text, x, y, h, anchor, allow_small=allow_small)
    if not d:
        return ""
    t = esc(text)
    return f'<path class="lettering" aria-label="{t}" stroke-width="{num(lettering.stroke_width(h))}" d="{d}"><title>{t}</title></path>'


def filled_path_data(p: FilledPath) -> str:
    """The SVG path data of a filled path: ``M`` its start, ``L`` lines, ``C`` cubic curves, ``Z``."""
    parts = []
    for contour in p.contours:
        parts.append(f"M{num(contour[0][0])},{num(contour[0][1])}")
        for seg in contour[1:]:
            if len(seg) == 2:
                parts.append(f"L{num(seg[0])},{num(seg[1])}")
            else:
                parts.append(
                    f"C{num(seg[0])},{num(seg[1])} {num(seg[2])},{num(seg[3])} {num(seg[4])},{num(seg[5])}"
                )
        parts.append("Z")
    return "".join(parts)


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
    elif isinstance(p, FilledPath):
        if p.contours:
            t = esc(p.text)
            out.append(
                f'<path class="freetext" aria-label="{t}" fill="{p.colour}" stroke="none" '
                f'd="{filled_path_data(p)}"><title>{t}</title></path>'
            )
    else:  # pragma: no cover - exhaustive
        raise TypeError(f"unknown primitive {p!r}")


def _heads(heads: Iterable[tuple[m.XY, m.XY, m.XY]]) -> str:
    return "".join(
        f"M{num(t[0])},{num(t[1])}L{num(a[0])},{num(a[1])}L{num(b[0])},{num(b[1])}Z" for t, a, b in heads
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


def _meta(meta: m.Meta) -> str:
    return "".join(f' {k}="{esc(v)}"' for k, v in meta)


def _body(n: m.Line | m.Arc | m.Poly, head: str) -> str:
    """A node's tag without its closing ``/>``: ``head`` holds id and data attributes."""
    if isinstance(n, m.Line):
        (x1, y1), (x2, y2) = n.p, n.q
        return f'<line{head} x1="{x1:.3f}" y1="{y1:.3f}" x2="{x2:.3f}" y2="{y2:.3f}"'
    if isinstance(n, m.Arc):
        return f'<path{head} d="{angle_arc_path(n.center, n.r, n.start, n.sweep)}"'
    chain = " ".join(f"{num(x)},{num(y)}" for x, y in n.points)
    return f'<{"polygon" if n.closed else "polyline"}{head} points="{chain}"'


def _node(n: object, out: list[str], ids: _Ids) -> None:
    if isinstance(n, m.Layer):
        _layer(n, out, ids)
    elif isinstance(n, m.Mark):
        r = RESULT_RING
        d = f"M{num(n.x - 1)},{num(n.y)}h{num(2)}M{num(n.x)},{num(n.y - 1)}v{num(2)}"
        if n.ring:
            d += f"M{num(n.x + r)},{num(n.y)}A{num(r)},{num(r)} 0 1 0 {num(n.x - r)},{num(n.y)}A{num(r)},{num(r)} 0 1 0 {num(n.x + r)},{num(n.y)}"
        out.append(f'<path id="{n.id}" class="point"{_meta(n.meta)} stroke-width="{num(n.width)}" d="{d}"/>')
    elif isinstance(n, m.Line | m.Arc):
        out.append(_body(n, f' id="{n.id}"{_meta(n.meta)}') + "/>")
    elif isinstance(n, m.Poly):
        head = f' id="{n.id}"{_meta(n.meta)}'
        if n.fill is not None:
            chain = " ".join(f"{num(x)},{num(y)}" for x, y in n.points)
            out.append(f'<polygon{head} class="fill" points="{chain}" fill="{esc(n.fill)}" stroke="none"/>')
        else:
            out.append(_body(n, head) + "/>")
    elif isinstance(n, m.Circle):
        out.append(
            f'<circle id="{n.id}"{_meta(n.meta)} cx="{num(n.center[0])}" cy="{num(n.center[1])}" r="{num(n.r)}"/>'
        )
    elif isinstance(n, m.Ellipse):
        cx, cy = n.center
        rot = f' transform="rotate({-n.angle:.4f} {num(cx)} {num(cy)})"' if abs(n.angle) > 1e-9 else ""
        out.append(
            f'<ellipse id="{n.id}"{_meta(n.meta)} cx="{num(cx)}" cy="{num(cy)}" rx="{num(n.rx)}" ry="{num(n.ry)}"{rot}/>'
        )
    elif isinstance(n, m.Reading):
        out.append(
            f'<g id="{n.id}"{_meta(n.meta)} class="reading">{_body(n.body, "")}/>'
            f'<path class="arrowhead" fill="{n.colour}" stroke="none" d="{_heads(n.heads)}"/></g>'
        )
    elif isinstance(n, m.Merged):
        d = "".join(f"M{p[0]:.3f},{p[1]:.3f}L{q[0]:.3f},{q[1]:.3f}" for p, q in n.segments)
        out.append(f'<path id="{n.id}" class="merged" d="{d}"/>')
    elif isinstance(n, m.Label):
        d, _ = lettering.text_path(n.text, n.x, n.y, n.height, "c")
        t = esc(n.text)
        bb = ",".join(num(v) for v in n.bbox)
        leader = ""
        if n.leader:
            (x1, y1), (x2, y2) = n.leader
            leader = f'<line class="leader" x1="{num(x1)}" y1="{num(y1)}" x2="{num(x2)}" y2="{num(y2)}" stroke-width="{num(n.leader_width)}"/>'
        out.append(
            f'<g id="{n.id}" class="label" data-for="{esc(n.for_id)}" data-text="{t}" data-bbox="{bb}" '
            f'aria-label="{t}" stroke="{n.colour}" stroke-width="{num(lettering.stroke_width(n.height))}">'
            f'<title>{t}</title>{leader}<path d="{d}"/></g>'
        )
    elif isinstance(n, m.Marker):
        leader = ""
        if n.leader:
            (x1, y1), (x2, y2) = n.leader
            leader = (
                f'<line class="leader" x1="{num(x1)}" y1="{num(y1)}" x2="{num(x2)}" y2="{num(y2)}" '
                f'stroke-width="{num(n.width)}"/>'
            )
        out.append(
            f'<g id="{n.id}" class="step-number" data-step="{n.step}" aria-label="Step {n.step}">'
            f'<circle cx="{num(n.x)}" cy="{num(n.y)}" r="{num(n.r)}" stroke-width="{num(n.width)}"/>{leader}'
            f"{_lettering_el(str(n.step), n.x, n.y, 3.5, 'c')}</g>"
        )
    else:
        _prim(n, out, ids)  # type: ignore[arg-type]


def _layer(layer: m.Layer, out: list[str], ids: _Ids) -> None:
    attrs = " ".join(f'{k}="{esc(v)}"' for k, v in layer.attrs)
    if layer.title:
        attrs += f' inkscape:groupmode="layer" inkscape:label="{esc(layer.title)}"'
    st = layer.style
    if st.colour is not None:
        attrs += f' stroke="{st.colour}"'
    if st.width is not None:
        attrs += f' stroke-width="{num(st.width)}"'
    if st.dash:
        attrs += f' stroke-dasharray="{_nums(st.dash)}"'
    out.append(f"<g {attrs}>")
    for n in layer.items:
        _node(n, out, ids)
    out.append("</g>" + layer.tail)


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


def emit(doc: m.Doc) -> str:
    """The render-model document as SVG text."""
    root = [
        f'xmlns="{SVG_NS}"',
        f'xmlns:inkscape="{INKSCAPE_NS}"',
        'version="1.1"',
        f'width="{num(doc.width)}mm"',
        f'height="{num(doc.height)}mm"',
        f'viewBox="0 0 {num(doc.width)} {num(doc.height)}"',
        *(f'{k}="{esc(v)}"' for k, v in doc.root),
    ]
    out = open_document(root, doc.title, doc.desc)
    ids = _Ids()
    for layer in doc.layers:
        _layer(layer, out, ids)
    out.append("</svg>\n")
    return "".join(out)


def render_svg(plate: Plate, layout: Placement | None = None, *, merge_strokes: bool = False) -> str:
    """The plate as an SVG document (a ``str``); ``layout`` defaults to :func:`layout_plate`.

    ``merge_strokes``: draw the unlabelled segments of each step and line class as one path
    (no per-element id). It looks the same and rasterises far faster with cairosvg (about
    0.1 ms per element otherwise).
    """
    return emit(scene(plate, layout, merge_strokes=merge_strokes))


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


def _step_layer(
    step: Step, plate: Plate, layout: Placement, ids: _Ids, out: list[str], highlighted: bool, merge: bool
) -> None:
    """One step's layer written into ``out`` (the figures' writer uses it)."""
    _layer(step_layer(step, plate, layout, ids, highlighted, merge), out, ids)
