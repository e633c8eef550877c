"""The DXF backend: the render model (:mod:`drafting.render.model`) of a plate as a DXF R2013
drawing for CAD, written with ezdxf (imported inside the functions: it costs about 0.3 s).

What the drawing holds
----------------------
- **Model space**: the construction at true size in model units (``$INSUNITS`` the unit the
  scale implies, mm for a plate drawn 1:1 at one unit a mm, cm or m for the nets (:func:`model_unit`);
  ``$MEASUREMENT`` metric). One coordinate system for every view, the sheet's scaled: a point at
  sheet (x, y) mm (y down) is at model (k·x, k·(H − y)) with k = :attr:`Scale.model_per_mm` and H
  the sheet's height, so up is up and the sheet's lower-left corner is the origin; a plate with
  a :attr:`~drafting.sheet.plate.Plate.model_origin` (x₀, y₀) puts that sheet point at the origin
  instead, model (k·(x − x₀), k·(y₀ − y)): the map net's N, so that its model is in ground metres.
- **Paper space**: a layout named after the sheet (``A3 landscape``) of the sheet's size in mm,
  holding the frame and title block (layer ``SHEET``), the scale bar, tables and notes
  (``ANNOTATIONS``), and one viewport (``VIEWPORT``) showing the model space at the plate's
  scale, so that the layout prints like the SVG.
- **Layers** per step and line class, ``S05-CONSTRUCTION``, and per step for its labels and
  step numbers, ``S05-LABELS``; nothing is on layer ``0``. A layer carries its class's style
  from the ISO 128 table (:mod:`drafting.render.style`): true colour (and the nearest ACI
  colour), lineweight (extra wide, wide and thin: 0.70, 0.50 and 0.25 mm for a 0.5 mm plate),
  linetype (``Continuous``; ezdxf's standard ``DASHED`` for hidden lines, ``DASHDOT`` for axes,
  ``DOT`` for auxiliary lines). Entities
  take colour, lineweight and linetype ``BYLAYER``; points' crosses and rings and label leaders
  keep their own (thin) lineweight, as in the SVG.
- **Linetype scale** per entity: ezdxf's metric ``DASHED`` has a 1.27 mm dash, so a hidden line of
  weight d gets ``ltscale`` = 12 d / 1.27 · k (ISO 128: dash 12 d), the axes' ``DASHDOT`` (a
  2.54 mm dash) 24 d / 2.54 · k, the auxiliary lines' ``DOT`` (a 0.508 mm period) 4.1 d / 0.508 · k;
  ``$LTSCALE`` = 1 and ``$PSLTSCALE`` = 0, so the dashes have
  their ISO length on paper both in model space and through the viewport.
- **Labels** are TEXT in characters LibreCAD's fonts have (:func:`dxf_text`: subscripts on the
  line, primes as ``'`` ``"``, U+2212 as ``-``) in the text style ``ISO3098`` (LibreCAD draws it
  with its ``iso3098`` font, which has the Greek letters; other readers with the style's font,
  DejaVu Sans), at the labels' cap height, centred where
  :mod:`drafting.sheet.labels` placed them. The sheet's lettering is TEXT in paper space; free
  text set in outlines (a name in Arabic, :mod:`drafting.sheet.freetext`) is solid HATCH
  entities (each glyph's outline and its holes, curves flattened to 0.01 mm) with XDATA
  ``MONGE``: ``freetext`` and the text.
- **Points** are a cross (and a ring for a result) as on the sheet, plus a POINT entity at the
  exact position; every labelled element's entities carry XDATA ``MONGE``: the element's id and
  label, so a CAD user (and a test) finds ``O″`` by name.
- **Deterministic**: ezdxf's fixed metadata (no creation time, constant GUIDs), entities in the
  render model's order: the same plate gives the same bytes.
"""

from __future__ import annotations

import io
import math
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any

