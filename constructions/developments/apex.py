"""Constructions ``development-pyramid`` and ``development-cone``: a right pyramid (regular n-gon
base) or cone of revolution standing on H, cut by a frontal-projecting plane α, and the
development of the part below the cut. The steps, as a textbook lays them out:

1. the given data: the base in the plan (the polygon of n points on the circle of radius r, or
   the circle divided into n equal parts), the apex S at the height H, the edges (generators) in
   both views; α by its traces h_α and v_α;
2. the true lengths by revolution about the axis: the edge (generator) SA through the base point
   A on the frontal line through O′ is frontal, so S″A″ is its true length, and every other edge
   (generator) revolves onto it; v_α cuts edge i in i″, and the horizontal through i″ meets S″A″
   in i₀″, so |A″i₀″| is the true length below the cut;
3. the section in the plan: i₀″ recalled to the frontal line in i₀′, turned back about O′ onto
   the edge's plan: i′;
4. the true shape of the section in an auxiliary view with its fold V/1 parallel to v_α;
5. the development: a sector about a point S of radius |S″A″|; the pyramid's base sides stepped
   round it with the compass (their chords are the sides), the cone's base arcs carried round it
   with the paper strip (:func:`drafting.developments.lay_off_arc`); on each radius the true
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
    elevation_point,
    hidden_in_elevation,
    place_alpha,
    place_solid,
    right_of,
    true_shape,
)
from drafting import geometry as g
from drafting.conics import french_curve
from drafting.developments import glue_tab, lay_off_arc
from drafting.geometry import Line, Point
from drafting.instruments import EXACT, Pencil
from drafting.logbook import sweep
from drafting.monge import MongeFrame, Proj
from drafting.sections import beside
from drafting.steps import LineClass, Step, readings

C = LineClass

WORDS = {
    "pyramid": (
        "Given: the right pyramid on the regular {n}-gon A′B′… inscribed in the circle of radius r about O′, its "
        "apex S at the height H; the plane α ⊥ V by its traces h_α and v_α.",
        "True lengths by revolution about the axis: SA is frontal, S″A″ its true length, and every lateral edge "
        "revolves onto it. v_α cuts the edges in 1″ … {n}″; the horizontal through i″ meets S″A″ in i₀″: "
        "|A″i₀″| is edge i's true length below the cut.",
        "The section in the plan: i₀″ recalled to the frontal line through O′ in i₀′, turned back about O′ onto "
        "the edge's plan in i′.",
        "The true shape of the section: an auxiliary view with its fold V/1 ∥ v_α; i₁ on the recall line through "
        "i″, at the depth of i′ (from the plan) beyond the fold.",
        "The development: the sector about S of radius |S″A″|; the base sides stepped round it with the compass; "
        "on each radius the true length below the cut laid off with the divider. The cut line 1 2 … 1, the edges "
        "as fold lines, a glue tab on the seam; the true lengths read with the scale.",
    ),
    "cone": (
        "Given: the cone of revolution on its base circle of radius r about O′, divided into {n} equal parts "
        "1′ … {n}′, its apex S at the height H; the plane α ⊥ V by its traces h_α and v_α.",
        "True lengths by revolution about the axis: the contour generator S1 is frontal, S″1″ its true length "
        "(the slant), and every generator revolves onto it; the horizontal through each cut point on v_α meets "
        "S″1″ where the generator's true length below the cut ends.",
        "The section in the plan (an ellipse): each revolved cut point recalled to the frontal line through O′, "
        "turned back about O′ onto its generator's plan.",
        "The true shape of the section (an ellipse): an auxiliary view with its fold V/1 ∥ v_α; each point on the "
        "recall line through its elevation, at the depth of its plan beyond the fold.",
        "The development: the sector about S of radius the slant; the base circle's {n} arcs carried round it "
        "with a paper strip; on each radius the generator's true length below the cut laid off with the divider. "
        "The cut line, a glue tab on the seam; the true lengths with the scale, the sector's angle with the "
        "protractor.",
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
    alpha = place_alpha(d, frame, G)
    done.append(d.step(1, words[0].format(n=n)))

    # -- 2: the true lengths by revolution onto the frontal edge SA ---------------------------------
    A2 = sol.elev[0]
    true_line = d.ruler(A2, S2, C.GIVEN if curved else C.CONSTRUCTION)
    cuts2, revolved = [], []
    for i in range(n):
        front = not hidden_in_elevation(sol, i)
        K2 = d.intersect(
            edges2[i], alpha.v, label=f"{i + 1}″" if front and not curved else None, cls=C.RESULT
        )
        if not curved:
            d.segment(sol.elev[i], K2, C.GIVEN if front else C.HIDDEN)
        level = d.parallel(frame.ground_elev, K2, C.CONSTRUCTION, reach=A2)
        R2 = K2 if i == 0 else d.intersect(level, true_line, label=None if curved else f"{i + 1}₀″")
        cuts2.append(K2)
        revolved.append(R2)
    if curved:  # the contour generators below the cut, the base, the section edge-on
        right = d.lay_off(sol.frontal, sol.O.plan, (sol.O.plan, sol.plan[0]), sign=-1.0)
        B2 = frame.to_elev(d, right, frame.ground_elev)
        other = d.ruler(B2, S2, C.GIVEN)
        KB = d.intersect(other, alpha.v)
        d.segment(A2, B2, C.GIVEN)
        d.segment(cuts2[0], KB, C.RESULT)
    else:
        low = min(cuts2, key=lambda p: p.x)
        high = max(cuts2, key=lambda p: p.x)
        d.segment(low, high, C.RESULT)
    done.append(d.step(2, words[1].format(n=n)))

    # -- 3: the section in the plan, by turning back about the axis -------------------------------
    cuts1 = []
    for i in range(n):
        R1 = frame.to_plan(d, revolved[i], sol.frontal)
        if i == 0:
            K1 = R1
        else:
            back = d.compass(S1, (S1, R1), draw=False)
            K1 = d.intersect(back, edges1[i], nearest_to=sol.plan[i])
            d.arc_mark(back, K1)
        d.mark(K1, None if curved else f"{i + 1}′", C.RESULT)
        if not curved:
            d.segment(sol.plan[i], K1, C.GIVEN)
        cuts1.append(K1)
    if curved:
        french_curve(d, cuts1, C.RESULT, closed=True)
    else:
        for i in range(n):
            d.segment(cuts1[i], cuts1[(i + 1) % n], C.RESULT)
    cuts = [Proj(p1, p2) for p1, p2 in zip(cuts1, cuts2, strict=True)]
    done.append(d.step(3, words[2].format(n=n)))

    # -- 4: the true shape -------------------------------------------------------------------------
    names = [None if curved else f"{i + 1}₁" for i in range(n)]
    shape = true_shape(d, frame, alpha, cuts, sol.O.elev, names)
    if curved:
        french_curve(d, shape, C.RESULT, closed=True)
    else:
        for i in range(n):
            d.segment(shape[i], shape[(i + 1) % n], C.RESULT)
    done.append(d.step(4, words[3].format(n=n)))

    # -- 5: the development --------------------------------------------------------------------------
    x = right_of([*shape, *sol.plan, *cuts2, alpha.V.elev, alpha.M.elev])
    Sd = d.free(elevation_point(x, S2.y), label="S", cls=C.RESULT, draw=True)
    first = d.perpendicular(frame.ground_elev, Sd, C.CONSTRUCTION, draw=False)  # directed down
    D = [d.lay_off(first, Sd, (S2, A2), label=base_name(0, curved), cls=C.RESULT)]
    sector = d.compass(Sd, (S2, A2), draw=False)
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
    turn = sweep(h0, h1) % 360.0 if curved else 0.0
    E: list[Point] = []
    for i in range(n + 1):
        radius = d.ruler(D[i], Sd, C.CONSTRUCTION)
        j = i % n
        E.append(
            d.lay_off(radius, D[i], (A2, revolved[j]), label=None if curved else str(j + 1), cls=C.RESULT)
        )
        seam = i in (0, n)
        d.segment(D[i], E[i], C.RESULT if seam else (C.CONSTRUCTION if curved else C.FOLD))
    if curved:
        d.arc(sector, h0, turn if turn > 0 else 360.0, C.RESULT)
        french_curve(d, E, C.RESULT)
    else:
        d.arc(sector, h0, sweep(h0, h1) % 360.0, C.CONSTRUCTION)
        for i in range(n):
            d.segment(D[i], D[i + 1], C.RESULT)
            d.segment(E[i], E[i + 1], C.RESULT)
    glue_tab(d, D[n], E[n], D[n - 1])
    for i in range(n):
        d.read_length(f"l{i + 1}", D[i], E[i], s)
    d.read_length("slant" if curved else "edge", Sd, D[0], s)
    result: dict[str, Any] = {}
    if curved:
        # the protractor reads the sector's angle from S1 counter-clockwise to S1 again: over 180°
        # it is read as the full turn less the angle on the other side
        result["sector_deg"] = d.read_angle("sector_deg", Sd, D[0], D[n], arc_mm=12.0, label="θ") % 360.0
    done.append(d.step(5, words[4].format(n=n)))
    out = {k: v.value for k, v in readings(done).items()}
    out.update(result)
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
