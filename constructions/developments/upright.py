"""Constructions ``development-prism`` and ``development-cylinder``: a right prism (regular
n-gon base) or cylinder of revolution standing on H, cut by a frontal-projecting plane α, and the
development of the part below the cut. The steps, as a textbook lays them out:

1. the given data: the base in the plan (the circle divided into n equal parts, or the polygon
   of its n points), the solid's elevation, α by its traces h_α and v_α;
2. the section: α edge-on (v_α in the elevation for α ⊥ V, else α₁ in an auxiliary elevation
   with its fold x₁ ⊥ h_α) cuts the edges (generators) in 1, 2, … n, recalled to the elevation
   at their heights; the vertical edges are frontal, so the elevation shows their parts below
   the cut in true length; the section's plan is the base;
3. the true shape of the section in an auxiliary view with its fold parallel to α's edge: each
   point i₂ on the recall line through its edge-view point, at its distance from the edge view's
   fold in the plan beyond the new fold;
4. the development: the stretch-out line is the ground line produced; the base's sides laid off
   on it with the divider (prism), or the base circle's arcs carried with the paper strip
   (cylinder, :func:`drafting.dg.developments.lay_off_arc`); at each point the edge (generator)
   erected, the cut point's height carried across from the elevation by a parallel to the
   ground line; the cut line through them, the fold lines, a glue tab on the seam. The true
   lengths and the development's length are read on it with the scale.

Only drafting operations; this module never imports :mod:`constructions.developments.analytic`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.developments.common import (
    Plane,
    Solid,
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
from drafting.core.geometry import Point
from drafting.dg.conics import french_curve
from drafting.dg.developments import lay_off_arc
from drafting.dg.monge import MongeFrame, Proj
from drafting.dg.sections import elevation_of, to_edge
from drafting.tools.instruments import EXACT, Drafter, Pencil
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

WORDS = {
    "prism": (
        "Given: the right prism on its base, the regular {n}-gon A′B′… inscribed in the circle of radius r about "
        "O′, its edges of height H; the plane α by its traces h_α and v_α.",
        "{edge} it cuts the edges in 1, 2, … {n}, recalled to the elevation; the edges are frontal: their parts "
        "below the cut are in true length there.",
        "The true shape: a fold ∥ α's edge; i₂ on the recall line through i, at the plan's distance of i′ from "
        "the edge view's fold.",
        "The development: on the ground line produced the sides AB, BC, … with the divider, at each point the "
        "edge up to its cut height from the elevation; the cut line, the folds, a glue tab; read the lengths.",
    ),
    "cylinder": (
        "Given: the cylinder of revolution on its base circle of radius r about O′, divided into {n} equal parts "
        "1′ … {n}′, its generators of height H; the plane α by its traces h_α and v_α.",
        "{edge} it cuts the generators, recalled to the elevation; they are frontal: their parts below the cut "
        "are in true length there.",
        "The true shape: a fold ∥ α's edge; each point on its recall line at its plan's distance from the edge "
        "view's fold.",
        "The development: on the ground line produced the {n} base arcs carried with a paper strip, at each point "
        "the generator up to its cut height from the elevation; the cut line, a glue tab; read the lengths.",
    ),
}


def _section(
    d: Drafter, frame: MongeFrame, sol: Solid, alpha: Plane, curved: bool
) -> tuple[list[Proj], list[Point]]:
    """The cut points of the edges (generators): in the edge view on α's edge, then in the
    elevation on the edge's recall line at that height; their plans are the base points. Draws
    the edges below the cut (hidden behind the solid) and, thin, above. Returns the cut points
    (plan, elevation) and their edge-view points."""
    ev = alpha.ev
    cuts, edge_points = [], []
    T1 = in_edge_view(d, frame, ev, sol.O.plan, sol.top)
    top_level = d.parallel(ev.fold, T1, C.CONSTRUCTION, draw=False)
    top_elev = d.parallel(frame.ground_elev, sol.top, C.CONSTRUCTION, draw=False)
    for i, (p1, p2) in enumerate(zip(sol.plan, sol.elev, strict=True)):
        front = not hidden_in_elevation(sol, i)
        label = f"{i + 1}″" if front and not curved else None
        if ev.is_elevation:
            edge = frame.recall(d, p1)
            K1 = K2 = d.intersect(edge, alpha.v, label=label, cls=C.RESULT)
        else:
            b1 = to_edge(d, ev, Proj(p1, p2))
            edge = d.perpendicular(ev.fold, b1, C.AUXILIARY, draw=False)  # the vertical edge, in the aux view
            K1 = d.intersect(edge, ev.edge, cls=C.CONSTRUCTION)
            d.segment(b1, K1, C.AUXILIARY)
            K2 = elevation_of(d, ev, K1, p1, None, C.RESULT)
            if label:
                d.mark(K2, label, C.RESULT)
        top = d.intersect(edge, top_level)
        d.segment(K1, top, C.CONSTRUCTION)
        if not ev.is_elevation:
            d.segment(K2, d.intersect(frame.recall(d, p1), top_elev), C.CONSTRUCTION)
        below = C.GIVEN if front else C.HIDDEN
        d.segment(p2, K2, C.CONSTRUCTION if curved else below)
        cuts.append(Proj(p1, K2))
        edge_points.append(K1)
    return cuts, edge_points


def _contour(d: Drafter, frame: MongeFrame, sol: Solid, alpha: Plane, cuts: list[Proj]) -> None:
    """A cylinder's elevation: the base on the ground line between its contour generators, and
    those up to the cut (wide); the section edge-on on v_α, or its ellipse through the cut
    points, dashed behind the frontal plane through the axis."""
    left = d.lay_off(sol.frontal, sol.O.plan, (sol.O.plan, sol.plan[0]), sign=1.0)
    right = d.lay_off(sol.frontal, sol.O.plan, (sol.O.plan, sol.plan[0]), sign=-1.0)
    ends = []
    for p in (left, right):
        gen = frame.recall(d, p)
        foot = d.intersect(gen, frame.ground_elev)
        K2 = d.intersect(gen, alpha.v) if alpha.ev.is_elevation else None
        ends.append((foot, K2))
    d.segment(ends[0][0], ends[1][0], C.GIVEN)
    if alpha.ev.is_elevation:
        for foot, K2 in ends:
            assert K2 is not None
            d.segment(foot, K2, C.GIVEN)
        assert ends[0][1] is not None and ends[1][1] is not None
        d.segment(ends[0][1], ends[1][1], C.RESULT, "s″")  # the section s edge-on
        return
    n = len(cuts)
    tops = (cuts[0].elev, cuts[n // 2].elev if n % 2 == 0 else None)  # the contour parts' cut points
    top_level = d.parallel(frame.ground_elev, sol.top, draw=False)
    for p, (foot, _), top in zip((left, right), ends, tops, strict=True):
        d.segment(foot, top if top is not None else d.intersect(frame.recall(d, p), top_level), C.GIVEN)
    pts = [K.elev for K in cuts]
    french_curve(d, pts, closed=True, classes=section_classes([K.plan for K in cuts], sol.O.plan, True))
    d.mark(pts[0], "s″", C.RESULT)  # the section s″, named at its point on generator 1


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT, solid: str = "prism"
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """The construction protocol's ``draft``: the four steps and the readings."""
    curved = solid == "cylinder"
    words = WORDS[solid]
    G, d = begin(values, frame, pencil)
    s = frame.scale
    n = G.n
    done: list[Step] = []

    # -- 1: the given data -------------------------------------------------------------------------
    traces = place_traces(d, frame, G)  # first: M″ at the ground line's end anchors step 1's number
    sol = place_solid(d, frame, G, curved, "T")
    if not curved:
        for i in range(n):
            d.segment(sol.plan[i], sol.plan[(i + 1) % n], C.GIVEN)
    alpha = place_alpha(d, frame, G, sol, traces)
    done.append(d.step(1, words[0].format(n=n)))

    # -- 2: the section in the edge view and the elevation; the edges below it in true length ---
    cuts, edge_points = _section(d, frame, sol, alpha, curved)
    if curved:
        _contour(d, frame, sol, alpha, cuts)
    elif alpha.ev.is_elevation:
        low = min(cuts, key=lambda K: K.elev.x)
        high = max(cuts, key=lambda K: K.elev.x)
        d.segment(low.elev, high.elev, C.RESULT)
    else:
        kinds = section_classes([K.plan for K in cuts], sol.O.plan, True)
        for i in range(n):
            d.segment(cuts[i].elev, cuts[(i + 1) % n].elev, kinds[i])
    if not curved:
        for i in range(n):  # the section's plan: the base polygon, its vertices the cut points
            d.mark(sol.plan[i], None, C.RESULT)
    done.append(d.step(2, words[1].format(n=n, edge=edge_words(alpha))))

    # -- 3: the true shape in an auxiliary view ∥ α's edge ----------------------------------------
    names = [f"{i + 1}₂" if not curved or i == 0 else None for i in range(n)]  # a curve: its first point
    away = in_edge_view(d, frame, alpha.ev, sol.O.plan, sol.O.elev)
    shape = true_shape(d, frame, alpha.ev, edge_points, [K.plan for K in cuts], away, names)
    if curved:
        french_curve(d, shape, C.RESULT, closed=True)
    else:
        for i in range(n):
            d.segment(shape[i], shape[(i + 1) % n], C.RESULT)
    done.append(d.step(3, words[2].format(n=n)))

    # -- 4: the development --------------------------------------------------------------------------
    ground = frame.ground_elev
    drawn = [*shape, *sol.plan, *edge_points, *(K.elev for K in cuts), alpha.V.elev, alpha.M.elev]
    x = right_of(frame, drawn)
    D = [
        d.free(
            elevation_point(x, ground.p.y),
            on=ground,
            label="A" if not curved else "1",
            cls=C.RESULT,
            draw=True,
        )
    ]
    for i in range(n):
        a, b = sol.plan[i], sol.plan[(i + 1) % n]
        name = base_name((i + 1) % n, curved)
        if curved:
            D.append(lay_off_arc(d, ground, D[-1], sol.O.plan, a, b, label=name, cls=C.RESULT))
        else:
            D.append(d.divider(a, b, ground, D[-1], label=name, cls=C.RESULT))
    E: list[Point] = []
    for i in range(n + 1):
        K = cuts[i % n]
        up = d.perpendicular(ground, D[i], C.CONSTRUCTION, draw=False)
        across = d.parallel(ground, K.elev, C.CONSTRUCTION)
        label = None if curved else str(i % n + 1)
        E.append(d.intersect(up, across, label=label, cls=C.RESULT))
        if 0 < i < n:
            d.segment(D[i], E[i], C.CONSTRUCTION if curved else C.FOLD)
    net = close_net(d, D, E, (sol.O.plan, sol.plan[0]) if curved else sol.plan, shape, curved, None, drawn, x)
    for i in range(n):
        d.segment(D[i], D[i + 1], net.bottom[i])
    if curved:
        french_curve(d, E, classes=net.top)
    else:
        for i in range(n):
            d.segment(E[i], E[i + 1], net.top[i])
    for i in range(n):
        d.read_length(f"l{i + 1}", D[i], E[i], s)
    d.read_length("width" if curved else "perimeter", D[0], D[n], s)
    done.append(d.step(4, words[3].format(n=n)))
    return tuple(done), {k: v.value for k, v in readings(done).items()}


def draft_prism(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """``development-prism``'s draft."""
    return draft(values, frame, pencil, "prism")


def draft_cylinder(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, Any]]:
    """``development-cylinder``'s draft."""
    return draft(values, frame, pencil, "cylinder")
