"""``sphere-section``: the analytic solution against hand-worked cases, the drafted construction
against the analytic one (at the defaults and over sampled spheres and planes), visibility, the
named degenerate cases, and the plate and protocol."""

from __future__ import annotations

import json
import math
import random
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.protocol import flat
from constructions.sphere_section import SPHERE_SECTION as C
from constructions.sphere_section.analytic import solve
from drafting.core.geometry import Circle, Ellipse, Line, Point, Polyline
from drafting.tools.steps import LineClass, readings
from plates.cli import main

SPHERE = {"O": (50.0, 40.0, 50.0), "R": 40.0, "levels": 6}


def test_by_hand_a_plane_of_slope_one() -> None:
    """α: Y + Z = 110, frontal-projecting: the centre O = (50, 40, 50) (Y + Z = 90) lies 20/√2 below
    it; K = O + (20/√2)·(0, 1, 1)/√2 = (50, 50, 60), ρ = √(40² − 200)."""
    r = solve({**SPHERE, "M": 110.0, "H": (10.0, 110.0), "V": (0.0, 110.0)})
    d = 20 / math.sqrt(2)
    assert r["d"] == pytest.approx(d, abs=1e-12)
    assert r["radius"] == pytest.approx(math.sqrt(1600 - 200), abs=1e-12)
    assert r["centre"] == pytest.approx([50.0, 50.0, 60.0], abs=1e-12)


def test_by_hand_a_plane_through_the_centre_cuts_a_great_circle() -> None:
    r = solve({**SPHERE, "M": 90.0, "H": (10.0, 90.0), "V": (0.0, 90.0)})  # Y + Z = 90 through O
    assert r["radius"] == pytest.approx(40.0, abs=1e-12)
    assert r["centre"] == pytest.approx([50.0, 40.0, 50.0], abs=1e-12)


def _agree(values: dict[str, Any]) -> None:
    __tracebackhide__ = True
    an, (_, gr) = flat(solve(values)), C.run(values, C.frame(values))
    gr = flat(gr)
    assert set(gr) == {"radius", "centre.X", "centre.Y", "centre.Z"}
    size = max(1.0, *(abs(x) for x in values["O"]), values["R"])
    for k in gr:
        assert gr[k] == pytest.approx(an[k], abs=1e-9 * size), k


def test_graphical_equals_analytic_at_the_defaults_and_by_hand() -> None:
    _agree(dict(C.defaults))
    _agree({**SPHERE, "M": 110.0, "H": (10.0, 110.0), "V": (0.0, 110.0)})


@given(st.integers(0, 2**32 - 1))
@settings(max_examples=200, deadline=None)
def test_graphical_equals_analytic_over_samples(seed: int) -> None:
    _agree(C.sample(random.Random(seed)))  # type: ignore[misc]


def test_the_sampler_gives_frontal_projecting_and_general_planes() -> None:
    kinds = {(v := C.sample(random.Random(seed)))["H"][1] == v["M"] for seed in range(12)}  # type: ignore[misc]
    assert kinds == {True, False}


def _points(steps: Any) -> dict[str, Point]:
    return {e.label: e.shape for s in steps for e in s.elements if e.label and isinstance(e.shape, Point)}


def _residual(e: Ellipse, p: Point) -> float:
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    px, py = p.x - e.center.x, p.y - e.center.y
    return abs(math.hypot((px * vy - py * vx) / det, (ux * py - uy * px) / det) - 1.0)


def test_the_plan_is_hidden_below_the_equator_and_touches_the_outline() -> None:
    """The plan of the circle (drawn in two arcs) is visible where the points lie above the level of
    O and dashed below; the arcs meet on the sphere's outline."""
    values = dict(C.defaults)
    steps, _ = C.run(values, C.frame(values))
    arcs = [e for e in steps[4].elements if isinstance(e.shape, Polyline) and e.shape.view == "plan"]
    assert {e.cls for e in arcs} == {LineClass.RESULT, LineClass.HIDDEN}
    outline = next(
        e.shape for e in steps[0].elements if e.cls is LineClass.GIVEN and isinstance(e.shape, Circle)
    )
    assert isinstance(outline, Circle) and isinstance(arcs[0].shape, Polyline)
    ends = [arcs[0].shape.points[0], arcs[0].shape.points[-1]]
    for p in ends:
        assert math.hypot(p.x - outline.center.x, p.y - outline.center.y) == pytest.approx(
            outline.radius, abs=1e-9
        )
    # which arc is which: the visible one lies on the side of its chord where the upper end of
    # the diameter AB has its plan
    pts = _points(steps)
    upper = pts["B′"] if pts["B″"].y < pts["A″"].y else pts["A′"]
    visible = next(e.shape for e in arcs if e.cls is LineClass.RESULT)
    assert isinstance(visible, Polyline)
    chord = Line(visible.points[0], visible.points[-1])
    assert chord.side(visible.points[len(visible.points) // 2]) * chord.side(upper) > 0


def test_points_on_levels_lie_on_the_plan_ellipse_and_the_true_circle() -> None:
    for values in (dict(C.defaults), C.sample(random.Random(3))):  # type: ignore[misc]
        steps, gr = C.run(values, C.frame(values))
        pts = _points(steps)
        K, A, Cp = pts["K′"], pts["A′"], pts["C′"]
        e = Ellipse(K, (A.x - K.x, A.y - K.y), (Cp.x - K.x, Cp.y - K.y))
        on_levels = [
            el.shape for el in steps[4].elements if isinstance(el.shape, Point) and el.shape.view == "plan"
        ]
        assert len(on_levels) >= 4
        assert max(_residual(e, p) for p in on_levels) < 1e-9
        rK = pts["(K)"]
        revolved = [
            el.shape
            for el in steps[5].elements
            if isinstance(el.shape, Point) and el.cls is LineClass.CONSTRUCTION
        ]
        assert len(revolved) >= 4
        rho = gr["radius"] / C.frame(values).scale
        for p in revolved:
            assert math.hypot(p.x - rK.x, p.y - rK.y) == pytest.approx(rho, abs=1e-9)


def test_results_are_readings() -> None:
    steps, gr = C.run(C.defaults, C.frame(C.defaults))
    r = readings(steps)
    assert gr["radius"] == r["radius"].value and r["radius"].instrument == "scale"
    assert gr["centre"] == [r["X_K"].value, r["Y_K"].value, r["Z_K"].value]


def test_a_tangent_plane_is_named(capsys: pytest.CaptureFixture[str]) -> None:
    # the frontal-projecting plane Z − Y = 40√2, at the distance R = 40 from O = (50, 50, 50)
    m = -40 * math.sqrt(2)
    argv = ["solve", "sphere-section", "--param", "O=50,50,50", "--param", "R=40"]
    argv += ["--param", f"M={m!r}", "--param", f"H=10,{m!r}", "--param", f"V=0,{-m!r}"]
    assert main(argv) == 2
    assert "touches the sphere" in capsys.readouterr().err


def test_protocol_and_check_run(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["protocol", "sphere-section"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Given") and "read: radius = " in out
    general = ["--param", "H=70,40"]  # h_α no longer ⊥ the ground line: an auxiliary view
    assert main(["check", "sphere-section", *general, "--format", "json"]) == 0
    diffs = json.loads(capsys.readouterr().out)["graphical_minus_reference"]
    assert set(diffs) == {"radius", "centre.X", "centre.Y", "centre.Z"}
    assert max(abs(v) for v in diffs.values()) < 1e-9
