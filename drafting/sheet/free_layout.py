"""The drawing fitted into the sheet's free room: :func:`place_free` (the Hashish & Shebl plate's
layout) fits the drawing into the whole frame less the title block and the results table
instead of a rectangle beside them: its footprint (:func:`footprint`: points and circles with
room for their labels, a piece of every labelled line) may reach over the title block or under
the table where it is narrow there (:func:`fit_footprint`); the elevation stands above the plan
on two ground lines or, where that does not fit, on one shared ground line, and the drawing is
centred in the room it has.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from drafting.core.clipping import clip_segment
from drafting.core.errors import UserError
from drafting.core.geometry import Circle, Ellipse, Point, Polyline, Segment
from drafting.core.record import record
from drafting.dg.monge import PLAN, MongeFrame
from drafting.sheet import (
    AREA_INSET,
    PREFERRED,
    SCALE_BAR_H,
    Rect,
    Scale,
    Sheet,
    check_fit,
    choose_scale,
    title_block_rect,
)
from drafting.sheet.layout import (
    TRIAL_FRAME,
    VIEW_GAP,
    Placed,
    Run,
    clip_steps,
    cut_segments,
    extents,
    shape_points,
    union_of,
)
from drafting.tools.steps import Element, LineClass, Step

# --- the drawing fitted into the sheet's free room (around the title block and the table) -----

#: Room (mm) kept around each point, circle and arc of the drawing for its label.
POINT_ROOM = 4.0
#: Length (sheet mm) of a labelled line kept on the sheet at least: the footprint holds that
#: much of every labelled line (its part nearest the points), so that no line ends outside.
LINE_PIECE = 12.0
#: Height (mm) of the horizontal bands the footprint is measured in.
BAND = 2.0
#: Step (mm) of the positions tried for the drawing.
STEP = 2.0
#: Clearance (mm) around the drawing beyond which a larger room counts for more than a
#: larger clearance (:func:`fit_footprint`).
CLEAR_ENOUGH = 15.0
#: Gap (mm) kept between the drawing's footprint and the table or the title block.
BLOCK_GAP = 2.0
#: Room (mm) the scale bar takes under the table: its numbers, the bar, and 1.5 mm below.
BAR_UNDER = 13.5
#: Room (mm) kept around a labelled line's piece in the footprint.
LINE_ROOM = 1.0
#: Clearance (mm) between the frame and the footprint (which holds the labels' room).
FIT_INSET = 3.0

Box4 = tuple[float, float, float, float]


def _piece(seg: Segment, near: Box4, length: float) -> Box4:
    """The box of the part of ``seg`` (at most ``length`` long) inside ``near`` widened by
    ``length``, or, when it misses that, the ``length`` of it nearest the box's centre."""
    wide = Rect.from_bounds(near[0] - length, near[1] - length, near[2] + length, near[3] + length)
    cut = clip_segment(seg, wide)
    if cut is not None:
        p, q = cut.p, cut.q
    else:
        cx, cy = (near[0] + near[2]) / 2, (near[1] + near[3]) / 2
        dx, dy = seg.q.x - seg.p.x, seg.q.y - seg.p.y
        n2 = dx * dx + dy * dy
        t = 0.0 if n2 == 0 else max(0.0, min(1.0, ((cx - seg.p.x) * dx + (cy - seg.p.y) * dy) / n2))
        dt = 0.0 if n2 == 0 else length / math.sqrt(n2)
        t0, t1 = max(0.0, t - dt / 2), min(1.0, t + dt / 2)
        p = Point(seg.p.x + t0 * dx, seg.p.y + t0 * dy)
        q = Point(seg.p.x + t1 * dx, seg.p.y + t1 * dy)
    return (min(p.x, q.x), min(p.y, q.y), max(p.x, q.x), max(p.y, q.y))


