"""The TikZ backend: the render model (:mod:`drafting.render.model`) as one ``tikzpicture``.

``--format tikz`` writes ``STEM.tikz``, a picture to ``\\input`` in a LaTeX document that loads
``\\usepackage{tikz}`` and nothing else (the file loads no library and no package); ``--format
tex`` writes ``STEM.tex``, a document around it whose page is the sheet (or the figure).

What the picture holds:
- Coordinates in millimetres (``x=1mm, y=1mm``) at the plate's scale, y up from the sheet's
  lower left corner (the model's y runs down: y is written as H − y). Its bounding box is the
  sheet or the figure (``use as bounding box``), so that a ``standalone`` document, or the
  ``--format tex`` one, gives a page of exactly that size. A comment says not to scale it: the
  100 mm scale bar measures 100 mm only at 100 %.
- The line classes as TikZ styles defined at the top (``monge given``, ``monge result``,
  ``monge hidden`` …: ISO 128 widths, dash patterns, colours), made from the one style table
  :mod:`drafting.render.style`; an author restyles them with
  ``\\tikzset{every monge picture/.style={monge result/.append style={draw=red}}}``.
- A ``scope`` per step (a comment with the step's text) and in it one per line class, in the SVG's
  order; the sheet, title block, scale bar and tables as in the SVG.
- Every label, step number, table cell and title-block field as a ``\\node`` with LaTeX text in
  the document's font (:func:`drafting.render.latex.latex`: ``$P_{1}'$``, ``$\\Gamma_{1}$``,
  ``$h_{\\rho}$``), its cap height that of the plate's lettering (style ``monge lettering``,
  Computer Modern's cap height 0.683 em), anchored where the SVG letters it: a label's box
  centred on the centre of the SVG's ink box, a table cell on its base line.

The text depends on nothing but the plate: coordinates rounded to 0.001 mm, a fixed order.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from drafting import __version__
from drafting.render import model as m
from drafting.render.latex import latex
from drafting.render.style import (
    CLASS_ORDER,
    COLOURS,
    HIGHLIGHT,
    LABEL_COLOUR,
    RESULT_RING,
    dash_array,
    weight,
)
from drafting.sheet import Box, Group, Lettering, Stroke
from drafting.sheet.plate import Plate

__all__ = ["backend", "colour_name", "document", "picture", "tex_backend"]

#: Computer Modern's cap height (of ``H``) in em: a node's font size for a cap height h is h / this
CAP_HEIGHT_EM = 0.683
_PT_PER_MM = 72.27 / 25.4
_ANCHORS = {
    "start": "base west",
    "middle": "base",
    "end": "base east",
    "nw": "north west",
    "n": "north",
    "ne": "north east",
    "w": "west",
    "c": "center",
    "e": "east",
    "sw": "south west",
    "s": "south",
    "se": "south east",
}
#: the named colours of the style table; any other colour is written as xcolor's rgb expression
_NAMED = {
    "monge-label": LABEL_COLOUR,
    "monge-highlight": HIGHLIGHT,
    **{f"monge-{cls.value}": COLOURS[cls] for cls in CLASS_ORDER},
}


def _n(v: float) -> str:
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def colour_name(colour: str) -> str:
    """A ``#rrggbb`` colour as TikZ writes it: a colour of the style table by its name (the class
    colour ``monge-given`` …), any other as ``{rgb,255:red,R;green,G;blue,B}``."""
    c = colour.lower()
    for name, value in _NAMED.items():
        if value.lower() == c:
            return name
    r, g, b = (int(c[i : i + 2], 16) for i in (1, 3, 5))
    return f"{{rgb,255:red,{r};green,{g};blue,{b}}}"


def _dash(dash: tuple[float, ...]) -> str:
    if not dash:
        return "solid"
    pairs = [dash[i : i + 2] for i in range(0, len(dash), 2)]
    return "dash pattern=" + " ".join(
        f"on {_n(p[0])}mm off {_n(p[1] if len(p) > 1 else p[0])}mm" for p in pairs
    )


def _font_pt(h: float) -> str:
    return f"{h * _PT_PER_MM / CAP_HEIGHT_EM:.2f}pt"


def styles(line_width: float) -> list[str]:
    """The picture's options: units, caps, the line-class styles and the lettering style."""
    opts = ["x=1mm", "y=1mm", "line cap=round", "line join=round"]
    for cls in CLASS_ORDER:
        w = weight(cls, line_width)
        opts.append(
            f"monge {cls.value}/.style={{draw=monge-{cls.value}, line width={_n(w)}mm, {_dash(dash_array(cls, line_width))}}}"
        )
    opts.append("monge lettering/.style={inner sep=0pt, outer sep=0pt, font=\\fontsize{#1}{#1}\\selectfont}")
    opts.append("every monge picture/.try")
    return opts


