"""Constructions ``development-pyramid`` and ``development-cone``: a right pyramid (regular n-gon
base) or cone of revolution standing on H, cut by a frontal-projecting plane α, and the
development of the part below the cut. The steps, as a textbook lays them out:

1. the given data: the base in the plan (the polygon of n points on the circle of radius r, or
   the circle divided into n equal parts), the apex S at the height H, the edges (generators) in
   both views; α by its traces h_α and v_α;
2. α edge-on (v_α in the elevation for α ⊥ V, else α₁ in an auxiliary elevation with its fold
   x₁ ⊥ h_α, where the axis stays vertical) cuts edge i in i; the true lengths by revolution
   about the axis: the edge (generator) SA whose plan is parallel to that view's fold (the
   frontal one, in the elevation) shows in true length, and every other revolves onto it: the
   level through i meets SA in i₀, so |Ai₀| is the true length below the cut;
3. the section in the plan: i₀ recalled to the plan of SA, turned back about O′ onto the edge's
   plan: i′; in the elevation at the height of i;
4. the true shape of the section in an auxiliary view with its fold parallel to α's edge;
5. the development: a sector about a point S of radius |S″A″|; the pyramid's base sides stepped
   round it with the compass (their chords are the sides), the cone's base arcs carried round it
   with the paper strip (:func:`drafting.dg.developments.lay_off_arc`); on each radius the true
   length below the cut laid off from the base with the divider; the cut line through those
   points, the fold lines, a glue tab on the seam. The true lengths, and the cone's sector angle
   (with the protractor), are read on it.

Only drafting operations; this module never imports :mod:`constructions.developments.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.developments.common import (
    base_name,
    begin,
    edge_words,
    elevation_point,
    hidden_in_elevation,
    in_edge_view,
    place_alpha,
    place_solid,
    place_traces,
    right_of,
    section_classes,
    true_shape,
)
from constructions.developments.net import close_net
from drafting.core import geometry as g
from drafting.core.geometry import Line, Point
from drafting.dg.conics import french_curve
from drafting.dg.developments import lay_off_arc
from drafting.dg.monge import MongeFrame
from drafting.dg.sections import beside, elevation_of, recall_to_plan
from drafting.tools.instruments import EXACT, Pencil
from drafting.tools.logbook import sweep
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

#: the reading of the cone's sector: the angle from the first radius produced beyond S to the
#: seam's radius, θ − 180° (the result ``sector_deg`` is ``180 + sector_past``)
SECTOR_PAST = "sector_past"

WORDS = {
    "pyramid": (
        "Given: the right pyramid on the regular {n}-gon A′B′… inscribed in the circle of radius r about O′, its "
        "apex S at the height H; the plane α by its traces h_α and v_α.",
        "{edge} it cuts the edges in 1, 2, … {n}. True lengths by revolution about the axis: the edge SA ∥ that "
        "view's fold is in true length; the level through i meets it in i₀: |Ai₀| is edge i below the cut.",
        "The section in the plan: i₀ recalled to SA′, turned about O′ back onto the edge's plan: i′; i″ at the "
        "height of i.",
        "The true shape: a fold ∥ α's edge; i₂ on the recall line through i, at the plan's distance of i′ from "
        "the edge view's fold.",
        "The development: the sector about S of radius |SA|, the base sides stepped round it with the compass, "
        "on each radius the true length below the cut; the cut line, the folds, a glue tab; read the lengths.",
    ),
    "cone": (
        "Given: the cone of revolution on its base circle of radius r about O′, divided into {n} equal parts "
        "1′ … {n}′, its apex S at the height H; the plane α by its traces h_α and v_α.",
        "{edge} it cuts the generators; their true lengths by revolution onto the contour generator (the slant).",
        "The section in the plan: each revolved point recalled, turned about O′ onto its generator; its "
        "elevation at its height.",
        "The true shape: a fold ∥ α's edge; each point at its plan's distance from the edge view's fold.",
        "The development: a sector about S of radius the slant, the {n} base arcs carried round it with a paper "
        "strip, the true lengths on its radii; the cut line, a glue tab. θ = 180° + the angle from the first "
        "radius produced beyond S to the last.",
    ),
}


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT, solid: str = "pyramid"
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the five steps and the readings."""
    curved = solid == "cone"
    words = WORDS[solid]
    G, d = begin(values, frame, pencil)
    s = frame.scale
    n = G.n
    done: list[Step] = []

    # -- 1: the given data -------------------------------------------------------------------------
    traces = place_traces(d, frame, G)  # first: M″ at the ground line's end anchors step 1's number
    sol = place_solid(d, frame, G, curved, "S")
    S2 = sol.top
    S1 = sol.O.plan  # the apex's plan is the base centre's
    if not curved:
        for i in range(n):
            d.segment(sol.plan[i], sol.plan[(i + 1) % n], C.GIVEN)
    edges2, edges1 = [], []
    for i in range(n):
        edges2.append(d.ruler(sol.elev[i], S2, C.CONSTRUCTION))
        edges1.append(d.ruler(sol.plan[i], S1, C.CONSTRUCTION))
    alpha = place_alpha(d, frame, G, sol, traces)
    done.append(d.step(1, words[0].format(n=n)))

    # -- 2: α edge-on; the true lengths by revolution onto the edge parallel to that view -------
    ev = alpha.ev
    if ev.is_elevation:  # SA is frontal: its elevation is its true length
        A1, A2e, Se = sol.plan[0], sol.elev[0], S2
        edges_e = edges2
        along = sol.frontal
    else:  # the edge whose plan is parallel to the fold x₁: in true length in the auxiliary view
        Se = in_edge_view(d, frame, ev, S1, S2)
        d.mark(Se, "S₁", C.GIVEN)
        along = d.parallel(ev.view.fold_base, S1, C.CONSTRUCTION, draw=False)
        A1 = d.intersect(along, sol.circle, nearest_to=sol.plan[0], cls=C.CONSTRUCTION)
        A2e = in_edge_view(d, frame, ev, A1, frame.to_elev(d, A1, frame.ground_elev))
        edges_e = []
        for i in range(n):
            b = in_edge_view(d, frame, ev, sol.plan[i], sol.elev[i])
            edges_e.append(d.ruler(b, Se, C.AUXILIARY))
    true_line = d.ruler(A2e, Se, C.GIVEN if curved and ev.is_elevation else C.CONSTRUCTION)
    cuts_e, revolved = [], []
    for i in range(n):
        front = not hidden_in_elevation(sol, i)
        label = f"{i + 1}″" if front and not curved and ev.is_elevation else None
        if curved and i == 0 and not ev.is_elevation:
            label = "1₁"  # the first cut point in the auxiliary elevation
        Ke = d.intersect(edges_e[i], ev.edge, label=label, cls=C.RESULT if label else C.CONSTRUCTION)
        level = d.parallel(ev.fold, Ke, C.CONSTRUCTION, reach=A2e)
        on_true = ev.is_elevation and i == 0
        Re = Ke if on_true else d.intersect(level, true_line, label=None if curved else f"{i + 1}₀")
        cuts_e.append(Ke)
        revolved.append(Re)
    if curved and ev.is_elevation:  # the contour generators below the cut, the base, the section edge-on
        right = d.lay_off(sol.frontal, sol.O.plan, (sol.O.plan, sol.plan[0]), sign=-1.0)
        B2 = frame.to_elev(d, right, frame.ground_elev)
        other = d.ruler(B2, S2, C.GIVEN)
        KB = d.intersect(other, alpha.v)
        d.segment(A2e, B2, C.GIVEN)
        d.segment(cuts_e[0], KB, C.RESULT, "s″")  # the section s edge-on
    elif curved:  # the contour generators and the base in the elevation (the section comes in step 3)
        right = d.lay_off(sol.frontal, sol.O.plan, (sol.O.plan, sol.plan[0]), sign=-1.0)
        B2 = frame.to_elev(d, right, frame.ground_elev)
        d.segment(sol.elev[0], B2, C.GIVEN)
        d.ruler(sol.elev[0], S2, C.GIVEN)
        d.ruler(B2, S2, C.GIVEN)
    elif ev.is_elevation:
        low = min(cuts_e, key=lambda p: p.x)
        high = max(cuts_e, key=lambda p: p.x)
        d.segment(low, high, C.RESULT)
    done.append(d.step(2, words[1].format(n=n, edge=edge_words(alpha))))

    # -- 3: the section in the plan, by turning back about the axis, and in the elevation --------
    cuts1 = []
    for i in range(n):
        R1 = d.intersect(recall_to_plan(d, ev, revolved[i]), along)
        if ev.is_elevation and i == 0:
            K1 = R1
        else:
            back = d.compass(S1, (S1, R1), draw=False)
            K1 = d.intersect(back, edges1[i], nearest_to=sol.plan[i])
            d.arc_mark(back, K1)
        d.mark(K1, None if curved else f"{i + 1}′", C.RESULT)
        if not curved:
            d.segment(sol.plan[i], K1, C.GIVEN)
        cuts1.append(K1)
    if curved:  # the section s′, named at its point on generator 1 (a closed curve's label sits inside)
        french_curve(d, cuts1, C.RESULT, closed=True)
        d.mark(cuts1[0], "s′", C.RESULT)
    else:
        for i in range(n):
            d.segment(cuts1[i], cuts1[(i + 1) % n], C.RESULT)
    if ev.is_elevation:
        cuts2 = cuts_e
    else:  # the elevation from the plan and the height in the edge view
        cuts2 = []
        for i in range(n):
            front = not hidden_in_elevation(sol, i)
            name = str(i + 1) if front and not curved else None
            K2 = elevation_of(d, ev, cuts_e[i], cuts1[i], name, C.RESULT)
            cuts2.append(K2)
        kinds = section_classes(cuts1, sol.O.plan, True)
        if curved:
            french_curve(d, cuts2, closed=True, classes=kinds)
            d.mark(cuts2[0], "s″", C.RESULT)
        else:
            for i in range(n):
                d.segment(cuts2[i], cuts2[(i + 1) % n], kinds[i])
    if not curved:
        for i in range(n):
            d.segment(sol.elev[i], cuts2[i], C.GIVEN if not hidden_in_elevation(sol, i) else C.HIDDEN)
    done.append(d.step(3, words[2].format(n=n)))

    # -- 4: the true shape -------------------------------------------------------------------------
    names = [f"{i + 1}₂" if not curved or i == 0 else None for i in range(n)]  # a curve: its first point
    away = in_edge_view(d, frame, ev, sol.O.plan, sol.O.elev)
    shape = true_shape(d, frame, ev, cuts_e, cuts1, away, names)
    if curved:
        french_curve(d, shape, C.RESULT, closed=True)
    else:
        for i in range(n):
            d.segment(shape[i], shape[(i + 1) % n], C.RESULT)
    done.append(d.step(4, words[3].format(n=n)))

    # -- 5: the development --------------------------------------------------------------------------
    drawn = [*shape, *sol.plan, *cuts_e, *cuts2, alpha.V.elev, alpha.M.elev]
    x = right_of(frame, drawn)
    Sd = d.free(elevation_point(x, S2.y), label="S", cls=C.RESULT, draw=True)
    first = d.perpendicular(frame.ground_elev, Sd, C.CONSTRUCTION, draw=False)  # directed down
    D = [d.lay_off(first, Sd, (Se, A2e), label=base_name(0, curved), cls=C.RESULT)]
    sector = d.compass(Sd, (Se, A2e), draw=False)
    for i in range(n):
        a, b = sol.plan[i], sol.plan[(i + 1) % n]
        name = base_name((i + 1) % n, curved)
        if curved:
            D.append(lay_off_arc(d, sector, D[-1], sol.O.plan, a, b, label=name, cls=C.RESULT))
        else:
            side = Line(Sd, D[-1])
            chord = d.compass(D[-1], (a, b), draw=False)
            p = d.intersect(sector, chord, side_of=(side, beside(side, 1.0)), label=name, cls=C.RESULT)
            d.arc_mark(chord, p)
            D.append(p)
    h0, h1 = g.heading(Sd, D[0]), g.heading(Sd, D[n])
    E: list[Point] = []
    radii: list[Line] = []
    for i in range(n + 1):
        radius = d.ruler(D[i], Sd, C.CONSTRUCTION)
        radii.append(radius)
        j = i % n
        E.append(
            d.lay_off(radius, D[i], (A2e, revolved[j]), label=None if curved else str(j + 1), cls=C.RESULT)
        )
        if 0 < i < n:
            d.segment(D[i], E[i], C.CONSTRUCTION if curved else C.FOLD)
    if not curved:
        d.arc(sector, h0, sweep(h0, h1) % 360.0, C.CONSTRUCTION)
    net = close_net(d, D, E, (sol.O.plan, sol.plan[0]) if curved else sol.plan, shape, curved, Sd, drawn, x)
    if curved:  # the sector's arc, span by span: a fold where a tab is glued on
        for i in range(n):
            a0 = g.heading(Sd, D[i])
            span = sweep(a0, g.heading(Sd, D[i + 1])) % 360.0
            d.arc(sector, a0, span if span > 0 else 360.0, net.bottom[i])
        french_curve(d, E, classes=net.top)
    else:
        for i in range(n):
            d.segment(D[i], D[i + 1], net.bottom[i])
            d.segment(E[i], E[i + 1], net.top[i])
    for i in range(n):
        d.read_length(f"l{i + 1}", D[i], E[i], s)
    d.read_length("slant" if curved else "edge", Sd, D[0], s)
    if curved:
        # the protractor reads at most 180°, and the sector may be wider: the radius S1 produced
        # beyond S at the slant, the angle read from it counter-clockwise (the sense the arcs were
        # carried in) to the seam's radius S1: θ − 180° (negative for a sector under 180°)
        past = d.lay_off(radii[0], Sd, (Se, A2e))
        d.segment(Sd, past, C.CONSTRUCTION)
        d.read_angle(SECTOR_PAST, Sd, past, D[n], arc_mm=8.0, label="θ − 180°")
    done.append(d.step(5, words[4].format(n=n)))
    out: dict[str, Any] = {k: v.value for k, v in readings(done).items()}
    if curved:
        out["sector_deg"] = 180.0 + out[SECTOR_PAST]  # as Result("sector_deg", formula=…) states it
    return tuple(done), out


def draft_pyramid(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """``development-pyramid``'s draft."""
    return draft(values, frame, pencil, "pyramid")


def draft_cone(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """``development-cone``'s draft."""
    return draft(values, frame, pencil, "cone")
