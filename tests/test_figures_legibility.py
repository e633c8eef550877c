"""The figures are legible in a book's column: measured at their natural width and at 80, 120, 180 mm.

For each of the six figures (the papers' examples, and Hashish & Shebl's Figs. 3–4 also for the
issue's two other configurations) the legibility report (:mod:`drafting.sheet.legibility`) finds no
label touching another, no label crossed by line work other than its own, no lettering below
2.5 mm; and every label keeps :data:`MIN_INK_GAP` of white between its box and the ink of every
other element (the strokes at their drawn width) and of every result point's ring, its own
included. Issue 13 saw P₁'s label on the cylinder's outline in Fig. 4 at 120 mm and y₁'s on B in
Fig. 3: a 2.5 mm letter 0.4 mm from a line reads as touching it in print.
"""

from __future__ import annotations

import itertools
import math
from typing import Any

import pytest

from drafting.core.boxes import seg_box_distance_le
from drafting.core.geometry import Ellipse, Point
from drafting.core.record import replace
from drafting.render.figure import FigureLayout, layout_figure, with_width
from drafting.render.style import RESULT_RING, weight
from drafting.sheet import TitleBlock
from drafting.sheet.labels import shape_coords
from drafting.sheet.legibility import report
from drafting.tools.steps import LineClass
from plates.catalogue import PLATES

FIGURES = (
    "hashish-shebl-fig1",
    "hashish-shebl-fig2",
    "hashish-shebl-fig3",
    "hashish-shebl-fig4",
    "abdel-messih-fig1",
    "abdel-messih-fig2",
)
WIDTHS = (None, 80.0, 120.0, 180.0)  #: None: the figure's natural width
#: The white (mm) kept between a label's box and other ink.
MIN_INK_GAP = 0.75
#: The issue's two other Hashish & Shebl configurations (Figs. 3 and 4 draw the solver's data).
HS_OTHERS = (
    {"nu": 35.0, "phi": 70.0},
    {"nu": 50.0, "phi": 45.0, "P": (-25.0, 40.0, 10.0), "Z0": 30.0, "xy": (12.0, 4.0)},
)


def _layout(name: str, width: float | None, overrides: dict[str, Any] | None = None) -> FigureLayout:
    pdef = PLATES[name]
    c = pdef.construction
    values = {**(c.defaults if c is not None else {}), **(overrides or {})}
    p = pdef.load()(values, None, None, TitleBlock(pdef.title, pdef.name, pdef.source))
    return layout_figure(p if width is None else with_width(p, width))


def _ring(x: float, y: float) -> list[tuple[float, float]]:
    # a 72-gon through the ring's circle (its chords lie inside it: a gap measured to them is
    # at most 0.002 mm larger than to the circle)
    r = RESULT_RING
    return [(x + r * math.cos(math.pi * k / 36), y + r * math.sin(math.pi * k / 36)) for k in range(73)]


def too_close(fl: FigureLayout, gap: float = MIN_INK_GAP) -> list[tuple[str, str]]:
    """(label, element id) for every label whose box is within ``gap`` of another element's ink
    or of a result point's ring."""
    p = fl.plate
    elements = [e for s in p.steps for e in s.elements if e.fill is None]
    out = []
    for lab in fl.layout.labels.values():
        x, y, w, h = lab.bbox
        box = (x, y, x + w, y + h)
        for e in elements:
            lines = [] if e.id == lab.id else shape_coords(e.shape, p.area)
            if isinstance(e.shape, Point) and e.cls is LineClass.RESULT:
                lines.append(_ring(e.shape.x, e.shape.y))
            reach = gap + weight(e.cls, p.line_width) / 2
            if any(
                seg_box_distance_le(a[0], a[1], b[0], b[1], box, reach)
                for pl in lines
                for a, b in itertools.pairwise(pl)
            ):
                out.append((lab.text, e.id))
    return out


def _case_id(name: str, width: float | None, overrides: dict[str, Any] | None) -> str:
    w = "natural" if width is None else f"{width:g}mm"
    return f"{name}-{w}" if overrides is None else f"{name}-{w}-nu{overrides['nu']:g}"


CASES = [
    pytest.param(name, w, o, id=_case_id(name, w, o))
    for name in FIGURES
    for o in (None, *(HS_OTHERS if name in ("hashish-shebl-fig3", "hashish-shebl-fig4") else ()))
    for w in WIDTHS
]


@pytest.mark.parametrize(("name", "width", "overrides"), CASES)
def test_figure_labels_keep_clear(name: str, width: float | None, overrides: dict[str, Any] | None) -> None:
    fl = _layout(name, width, overrides)
    if width is not None:
        assert fl.width == pytest.approx(width, abs=0.05)
    r = report(fl.plate, fl.layout)
    assert r.labels == len(fl.layout.labels) > 0
    assert r.contacts == ()
    assert r.crossings == ()
    assert r.small_lettering == ()
    assert too_close(fl) == []


def test_the_measure_sees_a_label_on_a_line() -> None:
    """The clearance measure is not blind: moved onto the cylinder's outline, P₁'s label is caught."""
    fl = _layout("hashish-shebl-fig4", 120.0)
    [lab] = [v for v in fl.layout.labels.values() if v.text == "P₁"]
    ellipse = next(e for s in fl.plate.steps for e in s.elements if isinstance(e.shape, Ellipse))
    [outline] = shape_coords(ellipse.shape, fl.plate.area)
    x, y = outline[len(outline) // 2]
    moved = replace(lab, x=x, y=y, bbox=(x - 1.0, y - 1.0, 2.0, 2.0))
    bad = replace(fl, layout=replace(fl.layout, labels={**fl.layout.labels, lab.id: moved}))
    assert ("P₁", ellipse.id) in too_close(bad)
    assert too_close(fl) == []


def test_fig3_y1_runs_on_beyond_B() -> None:
    """Fig. 3: y₁'s arrow runs on beyond B, so that B's label and y₁'s stand apart (≥ 3 mm)."""
    for w in WIDTHS:
        fl = _layout("hashish-shebl-fig3", w)
        by = {lab.text: lab.bbox for lab in fl.layout.labels.values()}
        (ax, ay, aw, ah), (bx, by_, bw, bh) = by["y₁"], by["B"]
        dx = max(bx - (ax + aw), ax - (bx + bw), 0.0)
        dy = max(by_ - (ay + ah), ay - (by_ + bh), 0.0)
        assert (dx * dx + dy * dy) ** 0.5 >= 3.0, w
