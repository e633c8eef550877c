"""Placing a Monge construction on the sheet: scale, view origins, no overlap between views.

A construction is a function of its :class:`~drafting.dg.monge.MongeFrame`. :func:`place_monge` runs
it once on a trial frame (1 model unit = 1 mm, both ground lines at 0) to learn how far each view
reaches, then chooses the scale (the largest ISO 5455 scale that fits, or the forced one), stacks
the elevation above the plan — sharing the ground line when they do not overlap, on two parallel
ground lines joined by the recall lines when they would — centres the drawing in its area, and
runs the construction again on that frame. Only extents travel from the trial run to the final
one: the construction itself is drafted afresh.

:func:`drafting.sheet.free_layout.place_free` (the Hashish & Shebl plate's layout) fits the
drawing into the free room of the sheet instead; :mod:`drafting.sheet.markers` places the
circled step numbers.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence

from drafting.core.clipping import clip_segment
from drafting.core.errors import UserError
from drafting.core.geometry import Arc, Circle, Ellipse, Point, Polyline, Segment
from drafting.core.record import record, replace
from drafting.dg.monge import PLAN, MongeFrame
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
from drafting.sheet.plate import ViewInfo
from drafting.tools.steps import Element, LineClass, Step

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
    up = union_of(upper)
    lo = union_of(lower)
    stacked = up is not None and lo is not None and lo.y0 < up.y1
    width = union_of([b for b in (up, lo) if b is not None])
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
        up_f = union_of([b for v, b in final_boxes.items() if v not in plan_views])
        lo_f = union_of([b for v, b in final_boxes.items() if v in plan_views])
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
    final = union_of(list(extents(e for st in steps for e in st.elements).values()))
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
    regions = regions or {}

    def clip(e: Element, seg: Segment) -> Segment | None:
        return clip_segment(seg, area if e.cls is LineClass.RECALL else regions.get(seg.view, area))

    return cut_segments(steps, clip)


def cut_segments(steps: Sequence[Step], cut: Callable[[Element, Segment], Segment | None]) -> Clipped:
    """The steps with every segment ``e`` replaced by ``cut(e, segment)``: the same segment (kept
    as drawn), a shorter one (its label counted as cut) or ``None`` (dropped, its label counted as
    outside)."""
    out = []
    cut_labels: list[str] = []
    outside: list[str] = []
    for s in steps:
        kept = []
        for e in s.elements:
            if isinstance(e.shape, Segment):
                seg = cut(e, e.shape)
                if seg is None:
                    if e.label:
                        outside.append(e.label)
                    continue
                if seg is not e.shape:
                    if e.label:
                        cut_labels.append(e.label)
                    e = replace(e, shape=seg)
            kept.append(e)
        out.append(replace(s, elements=tuple(kept)))
    return Clipped(tuple(out), tuple(cut_labels), tuple(outside))


def union_of(boxes: Sequence[Rect | None]) -> Rect | None:
    out: Rect | None = None
    for b in boxes:
        if b is not None:
            out = b if out is None else out.union(b)
    return out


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
