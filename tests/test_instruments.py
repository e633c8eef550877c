"""The draughtsman's instruments (:class:`drafting.tools.instruments.Drafter`), the step log and the
pencil model.

Each instrument is checked against the plain geometry it stands for, the log against what each
operation must record (shape, line class, label, step, stable id), and the pencil against its
promise: σ = 0 is exact and deterministic, σ > 0 is seeded, and the spread of a re-drawn reading
grows in proportion to σ.
"""

from __future__ import annotations

import math
import statistics

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, NoIntersection
from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Segment
from drafting.tools.instruments import (
    CAREFUL_SIGMA_MM,
    EXACT,
    OVERRUN,
    Drafter,
    GivenValue,
    Pencil,
    angle_sigma,
)
from drafting.tools.steps import LineClass, Step, elements, protocol, readings

C = LineClass
SETTINGS = settings(max_examples=150, deadline=None)
coord = st.floats(-200.0, 200.0)
pts = st.builds(Point, coord, coord, st.just("plan"))


def close(p: Point, q: Point, tol: float = 1e-9) -> bool:
    return p.view == q.view and math.hypot(p.x - q.x, p.y - q.y) <= tol


# ----------------------------------------------------------------------------------------------
# ruler and set square


def test_ruler_draws_the_line_a_little_beyond_its_points() -> None:
    d = Drafter()
    p, q = Point(0, 0, "plan"), Point(30, 40, "plan")
    line = d.ruler(p, q, C.GIVEN, "l")
    assert line == Line(p, q)
    (el,) = d.step(1, "ruler").elements
    assert (el.cls, el.label, el.step, el.id) == (C.GIVEN, "l", 1, "s1-e1")
    assert isinstance(el.shape, Segment)
    assert el.shape.length == pytest.approx(50 + 2 * OVERRUN)
    assert line.param(el.shape.p) == pytest.approx(-OVERRUN) and line.param(el.shape.q) == pytest.approx(
        50 + OVERRUN
    )


def test_line_through_is_drawn_only_as_far_as_it_is_used() -> None:
    d = Drafter()
    a = d.line_through(Point(0, 0), Point(10, 0), C.AUXILIARY, "a")
    assert d.step(1, "nothing yet").elements == ()
    b = d.ruler(Point(25, -5), Point(25, 5))
    x = d.intersect(a, b)
    assert (x.x, x.y) == pytest.approx((25, 0))
    drawn = {e.label: e for e in d.step(2, "used").elements}
    seg = drawn["a"].shape
    assert isinstance(seg, Segment) and drawn["a"].cls == C.AUXILIARY
    assert (a.param(seg.p), a.param(seg.q)) == pytest.approx((-OVERRUN, 25 + OVERRUN))
    # extending further draws only the new part
    d.extend(a, Point(40, 3))
    (more,) = d.step(3, "extended").elements
    assert isinstance(more.shape, Segment)
    assert (a.param(more.shape.p), a.param(more.shape.q)) == pytest.approx((25 + OVERRUN, 40 + OVERRUN))
    d.extend(a, Point(10, 0))  # already drawn that far: nothing
    assert d.step(4, "nothing").elements == ()


def test_line_through_a_line_already_drawn_unlabelled_draws_it_again_with_its_label() -> None:
    """A result line that coincides with a construction line drawn before (a trace that is also
    a recall line) must still be drawn with its class and label."""
    d = Drafter()
    p, q = Point(0, 0), Point(0, 10)
    d.ruler(p, q)  # a recall line, construction class, no label
    same = d.line_through(p, q, C.RESULT, "h")
    assert same == Line(p, q)
    labelled = [e for e in d.step(1, "t").elements if e.label == "h"]
    assert len(labelled) == 1 and labelled[0].cls == C.RESULT
    seg = labelled[0].shape
    assert isinstance(seg, Segment) and seg.length == pytest.approx(10 + 2 * OVERRUN)


