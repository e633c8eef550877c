"""Clipping (drafting.core.clipping) against shapely: segments, lines and rays, circles, ellipses and
convex polygons, over random inputs (hypothesis); and the bounding-box side of :class:`Rect`."""

from __future__ import annotations

import math

import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from drafting.core.clipping import (
    clip_circle,
    clip_ellipse,
    clip_line,
    clip_segment,
    inside_convex,
    polygon_edges,
    ray_exit,
)
from drafting.core.errors import NoIntersection
from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment
from drafting.sheet import Rect

RECT = Rect(0, 0, 100, 80)
BOX = shapely.box(0, 0, 100, 80)
coord = st.floats(-50, 150).map(lambda v: round(v, 2))


def _on_boundary(p: Point, geom: shapely.Geometry, tol: float = 1e-7) -> bool:
    return bool(shapely.Point(p.x, p.y).distance(geom.boundary) <= tol)


def _arc_coords(shape: Circle | Arc, n: int = 4000) -> list[tuple[float, float]]:
    start, sweep = (0.0, 360.0) if isinstance(shape, Circle) else (shape.start_deg, shape.sweep_deg)
    c, r = shape.center, shape.radius
    out = []
    for k in range(n + 1):
        a = math.radians(start + sweep * k / n)
        out.append((c.x + r * math.cos(a), c.y - r * math.sin(a)))
    return out


def _ellipse_coords(e: Ellipse, n: int = 4000) -> list[tuple[float, float]]:
    return [(p.x, p.y) for p in (e.at(2 * math.pi * k / n) for k in range(n + 1))]


# --- segments, lines, rays ---------------------------------------------------------------------------


@settings(max_examples=300, deadline=None)
@given(coord, coord, coord, coord)
def test_clip_segment_agrees_with_shapely(x0: float, y0: float, x1: float, y1: float) -> None:
    assume(math.hypot(x1 - x0, y1 - y0) > 1e-3)
    # a segment running along an edge is in or out by rounding: not a meaningful case
    assume(not (y0 == y1 and y0 in (0, 80)) and not (x0 == x1 and x0 in (0, 100)))
    seg = Segment(Point(x0, y0), Point(x1, y1))
    got = clip_segment(seg, RECT)
    want = shapely.LineString([(x0, y0), (x1, y1)]).intersection(BOX)
    if got is None:
        assert want.is_empty or want.length < 1e-9
        return
    assert got.length == pytest.approx(want.length, abs=1e-9)
    # the part kept runs as the segment does, and is the segment itself when nothing is cut
    assert (got.q.x - got.p.x) * (x1 - x0) + (got.q.y - got.p.y) * (y1 - y0) >= 0
    if want.length == pytest.approx(seg.length, abs=1e-12):
        assert got is seg


def test_clip_segment_misses_and_crosses() -> None:
    assert clip_segment(Segment(Point(-10, -10), Point(-1, 50)), RECT) is None
    cut = clip_segment(Segment(Point(-50, 40), Point(150, 40)), RECT)
    assert cut is not None
    assert (cut.p.x, cut.p.y, cut.q.x, cut.q.y) == (0.0, 40.0, 100.0, 40.0)


@settings(max_examples=300, deadline=None)
@given(coord, coord, coord, coord, st.booleans())
def test_clip_line_and_ray_agree_with_shapely(x0: float, y0: float, x1: float, y1: float, ray: bool) -> None:
    assume(math.hypot(x1 - x0, y1 - y0) > 1e-2)
    assume(not (y0 == y1 and y0 in (0, 80)) and not (x0 == x1 and x0 in (0, 100)))
    p, q = Point(x0, y0), Point(x1, y1)
    shape: Line | Ray = Ray(p, q) if ray else Line(p, q)
    got = clip_line(shape, RECT)
    n = math.hypot(x1 - x0, y1 - y0)
    ux, uy = (x1 - x0) / n, (y1 - y0) / n
    far = 1000.0
    a = (x0, y0) if ray else (x0 - far * ux, y0 - far * uy)
    want = shapely.LineString([a, (x0 + far * ux, y0 + far * uy)]).intersection(BOX)
    if got is None:
        assert want.is_empty or want.length < 1e-9
        return
    assert got.length == pytest.approx(want.length, abs=1e-7)
    if want.is_empty or want.length < 1e-9:  # a corner grazed: shapely's distance to nothing is NaN
        return
    assert (got.q.x - got.p.x) * ux + (got.q.y - got.p.y) * uy > 0  # directed as the line
    for end in (got.p, got.q):
        assert want.distance(shapely.Point(end.x, end.y)) <= 1e-7
    if ray and RECT.x <= x0 <= RECT.right and RECT.y <= y0 <= RECT.bottom:
        assert (got.p.x, got.p.y) == (x0, y0)  # a ray from inside starts at its origin