class _Writer:
    """Writes render-model nodes as TikZ commands; ``H`` is the page height (y is flipped)."""

    def __init__(
        self,
        height: float,
        line_width: float,
        extra: Callable[[m.Layer], str] | None = None,
        group_wrap: Callable[[Group], tuple[str, str]] | None = None,
    ) -> None:
        self.extra = extra
        self.group_wrap = group_wrap
        self.H = height
        self.lw = line_width
        self.out: list[str] = []
        self.class_style = {
            cls.value: (COLOURS[cls], weight(cls, line_width), dash_array(cls, line_width))
            for cls in CLASS_ORDER
        }

    def p(self, xy: tuple[float, float]) -> str:
        return f"({_n(xy[0])},{_n(self.H - xy[1])})"

    def text(self, text: str, x: float, y: float, h: float, anchor: str, colour: str | None = None) -> None:
        body = latex(text)
        if not body.strip():
            return
        col = f", text={colour_name(colour)}" if colour else ""
        self.out.append(
            f"\\node[monge lettering={_font_pt(h)}, anchor={_ANCHORS[anchor]}{col}] at {self.p((x, y))} {{{body}}};"
        )

    # -- layers ----------------------------------------------------------------------------

    def layer_options(self, layer: m.Layer) -> str:
        st = layer.style
        opts: list[str] = []
        if layer.kind == "class" and layer.cls in self.class_style:
            opts.append(f"monge {layer.cls}")
            colour, width, dash = self.class_style[layer.cls]
            if st.colour is not None and st.colour.lower() != colour.lower():
                opts.append(f"draw={colour_name(st.colour)}")
            if st.width is not None and abs(st.width - width) > 1e-9:
                opts.append(f"line width={_n(st.width)}mm")
            if st.width is not None and tuple(st.dash) != tuple(dash):
                opts.append(_dash(st.dash))
        else:
            if st.colour is not None:
                c = colour_name(st.colour)
                opts.append(f"draw={c}, text={c}")
            if st.width is not None:
                opts.append(f"line width={_n(st.width)}mm")
            if st.dash:
                opts.append(_dash(st.dash))
        if self.extra is not None:
            more = self.extra(layer)
            if more:
                opts.append(more)
        return ", ".join(opts)

    def layer(self, layer: m.Layer, wrap: Callable[[m.Layer], tuple[str, str]] | None = None) -> None:
        before, after = wrap(layer) if wrap is not None else ("", "")
        label = layer.title
        if label:
            self.out.append("% " + " ".join(label.split()))
        if before:
            self.out.append(before)
        self.out.append(f"\\begin{{scope}}[{self.layer_options(layer)}]")
        for n in layer.items:
            self.node(n)
        self.out.append("\\end{scope}")
        if after:
            self.out.append(after)

    # -- nodes -----------------------------------------------------------------------------

    def body(self, n: m.Line | m.Arc | m.Poly, opts: str = "") -> str:
        o = f"[{opts}]" if opts else ""
        if isinstance(n, m.Line):
            return f"\\draw{o} {self.p(n.p)} -- {self.p(n.q)};"
        if isinstance(n, m.Arc):
            a = math.radians(n.start)
            start = (n.center[0] + n.r * math.cos(a), n.center[1] - n.r * math.sin(a))
            return (
                f"\\draw{o} {self.p(start)} arc[start angle={n.start:.4f}, delta angle={n.sweep:.4f}, "
                f"radius={_n(n.r)}];"
            )
        chain = " -- ".join(self.p(q) for q in n.points)
        return f"\\draw{o} {chain}{' -- cycle' if n.closed else ''};"

    def node(self, n: object) -> None:
        out = self.out
        if isinstance(n, m.Layer):
            self.layer(n)
        elif isinstance(n, m.Line):
            out.append(f"\\draw {self.p(n.p)} -- {self.p(n.q)};")
        elif isinstance(n, m.Mark):
            x, y = n.x, n.y
            ring = f" {self.p((x, y))} circle[radius={_n(RESULT_RING)}]" if n.ring else ""
            out.append(
                f"\\draw[solid, line width={_n(n.width)}mm] {self.p((x - 1, y))} -- {self.p((x + 1, y))} "
                f"{self.p((x, y - 1))} -- {self.p((x, y + 1))}{ring};"
            )
        elif isinstance(n, m.Arc):
            out.append(self.body(n))
        elif isinstance(n, m.Poly):
            if n.fill is not None:
                chain = " -- ".join(self.p(q) for q in n.points)
                out.append(f"\\fill[fill={colour_name(n.fill)}] {chain} -- cycle;")
            else:
                out.append(self.body(n))
        elif isinstance(n, m.Circle):
            out.append(f"\\draw {self.p(n.center)} circle[radius={_n(n.r)}];")
        elif isinstance(n, m.Ellipse):
            c = self.p(n.center)
            rot = f"[rotate around={{{n.angle:.4f}:{c}}}]" if abs(n.angle) > 1e-9 else ""
            out.append(f"\\draw{rot} {c} ellipse[x radius={_n(n.rx)}, y radius={_n(n.ry)}];")
        elif isinstance(n, m.Reading):
            out.append(self.body(n.body))
            heads = " ".join(f"{self.p(t)} -- {self.p(a)} -- {self.p(b)} -- cycle" for t, a, b in n.heads)
            out.append(f"\\fill[fill={colour_name(n.colour)}] {heads};")
        elif isinstance(n, m.Merged):
            out.append("\\draw " + " ".join(f"{self.p(a)} -- {self.p(b)}" for a, b in n.segments) + ";")
        elif isinstance(n, m.Label):
            # the colour is the labels layer's (its scope's draw and text): a beamer slide recolours it
            if n.leader:
                a, b = n.leader
                out.append(f"\\draw[solid, line width={_n(n.leader_width)}mm] {self.p(a)} -- {self.p(b)};")
            self.text(n.text, n.x, n.y, n.height, "c")
        elif isinstance(n, m.Marker):
            leader = ""
            if n.leader:
                leader = f" {self.p(n.leader[0])} -- {self.p(n.leader[1])}"
            out.append(
                f"\\draw[solid, line width={_n(n.width)}mm] {self.p((n.x, n.y))} circle[radius={_n(n.r)}]{leader};"
            )
            self.text(str(n.step), n.x, n.y, 3.5, "c")
        else:
            self.prim(n)

    def prim(self, n: object) -> None:
        out = self.out
        if isinstance(n, Group):
            out.append(f"% {n.cls}: {' '.join((n.label or n.id).split())}")
            before, after = self.group_wrap(n) if self.group_wrap is not None else ("", "")
            if before:
                out.append(before)
            for q in n.items:
                self.prim(q)
            if after:
                out.append(after)
        elif isinstance(n, Stroke):
            chain = " -- ".join(self.p(q) for q in n.points)
            dash = _dash(n.dash)
            out.append(
                f"\\draw[line width={_n(n.width)}mm, {dash}] {chain}{' -- cycle' if n.closed else ''};"
            )
        elif isinstance(n, Box):
            a, b = self.p((n.x, n.y + n.h)), self.p((n.x + n.w, n.y))
            if n.fill and n.stroke_width > 0:
                out.append(
                    f"\\filldraw[fill=black, solid, line width={_n(n.stroke_width)}mm] {a} rectangle {b};"
                )
            elif n.fill:
                out.append(f"\\fill[black] {a} rectangle {b};")
            elif n.stroke_width > 0:
                out.append(f"\\draw[solid, line width={_n(n.stroke_width)}mm] {a} rectangle {b};")
        elif isinstance(n, Lettering):
            self.text(n.text, n.x, n.y, n.height, n.anchor)
        else:  # pragma: no cover - exhaustive
            raise TypeError(f"unknown primitive {n!r}")


