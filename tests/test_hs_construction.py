"""Hashish & Shebl Fig. 5 drafted with the kernel: graphical against analytic, and the plate."""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from constructions.hashish_shebl import analytic, solver
from constructions.hashish_shebl.construction import Given, solve
from drafting.core.errors import GeometryError
from drafting.dg.monge import MongeFrame
from drafting.tools.steps import readings

PAPER = Given(60.0, 40.0, (40.0, 30.0, 42.5), 45.0, (8.1, -16.4))
KEYS = ("c", "x1", "y1", "theta_deg")


def _analytic(g: Given) -> dict[str, Any]:
    return solver.solve({"nu": g.nu, "phi": g.phi, "P": g.P, "Z0": g.Z0, "xy": g.xy})


def _assert_agree(gr: dict[str, Any], an: dict[str, Any], size: float, rel: float = 1e-9) -> None:
    for k in ("c", "x1", "y1"):
        assert gr[k] == pytest.approx(an[k], abs=rel * size), k
    for i in range(3):
        assert gr["P1"][i] == pytest.approx(an["P1"][i], abs=rel * size)
    assert gr["theta_deg"] == pytest.approx(an["theta_deg"], abs=1e-7)


@pytest.mark.parametrize("scale", [1.0, 0.5, 3.852])
def test_paper_example_exact_drafting(scale: float) -> None:
    _, gr = solve(PAPER, MongeFrame(200.0, 120.0, 190.0, scale))
    an = _analytic(PAPER)
    _assert_agree(gr, an, 100.0)
    assert gr["c"] == pytest.approx(24.97575, abs=5e-6)
    assert gr["theta_deg"] == pytest.approx(20.02570, abs=5e-6)
    assert gr["gap_mm"] < 1e-9


def test_paper_comparison_table() -> None:
    """§3.3: the graphical column agrees with the analytic one within the paper's spread."""
    _, gr = solve(PAPER, MongeFrame(200.0, 150.0, 150.0, 1.0))
    paper = solver.PAPER
    for k in ("c", "x1", "y1"):
        assert abs(gr[k] - paper["analytical"][k]) <= 0.005
        assert abs(paper["graphical"][k] - gr[k]) < 0.1  # the paper drew to a tenth
    assert abs(gr["theta_deg"] - paper["analytical"]["theta_deg"]) <= 0.25


def test_nine_steps_with_the_papers_labels() -> None:
    steps, _ = solve(PAPER, MongeFrame(200.0, 150.0, 150.0, 1.0))
    assert [s.number for s in steps] == list(range(1, 10))
    want = {
        1: {"O′", "O″"},
        2: {"D′", "D″", "Γ1", "Γ2"},
        3: {"P′", "P″"},
        4: {"ε", "r"},
        5: {"[P₁]", "A′", "A″"},
        6: {"h_ρ", "v_ρ"},
        7: {"P₁′", "P₁″"},
        8: {"(A)", "(P₁)", "(B)", "x₁", "y₁"},
        9: {"x", "y"},
    }
    for s in steps:
        assert want[s.number] <= set(s.labelled()), (s.number, set(s.labelled()))
    labels = [e.label for s in steps for e in s.elements if e.label]
    assert len(labels) == len(set(labels)), "every label is drawn once"
    assert {r.name for r in readings(steps).values()} >= {"c", "x1", "y1", "theta", "X_P1", "Y_P1", "Z_P1"}


def test_results_are_readings_not_copies() -> None:
    """Every graphical result comes from an instrument reading on the sheet."""
    steps, gr = solve(PAPER, MongeFrame(200.0, 150.0, 150.0, 1.0))
    r = readings(steps)
    assert r["c"].instrument == "scale" and r["theta"].instrument == "protractor"
    assert gr["c"] == r["c"].value


def test_no_common_generator_is_a_clear_error() -> None:
    with pytest.raises(GeometryError, match=r"share no real generator: ν \+ φ = 70° < 90°"):
        solve(Given(30.0, 40.0, (40.0, 30.0, 42.5), 45.0, (8.1, -16.4)), MongeFrame(200, 150, 150, 1.0))


@st.composite
def configurations(draw: st.DrawFn) -> Given:
    nu = draw(st.floats(20.0, 75.0))
    phi = draw(st.floats(max(95.0 - nu, 15.0), 85.0))
    Z0 = draw(st.floats(20.0, 150.0))
    # P: a ground point seen at a moderate angle from the camera axis
    a = analytic.eq12_axis(math.radians(nu), math.radians(phi))
    t = Z0 / -a[2]  # the axis meets Z = 0 at distance t
    spread = draw(st.floats(0.05, 0.6))
    turn = draw(st.floats(0.0, 2 * math.pi))
    zp = draw(st.floats(0.0, 0.8 * Z0))
    # a point near the axis' foot, displaced sideways
    X = a[0] * t + spread * t * math.cos(turn)
    Y = a[1] * t + spread * t * math.sin(turn)
    r = draw(st.floats(0.05, 0.6)) * Z0
    ang = draw(st.floats(0.0, 2 * math.pi))
    xy = (r * math.cos(ang), r * math.sin(ang))
    assume(min(abs(xy[0]), abs(xy[1])) > 1e-3 * r)  # a sliver triangle for Q is a drafting limit
    return Given(nu, phi, (X, Y, zp), Z0, xy)


