"""Surfaces and the compound operations of :mod:`drafting.dg.surfaces` against 3D vector geometry.

cone ∩ cone by an auxiliary sphere (Hashish & Shebl, Fig. 5 step 2), line ∩ cylinder by the
auxiliary plane (step 5) and by the point view of the axis, true angle and point–line distance:
each drafted at σ = 0 and compared with numpy to 1e-9 of the model size; each degenerate case
raises a named error whose message names the elements.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, rabat
from drafting.dg.surfaces import (
    NoCommonGenerator,
    cones_by_sphere,
    cylinder,
    frontal_cone,
    line_cylinder_by_plane,
    line_cylinder_by_point_view,
    point_line_distance,
    sphere,
    true_angle,
    vertical_cone,
)
from drafting.tools.instruments import Drafter

REL = 1e-9
SIN10 = math.sin(math.radians(10))
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])

Vec = np.ndarray


def model(frame: MongeFrame, P: Proj) -> Vec:
    s = frame.scale
    return np.array([(P.plan.y - frame.y_plan) * s, (P.elev.x - frame.x0) * s, (frame.y_elev - P.elev.y) * s])


def xyz(p: Vec) -> tuple[float, float, float]:
    return float(p[0]), float(p[1]), float(p[2])


def unit(v: Vec) -> Vec:
    return v / np.linalg.norm(v)


def angle_between(u: Vec, v: Vec) -> float:
    return math.degrees(math.atan2(float(np.linalg.norm(np.cross(u, v))), float(np.dot(u, v))))


def assert_close(a: Vec, b: Vec, size: float, rel: float = REL) -> None:
    __tracebackhide__ = True
    err = float(np.max(np.abs(np.asarray(a, float) - np.asarray(b, float))))
    assert err <= rel * size, f"{a} != {b}: error {err:.3g} > {rel * size:.3g}"


@st.composite
def frames(draw: st.DrawFn) -> MongeFrame:
    s = draw(st.floats(0.5, 5.0))
    y_elev = draw(st.floats(100.0, 200.0))
    gap = draw(st.one_of(st.just(0.0), st.floats(5.0, 60.0)))
    return MongeFrame(draw(st.floats(150.0, 250.0)), y_elev, y_elev + gap, s)


def vec(size: float) -> st.SearchStrategy[Vec]:
    c = st.floats(-size, size)
    return st.builds(lambda x, y, z: np.array([x, y, z]), c, c, c)


def unit_vectors() -> st.SearchStrategy[Vec]:
    return (
        st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1))
        .map(np.array)
        .filter(lambda v: np.linalg.norm(v) > 0.3)
        .map(unit)
    )


# ----------------------------------------------------------------------------------------------
# outlines


@SETTINGS
@given(frames(), vec(50), st.floats(5, 60), st.floats(5, 85))
def test_outlines_of_sphere_and_cones(frame: MongeFrame, o: Vec, r_mm: float, angle: float) -> None:
    d = Drafter()
    O = frame.place(d, xyz(o), "O")
    c1, c2 = sphere(d, O, r_mm)
    assert (c1.center, c1.radius, c2.center, c2.radius) == (O.plan, r_mm, O.elev, r_mm)
    # the contour generators make the semi-vertex angle with the axis, symmetric about it
    for gen in vertical_cone(d, O, angle, 40):
        up = (gen.q.x - gen.p.x, -(gen.q.y - gen.p.y))  # as seen: +y up
        assert math.degrees(math.atan2(abs(up[0]), up[1])) == pytest.approx(angle, abs=1e-9)
        assert gen.p == O.elev
    for gen in frontal_cone(d, O, angle, 40):
        left = (-(gen.q.x - gen.p.x), -(gen.q.y - gen.p.y))
        assert math.degrees(math.atan2(abs(left[1]), left[0])) == pytest.approx(angle, abs=1e-9)


@SETTINGS
@given(frames(), vec(50), unit_vectors(), st.floats(2, 30), st.floats(20, 80))
def test_cylinder_contours_are_parallel_to_the_axis_at_the_radius(
    frame: MongeFrame, o: Vec, a: Vec, r_mm: float, length: float
) -> None:
    assume(
        np.linalg.norm(a[:2]) > 0.2 and np.linalg.norm(a[1:]) > 0.2
    )  # the axis shows as a line in both views
    d = Drafter()
    O, D = frame.place(d, xyz(o), "O"), frame.place(d, xyz(o + length * a), "D")
    axes = (g.Line(O.plan, D.plan), g.Line(O.elev, D.elev))
    out = cylinder(d, axes, O, D, r_mm)
    for view, axis in zip((PLAN, ELEVATION), axes, strict=True):
        sides = []
        for gen in out[view]:
            assert gen.view == view
            assert abs(gen.direction[0] * axis.direction[1] - gen.direction[1] * axis.direction[0]) <= 1e-12
            sides.append(axis.side(gen.p))
        assert sorted(sides) == pytest.approx([-r_mm, r_mm], abs=1e-9 * 400)


# ----------------------------------------------------------------------------------------------
# cone ∩ cone by an auxiliary sphere


@st.composite
def cone_angles(draw: st.DrawFn, margin: float = 5.0) -> tuple[float, float]:
    nu = draw(st.floats(5.0 + margin, 85.0))
    phi = draw(st.floats(max(5.0, 90.0 + margin - nu), 85.0))
    return nu, phi


@SETTINGS
@given(frames(), vec(50), cone_angles(), st.floats(5.0, 60.0))
def test_cones_by_sphere_find_the_common_generator(
    frame: MongeFrame, o: Vec, angles: tuple[float, float], radius_mm: float
) -> None:
    nu, phi = angles
    n, f = math.radians(nu), math.radians(phi)
    direction = np.array([-math.sqrt(math.sin(n) ** 2 - math.cos(f) ** 2), -math.cos(f), math.cos(n)])
    d = Drafter()
    O = frame.place(d, xyz(o), "O")
    cut = cones_by_sphere(d, frame, O, nu, phi, radius_mm, labels=("Γ1", "Γ2"), point="D")
    got = model(frame, cut.D)
    # D lies on the auxiliary sphere, on the common generator
    assert_close(got, o + radius_mm * frame.scale * direction, radius_mm * frame.scale)
    assert angle_between(got - o, np.array([0, 0, 1.0])) == pytest.approx(nu, abs=1e-7)
    assert angle_between(got - o, np.array([0, 1.0, 0])) == pytest.approx(180 - phi, abs=1e-7)
    labels = {e.label for e in d.step(1, "cones").elements}
    assert {"D′", "D″", "Γ1", "Γ2"} <= labels


def test_the_kernel_labels_nothing_it_is_not_told_to() -> None:
    """No paper's labels as defaults: unlabelled cones, cut points and rabatted points."""
    frame = MongeFrame(200, 150, 170, 1.0)
    d = Drafter()
    O = frame.place(d, (0.0, 0.0, 45.0), "O")
    cut = cones_by_sphere(d, frame, O, 60.0, 40.0, 30.0)
    P = frame.place(d, (40.0, 30.0, 42.5), "P")
    line_cylinder_by_plane(d, frame, O, cut.D, P, 8.0)
    labels = {e.label for e in d.step(1, "t").elements} - {None}
    assert labels == {"O′", "O″", "P′", "P″"}


