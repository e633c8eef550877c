"""A line against a plane face (:mod:`drafting.dg.visibility`) against numpy 3D geometry.

- :func:`pierce`: the piercing point of a line and the plane of a triangle, by the vertical
  projecting plane (and by the plane perpendicular to V for a vertical line), = the numpy
  intersection to 1e-9 of the model size;
- :func:`portions`: the parts of a segment seen or hidden by a triangle in the plan, the
  elevation and an auxiliary view, = a numpy test at each part's midpoint: the face point on the
  same projecting ray is nearer the viewer or not;
- the degenerate cases raise named errors.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from shapely.geometry import Point as SPoint
from shapely.geometry import Polygon

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, aux_view, project
from drafting.dg.visibility import (
    NeedsPiercing,
    Seen,
    draw_portions,
    in_front,
    inside,
    pierce,
    portions,
    seen_in,
)
from drafting.tools.instruments import Drafter

REL = 1e-9
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
Vec = np.ndarray


def model(frame: MongeFrame, P: Proj) -> Vec:
    s = frame.scale
    return np.array([(P.plan.y - frame.y_plan) * s, (P.elev.x - frame.x0) * s, (frame.y_elev - P.elev.y) * s])


def xyz(p: Vec) -> tuple[float, float, float]:
    return float(p[0]), float(p[1]), float(p[2])


def unit(v: Vec) -> Vec:
    return v / np.linalg.norm(v)


@st.composite
def frames(draw: st.DrawFn) -> MongeFrame:
    s = draw(st.floats(0.5, 5.0))
    y_elev = draw(st.floats(100.0, 200.0))
    gap = draw(st.one_of(st.just(0.0), st.floats(5.0, 60.0)))
    return MongeFrame(draw(st.floats(150.0, 250.0)), y_elev, y_elev + gap, s)


def points(n: int) -> st.SearchStrategy[tuple[Vec, ...]]:
    c = st.floats(-100.0, 100.0)
    one = st.builds(lambda x, y, z: np.array([x, y, z]), c, c, c)
    return st.tuples(*([one] * n))


def good_triangle(a: Vec, b: Vec, c: Vec) -> bool:
    """Sides ≥ 20, angles ≥ 15°."""
    if min(np.linalg.norm(b - a), np.linalg.norm(c - b), np.linalg.norm(a - c)) < 20.0:
        return False
    for p, q, r in ((a, b, c), (b, c, a), (c, a, b)):
        u, v = q - p, r - p
        cos = float(np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v)))
        if math.degrees(math.acos(max(-1.0, min(1.0, cos)))) < 15.0:
            return False
    return True


def not_profile(*segs: tuple[Vec, Vec]) -> bool:
    """Each segment leaves the profile planes Y = const at 8° or more (recall lines can carry its
    points between the views)."""
    return all(abs((q - p)[1]) >= math.sin(math.radians(8)) * np.linalg.norm(q - p) for p, q in segs)


def clear(line: tuple[Point, Point], face: list[Point], mm: float) -> bool:
    """The line's projection and the face's are in general position in their view: no vertex
    within ``mm`` of the line, no end of the line within ``mm`` of an edge's line, no edge within
    3° of parallel to the line."""
    p, q = line
    if g.distance(p, q) < 3 * mm:
        return False
    lpq = Line(p, q)
    for k, a in enumerate(face):
        b = face[(k + 1) % len(face)]
        if abs(lpq.side(a)) < mm or g.distance(a, b) < 3 * mm:
            return False
        ab = Line(a, b)
        if abs(ab.side(p)) < mm or abs(ab.side(q)) < mm:
            return False
        cross = lpq.direction[0] * ab.direction[1] - lpq.direction[1] * ab.direction[0]
        if abs(cross) < math.sin(math.radians(3)):
            return False
    return True


def plane_point(a: Vec, b: Vec, c: Vec, p: Vec, q: Vec) -> tuple[Vec, float]:
    """Line pq ∩ plane abc: the point and its parameter along pq."""
    n = np.cross(b - a, c - a)
    t = float(np.dot(a - p, n) / np.dot(q - p, n))
    return p + t * (q - p), t


# ----------------------------------------------------------------------------------------------
# piercing point


@SETTINGS
@given(frames(), points(5))
def test_pierce_by_the_vertical_projecting_plane_is_the_3d_intersection(
    frame: MongeFrame, pts: tuple[Vec, ...]
) -> None:
    a, b, c, p, q = pts
    assume(good_triangle(a, b, c))
    assume(np.linalg.norm(q - p) >= 30.0 and np.linalg.norm((q - p)[:2]) >= 10.0)
    assume(not_profile((p, q), (a, b), (b, c), (c, a)))
    n = unit(np.cross(b - a, c - a))
    assume(abs(float(np.dot(unit(q - p), n))) >= math.sin(math.radians(15)))
    assume(abs(n[2]) >= 0.2)  # the plan of the triangle is not near a line
    x, _ = plane_point(a, b, c, p, q)
    assume(float(np.max(np.abs(x))) <= 300.0)
    d = Drafter()
    A, B, C = (frame.place(d, xyz(v), k) for v, k in ((a, "A"), (b, "B"), (c, "C")))
    D, E = frame.place(d, xyz(p), "D"), frame.place(d, xyz(q), "E")
    I = pierce(d, frame, D, E, (A, B, C))
    err = float(np.max(np.abs(model(frame, I) - x)))
    assert err <= REL * 300.0
    labels = {e.label for e in d.step(1, "pierce").elements}
    assert {"I′", "I″", "1′", "1″"} <= labels  # "2" too, unless an edge runs parallel to D′E′


@SETTINGS
@given(frames(), points(4), st.floats(-60.0, 60.0))
def test_a_vertical_line_is_pierced_by_a_vertical_plane_through_a_vertex(
    frame: MongeFrame, pts: tuple[Vec, ...], dz: float
) -> None:
    a, b, c, p = pts
    assume(good_triangle(a, b, c) and abs(dz) >= 20.0)
    assume(not_profile((a, b), (b, c), (c, a)))
    n = unit(np.cross(b - a, c - a))
    assume(abs(n[2]) >= 0.3 and abs(n[0]) >= 0.1)
    q = p + np.array([0.0, 0.0, dz])
    x, _ = plane_point(a, b, c, p, q)
    assume(float(np.max(np.abs(x))) <= 300.0)
    d = Drafter()
    A, B, C = (frame.place(d, xyz(v), k) for v, k in ((a, "A"), (b, "B"), (c, "C")))
    D, E = frame.place(d, xyz(p), "D"), frame.place(d, xyz(q), "E")
    I = pierce(d, frame, D, E, (A, B, C))
    assert float(np.max(np.abs(model(frame, I) - x))) <= REL * 300.0


def test_a_line_parallel_to_the_plane_raises_parallel_naming_it() -> None:
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    a, b, c = np.array([10.0, -40.0, 10.0]), np.array([50.0, 10.0, 60.0]), np.array([20.0, 40.0, 20.0])
    p = np.array([40.0, -30.0, 70.0])
    q = p + 0.6 * (b - a) + 0.3 * (c - a)  # DE parallel to the plane ABC
    A, B, C = (frame.place(d, xyz(v), k) for v, k in ((a, "A"), (b, "B"), (c, "C")))
    D, E = frame.place(d, xyz(p), "D"), frame.place(d, xyz(q), "E")
    with pytest.raises(Parallel, match="parallel to the plane of the triangle"):
        pierce(d, frame, D, E, (A, B, C))


def test_pierce_needs_a_triangle_and_a_line() -> None:
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    A, B, C = (frame.place(d, v, k) for v, k in (((10, 0, 10), "A"), ((40, 30, 50), "B"), ((20, 50, 5), "C")))
    D = frame.place(d, (30.0, 20.0, 30.0), "D")
    with pytest.raises(GeometryError, match="triangle"):
        pierce(d, frame, D, D, (A, B))
    with pytest.raises(GeometryError, match="coincide"):
        pierce(d, frame, D, D, (A, B, C))


# ----------------------------------------------------------------------------------------------
# visibility


def hidden_at(pt: Vec, view_dir: Vec, a: Vec, b: Vec, c: Vec) -> bool:
    """Whether the triangle abc hides ``pt`` from a viewer looking along −``view_dir`` (the
    viewer is at +∞·view_dir): the ray from pt towards the viewer meets the triangle."""
    n = np.cross(b - a, c - a)
    den = float(np.dot(view_dir, n))
    if abs(den) < 1e-12:
        return False
    t = float(np.dot(a - pt, n) / den)
    if t <= 0:
        return False
    x = pt + t * view_dir
    # barycentric inside test
    v0, v1, v2 = b - a, c - a, x - a
    d00, d01, d11 = np.dot(v0, v0), np.dot(v0, v1), np.dot(v1, v1)
    d20, d21 = np.dot(v2, v0), np.dot(v2, v1)
    den2 = d00 * d11 - d01 * d01
    v = (d11 * d20 - d01 * d21) / den2
    w = (d00 * d21 - d01 * d20) / den2
    return bool(v > 0 and w > 0 and v + w < 1)


def check_parts(
    parts: tuple, p: Vec, q: Vec, tri: tuple[Vec, Vec, Vec], view_dir: Vec, to_t: object, length: float
) -> None:
    __tracebackhide__ = True
    assert parts, "no parts"
    # the parts cover the segment from end to end, in order
    ts = [(to_t(part.segment.p), to_t(part.segment.q)) for part in parts]  # type: ignore[operator]
    assert ts[0][0] == pytest.approx(0.0, abs=1e-9)
    assert ts[-1][1] == pytest.approx(1.0, abs=1e-9)
    for (_, t1), (t0, _) in pairwise(ts):
        assert t0 == pytest.approx(t1, abs=1e-9)
    for part, (t0, t1) in zip(parts, ts, strict=True):
        if (t1 - t0) * length < 1e-6:
            continue
        mid = p + 0.5 * (t0 + t1) * (q - p)
        assert part.visible == (not hidden_at(mid, view_dir, *tri)), (part, t0, t1)


def parts_config(pts: tuple[Vec, ...]) -> bool:
    a, b, c, p, q = pts
    if not (good_triangle(a, b, c) and np.linalg.norm(q - p) >= 30.0):
        return False
    return np.linalg.norm((q - p)[:2]) >= 10.0 and not_profile((p, q), (a, b), (b, c), (c, a))


@SETTINGS
@given(frames(), points(5), st.sampled_from([PLAN, ELEVATION]), st.booleans())
def test_parts_seen_and_hidden_in_the_plan_and_the_elevation(
    frame: MongeFrame, pts: tuple[Vec, ...], view_name: str, give_pierce: bool
) -> None:
    a, b, c, p, q = pts
    assume(parts_config(pts))
    n = unit(np.cross(b - a, c - a))
    axis = 2 if view_name == PLAN else 0
    assume(abs(n[axis]) >= 0.2 and abs(n[2]) >= 0.2)  # the face is not seen nearly edge-on
    assume(abs(float(np.dot(unit(q - p), n))) >= math.sin(math.radians(10)))
    x, t = plane_point(a, b, c, p, q)
    assume(float(np.max(np.abs(x))) <= 300.0 and min(abs(t), abs(1 - t)) * np.linalg.norm(q - p) >= 1.0)
    d = Drafter()
    A, B, C = (frame.place(d, xyz(v), k) for v, k in ((a, "A"), (b, "B"), (c, "C")))
    D, E = frame.place(d, xyz(p), "D"), frame.place(d, xyz(q), "E")
    view = frame.view(view_name)
    face = [seen_in(view, P) for P in (A, B, C)]
    Ds, Es = seen_in(view, D), seen_in(view, E)
    assume(clear((Ds.seen, Es.seen), [f.seen for f in face], 1.0 / frame.scale))
    I = pierce(d, frame, D, E, (A, B, C))
    pierce_at = seen_in(view, I).seen
    if not give_pierce and not 0.0 < t < 1.0:  # the segment does not meet the plane: none needed
        try:
            parts = portions(d, view, Ds, Es, face, None)
        except NeedsPiercing:  # it lies over the face without crossing an edge
            parts = portions(d, view, Ds, Es, face, pierce_at)
    else:
        parts = portions(d, view, Ds, Es, face, pierce_at)
    line = Line(Ds.seen, Es.seen)
    length = line.param(Es.seen)
    view_dir = np.array([0.0, 0.0, 1.0]) if view_name == PLAN else np.array([1.0, 0.0, 0.0])
    check_parts(
        parts, p, q, (a, b, c), view_dir, lambda pt: line.param(pt) / length, float(np.linalg.norm(q - p))
    )
    drawn = draw_portions(d, parts, label="DE")
    assert all(drawn[k].visible != drawn[k + 1].visible for k in range(len(drawn) - 1))


@SETTINGS
@given(frames(), points(5), st.floats(0.0, 360.0))
def test_parts_seen_and_hidden_in_an_auxiliary_view_of_the_plan(
    frame: MongeFrame, pts: tuple[Vec, ...], fold_deg: float
) -> None:
    a, b, c, p, q = pts
    assume(parts_config(pts))
    n = unit(np.cross(b - a, c - a))
    assume(abs(n[2]) >= 0.2)
    assume(abs(float(np.dot(unit(q - p), n))) >= math.sin(math.radians(10)))
    x, t = plane_point(a, b, c, p, q)
    assume(float(np.max(np.abs(x))) <= 300.0 and min(abs(t), abs(1 - t)) * np.linalg.norm(q - p) >= 1.0)
    # the fold: a plan line along the horizontal direction u, 170 model units off the origin; the
    # new view looks horizontally along −w, from the side of the plan's points
    u = np.array([math.sin(math.radians(fold_deg)), math.cos(math.radians(fold_deg)), 0.0])  # (X, Y, 0)
    w = np.array([u[1], -u[0], 0.0])
    assume(abs(float(np.dot(n, w))) >= 0.2)  # the face is not seen nearly edge-on
    s = frame.scale
    far = -170.0 * w
    f0 = Point(frame.x0 + far[1] / s, frame.y_plan + far[0] / s, PLAN)
    f1 = Point(f0.x + 10 * u[1], f0.y + 10 * u[0], PLAN)
    new = aux_view("aux1", frame.plan, f0, f1, away_from=Point(frame.x0, frame.y_plan, PLAN))
    d = Drafter()
    A, B, C = (frame.place(d, xyz(v), k) for v, k in ((a, "A"), (b, "B"), (c, "C")))
    D, E = frame.place(d, xyz(p), "D"), frame.place(d, xyz(q), "E")
    seen = {
        k: Seen(project(d, new, frame.plan, P.plan, P.elev), P.plan)
        for P, k in zip((A, B, C, D, E), "ABCDE", strict=True)
    }
    face = [seen["A"], seen["B"], seen["C"]]
    assume(clear((seen["D"].seen, seen["E"].seen), [f.seen for f in face], 1.0 / s))
    # the recall lines of the new view (along w in the plan) must cut the line's and the edges' plans
    for k0, k1 in (("D", "E"), ("A", "B"), ("B", "C"), ("C", "A")):
        v = (pts["ABCDE".index(k1)] - pts["ABCDE".index(k0)])[:2]
        assume(np.linalg.norm(v) > 1.0 and abs(float(np.dot(unit(v), w[:2]))) < 0.99)
    I = pierce(d, frame, D, E, (A, B, C))
    pierce_at = project(d, new, frame.plan, I.plan, I.elev)
    parts = portions(d, new, seen["D"], seen["E"], face, pierce_at)
    line = Line(seen["D"].seen, seen["E"].seen)
    length = line.param(seen["E"].seen)
    check_parts(parts, p, q, (a, b, c), w, lambda pt: line.param(pt) / length, float(np.linalg.norm(q - p)))


def test_inside_agrees_with_shapely() -> None:
    rng = np.random.default_rng(5)
    for _ in range(200):
        tri = [Point(*map(float, rng.uniform(0, 100, 2)), PLAN) for _ in range(3)]
        poly = Polygon([(v.x, v.y) for v in tri])
        if poly.area < 50:
            continue
        p = Point(*map(float, rng.uniform(0, 100, 2)), PLAN)
        if poly.exterior.distance(SPoint(p.x, p.y)) < 1e-6:
            continue
        assert inside(p, tri) == poly.contains(SPoint(p.x, p.y))
    flat = [Point(0.0, 0.0, PLAN), Point(10.0, 10.0, PLAN), Point(20.0, 20.0, PLAN)]
    assert not inside(Point(10.0, 10.0, PLAN), flat)  # a face seen edge-on has no inside


def test_in_front_refuses_a_crossing_where_the_two_meet_in_space() -> None:
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    A, B = frame.place(d, (10.0, 0.0, 10.0), "A"), frame.place(d, (50.0, 40.0, 50.0), "B")
    D, E = (
        frame.place(d, (50.0, 0.0, 10.0), "D"),
        frame.place(d, (10.0, 40.0, 50.0), "E"),
    )  # meets AB at (30, 20, 30)
    at = g.intersect_lines(Line(A.plan, B.plan), Line(D.plan, E.plan))
    with pytest.raises(GeometryError, match="meet in space"):
        in_front(d, frame.plan, at, (D.elev, E.elev), (A.elev, B.elev))
    # and one that is clearly in front
    E2 = frame.place(d, (10.0, 40.0, 90.0), "E")
    at2 = g.intersect_lines(Line(A.plan, B.plan), Line(D.plan, E2.plan))
    assert in_front(d, frame.plan, at2, (D.elev, E2.elev), (A.elev, B.elev))


def test_a_segment_wholly_over_the_face_is_decided_at_its_ends_by_a_line_of_the_face(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """D′E′ lies inside the triangle's plan and crosses no edge: each side of the piercing point
    is decided at D or E against the line of the face through it and a vertex (nothing produced;
    the vertex whose opposite edge is a profile line, AB, is passed over)."""
    import drafting.dg.visibility as visibility

    def no_crossing_test(*args: object) -> bool:
        raise AssertionError("decided at a crossing with an edge produced")

    monkeypatch.setattr(visibility, "in_front", no_crossing_test)
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    A, B, C = (frame.place(d, v, k) for v, k in (((0, 0, 0), "A"), ((80, 0, 40), "B"), ((0, 80, 40), "C")))
    D, E = (
        frame.place(d, (20.0, 20.0, 40.0), "D"),
        frame.place(d, (30.0, 25.0, 10.0), "E"),
    )  # D above, E below
    face = [seen_in(frame.plan, P) for P in (A, B, C)]
    I = pierce(d, frame, D, E, (A, B, C))
    assert model(frame, I) == pytest.approx([20 + 10 * 20 / 37.5, 20 + 5 * 20 / 37.5, 40 - 30 * 20 / 37.5])
    parts = portions(d, frame.plan, seen_in(frame.plan, D), seen_in(frame.plan, E), face, I.plan)
    assert [p.visible for p in parts] == [True, False]  # seen from above: D's part above the plane
    drawn = d.step(1, "x").elements
    box = max(max(abs(e.shape.x - 200), abs(e.shape.y - 150)) for e in drawn if isinstance(e.shape, Point))
    assert box <= 80.0 + 1e-9  # no edge produced beyond the triangle


def test_inside_many_is_inside_for_each_point() -> None:
    """visibility.inside_many (numpy, all points and edges at once) answers as inside() point by
    point: on random polygons, points on a vertex's level and on no-area polygons too."""
    import random

    from drafting.core.geometry import Point as P
    from drafting.dg.visibility import inside, inside_many

    rnd = random.Random(7)
    for t in range(400):
        n = rnd.randint(3, 30)
        poly = [P(rnd.uniform(0, 10), rnd.choice([rnd.uniform(0, 10), 5.0]), "plan") for _ in range(n)]
        if t % 9 == 0:
            poly = [P(float(i), 2.0 * i, "plan") for i in range(n)]  # a face seen edge-on
        pts = [
            P(
                rnd.choice([rnd.uniform(-1, 11), poly[0].x]),
                rnd.choice([rnd.uniform(-1, 11), 5.0, poly[1].y]),
                "plan",
            )
            for _ in range(25)
        ]
        assert inside_many(pts, poly) == [inside(p, poly) for p in pts], t
