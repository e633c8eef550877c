"""Placing a Monge construction on the sheet: scale, view origins, no overlap between views.

A construction is a function of its :class:`~drafting.monge.MongeFrame`. :func:`place_monge` runs
it once on a trial frame (1 model unit = 1 mm, both ground lines at 0) to learn how far each view
reaches, then chooses the scale (the largest ISO 5455 scale that fits, or the forced one), stacks
the elevation above the plan — sharing the ground line when they do not overlap, on two parallel
ground lines joined by the recall lines when they would — centres the drawing in its area, and
runs the construction again on that frame. Only extents travel from the trial run to the final
one: the construction itself is drafted afresh.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence

from drafting.clipping import clip_segment
from drafting.errors import UserError
from drafting.geometry import Arc, Circle, Ellipse, Point, Polyline, Segment
from drafting.monge import PLAN, MongeFrame
from drafting.plate import StepMarker, ViewInfo
from drafting.record import record, replace
from drafting.sheet import (
    AREA_INSET,
    SCALE_BAR_STRIP,
    Rect,
    Scale,
    Sheet,
    check_fit,
    choose_scale,
    drawing_area,
    title_block_rect,
)
from drafting.steps import Element, LineClass, Step

#: Room (mm) kept around the line work for labels.
LABEL_MARGIN = 9.0
#: Gap (mm) between the elevation and the plan when they are stacked on two ground lines.
VIEW_GAP = 8.0


def shape_points(shape: object) -> list[tuple[float, float]]:
    """Points that bound a shape (exact for points, segments, circles, ellipses)."""
    if isinstance(shape, Point):
        return [(shape.x, shape.y)]
    if isinstance(shape, Segment):
        return [(shape.p.x, shape.p.y), (shape.q.x, shape.q.y)]
    if isinstance(shape, (Circle, Arc)):
        c, r = shape.center, shape.radius
        if isinstance(shape, Arc):
            n = max(2, int(abs(shape.sweep_deg) / 5) + 1)
            pts = []
            for k in range(n + 1):
                a = math.radians(shape.start_deg + shape.sweep_deg * k / n)
                pts.append((c.x + r * math.cos(a), c.y - r * math.sin(a)))
            return pts
        return [(c.x - r, c.y - r), (c.x + r, c.y + r)]
    if isinstance(shape, Ellipse):
        (ux, uy), (vx, vy) = shape.u, shape.v
        hx, hy = math.hypot(ux, vx), math.hypot(uy, vy)
        return [(shape.center.x - hx, shape.center.y - hy), (shape.center.x + hx, shape.center.y + hy)]
    if isinstance(shape, Polyline):
        return [(p.x, p.y) for p in shape.points]
    return []


def extents(
    elements: Iterable[Element], skip: Sequence[LineClass] = (LineClass.RECALL,), points_only: bool = False
) -> dict[str, Rect]:
    """The bounding box of each view's elements (recall lines, which join views, left out).

    ``points_only``: only points, circles, arcs and ellipses count, not the lines drawn through
    them (a trace may run far past the points that matter).
    """
    out: dict[str, Rect] = {}
    for e in elements:
        if e.cls in skip or (points_only and isinstance(e.shape, (Segment, Polyline))):
            continue
        pts = shape_points(e.shape)
        if not pts:
            continue
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        box = Rect.from_bounds(min(xs), min(ys), max(xs), max(ys))
        view = e.shape.view
        out[view] = out[view].union(box) if view in out else box
    return out


@record
class Placed:
    """The construction drafted on its final frame."""

    frame: MongeFrame
    scale: Scale
    steps: tuple[Step, ...]
    result: object
    extent: Rect  #: the line work's extent on the sheet (mm)
    cut: tuple[str, ...] = ()  #: labelled lines cut at the drawing's edge (``fit_points``)
    outside: tuple[str, ...] = ()  #: labelled lines wholly outside the drawing


Run = Callable[[MongeFrame], tuple[tuple[Step, ...], object]]
#: the frame a construction is first drafted on to learn its extent: origin at the sheet's, 1:1
TRIAL_FRAME = MongeFrame(0.0, 0.0, 0.0, 1.0)


def place_monge(
    run: Run,
    area: Rect,
    scale: Scale | None,
    plan_views: Sequence[str] = (PLAN,),
    fit_points: bool = False,
    margin: float = LABEL_MARGIN,
    trial: tuple[Step, ...] | None = None,
    fit_only: bool = False,
) -> Placed:
    """Run the construction on a frame that fits ``area``; see the module docstring.

    ``plan_views``: views that move with the plan (the rest move with the elevation). A forced
    ``scale`` at which the drawing does not fit raises :class:`UserError` naming the scale that fits.
    ``margin``: the room (mm) kept for labels on every side of the fitted drawing.
    ``fit_points``: fit the points and circles only, and cut the lines at the area's edge — for a
    construction whose auxiliary lines (a plane's traces, say) may run far beyond its points:
    the intersections are found on the whole lines, the sheet shows the part that fits.
    ``trial``: the steps drafted on :data:`TRIAL_FRAME` when already made (they set the extent).
    ``fit_only``: only find the scale (the result holds no steps), without drafting again.
    """
    trial_steps = trial if trial is not None else run(TRIAL_FRAME)[0]
    boxes = extents((e for s in trial_steps for e in s.elements), points_only=fit_points)
    upper = [b for v, b in boxes.items() if v not in plan_views]
    lower = [b for v, b in boxes.items() if v in plan_views]
    if not upper and not lower:
        raise UserError("the construction drew nothing")
    up = _union(upper)
    lo = _union(lower)
    stacked = up is not None and lo is not None and lo.y0 < up.y1
    width = _union([b for b in (up, lo) if b is not None])
    assert width is not None
    if stacked:
        assert up is not None and lo is not None
        model_h = up.h + lo.h
        gap = VIEW_GAP
    else:
        model_h = width.h
        gap = 0.0
    room_w = area.w - 2 * margin
    room_h = area.h - 2 * margin - gap
    if scale is None:
        scale = choose_scale(width.w, model_h, room_w, room_h)
    else:
        fit = check_fit(width.w, model_h, room_w, room_h, scale)
        if not fit.fits:
            raise UserError(fit.message(scale, room_w, room_h))
    s = scale.model_per_mm
    if fit_only:
        return Placed(TRIAL_FRAME, scale, (), None, Rect(0.0, 0.0, 0.0, 0.0))
    drawn_w, drawn_h = width.w / s, model_h / s + gap
    left = area.x + margin + (room_w - drawn_w) / 2
    top = area.y + margin + (room_h + gap - drawn_h) / 2
    x0 = left - width.x0 / s
    if stacked:
        assert up is not None and lo is not None
        y_elev = top - up.y0 / s
        y_plan = y_elev + (up.y1 - lo.y0) / s + gap
    else:
        y_elev = y_plan = top - width.y0 / s
    frame = MongeFrame(x0, y_elev, y_plan, s)
    steps, result = run(frame)
    split = y_elev + up.y1 / s + gap / 2 if stacked and up is not None else 0.0
    if stacked:
        # marks laid off by sheet mm (not model units) scale differently from the trial drawing:
        # where they now reach into the gap between the views, move the plan down by as much
        final_boxes = extents((e for st in steps for e in st.elements), points_only=fit_points)
        up_f = _union([b for v, b in final_boxes.items() if v not in plan_views])
        lo_f = _union([b for v, b in final_boxes.items() if v in plan_views])
        if up_f is not None and lo_f is not None and up_f.y1 > split - 1e-9:
            y_plan += up_f.y1 - (lo_f.y0 - gap)
            frame = MongeFrame(x0, y_elev, y_plan, s)
            steps, result = run(frame)
            split = up_f.y1 + gap / 2
    if fit_points:
        regions = {}
        if stacked:  # each view keeps to its side of the gap; recall lines cross it
            upper_r = Rect(area.x, area.y, area.w, split - area.y)
            lower_r = Rect(area.x, split, area.w, area.bottom - split)
            regions = {v: (lower_r if v in plan_views else upper_r) for v in boxes}
        clipped = clip_steps(steps, area, regions)
        steps, cut, outside = clipped.steps, clipped.cut, clipped.outside
    else:
        cut = outside = ()
    final = _union(list(extents(e for st in steps for e in st.elements).values()))
    assert final is not None
    return Placed(frame, scale, steps, result, final, cut, outside)


@record
class Clipped:
    """Steps whose segments were cut at the drawing's edge, and the labelled lines affected."""

    steps: tuple[Step, ...]
    cut: tuple[str, ...]  #: labelled lines shown in part
    outside: tuple[str, ...]  #: labelled lines wholly outside the drawing (not shown)


def clip_steps(steps: Sequence[Step], area: Rect, regions: dict[str, Rect] | None = None) -> Clipped:
    """The steps with every segment cut at the edge of its view's region (``regions``, by view
    name; else ``area``), recall lines at the area's; segments wholly outside are dropped."""
    out = []
    cut_labels: list[str] = []
    outside: list[str] = []
    regions = regions or {}
    for s in steps:
        kept = []
        for e in s.elements:
            if isinstance(e.shape, Segment):
                rect = area if e.cls is LineClass.RECALL else regions.get(e.shape.view, area)
                cut = clip_segment(e.shape, rect)
                if cut is None:
                    if e.label:
                        outside.append(e.label)
                    continue
                if cut is not e.shape:
                    if e.label:
                        cut_labels.append(e.label)
                    e = replace(e, shape=cut)
            kept.append(e)
        out.append(replace(s, elements=tuple(kept)))
    return Clipped(tuple(out), tuple(cut_labels), tuple(outside))


def _union(boxes: Sequence[Rect | None]) -> Rect | None:
    out: Rect | None = None
    for b in boxes:
        if b is not None:
            out = b if out is None else out.union(b)
    return out


def step_markers(
    steps: Sequence[Step], anchor_labels: dict[int, str], area: Rect, height: float = 6.0
) -> tuple[StepMarker, ...]:
    """Circled step numbers near the element each step is known by (``anchor_labels``: step →
    label), placed like labels: clear of the line work and of each other, inside ``area``."""
    from drafting.labels import Obstacles, place_labels, point_label

    elements = [e for s in steps for e in s.elements]
    requests = []
    for s in steps:
        want = anchor_labels.get(s.number)
        for e in s.elements:
            if want is not None and e.label == want:
                pts = shape_points(e.shape)
                x = sum(p[0] for p in pts) / len(pts)
                y = sum(p[1] for p in pts) / len(pts)
                # "88" at 6 mm boxes the 6 mm circle: the labels' gap then keeps circles apart
                requests.append(point_label(f"step-{s.number}", "88", x, y, height))
                break
    placed = place_labels(requests, Obstacles.from_elements(elements, area), area)
    out = [StepMarker(int(p.id.split("-")[1]), p.x, p.y) for p in placed]
    return tuple(sorted(out, key=lambda m: m.step))


def tall_drawing_area(sheet: Sheet, table_w: float) -> tuple[Rect, tuple[float, float]]:
    """The area for a tall drawing (elevation over plan) and the corner of a table beside it.

    On a landscape sheet the drawing takes the full height beside the title block, above the
    scale bar's strip, and the table stands above the title block; on a portrait sheet the
    drawing takes the area above the title block less ``table_w`` at the right, where the table
    goes.
    """
    f = sheet.frame
    tb = title_block_rect(sheet)
    if sheet.width > sheet.height and tb.x - f.x > 0.45 * f.w:
        bottom = f.bottom - AREA_INSET - SCALE_BAR_STRIP
        draw = Rect(
            f.x + AREA_INSET, f.y + AREA_INSET, tb.x - f.x - 2 * AREA_INSET, bottom - f.y - AREA_INSET
        )
        return draw, (tb.x + AREA_INSET, f.y + AREA_INSET)
    area = drawing_area(sheet)
    return Rect(area.x, area.y, area.w - table_w, area.h), (area.right - table_w + 4.0, area.y)


def monge_views(
    frame: MongeFrame,
    names: tuple[str, str] = ("elevation", "plan"),
    axes: tuple[str, str, str] = ("Y", "Z", "X"),
) -> tuple[ViewInfo, ViewInfo]:
    """The two views' placement for the SVG (``data-view-NAME-origin`` …): the elevation (upper)
    view shows ``axes[0]`` to the right and ``axes[1]`` up, the plan ``axes[0]`` and ``axes[2]``
    down, each from its own ground line."""
    h, v, d = axes
    return (
        ViewInfo(names[0], (frame.x0, frame.y_elev), (f"{h}:+x", f"{v}:-y"), frame.y_elev),
        ViewInfo(names[1], (frame.x0, frame.y_plan), (f"{h}:+x", f"{d}:+y"), frame.y_plan),
    )


@record
class Arrangement:
    """Where a drawing and its results table go on a sheet: the drawing's area, the table's
    top-left corner, the scale bar's slot (x, y, the most mm it may take; ``None``: the sheet's
    default) and the room kept for labels around the fitted drawing."""

    name: str
    draw: Rect
    table_at: tuple[float, float]
    bar: tuple[float, float, float] | None = None
    margin: float = LABEL_MARGIN


def arrangements(sheet: Sheet, table_w: float, table_h: float) -> list[Arrangement]:
    """The arrangements of drawing and table worth trying on ``sheet``, in order of preference:

    - ``tall``: :func:`tall_drawing_area` (on a wide landscape sheet the drawing the full height
      beside the title block, the table above it; else the table in a column at the right);
    - ``column``: the drawing the full height of the frame at the left of the title block, the
      table, and the scale bar under it, at the top right above the title block (when they fit);
    - ``…-tight``: each with half the room kept for labels, for a drawing just too large for it
      (labels may still stand in the rest of the sheet: the room only keeps them near).

    :func:`best_arrangement` drafts on each and takes the one that gives the largest scale.
    """
    f = sheet.frame
    tb = title_block_rect(sheet)
    draw, at = tall_drawing_area(sheet, table_w)
    out = [Arrangement("tall", draw, at), Arrangement("tall-tight", draw, at, margin=LABEL_MARGIN / 2)]
    right_x = f.right - AREA_INSET - table_w
    room_above_tb = tb.y - AREA_INSET - (f.y + AREA_INSET)
    # the full frame height at the left: only beside the title block, never over it
    left_w = min(right_x, tb.x) - AREA_INSET - (f.x + AREA_INSET)
    if table_h + SCALE_BAR_STRIP + 6.0 <= room_above_tb and left_w > 40.0:
        area = Rect(f.x + AREA_INSET, f.y + AREA_INSET, left_w, f.h - 2 * AREA_INSET)
        bar = (right_x, f.y + AREA_INSET + table_h + 10.0, table_w - 20.0)
        out.append(Arrangement("column", area, (right_x, f.y + AREA_INSET), bar))
        out.append(
            Arrangement("column-tight", area, (right_x, f.y + AREA_INSET), bar, margin=LABEL_MARGIN / 2)
        )
    return out


def best_arrangement(
    run: Run,
    sheet: Sheet,
    table_w: float,
    table_h: float,
    scale: Scale | None,
    plan_views: Sequence[str] = (PLAN,),
    fit_points: bool = False,
    trial: tuple[Step, ...] | None = None,
) -> tuple[Arrangement, Placed]:
    """The arrangement (:func:`arrangements`) at which the drawing comes out largest, and the
    drawing placed on it; a forced ``scale`` takes the first arrangement it fits. An arrangement
    that leaves a labelled line wholly outside the drawing loses to one that keeps them all,
    whatever their scales: the scale is lowered before a line is declared outside. The scales are
    found from one trial drawing; the construction is drafted again only on the arrangements
    tried in that order. ``trial``: the steps drafted on :data:`TRIAL_FRAME`, when already made."""
    if trial is None:
        trial = run(TRIAL_FRAME)[0]
    fits: list[tuple[float, int, Arrangement]] = []
    first_error: UserError | None = None
    for k, arr in enumerate(arrangements(sheet, table_w, table_h)):
        try:
            fit = place_monge(run, arr.draw, scale, plan_views, fit_points, arr.margin, trial, fit_only=True)
        except UserError as exc:
            first_error = first_error or exc
            continue
        fits.append((fit.scale.model_per_mm, k, arr))
    if not fits:
        assert first_error is not None
        raise first_error
    # the largest scale first (a forced scale: the first arrangement it fits), by preference
    order = [arr for _, _, arr in (sorted(fits) if scale is None else fits)]
    placed_first: tuple[Arrangement, Placed] | None = None
    for arr in order:
        placed = place_monge(run, arr.draw, scale, plan_views, fit_points, arr.margin, trial)
        if not placed.outside:
            return arr, placed
        placed_first = placed_first or (arr, placed)
    assert placed_first is not None
    return placed_first