@pytest.mark.parametrize("nu", [30.0, 45.0, 60.0])
def test_cones_by_sphere_with_nu_plus_phi_90_gives_a_generator_in_the_plane_x_const(nu: float) -> None:
    frame = MongeFrame(200, 150, 170, 1.0)
    d = Drafter()
    O = frame.place(d, (0.0, 0.0, 45.0), "O")
    cut = cones_by_sphere(d, frame, O, nu, 90.0 - nu, 20.0)
    n = math.radians(nu)
    assert_close(model(frame, cut.D), np.array([0.0, -20 * math.sin(n), 45 + 20 * math.cos(n)]), 45.0)


@pytest.mark.parametrize(("nu", "phi"), [(30.0, 40.0), (10.0, 70.0), (45.0, 44.0)])
def test_cones_by_sphere_raise_no_common_generator_below_90(nu: float, phi: float) -> None:
    frame = MongeFrame(200, 150, 170, 1.0)
    d = Drafter()
    O = frame.place(d, (0.0, 0.0, 45.0), "O")
    message = (
        f"cones Γ1 (semi-vertex angle {nu:g}°) and Γ2 ({phi:g}°) share no real generator: "
        f"{nu:g}° + {phi:g}° = {nu + phi:g}° < 90°; choose angles whose sum is ≥ 90°"
    )
    with pytest.raises(NoCommonGenerator, match=re.escape(message)):
        cones_by_sphere(d, frame, O, nu, phi, 25.0, labels=("Γ1", "Γ2"))
    with pytest.raises(NoCommonGenerator, match=r"^cones the first cone .* and the second cone"):
        cones_by_sphere(d, frame, O, nu, phi, 25.0)  # unnamed: the message still names them
    assert issubclass(NoCommonGenerator, GeometryError)


