"""What the four developments draw alike: the given solid and plane, the view that shows α
edge-on, the true shape of the section, and where the development goes on the sheet. Only
drafting operations; this module never imports :mod:`constructions.developments.analytic`.

α is given by its traces (M, P on h_α, V on v_α). A plane ⊥ V (h_α ⊥ the ground line) is edge-on
in the elevation: the edge view is the elevation, its fold the ground line. Any other α is
edge-on in an auxiliary elevation with its fold x₁ ⊥ h_α (:func:`drafting.dg.sections.edge_view`),
where the solid keeps its vertical axis: the same construction runs in that view.

Labels: a base point A′ (plan), A″ (elevation), A₁ (auxiliary elevation); the cut point of its
edge 1′, 1″, 1₁; the revolved cut point 1₀; in the true shape 1₂; in the development A, 1. The
curved solids number their base's parts 1 … n and leave the other views' points unlabelled.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from drafting.core.errors import UserError
from drafting.core.geometry import Circle, Line, Point
from drafting.core.record import record
from drafting.dg.conics import divide_circle
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, Traces, aux_view, project, trace_h, trace_v
from drafting.dg.sections import EdgeView, GivenPlane, edge_view_clear_of, is_frontal_projecting, to_edge
from drafting.tools import provenance
from drafting.tools.instruments import Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass

C = LineClass

# The gaps are model lengths (sheet mm at 1:1), so that the whole drawing scales with the scale:
# the layout fits it at one scale and predicts it at the others.
#: between the drawing so far and the development
GAP = 15.0
#: between α's edge and the fold of the true shape's auxiliary view
FOLD_GAP = 10.0
#: between the base circle and the fold x₁ of the auxiliary edge view
EDGE_GAP = 12.0

LETTERS = "ABCDEFGHIJKL"


def base_name(i: int, curved: bool) -> str:
    """The name of base point i: a letter for a polygon's vertex, a number for a circle's part."""
    return str(i + 1) if curved else LETTERS[i]


@record
class Given:
    """The given data: base centre (X, Y), r, H, n, and α by M, P = (X, Y) and V = (Y, Z)."""

    O: tuple[float, float]
    r: float
    H: float
    n: int
    m: float
    P: tuple[float, float]
    V: tuple[float, float]
    points: tuple[tuple[float, float, float], ...] = ()  #: Q, R, U with plane=points, else ()

    @classmethod
    def from_values(cls, v: Mapping[str, Any]) -> Given:
        ox, oy = (float(t) for t in v["O"])
        px, py = (float(t) for t in v["P"])
        vy, vz = (float(t) for t in v["V"])
        pts: tuple[tuple[float, float, float], ...] = ()
        if v.get("plane", "traces") == "points":
            pts = tuple((float(a), float(b), float(c)) for a, b, c in (v[k] for k in "QRU"))
        return cls(
            (ox, oy), float(v["r"]), float(v["H"]), int(v["n"]), float(v["M"]), (px, py), (vy, vz), pts
        )


@record
class Solid:
    """The solid's base as drawn: O (plan and elevation), the base circle in the plan, the
    frontal line through O′, the base points in the plan (counter-clockwise as seen from the −Y
    end of the frontal line) and in the elevation, the axis in the elevation and its top T″ (the
    apex S″ of a pyramid or cone)."""

    O: Proj
    circle: Circle
    frontal: Line
    plan: tuple[Point, ...]
    elev: tuple[Point, ...]
    axis: Line
    top: Point


@record
class Plane:
    """α as drawn: M, P (plan only) and V, the traces v_α (elevation) and h_α (plan), and the
    view that shows it edge-on."""

    M: Proj
    P: Point
    V: Proj
    v: Line
    h: Line
    ev: EdgeView


def begin(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil) -> tuple[Given, Drafter]:
    """The given data read, a drafter with r and H as its data, the ground line drawn across the
    solid and α's given points."""
    G = Given.from_values(values)
    d = Drafter(pencil)
    d.datum("r", G.r)
    d.datum("H", G.H)
    ys = [G.O[1] - G.r, G.O[1] + G.r, *((p[1] for p in G.points) if G.points else (G.m, G.V[0], G.P[1]))]
    frame.draw(d, min(ys) - 0.3 * G.r, max(ys) + 0.3 * G.r)
    return G, d