def _drawable(g: Given) -> tuple[dict[str, Any], dict[str, Any]]:
    """The configuration's values and analytic solution; hypothesis skips configurations that
    are invalid or near the drafting's degenerate cases (P′ near the ground line or O′, a grazing
    cylinder cut, O′P′ nearly perpendicular to O′A′ and so parallel to h_ρ)."""
    values = {"nu": g.nu, "phi": g.phi, "P": g.P, "Z0": g.Z0, "xy": g.xy}
    try:
        solver.validate(values)
    except Exception:
        assume(False)
    X, Y, _ = g.P
    assume(abs(X) > 0.02 * g.Z0 and math.hypot(X, Y) > 0.05 * g.Z0)
    an = solver.solve(values)
    assume(an["alpha_deg"] < 75.0)
    A = an["A"]
    assume(abs(X * A[0] + Y * A[1]) / (math.hypot(X, Y) * math.hypot(A[0], A[1])) > 0.05)
    return values, an


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(configurations())
def test_graphical_equals_analytic(g: Given) -> None:
    _values, an = _drawable(g)
    X, Y, _ = g.P
    _, gr = solve(g, MongeFrame(200.0, 150.0, 150.0, g.Z0 / 50.0))
    size = max(g.Z0, abs(X), abs(Y), an["c"])
    _assert_agree(gr, an, size)


# -- the plate: re-measure the results from the built SVG ------------------------------------------


def _svg(tmp_path: Path, *extra: str) -> ET.Element:
    from plates.cli import main

    assert main(["build", "hashish-shebl", "--format", "svg", "--out", str(tmp_path), *extra]) == 0
    return ET.parse(tmp_path / "hashish-shebl.svg").getroot()


def _points(root: ET.Element) -> dict[str, tuple[float, float]]:
    out: dict[str, tuple[float, float]] = {}
    for el in root.iter():
        if el.get("data-label") and el.get("data-x"):
            out.setdefault(
                el.get("data-label", ""), (float(el.get("data-x", "")), float(el.get("data-y", "")))
            )
    return out


def _ratio(root: ET.Element) -> float:
    m = re.fullmatch(r"([0-9.]+):([0-9.]+)", root.get("data-scale", ""))
    assert m
    return float(m.group(2)) / float(m.group(1))


def _remeasure(root: ET.Element) -> dict[str, float]:
    pts = _points(root)
    s = _ratio(root)
    ex, ey = (float(v) for v in root.get("data-view-elevation-origin", "").split(","))
    _, py = (float(v) for v in root.get("data-view-plan-origin", "").split(","))
    A, P1, B = pts["(A)"], pts["(P₁)"], pts["(B)"]
    uy = (B[0] - A[0], B[1] - A[1])
    n = math.hypot(*uy)
    uy = (uy[0] / n, uy[1] / n)
    ux = (-uy[1], uy[0])  # x₁: clockwise from y₁ as seen (y down)
    d = (P1[0] - A[0], P1[1] - A[1])
    x1 = (d[0] * ux[0] + d[1] * ux[1]) * s
    y1 = (d[0] * uy[0] + d[1] * uy[1]) * s
    p1p, p1e = pts["P₁′"], pts["P₁″"]
    P1X, P1Y, P1Z = (p1p[1] - py) * s, (p1e[0] - ex) * s, (ey - p1e[1]) * s
    Ap, Ae, Op, Oe = pts["A′"], pts["A″"], pts["O′"], pts["O″"]
    c = math.sqrt((Ap[1] - Op[1]) ** 2 + (Ae[0] - Oe[0]) ** 2 + (Ae[1] - Oe[1]) ** 2) * s
    xp, x1p = pts["x"], pts["x₁"]
    h = math.atan2(-(xp[1] - A[1]), xp[0] - A[0]) - math.atan2(-(x1p[1] - A[1]), x1p[0] - A[0])
    theta = math.degrees((h + math.pi) % (2 * math.pi) - math.pi)
    return {"c": c, "x1": x1, "y1": y1, "X": P1X, "Y": P1Y, "Z": P1Z, "theta": theta}


