"""The 2D sheet geometry of :mod:`drafting.core.geometry` against direct numpy computation.

Conventions under test: sheet mm, y *down*; a heading is the sheet angle counter-clockwise as
seen, from +x; the left side of p→q (as seen) is positive. Every intersection routine is checked
against a numpy solution over hypothesis-generated elements, and every degenerate case against
its named error and message.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, MongeError, NoIntersection, Parallel, Tangent, ViewMismatch
from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Segment

SETTINGS = settings(max_examples=200, deadline=None)
TOL = 1e-9  # relative to the sheet size (coordinates up to a few hundred mm)
SIZE = 400.0

coord = st.floats(-200.0, 200.0)


def points(view: str = "plan") -> st.SearchStrategy[Point]:
    return st.builds(Point, coord, coord, st.just(view))


def arr(p: Point) -> np.ndarray:
    return np.array([p.x, p.y])


def near(p: Point, q: np.ndarray, tol: float = TOL * SIZE) -> bool:
    return bool(np.hypot(p.x - q[0], p.y - q[1]) <= tol)


def cross2(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def axis_diff(a: float, b: float) -> float:
    """Difference of two undirected axis angles (degrees), in [0, 90]."""
    d = (a - b) % 180.0
    return min(d, 180.0 - d)


def esc(x: object) -> str:
    return re.escape(str(x))


# ----------------------------------------------------------------------------------------------
# conventions


def test_heading_is_counter_clockwise_as_seen_on_a_y_down_sheet() -> None:
    o = Point(10, 10)
    assert g.heading(o, Point(20, 10)) == 0.0
    assert g.heading(o, Point(10, 0)) == 90.0  # up the sheet: smaller y
    assert g.heading(o, Point(0, 10)) == 180.0
    assert g.heading(o, Point(10, 20)) == -90.0
    assert g.heading(o, Point(20, 0)) == pytest.approx(45.0)


def test_side_is_positive_to_the_left_of_p_to_q_as_seen() -> None:
    right = Line(Point(0, 0), Point(10, 0))  # pointing right: left as seen is up (smaller y)
    assert right.side(Point(3, -2)) == 2.0
    assert right.side(Point(3, 5)) == -5.0
    down = Line(Point(0, 0), Point(0, 10))  # pointing down the sheet: left as seen is +x
    assert down.side(Point(4, 3)) == 4.0
    assert Line(down.q, down.p).side(Point(4, 3)) == -4.0


def test_circle_at_measures_angles_like_heading() -> None:
    c = Circle(Point(5, 5), 2.0)
    assert (c.at(90).x, c.at(90).y) == pytest.approx((5, 3))
    for a in (0.0, 30.0, 135.0, -60.0):
        assert g.heading(c.center, c.at(a)) == pytest.approx(a)


@SETTINGS
@given(points(), points(), points(), st.floats(-300, 300))
def test_line_at_param_side_and_foot_against_numpy(p: Point, q: Point, r: Point, t: float) -> None:
    assume(g.distance(p, q) > 1e-3)
    line = Line(p, q)
    u = (arr(q) - arr(p)) / np.linalg.norm(arr(q) - arr(p))
    assert near(line.at(t), arr(p) + t * u)
    assert line.param(line.at(t)) == pytest.approx(t, abs=TOL * SIZE)
    w = arr(r) - arr(p)
    assert line.param(r) == pytest.approx(float(np.dot(w, u)), abs=TOL * SIZE)
    # left as seen on a y-down sheet: the cross product is negative
    assert line.side(r) == pytest.approx(-float(cross2(u, w)), abs=TOL * SIZE)
    assert near(g.foot(r, line), arr(p) + np.dot(w, u) * u)
    assert g.distance(p, q) == pytest.approx(float(np.linalg.norm(arr(q) - arr(p))))


def test_segment_ray_arc_polyline_values() -> None:
    s = Segment(Point(0, 0), Point(6, 8))
    assert s.length == 10.0 and (s.midpoint.x, s.midpoint.y) == (3.0, 4.0) and s.line == Line(s.p, s.q)
    assert Arc(Point(1, 1), 2.0, 0, 90).circle == Circle(Point(1, 1), 2.0)
    assert g.Ray(Point(0, 0), Point(1, 1)).line.direction == pytest.approx((math.sqrt(0.5),) * 2)
    assert Polyline((Point(0, 0), Point(1, 1))).view == "sheet"


def test_values_are_immutable_and_compare_exactly() -> None:
    p = Point(1.0, 2.0, "plan")
    with pytest.raises(AttributeError):
        p.x = 3.0  # type: ignore[misc]
    assert p == Point(1.0, 2.0, "plan")
    assert p != Point(1.0, 2.0 + 1e-15, "plan")
    assert g.isclose(p, Point(1.0, 2.0 + 1e-15, "plan"))
    assert not g.isclose(p, Point(1.0, 2.0, "elevation"))  # the same paper, another view
    assert p.moved(1, -1) == Point(2.0, 1.0, "plan") and p.in_view("aux").view == "aux"


# ----------------------------------------------------------------------------------------------
# intersections against numpy


@SETTINGS
@given(points(), points(), points(), points())
def test_intersect_lines_against_numpy(p1: Point, q1: Point, p2: Point, q2: Point) -> None:
    d1, d2 = arr(q1) - arr(p1), arr(q2) - arr(p2)
    assume(np.linalg.norm(d1) > 1.0 and np.linalg.norm(d2) > 1.0)
    sin = abs(cross2(d1, d2)) / float(np.linalg.norm(d1) * np.linalg.norm(d2))
    assume(sin > math.sin(math.radians(1)))
    t = np.linalg.solve(np.column_stack([d1, -d2]), arr(p2) - arr(p1))
    x = arr(p1) + t[0] * d1
    assume(np.max(np.abs(x)) < 5 * SIZE)
    got = g.intersect_lines(Line(p1, q1), Line(p2, q2))
    assert near(got, x, TOL * SIZE / sin)
    assert got.view == "plan"


@SETTINGS
@given(points(), points(), points(), st.floats(1.0, 150.0), st.floats(0.0, 0.99))
def test_intersect_line_circle_against_numpy(p: Point, q: Point, c: Point, r: float, k: float) -> None:
    assume(g.distance(p, q) > 1.0)
    line = Line(p, q)
    # move the centre so that the line passes at k·r from it
    ux, uy = line.direction
    f = g.foot(c, line)
    c = Point(f.x + k * r * uy, f.y - k * r * ux, "plan")
    # numpy: |p + t u − c|² = r²
    P, U, C = arr(p), np.array([ux, uy]), arr(c)
    b, cc = 2 * np.dot(U, P - C), np.dot(P - C, P - C) - r * r
    t1, t2 = np.sort(np.roots([1.0, b, cc]).real)
    roots = g.intersect_line_circle(line, Circle(c, r))
    assert len(roots) == 2
    tol = TOL * SIZE / math.sqrt(1 - k * k)
    assert near(roots[0], P + t1 * U, tol) and near(roots[1], P + t2 * U, tol)  # ordered along p→q
    for x in roots:
        assert g.distance(x, c) == pytest.approx(r, abs=tol)


@st.composite
def cutting_circles(draw: st.DrawFn) -> tuple[Circle, Circle]:
    """Two circles that cut at an angle (their centres' distance well between |r1 − r2| and r1 + r2)."""
    c1 = draw(points())
    r1, r2 = draw(st.floats(1.0, 150.0)), draw(st.floats(1.0, 150.0))
    lo, hi = abs(r1 - r2), r1 + r2
    d = lo + draw(st.floats(0.02, 0.98)) * (hi - lo)
    t = math.radians(draw(st.floats(-180, 180)))
    return Circle(c1, r1), Circle(Point(c1.x + d * math.cos(t), c1.y + d * math.sin(t), c1.view), r2)


@SETTINGS
@given(cutting_circles())
def test_intersect_circles_against_numpy(circles: tuple[Circle, Circle]) -> None:
    (c1, r1), (c2, r2) = ((c.center, c.radius) for c in circles)
    d = g.distance(c1, c2)
    A, B = arr(c1), arr(c2)
    u = (B - A) / d
    a = (r1 * r1 - r2 * r2 + d * d) / (2 * d)
    h = math.sqrt(r1 * r1 - a * a)
    left = np.array([u[1], -u[0]])  # left of c1→c2 as seen on a y-down sheet
    x_left, x_right = A + a * u + h * left, A + a * u - h * left
    first, second = g.intersect_circles(*circles)
    tol = TOL * SIZE * max(1.0, r1 / h)
    assert near(first, x_left, tol) and near(second, x_right, tol)
    axis = Line(c1, c2)
    assert axis.side(first) > 0 > axis.side(second)
    for x in (first, second):
        assert g.distance(x, c1) == pytest.approx(r1, abs=tol) and g.distance(x, c2) == pytest.approx(
            r2, abs=tol
        )


def ellipse_numpy(e: Ellipse, p: Point, q: Point) -> tuple[np.ndarray, np.ndarray] | None:
    """Line pq ∩ ellipse directly: x = p + t(q − p) with |M⁻¹(x − c)| = 1, M = [u v]."""
    M = np.column_stack([e.u, e.v])
    a = np.linalg.solve(M, arr(p) - arr(e.center))
    b = np.linalg.solve(M, arr(q) - arr(p))
    A, B, C = np.dot(b, b), 2 * np.dot(a, b), np.dot(a, a) - 1
    disc = B * B - 4 * A * C
    if disc <= 0:
        return None
    t1, t2 = (-B - math.sqrt(disc)) / (2 * A), (-B + math.sqrt(disc)) / (2 * A)
    return arr(p) + t1 * (arr(q) - arr(p)), arr(p) + t2 * (arr(q) - arr(p))


conjugate = st.tuples(st.floats(-120, 120), st.floats(-120, 120))


@st.composite
def ellipses(draw: st.DrawFn) -> Ellipse:
    """An ellipse by conjugate semi-diameters at least 2 mm long and at least ~6° apart."""
    c = draw(points())
    a, b = draw(st.floats(2.0, 120.0)), draw(st.floats(2.0, 120.0))
    t = math.radians(draw(st.floats(-180, 180)))
    gap = math.radians(draw(st.floats(6, 174)))
    return Ellipse(c, (a * math.cos(t), a * math.sin(t)), (b * math.cos(t + gap), b * math.sin(t + gap)))


@SETTINGS
@given(ellipses(), st.floats(0.0, 0.95), st.floats(-180, 180), st.floats(-180, 180), st.floats(1.0, 50.0))
def test_intersect_line_ellipse_by_the_affinity_against_numpy(
    e: Ellipse, k: float, where: float, heading: float, span: float
) -> None:
    M = np.column_stack([e.u, e.v])
    # a line through the point k (in the unit circle's measure) from the centre, any direction
    w = math.radians(where)
    p_img = k * np.array([math.cos(w), math.sin(w)])
    p_arr = arr(e.center) + M @ p_img
    h = math.radians(heading)
    p = Point(float(p_arr[0]), float(p_arr[1]), "plan")
    q = p.moved(span * math.cos(h), span * math.sin(h))
    expected = ellipse_numpy(e, p, q)
    assert expected is not None  # p lies inside the ellipse
    b = np.linalg.solve(M, arr(q) - arr(p))
    dist = abs(cross2(b, p_img)) / np.linalg.norm(b)  # the image line's distance from the centre
    roots = g.intersect_line_ellipse(Line(p, q), e)
    tol = TOL * SIZE * np.linalg.cond(M) / math.sqrt(1 - dist * dist)
    assert near(roots[0], expected[0], tol) and near(roots[1], expected[1], tol)  # ordered along p→q
    for x in roots:
        assert x.view == "plan"
        assert float(np.linalg.norm(np.linalg.solve(M, arr(x) - arr(e.center)))) == pytest.approx(
            1.0, abs=1e-8
        )


@SETTINGS
@given(points(), conjugate, conjugate)
def test_ellipse_axes_from_conjugate_diameters_are_the_singular_values(
    c: Point, u: tuple[float, float], v: tuple[float, float]
) -> None:
    M = np.column_stack([u, v])
    assume(min(np.linalg.norm(u), np.linalg.norm(v)) > 1.0)
    assume(abs(np.linalg.det(M)) > 0.05 * np.linalg.norm(u) * np.linalg.norm(v))
    a, b, angle = Ellipse(c, u, v).axes()
    U, S, _ = np.linalg.svd(M)
    assert (a, b) == pytest.approx((S[0], S[1]), rel=1e-9)
    if S[0] - S[1] > 1e-3 * S[0]:  # the axis direction is defined
        expected = math.degrees(math.atan2(-U[1, 0], U[0, 0]))
        assert axis_diff(angle, expected) <= 1e-6
    # the same ellipse, drawn by its axes, has the same points
    e2 = Ellipse.from_axes(c, a, b, angle)
    for t in np.linspace(0, 2 * math.pi, 7):
        x = e2.at(float(t))
        assert float(np.linalg.norm(np.linalg.solve(M, arr(x) - arr(c)))) == pytest.approx(1.0, abs=1e-8)


def test_ellipse_from_axes_and_axes_round_trip() -> None:
    e = Ellipse.from_axes(Point(0, 0), 5.0, 3.0, 30.0)
    a, b, angle = e.axes()
    assert (a, b) == pytest.approx((5.0, 3.0))
    assert axis_diff(angle, 30.0) <= 1e-12
    # the a axis is at 30° as seen: up-right on a y-down sheet
    assert e.at(0).y < 0 < e.at(0).x
    # conjugate pair given short-first: a is still the longer one
    a, b, angle = Ellipse(Point(0, 0), (0.0, 2.0), (4.0, 0.0)).axes()
    assert (a, b) == pytest.approx((4.0, 2.0)) and axis_diff(angle, 0.0) <= 1e-12


# ----------------------------------------------------------------------------------------------
# picking a root


@SETTINGS
@given(cutting_circles(), points())
def test_pick_rules_choose_the_root_numpy_would(circles: tuple[Circle, Circle], ref: Point) -> None:
    roots = g.intersect_circles(*circles)
    dists = [np.linalg.norm(arr(r) - arr(ref)) for r in roots]
    assume(abs(dists[0] - dists[1]) > 1e-6)
    assert g.pick(roots, nearest_to=ref) == roots[int(np.argmin(dists))]
    axis = Line(circles[0].center, circles[1].center)
    assume(abs(axis.side(ref)) > 1e-6)
    expected = roots[0] if axis.side(ref) > 0 else roots[1]
    assert g.pick(roots, side_of=(axis, ref)) == expected


def test_pick_needs_exactly_one_rule_and_some_roots() -> None:
    roots = (Point(0, 0), Point(2, 0))
    with pytest.raises(TypeError, match=r"exactly one of nearest_to= or side_of="):
        g.pick(roots)
    with pytest.raises(TypeError, match=r"exactly one of nearest_to= or side_of="):
        g.pick(roots, nearest_to=Point(0, 0), side_of=(Line(Point(0, 0), Point(1, 1)), Point(0, 1)))
    with pytest.raises(NoIntersection, match=r"no tangent point to choose from"):
        g.pick((), nearest_to=Point(0, 0), what="tangent point")


def test_pick_by_side_names_the_line_and_the_reference() -> None:
    roots = (Point(0, -1), Point(0, 1))
    axis = Line(Point(-5, 0), Point(5, 0))
    with pytest.raises(GeometryError, match=r"cannot choose the intersection by side: the reference "):
        g.pick(roots, side_of=(axis, Point(3, 0)))
    # both roots on the reference's side
    with pytest.raises(GeometryError, match=rf"2 roots of the crossing lie on the side of {esc(axis)}"):
        g.pick((Point(0, -1), Point(1, -2)), side_of=(axis, Point(0, -3)), what="crossing")
    with pytest.raises(GeometryError, match=r"0 roots .* expected exactly one"):
        g.pick((Point(0, 1), Point(1, 2)), side_of=(axis, Point(0, -3)))


# ----------------------------------------------------------------------------------------------
# degenerate cases and their errors


def test_parallel_lines_raise_parallel_naming_both_lines() -> None:
    l1 = Line(Point(0, 0, "plan"), Point(10, 5, "plan"))
    l2 = Line(Point(0, 3, "plan"), Point(20, 13, "plan"))
    with pytest.raises(Parallel, match=rf"{esc(l1)} and {esc(l2)} are parallel \(angle 0\.00e\+00°\)"):
        g.intersect_lines(l1, l2)
    # within tolerance: a 1e-11 rad angle is parallel; the same line is parallel to itself
    l3 = Line(Point(0, 0, "plan"), Point(1e3, 5e2 + 1e-8, "plan"))
    with pytest.raises(Parallel, match=r"have no common point"):
        g.intersect_lines(l1, l3)
    with pytest.raises(Parallel):
        g.intersect_lines(l1, Line(l1.q, l1.p))
    assert issubclass(Parallel, NoIntersection) and issubclass(NoIntersection, GeometryError)
    assert issubclass(GeometryError, ArithmeticError) and issubclass(GeometryError, MongeError)


def test_a_line_missing_a_circle_raises_no_intersection_with_the_distance() -> None:
    line = Line(Point(0, 0), Point(10, 0))
    c = Circle(Point(5, -7), 3.0)
    with pytest.raises(
        NoIntersection,
        match=rf"{esc(line)} misses the circle about {esc(c.center)} of radius 3 mm \(distance 7 mm > radius\)",
    ):
        g.intersect_line_circle(line, c)


@pytest.mark.parametrize("offset", [3.0, 3.0 * (1 - 1e-12), 3.0 * (1 + 1e-12)])
def test_a_tangent_line_raises_tangent(offset: float) -> None:
    line = Line(Point(0, 0), Point(10, 0))
    c = Circle(Point(5, -offset), 3.0)
    with pytest.raises(
        Tangent, match=rf"{esc(line)} touches the circle about .* of radius 3 mm: .*ill-conditioned"
    ):
        g.intersect_line_circle(line, c)


def test_a_nearly_tangent_line_still_cuts() -> None:
    line = Line(Point(0, 0), Point(10, 0))
    a, b = g.intersect_line_circle(line, Circle(Point(5, -3 * (1 - 1e-6)), 3.0))
    assert a.x < 5 < b.x


@pytest.mark.parametrize(
    ("c2", "r2", "error", "text"),
    [
        (Point(20, 0), 5.0, NoIntersection, "do not meet (centres 20 mm apart)"),  # apart
        (Point(1, 0), 2.0, NoIntersection, "do not meet (centres 1 mm apart)"),  # one inside
        (Point(15, 0), 5.0, Tangent, "touch: the intersection is ill-conditioned"),  # outside
        (Point(5, 0), 5.0, Tangent, "touch: the intersection is ill-conditioned"),  # inside
    ],
)
def test_circles_that_do_not_cut_raise_naming_centres_and_radii(
    c2: Point, r2: float, error: type[Exception], text: str
) -> None:
    c1 = Circle(Point(0, 0), 10.0)
    msg = rf"circles about {esc(c1.center)} \(r = 10 mm\) and {esc(c2)} \(r = {r2:g} mm\) {re.escape(text)}"
    with pytest.raises(error, match=msg):
        g.intersect_circles(c1, Circle(c2, r2))


def test_concentric_circles_raise_no_intersection() -> None:
    with pytest.raises(NoIntersection, match=r"circles about \(1\.0000, 2\.0000\) in sheet are concentric"):
        g.intersect_circles(Circle(Point(1, 2), 3.0), Circle(Point(1, 2), 4.0))


def test_line_ellipse_misses_and_touches() -> None:
    e = Ellipse.from_axes(Point(0, 0), 5.0, 3.0, 0.0)
    miss = Line(Point(-10, 4), Point(10, 4))
    with pytest.raises(NoIntersection, match=rf"{esc(miss)} misses the ellipse about {esc(e.center)}"):
        g.intersect_line_ellipse(miss, e)
    touch = Line(Point(-10, -3), Point(10, -3))
    with pytest.raises(Tangent, match=rf"{esc(touch)} touches the ellipse about {esc(e.center)}"):
        g.intersect_line_ellipse(touch, e)
    # an oblique ellipse: the tangent at a point, found from the conjugate direction, touches it
    e = Ellipse(Point(3, 4), (6.0, 1.0), (2.0, 4.0))
    t = 0.7
    x, dx = e.at(t), (-math.sin(t) * 6.0 + math.cos(t) * 2.0, -math.sin(t) * 1.0 + math.cos(t) * 4.0)
    with pytest.raises(Tangent):
        g.intersect_line_ellipse(Line(x, x.moved(*dx)), e)


def test_joining_a_plan_point_to_an_elevation_point_raises_view_mismatch() -> None:
    p, q = Point(10, 20, "plan"), Point(10, 40, "elevation")
    msg = rf"cannot join {esc(p)} and {esc(q)}: they lie in different views"
    with pytest.raises(ViewMismatch, match=msg):
        Line(p, q)
    with pytest.raises(ViewMismatch, match=msg):
        Segment(p, q)
    with pytest.raises(ViewMismatch, match=msg):
        g.distance(p, q)
    with pytest.raises(ViewMismatch, match=msg):
        g.heading(p, q)
    with pytest.raises(ViewMismatch, match=msg):
        g.Ray(p, q)
    with pytest.raises(ViewMismatch):
        Polyline((p, p.moved(1, 0), q))
    plan_line = Line(p, p.moved(5, 5))
    elev_line = Line(q, q.moved(5, -5))
    with pytest.raises(ViewMismatch):
        g.intersect_lines(plan_line, elev_line)
    with pytest.raises(ViewMismatch):
        g.intersect_line_circle(plan_line, Circle(q, 5.0))
    with pytest.raises(ViewMismatch):
        g.intersect_circles(Circle(p, 5.0), Circle(q, 5.0))
    with pytest.raises(ViewMismatch):
        g.foot(q, plan_line)
    assert issubclass(ViewMismatch, GeometryError)


@pytest.mark.parametrize("radius", [0.0, -2.5])
def test_a_circle_needs_a_positive_radius(radius: float) -> None:
    with pytest.raises(
        GeometryError, match=rf"a circle about \(1\.0000, 2\.0000\) in plan needs a radius > 0, got {radius}"
    ):
        Circle(Point(1, 2, "plan"), radius)


def test_other_degenerate_values_raise_geometry_error() -> None:
    with pytest.raises(
        GeometryError, match=r"a line needs two distinct points, got \(1\.0000, 1\.0000\) in plan twice"
    ):
        Line(Point(1, 1, "plan"), Point(1, 1, "plan"))
    with pytest.raises(
        GeometryError, match=r"conjugate semi-diameters \(2\.0, 1\.0\) and \(4\.0, 2\.0\) are parallel"
    ):
        Ellipse(Point(0, 0), (2.0, 1.0), (4.0, 2.0))
    with pytest.raises(GeometryError, match="at least two points"):
        Polyline((Point(0, 0),))
