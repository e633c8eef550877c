"""The kernel operations of :mod:`drafting.dg.perspective` against plain vector geometry, with
hypothesis over random triangles, segments and visual rays."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.geometry import Line, Point
from drafting.dg.monge import MongeFrame
from drafting.dg.perspective import image_of, orthocentre, right_triangle_leg, thales_circle
from drafting.tools.instruments import Drafter

coord = st.floats(-100, 100, allow_nan=False)
pt = st.tuples(coord, coord)


def P(xy: tuple[float, float]) -> Point:
    return Point(xy[0], xy[1], "elevation")


def good_triangle(a: tuple[float, float], b: tuple[float, float], c: tuple[float, float]) -> bool:
    A, B, C = (np.array(v) for v in (a, b, c))
    sides = [np.linalg.norm(B - A), np.linalg.norm(C - B), np.linalg.norm(A - C)]
    u, v = B - A, C - A
    area = abs(u[0] * v[1] - u[1] * v[0]) / 2
    return bool(min(sides) > 5 and area > 0.05 * max(sides) ** 2)


@settings(max_examples=200, deadline=None)
@given(pt, pt, pt)
def test_the_orthocentre_is_where_every_altitude_passes(a: tuple, b: tuple, c: tuple) -> None:
    assume(good_triangle(a, b, c))
    d = Drafter()
    h, hc, _ = orthocentre(d, P(a), P(b), P(c))
    H, A, B, C = (np.array(v) for v in ((h.x, h.y), a, b, c))
    for apex, u, v in ((A, B, C), (B, C, A), (C, A, B)):
        side = v - u
        assert abs((H - apex) @ side) <= 1e-9 * (np.linalg.norm(side) * max(1.0, np.linalg.norm(H - apex)))
    # the first altitude is the one from c, perpendicular to ab
    assert abs(np.array(hc.direction) @ (B - A)) <= 1e-9 * np.linalg.norm(B - A)


@settings(max_examples=200, deadline=None)
@given(pt, pt, st.floats(0, 2 * math.pi))
def test_the_thales_circle_sees_its_diameter_at_a_right_angle(a: tuple, b: tuple, t: float) -> None:
    assume(math.dist(a, b) > 5)
    d = Drafter()
    circle, m = thales_circle(d, P(a), P(b))
    assert (m.x, m.y) == pytest.approx(((a[0] + b[0]) / 2, (a[1] + b[1]) / 2), abs=1e-9)
    assert circle.radius == pytest.approx(math.dist(a, b) / 2, rel=1e-12)
    x = np.array([m.x + circle.radius * math.cos(t), m.y + circle.radius * math.sin(t)])
    assume(min(np.linalg.norm(x - a), np.linalg.norm(x - b)) > 1e-3)
    assert (np.array(a) - x) @ (np.array(b) - x) == pytest.approx(0.0, abs=1e-9 * circle.radius**2)


@settings(max_examples=200, deadline=None)
@given(pt, pt, st.floats(0.5, 80))
def test_right_triangle_leg(foot: tuple, apex: tuple, extra: float) -> None:
    assume(math.dist(foot, apex) > 2)
    d = Drafter()
    leg = math.dist(foot, apex)
    hyp = math.hypot(leg, extra)
    # the hypotenuse as an opening between two drawn points
    h0 = d.place(0.0, 0.0, "elevation")
    h1 = d.place(hyp, 0.0, "elevation")
    q = right_triangle_leg(d, P(foot), P(apex), (h0, h1))
    Q, F, A = np.array((q.x, q.y)), np.array(foot), np.array(apex)
    assert np.linalg.norm(Q - F) == pytest.approx(extra, rel=1e-9, abs=1e-9)
    assert pytest.approx(0.0, abs=1e-9 * hyp * hyp) == (Q - F) @ (A - F)


xyz = st.tuples(st.floats(5, 60), st.floats(-60, 60), st.floats(0, 60))


@settings(max_examples=200, deadline=None)
@given(xyz, xyz, st.floats(-20, 80), st.floats(-1.2, 1.2))
def test_image_on_a_vertical_picture_plane(S: tuple, Q: tuple, Y0: float, slope: float) -> None:
    """The image p of Q seen from S on the vertical plane whose plan is the line through
    (X, Y) = (0, Y0) and (10, Y0 + 10·slope): p lies on SQ and in the plane."""
    S_, Q_ = np.array(S), np.array(Q)
    n = np.array([slope, -1.0, 0.0])  # normal of the plane X·slope − Y + Y0 = 0
    den = (Q_ - S_) @ n
    assume(abs(den) > 0.2 * np.linalg.norm(Q_ - S_) * np.linalg.norm(n))
    assume(abs(Q[1] - S[1]) > 2 and math.hypot(Q[0] - S[0], Q[1] - S[1]) > 2)
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    Sp, Qp = frame.place(d, S, "S"), frame.place(d, Q, "Q")
    t0 = frame.place(d, (0.0, Y0, 0.0), "T0")
    t1 = frame.place(d, (10.0, Y0 + 10 * slope, 0.0), "T1")
    trace = d.ruler(t0.plan, t1.plan)
    img = image_of(d, frame, Sp, Qp, trace)
    t = (Y0 - S_ @ np.array([-slope, 1.0, 0.0])) / ((Q_ - S_) @ np.array([-slope, 1.0, 0.0]))
    want = S_ + t * (Q_ - S_)
    X = (img.plan.y - frame.y_plan) * frame.scale
    Y = (img.plan.x - frame.x0) * frame.scale
    Z = (frame.y_elev - img.elev.y) * frame.scale
    assert pytest.approx(tuple(want), abs=1e-7 * max(1.0, float(np.abs(want).max()))) == (X, Y, Z)
    assert g.distance(img.plan.in_view("elevation"), Point(img.elev.x, img.plan.y, "elevation")) < 1e-9
    assert isinstance(trace, Line)
