"""The developments: the kernel's paper strip (``lay_off_arc``) and glue tab against vector
geometry, the four constructions against hand-worked cases and the analytic module (at the
defaults and over sampled solids and planes), the named bad inputs, and the plates."""

from __future__ import annotations

import math
import random
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest
from classic_support import run_cli, unchecked_operations
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from test_protocol_verify import verify

from constructions.developments import CONSTRUCTIONS
from constructions.developments import analytic as an
from constructions.protocol import Construction, flat
from constructions.protocol_json import protocol_json
from drafting.core import vec3 as v3
from drafting.core.geometry import Line, Point
from drafting.dg.developments import arc_length, glue_tab, lay_off_arc
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass, elements

BY_NAME = {c.name: c for c in CONSTRUCTIONS}


def assert_results_match(c: Construction, solve: Any, values: dict[str, Any], tol: float) -> None:
    """Every result the analytic solution has (l1 … ln of the n there are, and the rest) is read
    on the plate's frame, equal to it."""
    __tracebackhide__ = True
    got, want = flat(c.run(values, c.frame(values))[1]), flat(solve(values))
    keys = [r.key for r in c.results if r.key in want]
    assert len(keys) >= int(values["n"]) + 1
    for k in keys:
        assert got[k] == pytest.approx(want[k], abs=tol), k


SOLIDS = ("prism", "pyramid", "cylinder", "cone")

# ----------------------------------------------------------------------------------------------
# the kernel: the paper strip carries an arc's length, as vector geometry measures it


def _on_circle(o: Point, r: float, deg: float) -> Point:
    t = math.radians(deg)
    return Point(o.x + r * math.cos(t), o.y - r * math.sin(t), o.view)


@settings(max_examples=60, deadline=None)
@given(
    r=st.floats(5.0, 80.0),
    start=st.floats(-180.0, 180.0),
    turn=st.floats(1.0, 350.0),
    big=st.floats(5.0, 150.0),
    sign=st.sampled_from((1.0, -1.0)),
)
def test_the_strip_carries_a_base_arc_onto_a_sector_as_the_cone_rolls(
    r: float, start: float, turn: float, big: float, sign: float
) -> None:
    """A cone's base circle of radius r rolled on its development (a circle of radius L): the arc
    of θ on the base lands as the arc r·θ / L on the sector. In 3D: the base points r(cos, sin, 0)
    at the angle θ apart, the arc length r·θ from their vectors' angle; on the sheet: the angle
    the carried point makes at the sector's centre, times L."""
    d = Drafter()
    o = d.place(0.0, 0.0, "v")
    a, b = _on_circle(o, r, start), _on_circle(o, r, start + turn)
    a, b = d.place(a.x, a.y, "v"), d.place(b.x, b.y, "v")
    u = (math.cos(math.radians(start)), math.sin(math.radians(start)), 0.0)
    w = (math.cos(math.radians(start + turn)), math.sin(math.radians(start + turn)), 0.0)
    angle3 = math.acos(max(-1.0, min(1.0, v3.dot(u, w))))
    arc3 = r * (angle3 if turn % 360.0 <= 180.0 else 2 * math.pi - angle3)
    assert arc_length(o, a, b) == pytest.approx(arc3, rel=1e-9, abs=1e-9)
    assume(arc3 < 0.99 * 2 * math.pi * big)  # the sector less than a full turn
    c = d.place(200.0, 0.0, "v")
    s0 = d.place(200.0 + big, 0.0, "v")
    sector = d.compass(c, (c, s0), draw=False)
    p = lay_off_arc(d, sector, s0, o, a, b, sign=sign)
    assert math.hypot(p.x - c.x, p.y - c.y) == pytest.approx(big, rel=1e-12)
    got = math.radians((sign * (math.degrees(math.atan2(-(p.y - c.y), p.x - c.x)))) % 360.0)
    assert big * got == pytest.approx(arc3, rel=1e-9, abs=1e-8)


