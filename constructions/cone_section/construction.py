"""Construction ``cone-section``: a right circular cone cut by a plane, drafted step by step.

The cone stands on the horizontal plane: apex S, base circle of radius r about the foot of S.
The plane α is given by its traces h_α, v_α. The steps, as a textbook lays them out:

1. the given data: S′, S″, the base circle, the contour generators; h_α, v_α;
2. α edge-on: in the elevation (α frontal-projecting) or in an auxiliary elevation with its fold
   x₁ ⊥ h_α, where the cone keeps its vertical axis;
3. the kind of the section from the edge and the contour generators (α against φ, read with the
   protractor), and its vertices on the contour: A, B (ellipse), V (parabola), V and W (hyperbola);
4. the centre O (the midpoint of AB or VW) and, for the ellipse, the minor axis CD on the level
   through O; for the hyperbola the generators parallel to α, which give the asymptotes;
5. points on levels (horizontal planes cutting the cone in circles), the section in plan and
   elevation (the part behind the cone's frontal contour dashed);
6. the true shape by rabatment about h_α; the results read on it with the scale.

Labels: A′, A″ (plan, elevation), A₁ (auxiliary view), (A) revolved. Only drafting operations on
the sheet; the results are read. This module never imports
:mod:`constructions.cone_section.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from itertools import pairwise
from typing import Any

from constructions.revolution_section import Given, begin, edge_words, points_on_levels
from drafting.core import geometry as g
from drafting.core.errors import Parallel
from drafting.core.geometry import Circle, Ellipse, Line, Point
from drafting.core.record import record
from drafting.dg.conics import divide, ellipse_arcs, ellipse_by_conjugates, french_curve, midpoint
from drafting.dg.monge import MongeFrame, Proj
from drafting.dg.sections import (
    EdgeView,
    GivenPlane,
    Revolution,
    Section,
    beside,
    conic_kind,
    edge_view_clear_of,
    frontal_line,
    place_plane,
    recall_to_plan,
    to_edge,
)
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: gap (sheet mm) between the base circle and the auxiliary fold
FOLD_GAP_MM = 12.0

#: step 1's words
GIVEN_WORDS = (
    "Given: the cone of apex S (S′, S″) on the base circle of radius r in the horizontal plane, "
    "its contour generators in the elevation; the plane α by its traces h_α and v_α."
)

KIND_WORDS = {
    "ellipse": "α is less steep than the generators (α < φ): it cuts every generator and the section "
    "is an ellipse; its major axis AB lies in the plane of symmetry, on the contour generators",
    "parabola": "α is as steep as the generators (α = φ): it is parallel to one contour generator and "
    "the section is a parabola; its vertex A lies on the other",
    "hyperbola": "α is steeper than the generators (α > φ): it meets one contour generator beyond the "
    "apex and the section is a hyperbola; its vertices A (on the cone) and B (on the other nappe)",
}


@record
class Cone:
    """The cone as drawn: in plan, elevation and the edge view."""

    S: Proj
    base: Circle  #: the base circle in the plan
    contour2: tuple[Line, Line]  #: the elevation's contour generators (−Y side, +Y side)
    apex: Point  #: S in the edge view
    foot: Point  #: the base's centre in the edge view
    contour: tuple[Line, Line]  #: the edge view's contour generators
    axis: Line  #: the axis in the edge view
    G: tuple[Point, Point]  #: the contour generators' base points in the edge view


class Sheet(Section):
    """The section of the cone being drafted, with the cone and the plane as drawn."""

    def __init__(self, d: Drafter, ev: EdgeView, cone: Cone, plane: GivenPlane, sym: Line) -> None:
        surface = Revolution(cone.S.plan, cone.axis, cone.contour[0])
        super().__init__(d, ev, surface, plane.traces.h, sym, far=True)
        self.cone, self.plane, self.sym = cone, plane, sym


def _given(
    d: Drafter, frame: MongeFrame, G: Given
) -> tuple[Proj, Circle, Point, tuple[Point, Point], tuple[Line, Line]]:
    r = GivenValue(G.radius / frame.scale, "r")
    S = frame.place(d, G.point, "S")
    base = d.compass(S.plan, r, C.GIVEN)
    foot = d.intersect(frame.recall(d, S.plan), frame.ground_elev)
    d.ruler(S.elev, foot, C.AXIS)
    g1 = d.lay_off(frame.ground_elev, foot, r, sign=-1.0)
    g2 = d.lay_off(frame.ground_elev, foot, r)
    d.segment(g1, g2, C.GIVEN)
    gen1 = d.ruler(g1, S.elev, C.GIVEN)
    gen2 = d.ruler(g2, S.elev, C.GIVEN)
    return S, base, foot, (g1, g2), (gen1, gen2)


def _edge(
    d: Drafter,
    frame: MongeFrame,
    G: Given,
    plane: GivenPlane,
    S: Proj,
    base: Circle,
    foot: Point,
    gs: tuple[Point, Point],
    gens: tuple[Line, Line],
    sym: Line,
) -> tuple[EdgeView, Cone]:
    ev = edge_view_clear_of(d, frame, plane, S.plan, sym, G.radius / frame.scale + FOLD_GAP_MM)
    if ev.is_elevation:
        return ev, Cone(S, base, gens, S.elev, foot, gens, Line(S.elev, foot), gs)
    S1 = to_edge(d, ev, S, "S₁", C.GIVEN)
    O1 = to_edge(d, ev, Proj(S.plan, foot))
    r = GivenValue(G.radius / frame.scale, "r")
    G1 = d.lay_off(ev.fold_line, O1, r, sign=-1.0)
    G2 = d.lay_off(ev.fold_line, O1, r)
    d.segment(G1, G2, C.AUXILIARY)
    c1 = d.ruler(G1, S1, C.AUXILIARY)
    c2 = d.ruler(G2, S1, C.AUXILIARY)
    axis = d.ruler(S1, O1, C.AXIS)
    return ev, Cone(S, base, gens, S1, O1, (c1, c2), axis, (G1, G2))


def _angles(d: Drafter, ev: EdgeView, cone: Cone, p: Point) -> None:
    """α and φ read with the protractor in the edge view: the edge against the fold (at the point
    where α meets the base plane, towards the foot of ``p``, a point of the edge above the fold),
    and a contour generator against the fold at its foot."""
    m1 = d.intersect(ev.edge, ev.fold_line)
    foot = d.foot(p, ev.fold_line)
    d.read_angle("alpha", m1, foot, p, arc_mm=10.0)
    d.read_angle("phi", cone.G[1], cone.foot, cone.apex, arc_mm=7.0)


def _contour_points(sh: Sheet, fr: Line) -> list[Proj]:
    """Where the section crosses the cone's contour generators in the elevation (the frontal
    plane through the axis): the frontal line of α in that plane — its plan ``fr``, its elevation
    ∥ v_α through the point N on h_α — meets them; only crossings between base and apex count."""
    d, frame, plane, cone = sh.d, sh.frame, sh.plane, sh.cone
    fl = frontal_line(d, frame, plane, fr)
    top = frame.ground_elev.side(cone.S.elev)
    out = []
    for gen in cone.contour2:
        try:
            p = g.intersect_lines(fl, gen)
        except Parallel:
            continue
        if not 0 < frame.ground_elev.side(p) < top:
            continue
        F2 = d.intersect(fl, gen)
        F1 = d.intersect(frame.recall(d, F2), fr)
        out.append(Proj(F1, F2))
    return out


def _spans(points: list[Proj], fr: Line) -> list[LineClass]:
    """Visible (in front of the frontal plane through the axis) or hidden, span by span."""
    tol = 1e-9 * max(1.0, *(abs(t) for p in points for t in (p.plan.x, p.plan.y)))
    out = []
    for p, q in pairwise(points):
        out.append(C.RESULT if min(fr.side(p.plan), fr.side(q.plan)) > -tol else C.HIDDEN)
    return out


def _branch(sh: Sheet, top: Proj, top_edge: Point, low: Point, levels: int, fr: Line | None) -> list[Proj]:
    """The branch of a parabola or hyperbola on the cone, from its vertex ``top`` (``top_edge`` in
    the edge view) down to the base: the base points E, F where h_α cuts the base circle, the
    points on the levels dividing the edge between the vertex and the base (``low``), and, with
    ``fr``, the crossings of the elevation's contour. Returns them in order along the branch,
    E … V … F."""
    d, ev, frame = sh.d, sh.ev, sh.frame
    h = sh.plane.traces.h
    E1 = d.intersect(h, sh.cone.base, side_of=(sh.sym, beside(sh.sym, 1.0)), label="E′", cls=C.RESULT)
    F1 = d.intersect(h, sh.cone.base, side_of=(sh.sym, beside(sh.sym, -1.0)), label="F′", cls=C.RESULT)
    E = Proj(
        E1, frame.to_elev(d, E1, frame.ground_elev, label=None if ev.is_elevation else "E″", cls=C.RESULT)
    )
    F = Proj(
        F1, frame.to_elev(d, F1, frame.ground_elev, label=None if ev.is_elevation else "F″", cls=C.RESULT)
    )
    left: list[Proj] = [E]
    right: list[Proj] = [F]
    for p in divide(d, top_edge, low, levels, side=sh.cone.apex):
        a, b = sh.on_level(p)
        left.append(a)
        right.append(b)
    crossings = _contour_points(sh, fr) if fr is not None else []
    for c in crossings:
        (left if sh.sym.side(c.plan) > 0 else right).append(c)
    ground = frame.ground_elev
    left.sort(key=lambda P: ground.side(P.elev))
    right.sort(key=lambda P: -ground.side(P.elev))
    return [*left, top, *right]


def _draw_branch(sh: Sheet, pts: list[Proj], top: Proj, fr: Line | None, low: Point) -> None:
    d = sh.d
    french_curve(d, [P.plan for P in pts], C.RESULT)
    if sh.ev.is_elevation:
        d.segment(top.elev, low, C.RESULT)
    else:
        assert fr is not None
        french_curve(d, [P.elev for P in pts], classes=_spans(pts, fr))


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the six steps for parameter values."""
    G, d, origin = begin(values, frame, pencil, "S", "r")
    s = frame.scale
    done: list[Step] = []

    # -- 1: the given data -------------------------------------------------------------------
    S, base, foot, gs, gens = _given(d, frame, G)
    plane = place_plane(d, frame, G.m, G.H, G.V)
    done.append(d.step(1, GIVEN_WORDS))

    # -- 2: α edge-on ----------------------------------------------------------------------------
    h = plane.traces.h
    sym = d.perpendicular(h, S.plan, C.AXIS)  # the plane of symmetry through the axis, ⊥ h_α
    ev, cone = _edge(d, frame, G, plane, S, base, foot, gs, gens, sym)
    sh = Sheet(d, ev, cone, plane, sym)
    there = "; the cone keeps its vertical axis there: S₁, the base on x₁ and the contour generators."
    done.append(d.step(2, edge_words(ev, there)))

    # -- 3: the kind and the vertices ------------------------------------------------------------
    kind = conic_kind(ev, cone.contour, cone.apex, cone.foot)
    result: dict[str, Any] = {"kind": kind}
    if kind == "ellipse":
        A1 = d.intersect(ev.edge, cone.contour[0])
        B1 = d.intersect(ev.edge, cone.contour[1])
        A, B = sh.found(A1, "A"), sh.found(B1, "B")
    elif kind == "parabola":
        try:
            g.intersect_lines(ev.edge, cone.contour[0])
            other = cone.contour[0]
        except Parallel:
            other = cone.contour[1]
        V1 = d.intersect(ev.edge, other)
        V = sh.found(V1, "A")
    else:
        ux, uy = ev.fold.direction
        apex_level = Line(cone.apex, Point(cone.apex.x + 10 * ux, cone.apex.y + 10 * uy, cone.apex.view))
        ref = apex_level.side(cone.foot)
        lower = [gen for gen in cone.contour if apex_level.side(g.intersect_lines(ev.edge, gen)) * ref > 0]
        upper = [gen for gen in cone.contour if gen is not lower[0]]
        V1 = d.intersect(ev.edge, lower[0])
        W1 = d.intersect(ev.edge, upper[0])
        V = sh.found(V1, "A")
        W = sh.found(W1, "B")
    _angles(d, ev, cone, A1 if kind == "ellipse" else V1)
    done.append(
        d.step(
            3,
            f"The edge of α and the contour generators: {KIND_WORDS[kind]}; α and φ read with the protractor.",
        )
    )

    low = d.intersect(ev.edge, ev.fold_line)  # where α meets the base plane, in the edge view
    fr = None if ev.is_elevation else d.parallel(frame.ground_plan, S.plan, C.AXIS)
    rab = sh.rabat
    if kind == "ellipse":
        # -- 4: the centre and the minor axis ----------------------------------------------------
        O1 = midpoint(d, A1, B1)
        O = sh.found(O1, "O")
        Cp, Dp = sh.on_level(O1, C.RESULT, ("C", "D"))
        done.append(
            d.step(
                4,
                "The centre O is the midpoint of AB; the level through O cuts the cone in a circle, drawn in "
                "the plan about S′: the recall of O meets it in C′ and D′, the ends of the minor axis.",
            )
        )
        # -- 5: points on levels; the section in both views --------------------------------------
        on_levels = points_on_levels(sh, A1, B1, G.levels, cone.apex, O1)
        ellipse_by_conjugates(d, O.plan, A.plan, Cp.plan, C.RESULT)
        if ev.is_elevation:
            d.segment(A.elev, B.elev, C.RESULT)
        else:
            assert fr is not None
            e2 = Ellipse(O.elev, _vec(O.elev, A.elev), _vec(O.elev, Cp.elev))
            _elevation_ellipse(sh, e2, [A, B, Cp, Dp], fr)
        done.append(
            d.step(
                5,
                "More points on levels between A and B; the plan of the section is the ellipse on the conjugate "
                "diameters A′B′ and C′D′"
                + (
                    ", its elevation the segment A″B″ of v_α."
                    if ev.is_elevation
                    else ", its elevation the ellipse on A″B″, C″D″ (dashed behind the cone's contour)."
                ),
            )
        )
        # -- 6: the true shape ----------------------------------------------------------------------
        rA, rB, rC, rO = (
            rab(A, "(A)", C.RESULT),
            rab(B, "(B)", C.RESULT),
            rab(Cp, "(C)", C.RESULT),
            rab(O, "(O)", C.RESULT),
        )
        rab(Dp, "(D)", C.RESULT)
        for P in on_levels:
            rab(P)
        ellipse_by_conjugates(d, rO, rA, rC, C.RESULT)
        d.segment(rA, rB, C.AXIS)
        d.read_length("a", rO, rA, s)
        d.read_length("b", rO, rC, s)
        result["centre"] = list(frame.read_xyz(d, "O", O, origin))
        done.append(
            d.step(
                6,
                "α revolved about h_α into the horizontal plane: the true shape, an ellipse on the axes (A)(B) "
                "and (C)(D); a = |(O)(A)| and b = |(O)(C)| read with the scale, O's coordinates off the views.",
            )
        )
        r = {k: v.value for k, v in readings(done).items()}
        result.update(alpha=abs(r["alpha"]), phi=abs(r["phi"]), a=r["a"], b=r["b"])
        return tuple(done), result

    if kind == "hyperbola":
        O1 = midpoint(d, V1, W1)
        O = sh.found(O1, "O")
        par = d.parallel(ev.edge, cone.apex)  # the plane through S ∥ α
        T1 = d.intersect(par, ev.fold_line, label=ev.label("T"), cls=C.CONSTRUCTION)
        t_plan = recall_to_plan(d, ev, T1)
        P1 = d.intersect(t_plan, cone.base, side_of=(sym, beside(sym, 1.0)), label="P′", cls=C.CONSTRUCTION)
        Q1 = d.intersect(t_plan, cone.base, side_of=(sym, beside(sym, -1.0)), label="Q′", cls=C.CONSTRUCTION)
        asym = []
        for X, name in ((P1, "I"), (Q1, "J")):
            gen = d.ruler(S.plan, X, C.CONSTRUCTION)
            asym.append(d.intersect(d.parallel(gen, O.plan), h, label=name, cls=C.CONSTRUCTION))
        done.append(
            d.step(
                4,
                "The centre O is the midpoint of AB. The plane through S parallel to α (edge ∥ α through S, "
                "trace through T) cuts the cone in the generators SP and SQ; the asymptotes are their "
                "parallels through O, meeting h_α in I and J.",
            )
        )
    else:
        asym = []
        done.append(
            d.step(
                4,
                "The parabola's axis lies in the plane of symmetry; h_α cuts the base circle in E and F, the "
                "ends of the branch on the cone.",
            )
        )
    pts = _branch(sh, V, V1, low, G.levels, fr)
    _draw_branch(sh, pts, V, fr, low)
    done.append(
        d.step(
            5,
            "Points on levels between A and the base: each level cuts the cone in a circle about S′ and α in "
            "the recall of its edge point; the branch E′…A′…F′ in the plan"
            + (
                ", the segment A″M″ of v_α in the elevation."
                if ev.is_elevation
                else ", E″…A″…F″ in the elevation (dashed behind the cone's contour)."
            ),
        )
    )
    # -- 6: the true shape ---------------------------------------------------------------------------
    rpts = [rab(P, "(A)" if P is V else None, C.RESULT if P is V else C.CONSTRUCTION) for P in pts]
    french_curve(d, rpts, C.RESULT)
    rV = rpts[pts.index(V)]
    axis_t = d.perpendicular(h, rV, C.AXIS)
    if kind == "parabola":
        # a point (P) of the branch next to the vertex, its foot Q on the axis: the tangent at (P)
        # meets the axis at T, as far beyond (A) as Q is before it; the normal at (P) meets the
        # axis at K, and the subnormal QK is the parameter p
        rP = rpts[pts.index(V) - 1]
        d.mark(rP, "(P)", C.CONSTRUCTION)
        Q = d.foot(rP, axis_t, label="Q", cls=C.CONSTRUCTION)
        sign = -1.0 if axis_t.param(Q) > axis_t.param(rV) else 1.0
        T = d.divider(rV, Q, axis_t, rV, sign, label="T", cls=C.CONSTRUCTION)
        tangent = d.ruler(T, rP, C.CONSTRUCTION)
        K = d.intersect(d.perpendicular(tangent, rP), axis_t, label="K", cls=C.CONSTRUCTION)
        d.read_length("p", Q, K, s)
        result["vertex"] = list(frame.read_xyz(d, "A", V, origin))
        text6 = (
            "α revolved about h_α: the true shape of the parabola through E, (A) and F. The tangent at a point "
            "(P) meets the axis at T with |(A)T| = |(A)Q|, Q the foot of (P); the normal at (P) meets it at K: "
            "the parameter p = |QK|."
        )
    else:
        rO = rab(O, "(O)", C.RESULT)
        rab(W, "(B)", C.RESULT)
        I, J = asym
        a1 = d.ruler(rO, I, C.AUXILIARY)
        d.ruler(rO, J, C.AUXILIARY)
        tangent = d.perpendicular(axis_t, rV, C.CONSTRUCTION)
        Eb = d.intersect(tangent, a1, label="(R)", cls=C.CONSTRUCTION)
        d.read_length("a", rO, rV, s)
        d.read_length("b", rV, Eb, s)
        result["centre"] = list(frame.read_xyz(d, "O", O, origin))
        result["vertex"] = list(frame.read_xyz(d, "A", V, origin))
        text6 = (
            "α revolved about h_α: the true shape of the branch through E, (A) and F, its centre (O) and the "
            "asymptotes (O)I, (O)J; a = |(O)(A)|, and b on the tangent at (A) up to the asymptote."
        )
    done.append(d.step(6, text6))
    r = {k: v.value for k, v in readings(done).items()}
    result.update(alpha=abs(r["alpha"]), phi=abs(r["phi"]))
    for key in ("a", "b", "p"):
        if key in r:
            result[key] = r[key]
    return tuple(done), result


def _vec(o: Point, p: Point) -> tuple[float, float]:
    return (p.x - o.x, p.y - o.y)


def _elevation_ellipse(sh: Sheet, e: Ellipse, pts: list[Proj], fr: Line) -> None:
    """The section's elevation, dashed behind the frontal plane through the axis."""
    d = sh.d
    crossings = _contour_points(sh, fr)
    front = max(pts, key=lambda P: fr.side(P.plan))
    if len(crossings) == 2:
        ellipse_arcs(d, e, crossings[0].elev, crossings[1].elev, front.elev, C.RESULT, C.HIDDEN)
    else:
        d.draw(e, C.RESULT if fr.side(front.plan) > 0 else C.HIDDEN)
