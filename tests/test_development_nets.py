"""The developments as nets to cut out and fold (issue #26): the base and the cut face attached
in true shape so that they fold onto the solid, a glue tab on every edge that is glued, fold
lines and tabs in their own line classes, tabs off the net; the copying by triangles against
plain vector geometry (hypothesis).

The folding test works from the exact 3D solid (:mod:`constructions.developments.analytic`),
not from the drawing: folding a face about its hinge keeps each vertex's place along the hinge
and its distance from it; so a face attached along the hinge D[k]D[k + 1] (the base's side
P_kP_{k+1}) folds onto the solid if and only if each copied vertex lies, beyond the hinge (away
from the lateral surface), at the 3D vertex's distance along the hinge from P_k and from the
hinge's line.
"""

from __future__ import annotations

import math
import random
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.developments import CONSTRUCTIONS, analytic
from constructions.developments import net as net_mod
from constructions.developments.net import NetLines, copy_at_point, copy_on_edge
from drafting.core.geometry import Circle, Line, Point, Segment
from drafting.dg.visibility import inside
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

BY_NAME = {c.name: c for c in CONSTRUCTIONS}
SOLIDS = ("prism", "pyramid", "cylinder", "cone")
MODULE = {"prism": "upright", "cylinder": "upright", "pyramid": "apex", "cone": "apex"}


def drafted_net(
    solid: str, values: dict[str, Any], monkeypatch: pytest.MonkeyPatch, scale: str | None = "1:1"
) -> tuple[Any, ...]:
    """The steps, the development's D and E, and the NetLines of the drawing at 1:1 (or at the
    plate's scale for ``None``), in sheet mm."""
    import importlib

    mod = importlib.import_module(f"constructions.developments.{MODULE[solid]}")
    seen: dict[str, Any] = {}
    real = net_mod.close_net

    def spy(d: Drafter, D: Any, E: Any, *args: Any) -> NetLines:
        seen["D"], seen["E"] = list(D), list(E)
        seen["net"] = real(d, D, E, *args)
        return seen["net"]

    monkeypatch.setattr(mod, "close_net", spy)
    c = BY_NAME[f"development-{solid}"]
    from drafting.sheet import parse_scale

    placed = c.place(values, None, parse_scale(scale) if scale else None)
    return placed.steps, seen["D"], seen["E"], seen["net"], placed.scale.model_per_mm


def cases() -> list[Any]:
    out = [pytest.param(s, None, id=f"{s}-defaults") for s in SOLIDS]
    out += [pytest.param(s, seed, id=f"{s}-sample{seed}") for s in SOLIDS for seed in (5, 6)]
    return out


def _values(solid: str, seed: int | None) -> dict[str, Any]:
    c = BY_NAME[f"development-{solid}"]
    if seed is None:
        return dict(c.defaults)
    assert c.sample is not None
    return {**c.defaults, **c.sample(random.Random(seed))}


