"""Pictorial projections against numpy, hidden lines on hand-checkable cases, the fill option.

Projection: each constructor's image of a point is compared with a matrix built independently
with numpy (orthogonal: picture right r = up × d, up u = d × r; oblique: M·[b₁ b₂ b₃] = [g₁ g₂ g₃]).
Hidden lines: a line passing behind a square face is dashed exactly over the covered part, a
line piercing the face changes at the piercing point, a capped cylinder hides what lies behind
and inside it and the far half of its far end circle.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from drafting.core.errors import GeometryError
from drafting.core.geometry import Ellipse, Point, Polyline, Segment
from drafting.pictorial import (
    Cylinder,
    Ellipse3,
    Face,
    Pictorial,
    Scene,
    parallel_tangent_params,
    segment_ellipse_params,
    split_polygon,
    tangent_params,
    transform_steps,
    translate_label,
)
from drafting.render.svg import render_svg
from drafting.sheet import Scale, Sheet, TitleBlock
from drafting.sheet.labels import PlacedLabel
from drafting.sheet.plate import Plate
from drafting.tools.steps import Element, LineClass, Step

C = LineClass
NS = "{http://www.w3.org/2000/svg}"
RNG = np.random.default_rng(7)
POINTS = RNG.uniform(-50, 50, size=(25, 3))


def image(proj: Pictorial, X: np.ndarray) -> np.ndarray:
    p = proj.project(tuple(float(v) for v in X))
    return np.array([p.x, p.y])


def check_against(proj: Pictorial, M: np.ndarray) -> None:
    """``proj`` maps every test point as the 2 × 3 matrix M (sheet y up) does, y flipped."""
    for X in POINTS:
        want = M @ X
        got = image(proj, X)
        assert got == pytest.approx([want[0], -want[1]], abs=1e-9)
    # the projecting direction towards the viewer is M's null vector, on the side of m1 × m2
    s = np.array(proj.toward)
    assert np.linalg.norm(M @ s) < 1e-12
    assert np.dot(s, np.cross(M[0], M[1])) > 0


def orthographic_matrix(d: np.ndarray, up: tuple[float, float, float] = (0.0, 0.0, 1.0)) -> np.ndarray:
    d = d / np.linalg.norm(d)
    r = np.cross(up, d)
    r /= np.linalg.norm(r)
    u = np.cross(d, r)
    return np.vstack([r, u])


# --- projections --------------------------------------------------------------------------------


@pytest.mark.parametrize("d", [(1, 1, 1), (0.25, 0.7, 0.67), (-0.5, 0.78, 0.38), (3, -1, 2)])
def test_orthographic_and_trimetric_from_a_viewing_direction(d: tuple[float, float, float]) -> None:
    M = orthographic_matrix(np.array(d, dtype=float))
    for proj in (Pictorial.orthographic(d), Pictorial.trimetric(d)):
        check_against(proj, M)
        assert proj.orthogonal
        assert proj.toward == pytest.approx(np.array(d) / np.linalg.norm(d), abs=1e-12)
        # model Z stays vertical: its image has no x component
        assert proj.ez[0] == pytest.approx(0.0, abs=1e-12)
        assert sum(k * k for k in proj.factors) == pytest.approx(2.0)


def test_isometric_axes_at_30_degrees_with_factors_root_two_thirds() -> None:
    proj = Pictorial.isometric()
    check_against(proj, orthographic_matrix(np.array([1.0, 1.0, 1.0])))
    assert proj.factors == pytest.approx((math.sqrt(2 / 3),) * 3)
    assert math.degrees(math.atan2(-proj.ex[1], -proj.ex[0])) == pytest.approx(30.0)
    assert math.degrees(math.atan2(-proj.ey[1], proj.ey[0])) == pytest.approx(30.0)
    drawing = proj.normalised()
    assert drawing.factors == pytest.approx((1.0, 1.0, 1.0))
    check_against(drawing, orthographic_matrix(np.array([1.0, 1.0, 1.0])) / math.sqrt(2 / 3))


def test_isometric_from_another_octant() -> None:
    proj = Pictorial.isometric((1, -1, 1))
    check_against(proj, orthographic_matrix(np.array([1.0, -1.0, 1.0])))


def test_dimetric_iso_5456_3_ratio_and_axis_angles() -> None:
    proj = Pictorial.dimetric()
    kx, ky, kz = proj.factors
    assert kx / ky == pytest.approx(0.5) and ky == pytest.approx(kz)
    assert ky == pytest.approx(math.sqrt(8 / 9))
    # the classical 41°25′ and 7°10′ (drawn as 42° and 7°)
    assert math.degrees(math.atan2(-proj.ex[1], -proj.ex[0])) == pytest.approx(41.4096, abs=1e-4)
    assert math.degrees(math.atan2(-proj.ey[1], proj.ey[0])) == pytest.approx(7.1808, abs=1e-4)
    check_against(proj, orthographic_matrix(np.array([math.sqrt(7) / 3, 1 / 3, 1 / 3])))


def test_axonometric_by_axis_angles_is_orthogonal_weisbach() -> None:
    proj = Pictorial.axonometric(42.0, 7.0)
    M = np.array([[proj.ex[0], proj.ey[0], proj.ez[0]], [proj.ex[1], proj.ey[1], proj.ez[1]]])
    assert np.allclose(M @ M.T, np.eye(2), atol=1e-12)
    assert math.degrees(math.atan2(-proj.ex[1], -proj.ex[0])) == pytest.approx(42.0)
    assert math.degrees(math.atan2(-proj.ey[1], proj.ey[0])) == pytest.approx(7.0)
    # the same projection seen from its own direction
    check_against(proj, orthographic_matrix(np.array(proj.toward)))
    iso = Pictorial.axonometric(30.0, 30.0)
    assert iso.factors == pytest.approx(Pictorial.isometric().factors)


def test_trimetric_by_ratios() -> None:
    proj = Pictorial.from_ratios(0.8, 0.9, 1.0)
    k = np.array(proj.factors)
    assert k / k[2] == pytest.approx([0.8, 0.9, 1.0])
    check_against(proj, orthographic_matrix(np.array(proj.toward)))


@pytest.mark.parametrize(
    ("make", "ratio"), [(Pictorial.cavalier, 1.0), (Pictorial.cabinet, 0.5)], ids=["cavalier", "cabinet"]
)
@pytest.mark.parametrize("angle", [45.0, 30.0, 135.0])
def test_oblique_frontal_plane_in_true_shape(make: object, ratio: float, angle: float) -> None:
    b1, b2 = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    proj = make((tuple(b1), tuple(b2)), angle)  # type: ignore[operator]
    # independently: M [b1 b2 b3] = [g1 g2 g3], b3 = b2 × b1 (away from the viewer)
    b3 = np.cross(b2, b1)
    a = math.radians(angle)
    G = np.array([[1.0, 0.0, ratio * math.cos(a)], [0.0, 1.0, ratio * math.sin(a)]])
    M = G @ np.linalg.inv(np.column_stack([b1, b2, b3]))
    check_against(proj, M)
    assert not proj.orthogonal
    assert proj.factors == pytest.approx((ratio, 1.0, 1.0))
    # the viewer is on the side of b1 × b2 (here +X)
    assert proj.toward[0] > 0


def test_oblique_with_a_tilted_frontal_plane() -> None:
    b1 = np.array([1.0, 1.0, 0.0]) / math.sqrt(2)
    b2 = np.array([-1.0, 1.0, 2.0]) / math.sqrt(6)
    proj = Pictorial.oblique((tuple(b1), tuple(b2)), 60.0, 0.7)
    for X in POINTS[:5]:
        # a point of the frontal plane through the origin maps to its true coordinates
        s, t = X[0], X[1]
        got = image(proj, s * b1 + t * b2)
        assert got == pytest.approx([s, -t], abs=1e-9)


def test_bad_projections_are_named_errors() -> None:
    with pytest.raises(GeometryError, match="sum < 90°"):
        Pictorial.axonometric(50, 45)
    with pytest.raises(GeometryError, match="admit no orthogonal axonometry"):
        Pictorial.from_ratios(1, 0.1, 0.1)
    with pytest.raises(GeometryError, match="parallel to the up direction"):
        Pictorial.orthographic((0, 0, 1))
    with pytest.raises(GeometryError, match="lie on one line"):
        Pictorial((1, 0), (2, 0), (3, 0))
    with pytest.raises(GeometryError, match="perpendicular"):
        Pictorial.oblique(((1, 0, 0), (1, 1, 0)))


def test_depth_orders_points_on_one_projecting_line() -> None:
    proj = Pictorial.cabinet()
    X = np.array([3.0, 4.0, 5.0])
    Y = X + 2.5 * np.array(proj.toward)
    assert image(proj, X) == pytest.approx(image(proj, Y), abs=1e-12)
    assert proj.depth(tuple(Y)) - proj.depth(tuple(X)) == pytest.approx(2.5)


# --- 3D conics -------------------------------------------------------------------------------------


def test_a_circle_projects_to_the_ellipse_of_its_conjugate_diameters() -> None:
    proj = Pictorial.dimetric()
    c = Ellipse3.circle((1.0, 2.0, 3.0), (0.3, -0.5, 0.8), 7.0)
    assert np.dot(c.u, c.v) == pytest.approx(0.0, abs=1e-12)
    assert np.linalg.norm(c.u) == pytest.approx(7.0) and np.linalg.norm(c.v) == pytest.approx(7.0)
    e = c.projected(proj)
    for t in np.linspace(0, 2 * math.pi, 13):
        q = e.at(t)
        assert (q.x, q.y) == pytest.approx(tuple(image(proj, np.array(c.at(t)))), abs=1e-9)


def test_tangents_from_a_point_and_parallel_to_a_direction() -> None:
    e = Ellipse(Point(0.0, 0.0, "pictorial"), (4.0, 1.0), (-1.0, 2.0))
    p = (9.0, 5.0)
    ts = tangent_params(e, p)
    assert ts is not None
    for t in ts:
        q = e.at(t)
        tangent = (-math.sin(t) * e.u[0] + math.cos(t) * e.v[0], -math.sin(t) * e.u[1] + math.cos(t) * e.v[1])
        assert (q.x - p[0]) * tangent[1] - (q.y - p[1]) * tangent[0] == pytest.approx(0.0, abs=1e-9)
    assert tangent_params(e, (0.5, 0.5)) is None  # inside
    w = (1.0, -3.0)
    pt = parallel_tangent_params(e, w)
    assert pt is not None
    for t in pt:
        tangent = (-math.sin(t) * e.u[0] + math.cos(t) * e.v[0], -math.sin(t) * e.u[1] + math.cos(t) * e.v[1])
        assert tangent[0] * w[1] - tangent[1] * w[0] == pytest.approx(0.0, abs=1e-9)


def test_segment_ellipse_crossings() -> None:
    e = Ellipse(Point(0.0, 0.0, "pictorial"), (2.0, 0.0), (0.0, 1.0))
    ts = segment_ellipse_params((-4.0, 0.0), (4.0, 0.0), e)
    assert sorted(ts) == pytest.approx([0.25, 0.75])
    assert segment_ellipse_params((-4.0, 3.0), (4.0, 3.0), e) == []


# --- hidden lines ----------------------------------------------------------------------------------

TOP = Pictorial.orthographic((0, 0, 1), up=(0, 1, 0))  # looking down: x right, y up on the sheet
SQUARE = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]


def elements_of(scene: Scene) -> list[Element]:
    return [e for s in scene.steps() for e in s.elements]


def test_a_line_passing_behind_a_face_is_dashed_exactly_over_the_covered_part() -> None:
    s = Scene(TOP)
    s.face(SQUARE)
    assert s.pieces((-5, 5, -1), (15, 5, -1)) == [(0.0, 0.25, False), (0.25, 0.75, True), (0.75, 1.0, False)]
    assert s.pieces((-5, 2, 1), (15, 2, 1)) == [(0.0, 1.0, False)]  # in front
    assert s.pieces((-5, 20, -1), (15, 20, -1)) == [(0.0, 1.0, False)]  # beside
    s.segment((-5, 5, -1), (15, 5, -1), C.GIVEN, "g")
    els = [e for e in elements_of(s) if e.id.endswith(("e5", "e6", "e7"))]
    hidden = [e for e in els if e.cls is C.HIDDEN]
    assert len(hidden) == 1 and isinstance(hidden[0].shape, Segment)
    h = hidden[0].shape
    assert (h.p.x, h.p.y, h.q.x, h.q.y) == pytest.approx((0.0, -5.0, 10.0, -5.0), abs=1e-9)
    visible = [e for e in els if e.cls is C.GIVEN]
    assert len(visible) == 2
    assert sum(e.label == "g" for e in els) == 1  # the label on one (visible) piece
    assert next(e for e in els if e.label == "g").cls is C.GIVEN


def test_a_line_piercing_a_face_changes_at_the_piercing_point() -> None:
    s = Scene(TOP)
    s.face(SQUARE)
    # from below the face to above it, through (5, 5, 0)
    assert s.pieces((-5, 5, -1), (15, 5, 1)) == [(0.0, 0.25, False), (0.25, 0.5, True), (0.5, 1.0, False)]


def test_hidden_lines_in_an_oblique_view_match_numpy() -> None:
    proj = Pictorial.isometric()
    s = Scene(proj)
    s.face(SQUARE)
    A, B = np.array([-10.0, -4.0, -3.0]), np.array([20.0, 16.0, -1.0])
    pieces = s.pieces(tuple(A), tuple(B))
    hidden = [p for p in pieces if p[2]]
    assert len(hidden) == 1
    # independently: where the image of AB crosses the image of the square's edges
    a, b = image(proj, A), image(proj, B)
    ts = []
    for P, Q in zip(SQUARE, SQUARE[1:] + SQUARE[:1], strict=True):
        p, q = image(proj, np.array(P, float)), image(proj, np.array(Q, float))
        m = np.column_stack([b - a, p - q])
        if abs(np.linalg.det(m)) < 1e-12:
            continue
        t, u = np.linalg.solve(m, p - a)
        if 0 <= t <= 1 and 0 <= u <= 1:
            ts.append(t)
    assert sorted(ts) == pytest.approx([hidden[0][0], hidden[0][1]], abs=1e-9)


def test_a_non_occluding_face_hides_nothing() -> None:
    s = Scene(TOP)
    s.face(SQUARE, occludes=False)
    assert s.pieces((-5, 5, -1), (15, 5, -1)) == [(0.0, 1.0, False)]


SIDE = Pictorial.orthographic((1, 0, 0))  # from +X: y to the right, z up


def test_a_cylinder_hides_what_is_behind_and_inside_it() -> None:
    s = Scene(SIDE)
    s.cylinder((0, 0, 0), (0, 0, 10), 2.0)
    assert s.pieces((-5, -10, 5), (-5, 10, 5)) == [(0.0, 0.4, False), (0.4, 0.6, True), (0.6, 1.0, False)]
    assert s.pieces((5, -10, 5), (5, 10, 5)) == [(0.0, 1.0, False)]  # in front
    assert s.pieces((0, 0, 2), (0, 0, 8)) == [(0.0, 1.0, True)]  # inside the solid


def test_a_cylinder_seen_from_above_hides_the_back_half_of_its_bottom_circle() -> None:
    proj = Pictorial.orthographic((1, 0, 1))
    cyl = Cylinder((0, 0, 0), (0, 0, 10), 2.0, proj)
    tol = 1e-9
    for a in np.linspace(0, 2 * math.pi, 24, endpoint=False):
        bottom = (2 * math.cos(a), 2 * math.sin(a), 0.0)
        top = (2 * math.cos(a), 2 * math.sin(a), 10.0)
        if abs(math.cos(a)) > 1e-6:
            assert cyl.hides(bottom, tol) == (math.cos(a) < 0)
        assert not cyl.hides(top, tol)
    # the outline generators touch the circles where their tangent is vertical: at y = ±2
    assert sorted(round(g[0][1], 9) for g in cyl.generators) == [-2.0, 2.0]
    # and the drawing: the bottom circle in a visible and a hidden part, the top one exact
    s = Scene(proj)
    s.cylinder((0, 0, 0), (0, 0, 10), 2.0)
    els = elements_of(s)
    assert sum(isinstance(e.shape, Ellipse) for e in els) == 1
    assert [e.cls for e in els if isinstance(e.shape, Polyline)] in ([C.GIVEN, C.HIDDEN], [C.HIDDEN, C.GIVEN])


def test_an_arrow_has_its_arrowhead_piece_and_label_at_the_tip() -> None:
    s = Scene(TOP)
    s.arrow((0, 0, 0), (0, 20, 0), "Y")
    els = elements_of(s)
    tip = [e for e in els if e.cls is C.DIMENSION]
    assert len(tip) == 1 and tip[0].label == "Y" and isinstance(tip[0].shape, Polyline)
    assert (tip[0].shape.points[-1].x, tip[0].shape.points[-1].y) == pytest.approx((0.0, -20.0))
    shaft = [e for e in els if e.cls is C.REFERENCE]
    assert len(shaft) == 1 and isinstance(shaft[0].shape, Segment)


def test_a_visible_circle_is_one_exact_ellipse_and_a_cut_one_is_split() -> None:
    s = Scene(TOP)
    s.circle((30, 0, 0), (0, 0, 1), 3.0, C.GIVEN, "k")
    els = elements_of(s)
    assert len(els) == 1 and isinstance(els[0].shape, Ellipse) and els[0].label == "k"
    s = Scene(TOP)
    s.face(SQUARE)
    s.circle((10, 5, -1), (0, 0, 1), 3.0, C.GIVEN, "k")  # half under the square
    els = [e for e in elements_of(s) if isinstance(e.shape, Polyline)]
    assert sorted(e.cls.value for e in els) == ["given", "hidden"]
    hidden = next(e.shape for e in els if e.cls is C.HIDDEN)
    assert isinstance(hidden, Polyline)
    assert all(p.x <= 10 + 1e-9 for p in hidden.points)  # exactly the covered half


def test_shading_is_painted_back_to_front_and_split_where_faces_cut() -> None:
    proj = Pictorial.isometric()
    s = Scene(proj)
    s.face(SQUARE, shade="#eeeeee", label="π₁")
    # a vertical face cutting the square along x = 5
    s.face([(5, -2, -4), (5, 12, -4), (5, 12, 4), (5, -2, 4)], shade="#dddddd", label="π")
    fills = [e for e in s.steps()[0].elements if e.fill is not None]
    assert len(fills) == 4  # each face split in two along their line of intersection
    assert all(e.cls is C.REFERENCE and isinstance(e.shape, Polyline) and e.shape.closed for e in fills)
    assert sorted(e.label for e in fills if e.label) == ["π", "π₁"]
    # no cut: one polygon each, the nearer painted last
    s = Scene(TOP)
    s.face([(0, 0, -1), (4, 0, -1), (4, 4, -1), (0, 4, -1)], shade="#111111")
    s.face([(2, 2, 1), (6, 2, 1), (6, 6, 1), (2, 6, 1)], shade="#222222")
    s.face([(1, 1, 0), (5, 1, 0), (5, 5, 0), (1, 5, 0)], shade="#333333")
    assert [e.fill for e in s.steps()[0].elements if e.fill] == ["#111111", "#333333", "#222222"]


def test_split_polygon() -> None:
    sq = [(0.0, 0.0, 0.0), (10.0, 0.0, 0.0), (10.0, 10.0, 0.0), (0.0, 10.0, 0.0)]
    parts = split_polygon(sq, (1.0, 0.0, 0.0), 4.0)
    assert len(parts) == 2
    xs = sorted(sorted({p[0] for p in part}) for part in parts)
    assert xs == [[0.0, 4.0], [4.0, 10.0]]
    assert split_polygon(sq, (1.0, 0.0, 0.0), 20.0) == [tuple(sq)]


def test_cone_outline_generators_touch_the_base() -> None:
    proj = Pictorial.dimetric()
    s = Scene(proj)
    base = Ellipse3.circle((0, 0, 0), (0, 0, 1), 5.0)
    gens = s.cone((0, 0, 12), base)
    assert len(gens) == 2
    e = base.projected(proj)
    v = proj.xy((0, 0, 12))
    for _V, Q in gens:
        q = proj.xy(Q)
        # the generator's image is tangent to the base's image at Q
        ts = tangent_params(e, v)
        assert ts is not None
        assert min(math.dist(q, (e.at(t).x, e.at(t).y)) for t in ts) < 1e-9


def test_faces_must_be_planar() -> None:
    with pytest.raises(GeometryError, match="not coplanar"):
        Face([(0, 0, 0), (1, 0, 0), (1, 1, 1), (0, 1, 0)], TOP)


# --- moving drawings, the fill in the SVG ------------------------------------------------------------


def test_transform_steps_and_translate_label() -> None:
    s = Step(1, "", (Element(Segment(Point(1, 2, "p"), Point(3, 4, "p")), C.GIVEN, 1, "e1"),))
    (t,) = transform_steps([s], 2.0, 10.0, -1.0)
    seg = t.elements[0].shape
    assert isinstance(seg, Segment)
    assert (seg.p.x, seg.p.y, seg.q.x, seg.q.y) == (12.0, 3.0, 16.0, 7.0)
    lab = PlacedLabel("e1", "A", "point", 5.0, 6.0, (4.0, 5.0, 2.0, 2.0), 2.5, ((1.0, 1.0), (2.0, 2.0)))
    moved = translate_label(lab, 1.5, -0.5)
    assert (moved.x, moved.y, moved.bbox, moved.leader) == (
        6.5,
        5.5,
        (5.5, 4.5, 2.0, 2.0),
        ((2.5, 0.5), (3.5, 1.5)),
    )


def test_a_filled_element_is_drawn_as_a_filled_polygon_without_stroke() -> None:
    pts = (Point(50, 50), Point(90, 50), Point(90, 80))
    step = Step(
        1,
        "shade",
        (
            Element(Polyline(pts, closed=True), C.REFERENCE, 1, "s1-e1", None, "#ececec"),
            Element(Polyline(pts, closed=True), C.GIVEN, 1, "s1-e2"),
        ),
    )
    plate = Plate(Sheet("A4", "portrait"), TitleBlock("t"), Scale(1.0, "1:1"), steps=(step,))
    root = ET.fromstring(render_svg(plate))
    polys = [el for el in root.iter(NS + "polygon")]
    filled = [el for el in polys if el.get("class") == "fill"]
    assert len(filled) == 1
    assert filled[0].get("fill") == "#ececec" and filled[0].get("stroke") == "none"
    outline = [el for el in polys if el.get("class") != "fill"]
    assert len(outline) == 1 and outline[0].get("fill") is None  # the root's fill="none" applies