# ----------------------------------------------------------------------------------------------
# line ∩ cylinder


def cylinder_root(o: Vec, a: Vec, p: Vec, r: float) -> tuple[Vec, Vec]:
    """P1 on OP beyond O at distance r from the axis through O along a; A its foot on the axis."""
    w = unit(p - o)
    a = unit(a)
    p1 = o - (r / np.linalg.norm(np.cross(w, a))) * w
    return p1, o + np.dot(p1 - o, a) * a


@st.composite
def plane_configs(draw: st.DrawFn) -> tuple[MongeFrame, float, Vec, Vec, Vec, float]:
    """O, D (the axis), P and r, with the plane ODP drawn by its tilt β and azimuth ψ and the
    lines OD, OP by their angles from its horizontal (so that few configurations are rejected)."""
    frame = draw(frames())
    size = draw(st.floats(10, 100))
    o = draw(vec(size))
    beta, psi = math.radians(draw(st.floats(10, 80))), math.radians(draw(st.floats(0, 360)))
    h = np.array([math.cos(psi), math.sin(psi), 0.0])
    s = np.array([-math.sin(psi) * math.cos(beta), math.cos(psi) * math.cos(beta), math.sin(beta)])

    def in_plane() -> Vec:
        t = math.radians(draw(st.floats(-180, 180)))
        return math.cos(t) * h + math.sin(t) * s

    d = o + draw(st.floats(0.3, 1.0)) * size * in_plane()
    p = o + draw(st.floats(0.3, 1.0)) * size * in_plane()
    r_mm = draw(st.floats(0.05, 0.5)) * size / frame.scale
    return frame, size, o, d, p, r_mm


def plane_ok(o: Vec, dd: Vec, p: Vec) -> bool:
    a, w = unit(dd - o), unit(p - o)
    n = np.cross(a, w)
    if np.linalg.norm(n) < math.sin(math.radians(10)):  # OP nearly along the axis
        return False
    n = unit(n)
    tilt = math.degrees(math.acos(min(1.0, abs(n[2]))))
    if not 10 <= tilt <= 80:  # ODP is horizontal or vertical
        return False
    dp = dd - p
    hinge = unit(np.cross(n, [0, 0, 1.0]))  # the horizontal of ODP through O

    def across_hinge(v: Vec) -> bool:
        # the plan of v is not (nearly) perpendicular to the hinge: the perpendicular from the
        # rabatted point to the hinge must cut it (a line of steepest slope through O would not)
        vh = np.array([v[0], v[1], 0.0])
        return bool(abs(np.dot(vh, hinge)) >= SIN10 * np.linalg.norm(vh))

    return bool(
        abs(a[2]) >= 0.1  # D and P are off the hinge (the horizontal through O)
        and abs(w[2]) >= 0.1
        and abs(dp[2]) >= 0.1 * np.linalg.norm(dp)  # D″P″ meets the horizontal through O″
        and abs(dp[1]) >= 0.1 * np.linalg.norm(dp)  # K's recall line meets D′P′
        and abs(a[1]) >= 0.1  # the recall lines of A′ and P₁′ meet O″D″ and O″P″
        and abs(w[1]) >= 0.1
        and across_hinge(a)
        and across_hinge(w)
    )