@settings(max_examples=40, deadline=None)
@given(r=st.floats(5.0, 60.0), turn=st.floats(1.0, 359.0), dx=st.floats(-1.0, 1.0), dy=st.floats(-1.0, 1.0))
def test_the_strip_lays_an_arc_along_a_line_and_the_protocol_verifies(
    r: float, turn: float, dx: float, dy: float
) -> None:
    """Along a straight stretch-out line the carried length is the arc's, r·θ; the protocol's
    ``lay_off_arc`` verifies, and fails when the point is moved by 0.01 mm."""
    if math.hypot(dx, dy) < 0.1:
        dx = 1.0
    d = Drafter()
    o = d.free(Point(0.0, 0.0, "v"))  # free points: a checker takes them as they are
    a = d.free(Point(r, 0.0, "v"))
    b = d.free(_on_circle(o, r, turn))
    s = d.free(Point(100.0, 50.0, "v"))
    t = d.free(Point(100.0 + 10 * dx, 50.0 + 10 * dy, "v"))
    line = d.ruler(s, t)
    p = lay_off_arc(d, line, s, o, a, b)
    assert math.hypot(p.x - s.x, p.y - s.y) == pytest.approx(r * math.radians(turn), rel=1e-12)
    assert Line(s, t).side(p) == pytest.approx(0.0, abs=1e-9)
    d.read_length("L", s, p, 1.0)
    doc = _doc(d)
    assert verify(doc) == []
    el = next(e for e in doc["elements"] if e["op"] == "lay_off_arc")
    el["shape"]["point"][0] += 0.01 * dx / math.hypot(dx, dy)  # 0.01 mm further along its line
    el["shape"]["point"][1] += 0.01 * dy / math.hypot(dx, dy)
    assert any("lay_off_arc" in p for p in verify(doc))


def test_the_strip_needs_its_arcs_end_on_the_arc() -> None:
    """The arc carried is the one about the centre from its start: an end off that circle (a
    chord's or a spiral's) is refused, however far along the heading it lies."""
    d = Drafter()
    o, a = d.free(Point(0.0, 0.0, "v")), d.free(Point(10.0, 0.0, "v"))
    b = d.free(Point(0.0, -10.0, "v"))
    s, t = d.free(Point(50.0, 0.0, "v")), d.free(Point(60.0, 0.0, "v"))
    lay_off_arc(d, d.ruler(s, t), s, o, a, b)
    doc = _doc(d)
    assert verify(doc) == []
    b_el = next(e for e in doc["elements"] if e["shape"].get("point") == [b.x, b.y])
    b_el["shape"]["point"] = [0.0, -12.0]  # on the same heading, off the circle
    assert any("not on the circle" in p for p in verify(doc))


def _doc(d: Drafter) -> dict[str, Any]:
    from constructions.protocol_json import element, reading

    steps = d.steps or (d.step(1, "the strip"),)
    return {
        "construction": "strip",
        "params": {},
        "scale": "1:1",
        "model_per_mm": 1.0,
        "given": {},
        "views": {},
        "elements": [element(op) for s in steps for op in s.log],
        "readings": [reading(r) for s in steps for r in s.readings],
    }


def test_a_tab_lies_on_the_far_side_of_its_seam() -> None:
    d = Drafter()
    a, b, inside = d.place(0.0, 0.0, "v"), d.place(0.0, -40.0, "v"), d.place(-20.0, -20.0, "v")
    glue_tab(d, a, b, inside, 8.0)
    step = d.step(1, "tab")
    tab = [e for e in step.elements if e.cls is LineClass.GLUE_TAB]
    assert len(tab) == 3
    seam = Line(a, b)
    for e in tab:
        for p in (e.shape.p, e.shape.q):  # type: ignore[union-attr]
            assert seam.side(p) * seam.side(inside) <= 1e-12
    assert max(abs(seam.side(e.shape.q)) for e in tab) == pytest.approx(8.0)  # type: ignore[union-attr]


