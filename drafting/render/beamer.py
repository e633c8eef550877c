"""The beamer backend: ``--format beamer`` writes ``STEM-slides.tex``, a lecture's slides.

One frame holds the plate (or the figure) as the TikZ picture of :mod:`drafting.render.tikz`,
with one overlay per step: step k's scope is drawn from slide k on (``\\only<k->``), and on slide
k it is drawn in the highlight colour of a step series (a ``monge on`` option: on that slide
only), so that the lecture advances a step per click and the newest step stands out. Under the
picture the step's text is the caption (an ``overprint`` area as tall as the longest caption, so
the picture never moves). The plate's tables (its readings) appear with the last step. A second
frame sets each table of the plate (the results read on the sheet) as a ``tabular`` in the
slides' font; a figure has no table and no such frame.

On a slide the picture is scaled to fit (``\\resizebox``): a projector has no scale; the ``tikz``
format keeps it at 100 %. The document compiles with Debian's texlive-latex-recommended
(beamer), texlive-pictures (TikZ) and texlive-latex-base (fix-cm) alone.
"""

from __future__ import annotations

from typing import Any

from drafting.render import model as m
from drafting.render.latex import latex
from drafting.render.tikz import PREAMBLE, latex_comment, picture
from drafting.sheet import Group
from drafting.sheet.plate import Plate, Table

__all__ = ["backend", "slides"]

#: a picture wider than this (width / height) fills the slide's width, any other 0.8 of its height
_WIDE = 1.9


def _caption(text: str) -> str:
    return latex(" ".join(text.split()))


def _table(table: Table) -> str:
    ncols = max((len(r) for r in table.rows), default=1)
    lines = [f"\\begin{{tabular}}{{{'l' * ncols}}}", "\\hline"]
    for i, row in enumerate(table.rows):
        cells = [latex(c) for c in row] + [""] * (ncols - len(row))
        lines.append(" & ".join(cells) + " \\\\")
        if i == 0 and table.header:
            lines.append("\\hline")
    lines += ["\\hline", "\\end{tabular}"]
    title = f"\\textbf{{{latex(table.title)}}}\\par\\smallskip\n" if table.title else ""
    return f"{title}" + "\n".join(lines)


def slides(doc: m.Doc, plate: Plate, name: str = "") -> str:
    """The beamer document of a plate's render-model document ``doc`` (the whole construction)."""
    steps = [layer.step for layer in doc.layers if layer.kind == "step" and layer.step is not None]
    slide = {s: k for k, s in enumerate(steps, 1)}  # step number → its slide
    last = len(steps) or 1

    def wrap(layer: m.Layer) -> tuple[str, str]:
        if layer.kind == "step" and layer.step in slide:
            return f"\\only<{slide[layer.step]}->{{", "}"
        return "", ""

    def extra(layer: m.Layer) -> str:
        if layer.step not in slide or layer.kind not in ("class", "labels"):
            return ""
        k = slide[layer.step]
        return f"monge on=<{k}>{{draw=monge-highlight, text=monge-highlight}}"

    def group_wrap(group: Group) -> tuple[str, str]:
        return (f"\\only<{last}->{{", "}") if group.cls == "table" else ("", "")

    pic = picture(doc, plate, name=name, wrap=wrap, extra=extra, group_wrap=group_wrap)
    fit = "{\\textwidth}{!}" if doc.width / doc.height > _WIDE else "{!}{0.8\\textheight}"
    title = latex(" ".join(doc.title.split())) or "Construction"
    step_text = {s.number: s.text for s in plate.steps}
    captions = [
        f"\\onslide<{k}>\\textbf{{Step {s}.}} {_caption(step_text.get(s, ''))}"
        for k, s in enumerate(steps, 1)
    ]
    out = [
        f"% {latex_comment(doc.title)}: beamer slides, one step per overlay. Written by Monge.",
        "% Compile with pdflatex (twice is not needed). The picture is scaled to the slide here;",
        "% for print use the .tikz file at 100 %.",
        "\\documentclass[aspectratio=1610]{beamer}",
        PREAMBLE.rstrip("\n"),
        "\\setbeamertemplate{navigation symbols}{}",
        "% monge on=<overlay>{options}: options that hold on those slides only",
        "\\tikzset{monge on/.code args={<#1>#2}{\\only<#1>{\\pgfkeysalso{#2}}}}",
        f"\\title{{{title}}}",
        "\\begin{document}",
        f"\\begin{{frame}}[fragile]{{{title}}}",  # fragile: the picture's styles take #1
        "\\centering",
        f"\\resizebox{fit}{{%",
        pic.rstrip("\n"),
        "}",
        "\\par\\smallskip\\footnotesize",
    ]
    if captions:
        out += ["\\begin{overprint}", *captions, "\\end{overprint}"]
    out.append("\\end{frame}")
    for table in plate.tables:
        out += [
            f"\\begin{{frame}}{{{title}}}",
            "\\centering\\small",
            _table(table),
            "\\end{frame}",
        ]
    out.append("\\end{document}")
    return "\n".join(out) + "\n"


def backend(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    """``STEM-slides.tex``: the slides of the plate, a step per overlay, and its results."""
    from drafting.render.backends import docs

    doc = docs(plate, cache=cache)[0]
    return {f"{stem}-slides.tex": slides(doc, plate, stem)}
