"""Hand-made plates for the renderer's tests, benchmarks and visual checks.

They use no kernel operation: the elements are written directly in sheet millimetres, so the
renderer can be checked on its own. :func:`sample_plate` has every shape and line class, labels
with Greek letters, primes, subscripts and parentheses, a table, a note, step numbers and a
scale bar; :func:`stress_plate` is a dense sheet of short segments.
"""

from __future__ import annotations

import math

from drafting.core.geometry import Arc, Circle, Ellipse, Point, Polyline, Segment
from drafting.sheet import Scale, Sheet, TitleBlock, default_scale_bar, drawing_area
from drafting.sheet.plate import Plate, StepMarker, Table, ViewInfo
from drafting.tools.steps import Element, LineClass, Step

C = LineClass


class _Step:
    """Collects the elements of one step with ids ``K.N``."""

    def __init__(self, number: int) -> None:
        self.number = number
        self.elements: list[Element] = []

    def add(self, shape: object, cls: LineClass, label: str | None = None) -> None:
        n = len(self.elements) + 1
        self.elements.append(Element(shape, cls, self.number, f"{self.number}.{n}", label))  # type: ignore[arg-type]

    def step(self, text: str) -> Step:
        return Step(self.number, text, tuple(self.elements))


def _p(x: float, y: float, view: str = "sheet") -> Point:
    return Point(x, y, view)


def sample_steps(x0: float = 60.0, gl: float = 125.0) -> tuple[Step, ...]:
    """Four steps around a ground line at y = ``gl``, starting at x = ``x0`` (sheet mm)."""
    s1 = _Step(1)
    s1.add(Segment(_p(x0 - 20, gl), _p(x0 + 250, gl)), C.REFERENCE, "x")
    a2, b2 = _p(x0 + 20, gl - 55), _p(x0 + 110, gl - 25)
    a1, b1 = _p(x0 + 20, gl + 40), _p(x0 + 110, gl + 80)
    s1.add(Segment(a2, b2), C.GIVEN)
    s1.add(Segment(a1, b1), C.GIVEN)
    s1.add(a2, C.GIVEN, "A″")
    s1.add(b2, C.GIVEN, "B″")
    s1.add(a1, C.GIVEN, "A′")
    s1.add(b1, C.GIVEN, "B′")
    s1.add(Segment(_p(x0 + 20, gl - 55), _p(x0 + 20, gl + 40)), C.CONSTRUCTION)
    s1.add(Segment(_p(x0 + 110, gl - 25), _p(x0 + 110, gl + 80)), C.CONSTRUCTION)
    step1 = s1.step("Given: the segment AB by its plan A′B′ and elevation A″B″.")

    s2 = _Step(2)
    c = _p(x0 + 110, gl + 80)
    s2.add(Circle(c, 30.0), C.CONSTRUCTION, "Γ_1")
    s2.add(Arc(_p(x0 + 20, gl + 40), 45.0, -60.0, 80.0), C.CONSTRUCTION)
    ra = _p(x0 + 20 + 45 * math.cos(math.radians(20)), gl + 40 - 45 * math.sin(math.radians(20)))
    s2.add(ra, C.RESULT, "(A)")
    s2.add(Segment(ra, b1), C.RESULT, "(A)B′")
    s2.add(Segment(_p(x0 + 150, gl - 90), _p(x0 + 150, gl + 95)), C.AXIS, "v_ρ")
    s2.add(Segment(_p(x0 + 150, gl + 20), _p(x0 + 245, gl + 95)), C.HIDDEN, "h_ρ")
    s2.add(Segment(_p(x0 + 230, gl - 90), _p(x0 + 230, gl - 60)), C.FOLD)
    s2.add(
        Polyline(
            (_p(x0 + 230, gl - 90), _p(x0 + 238, gl - 82), _p(x0 + 238, gl - 68), _p(x0 + 230, gl - 60))
        ),
        C.GLUE_TAB,
    )
    step2 = s2.step("The trace circle Γ₁ and the rabatment of A about the plan: the point (A).")

    s3 = _Step(3)
    e = Ellipse.from_axes(_p(x0 + 205, gl - 45), 32.0, 16.0, 25.0)
    s3.add(e, C.RESULT, "ε")
    p1 = e.at(0.6)
    s3.add(p1, C.RESULT, "P₁")
    s3.add(_p(x0 + 190, gl + 55), C.RESULT, "(P₁)")
    s3.add(Segment(_p(x0 + 150, gl - 45), p1), C.AUXILIARY, "x₁")
    s3.add(
        Polyline(
            (_p(x0 + 160, gl - 10), _p(x0 + 175, gl - 20), _p(x0 + 195, gl - 15), _p(x0 + 215, gl - 28))
        ),
        C.AUXILIARY,
    )
    step3 = s3.step("The image plane ρ: the ellipse ε, its point P₁ and the rabatted (P₁).")

    s4 = _Step(4)
    v = _p(x0 + 20, gl)
    s4.add(Arc(v, 22.0, 0.0, 70.0), C.DIMENSION, "ν")
    s4.add(Arc(_p(x0 + 110, gl), 16.0, 180.0, -40.0), C.DIMENSION, "φ")
    s4.add(Segment(_p(x0 + 20, gl + 100), _p(x0 + 110, gl + 100)), C.DIMENSION, "|A′B′|")
    s4.add(Arc(_p(x0 + 150, gl - 45), 14.0, 0.0, 25.0), C.DIMENSION, "θ")
    s4.add(Polyline((_p(x0 + 235, gl + 10), _p(x0 + 225, gl - 20))), C.DIMENSION, "c")
    step4 = s4.step("Readings: the angles ν, φ and θ, the true length |A′B′|.")
    return (step1, step2, step3, step4)


