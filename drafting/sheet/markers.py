"""The circled step numbers of a plate: each beside what its step drew, with a short leader
(:func:`step_markers`, :func:`marker_leader`)."""

from __future__ import annotations

import math
from collections.abc import Sequence

from drafting.core.record import replace
from drafting.sheet import (
    Rect,
)
from drafting.sheet.layout import shape_points
from drafting.sheet.plate import StepMarker
from drafting.tools.steps import Step


def step_markers(
    steps: Sequence[Step],
    anchor_labels: dict[int, str],
    area: Rect,
    height: float = 6.0,
    keep_out: Sequence[Rect] = (),
) -> tuple[StepMarker, ...]:
    """Circled step numbers near the element each step is known by (``anchor_labels``: step →
    label), placed like labels: clear of the line work, of each other and of ``keep_out``,
    inside ``area``."""
    from drafting.sheet.labels import Obstacles, point_label, request_for_shape

    elements = [e for s in steps for e in s.elements]
    requests = []
    for s in steps:
        want = anchor_labels.get(s.number)
        for e in s.elements:
            if want is not None and e.label == want:
                # "88" at 6 mm boxes the 6 mm circle: the labels' gap then keeps circles apart;
                # it may stand by any point of the element (a line's several), in any direction
                req = request_for_shape(f"step-{s.number}", "88", e.shape, height, area)
                if req is None:
                    pts = shape_points(e.shape)
                    x = sum(p[0] for p in pts) / len(pts)
                    y = sum(p[1] for p in pts) / len(pts)
                    req = point_label(f"step-{s.number}", "88", x, y, height)
                anchors = tuple(dict.fromkeys((a[0], a[1], 0.0, 0.0) for a in req.anchors))
                requests.append(replace(req, kind="point", anchors=anchors))
                break
    from drafting.sheet.placer import place

    r = height / 2

    def lead(ax: float, ay: float, b: tuple[float, float, float, float], d: float) -> Seg2 | None:
        return marker_leader((b[0] + b[2]) / 2, (b[1] + b[3]) / 2, ax, ay, r)

    obstacles = Obstacles.from_elements(elements, area, keep_out)
    placed = place(requests, obstacles, area, leaders=False, leader_fn=lead)
    out = []
    for p in placed:
        at = p.anchor if p.anchor is not None else (p.x, p.y)
        out.append(
            StepMarker(int(p.id.split("-")[1]), p.x, p.y, marker_leader(p.x, p.y, *at, height / 2), at)
        )
    return tuple(sorted(out, key=lambda m: m.step))


Seg2 = tuple[tuple[float, float], tuple[float, float]]
#: a step number's leader leaves this much (mm) between itself and its circle and its element
MARKER_LEADER_GAP = 0.5


def marker_leader(
    cx: float, cy: float, ax: float, ay: float, r: float
) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """The leader of a step number circled at (cx, cy) with radius ``r`` to its element's anchor
    (ax, ay): from just outside the circle to just short of the anchor; ``None`` when the circle
    stands within a millimetre of it (nothing to lead)."""
    dx, dy = ax - cx, ay - cy
    d = math.hypot(dx, dy)
    if d - r - 2 * MARKER_LEADER_GAP < 1.0:
        return None
    ux, uy = dx / d, dy / d
    a, b = r + MARKER_LEADER_GAP, d - MARKER_LEADER_GAP
    return (round(cx + a * ux, 3), round(cy + a * uy, 3)), (round(cx + b * ux, 3), round(cy + b * uy, 3))
