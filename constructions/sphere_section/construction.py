"""Construction ``sphere-section``: a sphere cut by a plane, drafted step by step.

The sphere: centre O, radius R, drawn by its outlines (a circle of radius R about O′ and about
O″). The plane α is given by its traces h_α, v_α. The steps:

1. the given data;
2. α edge-on: in the elevation (α frontal-projecting) or in an auxiliary elevation with its fold
   x₁ ⊥ h_α, where the sphere's contour is again a circle of radius R;
3. the edge meets that contour in A and B, the ends of the circle's diameter in the plane of
   symmetry (through O ⊥ h_α); the foot of the perpendicular from O to the edge is its centre K;
4. the level through K cuts the sphere in a parallel circle, drawn in the plan about O′: the
   recall of K meets it in C′ and D′, the ends of the horizontal diameter (in true length in the
   plan);
5. points on levels, and the circle's projections: ellipses on the conjugate diameters A′B′, C′D′
   and A″B″, C″D″; in the plan the part below the equator is hidden, in the elevation the part
   behind the frontal great circle;
6. α revolved about h_α: the circle in true size, its radius |(K)(A)| read with the scale.

Only drafting operations on the sheet; the results are read. This module never imports
:mod:`constructions.sphere_section.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.revolution_section import Given, begin, edge_words, points_on_levels
from drafting.core import geometry as g
from drafting.core.errors import NoIntersection, Tangent
from drafting.core.geometry import Circle, Ellipse, Line, Point
from drafting.dg.conics import ellipse_arcs, ellipse_by_conjugates
from drafting.dg.monge import MongeFrame, Proj
from drafting.dg.sections import (
    EdgeView,
    GivenPlane,
    Revolution,
    Section,
    edge_view_clear_of,
    frontal_line,
    level,
    level_points,
    place_plane,
    to_edge,
)
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: gap (sheet mm) between the sphere's plan outline and the auxiliary fold
FOLD_GAP_MM = 12.0

#: step 1's words
GIVEN_WORDS = (
    "Given: the sphere of centre O and radius R by its outlines, circles about O′ and O″; the plane α "
    "by its traces h_α and v_α."
)


def _edge(
    d: Drafter, frame: MongeFrame, G: Given, plane: GivenPlane, O: Proj, outline2: Circle, sym: Line
) -> tuple[EdgeView, Point, Circle]:
    """The edge view, O in it and the sphere's contour there."""
    R = GivenValue(G.radius / frame.scale, "R")
    ev = edge_view_clear_of(d, frame, plane, O.plan, sym, R.value + FOLD_GAP_MM)
    if ev.is_elevation:
        return ev, O.elev, outline2
    O1 = to_edge(d, ev, O, "O₁", C.GIVEN)
    return ev, O1, d.compass(O1, R, C.AUXILIARY)