# ----------------------------------------------------------------------------------------------
# the constructions against hand-worked cases


def test_prism_by_hand() -> None:
    """The square prism r = 10√2 (vertices at Y = O_Y ± 10√2 and O_Y), cut by Z = (Y + 20)/2: the
    edges at Y = 20 − 10√2, 20, 20 + 10√2 are cut at (40 ∓ 10√2)/2, 20; the perimeter is 4·20."""
    v = {
        "O": (30.0, 20.0),
        "r": 10 * math.sqrt(2),
        "H": 50.0,
        "n": 4,
        "M": -20.0,
        "P": (50.0, -20.0),
        "V": (60.0, 40.0),
    }
    r = an.solve_prism(v)
    assert r["l1"] == pytest.approx((40 - 10 * math.sqrt(2)) / 2, abs=1e-12)
    assert r["l2"] == pytest.approx(20.0, abs=1e-12) and r["l4"] == pytest.approx(20.0, abs=1e-12)
    assert r["l3"] == pytest.approx((40 + 10 * math.sqrt(2)) / 2, abs=1e-12)
    assert r["perimeter"] == pytest.approx(80.0, abs=1e-12)


def test_prism_cut_by_a_general_plane_by_hand() -> None:
    """Z = (X + Y)/2 + 5 (traces through M = (0, −10, 0), P = (60, −70, 0), V = (0, 70, 40)) on the
    square prism about (30, 20) with r = 10: its vertices (30, 10), (40, 20), (30, 30), (20, 20)
    are cut at 25, 35, 35, 25; the drafting, through the auxiliary elevation, reads the same."""
    v = {"O": (30.0, 20.0), "r": 10.0, "H": 50.0, "n": 4, "M": -10.0, "P": (60.0, -70.0), "V": (70.0, 40.0)}
    r = an.solve_prism(v)
    for key, want in (("l1", 25.0), ("l2", 35.0), ("l3", 35.0), ("l4", 25.0)):
        assert r[key] == pytest.approx(want, abs=1e-12), key
    assert_results_match(BY_NAME["development-prism"], an.solve_prism, v, 1e-9)


#: planes not ⊥ V: the edge view is an auxiliary elevation
GENERAL = {
    "prism": {"M": -24.0, "P": (60.0, -60.0), "V": (65.0, 44.5)},
    "cylinder": {"M": -24.0, "P": (60.0, -60.0), "V": (65.0, 44.5)},
    "pyramid": {"M": -12.0, "P": (70.0, -96.0), "V": (90.0, 25.5)},
    "cone": {"M": -12.0, "P": (70.0, -96.0), "V": (90.0, 25.5)},
}


@pytest.mark.parametrize("solid", SOLIDS)
def test_a_general_plane_is_drafted_in_an_auxiliary_elevation(solid: str) -> None:
    c = BY_NAME[f"development-{solid}"]
    assert c.solve is not None
    v = {**c.defaults, **GENERAL[solid]}
    assert_results_match(c, c.solve, v, 1e-9)
    steps, _ = c.run(v, c.frame(v))
    assert "aux" in {e.shape.view for e in elements(steps)}
    assert verify(protocol_json(c, v)) == []


#: Z = (X + Y)/2 + 5 by three of its points, one side a profile line (Q, U at Y = 10)
BY_POINTS = {"plane": "points", "Q": (20.0, 10.0, 20.0), "R": (40.0, 30.0, 40.0), "U": (30.0, 10.0, 25.0)}


def test_a_plane_by_three_points_is_the_plane_of_its_traces() -> None:
    """The prism of the hand-worked general plane, α now by three of its points: the traces are
    drafted through the sides' traces and the same lengths are read."""
    c = BY_NAME["development-prism"]
    v = {**c.defaults, "O": (30.0, 20.0), "r": 10.0, "H": 50.0, "n": 4, **BY_POINTS}
    got = flat(c.run(v, c.frame(v))[1])
    for key, want in (("l1", 25.0), ("l2", 35.0), ("l3", 35.0), ("l4", 25.0)):
        assert got[key] == pytest.approx(want, abs=1e-9), key
    assert verify(protocol_json(c, v)) == []