def _describe(doc: m.Doc, plate: Plate) -> str:
    """``A3 landscape, 420 x 297 mm, scale 1:1`` or ``a figure 120 x 64.5 mm, scale 1:2.37``."""
    size = f"{_n(doc.width)} x {_n(doc.height)} mm"
    if not doc.figure:
        return f"{plate.sheet.size} {plate.sheet.orientation}, {size}, scale {plate.scale.text}"
    scale = dict(doc.root).get("data-scale", "")
    return f"a figure {size}, scale {scale or plate.scale.text}"


def picture(
    doc: m.Doc,
    plate: Plate,
    *,
    name: str = "",
    wrap: Callable[[m.Layer], tuple[str, str]] | None = None,
    extra: Callable[[m.Layer], str] | None = None,
    group_wrap: Callable[[Group], tuple[str, str]] | None = None,
) -> str:
    """The render-model document as one ``tikzpicture`` (text ending in a newline).

    Hooks for the beamer backend: ``wrap(layer)`` gives text to write before and after a
    top-level layer (a step under an overlay), ``extra(layer)`` more options for any layer's
    scope, ``group_wrap(group)`` text around a sheet group (a table)."""
    w = _Writer(doc.height, plate.line_width, extra, group_wrap)
    title = " ".join(doc.title.split())
    head = [
        f"% {name or 'Monge plate'}: {latex_comment(title)}; {_describe(doc, plate)}.",
        f"% Written by Monge {__version__}. \\input it in a document that loads \\usepackage{{tikz}}: it needs",
        "% no TikZ library and no other package.",
        "% Do not scale this picture (no \\resizebox, no scale=, no width=): it is drawn at its scale in",
        "% millimetres"
        + (
            ": its size is the figure's."
            if doc.figure
            else ", and the 100 mm scale bar measures 100 mm only at 100 %."
        ),
        "% Restyle the line classes (monge given, monge result, monge hidden, ...) and the lettering",
        "% (monge lettering) with \\tikzset{every monge picture/.style={monge result/.append style={draw=red}}};",
        "% the labels are set in the document's current font family.",
        "\\begin{tikzpicture}[",
        ",\n".join("  " + o for o in styles(plate.line_width)),
        "]",
    ]
    for name_, value in _NAMED.items():
        head.append(f"\\definecolor{{{name_}}}{{HTML}}{{{value.lstrip('#').upper()}}}")
    head.append(f"\\path[use as bounding box] (0,0) rectangle ({_n(doc.width)},{_n(doc.height)});")
    w.out = head
    for layer in doc.layers:
        w.layer(layer, wrap)
    w.out.append("\\end{tikzpicture}%")  # the %: no space after the picture where it is \input
    return "\n".join(w.out) + "\n"