def _hinge_frame(p: Point, q: Point, inner: Point) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The sheet frame of a hinge: origin p, unit e along pq, unit f across it away from inner."""
    o = np.array([p.x, p.y])
    e = np.array([q.x - p.x, q.y - p.y])
    e /= np.linalg.norm(e)
    f = np.array([-e[1], e[0]])
    if f @ (np.array([inner.x, inner.y]) - o) > 0:
        f = -f
    return o, e, f


def _folds_onto(
    net_pts: Any, hinge: tuple[Point, Point], inner: Point, P: np.ndarray, Q: np.ndarray, X: np.ndarray
) -> None:
    """Each copied point lies beyond the hinge at its 3D vertex's place along P→Q and its
    distance from the line PQ."""
    __tracebackhide__ = True
    o, e, f = _hinge_frame(*hinge, inner)
    u3 = (Q - P) / np.linalg.norm(Q - P)
    for pt, x in zip(net_pts, X, strict=True):
        along = (x - P) @ u3
        off = np.linalg.norm((x - P) - along * u3)
        v = np.array([pt.x, pt.y]) - o
        assert v @ e == pytest.approx(along, abs=1e-7)
        assert v @ f == pytest.approx(off, abs=1e-7)  # beyond the hinge: away from the surface


@pytest.mark.parametrize(("solid", "seed"), cases())
def test_the_attached_faces_fold_onto_the_solid(
    solid: str, seed: int | None, monkeypatch: pytest.MonkeyPatch
) -> None:
    values = _values(solid, seed)
    _, D, E, net, _ = drafted_net(solid, values, monkeypatch)
    n = int(values["n"])
    base3 = np.array(analytic.base_points(values))
    cuts3 = np.array(analytic.cut_points(values, solid in ("pyramid", "cone")))
    k, m = net.k, net.m
    assert k >= 0 and m >= 0  # both attached (drawn apart only where no side clears: below)
    if solid in ("prism", "pyramid"):
        # the base about the side P_kP_{k+1} of the base line, the cut face about K_mK_{m+1}
        _folds_onto(net.base, (D[k], D[k + 1]), E[k], base3[k % n], base3[(k + 1) % n], base3)
        _folds_onto(net.face, (E[m], E[m + 1]), D[m], cuts3[m % n], cuts3[(m + 1) % n], cuts3)
        assert len(net.tabs) == 2 * n - 1  # the seam, the base's and the face's free sides
    else:
        # the base circle touches the base line at D[k], its radius r, beyond it
        centre, touch = net.base
        r = float(values["r"])
        assert (touch.x, touch.y) == pytest.approx((D[k].x, D[k].y), abs=1e-9)
        assert math.dist((centre.x, centre.y), (D[k].x, D[k].y)) == pytest.approx(r, abs=1e-7)
        toward = (
            E[k]
            if solid == "cylinder"
            else next(
                el.shape
                for s in _steps_of(solid, values, monkeypatch)
                for el in s.elements
                if el.label == "S"
            )
        )
        assert Line(D[k - 1], D[k + 1]).side(centre) * Line(D[k - 1], D[k + 1]).side(toward) < 0
        # the cut face: congruent with the section (the exact cut points), the right way round
        # (the neighbours' order along the chord), beyond the cut line at its point of contact
        face = np.array([[p.x, p.y] for p in net.face])
        for i in range(n):
            for j in range(i + 1, n):
                assert np.linalg.norm(face[i] - face[j]) == pytest.approx(
                    np.linalg.norm(cuts3[i] - cuts3[j]), abs=1e-7
                )
        assert (net.face[m].x, net.face[m].y) == pytest.approx((E[m].x, E[m].y), abs=1e-9)
        chord = np.array([E[m + 1].x - E[m - 1].x, E[m + 1].y - E[m - 1].y])
        assert (face[(m + 1) % n] - face[(m - 1) % n]) @ chord > 0
        line = Line(E[m], Point(E[m].x + chord[0], E[m].y + chord[1], E[m].view))
        for i, p in enumerate(net.face):
            if i != m:
                assert line.side(p) * line.side(D[m]) < 0
        assert len(net.tabs) >= 2 * n - 6  # the seam and the spans clear of the circle and the face


def _steps_of(solid: str, values: dict[str, Any], monkeypatch: pytest.MonkeyPatch) -> Any:
    return drafted_net(solid, values, monkeypatch)[0]


@pytest.mark.parametrize(("solid", "seed"), cases())
def test_tabs_fold_lines_and_cuts_are_their_own_classes_and_tabs_keep_off_the_net(
    solid: str, seed: int | None, monkeypatch: pytest.MonkeyPatch
) -> None:
    values = _values(solid, seed)
    steps, D, E, net, _ = drafted_net(solid, values, monkeypatch)
    els = [e for s in steps for e in s.elements]
    tabs = [e.shape for e in els if e.cls is LineClass.GLUE_TAB and isinstance(e.shape, Segment)]
    assert len(tabs) == 3 * len(net.tabs)  # each tab: two chamfers and its outer edge
    folds = [e.shape for e in els if e.cls is LineClass.FOLD and isinstance(e.shape, Segment)]
    assert folds  # the tabs' seams (and the prism's and pyramid's edges and hinges) are folds
    n = len(D) - 1
    generators = [(D[i], E[i]) for i in range(1, n) if any(_same(f, D[i], E[i]) for f in folds)]
    # the prism's and pyramid's edges are folds; a curved surface's generators are not
    assert len(generators) == (n - 1 if solid in ("prism", "pyramid") else 0)
    # no tab corner lies on the lateral surface, on the attached polygons or in the base circle
    strip = [*D, *reversed(E)]
    regions = [strip]
    if solid in ("prism", "pyramid"):
        regions += [list(net.base), list(net.face)]
    circles = [e.shape for e in els if isinstance(e.shape, Circle) and e.cls is LineClass.RESULT]
    outer = tabs[1::3]  # each tab: the chamfer from the seam, the outer edge, the chamfer back
    for t in outer:
        mid = Point((t.p.x + t.q.x) / 2, (t.p.y + t.q.y) / 2, t.p.view)
        for p in (t.p, t.q, mid):
            for region in regions:
                assert not inside(p, region), (p, solid)
            for c in circles:
                assert math.dist((p.x, p.y), (c.center.x, c.center.y)) >= c.radius - 1e-6


def _same(s: Segment, a: Point, b: Point) -> bool:
    ends = {(round(s.p.x, 9), round(s.p.y, 9)), (round(s.q.x, 9), round(s.q.y, 9))}
    return ends == {(round(a.x, 9), round(a.y, 9)), (round(b.x, 9), round(b.y, 9))}


# ----------------------------------------------------------------------------------------------
# the copying against vector geometry


def _convex(rng: random.Random, n: int) -> list[Point]:
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
    cx, cy, r = rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(10, 40)
    return [Point(cx + r * math.cos(a), cy + r * math.sin(a), "true") for a in angles]


def _far_apart(pts: list[Point]) -> bool:
    n = len(pts)
    return all(
        math.dist((pts[i].x, pts[i].y), (pts[(i + 1) % n].x, pts[(i + 1) % n].y)) > 2.0 for i in range(n)
    )


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(3, 9))
def test_a_polygon_copied_on_a_hinge_is_congruent_and_beyond_it(seed: int, n: int) -> None:
    rng = random.Random(seed)
    src = _convex(rng, n)
    if not _far_apart(src):
        return
    i = rng.randrange(n)
    side = math.dist((src[i].x, src[i].y), (src[(i + 1) % n].x, src[(i + 1) % n].y))
    p = Point(rng.uniform(100, 200), rng.uniform(100, 200), "v")
    a = rng.uniform(0, 2 * math.pi)
    q = Point(p.x + side * math.cos(a), p.y + side * math.sin(a), "v")
    inner = Point((p.x + q.x) / 2 - 5 * math.sin(a), (p.y + q.y) / 2 + 5 * math.cos(a), "v")
    out = copy_on_edge(Drafter(), (p, q), src, i, inner)
    # congruent: every distance kept; beyond the hinge: every other vertex off inner's side
    for x in range(n):
        for y in range(n):
            assert math.dist((out[x].x, out[x].y), (out[y].x, out[y].y)) == pytest.approx(
                math.dist((src[x].x, src[x].y), (src[y].x, src[y].y)), abs=1e-7
            )
    hinge = Line(p, q)
    for x in range(n):
        if x not in (i, (i + 1) % n):
            assert hinge.side(out[x]) * hinge.side(inner) < 0
    # not mirrored: the copy turns the same way as the source, seen from beyond the hinge
    area = lambda pts: sum(pts[j].x * pts[(j + 1) % n].y - pts[(j + 1) % n].x * pts[j].y for j in range(n))  # noqa: E731
    src_turn = area(src) * Line(src[i], src[(i + 1) % n]).side(src[(i + 2) % n])
    out_turn = area(out) * hinge.side(out[(i + 2) % n])
    assert src_turn * out_turn > 0


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_a_curve_copied_at_a_point_keeps_its_shape_and_chord(seed: int) -> None:
    rng = random.Random(seed)
    n = 12
    a, b = rng.uniform(10, 30), rng.uniform(10, 30)
    src = [
        Point(a * math.cos(2 * math.pi * j / n), b * math.sin(2 * math.pi * j / n), "true") for j in range(n)
    ]
    i = rng.randrange(n)
    at = Point(150.0, 150.0, "v")
    t = rng.uniform(0, 2 * math.pi)
    chord = (
        Point(at.x - 10 * math.cos(t), at.y - 10 * math.sin(t), "v"),
        Point(at.x + 10 * math.cos(t), at.y + 10 * math.sin(t), "v"),
    )
    inner = Point(at.x + 5 * math.sin(t), at.y - 5 * math.cos(t), "v")
    out = copy_at_point(Drafter(), at, chord, src, i, inner)
    assert (out[i].x, out[i].y) == pytest.approx((at.x, at.y))
    for x in range(n):
        for y in range(x + 1, n):
            assert math.dist((out[x].x, out[x].y), (out[y].x, out[y].y)) == pytest.approx(
                math.dist((src[x].x, src[x].y), (src[y].x, src[y].y)), abs=1e-7
            )
    along = ((out[(i + 1) % n].x - out[(i - 1) % n].x), (out[(i + 1) % n].y - out[(i - 1) % n].y))
    cross = along[0] * math.sin(t) - along[1] * math.cos(t)
    dot = along[0] * math.cos(t) + along[1] * math.sin(t)
    assert abs(cross) <= 1e-7 * max(1.0, abs(dot)) and dot > 0  # the chords parallel, one sense
    line = Line(*chord)
    for x in range(n):
        if x != i:
            assert line.side(out[x]) * line.side(inner) < 0


@pytest.mark.parametrize("solid", SOLIDS)
def test_a_face_with_no_room_beside_its_edge_is_drawn_apart(
    solid: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Where no side clears (forced here), the base and the cut face are drawn apart, right of
    the net, still congruent with the solid's; every span of the base line and the cut line then
    gets its tab where it has room (all of a prism's and pyramid's)."""
    monkeypatch.setattr(net_mod, "choose", lambda *args, **kw: None)
    values = _values(solid, None)
    _, D, E, net, s = drafted_net(solid, values, monkeypatch, None)
    n = int(values["n"])
    assert net.k == net.m == -1
    right = max(p.x for p in (*D, *E))
    assert min(p.x for p in net.face) > right
    cuts3 = np.array(analytic.cut_points(values, solid in ("pyramid", "cone")))
    face = s * np.array([[p.x, p.y] for p in net.face])  # sheet mm to model units
    for i in range(n):
        for j in range(i + 1, n):
            assert np.linalg.norm(face[i] - face[j]) == pytest.approx(
                np.linalg.norm(cuts3[i] - cuts3[j]), abs=1e-7
            )
    if solid in ("prism", "pyramid"):
        base3 = np.array(analytic.base_points(values))
        base = s * np.array([[p.x, p.y] for p in net.base])
        for i in range(n):
            for j in range(i + 1, n):
                assert np.linalg.norm(base[i] - base[j]) == pytest.approx(
                    np.linalg.norm(base3[i] - base3[j]), abs=1e-7
                )
        assert len(net.tabs) == 2 * n + 1  # the seam, every span of the base line and the cut line