def footprint(
    steps: Iterable[Step], plan_views: Sequence[str] = (PLAN,)
) -> tuple[list[Box4], list[Box4], list[Box4], list[Box4]]:
    """What the drawing occupies, in the coordinates it was drafted in, as boxes: the upper
    views' points and lines, the plan's (``plan_views``) points and lines. Each point, circle,
    arc and ellipse is a box (an unlabelled circle or ellipse counts with the lines: it needs
    no room for a label); each labelled line adds its part nearest the points
    (:data:`LINE_PIECE` long at 1:1, beyond them); a glue tab (a development's) counts whole, as
    a line; other lines are cut at the edge of what the rest occupies."""
    upper: list[Box4] = []
    lower: list[Box4] = []
    up_lines: list[Box4] = []
    lo_lines: list[Box4] = []
    lines: list[tuple[Segment, bool]] = []
    for s in steps:
        for e in s.elements:
            if e.cls is LineClass.RECALL:
                continue
            shape = e.shape
            lower_view = shape.view in plan_views
            if isinstance(shape, Segment):
                if e.label:
                    lines.append((shape, lower_view))
                elif e.cls is LineClass.GLUE_TAB:  # a net's tab is cut out with it: all on the sheet
                    x0, x1 = sorted((shape.p.x, shape.q.x))
                    y0, y1 = sorted((shape.p.y, shape.q.y))
                    (lo_lines if lower_view else up_lines).append((x0, y0, x1, y1))
                continue
            if isinstance(shape, Polyline):
                continue
            pts = shape_points(shape)
            if pts:
                xs, ys = [p[0] for p in pts], [p[1] for p in pts]
                box = (min(xs), min(ys), max(xs), max(ys))
                if not e.label and isinstance(shape, (Circle, Ellipse)):  # no label needs room
                    (lo_lines if lower_view else up_lines).append(box)
                else:
                    (lower if lower_view else upper).append(box)
    for seg, lower_view in lines:
        near = _bounds(lower if lower_view else upper) or _bounds(upper + lower)
        if near is None:
            near = (seg.p.x, seg.p.y, seg.p.x, seg.p.y)
        (lo_lines if lower_view else up_lines).append(_piece(seg, near, LINE_PIECE))
    return upper, up_lines, lower, lo_lines


def _bounds(boxes: Sequence[Box4]) -> Box4 | None:
    if not boxes:
        return None
    return (
        min(b[0] for b in boxes),
        min(b[1] for b in boxes),
        max(b[2] for b in boxes),
        max(b[3] for b in boxes),
    )


@record
class Spot:
    """Where the drawing's footprint (boxes at offset 0, sheet mm) may go: the offset chosen,
    its clearance (the least distance it may move before it meets an obstacle or the frame) and
    the room it is centred in (the footprint's bounding box swept over the offsets that fit)."""

    ox: float
    oy: float
    clearance: float
    room: Rect
    extent: Rect  #: the footprint's bounding box at the offset chosen