def _axis(d: Drafter, ev: EdgeView, O1: Point) -> Line:
    """The vertical through O in the edge view: ⊥ the fold."""
    return d.perpendicular(ev.fold, O1, C.AXIS)


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the six steps for parameter values."""
    G, d, origin = begin(values, frame, pencil, "O", "R")
    s = frame.scale
    done: list[Step] = []

    # -- 1: the given data -------------------------------------------------------------------
    O = frame.place(d, G.point, "O")
    R = GivenValue(G.radius / s, "R")
    outline1 = d.compass(O.plan, R, C.GIVEN)
    outline2 = d.compass(O.elev, R, C.GIVEN)
    plane = place_plane(d, frame, G.m, G.H, G.V)
    done.append(d.step(1, GIVEN_WORDS))

    # -- 2: α edge-on ----------------------------------------------------------------------------
    h = plane.traces.h
    sym = d.perpendicular(h, O.plan, C.AXIS)  # the plane of symmetry through O, ⊥ h_α
    ev, O1, contour = _edge(d, frame, G, plane, O, outline2, sym)
    axis = _axis(d, ev, O1)
    side = O1.moved(ev.fold.direction[0], ev.fold.direction[1])  # the half of the meridian taken
    sec = Section(d, ev, Revolution(O.plan, axis, contour, side), h, sym, far=True)
    done.append(d.step(2, edge_words(ev, ", and the sphere by its contour, a circle of radius R about O₁.")))

    # -- 3: the diameter AB and the centre K -------------------------------------------------------
    lower = ev.fold.side(ev.edge.q) < ev.fold.side(ev.edge.p)  # the edge's direction runs down
    A1 = d.intersect(ev.edge, contour, nearest_to=_toward(ev.edge, lower, contour))
    B1 = d.intersect(ev.edge, contour, nearest_to=_toward(ev.edge, not lower, contour))
    A, B = sec.found(A1, "A"), sec.found(B1, "B")
    K1 = d.foot(O1, ev.edge)
    K = sec.found(K1, "K")
    done.append(
        d.step(
            3,
            "The edge of α cuts the sphere's contour in A and B, the ends of the circle's diameter in the plane "
            "of symmetry; the perpendicular from O to the edge gives its centre K; A, B, K brought back to the "
            "plan on the plane of symmetry and to the elevation.",
        )
    )

    # -- 4: the horizontal diameter CD ---------------------------------------------------------------
    Cp, Dp = sec.on_level(K1, C.RESULT, ("C", "D"))
    done.append(
        d.step(
            4,
            "The level through K cuts the sphere in a circle, drawn in the plan about O′ with its radius taken "
            "off the contour: the recall of K meets it in C′ and D′, the ends of the horizontal diameter.",
        )
    )

    # -- 5: points on levels; the projections of the circle -----------------------------------------
    on_levels = points_on_levels(sec, A1, B1, G.levels, O1, K1)
    e1 = ellipse_by_conjugates(d, K.plan, A.plan, Cp.plan, draw=False)
    _plan_visibility(sec, e1, O1, A1, B1, A, B, outline1)
    if ev.is_elevation:
        d.segment(A.elev, B.elev, C.RESULT)
    else:
        e2 = ellipse_by_conjugates(d, K.elev, A.elev, Cp.elev, draw=False)
        _elevation_visibility(sec, plane, O, outline2, e2, [A, B, Cp, Dp])
    done.append(
        d.step(
            5,
            "More points on levels between A and B. The plan of the circle is the ellipse on the conjugate "
            "diameters A′B′ and C′D′, touching the outline on the equator and hidden below it"
            + (
                "; its elevation is the segment A″B″ of v_α."
                if ev.is_elevation
                else "; its elevation the ellipse on A″B″ and C″D″, touching the outline on the frontal great "
                "circle and hidden behind it."
            ),
        )
    )

    # -- 6: the true size ----------------------------------------------------------------------------
    rA = sec.rabat(A, "(A)", C.RESULT)
    sec.rabat(B, "(B)", C.RESULT)
    sec.rabat(Cp, "(C)", C.RESULT)
    sec.rabat(Dp, "(D)", C.RESULT)
    rK = sec.rabat(K, "(K)", C.RESULT)
    for P in on_levels:
        sec.rabat(P)
    d.compass(rK, (rK, rA), C.RESULT)
    d.read_length("radius", rK, rA, s)
    centre = frame.read_xyz(d, "K", K, origin)
    done.append(
        d.step(
            6,
            "α revolved about h_α into the horizontal plane: the circle in true size about (K) through (A), (B), "
            "(C), (D); its radius |(K)(A)| read with the scale, K's coordinates off the views.",
        )
    )
    r = {k: v.value for k, v in readings(done).items()}
    return tuple(done), {"radius": r["radius"], "centre": list(centre)}


def _toward(edge: Line, forward: bool, contour: Circle) -> Point:
    """A point far along the edge, forwards or backwards: to tell the two roots on the contour."""
    t = edge.param(contour.center) + (1 if forward else -1) * 4 * contour.radius
    return edge.at(t)


def _plan_visibility(
    sec: Section, e: Ellipse, O1: Point, A1: Point, B1: Point, A: Proj, B: Proj, outline: Circle
) -> None:
    """The plan of the circle: visible above the equator (the level through O), which it touches
    on the outline at the two points of the equator's level on α."""
    d, ev = sec.d, sec.ev
    hO, hA, hB = (ev.fold.side(p) for p in (O1, A1, B1))
    top = A if hA > hB else B
    if (hA - hO) * (hB - hO) < 0:
        eq = d.intersect(level(d, ev, O1), ev.edge)
        try:
            E, F = level_points(d, ev, eq, outline, sec.symmetry, C.CONSTRUCTION)
        except (Tangent, NoIntersection):
            pass
        else:
            ellipse_arcs(d, e, E.plan, F.plan, top.plan, C.RESULT, C.HIDDEN)
            return
    d.draw(e, C.RESULT if max(hA, hB) > hO else C.HIDDEN)


def _elevation_visibility(
    sec: Section, plane: GivenPlane, O: Proj, outline: Circle, e: Ellipse, pts: list[Proj]
) -> None:
    """The elevation of the circle: visible in front of the frontal great circle (the plane
    X = X_O), which it touches on the outline where the frontal line of α in that plane meets it."""
    d, frame = sec.d, sec.frame
    fr = d.parallel(frame.ground_plan, O.plan, C.AXIS)  # the frontal plane through O, in the plan
    front = max(pts, key=lambda P: fr.side(P.plan))
    fl = frontal_line(d, frame, plane, fr)  # the frontal line of α in that plane
    try:
        roots = g.intersect_line_circle(fl, outline)
    except (Tangent, NoIntersection):
        d.draw(e, C.RESULT if fr.side(front.plan) > 0 else C.HIDDEN)
        return
    F1 = d.intersect(fl, outline, nearest_to=roots[0])
    F2 = d.intersect(fl, outline, nearest_to=roots[1])
    ellipse_arcs(d, e, F1, F2, front.elev, C.RESULT, C.HIDDEN)
