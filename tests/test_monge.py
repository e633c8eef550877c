"""The Monge operations of :mod:`drafting.dg.monge` against exact 3D vector geometry (numpy).

Each test places random *given* points with :meth:`MongeFrame.place`, drafts with the kernel at
σ = 0, turns the sheet points it found back into model coordinates with the frame's conventions
(elevation x = x0 + Y/s, y = y_elev − Z/s; plan x = x0 + Y/s, y = y_plan + X/s) and compares
them with the same point computed directly in 3D. Tolerance: 1e-9 of the model size.

Configurations near a degenerate one (a line nearly parallel to the ground line, an angle under
about 5°–10°, an intersection far off the sheet) are excluded with ``assume``: the constructions
are textbook ones, and those are exactly the cases the textbook tells you to avoid.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Line, Point
from drafting.core.record import record
from drafting.dg.monge import (
    ELEVATION,
    PLAN,
    MongeFrame,
    Proj,
    View,
    aux_view,
    back,
    counter_rabat,
    line_plane,
    plane_perpendicular,
    project,
    rabat,
    trace_h,
    trace_v,
)
from drafting.dg.surfaces import true_length
from drafting.tools.instruments import Drafter

REL = 1e-9
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
SIN5, SIN10 = math.sin(math.radians(5)), math.sin(math.radians(10))

Vec = np.ndarray


# ----------------------------------------------------------------------------------------------
# the frame's conventions, written out once for the tests


def plan_xy(frame: MongeFrame, p: Vec) -> tuple[float, float]:
    X, Y, _ = p
    return frame.x0 + Y / frame.scale, frame.y_plan + X / frame.scale


def elev_xy(frame: MongeFrame, p: Vec) -> tuple[float, float]:
    _, Y, Z = p
    return frame.x0 + Y / frame.scale, frame.y_elev - Z / frame.scale


def model(frame: MongeFrame, P: Proj) -> Vec:
    """The model point whose projections are P′ and P″ (and a check that they are recalled)."""
    s = frame.scale
    assert P.plan.view == PLAN and P.elev.view == ELEVATION
    return np.array([(P.plan.y - frame.y_plan) * s, (P.elev.x - frame.x0) * s, (frame.y_elev - P.elev.y) * s])


def plan_line_model(frame: MongeFrame, line: Line) -> tuple[Vec, Vec]:
    """Two model points (Z = 0) of a line drawn in the plan."""
    s = frame.scale
    return tuple(  # type: ignore[return-value]
        np.array([(p.y - frame.y_plan) * s, (p.x - frame.x0) * s, 0.0]) for p in (line.p, line.q)
    )


def elev_line_model(frame: MongeFrame, line: Line) -> tuple[Vec, Vec]:
    """Two model points (X = 0) of a line drawn in the elevation."""
    s = frame.scale
    return tuple(  # type: ignore[return-value]
        np.array([0.0, (p.x - frame.x0) * s, (frame.y_elev - p.y) * s]) for p in (line.p, line.q)
    )


def assert_close(a: Sequence[float] | Vec, b: Sequence[float] | Vec, size: float, rel: float = REL) -> None:
    __tracebackhide__ = True
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    err = float(np.max(np.abs(a - b)))
    assert err <= rel * size, f"{a} != {b}: error {err:.3g} > {rel * size:.3g}"


def angle_between(u: Vec, v: Vec) -> float:
    """Angle (degrees, 0–180) between two vectors."""
    return math.degrees(math.atan2(float(np.linalg.norm(np.cross(u, v))), float(np.dot(u, v))))


def line_angle(u: Vec, v: Vec) -> float:
    """Angle (degrees, 0–90) between two undirected lines."""
    a = angle_between(u, v)
    return min(a, 180.0 - a)


def xyz(p: Vec) -> tuple[float, float, float]:
    return float(p[0]), float(p[1]), float(p[2])


def unit(v: Vec) -> Vec:
    return v / np.linalg.norm(v)


# ----------------------------------------------------------------------------------------------
# strategies


@record
class Config:
    frame: MongeFrame
    size: float  #: the model size L: coordinates lie in [−L, L]
    pts: tuple[Vec, ...]

    @property
    def mm(self) -> float:
        """The model size in sheet mm."""
        return self.size / self.frame.scale


@st.composite
def frames(draw: st.DrawFn) -> MongeFrame:
    s = draw(st.floats(0.5, 5.0))
    x0 = draw(st.floats(150.0, 250.0))
    y_elev = draw(st.floats(100.0, 200.0))
    gap = draw(st.one_of(st.just(0.0), st.floats(5.0, 60.0)))
    return MongeFrame(x0, y_elev, y_elev + gap, s)


def configs(n: int) -> st.SearchStrategy[Config]:
    @st.composite
    def build(draw: st.DrawFn) -> Config:
        frame = draw(frames())
        size = draw(st.floats(10.0, 100.0))
        c = st.floats(-1.0, 1.0)
        pts = tuple(size * np.array([draw(c), draw(c), draw(c)]) for _ in range(n))
        return Config(frame, size, pts)

    return build()


# ----------------------------------------------------------------------------------------------
# place and read


@SETTINGS
@given(configs(1))
def test_place_puts_both_projections_on_one_recall_line_and_read_xyz_gives_them_back(cfg: Config) -> None:
    frame, (p,) = cfg.frame, cfg.pts
    d = Drafter()
    origin = d.place(frame.x0, frame.y_elev, ELEVATION)
    P = frame.place(d, xyz(p), "P")
    assert (P.plan.x, P.plan.y) == pytest.approx(plan_xy(frame, p), abs=REL * cfg.mm)
    assert (P.elev.x, P.elev.y) == pytest.approx(elev_xy(frame, p), abs=REL * cfg.mm)
    # the recall line drawn by place() joins P′ and P″ and is perpendicular to the ground line
    recall = [e.shape for e in d._elements if isinstance(e.shape, g.Segment)][-1]
    assert recall.p.x == pytest.approx(recall.q.x, abs=REL * cfg.mm)
    X, Y, Z = frame.read_xyz(d, "P", P, origin)
    assert_close((X, Y, Z), p, cfg.size)
    step = d.step(1, "read P")
    assert [r.name for r in step.readings] == ["X_P", "Y_P", "Z_P"]
    assert {e.label for e in step.elements} >= {"P′", "P″"}


@SETTINGS
@given(configs(2))
def test_recall_lines_carry_a_point_from_one_view_to_the_other(cfg: Config) -> None:
    frame, (p, q) = cfg.frame, cfg.pts
    assume(np.linalg.norm(q - p) >= 0.2 * cfg.size)
    assume(abs(q[1] - p[1]) >= SIN5 * np.linalg.norm(q - p))  # PQ not in a profile plane Y = const
    d = Drafter()
    P, Q = frame.place(d, xyz(p), "P"), frame.place(d, xyz(q), "Q")
    m = (p + q) / 2
    # M′ on P′Q′ is given; its elevation is found on P″Q″ by the recall line, and back again
    M1 = Point(*plan_xy(frame, m), PLAN)
    M2 = frame.to_elev(d, M1, Line(P.elev, Q.elev))
    assert (M2.x, M2.y) == pytest.approx(elev_xy(frame, m), abs=REL * cfg.mm)
    M1b = frame.to_plan(d, M2, Line(P.plan, Q.plan))
    assert (M1b.x, M1b.y) == pytest.approx((M1.x, M1.y), abs=REL * cfg.mm)


# ----------------------------------------------------------------------------------------------
# true length and point view


@SETTINGS
@given(configs(2))
def test_true_length_by_the_right_triangle_is_the_3d_distance(cfg: Config) -> None:
    frame, (p, q) = cfg.frame, cfg.pts
    assume(np.linalg.norm(q - p) >= 0.01 * cfg.size)
    d = Drafter()
    P, Q = frame.place(d, xyz(p), "P"), frame.place(d, xyz(q), "Q")
    mm = true_length(d, frame, P, Q, "PQ")
    (reading,) = d.step(1, "true length").readings
    assert reading.name == "PQ"
    assert mm * frame.scale == pytest.approx(np.linalg.norm(q - p), abs=REL * cfg.size)
    assert reading.value == pytest.approx(np.linalg.norm(q - p), abs=REL * cfg.size)


@SETTINGS
@given(frames(), st.floats(-50, 50), st.floats(-50, 50), st.floats(-50, 50), st.floats(1.0, 80))
def test_true_length_of_a_vertical_line_is_its_height(
    frame: MongeFrame, X: float, Y: float, Z: float, h: float
) -> None:
    d = Drafter()
    P, Q = frame.place(d, (X, Y, Z), "P"), frame.place(d, (X, Y, Z + h), "Q")
    assert g.distance(P.plan, Q.plan) == 0  # the plan of a vertical line is a point
    assert true_length(d, frame, P, Q, "PQ") * frame.scale == pytest.approx(h, abs=REL * 100)
    assert d.step(1, "t").readings[0].value == pytest.approx(h, abs=REL * 100)


def first_aux(frame: MongeFrame, base: View, a: Point, b: Point, offset_mm: float) -> View:
    """An auxiliary view whose fold is parallel to a→b in ``base``, offset_mm to the right of it."""
    line = Line(a, b)
    ux, uy = line.direction
    rx, ry = -uy, ux  # right of a→b on a y-down sheet
    f1 = Point(a.x + offset_mm * rx, a.y + offset_mm * ry, base.name)
    f2 = Point(f1.x + 10 * ux, f1.y + 10 * uy, base.name)
    return aux_view("aux1", base, f1, f2, away_from=a)


@SETTINGS
@given(configs(3), st.sampled_from([PLAN, ELEVATION]), st.floats(5.0, 40.0))
def test_two_successive_auxiliary_views_show_a_line_in_true_length_then_as_a_point(
    cfg: Config, base_name: str, offset_mm: float
) -> None:
    frame, (p, q, r) = cfg.frame, cfg.pts
    assume(np.linalg.norm(q - p) >= 0.2 * cfg.size)
    # the line's projection in the base view is not (nearly) a point
    dropped = 2 if base_name == PLAN else 0  # the plan drops Z, the elevation X
    pq = np.delete(q - p, dropped)
    assume(np.linalg.norm(pq) >= SIN10 * np.linalg.norm(q - p))
    d = Drafter()
    P, Q, R = (frame.place(d, xyz(v), n) for v, n in ((p, "P"), (q, "Q"), (r, "R")))
    base = frame.view(base_name)

    def in_base(X: Proj) -> Point:
        return X.plan if base_name == PLAN else X.elev

    def in_prev(X: Proj) -> Point:
        return X.elev if base_name == PLAN else X.plan

    v1 = first_aux(frame, base, in_base(P), in_base(Q), offset_mm)
    P1, Q1, R1 = (project(d, v1, base, in_base(X), in_prev(X)) for X in (P, Q, R))
    # the fold is parallel to the line's projection: the line shows in true length
    assert g.distance(P1, Q1) * frame.scale == pytest.approx(np.linalg.norm(q - p), abs=REL * cfg.size)
    # heights above the new fold are those above the old one (Z from the plan, X from the elevation)
    height = 2 if base_name == PLAN else 0
    assert v1.fold.side(P1) * frame.scale == pytest.approx(p[height], abs=REL * cfg.size)
    assert v1.fold.side(R1) * frame.scale == pytest.approx(r[height], abs=REL * cfg.size)
    # second fold perpendicular to P₁Q₁ beyond Q₁
    ax = Line(P1, Q1)
    f2a = ax.at(ax.param(Q1) + offset_mm)
    f2b = Point(f2a.x - 10 * ax.direction[1], f2a.y + 10 * ax.direction[0], "aux1")
    v2 = aux_view("aux2", v1, f2a, f2b, away_from=P1)
    P2, Q2, R2 = (project(d, v2, v1, X1, in_base(X)) for X1, X in ((P1, P), (Q1, Q), (R1, R)))
    assert g.distance(P2, Q2) <= REL * cfg.mm  # the point view of PQ
    # and in the point view, R shows at its true distance from the line PQ
    dist = np.linalg.norm(np.cross(r - p, unit(q - p)))
    assert g.distance(P2, R2) * frame.scale == pytest.approx(dist, abs=REL * cfg.size)
    # back(): from the second view to the first onto a line through R₁ across the recall line,
    # and from the first to the base view onto a line through R's base projection along the fold
    ux, uy = ax.direction
    R1b = back(d, v2, R2, Line(R1, R1.moved(-uy, ux)))
    assert (R1b.x, R1b.y) == pytest.approx((R1.x, R1.y), abs=REL * cfg.mm * 10)
    fx, fy = v1.fold.direction
    Rb = back(d, v1, R1, Line(in_base(R), in_base(R).moved(fx, fy)))
    assert (Rb.x, Rb.y) == pytest.approx((in_base(R).x, in_base(R).y), abs=REL * cfg.mm * 10)


def test_project_refuses_a_view_not_derived_from_the_base() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    P = frame.place(d, (10, 20, 30), "P")
    v1 = aux_view("aux1", frame.plan, Point(150, 200, PLAN), Point(250, 220, PLAN), away_from=P.plan)
    with pytest.raises(GeometryError, match="view aux1 is not derived from elevation"):
        project(d, v1, frame.elevation, P.elev, P.plan)


# ----------------------------------------------------------------------------------------------
# traces of a line


@SETTINGS
@given(configs(2))
def test_trace_h_is_where_the_line_meets_the_horizontal_plane(cfg: Config) -> None:
    frame, (p, q) = cfg.frame, cfg.pts
    v = q - p
    assume(np.linalg.norm(v) >= 0.2 * cfg.size)
    assume(abs(v[2]) >= SIN5 * np.linalg.norm(v))  # not horizontal
    assume(np.linalg.norm(v[:2]) >= SIN5 * np.linalg.norm(v))  # not vertical (the plan is a point)
    assume(abs(v[1]) >= SIN5 * np.linalg.norm(v[:2]))  # plan not perpendicular to the ground line
    t = -p[2] / v[2]
    h = p + t * v
    assume(np.max(np.abs(h)) <= 5 * cfg.size)
    d = Drafter()
    P, Q = frame.place(d, xyz(p), "P"), frame.place(d, xyz(q), "Q")
    H = trace_h(d, frame, P, Q, label="H")
    assert_close(model(frame, H), h, cfg.size)
    assert H.elev.y == pytest.approx(frame.y_elev, abs=REL * cfg.mm)  # on the ground line


@SETTINGS
@given(configs(2))
def test_trace_v_is_where_the_line_meets_the_vertical_plane(cfg: Config) -> None:
    frame, (p, q) = cfg.frame, cfg.pts
    v = q - p
    assume(np.linalg.norm(v) >= 0.2 * cfg.size)
    assume(abs(v[0]) >= SIN5 * np.linalg.norm(v))  # not parallel to the YZ plane
    assume(np.linalg.norm(v[1:]) >= SIN5 * np.linalg.norm(v))  # not along X (the elevation is a point)
    assume(abs(v[1]) >= SIN5 * np.linalg.norm(v[1:]))  # elevation not perpendicular to the ground line
    t = -p[0] / v[0]
    w = p + t * v
    assume(np.max(np.abs(w)) <= 5 * cfg.size)
    d = Drafter()
    P, Q = frame.place(d, xyz(p), "P"), frame.place(d, xyz(q), "Q")
    V = trace_v(d, frame, P, Q, label="V")
    assert_close(model(frame, V), w, cfg.size)
    assert V.plan.y == pytest.approx(frame.y_plan, abs=REL * cfg.mm)


def test_trace_h_of_a_horizontal_line_raises_parallel() -> None:
    frame = MongeFrame(200, 150, 170, 1.0)
    d = Drafter()
    P, Q = frame.place(d, (10, 20, 30), "P"), frame.place(d, (25, -5, 30), "Q")
    with pytest.raises(Parallel, match=r"are parallel \(angle 0\.00e\+00°\)"):
        trace_h(d, frame, P, Q)


# ----------------------------------------------------------------------------------------------
# a plane perpendicular to a line; line ∩ plane


def plane_ok(n: Vec) -> bool:
    """The plane ⊥ n has traces the construction can draw: n neither vertical nor horizontal,
    and its horizontals not parallel to the ground line (n_Y away from 0)."""
    n = unit(n)
    horiz = math.hypot(n[0], n[1])
    return horiz >= SIN10 and abs(n[2]) >= SIN10 and abs(n[1]) >= SIN10 * horiz


@SETTINGS
@given(configs(2))
def test_plane_perpendicular_has_the_traces_of_the_plane_through_a_normal_to_oa(cfg: Config) -> None:
    frame, (a, o) = cfg.frame, cfg.pts
    n = a - o
    assume(np.linalg.norm(n) >= 0.2 * cfg.size and plane_ok(n))
    d = Drafter()
    A, O = frame.place(d, xyz(a), "A"), frame.place(d, xyz(o), "O")
    rho = plane_perpendicular(d, frame, A, O)
    for pt in (*plan_line_model(frame, rho.h), *elev_line_model(frame, rho.v)):
        # both points of each trace lie in the plane (n · (X − A) = 0)
        assert abs(float(np.dot(unit(n), pt - a))) <= REL * cfg.size * 10
    # the two traces meet on the ground line
    m_plan = g.intersect_lines(rho.h, frame.ground_plan)
    m_elev = g.intersect_lines(rho.v, frame.ground_elev)
    assert m_plan.x == pytest.approx(m_elev.x, abs=REL * cfg.mm * 10)
    labels = {e.label for e in d._elements}
    assert {"h", "v"} <= labels


@SETTINGS
@given(configs(4))
def test_line_plane_agrees_with_the_vector_intersection(cfg: Config) -> None:
    frame, (a, o, p, q) = cfg.frame, cfg.pts
    n, v = a - o, q - p
    assume(np.linalg.norm(n) >= 0.2 * cfg.size and plane_ok(n))
    assume(np.linalg.norm(v) >= 0.2 * cfg.size)
    # the line: not nearly parallel to the plane; its plan not near either axis direction, nor
    # nearly parallel to the plane's horizontal trace
    assume(90 - line_angle(v, n) >= 10)
    vh = np.array([v[0], v[1], 0.0])
    assume(np.linalg.norm(vh) >= SIN10 * np.linalg.norm(v))
    assume(line_angle(vh, np.array([1.0, 0, 0])) >= 10 and line_angle(vh, np.array([0, 1.0, 0])) >= 10)
    h_dir = np.cross(n, [0, 0, 1.0])
    assume(line_angle(vh, h_dir) >= 10)
    t = float(np.dot(n, a - p) / np.dot(n, v))
    x = p + t * v
    assume(np.max(np.abs(x)) <= 3 * cfg.size)
    d = Drafter()
    A, O = frame.place(d, xyz(a), "A"), frame.place(d, xyz(o), "O")
    P, Q = frame.place(d, xyz(p), "P"), frame.place(d, xyz(q), "Q")
    rho = plane_perpendicular(d, frame, A, O)
    a1 = g.intersect_lines(Line(P.plan, Q.plan), rho.h)
    b1 = g.intersect_lines(Line(P.plan, Q.plan), frame.ground_plan)
    assume(g.distance(a1, b1) >= 0.05 * cfg.mm)
    X = line_plane(d, frame, rho, P, Q, label="X")
    assert_close(model(frame, X), x, cfg.size)
    labels = {e.label for e in d._elements}
    assert {"X′", "X″"} <= labels


@SETTINGS
@given(configs(4))
def test_line_plane_of_a_frontal_line(cfg: Config) -> None:
    """PQ parallel to the vertical plane (X_P = X_Q): its projecting plane is frontal too, and it
    cuts ρ in the frontal line through the point where P′Q′ meets h, parallel to v."""
    frame, (a, o, p, q) = cfg.frame, cfg.pts
    q = np.array([p[0], q[1], q[2]])
    n, v = a - o, q - p
    assume(np.linalg.norm(n) >= 0.2 * cfg.size and plane_ok(n))
    assume(np.linalg.norm(v) >= 0.2 * cfg.size and abs(v[1]) >= SIN10 * np.linalg.norm(v))
    assume(90 - line_angle(v, n) >= 10)
    t = float(np.dot(n, a - p) / np.dot(n, v))
    x = p + t * v
    assume(np.max(np.abs(x)) <= 3 * cfg.size)
    d = Drafter()
    A, O = frame.place(d, xyz(a), "A"), frame.place(d, xyz(o), "O")
    P, Q = frame.place(d, xyz(p), "P"), frame.place(d, xyz(q), "Q")
    rho = plane_perpendicular(d, frame, A, O)
    X = line_plane(d, frame, rho, P, Q, label="X")
    assert_close(model(frame, X), x, cfg.size)


# ----------------------------------------------------------------------------------------------
# rabatment


def in_plane_points(cfg: Config, a: Vec, n: Vec, coeffs: Sequence[tuple[float, float]]) -> list[Vec]:
    e1 = unit(np.cross(n, [0.3, 0.5, 0.7]) if abs(unit(n)[2]) > 0.9 else np.cross(n, [0, 0, 1.0]))
    e2 = unit(np.cross(n, e1))
    return [a + cfg.size * (u * e1 + w * e2) for u, w in coeffs]


@SETTINGS
@given(
    configs(2),
    st.lists(st.tuples(st.floats(-1, 1), st.floats(-1, 1)), min_size=3, max_size=3),
    st.sampled_from(["h", "v"]),
)
def test_rabatment_shows_the_plane_in_true_size_and_counter_rabatment_undoes_it(
    cfg: Config, coeffs: list[tuple[float, float]], hinge_name: str
) -> None:
    frame, (a, o) = cfg.frame, cfg.pts
    n = a - o
    assume(np.linalg.norm(n) >= 0.2 * cfg.size and plane_ok(n))
    # the plane is not perpendicular to the projection plane it is revolved into (else its points
    # project onto the hinge: see test_rabat_raises_for_a_point_whose_projection_lies_on_the_hinge)
    assume(abs(unit(n)[0 if hinge_name == "v" else 2]) >= SIN10)
    pts = in_plane_points(cfg, a, n, coeffs)
    # the distance of each point from the projection plane the plane is revolved into
    k = 2 if hinge_name == "h" else 0
    assume(all(abs(p[k]) >= 0.05 * cfg.size for p in pts))
    assume(all(np.max(np.abs(p)) <= 3 * cfg.size for p in pts))
    d = Drafter()
    A, O = frame.place(d, xyz(a), "A"), frame.place(d, xyz(o), "O")
    rho = plane_perpendicular(d, frame, A, O)
    hinge = rho.h if hinge_name == "h" else rho.v
    projs = [frame.place(d, xyz(p), f"Q{i}") for i, p in enumerate(pts)]
    on = [(P.plan if hinge_name == "h" else P.elev) for P in projs]
    # the hinge in model space (on Z = 0 for h, on X = 0 for v), for the true distances from it
    hinge_model = plan_line_model(frame, hinge) if hinge_name == "h" else elev_line_model(frame, hinge)
    hdir = unit(hinge_model[1] - hinge_model[0])
    rab = [
        rabat(d, hinge, p1, abs(p[k]) / frame.scale, f"({i})")
        for i, (p1, p) in enumerate(zip(on, pts, strict=True))
    ]
    for i, (r, p) in enumerate(zip(rab, pts, strict=True)):
        # the rabatted point lies on the perpendicular from the projection to the hinge ...
        assert g.distance(g.foot(r, hinge), g.foot(on[i], hinge)) <= REL * cfg.mm * 10
        # ... on the projection's side, at the point's true distance from the hinge
        assert hinge.side(r) * hinge.side(on[i]) > 0
        true_d = np.linalg.norm(np.cross(p - hinge_model[0], hdir))
        assert abs(hinge.side(r)) * frame.scale == pytest.approx(true_d, abs=REL * cfg.size * 10)
    for i in range(3):
        for j in range(i + 1, 3):
            # the rabatted plane is the true shape: distances are the 3D distances
            assert g.distance(rab[i], rab[j]) * frame.scale == pytest.approx(
                np.linalg.norm(pts[i] - pts[j]), abs=REL * cfg.size * 10
            )
    # counter-rabatment of point 1 from point 0, where the construction is well conditioned
    joint = Line(rab[0], rab[1]) if g.distance(rab[0], rab[1]) > 0 else None
    assume(joint is not None)
    assert joint is not None
    ang = line_angle(np.array([*joint.direction, 0.0]), np.array([*hinge.direction, 0.0]))
    assume(5 <= ang <= 85)
    s = g.intersect_lines(joint, hinge)
    assume(g.distance(s, on[0]) >= 0.05 * cfg.mm)
    back_1 = counter_rabat(d, hinge, rab[1], rab[0], on[0], label="Q1")
    assert (back_1.x, back_1.y) == pytest.approx((on[1].x, on[1].y), abs=1e-8 * cfg.mm)


def test_rabat_raises_for_a_point_whose_projection_lies_on_the_hinge() -> None:
    d = Drafter()
    hinge = Line(Point(150, 170, PLAN), Point(250, 190, PLAN))
    on = hinge.at(37.0)
    with pytest.raises(GeometryError, match=r"\(P\) .*hinge line through \(150\.0000, 170\.0000\) in plan"):
        rabat(d, hinge, on, 12.0, "(P)")


def test_traces_of_lines_whose_projection_is_a_point() -> None:
    """A vertical line meets Z = 0 at its plan point; a line along X meets X = 0 at its
    elevation point (the textbook answer, not an error)."""
    from drafting.dg.monge import MongeFrame, trace_h, trace_v
    from drafting.tools.instruments import Drafter

    frame = MongeFrame(100.0, 80.0, 120.0, 2.0)
    d = Drafter()
    P = frame.place(d, (10.0, 20.0, 30.0), "P")
    Q = frame.place(d, (10.0, 20.0, 50.0), "Q")
    H = trace_h(d, frame, P, Q)
    assert (H.plan.x, H.plan.y) == (P.plan.x, P.plan.y)
    assert abs(H.elev.y - 80.0) < 1e-12 and abs(H.elev.x - P.plan.x) < 1e-12
    R = frame.place(d, (-5.0, 20.0, 30.0), "R")
    V = trace_v(d, frame, P, R)
    assert (V.elev.x, V.elev.y) == (P.elev.x, P.elev.y)
    assert abs(V.plan.y - 120.0) < 1e-12 and abs(V.plan.x - P.elev.x) < 1e-12