@pytest.mark.parametrize("scale", [[], ["--scale", "1:3.852"]], ids=["auto", "paper-ratio"])
def test_svg_remeasured_agrees_with_analytic(tmp_path: Path, scale: list[str]) -> None:
    root = _svg(tmp_path, *scale)
    got = _remeasure(root)
    an = _analytic(PAPER)
    tol = 0.01 if not scale else 0.01 * 3.852
    for k in ("c", "x1", "y1"):
        assert got[k] == pytest.approx(an[k], abs=tol), k
    for k, v in zip("XYZ", an["P1"], strict=True):
        assert got[k] == pytest.approx(v, abs=tol), k
    assert got["theta"] == pytest.approx(an["theta_deg"], abs=0.25)


# -- the pencil Monte Carlo -----------------------------------------------------------------------


def test_pencil_monte_carlo_is_seeded_and_centred() -> None:
    from constructions.hashish_shebl.check import check

    values = dict(solver.DEFAULTS)
    a = check(values, pencil=0.2, samples=120, seed=7, scale="2:1").as_json()
    b = check(values, pencil=0.2, samples=120, seed=7, scale="2:1").as_json()
    c = check(values, pencil=0.2, samples=120, seed=8, scale="2:1").as_json()
    assert a == b
    assert a["pencil"]["stats"]["c"]["mean"] != c["pencil"]["stats"]["c"]["mean"]
    st_c = a["pencil"]["stats"]["c"]
    n = a["pencil"]["samples"] - a["pencil"]["failed"]
    # the mean of the noisy drawings is near the exact value (within 4 standard errors)
    assert abs(st_c["mean"] - a["analytic"]["c"]) < 4 * st_c["std"] / math.sqrt(n)
    lo, hi = st_c["ci95"]
    assert lo < a["analytic"]["c"] < hi
    assert st_c["half95"] == pytest.approx((hi - lo) / 2)
    assert abs(st_c["exact_minus_analytic"]) < 1e-9
    # the paper's graphical value placed in the spread: a z-score, not a yes/no that cannot fail
    assert st_c["paper_z"] == pytest.approx((24.9 - st_c["mean"]) / st_c["std"])
    assert set(a["pencil"]["stats"]) == {"c", "P1.X", "P1.Y", "P1.Z", "x1", "y1", "theta_deg"}
    assert a["pencil"]["params"]["P"] == [40.0, 30.0, 42.5] and a["pencil"]["units"]["theta_deg"] == "deg"
    assert "spoilt" in a["pencil"]["spoilt"]


def test_pencil_spread_shrinks_with_a_larger_drawing() -> None:
    from constructions.hashish_shebl.check import check

    values = dict(solver.DEFAULTS)
    small = check(values, pencil=0.2, samples=80, seed=1, scale="1:1").as_json()["pencil"]["stats"]["c"][
        "std"
    ]
    large = check(values, pencil=0.2, samples=80, seed=1, scale="4:1").as_json()["pencil"]["stats"]["c"][
        "std"
    ]
    assert large < small / 2


# -- the plate adapts to any valid configuration ---------------------------------------------------


# 12 examples: each lays out a plate short of issue 24's goals, which weighs several layouts
# (drafting.sheet.detail_plan.with_details); tests/test_leaders.py draws more configurations
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(configurations())
def test_plate_layout_adapts(g: Given) -> None:
    """Views apart, line work inside the drawing area, labels inside the frame and disjoint."""
    from drafting.render.svg import layout_plate, render_svg
    from drafting.sheet import Sheet, TitleBlock
    from drafting.sheet.layout import extents
    from plates.hashish_shebl import build

    values, _an = _drawable(g)
    sheet = Sheet("A3", "landscape")
    plate = build(values, sheet, None, TitleBlock("t"))
    elements = [e for s in plate.steps for e in s.elements]
    boxes = extents(elements)
    up, lo = boxes["elevation"], boxes["plan"]
    assert up.y1 <= lo.y0 + 1e-6 or plate.views[0].ground_line_y == plate.views[1].ground_line_y
    f = sheet.frame
    everything = extents(elements, skip=())
    for box in everything.values():
        assert f.x <= box.x0 and box.x1 <= f.right and f.y <= box.y0 and box.y1 <= f.bottom
    layout = layout_plate(plate)
    labels = [
        (p.bbox[0], p.bbox[1], p.bbox[0] + p.bbox[2], p.bbox[1] + p.bbox[3]) for p in layout.labels.values()
    ]
    for x0, y0, x1, y1 in labels:
        assert f.x <= x0 and x1 <= f.right and f.y <= y0 and y1 <= f.bottom
    for i, a in enumerate(labels):
        for b in labels[i + 1 :]:
            assert not (a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3])
    root = ET.fromstring(render_svg(plate, layout))
    assert root.get("data-scale")