@SETTINGS
@given(plane_configs())
def test_line_cylinder_by_plane_finds_p1_beyond_o_at_distance_r_and_its_foot_a(
    cfg: tuple[MongeFrame, float, Vec, Vec, Vec, float],
) -> None:
    frame, size, o, dd, p, r_mm = cfg
    assume(plane_ok(o, dd, p))
    r = r_mm * frame.scale
    p1, a = cylinder_root(o, dd - o, p, r)
    assume(np.max(np.abs(p1 - o)) <= 3 * size)
    d = Drafter()
    O, D, P = (frame.place(d, xyz(v), n) for v, n in ((o, "O"), (dd, "D"), (p, "P")))
    cut = line_cylinder_by_plane(d, frame, O, D, P, r_mm)
    assert_close(model(frame, cut.P1), p1, size)
    assert_close(model(frame, cut.A), a, size)
    assert cut.c_mm * frame.scale == pytest.approx(np.linalg.norm(a - o), abs=REL * size)
    assert cut.alpha_deg == pytest.approx(angle_between(dd - o, p1 - o), abs=1e-7)
    # the rabatted plane is the true shape of ODP: distances from (O) are the true ones
    for key, v in (("(D)", dd), ("(P)", p), ("(P1)", p1), ("(A)", a)):
        assert g.distance(O.plan, cut.rab[key]) * frame.scale == pytest.approx(
            np.linalg.norm(v - o), abs=REL * size * 10
        )


def test_line_cylinder_by_plane_on_the_paper_example() -> None:
    """Hashish & Shebl's example (NOTES): α = 36.21757°, c = r·cot α, |OP1| = r / sin α."""
    nu, phi, Z0, r = math.radians(60), math.radians(40), 45.0, math.hypot(8.1, -16.4)
    axis = np.array([math.sqrt(math.sin(nu) ** 2 - math.cos(phi) ** 2), math.cos(phi), -math.cos(nu)])
    o = np.array([0.0, 0.0, Z0])
    frame = MongeFrame(150, 150, 150, 1.0)
    d = Drafter()
    O, D, P = (
        frame.place(d, xyz(v), n)
        for v, n in ((o, "O"), (o - 20 * axis, "D"), (np.array([40, 30, 42.5]), "P"))
    )
    cut = line_cylinder_by_plane(d, frame, O, D, P, r)
    assert cut.alpha_deg == pytest.approx(36.21757, abs=5e-6)
    assert cut.c_mm == pytest.approx(24.97575, abs=5e-6)
    assert_close(model(frame, cut.P1), np.array([-24.73499, -18.55124, 46.54594]), 1.0, 5e-6)


def test_line_cylinder_by_plane_raises_parallel_for_the_axis_itself() -> None:
    frame = MongeFrame(200, 150, 170, 1.0)
    d = Drafter()
    O, D = frame.place(d, (0.0, 0.0, 45.0), "O"), frame.place(d, (-10.0, -20.0, 60.0), "D")
    P = frame.place(d, (10.0, 20.0, 30.0), "P")  # on the axis, behind O
    with pytest.raises(Parallel, match=r"line OP .* is parallel to the cylinder axis OD"):
        line_cylinder_by_plane(d, frame, O, D, P, 10.0)


def test_line_cylinder_by_plane_raises_for_a_vertical_auxiliary_plane() -> None:
    """A vertical axis makes ODP vertical: its points project onto the hinge (rabat's error)."""
    frame = MongeFrame(200, 150, 170, 1.0)
    d = Drafter()
    O, D = frame.place(d, (0.0, 0.0, 45.0), "O"), frame.place(d, (0.0, 0.0, 60.0), "D")
    P = frame.place(d, (13.0, 17.0, 30.0), "P")
    with pytest.raises(
        GeometryError, match=r"\[D\] projects onto the hinge .* perpendicular to the projection plane"
    ):
        line_cylinder_by_plane(d, frame, O, D, P, 10.0, rab="[{}]")