from drafting.render import model as m
from drafting.render.style import POINT_CROSS, RESULT_RING, rgb
from drafting.sheet import Box, Group, Lettering, Prim, Stroke, lettering
from drafting.sheet.paper import FilledPath
from drafting.sheet.plate import Plate

if TYPE_CHECKING:
    from ezdxf.colors import RGB
    from ezdxf.document import Drawing
    from ezdxf.layouts import BaseLayout

__all__ = ["APPID", "FONT", "STYLE", "backend", "dxf_document", "layer_name", "write_dxf"]

APPID = "MONGE"  #: XDATA application id: (element id, label) of labelled elements
#: the text style of labels and lettering: LibreCAD draws a style by the name of its own font
#: (``iso3098.lff``, ISO 3098 lettering with Greek), other readers by :data:`FONT`
STYLE = "ISO3098"
FONT = "DejaVuSans.ttf"
#: per line class: ezdxf's metric standard linetype (pattern × 2.54), the ISO 128 length (in
#: line widths d) of its first dash (DOT: of its period), and that length in the linetype, mm
LINETYPES = {
    "hidden": ("DASHED", 12.0, 1.27),
    "axis": ("DASHDOT", 24.0, 2.54),
    "fold": ("DIVIDE", 24.0, 2.54),
    "auxiliary": ("DOT", 4.1, 0.508),
}


def layer_name(step: int, what: str) -> str:
    """``S05-CONSTRUCTION``: the layer of step 5's construction lines (``what`` a line class or
    ``"labels"``)."""
    return f"S{step:02d}-{what.upper()}"


def lineweight(mm: float) -> int:
    """The DXF lineweight (1/100 mm) nearest to ``mm``: 0.5 → 50, 0.25 → 25."""
    from ezdxf.lldxf.const import VALID_DXF_LINEWEIGHTS

    return min(VALID_DXF_LINEWEIGHTS, key=lambda w: (abs(w - 100 * mm), w))


#: DXF $INSUNITS codes of the model units a scale can imply (mm per model unit → code)
_INSUNITS = {1.0: 4, 10.0: 5, 1000.0: 6, 25.4: 1, 304.8: 2, 1e6: 7}


def model_unit(text: str, model_per_mm: float) -> int:
    """The DXF ``$INSUNITS`` code of the model unit that a scale implies: a ratio 1 : N drawn at
    ``model_per_mm`` units per mm makes the unit N / ``model_per_mm`` mm (1:1 at 0.1 units per mm:
    cm; 1:10000 at 10 per mm: m). 0 (unitless) when the ratio cannot be read or names no unit."""
    from drafting.core.errors import UserError
    from drafting.sheet import parse_scale

    try:
        ratio = parse_scale(text)
    except UserError:
        return 0
    if ratio is None or model_per_mm <= 0:
        return 0
    unit = ratio.model_per_mm / model_per_mm
    return next((code for mm, code in _INSUNITS.items() if math.isclose(unit, mm, rel_tol=1e-6)), 0)


def _aci(colour: str) -> int:
    """The ACI colour nearest to ``colour`` (for viewers that ignore true colour)."""
    from ezdxf.colors import aci2rgb

    r, g, b = (round(255 * c) for c in rgb(colour))

    def dist(i: int) -> int:
        c = aci2rgb(i)
        return (c[0] - r) ** 2 + (c[1] - g) ** 2 + (c[2] - b) ** 2

    return min(range(1, 256), key=lambda i: (dist(i), i))


#: characters Monge letters that LibreCAD's ``iso3098`` font lacks (it draws ◆ for them), and
#: what the DXF writes instead; subscripts and superscripts are written on the line
READER_SAFE = {
    "′": "'",
    "″": '"',
    "‴": "'\"",
    "−": "-",
    "–": "-",
    "—": "-",
    "|": "/",
    "·": "×",
    "§": "S",
    "∠": "<",
    "…": "...",
    "⊥": "perp.",
    "∥": "//",
    **dict(
        zip("₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓᵦᵧᵨᵩᵪ", "0123456789+-=()aehijklmnoprstuvxβγρφχ", strict=True)
    ),
    **dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿⁱ", "0123456789+-=()ni", strict=True)),
}