@SETTINGS
@given(pts, pts, pts)
def test_parallel_and_perpendicular_through_a_point(p: Point, q: Point, r: Point) -> None:
    assume(g.distance(p, q) > 1.0)
    d = Drafter()
    line = Line(p, q)
    par = d.parallel(line, r, reach=q)
    per = d.perpendicular(line, r)
    u = np.array(line.direction)
    assert par.p == r and per.p == r
    assert np.array(par.direction) == pytest.approx(u, abs=1e-12)
    assert float(np.dot(per.direction, u)) == pytest.approx(0.0, abs=1e-12)
    f = d.foot(r, line, label="F")
    expected = np.array([p.x, p.y]) + np.dot(np.array([r.x - p.x, r.y - p.y]), u) * u
    assert (f.x, f.y) == pytest.approx(tuple(expected), abs=1e-9 * 400)
    assert d.step(1, "t").labelled()["F"].shape == f


def test_perpendicular_is_drawn_through_its_foot_and_parallel_to_its_reach() -> None:
    d = Drafter()
    base = d.ruler(Point(0, 0), Point(10, 0))
    perp = d.perpendicular(base, Point(30, -20))  # the foot (30, 0) lies beyond base's drawn end
    par = d.parallel(base, Point(0, -5), reach=Point(50, -5))
    segs = [e.shape for e in d.step(1, "t").elements if isinstance(e.shape, Segment)]

    def on(line: Line) -> list[tuple[float, float]]:
        """The drawn parameter ranges of the segments lying on ``line``."""
        return [
            (min(line.param(s.p), line.param(s.q)), max(line.param(s.p), line.param(s.q)))
            for s in segs
            if abs(line.side(s.p)) < 1e-9 and abs(line.side(s.q)) < 1e-9
        ]

    # the base line was extended to the foot, the perpendicular drawn from its point to the foot
    assert max(hi for _, hi in on(base)) == pytest.approx(30 + OVERRUN)
    foot_t = perp.param(Point(30, 0))
    assert any(lo <= foot_t <= hi for lo, hi in on(perp))
    assert any(lo <= 0 <= hi for lo, hi in on(perp))
    assert max(hi for _, hi in on(par)) == pytest.approx(50 + OVERRUN)


# ----------------------------------------------------------------------------------------------
# compass and divider


def test_compass_takes_its_radius_as_a_number_or_between_two_points() -> None:
    d = Drafter()
    c1 = d.compass(Point(1, 2), 5.0, label="k")
    c2 = d.compass(Point(1, 2), (Point(0, 0), Point(3, 4)))
    c3 = d.compass(Point(1, 2), 7.0, draw=False)
    assert c1 == Circle(Point(1, 2), 5.0) and c2 == Circle(Point(1, 2), 5.0) and c3.radius == 7.0
    els = d.step(1, "t").elements
    assert [e.shape for e in els] == [c1, c2] and els[0].label == "k"
    with pytest.raises(GeometryError, match="needs a radius > 0"):
        d.compass(Point(0, 0), (Point(1, 1), Point(1, 1)))


@SETTINGS
@given(pts, pts, pts, pts, st.sampled_from([1.0, -1.0]))
def test_divider_transfers_a_length_along_a_line(a: Point, b: Point, p: Point, q: Point, sign: float) -> None:
    assume(g.distance(p, q) > 1.0)
    d = Drafter()
    on = Line(p, q)
    start = on.at(7.0)
    x = d.divider(a, b, on, start, sign, label="X")
    assert abs(on.side(x)) <= 1e-9 * 400
    assert on.param(x) - on.param(start) == pytest.approx(sign * g.distance(a, b), abs=1e-9 * 400)
    y = d.lay_off(on, start, -12.5)
    assert on.param(y) - on.param(start) == pytest.approx(-12.5, abs=1e-9 * 400)
    assert d.step(1, "t").labelled()["X"].shape == x


# ----------------------------------------------------------------------------------------------
# intersections through the drafter