def place_solid(d: Drafter, frame: MongeFrame, G: Given, curved: bool, top: str) -> Solid:
    """The base: O placed, the circle of radius r about O′, the base points by dividing it into n
    equal parts from its −Y end on the frontal line through O′, recalled to the ground line; the
    axis and its top at the height H (``top`` names it: T or S)."""
    s = frame.scale
    r = GivenValue(G.r / s, "r")
    O = frame.place(d, (G.O[0], G.O[1], 0.0), "O", source=provenance.point("O[0]", "O[1]", "0"))
    circle = d.compass(O.plan, r, C.GIVEN if curved else C.CONSTRUCTION)
    frontal = d.parallel(frame.ground_plan, O.plan, C.AXIS, draw=False)  # directed −Y
    first = d.lay_off(frontal, O.plan, r)
    plan = divide_circle(d, circle, first, G.n)
    for i, p in enumerate(plan):
        d.mark(p, f"{base_name(i, curved)}′", C.GIVEN)
    elev = tuple(frame.to_elev(d, p, frame.ground_elev) for p in plan)
    axis = d.perpendicular(frame.ground_elev, O.elev, C.AXIS)  # directed down the sheet
    T = d.lay_off(axis, O.elev, GivenValue(G.H / s, "H"), f"{top}″", C.GIVEN, sign=-1.0)
    d.extend(axis, T)
    d.extend(frontal, first)
    return Solid(O, circle, frontal, tuple(plan), elev, axis, T)


@record
class Traces3:
    """α's given points and traces as drawn, before its edge view: M, P′, V, v_α, h_α."""

    M: Proj
    P: Point
    V: Proj
    v: Line
    h: Line


def place_traces(d: Drafter, frame: MongeFrame, G: Given) -> Traces3:
    """α by its traces: M, P′ and V placed, h_α = M′P′, v_α = M″V″ (or, given by three points,
    :func:`traces_of_points`)."""
    if G.points:
        return traces_of_points(d, frame, G)
    s = frame.scale
    # M on the ground line: M′ and M″ on their ground lines, one sheet point when the views share
    # one (then no recall segment joins them)
    d.datum("M", (0.0, G.m, 0.0), provenance.point("0", "M", "0"))
    M1 = d.place(frame.x0 + G.m / s, frame.y_plan, PLAN, "M′", C.GIVEN, given="M")
    M2 = d.place(frame.x0 + G.m / s, frame.y_elev, ELEVATION, "M″", C.GIVEN, given="M")
    if abs(frame.y_plan - frame.y_elev) > 1e-9:
        d.segment(M1.in_view(ELEVATION), M2, C.RECALL)
    M = Proj(M1, M2)
    if d.logging:
        d.note(f"M = (0, {G.m:g}, 0) placed as M′ and M″ on the ground line")
    d.datum("P", (G.P[0], G.P[1], 0.0), provenance.point("P[0]", "P[1]", "0"))
    P = d.place(frame.x0 + G.P[1] / s, frame.y_plan + G.P[0] / s, PLAN, "P′", C.GIVEN, given="P")
    V = frame.place(d, (0.0, G.V[0], G.V[1]), "V", source=provenance.point("0", "V[0]", "V[1]"))
    h = d.ruler(M.plan, P, C.GIVEN, "h_α")
    v = d.ruler(M.elev, V.elev, C.GIVEN, "v_α")
    return Traces3(M, P, V, v, h)