def dxf_text(text: str) -> str:
    """A label's or the sheet's text for DXF TEXT, in characters LibreCAD's fonts have: the
    ``_x`` / ``_{xy}`` markup of :mod:`drafting.sheet.lettering` written on the line (``h_ρ`` → ``hρ``),
    primes as ``'`` and ``"``, U+2212 as ``-`` (:data:`READER_SAFE`); Greek, ° and ± stay. The
    exact label is in the entity's XDATA. (MTEXT's stacking would keep subscripts, but LibreCAD
    draws its codes as text and ezdxf's own viewer draws them wrong.)"""
    flat = "".join(ch for ch, _ in lettering.runs(text))
    return "".join(READER_SAFE.get(ch, ch) for ch in flat)


@contextmanager
def _fixed_metadata() -> Iterator[None]:
    """ezdxf stamps the clock and random GUIDs into the header unless told to write fixed ones."""
    import ezdxf

    before = ezdxf.options.write_fixed_meta_data_for_testing
    ezdxf.options.write_fixed_meta_data_for_testing = True
    try:
        yield
    finally:
        ezdxf.options.write_fixed_meta_data_for_testing = before


class _Writer:
    """Turns render-model nodes into entities of one ezdxf layout, sheet (x, y) → (k·x, k·(H − y))."""

    def __init__(self, doc: Drawing, space: BaseLayout, k: float, height: float, x0: float = 0.0) -> None:
        self.doc = doc
        self.space = space
        self.k = k
        self.height = height  #: the sheet y of the model's origin (the sheet's bottom by default)
        self.x0 = x0  #: the sheet x of the model's origin

    def xy(self, p: m.XY) -> tuple[float, float]:
        return (self.k * (p[0] - self.x0), self.k * (self.height - p[1]))

    def attribs(self, layer: str, meta: m.Meta = (), **extra: Any) -> dict[str, Any]:
        a: dict[str, Any] = {"layer": layer, **extra}
        lt = self.doc.layers.get(layer).dxf.linetype
        for name, dash, unit in LINETYPES.values():
            if lt == name:
                d = self.doc.layers.get(layer).dxf.lineweight / 100
                a["ltscale"] = round(dash * d / unit * self.k, 6)
        return a

    def tag(self, entity: Any, eid: str, meta: m.Meta) -> None:
        label = dict(meta).get("data-label")
        if label:
            entity.set_xdata(APPID, [(1000, eid), (1000, label)])

    # --- drawing primitives ---------------------------------------------------------------

    def line(self, p: m.XY, q: m.XY, layer: str, **extra: Any) -> Any:
        return self.space.add_line(self.xy(p), self.xy(q), dxfattribs=self.attribs(layer, **extra))

    def arc(self, c: m.XY, r: float, start: float, sweep: float, layer: str) -> Any:
        # the model's arcs turn counter-clockwise as seen on the sheet, as DXF's do with y up
        a0, a1 = (start, start + sweep) if sweep >= 0 else (start + sweep, start)
        if abs(sweep) >= 360:
            return self.space.add_circle(self.xy(c), self.k * r, dxfattribs=self.attribs(layer))
        return self.space.add_arc(self.xy(c), self.k * r, a0 % 360, a1 % 360, dxfattribs=self.attribs(layer))

    def poly(self, pts: tuple[m.XY, ...], closed: bool, layer: str) -> Any:
        return self.space.add_lwpolyline(
            [self.xy(p) for p in pts], close=closed, dxfattribs=self.attribs(layer)
        )

    def solid(self, tri: tuple[m.XY, m.XY, m.XY], layer: str) -> Any:
        a, b, c = (self.xy(p) for p in tri)
        return self.space.add_solid([a, b, c, c], dxfattribs=self.attribs(layer))

    def text(self, text: str, at: m.XY, height: float, align: str, layer: str) -> Any:
        from ezdxf.enums import TextEntityAlignment

        t = self.space.add_text(
            dxf_text(text), height=self.k * height, dxfattribs=self.attribs(layer, style=STYLE)
        )
        t.set_placement(self.xy(at), align=TextEntityAlignment[align])
        return t

    # --- render-model nodes ------------------------------------------------------------------

    def node(self, n: object, layer: str) -> None:
        if isinstance(n, m.Mark):
            self.mark(n, layer)
        elif isinstance(n, m.Line):
            self.tag(self.line(n.p, n.q, layer), n.id, n.meta)
        elif isinstance(n, m.Circle):
            e = self.space.add_circle(self.xy(n.center), self.k * n.r, dxfattribs=self.attribs(layer))
            self.tag(e, n.id, n.meta)
        elif isinstance(n, m.Arc):
            self.tag(self.arc(n.center, n.r, n.start, n.sweep, layer), n.id, n.meta)
        elif isinstance(n, m.Ellipse):
            self.ellipse(n, layer)
        elif isinstance(n, m.Poly):
            self.polygon(n, layer)
        elif isinstance(n, m.Reading):
            body = n.body
            if isinstance(body, m.Line):
                e = self.line(body.p, body.q, layer)
            elif isinstance(body, m.Arc):
                e = self.arc(body.center, body.r, body.start, body.sweep, layer)
            else:
                e = self.poly(body.points, body.closed, layer)
            self.tag(e, n.id, n.meta)
            for head in n.heads:
                self.solid(head, layer)
        elif isinstance(n, m.Merged):
            for p, q in n.segments:
                self.line(p, q, layer)
        elif isinstance(n, m.Label):
            self.label(n, layer)
        elif isinstance(n, m.Marker):
            w = lineweight(n.width)
            self.space.add_circle(
                self.xy((n.x, n.y)), self.k * n.r, dxfattribs=self.attribs(layer, lineweight=w)
            )
            if n.leader:
                self.line(n.leader[0], n.leader[1], layer, lineweight=w)
            self.text(str(n.step), (n.x, n.y), 3.5, "MIDDLE_CENTER", layer)
        else:
            raise TypeError(f"the DXF writer cannot draw a {type(n).__name__} in layer {layer}")

    def mark(self, n: m.Mark, layer: str) -> None:
        w = lineweight(n.width)
        c = POINT_CROSS
        self.line((n.x - c, n.y), (n.x + c, n.y), layer, lineweight=w)
        self.line((n.x, n.y - c), (n.x, n.y + c), layer, lineweight=w)
        if n.ring:
            self.space.add_circle(
                self.xy((n.x, n.y)), self.k * RESULT_RING, dxfattribs=self.attribs(layer, lineweight=w)
            )
        point = self.space.add_point(self.xy((n.x, n.y)), dxfattribs=self.attribs(layer))
        self.tag(point, n.id, n.meta)

    def ellipse(self, n: m.Ellipse, layer: str) -> None:
        rx, ry, ang = n.rx, n.ry, n.angle
        if ry > rx:  # DXF wants the major axis and a ratio ≤ 1
            rx, ry, ang = ry, rx, ang + 90.0
        t = math.radians(ang)  # counter-clockwise on the sheet: counter-clockwise with y up
        major = (self.k * rx * math.cos(t), self.k * rx * math.sin(t), 0.0)
        if rx <= 0:
            return
        e = self.space.add_ellipse(self.xy(n.center), major, ry / rx, dxfattribs=self.attribs(layer))
        self.tag(e, n.id, n.meta)

    def polygon(self, n: m.Poly, layer: str) -> None:
        if n.fill is None:
            self.tag(self.poly(n.points, n.closed, layer), n.id, n.meta)
            return
        hatch = self.space.add_hatch(dxfattribs=self.attribs(layer))
        hatch.set_solid_fill(rgb=_rgb(n.fill), style=0)
        hatch.paths.add_polyline_path([self.xy(p) for p in n.points], is_closed=True)
        self.tag(hatch, n.id, n.meta)

    def label(self, n: m.Label, layer: str) -> None:
        if n.leader:
            self.line(n.leader[0], n.leader[1], layer, lineweight=lineweight(n.leader_width))
        # XDATA: the labelled element's id (the label's ``data-for``) and the text
        text = self.text(n.text, (n.x, n.y), n.height, "MIDDLE_CENTER", layer)
        self.tag(text, n.for_id, (("data-label", n.text),))

    # --- sheet furniture (paper space) -----------------------------------------------------------

    def prim(self, p: Prim, layer: str) -> None:
        if isinstance(p, Group):
            for q in p.items:
                self.prim(q, layer)
        elif isinstance(p, Stroke):
            extra: dict[str, Any] = {"lineweight": lineweight(p.width)}
            if p.dash:
                extra["linetype"] = "DASHED"
                extra["ltscale"] = round(p.dash[0] / 1.27, 6)
            self.space.add_lwpolyline(
                [self.xy(q) for q in p.points], close=p.closed, dxfattribs=self.attribs(layer, **extra)
            )
        elif isinstance(p, Box):
            corners = [(p.x, p.y), (p.x + p.w, p.y), (p.x + p.w, p.y + p.h), (p.x, p.y + p.h)]
            if p.fill:
                hatch = self.space.add_hatch(color=7, dxfattribs=self.attribs(layer))
                hatch.set_solid_fill(color=7, style=0, rgb=_rgb("#000000"))
                hatch.paths.add_polyline_path([self.xy(q) for q in corners], is_closed=True)
            if p.stroke_width > 0:
                self.space.add_lwpolyline(
                    [self.xy(q) for q in corners],
                    close=True,
                    dxfattribs=self.attribs(layer, lineweight=lineweight(p.stroke_width)),
                )
        elif isinstance(p, Lettering):
            self.lettering(p, layer)
        elif isinstance(p, FilledPath):
            self.filled(p, layer)
        else:  # pragma: no cover - exhaustive
            raise TypeError(f"unknown primitive {p!r}")

    def filled(self, p: FilledPath, layer: str) -> None:
        """A filled outline as solid hatches: ezdxf nests each glyph's holes in its outline."""
        from ezdxf import path

        paths = []
        for contour in p.contours:
            pa = path.Path(self.xy((contour[0][0], contour[0][1])))
            for seg in contour[1:]:
                if len(seg) == 2:
                    pa.line_to(self.xy((seg[0], seg[1])))
                else:
                    pa.curve4_to(
                        self.xy((seg[4], seg[5])), self.xy((seg[0], seg[1])), self.xy((seg[2], seg[3]))
                    )
            pa.close()
            paths.append(pa)
        attribs = self.attribs(layer, color=7)
        for hatch in path.to_hatches(paths, edge_path=False, distance=0.01 * self.k, dxfattribs=attribs):
            self.space.add_entity(hatch)
            hatch.set_solid_fill(color=7, style=0, rgb=_rgb(p.colour))
            hatch.set_xdata(APPID, [(1000, "freetext"), (1000, p.text)])

    def lettering(self, p: Lettering, layer: str) -> None:
        if not p.text.strip():
            return
        base = {"start": "LEFT", "middle": "CENTER", "end": "RIGHT"}
        if p.anchor in base:
            self.text(p.text, (p.x, p.y), p.height, base[p.anchor], layer)
            return
        # a compass anchor names a point of the ink box: place the text by that point
        _, (bx, by, bw, bh) = lettering.text_path(
            p.text, p.x, p.y, p.height, p.anchor, allow_small=p.allow_small
        )
        v = {"n": "TOP", "s": "BOTTOM"}.get(p.anchor[0], "MIDDLE")
        h = {"w": "LEFT", "e": "RIGHT"}.get(p.anchor[-1], "CENTER")
        x = {"LEFT": bx, "RIGHT": bx + bw}.get(h, bx + bw / 2)
        y = {"TOP": by, "BOTTOM": by + bh}.get(v, by + bh / 2)
        self.text(p.text, (x, y), p.height, f"{v}_{h}", layer)