def fit_footprint(boxes: Sequence[Box4], area: Rect, obstacles: Sequence[Rect]) -> Spot | None:
    """The offset that puts ``boxes`` inside ``area`` clear of ``obstacles`` with the largest
    clearance, or ``None`` when none fits.

    Every obstacle touches the area's left or right edge (a title block, a table in a corner),
    so within a band of the footprint only its leftmost or rightmost box can meet it: for each
    vertical offset the horizontal offsets that fit form one interval. The offsets are tried
    :data:`STEP` mm apart; the one whose clearance across and down is largest (the smaller of
    the two first, up to :data:`CLEAR_ENOUGH`, then their sum) is chosen: the drawing stands
    centred in the room it has.
    """
    fb = _bounds(boxes)
    if fb is None:
        return None
    ox_lo, ox_hi = area.x - fb[0], area.right - fb[2]
    oy_lo, oy_hi = area.y - fb[1], area.bottom - fb[3]
    if ox_hi < ox_lo - 1e-9 or oy_hi < oy_lo - 1e-9:
        return None
    nb = max(1, math.ceil((fb[3] - fb[1]) / BAND))
    lo_x = [math.inf] * nb
    hi_x = [-math.inf] * nb
    for b in boxes:
        k0 = min(nb - 1, int((b[1] - fb[1]) / BAND))
        k1 = min(nb - 1, int((b[3] - fb[1]) / BAND))
        for k in range(k0, k1 + 1):
            if b[0] < lo_x[k]:
                lo_x[k] = b[0]
            if b[2] > hi_x[k]:
                hi_x[k] = b[2]
    ny = max(1, math.ceil((oy_hi - oy_lo) / STEP) + 1)
    dy = (oy_hi - oy_lo) / (ny - 1) if ny > 1 else 0.0
    mid = area.x + area.w / 2
    walls = [(o, o.x + o.w / 2 > mid) for o in obstacles]  # (rect, touches the right edge)
    ranges: list[tuple[float, float] | None] = []
    for j in range(ny):
        oy = oy_lo + j * dy
        lo, hi = ox_lo, ox_hi
        for o, right in walls:
            k0 = max(0, math.floor((o.y - oy - fb[1]) / BAND))
            k1 = min(nb - 1, math.ceil((o.bottom - oy - fb[1]) / BAND) - 1)
            if k0 > k1:
                continue
            if right:
                m = max(hi_x[k0 : k1 + 1])
                if m > -math.inf:
                    hi = min(hi, o.x - m)
            else:
                m = min(lo_x[k0 : k1 + 1])
                if m < math.inf:
                    lo = max(lo, o.right - m)
        ranges.append((lo, hi) if hi >= lo - 1e-9 else None)
    best: tuple[float, float, int, float, float, int, int] | None = None
    for j, r in enumerate(ranges):
        if r is None:
            continue
        ox = (r[0] + r[1]) / 2
        up = j
        while up > 0 and (ru := ranges[up - 1]) is not None and ru[0] - 1e-9 <= ox <= ru[1] + 1e-9:
            up -= 1
        down = j
        while down < ny - 1 and (rd := ranges[down + 1]) is not None and rd[0] - 1e-9 <= ox <= rd[1] + 1e-9:
            down += 1
        across = (r[1] - r[0]) / 2
        along = min(j - up, down - j) * dy
        key = (min(across, along, CLEAR_ENOUGH), across + along, -j)
        if best is None or key > best[:3]:
            best = (*key, ox, oy_lo + j * dy, up, down)
    if best is None:
        return None
    clear, _, j_neg, ox, oy, up, down = best
    r = ranges[-j_neg]
    assert r is not None
    room = Rect.from_bounds(fb[0] + r[0], fb[1] + oy_lo + up * dy, fb[2] + r[1], fb[3] + oy_lo + down * dy)
    extent = Rect.from_bounds(fb[0] + ox, fb[1] + oy, fb[2] + ox, fb[3] + oy)
    return Spot(ox, oy, clear, room, extent)


@record
class FreePlacement:
    """A drawing fitted into the sheet's free room (:func:`place_free`), and where its table
    (top-left corner) and scale bar (x, y, the most mm it may take) stand."""

    placed: Placed
    table_at: tuple[float, float]
    bar: tuple[float, float, float]
    room: Rect  #: the room the drawing is centred in
    clip: Rect  #: where its lines are cut: a little beyond its footprint
    keep_out: tuple[Rect, ...]  #: the title block's and the table's rectangles (with their gaps)
    shared: bool  #: both views on one ground line


def block_corners(sheet: Sheet, block_w: float, block_h: float) -> list[tuple[float, float]]:
    """Where a table (with the scale bar under it) of ``block_w`` × ``block_h`` may stand, in
    order of preference: the top right corner of the frame, above the title block at the right,
    the top left corner, the bottom left corner beside the title block."""
    area = sheet.frame.inset(AREA_INSET)
    tb = _title_keep_out(sheet)
    cands = [
        (area.right - block_w, area.y),
        (area.right - block_w, tb.y - block_h),
        (area.x, area.y),
        (area.x, area.bottom - block_h),
    ]
    out = []
    for x, y in cands:
        r = Rect(x, y, block_w, block_h)
        if area.contains(r) and not r.intersects(tb) and (x, y) not in out:
            out.append((x, y))
    return out


def _title_keep_out(sheet: Sheet, gap: float = AREA_INSET) -> Rect:
    tb = title_block_rect(sheet)
    return Rect(tb.x - gap, tb.y - gap, tb.w + 2 * gap, tb.h + 2 * gap)


def _scaled(boxes: Sequence[Box4], s: float, dy: float, pad: float) -> list[Box4]:
    return [(b[0] / s - pad, b[1] / s + dy - pad, b[2] / s + pad, b[3] / s + dy + pad) for b in boxes]


