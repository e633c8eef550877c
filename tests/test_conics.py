"""The kernel of plane sections (:mod:`drafting.dg.conics`) against numpy 3D geometry.

Random planes by their traces, spheres and cones, drafted exactly on random frames: edge views
show the plane as a line at the points' true heights; points on levels lie on the surface and the
plane; the rabatment keeps every distance; the conic's kind follows the plane's inclination
against the generators'; the drawing aids (midpoint, Thales, circle division, the ellipse on
conjugate diameters, its arcs, the French curve) do what they say.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, event, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.geometry import Circle, Ellipse, Line, Point, Polyline
from drafting.dg.conics import (
    EdgeView,
    GivenPlane,
    PlaneThroughApex,
    Revolution,
    Section,
    conic_kind,
    curve_spans,
    divide,
    divide_circle,
    edge_view,
    ellipse_arcs,
    ellipse_by_conjugates,
    french_curve,
    from_edge,
    height,
    midpoint,
    place_plane,
    rabat_by_edge,
    rabat_point,
    to_edge,
)
from drafting.dg.monge import MongeFrame, Proj
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

SETTINGS = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
REL = 1e-9
C = LineClass


def model(frame: MongeFrame, P: Proj) -> np.ndarray:
    s = frame.scale
    return np.array([(P.plan.y - frame.y_plan) * s, (P.elev.x - frame.x0) * s, (frame.y_elev - P.elev.y) * s])


@st.composite
def frames(draw: st.DrawFn) -> MongeFrame:
    s = draw(st.sampled_from([0.5, 1.0, 2.0]))
    y_elev = draw(st.floats(120.0, 180.0))
    gap = draw(st.one_of(st.just(0.0), st.floats(5.0, 40.0)))
    return MongeFrame(draw(st.floats(150.0, 250.0)), y_elev, y_elev + gap, s)


@st.composite
def planes(draw: st.DrawFn) -> tuple[float, tuple[float, float], tuple[float, float]]:
    """M, H, V of a plane neither vertical nor through the ground line; frontal-projecting at times."""
    m = draw(st.floats(-40.0, 40.0))
    hx = draw(st.floats(20.0, 80.0))
    frontal = draw(st.booleans())
    hy = m if frontal else m + draw(st.floats(-60.0, 60.0).filter(lambda t: abs(t) > 8))
    vy = m + draw(st.floats(-60.0, 60.0).filter(lambda t: abs(t) > 8))
    vz = draw(st.floats(20.0, 70.0))
    return m, (hx, hy), (vy, vz)


def normal(m: float, H: tuple[float, float], V: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    M = np.array([0.0, m, 0.0])
    n = np.cross(np.array([H[0], H[1], 0.0]) - M, np.array([0.0, V[0], V[1]]) - M)
    return n / np.linalg.norm(n), M


def setup(
    frame: MongeFrame, m: float, H: tuple[float, float], V: tuple[float, float]
) -> tuple[Drafter, GivenPlane, EdgeView]:
    d = Drafter()
    plane = place_plane(d, frame, m, H, V)
    at = d.lay_off(plane.traces.h, plane.M.plan, 60.0 / frame.scale)
    ev = edge_view(d, frame, plane, at, plane.M.plan)
    return d, plane, ev


def point_on_plane(n: np.ndarray, M: np.ndarray, u: float, w: float) -> np.ndarray:
    """A point of the plane: M + u·e + w·f, e and f an orthonormal frame of the plane."""
    e = np.cross(n, [0.0, 0.0, 1.0])
    e /= np.linalg.norm(e)
    f = np.cross(n, e)
    if f[2] < 0:
        f = -f  # w up the plane's line of steepest slope
    return M + u * e + w * f


@given(frames(), planes(), st.floats(-50, 50), st.floats(10, 60))
@SETTINGS
def test_edge_view_shows_the_plane_as_a_line_at_true_heights(
    frame: MongeFrame, pl: tuple[float, tuple[float, float], tuple[float, float]], u: float, w: float
) -> None:
    m, H, V = pl
    n, M = normal(m, H, V)
    d, plane, ev = setup(frame, m, H, V)
    assert ev.is_elevation == (H[1] == m)
    P3 = point_on_plane(n, M, u, w)
    assume(P3[2] > 1.0)
    P = frame.place(d, (float(P3[0]), float(P3[1]), float(P3[2])), "P")
    p = to_edge(d, ev, P)
    size = 200.0
    assert abs(ev.edge.side(p)) <= REL * size
    span, sign = height(d, ev, p)
    assert sign * span.mm * frame.scale == pytest.approx(P3[2], abs=REL * size)
    # and back: the recall to a line through P′ ⊥ h, the elevation by the height
    h = plane.traces.h
    through = Line(P.plan, Point(P.plan.x - h.direction[1], P.plan.y + h.direction[0], "plan"))
    back = from_edge(d, ev, p, through)
    assert g.distance(back.plan, P.plan) <= REL * size
    assert g.distance(back.elev, P.elev) <= REL * size


@given(frames(), planes(), st.floats(0.05, 0.95), st.floats(-0.6, 0.6))
@SETTINGS
def test_points_on_levels_lie_on_the_sphere_and_the_plane(
    frame: MongeFrame, pl: tuple[float, tuple[float, float], tuple[float, float]], t: float, dist: float
) -> None:
    m, H, V = pl
    n, M = normal(m, H, V)
    d, plane, ev = setup(frame, m, H, V)
    R = 30.0
    centre = point_on_plane(n, M, 10.0, 40.0) + dist * R * n
    O = frame.place(d, tuple(float(x) for x in centre), "O")  # type: ignore[arg-type]
    O1 = to_edge(d, ev, O)
    contour = d.compass(O1, R / frame.scale)
    axis = d.perpendicular(ev.fold, O1)
    sym = d.perpendicular(plane.traces.h, O.plan)
    sec = Section(d, ev, Revolution(O.plan, axis, contour, O1.moved(*ev.fold.direction)), plane.traces.h, sym)
    A1, B1 = g.intersect_line_circle(ev.edge, contour)
    p = Point(A1.x + t * (B1.x - A1.x), A1.y + t * (B1.y - A1.y), A1.view)
    for P in sec.on_level(p):
        X = model(frame, P)
        assert np.linalg.norm(X - centre) == pytest.approx(R, abs=REL * 200)
        assert float(np.dot(n, X - M)) == pytest.approx(0.0, abs=REL * 200)


@given(frames(), planes(), st.floats(15.0, 40.0), st.floats(40.0, 90.0), st.floats(0.1, 0.9))
@SETTINGS
def test_cone_kind_and_points_on_levels(
    frame: MongeFrame,
    pl: tuple[float, tuple[float, float], tuple[float, float]],
    r: float,
    zs: float,
    t: float,
) -> None:
    m, H, V = pl
    n, M = normal(m, H, V)
    d, plane, ev = setup(frame, m, H, V)
    apex = np.array([r + 10.0, m + 5.0, zs])
    off = float(np.dot(n, apex - M))
    assume(abs(off) > 2.0)
    S = frame.place(d, tuple(float(x) for x in apex), "S")  # type: ignore[arg-type]
    foot = frame.place(d, (float(apex[0]), float(apex[1]), 0.0), "K")
    S1, K1 = to_edge(d, ev, S), to_edge(d, ev, foot)
    G1 = d.lay_off(ev.fold_line, K1, -r / frame.scale)
    G2 = d.lay_off(ev.fold_line, K1, r / frame.scale)
    gens = (Line(G1, S1), Line(G2, S1))
    alpha = math.degrees(math.acos(abs(n[2])))
    phi = math.degrees(math.atan2(zs, r))
    assume(abs(alpha - phi) > 1e-6)
    kind = conic_kind(ev, gens, S1, K1)
    assert kind == ("ellipse" if alpha < phi else "hyperbola")
    # a level between the apex and the base, where α crosses it: two points on the cone and α
    h0 = ev.fold.side(ev.edge.at(0.0))
    slope = ev.fold.side(ev.edge.at(1.0)) - h0
    assume(abs(slope) > 0.05)
    p = ev.edge.at((t * zs / frame.scale - h0) / slope)
    axis = Line(S1, K1)
    sym = d.perpendicular(plane.traces.h, S.plan)
    sec = Section(d, ev, Revolution(S.plan, axis, gens[0]), plane.traces.h, sym)
    k = (r / zs) ** 2
    try:
        pts = sec.on_level(p)
    except g.NoIntersection:  # the level's circle misses α's horizontal there: α does not reach it
        event("level outside the section")
        return
    event("level inside the section")
    for P in pts:
        X = model(frame, P)
        cone = (X[0] - apex[0]) ** 2 + (X[1] - apex[1]) ** 2 - k * (X[2] - zs) ** 2
        assert cone == pytest.approx(0.0, abs=REL * 200 * 200)
        assert float(np.dot(n, X - M)) == pytest.approx(0.0, abs=REL * 200)


def test_a_plane_through_the_apex_is_named() -> None:
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    plane = place_plane(d, frame, 50.0, (10.0, 50.0), (0.0, 100.0))  # Z = 2(50 − Y)
    ev = edge_view(d, frame, plane)
    S = frame.place(d, (60.0, 0.0, 100.0), "S")
    K = frame.place(d, (60.0, 0.0, 0.0), "K")
    gens = (
        Line(d.lay_off(frame.ground_elev, K.elev, -50.0), S.elev),
        Line(d.lay_off(frame.ground_elev, K.elev, 50.0), S.elev),
    )
    with pytest.raises(PlaneThroughApex, match="apex"):
        conic_kind(ev, gens, S.elev, K.elev)


@given(
    frames(),
    planes(),
    st.lists(st.tuples(st.floats(-40, 40), st.floats(0, 60)), min_size=3, max_size=5),
    st.booleans(),
)
@SETTINGS
def test_rabatment_keeps_distances_and_fixes_the_trace(
    frame: MongeFrame,
    pl: tuple[float, tuple[float, float], tuple[float, float]],
    uv: list[tuple[float, float]],
    far: bool,
) -> None:
    m, H, V = pl
    n, M = normal(m, H, V)
    d, plane, ev = setup(frame, m, H, V)
    h = plane.traces.h
    pivot = d.intersect(ev.edge, ev.fold_line)
    pts3 = [point_on_plane(n, M, u, w) for u, w in uv]
    assume(all(P[2] > 1.0 or abs(P[2]) < 1e-12 for P in pts3))
    by_edge, by_height = [], []
    for P3 in pts3:
        P = frame.place(d, tuple(float(x) for x in P3), "P")  # type: ignore[arg-type]
        by_edge.append(rabat_by_edge(d, ev, h, pivot, to_edge(d, ev, P), P.plan, far=far))
        by_height.append(rabat_point(d, frame, h, P, far=far))
    s = frame.scale
    for i in range(len(pts3)):
        assert g.distance(by_edge[i], by_height[i]) <= REL * 400
        # on the side of h where the plan lies, or the other one
        plan_side = h.side(frame.place(d, tuple(float(x) for x in pts3[i]), "Q").plan)  # type: ignore[arg-type]
        assert (h.side(by_edge[i]) * plan_side > 0) != far or abs(plan_side) < 1e-9
        for j in range(i):
            true = float(np.linalg.norm(pts3[i] - pts3[j]))
            assert g.distance(by_edge[i], by_edge[j]) * s == pytest.approx(true, abs=REL * 400)


@given(st.floats(0, 200), st.floats(0, 200), st.floats(-80, 80), st.floats(-80, 80), st.integers(2, 9))
@SETTINGS
def test_midpoint_and_thales_division(x: float, y: float, dx: float, dy: float, n: int) -> None:
    assume(math.hypot(dx, dy) > 5)
    d = Drafter()
    a, b = Point(x, y, "plan"), Point(x + dx, y + dy, "plan")
    mid = midpoint(d, a, b)
    assert g.distance(mid, Point(x + dx / 2, y + dy / 2, "plan")) <= REL * 300
    parts = divide(d, a, b, n, side=Point(x - dy, y + dx, "plan"))
    assert len(parts) == n - 1
    for k, p in enumerate(parts, 1):
        assert g.distance(p, Point(x + k * dx / n, y + k * dy / n, "plan")) <= 1e-8 * 300
    assert divide(d, a, b, 1) == []


@given(st.floats(5, 60), st.floats(0, 360), st.integers(3, 24))
@SETTINGS
def test_circle_division(radius: float, start_deg: float, n: int) -> None:
    d = Drafter()
    c = Circle(Point(100.0, 100.0, "profile"), radius)
    pts = divide_circle(d, c, c.at(start_deg), n)
    assert len(pts) == n
    for k, p in enumerate(pts):
        assert g.distance(p, c.at(start_deg + 360.0 * k / n)) <= REL * 300


@given(
    st.floats(10, 40),
    st.floats(0, 2 * math.pi),
    st.floats(0.1, 1.4),
    st.floats(0, 2 * math.pi),
    st.floats(0, 2 * math.pi),
)
@SETTINGS
def test_the_ellipse_on_conjugate_diameters_is_the_projected_circle(
    rho: float, azimuth: float, tilt: float, spin: float, t: float
) -> None:
    """A circle of space projected on the plan: two perpendicular diameters give conjugate ones,
    and every other point of the circle lies on the ellipse they set."""
    nrm = np.array([math.sin(tilt) * math.cos(azimuth), math.sin(tilt) * math.sin(azimuth), math.cos(tilt)])
    e1 = np.cross(nrm, [0.0, 0.0, 1.0]) if tilt > 1e-3 else np.array([1.0, 0.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(nrm, e1)
    u = math.cos(spin) * e1 + math.sin(spin) * e2
    v = np.cross(nrm, u)
    centre = np.array([50.0, 60.0, 30.0])

    def plan(X: np.ndarray) -> Point:
        return Point(100.0 + X[1], 100.0 + X[0], "plan")

    d = Drafter()
    e = ellipse_by_conjugates(d, plan(centre), plan(centre + rho * u), plan(centre + rho * v))
    assert isinstance(e, Ellipse)
    P = plan(centre + rho * (math.cos(t) * u + math.sin(t) * v))
    (ux, uy), (vx, vy) = e.u, e.v
    det = ux * vy - uy * vx
    px, py = P.x - e.center.x, P.y - e.center.y
    assert math.hypot((px * vy - py * vx) / det, (ux * py - uy * px) / det) == pytest.approx(1.0, abs=1e-9)


def test_ellipse_arcs_split_at_two_points_by_the_side_kept() -> None:
    d = Drafter()
    e = Ellipse.from_axes(Point(100.0, 100.0, "plan"), 40.0, 20.0, 30.0)
    p, q = e.at(0.3), e.at(2.5)
    keep = e.at(1.4)  # on the arc from p to q through t = 1.4
    ellipse_arcs(d, e, p, q, keep, C.RESULT, C.HIDDEN)
    d.step(1, "arcs")
    arcs = {el.cls: el.shape for el in d.steps[0].elements}
    kept, other = arcs[C.RESULT], arcs[C.HIDDEN]
    assert isinstance(kept, Polyline) and isinstance(other, Polyline)
    for arc in (kept, other):
        assert {
            (round(arc.points[0].x, 9), round(arc.points[0].y, 9)),
            (round(arc.points[-1].x, 9), round(arc.points[-1].y, 9)),
        } == {
            (round(p.x, 9), round(p.y, 9)),
            (round(q.x, 9), round(q.y, 9)),
        }
    chord = Line(p, q)
    assert all(chord.side(x) * chord.side(keep) >= -1e-9 for x in kept.points)
    assert all(chord.side(x) * chord.side(keep) <= 1e-9 for x in other.points)


@given(
    st.lists(st.tuples(st.floats(0, 200), st.floats(0, 200)), min_size=2, max_size=8, unique=True),
    st.booleans(),
)
@SETTINGS
def test_french_curve_passes_through_its_points(xy: list[tuple[float, float]], closed: bool) -> None:
    pts = [Point(x, y, "elevation") for x, y in xy]
    spans = curve_spans(pts, closed)
    assert len(spans) == len(pts) - (0 if closed else 1)
    for k, span in enumerate(spans):
        assert span[0] == pts[k] and span[-1] == pts[(k + 1) % len(pts)]
    d = Drafter()
    classes = [C.RESULT if k % 2 else C.HIDDEN for k in range(len(spans))]
    french_curve(d, pts, closed=closed, classes=classes)
    d.step(1, "curve")
    drawn = [el for el in d.steps[0].elements if isinstance(el.shape, Polyline)]
    # one polyline per run of one class, alternating here: one per span
    assert len(drawn) == len(spans)
    assert [el.cls for el in drawn] == classes


def test_french_curve_merges_runs_of_one_class() -> None:
    pts = [Point(float(x), float(x * x) / 50, "plan") for x in range(0, 60, 10)]
    d = Drafter()
    french_curve(d, pts, classes=[C.RESULT, C.RESULT, C.HIDDEN, C.HIDDEN, C.RESULT], label="c")
    d.step(1, "curve")
    drawn = [el for el in d.steps[0].elements if isinstance(el.shape, Polyline)]
    assert [el.cls for el in drawn] == [C.RESULT, C.HIDDEN, C.RESULT]
    assert [el.label for el in drawn] == ["c", None, None]
    assert all(a.shape.points[-1] == b.shape.points[0] for a, b in pairwise(drawn))  # type: ignore[union-attr]