def test_intersect_dispatches_on_the_element_kinds_and_picks_a_root() -> None:
    d = Drafter()
    line = Line(Point(-10, 0), Point(10, 0))
    circle = Circle(Point(0, 0), 5.0)
    assert d.intersect(line, Line(Point(3, -3), Point(3, 3))) == Point(3.0, 0.0)
    right = d.intersect(line, circle, nearest_to=Point(9, 1))
    left = d.intersect(circle, line, nearest_to=Point(-9, 1))  # either order
    assert (right.x, left.x) == pytest.approx((5.0, -5.0))
    up = d.intersect(circle, Circle(Point(6, 0), 5.0), side_of=(line, Point(0, -1)), label="U", cls=C.RESULT)
    assert (up.x, up.y) == pytest.approx((3.0, -4.0))  # up the sheet: y < 0
    e = Ellipse.from_axes(Point(0, 0), 8.0, 2.0)
    on_e = d.intersect(Line(Point(0, -10), Point(0, 10)), e, nearest_to=Point(0, 10))
    assert (on_e.x, on_e.y) == pytest.approx((0.0, 2.0))
    with pytest.raises(GeometryError, match="no intersection routine for Ellipse and Circle"):
        d.intersect(e, circle, nearest_to=Point(0, 0))
    with pytest.raises(NoIntersection, match="misses the circle"):
        d.intersect(Line(Point(-10, 9), Point(10, 9)), circle, nearest_to=Point(0, 0))
    step = d.step(1, "t")
    assert step.labelled()["U"].cls == C.RESULT and step.labelled()["U"].shape == up


# ----------------------------------------------------------------------------------------------
# protractor


@SETTINGS
@given(pts, pts, st.floats(-179.0, 179.0))
def test_lay_off_angle_and_read_angle_agree(vertex: Point, frm: Point, angle: float) -> None:
    assume(g.distance(vertex, frm) > 1.0)
    d = Drafter()
    line = d.lay_off_angle(vertex, frm, angle, reach=20.0)
    assert line.p == vertex
    assert g.distance(vertex, line.q) == pytest.approx(20.0)
    expected = (g.heading(vertex, frm) + angle + 180) % 360 - 180
    got = g.heading(vertex, line.q)
    assert abs((got - expected + 180) % 360 - 180) <= 1e-9
    assert d.read_angle("a", vertex, frm, line.q) == pytest.approx(angle, abs=1e-9)
    (r,) = d.step(1, "t").readings
    assert (r.name, r.unit, r.instrument, r.step) == ("a", "deg", "protractor", 1)


def test_read_angle_is_signed_counter_clockwise_as_seen_and_draws_its_arc() -> None:
    d = Drafter()
    o = Point(0, 0)
    assert d.read_angle("up", o, Point(10, 0), Point(0, -10)) == pytest.approx(90.0)  # up the sheet
    assert d.read_angle("down", o, Point(10, 0), Point(0, 10)) == pytest.approx(-90.0)
    assert d.read_angle("flat", o, Point(10, 0), Point(-10, 0)) == 180.0  # (−180°, 180°]
    assert d.read_angle("flat2", o, Point(-10, 0), Point(10, 0)) == 180.0
    els = d.step(1, "t").elements
    arcs = [e.shape for e in els if isinstance(e.shape, Arc)]
    assert len(arcs) == 4 and all(e.cls == C.DIMENSION for e in els if isinstance(e.shape, Arc))
    assert (arcs[0].start_deg, arcs[0].sweep_deg) == pytest.approx((0.0, 90.0))


# ----------------------------------------------------------------------------------------------
# scale


