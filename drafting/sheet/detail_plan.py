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
from collections.abc import Callable, Sequence

from drafting.core.geometry import Point
from drafting.core.record import record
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
) -> Planned:
    """The plate's details (:func:`drafting.sheet.details.find_details`, ``most`` of them at most) and
    what moves into them."""
    from drafting.sheet.markers import marker_lead, marker_leader
    from drafting.sheet.placer import place

    markers = tuple(plate.step_numbers)
    if plate.details == "none" or plate.figure is not None:
        return Planned((), tuple(requests), markers, (), ())
    points = [(e.label, e.shape.x, e.shape.y) for e in elements if e.label and isinstance(e.shape, Point)]
    points += [(f"step {mk.step}", *a) for mk in markers if (a := _anchor(mk)) is not None]
    room = plate.sheet.frame.inset(3.0)
    details = find_details(points, polylines, room, keep_out, most)
    if not details:
        return Planned((), tuple(requests), markers, (), ())
    area = plate.area
    by_id = {e.id: e for e in elements}
    moved: set[str] = set()
    moved_markers: set[int] = set()
    plans = []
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
        plans.append(DetailPlan(d, tuple(labels), dmarkers, tuple(lines)))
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


def with_details(
    plate: Plate,
    elements: Sequence[Element],
    requests: Sequence[LabelRequest],
    view_lines: Sequence[Sequence[tuple[float, float]]],
    furniture: Sequence[Rect],
    obstacles: Obstacles,
    frame_box: Rect,
    marker_rect: Callable[[float, float], Rect],
) -> tuple[tuple[DetailPlan, ...], tuple[StepMarker, ...], list[PlacedLabel], list[Rect]] | None:
    """The view's labels placed with the plate's detail views: (details, the view's step numbers,
    its labels, its keep-out rectangles), or ``None`` when the plate takes no detail.

    Details are kept only where every label of the view stays clear of line work, or where the
    view without them does no better; else one detail fewer is tried. ``obstacles`` are the
    view's line work and keep-outs without details; ``marker_rect`` a step number's keep-out."""
    from drafting.sheet.markers import place_together

    markers = plate.step_numbers
    most = MAX_DETAILS
    while most > 0:
        planned = plan_details(
            plate,
            elements,
            requests,
            view_lines,
            [*furniture, *(marker_rect(m.x, m.y) for m in markers)],
            most,
        )
        if not planned.plans:
            return None
        d_furniture = [*furniture, *planned.keep_out]
        d_lines = [*view_lines, *(list(c) for c in planned.lines)]
        d_placed, d_markers = place_together(
            planned.requests, planned.markers, d_lines, d_furniture, frame_box
        )
        d_keep = [*d_furniture, *(marker_rect(m.x, m.y) for m in d_markers)]
        if all(p.clear for p in d_placed):
            return planned.plans, d_markers, d_placed, d_keep
        if most == 1:
            bare, b_markers = place_together(requests, markers, view_lines, furniture, frame_box)
            if not all(p.clear for p in bare):
                return planned.plans, d_markers, d_placed, d_keep
            return (), b_markers, bare, [*furniture, *(marker_rect(m.x, m.y) for m in b_markers)]
        most = len(planned.plans) - 1
    return None
