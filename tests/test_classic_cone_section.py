"""``cone-section``: the analytic solution against hand-worked cases, the drafted construction
against the analytic one (at the defaults and over sampled cones and planes of every kind), the
named degenerate cases, and the plate and protocol."""

from __future__ import annotations

import json
import math
import random
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.cone_section import CONE_SECTION as C
from constructions.cone_section.analytic import solve
from constructions.protocol import flat
from drafting.core.geometry import Ellipse, Point
from drafting.tools.steps import LineClass, readings
from plates.cli import main

#: a cone with tan β = 1/2 (φ = atan 2), cut by frontal-projecting planes of slopes 1, 2 and 3
CONE = {"S": (60.0, 0.0, 100.0), "r": 50.0, "levels": 6}


def plane(m: float, slope: float) -> dict[str, Any]:
    """The frontal-projecting plane Z = slope·(m − Y)."""
    return {"M": m, "H": (10.0, m), "V": (0.0, slope * m)}


def close(a: Any, b: Any, tol: float) -> None:
    __tracebackhide__ = True
    assert a == pytest.approx(b, abs=tol)


def test_ellipse_by_hand() -> None:
    """Z = 60 − Y meets the contour generators Y = ±(100 − Z)/2 at A(Y 40, Z 20) and B(−40/3, 220/3):
    2a = |AB| = 160√2/3; the centre's parallel circle has radius 80/3 at 40/3 from the axis, so
    b = √((80/3)² − (40/3)²) = 40√3/3."""
    v = {**CONE, **plane(60.0, 1.0)}
    r = solve(v)
    assert r["kind"] == "ellipse"
    close(r["a"], 80 * math.sqrt(2) / 3, 1e-12)
    close(r["b"], 40 * math.sqrt(3) / 3, 1e-12)
    close(r["centre"], [60.0, 40 / 3, 140 / 3], 1e-12)
    close(r["alpha"], 45.0, 1e-12)
    close(r["phi"], math.degrees(math.atan(2.0)), 1e-12)


def test_parabola_by_hand() -> None:
    """Z = 2(30 − Y) is parallel to the generator Z = 100 − 2Y; it meets the other at the vertex
    (60, −10, 80). Its chord on the base is X = 60 ± 40 at Y = 30, √(40² + 80²) from the vertex
    along the axis: 40² = 2p·40√5, p = 4√5."""
    v = {**CONE, **plane(30.0, 2.0)}
    r = solve(v)
    assert r["kind"] == "parabola"
    close(r["vertex"], [60.0, -10.0, 80.0], 1e-12)
    close(r["p"], 4 * math.sqrt(5), 1e-12)


def test_hyperbola_by_hand() -> None:
    """Z = 3(20 − Y) meets Z = 100 + 2Y at the vertex (60, −8, 84) and Z = 100 − 2Y beyond the apex
    at (60, −40, 180): centre (60, −24, 132), a = √(32² + 96²)/2 = 16√10."""
    v = {**CONE, **plane(20.0, 3.0)}
    r = solve(v)
    assert r["kind"] == "hyperbola"
    close(r["vertex"], [60.0, -8.0, 84.0], 1e-12)
    close(r["centre"], [60.0, -24.0, 132.0], 1e-12)
    close(r["a"], 16 * math.sqrt(10), 1e-12)
    # b/a = √|A|, A = |g_xy|² − tan²β g_z² = 1/10 − (1/4)(9/10) = −1/8 for g = (0, −1, 3)/√10
    close(r["b"] / r["a"], math.sqrt(0.125), 1e-12)


def _agree(values: dict[str, Any]) -> None:
    __tracebackhide__ = True
    an = solve(values)
    _, gr = C.run(values, C.frame(values))
    assert gr["kind"] == an["kind"]
    g, a = flat(gr), flat(an)
    keys = [k for k in a if k in g]
    assert {"alpha", "phi"} <= set(keys)
    assert len(keys) >= {"ellipse": 7, "parabola": 6, "hyperbola": 10}[an["kind"]]
    size = max(1.0, *(abs(x) for x in values["S"]), values["r"])
    for k in keys:
        assert g[k] == pytest.approx(a[k], abs=1e-9 * size), k