def test_scale_readings_apply_the_views_scale() -> None:
    d = Drafter()
    a, b = Point(10, 10), Point(13, 14)
    assert d.read_length("ab", a, b, 2.5, "m") == pytest.approx(12.5)
    line = Line(Point(0, 0), Point(10, 0))  # pointing right: left as seen is up the sheet
    assert d.read_offset("h_up", Point(4, -3), line, 2.0) == pytest.approx(6.0)
    assert d.read_offset("h_down", Point(4, 3), line, 2.0) == pytest.approx(-6.0)
    assert d.read_along("t", Point(2, 5), Point(9, -7), line, 3.0) == pytest.approx(21.0)
    assert not hasattr(d, "record")  # no number gets into the readings without being measured
    step = d.step(1, "t")
    got = {r.name: (r.value, r.unit, r.instrument, r.measure) for r in step.readings}
    assert got["ab"] == (pytest.approx(12.5), "m", "scale", "distance")
    assert got["h_up"][0] == pytest.approx(6.0) and got["t"][3] == "coordinate"
    assert step.ops == ()  # readings are listed from the readings, not as operations
    # each reading names what it measured: the two points; the point, the axis line, the origin
    ops = {o.id: o for o in step.log}
    r = {x.name: x for x in step.readings}
    assert [ops[i].shape for i in r["ab"].of] == [a, b]
    p, axis, origin = (ops[i].shape for i in r["h_up"].of)
    assert p == Point(4, -3) and isinstance(axis, Line) and origin == Point(4.0, 0.0)
    assert axis.param(p) - axis.param(origin) == pytest.approx(6.0 / 2.0)  # the left side is +


# ----------------------------------------------------------------------------------------------
# the step log


def little_construction(pencil: Pencil = EXACT) -> tuple[Step, ...]:
    d = Drafter(pencil)
    a = d.place(0, 0, "plan", "A")
    b = d.place(40, 30, "plan", "B")
    ab = d.ruler(a, b, C.GIVEN)
    d.step(1, "Place A and B; draw AB.")
    c = d.compass(a, 20.0)
    m = d.intersect(ab, c, nearest_to=b, label="M", cls=C.RESULT)
    d.read_length("AM", a, m, 2.0, "m")
    d.step(2, "Mark M on AB at 20 mm from A.")
    perp = d.perpendicular(ab, m)
    x = d.lay_off(perp, m, 15.0, label="X")
    d.read_angle("MAX", a, m, x)
    d.polyline((a, m, x), C.HIDDEN, "poly")
    d.step(3, "Raise the perpendicular at M; X at 15 mm.")
    return d.steps


def test_the_log_records_class_label_step_and_a_stable_id() -> None:
    steps = little_construction()
    assert [s.number for s in steps] == [1, 2, 3]
    assert steps[0].text == "Place A and B; draw AB."
    els = elements(steps)
    assert [e.id for e in steps[1].elements] == [f"s2-e{k}" for k in range(1, len(steps[1].elements) + 1)]
    assert all(e.step == s.number for s in steps for e in s.elements)
    lab = {e.label: e for e in els if e.label}
    assert lab["A"].cls == C.GIVEN and isinstance(lab["A"].shape, Point)
    assert lab["M"].cls == C.RESULT and lab["M"].step == 2
    assert lab["X"].cls == C.CONSTRUCTION and lab["X"].step == 3
    assert lab["poly"].cls == C.HIDDEN and isinstance(lab["poly"].shape, Polyline)
    # a prefix of the steps is a construction too: it holds only what those steps drew
    assert {e.label for e in elements(steps[:2]) if e.label} == {"A", "B", "M"}
    assert set(readings(steps[:2])) == {"AM"}
    assert readings(steps)["AM"].value == pytest.approx(40.0)
    # X lies clockwise from M as seen (down the sheet): the protractor reads a negative angle
    assert readings(steps)["MAX"].value == pytest.approx(-math.degrees(math.atan2(15, 20)))
    # the ids are the same on every run
    assert [e.id for e in elements(little_construction())] == [e.id for e in els]


def test_steps_close_in_order() -> None:
    d = Drafter()
    d.step(1, "one")
    with pytest.raises(ValueError, match="step 3 closed while step 2 is open"):
        d.step(3, "three")