@pytest.mark.parametrize("solid", SOLIDS)
@pytest.mark.parametrize(
    "points",
    [
        BY_POINTS,
        {
            "plane": "points",
            "Q": (20.0, 10.0, 30.0),
            "R": (40.0, 30.0, 30.0),
            "U": (30.0, 50.0, 40.0),
        },  # QR horizontal
        {
            "plane": "points",
            "Q": (20.0, 10.0, 20.0),
            "R": (20.0, 40.0, 35.0),
            "U": (40.0, 30.0, 40.0),
        },  # QR frontal
    ],
    ids=["profile side", "horizontal side", "frontal side"],
)
def test_three_points_draft_as_their_analytic_plane(solid: str, points: dict[str, Any]) -> None:
    c = BY_NAME[f"development-{solid}"]
    assert c.solve is not None
    v = {**c.defaults, **points}
    want = flat(c.solve(v))
    got = flat(c.run(v, c.frame(v))[1])
    for k in want:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k
    assert verify(protocol_json(c, v)) == []


@pytest.mark.parametrize("solid", SOLIDS)
def test_the_default_traces_and_the_default_points_are_one_plane(solid: str) -> None:
    c = BY_NAME[f"development-{solid}"]
    assert c.solve is not None
    assert flat(c.solve({**c.defaults, "plane": "points"})) == pytest.approx(
        flat(c.solve(c.defaults)), abs=1e-9
    )


def test_cone_by_hand() -> None:
    """r = 30, H = 40: the slant is 50 and the sector 360·30/50 = 216°; a plane through the
    contour generators' midpoints at the same height (Z = 20) would be horizontal, so cut by
    Z = (Y − M)/2 instead and check the left contour generator: from (Y 10, Z 0) to (40, 40), it
    meets Z = (Y + 10)/2 at t with 40t = (10 + 30t + 10)/2, t = 0.4: 0.4·50 = 20 below the cut."""
    v = {"O": (50.0, 40.0), "r": 30.0, "H": 40.0, "n": 12, "M": -10.0, "P": (60.0, -10.0), "V": (70.0, 40.0)}
    r = an.solve_cone(v)
    assert r["slant"] == pytest.approx(50.0, abs=1e-12)
    assert r["sector_deg"] == pytest.approx(216.0, abs=1e-12)
    assert r["l1"] == pytest.approx(20.0, abs=1e-12)


@pytest.mark.parametrize("solid", SOLIDS)
def test_the_drafted_development_reads_the_analytic_values(solid: str) -> None:
    c = BY_NAME[f"development-{solid}"]
    assert c.solve is not None
    assert_results_match(c, c.solve, c.defaults, 1e-9)
    steps, result = c.run(c.defaults, c.frame(c.defaults))
    assert unchecked_operations(steps) == []
    n = c.defaults["n"]
    assert {f"l{i}" for i in range(1, n + 1)} <= set(result)


def test_the_flat_cone_over_180_degrees_reads_its_sector() -> None:
    """H = 40, r = 30: θ = 216° (the protractor reads the reflex angle)."""
    c = BY_NAME["development-cone"]
    v = {"O": (50.0, 40.0), "r": 30.0, "H": 40.0, "n": 12, "M": -10.0, "P": (60.0, -10.0), "V": (70.0, 40.0)}
    assert c.solve is not None
    assert_results_match(c, c.solve, v, 1e-9)