def _rgb(colour: str) -> RGB:
    from ezdxf.colors import RGB

    r, g, b = (round(255 * c) for c in rgb(colour))
    return RGB(r, g, b)


def _new_layer(doc: Drawing, name: str, colour: str, width: float, linetype: str = "Continuous") -> None:
    if name in doc.layers:
        return
    layer = doc.layers.add(name, color=_aci(colour), linetype=linetype, lineweight=lineweight(width))
    layer.rgb = _rgb(colour)


def _doc_of(plate: Plate, cache: dict[str, Any] | None) -> tuple[m.Doc, float, str]:
    """The render-model document of ``plate`` (a figure's cropped one), its model units per mm
    and its scale's text."""
    from drafting.render.html import document

    doc, scale = document(plate, cache)
    return doc, scale.model_per_mm, scale.text


def dxf_document(plate: Plate, cache: dict[str, Any] | None = None) -> Drawing:
    """The plate as an ezdxf drawing (see the module docstring); write it with :func:`write_dxf`.
    ``cache`` shares the layout with the other backends of a build."""
    with _fixed_metadata():
        return _build(plate, cache)


def _build(plate: Plate, cache: dict[str, Any] | None) -> Drawing:
    import ezdxf

    doc_m, k, scale_text = _doc_of(plate, cache)
    doc = ezdxf.new("R2013", setup=True, units=4)  # setup: the standard linetypes and text styles
    doc.header["$INSUNITS"] = model_unit(scale_text, k)
    doc.header["$MEASUREMENT"] = 1
    doc.header["$LTSCALE"] = 1.0
    doc.header["$PSLTSCALE"] = 0
    doc.header["$LWDISPLAY"] = 1
    doc.appids.add(APPID)
    doc.styles.add(STYLE, font=FONT)
    doc.header["$TEXTSTYLE"] = STYLE
    lw = plate.line_width
    thin = lw / 2
    msp = doc.modelspace()
    # the model's origin: the sheet's lower-left corner, or the plate's (a map's N: ground units)
    x0, y0 = (0.0, doc_m.height) if plate.model_origin is None else plate.model_origin
    model = _Writer(doc, msp, k, y0, x0)
    paper_name = f"{plate.sheet.size} {plate.sheet.orientation}" if plate.figure is None else "Figure"
    doc.layouts.rename("Layout1", paper_name)
    psp = doc.paperspace(paper_name)
    psp.page_setup(size=(doc_m.width, doc_m.height), margins=(0, 0, 0, 0), units="mm")
    paper = _Writer(doc, psp, 1.0, doc_m.height)
    for layer in doc_m.layers:
        if layer.kind == "step":
            for sub in layer.items:
                assert isinstance(sub, m.Layer) and sub.step is not None
                _step_sublayer(doc, model, sub, thin)
        elif layer.kind in ("detail", "detail-mark"):
            _detail_layer(doc, model, paper, layer, thin)
        else:
            name = {"sheet": "SHEET"}.get(layer.kind, "ANNOTATIONS")
            _new_layer(doc, name, "#000000", thin)
            for item in layer.items:
                paper.prim(item, name)  # type: ignore[arg-type]
    _new_layer(doc, "VIEWPORT", "#808080", thin)
    vp = psp.add_viewport(
        center=(doc_m.width / 2, doc_m.height / 2),
        size=(doc_m.width, doc_m.height),
        view_center_point=(k * (doc_m.width / 2 - x0), k * (y0 - doc_m.height / 2)),
        view_height=k * doc_m.height,
        dxfattribs={"layer": "VIEWPORT"},
    )
    vp.dxf.flags = vp.dxf.flags | 16384  # locked: the scale cannot be changed by accident
    doc.layers.get("VIEWPORT").dxf.plot = 0
    lo, hi = model.xy((0.0, doc_m.height)), model.xy((doc_m.width, 0.0))
    msp.reset_extents((lo[0], lo[1], 0.0), (hi[0], hi[1], 0.0))
    psp.reset_extents((0.0, 0.0, 0.0), (doc_m.width, doc_m.height, 0.0))
    # the header's extents and limits, which readers zoom and print to: the sheet (model space: at
    # the plate's scale, about the model's origin); ezdxf leaves $EXTMIN/$EXTMAX at ±1e20 and
    # $LIMMAX at 420 × 297
    doc.header["$EXTMIN"] = (lo[0], lo[1], 0.0)
    doc.header["$EXTMAX"] = (hi[0], hi[1], 0.0)
    doc.header["$LIMMIN"] = (lo[0], lo[1])
    doc.header["$LIMMAX"] = (hi[0], hi[1])
    doc.header["$PEXTMIN"] = (0.0, 0.0, 0.0)
    doc.header["$PEXTMAX"] = (doc_m.width, doc_m.height, 0.0)
    doc.header["$PLIMMIN"] = (0.0, 0.0)
    doc.header["$PLIMMAX"] = (doc_m.width, doc_m.height)
    doc.set_modelspace_vport(height=k * doc_m.height, center=((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2))
    return doc


def _step_sublayer(doc: Drawing, w: _Writer, sub: m.Layer, thin: float) -> None:
    assert sub.step is not None
    what = sub.cls if sub.kind == "class" and sub.cls else "labels"
    name = layer_name(sub.step, what)
    colour = sub.style.colour or "#000000"
    width = sub.style.width if sub.style.width is not None else thin
    linetype = LINETYPES[what][0] if what in LINETYPES else "Continuous"
    _new_layer(doc, name, colour, width, linetype)
    for n in sub.items:
        w.node(n, name)


def _detail_layer(doc: Drawing, model: _Writer, paper: _Writer, layer: m.Layer, thin: float) -> None:
    """A detail view or its mark: its enlarged line work in model space (where the sheet puts it:
    the model space is the sheet at the plate's scale), its caption in paper space."""
    name = (
        "DETAIL_MARKS"
        if layer.kind == "detail-mark"
        else f"DETAIL_{dict(layer.attrs).get('data-detail', '')}"
    )
    _new_layer(doc, name, "#000000", thin)
    subs = [n for n in layer.items if isinstance(n, m.Layer)] or [layer]
    for sub in subs:
        for n in sub.items:
            if isinstance(n, m.Layer):
                continue
            if isinstance(
                n,
                (m.Mark, m.Line, m.Circle, m.Arc, m.Ellipse, m.Poly, m.Reading, m.Merged, m.Label, m.Marker),
            ):
                model.node(n, name)
            else:
                paper.prim(n, name)  # type: ignore[arg-type]


def write_dxf(doc: Drawing) -> str:
    """The drawing as DXF text (UTF-8 for R2013), with ezdxf's fixed metadata."""
    out = io.StringIO()
    # ezdxf adds its required CLASS records from a set, in an order that follows the hash seed:
    # add them now, in a fixed order, so that the same plate gives the same bytes in any process
    doc.classes.add_required_classes(doc.dxfversion)
    ordered = sorted(doc.classes.classes.items(), key=lambda kv: tuple(str(k) for k in kv[0]))
    doc.classes.classes.clear()
    doc.classes.classes.update(ordered)
    with _fixed_metadata():
        doc.write(out)
    return out.getvalue()


def backend(
    plate: Plate,
    stem: str,
    *,
    dpi: float = 150,
    series: bool = False,
    cache: dict[str, Any] | None = None,
) -> dict[str, bytes | str]:
    """``STEM.dxf``: the whole plate (a step series is one drawing: its steps are layers)."""
    _ = dpi, series
    return {f"{stem}.dxf": write_dxf(dxf_document(plate, cache))}