def test_readings_by_name_keep_the_last_one() -> None:
    d = Drafter()
    d.read_length("c", Point(0, 0), Point(1, 0), 1.0)
    d.step(1, "a")
    d.read_length("c", Point(0, 0), Point(2, 0), 1.0)
    d.step(2, "b")
    assert readings(d.steps)["c"].value == 2.0 and readings(d.steps)["c"].step == 2


def test_protocol_text() -> None:
    steps = little_construction()
    lines = protocol(steps).splitlines()
    assert lines == [
        "1. Place A and B; draw AB.",
        "   drawn: point (given): A, B",
        "   elements: 3 given",
        "2. Mark M on AB at 20 mm from A.",
        "   drawn: point (result): M",
        "   elements: 1 construction, 1 result",
        "   read: AM = 40.0000 m (with the scale)",
        "3. Raise the perpendicular at M; X at 15 mm.",
        "   drawn: point (construction): X",
        "   drawn: polyline (hidden): poly",
        lines[10],
        "   read: MAX = -36.8699° (with the protractor)",
    ]
    assert lines[10].startswith("   elements: ") and "1 dimension" in lines[10] and "1 hidden" in lines[10]
    no_unit = protocol((Step(7, "t", readings=(readings(steps)["AM"].__class__("n", 2.0, "", "scale", 7),)),))
    assert no_unit.splitlines()[-1] == "   read: n = 2.0000 (with the scale)"


# ----------------------------------------------------------------------------------------------
# the pencil


def values(steps: tuple[Step, ...]) -> dict[str, float]:
    return {k: r.value for k, r in readings(steps).items()}


def shapes(steps: tuple[Step, ...]) -> list[object]:
    return [e.shape for e in elements(steps)]


def test_sigma_zero_is_exact_and_deterministic() -> None:
    assert EXACT.exact and Pencil(0.0, 0.0, seed=99).exact and not Pencil(0.1).exact
    a, b = little_construction(), little_construction(Pencil(0.0, 0.0, seed=12345))
    assert shapes(a) == shapes(b) and values(a) == values(b)
    # exact: the readings are those of plain geometry
    m = g.pick(
        g.intersect_line_circle(
            Line(Point(0, 0, "plan"), Point(40, 30, "plan")), Circle(Point(0, 0, "plan"), 20.0)
        ),
        nearest_to=Point(40, 30, "plan"),
    )
    assert values(a)["AM"] == 2.0 * g.distance(Point(0, 0, "plan"), m)
    assert values(a)["MAX"] == pytest.approx(-math.degrees(math.atan2(15, 20)), abs=1e-12)


def test_a_seeded_pencil_is_reproducible_and_seeds_differ() -> None:
    p = Pencil(sigma_mm=0.2, sigma_deg=0.1, seed=7)
    a, b = little_construction(p), little_construction(p)
    assert shapes(a) == shapes(b) and values(a) == values(b)
    c = little_construction(Pencil(sigma_mm=0.2, sigma_deg=0.1, seed=8))
    assert values(c)["AM"] != values(a)["AM"] and values(c)["MAX"] != values(a)["MAX"]
    exact = values(little_construction())
    assert values(a)["AM"] != exact["AM"]


def test_each_marking_operation_is_perturbed_and_mark_is_not() -> None:
    d = Drafter(Pencil(sigma_mm=0.3, sigma_deg=0.2, seed=3))
    assert d.place(10, 10, "plan") != Point(10, 10, "plan")
    line = Line(Point(0, 0), Point(10, 0))
    x = d.intersect(line, Line(Point(5, -5), Point(5, 5)))
    assert x != Point(5.0, 0.0)
    assert d.lay_off(line, Point(0, 0), 7.0) != line.at(7.0)
    assert d.compass(Point(0, 0), 5.0).radius != 5.0
    assert d.read_length("l", Point(0, 0), Point(3, 4), 1.0) != 5.0
    assert d.read_angle("a", Point(0, 0), Point(1, 0), Point(0, -1)) != 90.0
    laid = d.lay_off_angle(Point(0, 0), Point(1, 0), 30.0)
    assert g.heading(laid.p, laid.q) != pytest.approx(30.0, abs=1e-9)
    p = Point(1, 2)
    assert d.mark(p) == p  # marking a point already found draws it where it is