@pytest.mark.parametrize("solid", SOLIDS)
@settings(max_examples=6, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_sampled_developments_read_the_analytic_values(solid: str, seed: int) -> None:
    c = BY_NAME[f"development-{solid}"]
    assert c.sample is not None and c.solve is not None
    values = {**c.defaults, **c.sample(random.Random(seed))}
    assert_results_match(c, c.solve, values, 1e-9)


@pytest.mark.parametrize("solid", SOLIDS)
def test_the_development_closes_as_the_model_needs(solid: str) -> None:
    """The development's outline: the base line's length is the base's perimeter (prism: n sides;
    cylinder: 2πr) or lies on the sector of radius the slant (pyramid, cone), read on the sheet."""
    c = BY_NAME[f"development-{solid}"]
    v = c.defaults
    got = flat(c.run(v, c.frame(v))[1])
    if solid == "cylinder":
        assert got["width"] == pytest.approx(2 * math.pi * v["r"], abs=1e-9)
    if solid in ("pyramid", "cone"):
        assert got["edge" if solid == "pyramid" else "slant"] == pytest.approx(
            math.hypot(v["r"], v["H"]), abs=1e-9
        )
    if solid == "cone":
        assert got["sector_deg"] == pytest.approx(360 * v["r"] / math.hypot(v["r"], v["H"]), abs=1e-9)


@pytest.mark.parametrize("solid", SOLIDS)
def test_the_development_draws_fold_lines_and_a_glue_tab(solid: str) -> None:
    c = BY_NAME[f"development-{solid}"]
    steps, _ = c.run(c.defaults, c.frame(c.defaults))
    classes = {e.cls for e in elements(steps)}
    # the tabs' seams fold (on a curved surface too; its generators: tests/test_development_nets.py)
    assert LineClass.GLUE_TAB in classes and LineClass.FOLD in classes


@pytest.mark.parametrize(
    ("solid", "change", "words"),
    [
        ("prism", {"V": "80,0"}, "V lies on the ground line"),
        ("prism", {"V": "-5,30"}, "α is vertical"),  # Y_V = M
        ("prism", {"P": "0,10"}, "P lies on the ground line"),
        ("prism", {"O": "20,40"}, "in front of the vertical plane"),
        ("prism", {"V": "80,200"}, "not between the base"),
        ("cone", {"M": "35"}, "not between the base"),
        ("pyramid", {"n": "2"}, "must lie in 3 … 12"),
        ("cylinder", {"r": "-1"}, "must be > 0"),
        ("prism", {"plane": "points", "U": "35,30,30"}, "vertical"),
        ("prism", {"plane": "points", "U": "35,30,26.25"}, "lie on one line"),  # the midpoint of QR
        (
            "prism",
            {"plane": "points", "Q": "20,15,10", "R": "50,45,10", "U": "10,15,10"},
            "parallel to the ground line",
        ),
        ("prism", {"plane": "lines"}, "must be traces or points"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(
    capsys: pytest.CaptureFixture[str], solid: str, change: dict[str, str], words: str
) -> None:
    args = [x for k, val in change.items() for x in ("--param", f"{k}={val}")]
    code, _, err = run_cli(capsys, "solve", f"development-{solid}", *args)
    assert code == 2
    assert words in err and err.count("\n") == 1, err


@pytest.mark.parametrize("solid", SOLIDS)
def test_the_protocol_verifies(solid: str) -> None:
    c = BY_NAME[f"development-{solid}"]
    doc = protocol_json(c, c.defaults)
    assert verify(doc) == []
    assert any(e["op"] == "lay_off_arc" for e in doc["elements"]) == (solid in ("cylinder", "cone"))


def test_the_plate_is_at_1_to_1_on_a3_with_its_line_classes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, _ = run_cli(capsys, "build", "development-cone", "--format", "svg", "--out", str(tmp_path))
    assert code == 0
    root = ET.parse(tmp_path / "development-cone.svg").getroot()
    assert root.get("width") == "420mm" and root.get("height") == "297mm"
    text = (tmp_path / "development-cone.svg").read_text()
    assert "1:1" in text and "glue_tab" in text
