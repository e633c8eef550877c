"""The auxiliary views and plane operations of :mod:`drafting.dg.views` against numpy 3D geometry.

Random frames and random given points are placed with :meth:`MongeFrame.place`, the kernel drafts
exactly, and the sheet points it finds are read back with the frame's conventions (plan: x = x0 +
Y/s, y = y_plan + X/s; elevation: x = x0 + Y/s, y = y_elev − Z/s) or measured in the auxiliary
views, and compared with the same quantity computed in 3D. Configurations near a degenerate one
(short lines, glancing angles) are excluded with ``assume``: the textbook avoids them too.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.dg.views import (
    Chain,
    back_through,
    edge_view,
    frontal,
    horizontal,
    join,
    pierce,
    point_view,
    recall_by_height,
    sub,
    true_length_view,
)
from drafting.tools.instruments import Drafter

REL = 1e-9
SETTINGS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
SIN10 = math.sin(math.radians(10))

coord = st.floats(-60, 60, allow_nan=False)
point3 = st.tuples(coord, coord, coord).map(np.array)
frames = st.builds(
    MongeFrame,
    st.floats(100, 300),
    st.floats(100, 200),
    st.floats(100, 250),
    st.sampled_from([0.5, 1.0, 2.0, 5.0]),
)


def xyz(p: np.ndarray) -> tuple[float, float, float]:
    return (float(p[0]), float(p[1]), float(p[2]))


def model(frame: MongeFrame, P: Proj) -> np.ndarray:
    """A point's model coordinates from its two projections (the frame's conventions)."""
    s = frame.scale
    X = (P.plan.y - frame.y_plan) * s
    Y = (P.elev.x - frame.x0) * s
    Z = (frame.y_elev - P.elev.y) * s
    return np.array([X, Y, Z])


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def dist_to_line(r: np.ndarray, p: np.ndarray, q: np.ndarray) -> float:
    return float(np.linalg.norm(np.cross(r - p, unit(q - p))))


def plan_len(v: np.ndarray) -> float:
    return float(math.hypot(v[0], v[1]))


# ----------------------------------------------------------------------------------------------


def test_sub_writes_the_view_number_as_a_subscript() -> None:
    assert sub(1) == "₁"
    assert sub(12) == "₁₂"


@SETTINGS
@given(frames, point3, point3, point3)
def test_true_length_view_shows_the_line_in_true_length(
    frame: MongeFrame, a: np.ndarray, b: np.ndarray, r: np.ndarray
) -> None:
    assume(plan_len(b - a) >= 5.0)
    d = Drafter()
    A, B, R = (frame.place(d, xyz(v), n) for v, n in ((a, "A"), (b, "B"), (r, "R")))
    chain, a1, b1 = true_length_view(d, frame, A, B, clear_of=(R.plan,))
    assert g.distance(a1, b1) * frame.scale == pytest.approx(np.linalg.norm(b - a), abs=REL * 200)
    # the heights in the new view are the points' Z, laid off from the new fold
    assert chain.last.fold.side(a1) * frame.scale == pytest.approx(a[2], abs=REL * 200)
    # the fold keeps clear of R′ and of A′B′: R′ lies on the same side of it as A′
    fold = chain.last.fold_base
    assert fold.side(R.plan) * fold.side(A.plan) >= 0
    assert chain.views[1].base == PLAN


@SETTINGS
@given(frames, point3, point3, point3, st.sampled_from([PLAN, ELEVATION]))
def test_point_view_shows_the_line_as_a_point_and_other_points_at_their_distance(
    frame: MongeFrame, a: np.ndarray, b: np.ndarray, r: np.ndarray, base: str
) -> None:
    v = b - a
    assume(np.linalg.norm(v) >= 10.0)
    dropped = 2 if base == PLAN else 0
    assume(np.linalg.norm(np.delete(v, dropped)) >= SIN10 * np.linalg.norm(v))
    d = Drafter()
    A, B, R = (frame.place(d, xyz(p), n) for p, n in ((a, "A"), (b, "B"), (r, "R")))
    chain, (a1, b1), a2 = point_view(d, frame, A, B, base=base)
    r1, r2 = chain.project(d, R, "R")
    b2 = chain.project(d, B, labels=(None, None), known=(b1,))[1]
    assert g.distance(a2, b2) <= REL * 1000
    assert g.distance(a1, b1) * frame.scale == pytest.approx(np.linalg.norm(v), abs=REL * 200)
    assert g.distance(a2, r2) * frame.scale == pytest.approx(dist_to_line(r, a, b), abs=REL * 200)
    labels = {e.label for e in d.step(1, "t").elements if e.label}
    assert {"A₁", "B₁", "A₂ = B₂", "R₁", "R₂"} <= labels
    # and back: R in the other principal view from its base projection and R₁, by the height
    r_base = R.plan if base == PLAN else R.elev
    r_other = recall_by_height(d, frame, chain, r_base, r1, label="R*")
    want = R.elev if base == PLAN else R.plan
    assert (r_other.x, r_other.y) == pytest.approx((want.x, want.y), abs=REL * 1000)
    assert r_other.view == want.view


@SETTINGS
@given(frames, point3, point3, point3, point3)
def test_back_through_brings_a_point_of_a_line_back_to_the_plan(
    frame: MongeFrame, a: np.ndarray, b: np.ndarray, c: np.ndarray, e: np.ndarray
) -> None:
    """R on CD projected into the point view of AB, then carried back on C₁D₁ and C′D′."""
    assume(np.linalg.norm(b - a) >= 10.0 and plan_len(b - a) >= SIN10 * np.linalg.norm(b - a))
    assume(np.linalg.norm(e - c) >= 10.0 and plan_len(e - c) >= 5.0)
    d = Drafter()
    A, B, Cp, D = (frame.place(d, xyz(p), n) for p, n in ((a, "A"), (b, "B"), (c, "C"), (e, "D")))
    chain, _, _ = point_view(d, frame, A, B)
    c1, c2 = chain.project(d, Cp, "C")
    d1, d2 = chain.project(d, D, "D")
    assume(g.distance(c2, d2) >= 5.0 and g.distance(c1, d1) >= 5.0)
    cd1, cd0 = Line(c1, d1), Line(Cp.plan, D.plan)
    # the recall lines must cross C₁D₁ and C′D′ at a fair angle
    f2, f1 = chain.views[2].fold.direction, chain.views[1].fold.direction
    assume(abs(cd1.direction[0] * f2[0] + cd1.direction[1] * f2[1]) >= SIN10)
    assume(abs(cd0.direction[0] * f1[0] + cd0.direction[1] * f1[1]) >= SIN10)
    # the point one third of the way from C₂ to D₂
    r2 = Point(c2.x + (d2.x - c2.x) / 3, c2.y + (d2.y - c2.y) / 3, c2.view)
    r_plan = back_through(d, chain, r2, (cd0, cd1), label="R′")
    rt = c + (e - c) / 3  # the affine image keeps ratios along a line
    assert r_plan.x == pytest.approx(frame.x0 + rt[1] / frame.scale, abs=REL * 1000)
    assert r_plan.y == pytest.approx(frame.y_plan + rt[0] / frame.scale, abs=REL * 1000)
    with pytest.raises(GeometryError, match="one line per earlier view"):
        back_through(d, chain, r2, (cd0,))


def _plane_ok(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray | None:
    n = np.cross(b - a, c - a)
    size = max(np.linalg.norm(b - a), np.linalg.norm(c - a), np.linalg.norm(c - b))
    if size < 10.0 or np.linalg.norm(n) < 0.2 * size**2:  # a fat triangle
        return None
    n = unit(n)
    if max(abs(n)) > math.cos(math.radians(10)):  # not (nearly) a principal plane
        return None
    return n


@SETTINGS
@given(frames, point3, point3, point3)
def test_horizontal_and_frontal_lie_in_the_plane_at_one_height_and_one_depth(
    frame: MongeFrame, a: np.ndarray, b: np.ndarray, c: np.ndarray
) -> None:
    n = _plane_ok(a, b, c)
    assume(n is not None)
    assert n is not None
    d = Drafter()
    A, B, Cp = (frame.place(d, xyz(p), k) for p, k in ((a, "A"), (b, "B"), (c, "C")))
    h = horizontal(d, frame, A, B, Cp)
    f = frontal(d, frame, A, B, Cp)
    size = 200.0
    for line, axis in ((h, 2), (f, 0)):
        at, other = model(frame, line.at), model(frame, line.other)
        assert other[axis] == pytest.approx(at[axis], abs=REL * size)  # one height (depth)
        assert float(np.dot(other - a, n)) == pytest.approx(0.0, abs=REL * size)  # in the plane
        # through a vertex (of middle level, unless its opposite side is a profile line)
        assert min(float(np.linalg.norm(at - p)) for p in (a, b, c)) <= REL * size
    # h′ runs through the plan of the point found, f″ through its elevation
    assert abs(h.line.plan.side(h.other.plan)) <= REL * 1000
    assert abs(f.line.elev.side(f.other.elev)) <= REL * 1000
    labels = {e.label for e in d.step(1, "t").elements if e.label}
    assert {"h′", "h″", "f′", "f″"} <= labels


def test_principal_lines_of_a_principal_plane_raise_parallel() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    A, B, Cp = (
        frame.place(d, p, k) for p, k in (((10, 0, 20), "A"), ((30, 20, 20), "B"), ((5, 40, 20), "C"))
    )
    with pytest.raises(Parallel, match="plane is horizontal"):
        horizontal(d, frame, A, B, Cp)
    A, B, Cp = (
        frame.place(d, p, k) for p, k in (((10, 0, 20), "A"), ((10, 20, 5), "B"), ((10, 40, 30), "C"))
    )
    with pytest.raises(Parallel, match="plane is frontal"):
        frontal(d, frame, A, B, Cp)


@SETTINGS
@given(frames, point3, point3, point3, point3)
def test_edge_view_shows_the_plane_as_a_line_and_distances_from_it_in_true_size(
    frame: MongeFrame, a: np.ndarray, b: np.ndarray, c: np.ndarray, p: np.ndarray
) -> None:
    n = _plane_ok(a, b, c)
    assume(n is not None)
    assert n is not None
    d = Drafter()
    A, B, Cp, P = (frame.place(d, xyz(v), k) for v, k in ((a, "A"), (b, "B"), (c, "C"), (p, "P")))
    chain, h, (a1, b1, c1) = edge_view(d, frame, A, B, Cp)
    assume(g.distance(a1, b1) >= 5.0 or g.distance(a1, c1) >= 5.0)
    edge = Line(a1, b1) if g.distance(a1, b1) >= g.distance(a1, c1) else Line(a1, c1)
    assert abs(edge.side(b1)) + abs(edge.side(c1)) <= REL * 1000  # the plane is a line
    (p1,) = chain.project(d, P, "P")
    assert abs(edge.side(p1)) * frame.scale == pytest.approx(abs(np.dot(p - a, n)), abs=REL * 200)
    # the horizontal shows as a point: its two points project to one
    o1 = chain.project(d, h.other)[0]
    m1 = chain.project(d, h.at)[0]
    assert g.distance(o1, m1) <= REL * 1000


@SETTINGS
@given(frames, point3, point3, point3, point3, point3)
def test_pierce_finds_where_a_line_meets_a_plane(
    frame: MongeFrame, a: np.ndarray, b: np.ndarray, c: np.ndarray, p: np.ndarray, q: np.ndarray
) -> None:
    n = _plane_ok(a, b, c)
    assume(n is not None)
    assert n is not None
    v = q - p
    assume(np.linalg.norm(v) >= 10.0 and abs(np.dot(unit(v), n)) >= SIN10)
    assume(plan_len(v) >= SIN10 * np.linalg.norm(v) and math.hypot(v[1], v[2]) >= SIN10 * np.linalg.norm(v))
    assume(abs(v[1]) >= SIN10 * np.linalg.norm(v))  # not a profile line
    for u, w in ((a, b), (b, c), (c, a)):  # sides with proper projections
        assume(plan_len(w - u) >= 1.0 and math.hypot(w[1] - u[1], w[2] - u[2]) >= 1.0)
    assume(min(dist_to_line(u, p, q) for u in (a, b, c)) >= 1.0)  # not through a vertex
    t = np.dot(a - p, n) / np.dot(v, n)
    x = p + t * v
    assume(np.linalg.norm(x) <= 150)  # on the sheet
    d = Drafter()
    A, B, Cp, P, Q = (
        frame.place(d, xyz(w), k) for w, k in ((a, "A"), (b, "B"), (c, "C"), (p, "P"), (q, "Q"))
    )
    sides = [join(d, U, W) for U, W in ((A, B), (B, Cp), (Cp, A))]
    sides += [horizontal(d, frame, A, B, Cp).line, frontal(d, frame, A, B, Cp).line]
    X = pierce(d, frame, join(d, P, Q), sides, label="X")
    assert model(frame, X.point) == pytest.approx(x, abs=1e-8 * 200)
    # the points 1, 2 lie on the line's projection in the view where the projecting plane is edge-on
    on = Line(P.plan, Q.plan) if X.view == PLAN else Line(P.elev, Q.elev)
    assert max(abs(on.side(m)) for m in X.marks) <= REL * 1000
    labels = {e.label for e in d.step(1, "t").elements if e.label}
    assert {"X′", "X″", "1′", "1″", "2′", "2″"} <= labels


def test_pierce_of_a_line_parallel_to_the_plane_raises_parallel() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    A, B, Cp = (
        frame.place(d, p, k) for p, k in (((10, 0, 10), "A"), ((40, 30, 20), "B"), ((5, 50, 40), "C"))
    )
    # PQ parallel to AB
    P, Q = frame.place(d, (20, -10, 30), "P"), frame.place(d, (50, 20, 40), "Q")
    with pytest.raises(Parallel, match="parallel to the plane"):
        pierce(d, frame, join(d, P, Q), [join(d, A, B), join(d, A, Cp)])


def test_pierce_of_a_profile_line_says_so() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    A, B, Cp = (
        frame.place(d, p, k) for p, k in (((10, 0, 10), "A"), ((40, 30, 20), "B"), ((5, 50, 40), "C"))
    )
    P, Q = frame.place(d, (20, 10, 30), "P"), frame.place(d, (50, 10, 5), "Q")
    with pytest.raises(GeometryError, match=r"the line \(to pierce in n\) is a profile line"):
        pierce(d, frame, join(d, P, Q), [join(d, A, B), join(d, A, Cp)], label="n")


def test_true_length_view_of_a_vertical_line_says_to_take_the_other_view() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    A, B = frame.place(d, (10, 10, 5), "A"), frame.place(d, (10, 10, 40), "B")
    with pytest.raises(GeometryError, match="the plan of AB is a point"):
        true_length_view(d, frame, A, B)
    chain, a1, b1 = true_length_view(d, frame, A, B, base=ELEVATION)
    assert g.distance(a1, b1) == pytest.approx(35.0)
    assert chain.views[0].name == ELEVATION


def test_a_chain_must_start_with_a_principal_view_and_derive_each_view_from_the_last() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    A, B = frame.place(d, (10, 10, 5), "A"), frame.place(d, (30, 40, 40), "B")
    chain, _, _ = true_length_view(d, frame, A, B)
    with pytest.raises(GeometryError, match="starts with the plan or the elevation"):
        Chain((chain.views[1],))
    with pytest.raises(GeometryError, match="is not derived from"):
        Chain((frame.elevation, chain.views[1]))


def test_join_refuses_a_line_whose_projection_is_a_point() -> None:
    frame = MongeFrame(200, 150, 150, 1.0)
    d = Drafter()
    A, B = frame.place(d, (10, 10, 5), "A"), frame.place(d, (10, 10, 40), "B")
    with pytest.raises(GeometryError, match="the plan of line AB is a point"):
        join(d, A, B, label="AB")
