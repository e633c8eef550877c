"""The detail views of a plate laid out: which labels and step numbers move into each detail,
where they stand there, and what the view keeps clear of (:func:`plan_details`).

A labelled point inside a detail's region is labelled in the detail, not on the view; so is the
step number of an element there. The detail's labels are placed by the same search as the
view's (:func:`drafting.sheet.placer.place`) among the detail's own line work (the view's enlarged,
:func:`drafting.sheet.details.enlarge`) and inside its circle; on the view the region keeps only its
mark, a thin circle and its letter, which is placed like a label.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

from drafting.core.geometry import Point
from drafting.core.record import record, replace
from drafting.sheet import Rect
from drafting.sheet.details import MAX_DETAILS, Detail, enlarge, find_details
from drafting.sheet.labels import POINT_MARK, LabelRequest, Obstacles, PlacedLabel, circle_label, point_label
from drafting.sheet.plate import Plate, StepMarker
from drafting.tools.steps import Element

#: cap height (mm) of a step number's circle box, as :func:`drafting.sheet.markers.step_markers` sets it
MARKER_H = 6.0
#: the longest leader (mm) of a step number in a detail
MARKER_LEAD = 10.0
#: mm a label box keeps inside a detail's circle
INSIDE = 0.8
#: the details' letters, in order
LETTERS = "ABCDEFGH"


@record
class DetailPlan:
    """One detail laid out: the detail, its labels and step numbers (sheet mm, in the detail),
    its line work by element id (polylines and points, sheet mm)."""

    detail: Detail
    labels: tuple[PlacedLabel, ...]
    markers: tuple[StepMarker, ...]
    lines: tuple[
        tuple[str, tuple[tuple[tuple[float, float], ...], ...], tuple[tuple[float, float], ...]], ...
    ]

    def frame_polyline(self, n: int = 180) -> list[tuple[float, float]]:
        (cx, cy), R = self.detail.centre, self.detail.radius
        return [
            (cx + R * math.cos(2 * math.pi * i / n), cy + R * math.sin(2 * math.pi * i / n))
            for i in range(n + 1)
        ]


@record
class Planned:
    """What :func:`plan_details` hands back to the layout."""

    plans: tuple[DetailPlan, ...]
    requests: tuple[LabelRequest, ...]  #: the view's label requests (the detail marks' letters too)
    markers: tuple[StepMarker, ...]  #: the view's step numbers
    keep_out: tuple[Rect, ...]  #: the details' room, for the view's labels
    lines: tuple[tuple[tuple[float, float], ...], ...]  #: the marks' circles on the view


def _anchor(mk: StepMarker) -> tuple[float, float] | None:
    if mk.anchor is not None:
        return mk.anchor
    if mk.leader is not None:
        return mk.leader[1]
    return None


def plan_details(
    plate: Plate,
    elements: Sequence[Element],
    requests: Sequence[LabelRequest],
    polylines: Sequence[Sequence[tuple[float, float]]],
    keep_out: Sequence[Rect],
    most: int = MAX_DETAILS,
    needs: Mapping[str, float] | None = None,
) -> Planned:
    """The plate's details (:func:`drafting.sheet.details.find_details`, ``most`` of them at most,
    the crowds of ``needs`` first) and what moves into them; a detail that takes no label and no
    step number (its enlarged line work leaves none of them room) is not drawn, and the letters
    run on without it."""
    from drafting.sheet.markers import marker_lead, marker_leader
    from drafting.sheet.placer import place

    markers = tuple(plate.step_numbers)
    if plate.details == "none" or plate.figure is not None:
        return Planned((), tuple(requests), markers, (), ())
    points = [(e.label, e.shape.x, e.shape.y) for e in elements if e.label and isinstance(e.shape, Point)]
    points += [(f"step {mk.step}", *a) for mk in markers if (a := _anchor(mk)) is not None]
    room = plate.sheet.frame.inset(3.0)
    details = find_details(points, polylines, room, keep_out, most, needs)
    if not details:
        return Planned((), tuple(requests), markers, (), ())
    area = plate.area
    by_id = {e.id: e for e in elements}
    moved: set[str] = set()
    moved_markers: set[int] = set()
    plans: list[DetailPlan] = []
    for d in details:
        lines = []
        polys: list[list[tuple[float, float]]] = []
        for e in elements:
            if e.fill is not None:
                continue
            pts, chains = enlarge(e.shape, d, area)
            if pts or chains:
                lines.append((e.id, tuple(tuple(c) for c in chains), tuple(pts)))
                polys.extend(chains)
                for x, y in pts:
                    polys += [
                        [(x - POINT_MARK, y), (x + POINT_MARK, y)],
                        [(x, y - POINT_MARK), (x, y + POINT_MARK)],
                    ]
        (cx, cy), R = d.centre, d.radius
        frame_pl = [
            (cx + R * math.cos(2 * math.pi * i / 180), cy + R * math.sin(2 * math.pi * i / 180))
            for i in range(181)
        ]
        obstacles = Obstacles([*polys, frame_pl])
        box = Rect(cx - R, cy - R, 2 * R, 2 * R)

        def inside(
            b: tuple[float, float, float, float], cx: float = cx, cy: float = cy, R: float = R
        ) -> bool:
            lim = (R - INSIDE) ** 2
            return all((x - cx) ** 2 + (y - cy) ** 2 <= lim for x in (b[0], b[2]) for y in (b[1], b[3]))

        mreqs = []
        anchors: dict[str, tuple[float, float]] = {}
        for mk in markers:
            a = _anchor(mk)
            if a is not None and mk.step not in moved_markers and d.holds(*a):
                p = d.to_detail(*a)
                anchors[f"step-{mk.step}"] = p
                mreqs.append(
                    LabelRequest(
                        f"step-{mk.step}", "88", "point", ((p[0], p[1], 0.0, 0.0),), MARKER_H, circled=True
                    )
                )
                moved_markers.add(mk.step)
        lreqs = []
        for r in requests:
            el = by_id.get(r.id)
            if (
                el is None
                or r.id in moved
                or not isinstance(el.shape, Point)
                or not d.holds(el.shape.x, el.shape.y)
            ):
                continue
            x, y = d.to_detail(el.shape.x, el.shape.y)
            lreqs.append(point_label(r.id, r.text, x, y, r.height))
            moved.add(r.id)
        # the detail's labels and step numbers by one search, as the view's
        lead = marker_lead(MARKER_H / 2)
        got = [
            p
            for p in place(
                [*lreqs, *mreqs], obstacles, box, region=inside, leader_fns={q.id: lead for q in mreqs}
            )
            if p.clear
        ]
        # a step number the detail can hold only at the end of a long leader stays on the view,
        # where it may stand by the rest of its step's drawing
        placed_m = _apart(
            [
                p
                for p in got
                if p.id.startswith("step-") and (p.leader is None or math.dist(*p.leader) <= MARKER_LEAD)
            ],
            [],
        )
        moved_markers -= {int(r.id.split("-")[1]) for r in mreqs} - {
            int(p.id.split("-")[1]) for p in placed_m
        }
        dmarkers = tuple(
            sorted(
                (
                    StepMarker(
                        int(p.id.split("-")[1]),
                        p.x,
                        p.y,
                        marker_leader(p.x, p.y, *anchors[p.id], MARKER_H / 2),
                        anchors[p.id],
                    )
                    for p in placed_m
                ),
                key=lambda m: m.step,
            )
        )
        labels = _apart(
            [lab for lab in got if not lab.id.startswith("step-") and not _led_through(lab, dmarkers)],
            [
                (m.x - MARKER_H / 2, m.y - MARKER_H / 2, m.x + MARKER_H / 2, m.y + MARKER_H / 2)
                for m in dmarkers
            ],
        )
        moved -= {r.id for r in lreqs} - {
            lab.id for lab in labels
        }  # no clear room in the detail: on the view
        if not labels and not dmarkers:
            continue  # it takes nothing: not drawn
        plans.append(
            DetailPlan(replace(d, letter=LETTERS[len(plans)]), tuple(labels), dmarkers, tuple(lines))
        )
    details = [pl.detail for pl in plans]
    view_requests = [r for r in requests if r.id not in moved]
    marks: list[tuple[tuple[float, float], ...]] = []
    for d in details:
        (sx, sy), rr = d.source, d.r
        view_requests.append(circle_label(f"detail-{d.letter}", d.letter, sx, sy, rr, 3.5))
        marks.append(
            tuple(
                (sx + rr * math.cos(2 * math.pi * i / 90), sy + rr * math.sin(2 * math.pi * i / 90))
                for i in range(91)
            )
        )
    keep = tuple(Rect.from_bounds(*d.box()).inset(-2.0) for d in details)
    view_markers = tuple(mk for mk in markers if mk.step not in moved_markers)
    return Planned(tuple(plans), tuple(view_requests), view_markers, keep, tuple(marks))


def _led_through(lab: PlacedLabel, markers: Sequence[StepMarker]) -> bool:
    """Whether a step number's leader comes within reach of the label's box."""
    from drafting.core.boxes import seg_box_distance_le
    from drafting.sheet.labels import REACH

    x, y, w, h = lab.bbox
    b = (x, y, x + w, y + h)
    return any(
        m.leader is not None and seg_box_distance_le(*m.leader[0], *m.leader[1], b, REACH) for m in markers
    )


#: the least gap (mm) between two labels of a detail (the legibility report's, and a margin)
APART = 1.3


def _apart(
    labels: Sequence[PlacedLabel], taken: Sequence[tuple[float, float, float, float]]
) -> list[PlacedLabel]:
    """The labels that keep :data:`APART` mm from each other and from ``taken`` boxes, and whose
    leaders run through none of them, in order; the others are labelled on the view instead."""
    from drafting.core.boxes import seg_box_distance_le
    from drafting.sheet.labels import REACH

    boxes = list(taken)
    out: list[PlacedLabel] = []
    for lab in labels:
        x, y, w, h = lab.bbox
        b = (x, y, x + w, y + h)
        if any(
            b[0] - APART < o[2] and o[0] < b[2] + APART and b[1] - APART < o[3] and o[1] < b[3] + APART
            for o in boxes
        ):
            continue
        if lab.leader is not None:
            (ax, ay), (bx, by) = lab.leader
            if any(seg_box_distance_le(ax, ay, bx, by, o, REACH) for o in boxes):
                continue
        if any(
            o.leader is not None and seg_box_distance_le(*o.leader[0], *o.leader[1], b, REACH) for o in out
        ):
            continue
        boxes.append(b)
        out.append(lab)
    return out


#: a layout: (its details, the view's step numbers, its labels, its keep-out rectangles)
Laid = tuple[tuple[DetailPlan, ...], tuple[StepMarker, ...], list[PlacedLabel], list[Rect]]


def with_details(
    plate: Plate,
    elements: Sequence[Element],
    requests: Sequence[LabelRequest],
    view_lines: Sequence[Sequence[tuple[float, float]]],
    furniture: Sequence[Rect],
    frame_box: Rect,
    marker_rect: Callable[[float, float], Rect],
) -> Laid:
    """The view's labels placed with the plate's detail views: (details, the view's step numbers,
    its labels, its keep-out rectangles); no details where no points crowd.

    First the details go where points crowd (:func:`drafting.sheet.details.find_details`). A
    layout short of issue 24's goals (:func:`meets_goals`) is weighed (:func:`quality`) against
    the layout without details, the details where that layout's labels fare worst
    (:func:`needs`), and fewer details, each by a quick search; the plate takes the one that
    fares best, details where they do as well. The first layout is searched on its own line work;
    the layouts weighed after it share the view's line work and the labels' scans over it
    (:class:`drafting.sheet.layered.Layered`, :class:`drafting.sheet.places.Places`).
    ``marker_rect`` gives a step number's keep-out."""
    from drafting.sheet.markers import place_together

    markers = plate.step_numbers
    from drafting.sheet.places import Places

    base = Obstacles(view_lines)  # the view's line work, shared by every layout tried
    shared = Places()  # and the labels' scans over it
    m_keep = [*furniture, *(marker_rect(m.x, m.y) for m in markers)]

    Got = tuple[list[PlacedLabel], tuple[StepMarker, ...]]

    def lay(planned: Planned | None, hold: list[Callable[[], Got]] | None = None) -> Got:
        if planned is None:
            return place_together(
                requests, markers, (), furniture, frame_box, base=base, resume=hold, places=shared
            )
        return place_together(
            planned.requests,
            planned.markers,
            [list(c) for c in planned.lines],
            [*furniture, *planned.keep_out],
            frame_box,
            base=base,
            resume=hold,
            places=shared,
        )

    def result(planned: Planned | None, got: Got) -> Laid:
        placed, d_markers = got
        plans = planned.plans if planned is not None else ()
        keep = [*furniture, *(planned.keep_out if planned is not None else ())]
        return plans, d_markers, placed, [*keep, *(marker_rect(m.x, m.y) for m in d_markers)]

    # the details where points crowd, as many as find room (and fewer while one takes nothing),
    # by a quick search first
    first = plan_details(plate, elements, requests, view_lines, m_keep, MAX_DETAILS)
    if not first.plans:  # no crowd: one layout, on its own line work
        return result(None, place_together(requests, markers, view_lines, furniture, frame_box))
    go_on: list[Callable[[], Got]] = []
    # the first layout on its own (the common case ends here): the others share their scans
    got = place_together(
        first.requests,
        first.markers,
        [*view_lines, *(list(c) for c in first.lines)],
        [*furniture, *first.keep_out],
        frame_box,
        resume=go_on,
    )
    if meets_goals(got[0], got[1], first.plans, slack=EXPLORE_SLACK):
        return result(first, go_on[0]())
    # short of the goals: the layout without details, the details where its labels fare worst,
    # fewer details, each weighed by a quick search; the best is searched in full
    options: list[tuple[tuple[float, ...], Planned | None, Callable[[], Got]]] = [
        (quality(got[0], got[1], first.plans), first, go_on[0])
    ]
    hold: list[Callable[[], Got]] = []
    bare = lay(None, hold)
    options.append((quality(bare[0], bare[1], ()), None, hold[0]))
    need = needs(elements, *bare)
    tried = {tuple(pl.detail for pl in first.plans)}
    for by, most in ((need, MAX_DETAILS), (need, MAX_DETAILS - 1), (None, MAX_DETAILS - 1)):
        if most < 1:
            continue
        planned = plan_details(plate, elements, requests, view_lines, m_keep, most, by)
        chosen = tuple(pl.detail for pl in planned.plans)
        if not planned.plans or chosen in tried:
            continue
        tried.add(chosen)
        hold = []
        quick = lay(planned, hold)
        options.append((quality(quick[0], quick[1], planned.plans), planned, hold[0]))
    # the least quality wins; between equals, details rather than none, then the first tried
    k = min(range(len(options)), key=lambda k: (options[k][0], options[k][1] is None, k))
    return result(options[k][1], options[k][2]())