def test_a_pencil_without_angle_noise_lays_off_angles_exactly() -> None:
    d = Drafter(Pencil(sigma_mm=0.5, sigma_deg=0.0, seed=1))
    laid = d.lay_off_angle(Point(0, 0), Point(1, 0), 30.0)
    assert g.heading(laid.p, laid.q) == pytest.approx(30.0, abs=1e-12)
    assert d.read_angle("a", Point(0, 0), Point(1, 0), laid.q) == pytest.approx(30.0, abs=1e-12)


def redrawn_length(sigma: float, seed: int) -> float:
    """Place A and B, read |AB| with the scale: three placements/readings of noise σ."""
    d = Drafter(Pencil(sigma_mm=sigma, sigma_deg=0.0, seed=seed))
    a, b = d.place(0, 0, "plan"), d.place(50, 0, "plan")
    return d.read_length("AB", a, b, 2.0)


def redrawn_angle(sigma_deg: float, seed: int) -> float:
    d = Drafter(Pencil(sigma_mm=0.0, sigma_deg=sigma_deg, seed=seed))
    line = d.lay_off_angle(Point(0, 0), Point(1, 0), 40.0)
    return d.read_angle("a", Point(0, 0), Point(1, 0), line.q)


@pytest.mark.parametrize("sigma", [0.05, 0.2, 0.8])
def test_the_spread_of_a_redrawn_reading_scales_with_sigma(sigma: float) -> None:
    n = 1500
    lengths = [redrawn_length(sigma, seed) for seed in range(n)]
    # the along-line noise of the two points and of the reading: √3 σ mm, times the scale 2
    assert statistics.stdev(lengths) == pytest.approx(2.0 * math.sqrt(3) * sigma, rel=0.08)
    assert statistics.fmean(lengths) == pytest.approx(
        100.0, abs=4 * 2.0 * math.sqrt(3) * sigma / math.sqrt(n)
    )
    # an angle laid off and read again: two angle errors of σ each
    angles = [redrawn_angle(sigma, seed) for seed in range(n)]
    assert statistics.stdev(angles) == pytest.approx(math.sqrt(2) * sigma, rel=0.08)


def redrawn_offset(sigma: float, seed: int) -> float:
    """Place P and read its offset from a line: linear in the pencil's deviates."""
    d = Drafter(Pencil(sigma_mm=sigma, sigma_deg=0.0, seed=seed))
    p = d.place(10, -20, "plan")
    return d.read_offset("h", p, Line(Point(0, 0, "plan"), Point(10, 0, "plan")), 2.0)


def test_the_spread_is_proportional_to_sigma_across_sigmas() -> None:
    seeds = range(800)
    errors = {s: [redrawn_offset(s, k) - 40.0 for k in seeds] for s in (0.1, 0.4)}
    # the same seeds draw the same normal deviates, and an offset is linear in them: each error,
    # hence the spread, is exactly proportional to σ
    assert errors[0.4] == pytest.approx([4 * e for e in errors[0.1]], rel=1e-9, abs=1e-12)
    assert statistics.stdev(errors[0.1]) == pytest.approx(2.0 * math.sqrt(2) * 0.1, rel=0.08)