def _cut_out(seg: Segment, hole: Rect) -> Segment | None:
    """``seg`` less its part inside ``hole``: the longer remaining piece (``seg`` itself when
    it misses the hole, ``None`` when it lies wholly inside)."""
    x0, y0, dx, dy = seg.p.x, seg.p.y, seg.q.x - seg.p.x, seg.q.y - seg.p.y
    ts = None
    t0, t1 = 0.0, 1.0
    for p, q in ((-dx, x0 - hole.x), (dx, hole.right - x0), (-dy, y0 - hole.y), (dy, hole.bottom - y0)):
        if p == 0:
            if q <= 0:
                return seg
            continue
        t = q / p
        if p < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 >= t1:
            return seg
    ts = (t0, t1)
    a, b = ts
    if a <= 1e-12 and b >= 1 - 1e-12:
        return None
    lo, hi = (0.0, a) if a >= 1 - b else (b, 1.0)
    view = seg.view
    return Segment(Point(x0 + lo * dx, y0 + lo * dy, view), Point(x0 + hi * dx, y0 + hi * dy, view))


def place_free(
    run: Run,
    sheet: Sheet,
    table_w: float,
    table_h: float,
    scale: Scale | None,
    plan_views: Sequence[str] = (PLAN,),
    trial: tuple[Step, ...] | None = None,
    pad: float = POINT_ROOM,
) -> FreePlacement:
    """Fit a Monge drawing into the whole frame less the title block and its results table.

    The drawing's footprint (:func:`footprint`: its points and circles with :data:`POINT_ROOM`
    for labels, and a piece of every labelled line) is fitted, not its bounding box, so that the
    drawing may reach over the title block or under the table where it is narrow there. Tried in
    order, the first that fits wins: each ISO 5455 scale from the largest; at each, the views on
    two ground lines (elevation above plan, as :func:`place_monge`) before one shared ground
    line; the table (``table_w`` × ``table_h``, with the scale bar under it) at each of
    :func:`block_corners`, the one leaving the drawing the most clearance taken. The drawing is
    centred in the room it has (:func:`fit_footprint`). A drawing that then leaves a labelled line
    wholly outside loses to the next that fits. A forced ``scale`` that fits nowhere raises
    :class:`UserError` naming the scale that does.
    """
    trial_steps = trial if trial is not None else run(TRIAL_FRAME)[0]
    up_pts, up_lines, lo_pts, lo_lines = footprint(trial_steps, plan_views)
    up_boxes, lo_boxes = up_pts + up_lines, lo_pts + lo_lines
    if not up_boxes and not lo_boxes:
        raise UserError("the construction drew nothing")
    up, lo = _bounds(up_boxes), _bounds(lo_boxes)
    overlap = up is not None and lo is not None and lo[1] < up[3]
    area = sheet.frame.inset(FIT_INSET)
    tb = _title_keep_out(sheet, BLOCK_GAP)
    block_w, block_h = table_w, table_h + BAR_UNDER
    corners = block_corners(sheet, block_w, block_h)
    whole = _bounds(up_boxes + lo_boxes)
    assert whole is not None
    model_w = whole[2] - whole[0]
    model_h = (up[3] - up[1]) + (lo[3] - lo[1]) if overlap and up and lo else whole[3] - whole[1]
    if scale is None:
        auto = choose_scale(model_w, model_h, area.w - 2 * pad, area.h - 2 * pad)
        start = next(k for k, (mpm, _) in enumerate(PREFERRED) if mpm >= auto.model_per_mm - 1e-12)
        scales = [Scale(m, t) for m, t in PREFERRED[start:]]
    else:
        scales = [scale]

    def options() -> Iterable[tuple[Scale, float, bool, tuple[float, float], Spot]]:
        for sc in scales:
            s = sc.model_per_mm
            modes = [False, True] if overlap else [True]
            for shared in modes:
                if not shared and up is not None and lo is not None:
                    dy = (up[3] - lo[1]) / s + VIEW_GAP
                else:
                    dy = 0.0
                boxes = (
                    _scaled(up_pts, s, 0.0, pad)
                    + _scaled(up_lines, s, 0.0, LINE_ROOM)
                    + _scaled(lo_pts, s, dy, pad)
                    + _scaled(lo_lines, s, dy, LINE_ROOM)
                )
                found = []
                for k, (bx, by) in enumerate(corners):
                    block = Rect(
                        bx - BLOCK_GAP, by - BLOCK_GAP, block_w + 2 * BLOCK_GAP, block_h + 2 * BLOCK_GAP
                    )
                    spot = fit_footprint(boxes, area, [tb, block])
                    if spot is not None:
                        found.append((-spot.clearance, k, (bx, by), spot))
                for _, _, at, spot in sorted(found, key=lambda f: (f[0], f[1])):
                    yield sc, dy, shared, at, spot

    first: FreePlacement | None = None
    for sc, dy, shared, at, spot in options():
        fp = _draft_free(run, sc, dy, shared, at, spot, area, tb, block_w, block_h, table_h, plan_views, up)
        if not fp.placed.outside:
            return fp
        first = first or fp
        if scale is not None:
            break
    if first is not None:
        return first
    assert scale is not None
    fit = check_fit(model_w, model_h, area.w - 2 * pad, area.h - 2 * pad, scale)
    auto = fit.would_fit
    if auto.model_per_mm <= scale.model_per_mm:  # fits the frame, not beside the title block
        auto = next(
            (Scale(m, t) for m, t in PREFERRED if m > scale.model_per_mm + 1e-12), Scale(*PREFERRED[-1])
        )
    raise UserError(
        f"the drawing does not fit the sheet at {scale.text}: it would be {fit.drawn_w:.1f} x "
        f"{fit.drawn_h:.1f} mm, the room beside the title block and the table is smaller; "
        f"use a scale of {auto.text} or smaller (or the automatic scale)"
    )