def sample_plate(size: str = "A3", orientation: str = "landscape", scale_text: str = "1:5") -> Plate:
    """The sample plate: four steps, a table, a note, step numbers and a scale bar."""
    sheet = Sheet(size, orientation)  # type: ignore[arg-type]
    area = drawing_area(sheet)
    x0 = area.x + 35.0
    gl = area.y + 110.0
    scale = Scale(5.0, "1:5") if scale_text == "1:5" else _parse(scale_text)
    steps = sample_steps(x0, gl)
    return Plate(
        sheet=sheet,
        title_block=TitleBlock(
            title="Sample plate: every shape, class and label",
            construction="Renderer check (hand-made elements)",
            source="Hashish & Shebl (1989), Fig. 5 — after",
            drawing_number="MONGE-SAMPLE-1",
            author="Monge test suite",
            institution="Descriptive geometry, Alexandria",
            date=None,
        ),
        scale=scale,
        steps=steps,
        highlight_step=4,
        views=(
            ViewInfo("elevation", (x0, gl), ("Y:+x", "Z:-y"), gl),
            ViewInfo("plan", (x0, gl), ("Y:+x", "X:+y"), gl),
        ),
        tables=(
            Table(
                "Readings",
                (("quantity", "value"), ("ν", "60.000°"), ("φ", "40.000°"), ("c", "24.976")),
                id="readings",
            ),
        ),
        notes=("Distortion exaggerated ×1000",),
        scale_bar=default_scale_bar(sheet, scale, unit="mm"),
        step_numbers=tuple(StepMarker(k, x0 - 22.0, gl - 95.0 + 12.0 * k) for k in range(1, 5)),
        name="sample",
    )


def _parse(text: str) -> Scale:
    from drafting.sheet import parse_scale

    s = parse_scale(text)
    if s is None:
        raise ValueError("the sample plate needs an explicit scale")
    return s


def stress_plate(n: int = 20_000, seed: int = 1) -> Plate:
    """A dense A3 plate of ``n`` short construction segments (a fixed pseudo-random pattern)."""
    sheet = Sheet("A3", "landscape")
    area = drawing_area(sheet)
    elements = []
    x = seed * 0.618033988749895
    for i in range(n):
        x = (x * 997.0 + 0.1234567) % 1.0
        y = (x * 7919.0 + 0.7654321) % 1.0
        a = (x * 104729.0) % 1.0 * 2 * math.pi
        px, py = area.x + 5 + x * (area.w - 10), area.y + 5 + y * (area.h - 10)
        q = Point(px + 4 * math.cos(a), py + 4 * math.sin(a))
        cls = (C.CONSTRUCTION, C.GIVEN, C.RESULT, C.HIDDEN)[i % 4]
        elements.append(Element(Segment(Point(px, py), q), cls, 1, f"1.{i + 1}"))
    scale = Scale(1.0, "1:1")
    return Plate(
        sheet=sheet,
        title_block=TitleBlock(title=f"Stress plate: {n} segments"),
        scale=scale,
        steps=(Step(1, "Many segments", tuple(elements)),),
        scale_bar=default_scale_bar(sheet, scale),
        name="stress",
    )