def test_a_trace_far_off_stays_on_the_sheet() -> None:
    """ν = 35°, φ = 70° (issue 13): h_ρ meets the ground line far away. The layout moves the
    drawing over the sheet so that h_ρ is drawn at 1:1 (it used to be cut away with a note
    saying it lay wholly outside); every segment lies inside the frame."""
    from drafting.sheet import Sheet, TitleBlock
    from plates.hashish_shebl import _clip_notes, build

    values = {"nu": 35.0, "phi": 70.0, "P": (30.0, -20.0, 5.0), "Z0": 60.0, "xy": (10.0, 6.0)}
    plate = build(values, Sheet("A3", "landscape"), None, TitleBlock("t"))
    assert plate.scale.text == "1:1"
    assert not any("outside" in n for n in plate.notes)
    f = Sheet("A3", "landscape").frame
    traces = [e for s in plate.steps for e in s.elements if e.label == "h_ρ"]
    assert traces, "h_ρ is drawn"
    for s in plate.steps:
        for e in s.elements:
            if hasattr(e.shape, "q"):
                for p in (e.shape.p, e.shape.q):
                    assert f.x <= p.x <= f.right and f.y <= p.y <= f.bottom
    # where no layout could hold a labelled line, the plate would still say so
    assert any("h_ρ: wholly outside" in n for n in _clip_notes(("h_ρ",)))


@settings(max_examples=200, deadline=None)
@given(st.floats(-50, 150), st.floats(-50, 150), st.floats(-50, 150), st.floats(-50, 150))
def test_clip_segment_agrees_with_shapely(x0: float, y0: float, x1: float, y1: float) -> None:
    from shapely.geometry import LineString, box

    from drafting.core.geometry import Point, Segment
    from drafting.sheet import Rect
    from drafting.sheet.layout import clip_segment

    x0, y0, x1, y1 = (round(v, 2) for v in (x0, y0, x1, y1))
    assume(math.hypot(x1 - x0, y1 - y0) > 1e-3)
    # a segment running along an edge is in or out by rounding: not a meaningful case
    assume(not (y0 == y1 and y0 in (0, 80)) and not (x0 == x1 and x0 in (0, 100)))
    seg = Segment(Point(x0, y0), Point(x1, y1))
    got = clip_segment(seg, Rect(0, 0, 100, 80))
    want = LineString([(x0, y0), (x1, y1)]).intersection(box(0, 0, 100, 80))
    if got is None:
        assert want.is_empty or want.length < 1e-9
    else:
        assert got.length == pytest.approx(want.length, abs=1e-9)


def test_the_conditioning_note_is_typeset() -> None:
    """The plate's note letters a true minus and keeps ``σ = 0.1 mm`` and ``± 20°`` on one line."""
    from drafting.sheet.freetext import wrap
    from plates.hashish_shebl import _typeset

    line = _typeset("a careful pencil (σ = 0.1 mm) gives θ = -26.62 ± 20° (95 %); x-ray 3-4")
    assert "−26.62" in line and "x-ray 3-4" in line
    for width in range(20, 90, 3):
        for row in wrap([line], float(width), 3.5):
            assert not row.rstrip().endswith(("σ", "=", "±", "0.1")), (width, row)


def test_the_ground_lines_reach_the_traces() -> None:
    """ν = 35°, φ = 70°: v_ρ meets the elevation's ground line, h_ρ the plan's, far to the left
    of the drawing; each ground line is drawn on to that point (it used to stop 110 mm short)."""
    from drafting.core.geometry import Segment
    from drafting.sheet import Sheet, TitleBlock
    from drafting.tools.steps import LineClass
    from plates.hashish_shebl import build

    values = {"nu": 35.0, "phi": 70.0, "P": (30.0, -20.0, 5.0), "Z0": 60.0, "xy": (10.0, 6.0)}
    plate = build(values, Sheet("A3", "landscape"), None, TitleBlock("t"))
    elements = [e for s in plate.steps for e in s.elements]
    for trace in ("v_ρ", "h_ρ"):
        (t,) = [e.shape for e in elements if e.label == trace and isinstance(e.shape, Segment)]
        view = t.view
        grounds = [
            e.shape
            for e in elements
            if e.cls is LineClass.REFERENCE
            and isinstance(e.shape, Segment)
            and e.shape.view == view
            and abs(e.shape.p.y - e.shape.q.y) < 1e-9
        ]
        y = grounds[0].p.y
        # where the trace (produced) crosses the ground line's height
        k = (y - t.p.y) / (t.q.y - t.p.y)
        x = t.p.x + k * (t.q.x - t.p.x)
        drawn = [(min(g.p.x, g.q.x), max(g.p.x, g.q.x)) for g in grounds if abs(g.p.y - y) < 1e-9]
        assert any(lo <= x + 1e-6 and x - 1e-6 <= hi for lo, hi in drawn), (trace, x, drawn)