def test_clip_line_to_an_area() -> None:
    area = Rect(25, 15, 380, 220)
    seg = clip_line(Line(Point(100, 100), Point(110, 100)), area)
    assert seg is not None
    assert (seg.p.x, seg.p.y, seg.q.x, seg.q.y) == (25.0, 100.0, 405.0, 100.0)
    back = clip_line(Line(Point(110, 100), Point(100, 100)), area)
    assert back is not None and (back.p.x, back.q.x) == (405.0, 25.0)
    assert clip_line(Line(Point(0, 0), Point(1, 0)), area) is None
    assert clip_line(Ray(Point(100, 100), Point(90, 100)), area) == Segment(Point(100, 100), Point(25, 100))
    assert clip_line(Ray(Point(0, 100), Point(-1, 100)), area) is None  # pointing away
    assert clip_line(Line(Point(405, 0), Point(415, 10)), area) is None  # touches a corner only


# --- circles ---------------------------------------------------------------------------------------


@settings(max_examples=200, deadline=None)
@given(coord, coord, st.floats(0.5, 120).map(lambda v: round(v, 2)))
def test_clip_circle_agrees_with_shapely(cx: float, cy: float, r: float) -> None:
    center = Point(cx, cy)
    pieces = clip_circle(center, r, RECT)
    want = shapely.LineString(_arc_coords(Circle(center, r))).intersection(BOX)
    got = sum(r * 2 * math.pi if isinstance(p, Circle) else r * math.radians(p.sweep_deg) for p in pieces)
    # the reference is a 4000-gon: where it crosses an edge at a grazing angle its crossing lies up
    # to sagitta / tan(angle) from the circle's (1.3e-3 mm for r = 116.66 grazing y = 80 at 1.5°)
    assert got == pytest.approx(want.length, rel=1e-5, abs=5e-3)
    for piece in pieces:
        assert piece.center == center and piece.radius == r
        if isinstance(piece, Circle):
            assert len(pieces) == 1
            continue
        assert 0 < piece.sweep_deg < 360
        inner = shapely.LineString(_arc_coords(piece, 64)[1:-1])
        assert BOX.buffer(1e-9).covers(inner)
        ends = _arc_coords(piece, 1)
        for x, y in (ends[0], ends[-1]):
            assert _on_boundary(Point(x, y), BOX)


def test_clip_circle_whole_cut_and_outside() -> None:
    c = Point(50, 40)
    assert clip_circle(c, 30, RECT) == [Circle(c, 30)]
    assert clip_circle(Point(300, 300), 10, RECT) == []
    arcs = clip_circle(Point(0, 40), 10, RECT)  # centred on the left edge: the right half
    assert len(arcs) == 1 and isinstance(arcs[0], Arc)
    assert arcs[0].start_deg == pytest.approx(270.0) and arcs[0].sweep_deg == pytest.approx(180.0)


# --- convex polygons -----------------------------------------------------------------------------


@st.composite
def convex_polygons(draw: st.DrawFn) -> list[Point]:
    """A convex polygon around (50, 40): the hull of 3–8 points at random radii, at angles a
    little jittered from even spacing (so that no gap reaches 180° and (50, 40) stays inside),
    in either orientation."""
    n = draw(st.integers(3, 8))
    jitter = draw(st.lists(st.floats(0, 0.4), min_size=n, max_size=n))
    radii = draw(st.lists(st.floats(20, 60), min_size=n, max_size=n))
    pts = [
        (50 + rho * math.cos(2 * math.pi * (k + j) / n), 40 + rho * math.sin(2 * math.pi * (k + j) / n))
        for k, (j, rho) in enumerate(zip(jitter, radii, strict=True))
    ]
    hull = shapely.Polygon(pts).convex_hull
    assume(hull.contains(shapely.Point(50, 40).buffer(1.0)))
    corners = [Point(x, y) for x, y in list(hull.exterior.coords)[:-1]]
    return corners[::-1] if draw(st.booleans()) else corners


@settings(max_examples=200, deadline=None)
@given(convex_polygons(), coord, coord)
def test_inside_convex_agrees_with_shapely(corners: list[Point], x: float, y: float) -> None:
    poly = shapely.Polygon([(p.x, p.y) for p in corners])
    assume(poly.boundary.distance(shapely.Point(x, y)) > 1e-6)
    assert inside_convex(corners, Point(x, y)) == poly.contains(shapely.Point(x, y))