def latex_comment(text: str) -> str:
    """``text`` safe on one comment line (no line breaks)."""
    return " ".join(text.split())


#: the preamble of a document the pictures compile in with Debian's texlive-latex-base and
#: texlive-pictures alone: fix-cm makes Computer Modern scalable to any lettering height
PREAMBLE = "\\usepackage{fix-cm}\n\\usepackage{tikz}\n"


def document(pic: str, width: float, height: float, title: str) -> str:
    """A LaTeX document whose one page is ``width`` × ``height`` mm and holds ``pic``.

    The ``article`` class with the page set by hand (``\\pdfpagewidth`` or LuaTeX's
    ``\\pagewidth``), not ``standalone``, which Debian ships only in texlive-latex-extra."""
    w, h = _n(width), _n(height)
    return (
        f"% {latex_comment(title)}: the picture on a page of its own size, {w} x {h} mm.\n"
        "% Compile with pdflatex, lualatex or xelatex.\n"
        "\\documentclass{article}\n"
        f"{PREAMBLE}"
        "\\pagestyle{empty}\n"
        f"\\paperwidth={w}mm \\paperheight={h}mm\n"
        "\\ifdefined\\pdfpagewidth \\pdfpagewidth=\\paperwidth \\pdfpageheight=\\paperheight\n"
        "\\else \\pagewidth=\\paperwidth \\pageheight=\\paperheight \\fi\n"
        "\\hoffset=-1in \\voffset=-1in \\oddsidemargin=0pt \\evensidemargin=0pt \\topmargin=0pt\n"
        "\\headheight=0pt \\headsep=0pt \\footskip=0pt \\topskip=0pt \\parindent=0pt\n"
        "\\textwidth=\\paperwidth \\textheight=\\paperheight\n"
        "\\begin{document}\n"
        f"{pic}"
        "\\end{document}\n"
    )


# -- backends ----------------------------------------------------------------------------------


def _doc(plate: Plate, cache: dict[str, Any]) -> m.Doc:
    from drafting.render.backends import docs

    return docs(plate, cache=cache)[0]


def backend(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    """``STEM.tikz``: the plate (the whole construction) as one picture."""
    return {f"{stem}.tikz": picture(_doc(plate, cache), plate, name=stem)}


def tex_backend(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    """``STEM.tex``: a document of the sheet's (figure's) size around the picture."""
    doc = _doc(plate, cache)
    return {f"{stem}.tex": document(picture(doc, plate, name=stem), doc.width, doc.height, doc.title)}