#: a leader's length (mm) that costs nothing in :func:`quality` and :func:`needs`: a label's
#: leader starts there (:data:`drafting.sheet.labels.LEADER_FROM`)
FREE_LEADER = 6.0
#: issue 24's longest leader and mean leader (mm)
LONG_LEADER = 25.0
MEAN_LEADER = 8.0
#: a first layout whose mean leader misses the goal by no more than this (mm), and which meets
#: the others, is kept without weighing others (they cost two to three times the layout): the
#: search for other details is spent where a plate is plainly short
EXPLORE_SLACK = 1.0


def _leaders(
    labels: Sequence[PlacedLabel], markers: Sequence[StepMarker], plans: Sequence[DetailPlan]
) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    out = [p.leader for p in labels if p.leader is not None]
    out += [m.leader for m in markers if m.leader is not None]
    for pl in plans:
        out += [p.leader for p in pl.labels if p.leader is not None]
        out += [m.leader for m in pl.markers if m.leader is not None]
    return out


def quality(
    labels: Sequence[PlacedLabel], markers: Sequence[StepMarker], plans: Sequence[DetailPlan]
) -> tuple[float, ...]:
    """How a layout fares, lower better, compared in order: labels touching line work, leaders
    that cross, leaders longer than :data:`LONG_LEADER`, and the leaders' total length beyond
    :data:`FREE_LEADER` each (mm, to 0.1: the mean leader's goal)."""
    from drafting.sheet.places import cross

    segs = _leaders(labels, markers, plans)
    lengths = [math.dist(*s) for s in segs]
    crossings = sum(1 for i, s in enumerate(segs) for t in segs[i + 1 :] if cross(s, t))
    return (
        float(sum(1 for p in labels if not p.clear)),
        float(crossings),
        float(sum(1 for x in lengths if x > LONG_LEADER)),
        round(sum(max(0.0, x - FREE_LEADER) for x in lengths), 1),
    )


