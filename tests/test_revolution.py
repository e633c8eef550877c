"""Revolution about a vertical axis and about an axis perpendicular to V (:mod:`drafting.dg.revolution`)
against numpy rotations; the acute inclination read with the protractor against the 3D angle.

Each test places random given points, drafts at σ = 0 and turns the sheet points found back into
model coordinates with the frame's conventions (plan x = x0 + Y/s, y = y_plan + X/s; elevation
x = x0 + Y/s, y = y_elev − Z/s). Tolerance: 1e-9 of the model size.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.dg.revolution import make_frontal, make_horizontal, read_inclination, revolve
from drafting.tools.instruments import Drafter

REL = 1e-9
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
Vec = np.ndarray


def model(frame: MongeFrame, P: Proj) -> Vec:
    s = frame.scale
    assert P.plan.x == pytest.approx(P.elev.x, abs=1e-9)  # on one recall line
    return np.array([(P.plan.y - frame.y_plan) * s, (P.elev.x - frame.x0) * s, (frame.y_elev - P.elev.y) * s])


def xyz(p: Vec) -> tuple[float, float, float]:
    return float(p[0]), float(p[1]), float(p[2])


def rot(axis: str, deg: float) -> Vec:
    """The right-handed rotation by ``deg`` about +Z (``"Z"``) or +X (``"X"``)."""
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    if axis == "Z":
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def assert_close(a: Vec, b: Vec, size: float) -> None:
    __tracebackhide__ = True
    err = float(np.max(np.abs(np.asarray(a, float) - np.asarray(b, float))))
    assert err <= REL * size, f"{a} != {b}: error {err:.3g}"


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


@SETTINGS
@given(frames(), points(2), st.floats(-175.0, 175.0), st.sampled_from([PLAN, ELEVATION]))
def test_revolve_by_an_angle_is_the_rotation_about_the_axis(
    frame: MongeFrame, pts: tuple[Vec, Vec], angle: float, view: str
) -> None:
    o, p = pts
    # the axis is vertical (a point in the plan) or perpendicular to V (a point in the elevation)
    radial = (p - o)[:2] if view == PLAN else (p - o)[1:]
    assume(np.linalg.norm(radial) >= 5.0)
    d = Drafter()
    O, P = frame.place(d, xyz(o), "O"), frame.place(d, xyz(p), "P")
    R = revolve(d, frame, O.plan if view == PLAN else O.elev, P, angle_deg=angle, label="(P)")
    want = o + rot("Z" if view == PLAN else "X", angle) @ (p - o)
    assert_close(model(frame, R), want, 200.0)
    labels = {e.label for e in d.step(1, "revolved").elements}
    assert {"(P)′", "(P)″"} <= labels


@SETTINGS
@given(frames(), points(2))
def test_make_frontal_keeps_the_length_and_the_height_and_shows_the_angle_with_h(
    frame: MongeFrame, pts: tuple[Vec, Vec]
) -> None:
    a, b = pts
    ab = b - a
    assume(np.linalg.norm(ab[:2]) >= 5.0)
    d = Drafter()
    A, B = frame.place(d, xyz(a), "A"), frame.place(d, xyz(b), "B")
    rB = model(frame, make_frontal(d, frame, A, B, "(B)"))
    assert rB[0] == pytest.approx(a[0], abs=REL * 200)  # frontal: at A's depth
    assert rB[2] == pytest.approx(b[2], abs=REL * 200)  # B kept its height
    assert np.linalg.norm(rB - a) == pytest.approx(np.linalg.norm(ab), abs=REL * 400)
    # the smaller turn: (B) on the side of A where B′ lies along the ground line
    assert (rB[1] - a[1]) * ab[1] >= -REL * 200 * np.linalg.norm(ab)


@SETTINGS
@given(frames(), points(2))
def test_make_horizontal_keeps_the_depth_and_shows_the_true_length_in_the_plan(
    frame: MongeFrame, pts: tuple[Vec, Vec]
) -> None:
    a, b = pts
    ab = b - a
    assume(np.linalg.norm(ab[1:]) >= 5.0)
    d = Drafter()
    A, B = frame.place(d, xyz(a), "A"), frame.place(d, xyz(b), "B")
    R = make_horizontal(d, frame, A, B)
    rB = model(frame, R)
    assert rB[2] == pytest.approx(a[2], abs=REL * 200)
    assert rB[0] == pytest.approx(b[0], abs=REL * 200)
    true_mm = g.distance(A.plan, R.plan)
    assert true_mm * frame.scale == pytest.approx(np.linalg.norm(ab), abs=REL * 400)


@SETTINGS
@given(frames(), points(2))
def test_the_inclination_read_on_the_frontal_position_is_the_angle_with_h(
    frame: MongeFrame, pts: tuple[Vec, Vec]
) -> None:
    a, b = pts
    ab = b - a
    assume(np.linalg.norm(ab[:2]) >= 5.0)
    d = Drafter()
    A, B = frame.place(d, xyz(a), "A"), frame.place(d, xyz(b), "B")
    R = make_frontal(d, frame, A, B)
    alpha = read_inclination(d, "alpha", A.elev, R.elev, frame.ground_elev)
    want = math.degrees(math.atan2(abs(ab[2]), float(np.linalg.norm(ab[:2]))))
    assert alpha == pytest.approx(want, abs=1e-9)
    assert 0.0 <= alpha <= 90.0
    reading = d.step(1, "read").readings[-1]
    assert (reading.name, reading.instrument, reading.value) == ("alpha", "protractor", alpha)


@pytest.mark.parametrize(
    "q", [(30.0, 0.0), (30.0, 20.0), (-30.0, 20.0), (-30.0, -20.0), (30.0, -20.0), (0.0, 25.0)]
)
def test_read_inclination_is_acute_and_positive_in_every_quadrant(q: tuple[float, float]) -> None:
    d = Drafter()
    p = Point(100.0, 100.0, ELEVATION)
    ref = g.Line(Point(0.0, 150.0, ELEVATION), Point(10.0, 150.0, ELEVATION))
    value = read_inclination(d, "a", p, p.moved(*q), ref)
    want = math.degrees(math.atan2(abs(q[1]), abs(q[0])))
    assert value == pytest.approx(want, abs=1e-12)


def test_a_point_on_the_axis_stays_and_is_labelled() -> None:
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    O = frame.place(d, (20.0, 10.0, 30.0), "O")
    P = frame.place(d, (20.0, 10.0, 60.0), "P")  # on the vertical through O
    assert revolve(d, frame, O.plan, P, angle_deg=40.0, label="(P)") == P
    assert {"(P)′", "(P)″"} <= {e.label for e in d.step(1, "x").elements}


def test_revolve_needs_one_rule_and_a_principal_view() -> None:
    frame = MongeFrame(200.0, 150.0, 150.0, 1.0)
    d = Drafter()
    O = frame.place(d, (20.0, 10.0, 30.0), "O")
    P = frame.place(d, (40.0, 30.0, 60.0), "P")
    with pytest.raises(TypeError, match="exactly one"):
        revolve(d, frame, O.plan, P)
    with pytest.raises(TypeError, match="exactly one"):
        revolve(d, frame, O.plan, P, angle_deg=10.0, onto=frame.ground_plan)
    with pytest.raises(GeometryError, match="plan or the elevation"):
        revolve(d, frame, O.plan.in_view("aux1"), P, angle_deg=10.0)
    with pytest.raises(GeometryError, match="coincident"):
        read_inclination(d, "a", O.plan, O.plan, frame.ground_plan)