def test_every_hand_movement_is_noisy_and_nothing_is_with_sigma_zero() -> None:
    """Placing, every ruler and set-square line (parallels, perpendiculars, recall lines), every
    compass opening and divider transfer, every reading: each is perturbed by the pencil."""
    from drafting.dg.monge import MongeFrame

    def moves(pencil: Pencil) -> dict[str, object]:
        d = Drafter(pencil)
        frame = MongeFrame(100.0, 100.0, 120.0, 1.0)
        P = frame.place(d, (10.0, 20.0, 30.0), "P")
        ref = frame.ground_elev
        a, b = Point(0, 0, "elevation"), Point(40, -10, "elevation")
        return {
            "place": P.elev,
            "free": d.free(Point(50, 50, "elevation")),
            "ruler": d.ruler(a, b),
            "parallel": d.parallel(ref, b).direction,
            "perpendicular": d.perpendicular(ref, b).direction,
            "recall": frame.recall(d, P.elev).direction,
            "set square": d.line_through(a, a.moved(0, -10), perpendicular_to=ref).direction,
            "compass": d.compass(a, (a, b)).radius,
            "divider": d.divider(a, b, ref, ref.p),
            "lay off": d.lay_off(ref, ref.p, GivenValue(12.0, "12")),
            "angle": d.lay_off_angle(a, b, GivenValue(30.0, "30")).direction,
            "length read": d.read_length("l", a, b, 1.0),
            "angle read": d.read_angle("t", a, b, Point(0, -10, "elevation")),
        }

    exact, careful = moves(EXACT), moves(Pencil.careful(7))
    assert moves(Pencil(0.0, 0.0, seed=7)) == exact
    assert [k for k in exact if exact[k] == careful[k]] == []


def test_the_careful_draughtsman() -> None:
    """σ = 0.1 mm (half a thin line, what the eye resolves at reading distance); σ_angle is the
    same 0.1 mm on a 50 mm protractor."""
    assert CAREFUL_SIGMA_MM == 0.1 and angle_sigma(0.1) == pytest.approx(math.degrees(0.1 / 50))
    p = Pencil.careful(seed=4)
    assert (p.sigma_mm, p.sigma_deg, p.seed) == (0.1, angle_sigma(0.1), 4) and not p.exact


def test_noise_in_chosen_steps_only() -> None:
    def run(pencil: Pencil) -> tuple[float, float]:
        d = Drafter(pencil)
        a = d.place(0, 0, "plan")
        d.step(1, "a")
        b = d.place(30, 0, "plan")
        d.step(2, "b")
        return a.x, b.x

    assert run(Pencil(0.2, 0.0, 3, steps=frozenset({2})))[0] == 0.0
    assert run(Pencil(0.2, 0.0, 3, steps=frozenset({2})))[1] != 30.0
    assert run(Pencil(0.2, 0.0, 3, steps=frozenset({1})))[1] == 30.0


def test_the_log_names_inputs_groups_and_amounts() -> None:
    d = Drafter()
    a = d.place(0, 0, "plan", "A")
    line = d.ruler(a, d.free(Point(10, 0, "plan")))
    with d.group("a compound operation"):
        c = d.compass(a, GivenValue(5.0, "r"))
        x = d.intersect(line, c, nearest_to=Point(9, 0, "plan"), label="X")
    y = d.divider(a, x, line, x)
    step = d.step(1, "t")
    ops = {o.id: o for o in step.log}
    by_shape = {o.shape: o for o in step.log}
    inter = by_shape[x]
    assert inter.op == "intersect" and inter.label == "X" and inter.group == "a compound operation"
    assert [ops[i].op for i in inter.inputs] == ["line", "circle"]
    circle = ops[inter.inputs[1]]
    assert circle.amount is not None and circle.amount.given == "r" and ops[circle.inputs[0]].shape == a
    lay = by_shape[y]
    assert lay.op == "lay_off" and lay.amount is not None and lay.amount.between == (by_shape[a].id, inter.id)
    # a raw value handed to an instrument is logged as unlogged
    d.read_length("raw", a, Point(3, 4, "plan"), 1.0)
    raw = d.step(2, "raw")
    assert [o.op for o in raw.log] == ["unlogged"] and raw.readings[0].of[1] == raw.log[0].id