def meets_goals(
    labels: Sequence[PlacedLabel],
    markers: Sequence[StepMarker],
    plans: Sequence[DetailPlan],
    slack: float = 0.0,
) -> bool:
    """Whether a layout meets issue 24's goals that :func:`quality` weighs: every label clear of
    line work, no two leaders crossing, none longer than :data:`LONG_LEADER`, the mean leader at
    most :data:`MEAN_LEADER` mm (and ``slack`` mm more)."""
    key = quality(labels, markers, plans)
    lengths = [math.dist(*s) for s in _leaders(labels, markers, plans)]
    mean = sum(lengths) / len(lengths) if lengths else 0.0
    return key[:3] == (0.0, 0.0, 0.0) and mean <= MEAN_LEADER + slack


def needs(
    elements: Sequence[Element], labels: Sequence[PlacedLabel], markers: Sequence[StepMarker]
) -> dict[str, float]:
    """How badly each labelled point's label (and each step number) fares on the view without
    details, by the names :func:`plan_details` gives the points: its leader's length beyond
    :data:`FREE_LEADER` mm, a label touching line work as a leader of 50 mm."""
    by_id = {e.id: e for e in elements}
    out: dict[str, float] = {}
    for p in labels:
        el = by_id.get(p.id)
        if el is None or not el.label or not isinstance(el.shape, Point):
            continue
        n = max(0.0, math.dist(*p.leader) - FREE_LEADER) if p.leader is not None else 0.0
        out[el.label] = n + (0.0 if p.clear else 50.0)
    for m in markers:
        if m.leader is not None:
            out[f"step {m.step}"] = max(0.0, math.dist(*m.leader) - FREE_LEADER)
    return out