def traces_of_points(d: Drafter, frame: MongeFrame, G: Given) -> Traces3:
    """α by three points Q, R, U (placed, the triangle drawn): h_α through the horizontal traces
    of two of its sides (not horizontal ones, two distinct points), M′ where h_α meets the ground
    line and M″ on its recall line; v_α from M″ through the vertical trace of a side (one that is
    not frontal, its trace other than M)."""
    pts = [frame.place(d, xyz, name) for xyz, name in zip(G.points, "QRU", strict=True)]
    sides = [(pts[0], pts[1]), (pts[1], pts[2]), (pts[2], pts[0])]
    for a, b in sides:
        d.segment(a.plan, b.plan, C.GIVEN)
        d.segment(a.elev, b.elev, C.GIVEN)
    tol = 1e-9 * max(1.0, *(abs(t) for p in pts for t in (p.plan.x, p.plan.y, p.elev.y)))

    def profile(a: Proj, b: Proj) -> bool:  # in a plane ⊥ the ground line: its traces need a profile view
        return abs(a.plan.x - b.plan.x) <= tol

    def horizontal(a: Proj, b: Proj) -> bool:
        return abs(a.elev.y - b.elev.y) <= tol

    def frontal(a: Proj, b: Proj) -> bool:
        return abs(a.plan.y - b.plan.y) <= tol

    hs: list[Proj] = []
    for a, b in sides:
        if profile(a, b) or horizontal(a, b):
            continue
        t = trace_h(d, frame, a, b)
        if all(abs(t.plan.x - q.plan.x) + abs(t.plan.y - q.plan.y) > 1e-6 for q in hs):
            hs.append(t)
    if len(hs) >= 2:
        h = d.ruler(hs[0].plan, hs[1].plan, C.GIVEN, "h_α")
    else:  # one trace, and a horizontal side: a horizontal line of α, parallel to h_α
        a, b = next(s for s in sides if horizontal(*s))
        h = d.parallel(d.line_through(a.plan, b.plan, draw=False), hs[0].plan, C.GIVEN, "h_α")
    M1 = d.intersect(h, frame.ground_plan, label="M′", cls=C.CONSTRUCTION)
    M2 = d.intersect(frame.recall(d, M1), frame.ground_elev, label="M″", cls=C.CONSTRUCTION)
    V: Proj | None = None
    for a, b in sides:
        if profile(a, b) or frontal(a, b):
            continue
        t = trace_v(d, frame, a, b)
        if abs(t.elev.x - M2.x) + abs(t.elev.y - M2.y) > 1e-6:
            V = t
            break
    if V is not None:
        v = d.ruler(M2, V.elev, C.GIVEN, "v_α")
    else:  # a frontal side: a frontal line of α, parallel to v_α
        fr = [s for s in sides if frontal(*s) and not horizontal(*s)]
        if not fr:
            raise UserError(
                "the sides of Q, R, U give α's vertical trace only at M: move one point off the ground line"
            )
        a, b = fr[0]
        v = d.parallel(d.line_through(a.elev, b.elev, draw=False), M2, C.GIVEN, "v_α")
        far = a if abs(a.plan.x - M1.x) > abs(b.plan.x - M1.x) else b  # a second point of v_α: over it
        V2 = d.intersect(v, frame.recall(d, far.plan))
        V = Proj(d.intersect(frame.recall(d, V2), frame.ground_plan), V2)
    return Traces3(Proj(M1, M2), hs[0].plan, V, v, h)


def place_alpha(d: Drafter, frame: MongeFrame, G: Given, sol: Solid, t: Traces3) -> Plane:
    """α's edge view: the elevation for α ⊥ V, else an auxiliary elevation with its fold ⊥ h_α,
    clear of the base."""
    s = frame.scale
    given = GivenPlane(Traces(t.h, t.v), t.M, Proj(t.P, t.M.elev), t.V)
    if is_frontal_projecting(frame, given.traces):
        ev = edge_view_clear_of(d, frame, given, sol.O.plan, sol.frontal, 0.0)
    else:
        sym = d.perpendicular(t.h, sol.O.plan, C.AXIS)  # the plan of α's plane of symmetry through the axis
        ev = edge_view_clear_of(d, frame, given, sol.O.plan, sym, (G.r + EDGE_GAP) / s)
    return Plane(t.M, t.P, t.V, t.v, t.h, ev)