def roots_numpy(o: Vec, a: Vec, p: Vec, q: Vec, r: float) -> tuple[Vec, Vec]:
    """Line PQ ∩ the cylinder of radius r about the axis through O along a, ordered along P→Q."""
    a = unit(a)
    v = q - p
    w0 = p - o
    vp, wp = v - np.dot(v, a) * a, w0 - np.dot(w0, a) * a
    A, B, C = np.dot(vp, vp), 2 * np.dot(vp, wp), np.dot(wp, wp) - r * r
    disc = math.sqrt(B * B - 4 * A * C)
    t1, t2 = sorted(((-B - disc) / (2 * A), (-B + disc) / (2 * A)))
    return p + t1 * v, p + t2 * v


@st.composite
def skew_configs(draw: st.DrawFn) -> tuple[MongeFrame, float, Vec, Vec, Vec, Vec, float]:
    """An axis OD, a radius, and a line PQ passing within 0.8 r of the axis, not parallel to it."""
    frame = draw(frames())
    size = draw(st.floats(10, 100))
    o = draw(vec(size))
    a = draw(unit_vectors())
    dd = o + draw(st.floats(0.3, 1.0)) * size * a
    r = draw(st.floats(0.1, 0.5)) * size
    # a point of the line near the axis, and the line's direction
    e = unit(np.cross(a, draw(unit_vectors())) + 1e-9)
    x0 = o + draw(st.floats(-1, 1)) * size * a + draw(st.floats(0, 0.8)) * r * e
    w = draw(unit_vectors())
    p = x0 - draw(st.floats(0.3, 1.5)) * size * w
    q = x0 + draw(st.floats(0.3, 1.5)) * size * w
    return frame, size, o, dd, p, q, r / frame.scale


def point_view_ok(o: Vec, dd: Vec, p: Vec, q: Vec) -> bool:
    a, w = unit(dd - o), unit(q - p)
    if angle_between(a, w) < 10 or angle_between(a, w) > 170:
        return False
    if np.linalg.norm(a[:2]) < 0.2:  # O′D′ nearly a point: the first fold would be undefined
        return False
    a_h, w_h = unit(np.array([a[0], a[1], 0])), np.array([w[0], w[1], 0])
    if np.linalg.norm(w_h) < 0.2:  # P′Q′ nearly a point
        return False
    w_h = unit(w_h)
    sin_pq = abs(a_h[0] * w_h[1] - a_h[1] * w_h[0])
    # recall lines ⊥ O′D′ must meet P′Q′, vertical recall lines must meet P″Q″, and in the first
    # auxiliary view the line must not look parallel to the axis
    n1 = np.array([-a_h[1], a_h[0], 0.0])  # the first view's line of sight, horizontal ⊥ O′D′

    def seen(v: Vec) -> Vec:
        return v - np.dot(v, n1) * n1

    return (
        abs(np.dot(a_h, w_h)) >= 0.1
        and abs(w[1]) >= 0.1
        and sin_pq >= 0.0
        and angle_between(seen(a), seen(w)) >= 5
        and angle_between(seen(a), seen(w)) <= 175
    )


@SETTINGS
@given(skew_configs(), st.floats(10.0, 40.0))
def test_line_cylinder_by_point_view_agrees_with_numpy_for_a_skew_line(
    cfg: tuple[MongeFrame, float, Vec, Vec, Vec, Vec, float], offset_mm: float
) -> None:
    frame, size, o, dd, p, q, r_mm = cfg
    assume(point_view_ok(o, dd, p, q))
    x1, x2 = roots_numpy(o, dd - o, p, q, r_mm * frame.scale)
    assume(np.max(np.abs(np.concatenate([x1, x2]))) <= 4 * size)
    d = Drafter()
    O, D, P, Q = (frame.place(d, xyz(v), n) for v, n in ((o, "O"), (dd, "D"), (p, "P"), (q, "Q")))
    R1, R2 = line_cylinder_by_point_view(d, frame, O, D, P, Q, r_mm, offset_mm=offset_mm)
    assert_close(model(frame, R1), x1, size, 1e-8)
    assert_close(model(frame, R2), x2, size, 1e-8)


