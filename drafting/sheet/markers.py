"""The circled step numbers of a plate: each beside what its step drew, with a short leader
only when it cannot stand right at it (:func:`step_markers`, :func:`marker_leader`).

A step number may stand by any point of the element its step is known by: a point's own, a
line's or a curve's every few millimetres along it (:func:`element_anchors`), so that it finds
room next to what it numbers and needs no leader at all where there is room. The layout places
the step numbers again together with the labels (:func:`marker_requests`, :func:`placed_markers`,
:func:`drafting.render.scene.layout_plate`), one search for both.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING

from drafting.core.geometry import Point, Shape
from drafting.sheet import (
    Rect,
)
from drafting.sheet.labels import BESIDE, LabelRequest, Obstacles, PlacedLabel
from drafting.sheet.plate import StepMarker

if TYPE_CHECKING:
    from drafting.sheet.places import Places
from drafting.tools.steps import Step

Seg2 = tuple[tuple[float, float], tuple[float, float]]
#: a step number's leader leaves this much (mm) between itself and its circle and its element
MARKER_LEADER_GAP = 0.5
#: cap height (mm) of "88", whose box holds a step number's circle
MARKER_H = 6.0
#: mm between two points of a line or curve a step number may stand by, and how many at most
ANCHOR_STEP = 6.0
MAX_ANCHORS = 12
#: of each other element of the step, at most this many
OTHER_ANCHORS = 3
#: and of all of them at most this many
MAX_REST = 36
#: the id prefix of a step number's request among the labels
PREFIX = "step-"


def element_anchors(shape: Shape, area: Rect, most: int = MAX_ANCHORS) -> tuple[tuple[float, float], ...]:
    """The points of an element a step number may stand by: a point's own; along a line or a
    curve (clipped to ``area``) every :data:`ANCHOR_STEP` mm (at most :data:`MAX_ANCHORS`, evenly
    spread), its middle first, then outwards, so that a tie goes to the middle."""
    from drafting.sheet.labels import shape_coords

    if isinstance(shape, Point):
        return ((shape.x, shape.y),)
    chains = shape_coords(shape, area)
    pts: list[tuple[float, float]] = []
    for pl in chains:
        for (ax, ay), (bx, by) in itertools.pairwise(pl):
            n = max(1, math.ceil(math.hypot(bx - ax, by - ay) / (ANCHOR_STEP / 4)))
            pts += [(ax + (bx - ax) * k / n, ay + (by - ay) * k / n) for k in range(n)]
        if pl:
            pts.append(pl[-1])
    if not pts:
        return ()
    # resampled at ANCHOR_STEP along the chain
    out = [pts[0]]
    run = 0.0
    for p, q in itertools.pairwise(pts):
        run += math.dist(p, q)
        if run >= ANCHOR_STEP:
            out.append(q)
            run = 0.0
    if len(out) > most:
        out = [
            out[round(k * (len(out) - 1) / (most - 1))] if most > 1 else out[len(out) // 2]
            for k in range(most)
        ]
    mid = (len(out) - 1) / 2
    order = sorted(range(len(out)), key=lambda k: (abs(k - mid), k))
    return tuple(dict.fromkeys((round(out[k][0], 3), round(out[k][1], 3)) for k in order))


def step_markers(
    steps: Sequence[Step],
    anchor_labels: dict[int, str],
    area: Rect,
) -> tuple[StepMarker, ...]:
    """Circled step numbers for the element each step is known by (``anchor_labels``: step →
    label), each with the points it may stand by (:attr:`StepMarker.anchors`: that element's,
    then the rest of its step's drawing, inside ``area``). They stand at their element's first
    point until the layout places them, together with the labels
    (:func:`drafting.render.scene.layout_plate`, :func:`place_together`)."""
    out = []
    for s in steps:
        want = anchor_labels.get(s.number)
        for e in s.elements:
            if want is not None and e.label == want:
                anchors = element_anchors(e.shape, area)
                if not anchors:
                    from drafting.sheet.layout import shape_points

                    pts = shape_points(e.shape)
                    if not pts:
                        continue
                    anchors = ((sum(p[0] for p in pts) / len(pts), sum(p[1] for p in pts) / len(pts)),)
                # then anywhere on the rest of what the step drew: a step number stands
                # beside its step's drawing rather than at the end of a long leader
                rest = [
                    a for o in s.elements if o is not e for a in element_anchors(o.shape, area, OTHER_ANCHORS)
                ]
                rest = [a for a in dict.fromkeys(rest) if a not in anchors]
                if len(rest) > MAX_REST:
                    rest = [rest[round(k * (len(rest) - 1) / (MAX_REST - 1))] for k in range(MAX_REST)]
                every = (*anchors, *rest)
                x, y = anchors[0]
                out.append(StepMarker(s.number, x, y, None, (x, y), every, len(anchors)))
                break
    return tuple(out)


def marker_requests(markers: Iterable[StepMarker], height: float = MARKER_H) -> list[LabelRequest]:
    """The step numbers as requests for the label search: "88" (its box holds the circle) by
    any of the points each may stand by."""
    out = []
    for mk in markers:
        pts = mk.anchors or ((mk.anchor,) if mk.anchor is not None else ((mk.x, mk.y),))
        anchors = tuple((x, y, 0.0, 0.0) for x, y in pts)
        own = mk.own or len(anchors)
        out.append(LabelRequest(f"{PREFIX}{mk.step}", "88", "point", anchors, height, circled=True, own=own))
    return out


def place_together(
    requests: Sequence[LabelRequest],
    markers: Sequence[StepMarker],
    lines: Iterable[Sequence[tuple[float, float]]],
    keep_out: Sequence[Rect],
    frame: Rect,
    height: float = MARKER_H,
    base: Obstacles | None = None,
    resume: list[Callable[[], tuple[list[PlacedLabel], tuple[StepMarker, ...]]]] | None = None,
    places: Places | None = None,
) -> tuple[list[PlacedLabel], tuple[StepMarker, ...]]:
    """Labels and step numbers placed by one search (:func:`drafting.sheet.placer.place`) among
    the line work ``lines`` (and ``base``'s, when given: a view's line work shared by several
    layouts, :class:`drafting.sheet.layered.Layered`), clear of ``keep_out``, inside ``frame``:
    (the labels, the step numbers). A step number with nowhere to stand
    (:attr:`StepMarker.anchors` empty) stays put and is kept clear of. ``resume`` (a quick
    search, resumed on demand), ``places``: as :func:`drafting.sheet.placer.place`'s."""
    from drafting.sheet.layered import Layered
    from drafting.sheet.placer import place

    movable = [mk for mk in markers if mk.anchors]
    fixed = [mk for mk in markers if not mk.anchors]
    r = height / 2
    keep = [*keep_out, *(Rect(mk.x - r - 2.0, mk.y - r - 2.0, 2 * r + 4.0, 2 * r + 4.0) for mk in fixed)]
    own = [*lines, *(list(mk.leader) for mk in fixed if mk.leader)]
    obstacles = Obstacles(own, keep) if base is None else Layered(base, own, keep)
    mreqs = marker_requests(movable, height)
    lead = marker_lead(r)
    hold: list[Callable[[], list[PlacedLabel]]] | None = [] if resume is not None else None
    placed = place(
        [*requests, *mreqs],
        obstacles,
        frame,
        fixed_leaders=[mk.leader for mk in fixed if mk.leader],
        leader_fns={q.id: lead for q in mreqs},
        resume=hold,
        places=places,
    )

    def split(got: list[PlacedLabel]) -> tuple[list[PlacedLabel], tuple[StepMarker, ...]]:
        labels = [p for p in got if not p.id.startswith(PREFIX)]
        return labels, placed_markers(got, markers, height)

    if resume is not None and hold:
        go_on = hold[0]
        resume.append(lambda: split(go_on()))
    return split(placed)


def marker_lead(r: float) -> Callable[[float, float, tuple[float, float, float, float], float], Seg2 | None]:
    """The leader function of a step number of radius ``r`` for the label search."""

    def lead(ax: float, ay: float, b: tuple[float, float, float, float], d: float) -> Seg2 | None:
        return marker_leader((b[0] + b[2]) / 2, (b[1] + b[3]) / 2, ax, ay, r)

    return lead


def placed_markers(
    placed: Iterable[PlacedLabel], markers: Sequence[StepMarker], height: float = MARKER_H
) -> tuple[StepMarker, ...]:
    """The step numbers where the search put them (``placed``: its results for
    :func:`marker_requests` of ``markers``), sorted by step; a step number the search did not
    place keeps its place."""
    by_step = {mk.step: mk for mk in markers}
    out = dict(by_step)
    for p in placed:
        if not p.id.startswith(PREFIX):
            continue
        step = int(p.id[len(PREFIX) :])
        at = p.anchor if p.anchor is not None else (p.x, p.y)
        out[step] = StepMarker(
            step,
            p.x,
            p.y,
            marker_leader(p.x, p.y, *at, height / 2),
            at,
            by_step[step].anchors,
            by_step[step].own,
        )
    return tuple(out[k] for k in sorted(out))


def marker_leader(
    cx: float, cy: float, ax: float, ay: float, r: float
) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """The leader of a step number circled at (cx, cy) with radius ``r`` to its element's anchor
    (ax, ay): from just outside the circle to just short of the anchor; ``None`` when the circle
    stands within :data:`BESIDE` mm of it (it plainly numbers what it touches)."""
    dx, dy = ax - cx, ay - cy
    d = math.hypot(dx, dy)
    if d - r < BESIDE:
        return None
    ux, uy = dx / d, dy / d
    a, b = r + MARKER_LEADER_GAP, d - MARKER_LEADER_GAP
    return (round(cx + a * ux, 3), round(cy + a * uy, 3)), (round(cx + b * ux, 3), round(cy + b * uy, 3))