@settings(max_examples=200, deadline=None)
@given(convex_polygons(), st.floats(0, 360))
def test_ray_exit_agrees_with_shapely(corners: list[Point], angle: float) -> None:
    poly = shapely.Polygon([(p.x, p.y) for p in corners])
    v = Point(50, 40)
    toward = Point(50 + math.cos(math.radians(angle)), 40 + math.sin(math.radians(angle)))
    got = ray_exit(v, toward, polygon_edges(corners))
    want = shapely.LineString([(v.x, v.y), (v.x + 500 * (toward.x - 50), v.y + 500 * (toward.y - 40))])
    want_end = want.intersection(poly.boundary)
    assert want_end.distance(shapely.Point(got.x, got.y)) <= 1e-7
    assert _on_boundary(got, poly)
    assert (got.x - v.x) * (toward.x - v.x) + (got.y - v.y) * (toward.y - v.y) > 0


def test_ray_exit_from_outside_is_an_error() -> None:
    square = [Point(0, 0), Point(10, 0), Point(10, 10), Point(0, 10)]
    assert ray_exit(Point(5, 5), Point(6, 5), polygon_edges(square)) == Point(10, 5)
    with pytest.raises(NoIntersection, match="leaves no edge"):
        ray_exit(Point(20, 5), Point(30, 5), polygon_edges(square))


@settings(max_examples=100, deadline=None)
@given(
    convex_polygons(),
    st.floats(30, 70),
    st.floats(20, 60),
    st.floats(3, 50),
    st.floats(2, 40),
    st.floats(0, math.pi),
)
def test_clip_ellipse_agrees_with_shapely(
    corners: list[Point], cx: float, cy: float, a: float, b: float, phi: float
) -> None:
    ell = Ellipse(
        Point(cx, cy), (a * math.cos(phi), a * math.sin(phi)), (-b * math.sin(phi), b * math.cos(phi))
    )
    poly = shapely.Polygon([(p.x, p.y) for p in corners])
    pieces = clip_ellipse(ell, corners)
    want = shapely.LineString(_ellipse_coords(ell)).intersection(poly)
    perimeter = shapely.LineString(_ellipse_coords(ell)).length
    if pieces == [ell]:
        assert want.length == pytest.approx(perimeter, rel=1e-9)
        return
    got = sum(
        shapely.LineString([(p.x, p.y) for p in piece.points]).length
        for piece in pieces
        if isinstance(piece, Polyline)
    )
    # 360 samples give chords a little shorter than the arcs, and a run shorter than a sample
    # step (a corner shaved off the polygon) can be missed
    assert got == pytest.approx(want.length, rel=1e-3, abs=2 * math.pi * max(a, b) / 360 * 2)
    for piece in pieces:
        assert isinstance(piece, Polyline)
        assert poly.buffer(1e-7).covers(shapely.LineString([(p.x, p.y) for p in piece.points]))
        for end in (piece.points[0], piece.points[-1]):
            assert _on_boundary(end, poly, 1e-6)


def test_clip_ellipse_inside_and_outside() -> None:
    square = [Point(0, 0), Point(100, 0), Point(100, 100), Point(0, 100)]
    inner = Ellipse(Point(50, 50), (30.0, 0.0), (0.0, 20.0))
    assert clip_ellipse(inner, square) == [inner]
    assert clip_ellipse(Ellipse(Point(300, 50), (30.0, 0.0), (0.0, 20.0)), square) == []
    half = clip_ellipse(Ellipse(Point(100, 50), (30.0, 0.0), (0.0, 20.0)), square)
    assert len(half) == 1 and isinstance(half[0], Polyline)
    xs = [p.x for p in half[0].points]
    assert max(xs) == pytest.approx(100.0) and min(xs) == pytest.approx(70.0)


# --- Rect as a bounding box ------------------------------------------------------------------------


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(coord, coord, coord, coord), min_size=1, max_size=6))
def test_rect_union_agrees_with_shapely_bounds(boxes: list[tuple[float, float, float, float]]) -> None:
    rects = [Rect.from_bounds(min(a, c), min(b, d), max(a, c), max(b, d)) for a, b, c, d in boxes]
    out = rects[0]
    for r in rects[1:]:
        out = out.union(r)
    want = shapely.MultiPoint([(x, y) for r in rects for x in (r.x0, r.x1) for y in (r.y0, r.y1)]).bounds
    assert (out.x0, out.y0, out.x1, out.y1) == pytest.approx(want, abs=1e-9)
    assert all(out.contains(r) for r in rects)


def test_rect_bounds() -> None:
    r = Rect.from_bounds(10, 20, 40, 25)
    assert (r.x, r.y, r.w, r.h) == (10, 20, 30, 5)
    assert (r.x0, r.y0, r.x1, r.y1) == (10, 20, 40, 25)
    assert r.union(Rect(0, 22, 5, 10)) == Rect(0, 20, 40, 12)