@SETTINGS
@given(plane_configs())
def test_line_cylinder_by_point_view_agrees_with_by_plane_on_lines_through_o(
    cfg: tuple[MongeFrame, float, Vec, Vec, Vec, float],
) -> None:
    frame, size, o, dd, p, r_mm = cfg
    assume(plane_ok(o, dd, p) and point_view_ok(o, dd, p, o))
    p1, _ = cylinder_root(o, dd - o, p, r_mm * frame.scale)
    assume(np.max(np.abs(p1 - o)) <= 3 * size)
    d = Drafter()
    O, D, P = (frame.place(d, xyz(v), n) for v, n in ((o, "O"), (dd, "D"), (p, "P")))
    by_plane = line_cylinder_by_plane(d, frame, O, D, P, r_mm)
    near, beyond = line_cylinder_by_point_view(d, frame, O, D, P, O, r_mm)
    # along P→O the root beyond O comes second; the first is its mirror image in O
    assert_close(model(frame, beyond), model(frame, by_plane.P1), size, 1e-8)
    assert_close(model(frame, near) - o, o - model(frame, by_plane.P1), size, 1e-8)


def test_line_cylinder_by_point_view_raises_parallel_for_a_line_parallel_to_the_axis() -> None:
    frame = MongeFrame(200, 150, 170, 1.0)
    d = Drafter()
    O, D = frame.place(d, (0.0, 0.0, 45.0), "O"), frame.place(d, (-10.0, -20.0, 60.0), "D")
    P, Q = frame.place(d, (5.0, 0.0, 45.0), "P"), frame.place(d, (-5.0, -20.0, 60.0), "Q")
    with pytest.raises(Parallel, match=r"line PQ .* is parallel to the cylinder axis OD"):
        line_cylinder_by_point_view(d, frame, O, D, P, Q, 10.0)


# ----------------------------------------------------------------------------------------------
# true angle, distance from a point to a line


@SETTINGS
@given(frames(), st.floats(10, 100), st.data())
def test_true_angle_and_point_line_distance(frame: MongeFrame, size: float, data: st.DataObject) -> None:
    v, p, q = (data.draw(vec(size)) for _ in range(3))
    assume(min(np.linalg.norm(p - v), np.linalg.norm(q - v), np.linalg.norm(q - p)) >= 0.1 * size)
    angle = angle_between(p - v, q - v)
    assume(5 <= angle <= 175)
    d = Drafter()
    V, P, Q = (frame.place(d, xyz(x), n) for x, n in ((v, "V"), (p, "P"), (q, "Q")))
    at, toward = Point(40, 300, "true"), Point(90, 310, "true")
    assert true_angle(d, frame, V, P, Q, "PVQ", at, toward) == pytest.approx(angle, abs=1e-8)
    dist = np.linalg.norm(np.cross(q - v, unit(p - v)))
    assert point_line_distance(d, frame, Q, V, P, "d", at, toward) == pytest.approx(dist, abs=REL * size)
    readings = {r.name: r for r in d.step(1, "t").readings}
    assert readings["PVQ"].instrument == "protractor"
    assert readings["d"].instrument == "scale"
    assert readings["d"].value == pytest.approx(dist, abs=REL * size)


# ----------------------------------------------------------------------------------------------
# rabatment of a plane that contains the line of sight


def test_rabat_of_a_vertical_plane_about_its_horizontal_trace_raises() -> None:
    """A vertical plane projects onto its own h trace: the revolution has no side to go to.
    (Before the fix, rounding chose a side at random and the true shape came out mirrored.)"""
    frame = MongeFrame(200, 150, 170, 1.3)
    d = Drafter()
    t = math.radians(37.0)
    a, b = np.array([12.0, -7.0, 0.0]), np.array([12.0 + 30 * math.cos(t), -7.0 + 30 * math.sin(t), 0.0])
    A, B = frame.place(d, xyz(a), "A"), frame.place(d, xyz(b), "B")
    hinge = g.Line(A.plan, B.plan)
    for k in np.linspace(-1.5, 2.5, 17):
        Pk = frame.place(d, xyz(a + k * (b - a) + np.array([0, 0, 20.0])), "P")
        with pytest.raises(GeometryError, match=r"\(P\) projects onto the hinge line through .* in plan"):
            rabat(d, hinge, Pk.plan, 20.0 / frame.scale, "(P)")