def _draft_free(
    run: Run,
    sc: Scale,
    dy: float,
    shared: bool,
    at: tuple[float, float],
    spot: Spot,
    area: Rect,
    tb: Rect,
    block_w: float,
    block_h: float,
    table_h: float,
    plan_views: Sequence[str],
    up: Box4 | None,
) -> FreePlacement:
    """The construction drafted where :func:`place_free` put it, its lines cut at the room's
    edge and kept out of the title block and the table."""
    s = sc.model_per_mm
    frame = MongeFrame(spot.ox, spot.oy, spot.oy + dy, s)
    steps, result = run(frame)
    block = Rect(at[0] - BLOCK_GAP, at[1] - BLOCK_GAP, block_w + 2 * BLOCK_GAP, block_h + 2 * BLOCK_GAP)
    reach = LINE_PIECE / 2  # lines run on a little past the footprint (which holds the labels' room)
    r = spot.extent
    clip = Rect.from_bounds(
        max(area.x, r.x - reach),
        max(area.y, r.y - reach),
        min(area.right, r.right + reach),
        min(area.bottom, r.bottom + reach),
    )
    regions: dict[str, Rect] = {}
    if not shared and up is not None:
        split = spot.oy + up[3] / s + VIEW_GAP / 2
        upper_r = Rect(clip.x, clip.y, clip.w, split - clip.y)
        lower_r = Rect(clip.x, split, clip.w, clip.bottom - split)
        views = {e.shape.view for st in steps for e in st.elements}
        regions = {v: (lower_r if v in plan_views else upper_r) for v in views}
    clipped = clip_steps(steps, clip, regions)

    def holes(_e: Element, seg: Segment) -> Segment | None:
        for hole in (tb, block):
            cut = _cut_out(seg, hole)
            if cut is None:
                return None
            seg = cut
        return seg

    holed = cut_segments(clipped.steps, holes)
    cut, outside = [*clipped.cut, *holed.cut], [*clipped.outside, *holed.outside]
    out_steps = list(holed.steps)
    final = union_of(list(extents(e for st in out_steps for e in st.elements).values()))
    assert final is not None
    placed = Placed(frame, sc, tuple(out_steps), result, final, tuple(cut), tuple(dict.fromkeys(outside)))
    bar = (at[0], at[1] + table_h + BAR_UNDER - SCALE_BAR_H - 1.5, block_w - 20.0)
    return FreePlacement(placed, at, bar, spot.room, clip, (tb, block), shared)