def in_edge_view(d: Drafter, frame: MongeFrame, ev: EdgeView, plan: Point, elev: Point) -> Point:
    """A point of the base (on H) or of the axis in the edge view: its elevation, or its
    projection into the auxiliary elevation."""
    return elev if ev.is_elevation else to_edge(d, ev, Proj(plan, elev))


def edge_words(alpha: Plane) -> str:
    """How α is seen edge-on, in words."""
    if alpha.ev.is_elevation:
        return "α ⊥ V is edge-on in the elevation (v_α):"
    return "α is edge-on as α₁ in an auxiliary elevation with its fold x₁ ⊥ h_α (the axis stays vertical):"


def hidden_in_elevation(sol: Solid, i: int) -> bool:
    """Whether the edge over base point i is behind the solid in the elevation (seen from +X): a
    point behind the frontal line through O′ (above it on the sheet) that is not on the contour."""
    p = sol.plan[i]
    xs = [q.x for q in sol.plan]
    tol = 1e-9 * max(1.0, abs(p.x), abs(p.y))
    on_contour = abs(p.x - min(xs)) <= tol or abs(p.x - max(xs)) <= tol
    return p.y < sol.O.plan.y - tol and not on_contour


def true_shape(
    d: Drafter,
    frame: MongeFrame,
    ev: EdgeView,
    edge_points: Sequence[Point],
    plans: Sequence[Point],
    away: Point,
    labels: Sequence[str | None],
) -> list[Point]:
    """The section's points in an auxiliary view with its fold parallel to α's edge (in the edge
    view ``ev``), on the side away from ``away`` (the solid in that view), ``FOLD_GAP`` from
    the edge: each on the recall line ⊥ the fold through its edge-view point, at its distance
    from the edge view's fold in the view before (the plan's depth, from the plan) — the true
    shape."""
    edge = ev.edge
    K0 = edge_points[0]
    normal = d.perpendicular(edge, K0, draw=False)
    ahead = 1.0 if edge.side(normal.at(normal.param(K0) + 1.0)) > 0 else -1.0
    side = -1.0 if edge.side(away) > 0 else 1.0
    F = d.lay_off(normal, K0, side * ahead * FOLD_GAP / frame.scale, free=True)
    fold = d.parallel(edge, F, C.REFERENCE, draw=False)
    name = "true" if ev.is_elevation else "true1"  # from the elevation, or from the plan's aux view
    base = frame.elevation if ev.is_elevation else ev.view
    new = aux_view(name, base, fold.p, fold.q, away_from=away)
    out = [
        project(d, new, base, k, p, label, C.RESULT if label else C.CONSTRUCTION)
        for k, p, label in zip(edge_points, plans, labels, strict=True)
    ]
    ts = sorted(fold.param(k) for k in edge_points)
    a = d.free(fold.at(ts[0] - 8.0), on=fold)
    b = d.free(fold.at(ts[-1] + 8.0), on=fold)
    d.segment(a, b, C.REFERENCE, "V/2" if ev.is_elevation else "1/2")
    return out


def right_of(frame: MongeFrame, points: Sequence[Point]) -> float:
    """The sheet x beyond which the development is drawn: ``GAP`` right of ``points``."""
    return max(p.x for p in points) + GAP / frame.scale


def elevation_point(x: float, y: float) -> Point:
    """A sheet point of the elevation (for a free point's position)."""
    return Point(x, y, ELEVATION)


def section_classes(points: Sequence[Point], centre: Point, closed: bool) -> list[LineClass]:
    """The section's spans in the elevation, visible or hidden: a span is hidden where both its
    ends lie behind the frontal plane through the axis (their plans above the plan of the axis
    on the sheet, X less than the axis's)."""
    tol = 1e-9 * max(1.0, abs(centre.x), abs(centre.y))
    m = len(points)
    count = m if closed else m - 1
    back = [p.y < centre.y - tol for p in points]
    return [C.HIDDEN if back[i] and back[(i + 1) % m] else C.RESULT for i in range(count)]