@pytest.mark.parametrize("case", ["defaults", "ellipse", "parabola", "hyperbola"])
def test_graphical_equals_analytic_at_textbook_cases(case: str) -> None:
    planes = {"ellipse": (60.0, 1.0), "parabola": (30.0, 2.0), "hyperbola": (20.0, 3.0)}
    values = C.defaults if case == "defaults" else {**CONE, **plane(*planes[case])}
    _agree(dict(values))


@given(st.integers(0, 2**32 - 1))
@settings(max_examples=200, deadline=None)
def test_graphical_equals_analytic_over_samples(seed: int) -> None:
    _agree(C.sample(random.Random(seed)))  # type: ignore[misc]


def test_the_sampler_covers_every_kind_and_both_plane_positions() -> None:
    seen = set()
    for seed in range(60):
        v = C.sample(random.Random(seed))  # type: ignore[misc]
        seen.add((solve(v)["kind"], v["H"][1] == v["M"]))
    assert seen == {(k, f) for k in ("ellipse", "parabola", "hyperbola") for f in (True, False)}


def _ellipse_residual(e: Ellipse, p: Point) -> float:
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    px, py = p.x - e.center.x, p.y - e.center.y
    c, s = (px * vy - py * vx) / det, (ux * py - uy * px) / det
    return abs(math.hypot(c, s) - 1.0)


def test_points_found_on_levels_lie_on_the_drawn_ellipses() -> None:
    """The plan ellipse (on two conjugate diameters) and the true shape (on its axes) pass through
    every point the levels found, in the plan and revolved: the drawing is consistent."""
    for values in (C.defaults, C.sample(random.Random(4))):  # type: ignore[misc]
        steps, gr = C.run(values, C.frame(values))
        if gr["kind"] != "ellipse":
            continue
        ellipses = [e.shape for s in steps for e in s.elements if isinstance(e.shape, Ellipse)]
        plan_e, true_e = ellipses[0], ellipses[-1]
        level_pts = [
            e.shape for e in steps[4].elements if isinstance(e.shape, Point) and e.shape.view == "plan"
        ]
        revolved = [
            e.shape
            for e in steps[5].elements
            if isinstance(e.shape, Point) and e.cls is LineClass.CONSTRUCTION
        ]
        assert len(level_pts) >= 4 and len(revolved) >= 4
        assert max(_ellipse_residual(plan_e, p) for p in level_pts) < 1e-9
        assert max(_ellipse_residual(true_e, p) for p in revolved) < 1e-9


def test_labels_and_readings() -> None:
    steps, gr = C.run(C.defaults, C.frame(C.defaults))
    assert [s.number for s in steps] == [1, 2, 3, 4, 5, 6]
    labels = {e.label for s in steps for e in s.elements if e.label}
    assert {
        "S′",
        "S″",
        "h_α",
        "v_α",
        "A″",
        "B″",
        "A′",
        "B′",
        "C′",
        "D′",
        "O′",
        "O″",
        "(A)",
        "(B)",
        "(C)",
        "(D)",
        "(O)",
    } <= labels
    names = {r.instrument for r in readings(steps).values()}
    assert names == {"scale", "protractor"}
    assert gr["a"] == readings(steps)["a"].value  # the result is the reading itself


def test_protocol_and_check_run(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["protocol", "cone-section"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("1. Given") and "read: a = " in out and "(with the protractor)" in out
    hyperbola = ["--param", "M=60", "--param", "H=10,60", "--param", "V=50,40"]
    assert main(["check", "cone-section", *hyperbola, "--format", "json"]) == 0
    report = json.loads(capsys.readouterr().out)
    diffs = report["graphical_minus_reference"]
    assert {"a", "b", "centre.X", "vertex.Z"} <= set(diffs)
    assert max(abs(v) for v in diffs.values()) < 1e-9
