"""Automatic label placement on the sheet.

Each label is tried at candidate positions around its element, nearest first: for a point, the
eight compass positions (upper right, lower right, upper left, lower left, right, top, left,
bottom, the cartographer's order of preference) on rings of increasing distance, and sixteen
directions on the outer rings; for a line, both sides of several points along it (near its ends
first, where the paper writes ``h_ρ``); for a circle, eight points outside it. A candidate is
taken when its box

- lies inside the frame (hard),
- meets no keep-out rectangle (title block, scale bar, tables, notes; hard),
- keeps a clearance from every label placed before (hard), and
- keeps a clearance from all line work (soft: when no candidate is clear, the one touching the
  fewest strokes wins).

Line work is indexed once (:class:`Obstacles`: a grid with exact segment–box distances, not
shapely's STRtree, see there why); the candidates of a label are tried in order and the first
clear one is taken. Labels are placed in a fixed order (points, then lines, then circles; each
by natural order of element id), so the result depends only on the input. A label pushed
further than :data:`LEADER_FROM` mm from its element gets a thin leader line. Infinite lines
are clipped to the drawing area (:func:`drafting.core.clipping.clip_line`).
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Iterable, Iterator, Sequence
from typing import TYPE_CHECKING, Literal

from drafting.core.boxes import (
    seg_box_distance_le,
    seg_crosses_box,
    seg_near_box,
)
from drafting.core.clipping import clip_line as clip_line  # re-exported: drafting.render.svg imports it here
from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment, Shape
from drafting.core.record import record
from drafting.sheet import Rect

if TYPE_CHECKING:
    from drafting.tools.steps import Element

#: Ring distances (mm) from the element at which candidates are tried.
RINGS = (1.2, 2.0, 3.0, 4.5, 6.5, 9.0, 12.0, 16.0, 21.0, 27.0, 35.0, 45.0)
#: Further rings, tried only for a label none of whose :data:`RINGS` candidates is clear, in
#: sixteen directions from each of its anchors (a line's or an arc's too, not only square to
#: it): in a crowded drawing a label is led in from where there is room rather than set on a line.
FAR_RINGS = (26.0, 28.0, 30.0, 32.5, 35.0, 38.0, 41.0, 45.0, 50.0, 55.0, 62.0, 70.0, 80.0, 90.0)
#: Beyond this distance (mm) a leader line joins the label to its element.
LEADER_FROM = 6.0
#: a step number whose circle comes within this many mm of its element stands beside it: no
#: leader (one shorter than 2.5 mm would be a tick, not a leader;
#: :func:`drafting.sheet.markers.marker_leader`)
BESIDE = 3.5
#: Clearance (mm) between a label's box and line work (beyond the strokes' half-width).
CLEARANCE = 0.4
#: How near (mm) to a line's centre nothing is lettered: a wide line's half-width and the
#: clearance. Labels keep it from line work (:class:`Obstacles`), and a leader from the other
#: labels (a leader grazing a label reads as its underline).
REACH = 0.25 + CLEARANCE
#: Gap (mm) kept between two labels.
LABEL_GAP = 1.2
#: Gap (mm) kept between two labels side by side: a word space at least, or they read as one
WORD_GAP = 2.0
#: How many rings further a label is looked for when the first clear place's leader would graze
#: another label (a far label is worse than a grazed one)
GRAZE_RINGS = 3
#: Cell size (mm) of the grid index of the line work.
CELL = 8.0
#: Half the size of a point's cross (mm).
POINT_MARK = 1.0

_S = math.sqrt(0.5)
_COMPASS = ((_S, -_S), (_S, _S), (-_S, -_S), (-_S, _S), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (0.0, 1.0))
_SIXTEEN = _COMPASS + tuple(
    (math.cos(math.radians(a)), -math.sin(math.radians(a)))
    for a in (22.5, 67.5, 112.5, 157.5, 202.5, 247.5, 292.5, 337.5)
)

Kind = Literal["point", "line", "circle"]


@record
class LabelRequest:
    """A label to place: its text and where it may go.

    ``anchors`` are ``(x, y, nx, ny)``: a point of the element and the direction away from it
    the label should go; ``(nx, ny) = (0, 0)`` means any of the compass directions (a point).
    """

    id: str
    text: str
    kind: Kind
    anchors: tuple[tuple[float, float, float, float], ...]
    height: float = 3.5
    #: a step number: its box holds a circle of diameter ``height``, whose distance from the
    #: anchor sets the candidates (in sixteen directions on every ring)
    circled: bool = False
    #: how many of the anchors (the first) are the element's own; a place by a later one (the
    #: rest of a step's drawing, for a step number) costs more
    own: int = 0


@record
class PlacedLabel:
    """Where a label went: the centre of its ink box, the box (x, y, w, h), an optional leader."""

    id: str
    text: str
    kind: Kind
    x: float
    y: float
    bbox: tuple[float, float, float, float]
    height: float
    leader: tuple[tuple[float, float], tuple[float, float]] | None = None
    clear: bool = True  #: False when no candidate kept clear of the line work
    anchor: tuple[float, float] | None = None  #: the point of the element it stands for


# --- requests ------------------------------------------------------------------------------


def point_label(id: str, text: str, x: float, y: float, height: float = 3.5) -> LabelRequest:
    return LabelRequest(id, text, "point", ((x, y, 0.0, 0.0),), height)


def _left_normal(dx: float, dy: float) -> tuple[float, float]:
    n = math.hypot(dx, dy) or 1.0
    return dy / n, -dx / n


def segment_label(
    id: str,
    text: str,
    p: tuple[float, float],
    q: tuple[float, float],
    height: float = 3.5,
    at: Sequence[float] = (0.88, 0.12, 0.7, 0.3, 0.5, 0.95, 0.05, 0.8, 0.2, 0.6, 0.4),
) -> LabelRequest:
    """A label beside the segment p–q, tried at the fractions ``at`` along it, both sides."""
    nx, ny = _left_normal(q[0] - p[0], q[1] - p[1])
    anchors = []
    for t in at:
        x, y = p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])
        anchors += [(x, y, nx, ny), (x, y, -nx, -ny)]
    return LabelRequest(id, text, "line", tuple(anchors), height)


def polyline_label(
    id: str, text: str, pts: Sequence[tuple[float, float]], height: float = 3.5
) -> LabelRequest:
    """A label beside a chain of points, tried near its ends first, both sides."""
    lengths = [math.dist(a, b) for a, b in itertools.pairwise(pts)]
    total = sum(lengths) or 1.0
    anchors: list[tuple[float, float, float, float]] = []
    for t in (0.88, 0.12, 0.7, 0.3, 0.5):
        s = t * total
        for (a, b), seg in zip(itertools.pairwise(pts), lengths, strict=True):
            if s <= seg or (a, b) == (pts[-2], pts[-1]):
                f = s / seg if seg else 0.0
                x, y = a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])
                nx, ny = _left_normal(b[0] - a[0], b[1] - a[1])
                anchors += [(x, y, nx, ny), (x, y, -nx, -ny)]
                break
            s -= seg
    return LabelRequest(id, text, "line", tuple(anchors), height)


#: the angles (degrees) at which a circle's label is tried: the diagonals, the axes, then every
#: 7.5° between (a gap between the rays of a net is found where it is), outside and then inside
_CIRCLE_AT: tuple[float, ...] = (
    45,
    135,
    315,
    225,
    90,
    0,
    180,
    270,
    22.5,
    67.5,
    112.5,
    157.5,
    202.5,
    247.5,
    292.5,
    337.5,
)
_CIRCLE_AT += tuple(a for a in (k * 7.5 for k in range(48)) if a not in _CIRCLE_AT)
#: a circle this small (mm) is labelled outside only: inside, its label would hide it
INSIDE_FROM = 8.0


def circle_label(id: str, text: str, cx: float, cy: float, r: float, height: float = 3.5) -> LabelRequest:
    """A label outside the circle, tried at 45°, 135°, 315°, 225°, 90°, 0°, 180°, 270°, then
    every 7.5° between; then inside it (a circle over :data:`INSIDE_FROM` mm across)."""
    anchors = []
    for a in _CIRCLE_AT:
        c, s = math.cos(math.radians(a)), -math.sin(math.radians(a))
        anchors.append((cx + r * c, cy + r * s, c, s))
    if 2 * r > INSIDE_FROM:
        for a in _CIRCLE_AT[:16]:
            c, s = math.cos(math.radians(a)), -math.sin(math.radians(a))
            anchors.append((cx + r * c, cy + r * s, -c, -s))
    return LabelRequest(id, text, "circle", tuple(anchors), height)


def _ellipse_label(id: str, text: str, e: Ellipse, height: float) -> LabelRequest:
    anchors = []
    for k in (4, 12, 28, 20, 8, 0, 16, 24, *(k for k in range(32) if k % 4)):
        p = e.at(k * math.pi / 16)
        dx, dy = p.x - e.center.x, p.y - e.center.y
        n = math.hypot(dx, dy) or 1.0
        anchors.append((p.x, p.y, dx / n, dy / n))
    return LabelRequest(id, text, "circle", tuple(anchors), height)


def _arc_points(a: Arc, step_deg: float = 4.0) -> list[tuple[float, float]]:
    n = max(2, math.ceil(abs(a.sweep_deg) / step_deg) + 1)
    out = []
    for i in range(n):
        t = math.radians(a.start_deg + a.sweep_deg * i / (n - 1))
        out.append((a.center.x + a.radius * math.cos(t), a.center.y - a.radius * math.sin(t)))
    return out


def _arc_label(id: str, text: str, a: Arc, height: float) -> LabelRequest:
    anchors = []
    for f in (0.5, 0.8, 0.2, 1.0, 0.0):
        t = math.radians(a.start_deg + a.sweep_deg * f)
        c, s = math.cos(t), -math.sin(t)
        anchors.append((a.center.x + a.radius * c, a.center.y + a.radius * s, c, s))
    return LabelRequest(id, text, "line", tuple(anchors), height)


def request_for(element: Element, height: float, area: Rect) -> LabelRequest | None:
    """The label request for a labelled element (``None`` when it has no label)."""
    if not element.label:
        return None
    return request_for_shape(element.id, element.label, element.shape, height, area)


def request_for_shape(id: str, text: str, shape: Shape, height: float, area: Rect) -> LabelRequest | None:
    if isinstance(shape, Point):
        return point_label(id, text, shape.x, shape.y, height)
    if isinstance(shape, (Line, Ray)):
        seg = clip_line(shape, area)
        if seg is None:
            return None
        shape = seg
    if isinstance(shape, Segment):
        return segment_label(id, text, (shape.p.x, shape.p.y), (shape.q.x, shape.q.y), height)
    if isinstance(shape, Circle):
        return circle_label(id, text, shape.center.x, shape.center.y, shape.radius, height)
    if isinstance(shape, Ellipse):
        return _ellipse_label(id, text, shape, height)
    if isinstance(shape, Arc):
        return _arc_label(id, text, shape, height)
    if isinstance(shape, Polyline):
        pts = [(p.x, p.y) for p in shape.points]
        if shape.closed:
            pts.append(pts[0])
        return polyline_label(id, text, pts, height)
    raise TypeError(f"cannot label a {type(shape).__name__}")


# --- obstacles -----------------------------------------------------------------------------


def shape_coords(shape: Shape, area: Rect) -> list[list[tuple[float, float]]]:
    """The shape as polylines in sheet mm (curves sampled, infinite lines clipped to ``area``)."""
    if isinstance(shape, Point):
        m = POINT_MARK
        return [
            [(shape.x - m, shape.y), (shape.x + m, shape.y)],
            [(shape.x, shape.y - m), (shape.x, shape.y + m)],
        ]
    if isinstance(shape, (Line, Ray)):
        seg = clip_line(shape, area)
        return [] if seg is None else [[(seg.p.x, seg.p.y), (seg.q.x, seg.q.y)]]
    if isinstance(shape, Segment):
        return [[(shape.p.x, shape.p.y), (shape.q.x, shape.q.y)]]
    if isinstance(shape, Circle):
        return [_arc_points(Arc(shape.center, shape.radius, 0.0, 360.0))]
    if isinstance(shape, Arc):
        return [_arc_points(shape)]
    if isinstance(shape, Ellipse):
        return [[(p.x, p.y) for p in (shape.at(2 * math.pi * i / 72) for i in range(73))]]
    if isinstance(shape, Polyline):
        pts = [(p.x, p.y) for p in shape.points]
        return [[*pts, pts[0]] if shape.closed else pts]
    raise TypeError(f"cannot draw a {type(shape).__name__}")


class Obstacles:
    """Line work indexed for distance queries, and rectangles labels must keep out of.

    The index is a uniform grid of :data:`CELL` mm cells holding the strokes' segments (sampled
    every half cell, so a query widened by a quarter cell finds every segment near a box), and
    the test is the exact segment–box distance. A grid in plain Python rather than shapely's
    STRtree: a plate has hundreds to thousands of strokes, the answers are the same, and it
    spares the 0.1 s that importing numpy and shapely would add to every cold build.
    """

    def __init__(
        self,
        polylines: Iterable[Sequence[tuple[float, float]]] = (),
        keep_out: Iterable[Rect] = (),
        reach: float = REACH,
    ) -> None:
        self.keep_out = tuple(keep_out)
        self.reach = reach
        self._segs: list[tuple[float, float, float, float]] = []
        self._boxes: list[tuple[float, float, float, float]] = []  # each segment's (x0, y0, x1, y1)
        self._grid: dict[tuple[int, int], list[int]] = {}
        #: the same cells holding each segment's bounding box and ends (x0, y0, x1, y1, ax, ay,
        #: bx, by), for "is this box clear?": no indexing in its loop
        self._cells: dict[
            tuple[int, int], list[tuple[float, float, float, float, float, float, float, float]]
        ] = {}
        self._pending: list[Sequence[tuple[float, float]]] = list(polylines)
        self._memo: dict[tuple[float, float, float, float], bool] = {}

    @classmethod
    def from_elements(
        cls, elements: Iterable[Element], area: Rect, keep_out: Iterable[Rect] = ()
    ) -> Obstacles:
        lines: list[Sequence[tuple[float, float]]] = []
        for e in elements:
            lines.extend(shape_coords(e.shape, area))
        return cls(lines, keep_out)

    def add_lines(self, polylines: Iterable[Sequence[tuple[float, float]]]) -> None:
        """Add strokes (indexed when the next query needs them)."""
        self._pending.extend(polylines)
        self._memo.clear()

    def _index(self) -> None:
        polylines, self._pending = self._pending, []
        grid, segs, boxes, c = self._grid, self._segs, self._boxes, CELL
        half = c / 2
        for pl in polylines:
            for (ax, ay), (bx, by) in itertools.pairwise(pl):
                k = len(segs)
                segs.append((ax, ay, bx, by))
                boxes.append((min(ax, bx), min(ay, by), max(ax, bx), max(ay, by)))
                n = max(1, math.ceil(math.hypot(bx - ax, by - ay) / half))
                cells = {
                    (math.floor((ax + (bx - ax) * i / n) / c), math.floor((ay + (by - ay) * i / n) / c))
                    for i in range(n + 1)
                }
                item = (*boxes[k], ax, ay, bx, by)
                for cell in cells:
                    grid.setdefault(cell, []).append(k)
                    self._cells.setdefault(cell, []).append(item)

    def _near(self, b: tuple[float, float, float, float]) -> set[int]:
        if self._pending:
            self._index()
        c = CELL
        m = self.reach + c / 4
        out: set[int] = set()
        grid = self._grid
        for i in range(math.floor((b[0] - m) / c), math.floor((b[2] + m) / c) + 1):
            for j in range(math.floor((b[1] - m) / c), math.floor((b[3] + m) / c) + 1):
                ks = grid.get((i, j))
                if ks:
                    out.update(ks)
        return out

    def count(self, box: tuple[float, float, float, float], stop_at: int = 0) -> int:
        """How many stroke segments come within the reach of the box (x0, y0, x1, y1).

        With ``stop_at`` > 0, counting stops there (``count(b, 1) == 0`` asks "is b clear?").
        """
        segs, boxes, r = self._segs, self._boxes, self.reach
        x0, y0, x1, y1 = box[0] - r, box[1] - r, box[2] + r, box[3] + r
        if stop_at == 1:  # "is the box clear?": the first stroke near it answers, no set needed
            if self._pending:
                self._index()
            c = CELL
            m = r + c / 4
            cells = self._cells
            floor = math.floor
            bx0, by0, bx1, by1 = box
            for i in range(floor((bx0 - m) / c), floor((bx1 + m) / c) + 1):
                for j in range(floor((by0 - m) / c), floor((by1 + m) / c) + 1):
                    got = cells.get((i, j))
                    if got is None:
                        continue
                    for sx0, sy0, sx1, sy1, ax, ay, bx, by in got:
                        if sx0 > x1 or sx1 < x0 or sy0 > y1 or sy1 < y0:
                            continue
                        if seg_near_box(ax, ay, bx, by, bx0, by0, bx1, by1, r):
                            return 1
            return 0
        n = 0
        for k in self._near(box):  # the count does not depend on the order
            sx0, sy0, sx1, sy1 = boxes[k]
            if sx0 > x1 or sx1 < x0 or sy0 > y1 or sy1 < y0:
                continue  # the first, cheapest test of seg_box_distance_le, without the call
            ax, ay, bx, by = segs[k]
            if seg_near_box(ax, ay, bx, by, box[0], box[1], box[2], box[3], r):
                n += 1
                if stop_at and n >= stop_at:
                    break
        return n

    def clear(self, box: tuple[float, float, float, float]) -> bool:
        """``count(box, 1) == 0``, remembered: the layouts a plate tries (with details and
        without, :class:`Layered`) ask it of the same candidate boxes again and again."""
        got = self._memo.get(box)
        if got is None:
            got = self._memo[box] = self.count(box, 1) == 0
        return got

    def segments_near(
        self, box: tuple[float, float, float, float], reach: float
    ) -> list[tuple[float, float, float, float]]:
        """The stroke segments (ax, ay, bx, by) whose bounding boxes come within ``reach`` (not above
        the index's) of the box (x0, y0, x1, y1), in index order."""
        x0, y0, x1, y1 = box[0] - reach, box[1] - reach, box[2] + reach, box[3] + reach
        boxes = self._boxes
        return [
            self._segs[k]
            for k in sorted(self._near(box))
            if not (boxes[k][0] > x1 or boxes[k][2] < x0 or boxes[k][1] > y1 or boxes[k][3] < y0)
        ]

    def hits(self, boxes: Sequence[tuple[float, float, float, float]]) -> list[int]:
        """For each box (x0, y0, x1, y1), how many stroke segments come within the reach of it."""
        return [self.count(b) for b in boxes]


# --- placement -----------------------------------------------------------------------------


def natural_order(key: str) -> tuple[tuple[int, int | str], ...]:
    return tuple((0, int(t)) if t.isdigit() else (1, t) for t in re.findall(r"\d+|\D+", key))


_ORDER = {"point": 0, "line": 1, "circle": 2}


def _directions(nx: float, ny: float, ring: int) -> Sequence[tuple[float, float]]:
    if nx == 0 and ny == 0:
        return _SIXTEEN
    return ((nx, ny),)


def _box_for(x: float, y: float, ux: float, uy: float, d: float, w: float, h: float) -> tuple[float, float]:
    """Centre of a w × h box whose nearest corner (or edge) is ``d`` from (x, y) towards (ux, uy)."""
    sx = (1 if ux > 0 else -1) if abs(ux) > 0.38 else 0
    sy = (1 if uy > 0 else -1) if abs(uy) > 0.38 else 0
    return x + d * ux + sx * w / 2, y + d * uy + sy * h / 2


def leader_for(
    ax: float, ay: float, b: tuple[float, float, float, float], d: float
) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """The leader of a label placed ``d`` mm from its anchor: from the element's anchor to the
    nearest point of the box, stopping short of both; ``None`` when the label stands close."""
    if d < LEADER_FROM:
        return None
    nx_, ny_ = min(max(ax, b[0]), b[2]), min(max(ay, b[1]), b[3])
    L = math.hypot(nx_ - ax, ny_ - ay)
    if L <= 2.0:
        return None
    f0, f1 = 1.0 / L, (L - 0.5) / L
    return (
        (round(ax + f0 * (nx_ - ax), 3), round(ay + f0 * (ny_ - ay), 3)),
        (round(ax + f1 * (nx_ - ax), 3), round(ay + f1 * (ny_ - ay), 3)),
    )


#: a leader may not run along line work: at most this many of its points 1 mm apart in a row
#: within :data:`ALONG_REACH` mm of a stroke (a line crossed at an angle gives one or two)
ALONG_RUN = 3
ALONG_REACH = 0.35
#: leaders shorter than this (mm) are not tested: they plainly end at their element
ALONG_FROM = 10
#: a stroke crossing a leader at more than 25° stays within ALONG_REACH of it for under
#: 2 · 0.35 / sin 25° ≈ 1.7 mm: only strokes nearer its course are sampled against it
ALONG_SIN = math.sin(math.radians(25.0))


def leader_runs_along(
    cand: tuple[float, float, float, float, float], b: tuple[float, float, float, float], obstacles: Obstacles
) -> bool:
    """Whether the leader a candidate would need runs along a drawn line, where it would read as
    part of that line (a θ led in 30 mm along the line beside it), past its first 2 mm."""
    _, _, d, ax, ay = cand
    leader = leader_for(ax, ay, b, d)
    if leader is None:
        return False
    (x0, y0), (x1, y1) = leader
    n = int(math.hypot(x1 - x0, y1 - y0))
    if n < ALONG_FROM:
        return False
    r = ALONG_REACH
    ux, uy = (x1 - x0) / n, (y1 - y0) / n  # about a unit vector: only a ratio is compared
    near = []
    for seg in obstacles.segments_near((min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)), r):
        dx, dy = seg[2] - seg[0], seg[3] - seg[1]
        # only a stroke within 25° of the leader's course keeps near it for over ALONG_RUN mm
        if abs(ux * dy - uy * dx) <= ALONG_SIN * math.hypot(ux, uy) * math.hypot(dx, dy):
            near.append(seg)
    if not near:
        return False
    run = 0
    for k in range(2, n + 1):
        t = k / n
        px, py = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
        at = (px, py, px, py)
        if any(seg_box_distance_le(ax, ay, bx, by, at, r) for ax, ay, bx, by in near):
            run += 1
            if run > ALONG_RUN:
                return True
        else:
            run = 0
    return False


def _leader_crosses(
    cand: tuple[float, float, float, float, float],
    b: tuple[float, float, float, float],
    boxes: Sequence[tuple[float, float, float, float]],
    reach: float = 0.0,
) -> bool:
    """Whether the leader a candidate would need runs through one of ``boxes`` (the labels
    placed before it, the step numbers and the other keep-out rectangles); with ``reach``,
    whether it comes nearer to one than that (a leader grazing a label reads as its underline)."""
    _, _, d, ax, ay = cand
    leader = leader_for(ax, ay, b, d)
    if leader is None:
        return False
    (x0, y0), (x1, y1) = leader
    r = reach
    lx0, lx1 = (x0 - r, x1 + r) if x0 <= x1 else (x1 - r, x0 + r)
    ly0, ly1 = (y0 - r, y1 + r) if y0 <= y1 else (y1 - r, y0 + r)
    for o in boxes:  # a box apart from the leader's own box cannot meet it: skipped inline
        if o[0] > lx1 or o[2] < lx0 or o[1] > ly1 or o[3] < ly0:
            continue
        if (
            seg_near_box(x0, y0, x1, y1, o[0], o[1], o[2], o[3], r)
            if r
            else seg_crosses_box(x0, y0, x1, y1, o)
        ):
            return True
    return False


def _next_ring(rings: Sequence[float], d: float) -> float:
    """The ring :data:`GRAZE_RINGS` after the one at ``d`` mm (the last if there are fewer)."""
    later = [r for r in rings if r > d]
    return later[min(GRAZE_RINGS, len(later)) - 1] if later else d


def candidates(
    req: LabelRequest, w: float, h: float, rings: Sequence[float], far: bool
) -> Iterator[tuple[float, float, float, float, float]]:
    """A label's candidate centres (cx, cy, ring distance, anchor x, anchor y), nearest ring first;
    ``far``: in sixteen directions from every anchor."""
    if req.circled:
        r = req.height / 2
        own = req.own or len(req.anchors)
        for d in rings:
            for k, (ax, ay, _, _) in enumerate(req.anchors):
                # by the rest of its step's drawing, whose points lie close, eight directions
                for ux, uy in _SIXTEEN if k < own else _COMPASS:
                    yield ax + (d + r) * ux, ay + (d + r) * uy, d, ax, ay
        return
    for ring, d in enumerate(rings):
        for ax, ay, nx, ny in req.anchors:
            for ux, uy in _SIXTEEN if far else _directions(nx, ny, ring):
                cx, cy = _box_for(ax, ay, ux, uy, d, w, h)
                yield cx, cy, d, ax, ay


def _meets_any(
    b: tuple[float, float, float, float],
    others: Sequence[tuple[float, float, float, float]],
    gap: float,
    gap_x: float | None = None,
) -> bool:
    """Whether the box ``b`` overlaps one of ``others`` grown by ``gap`` (across by ``gap_x``, if
    given) (a plain loop: it runs for every candidate of every label)."""
    gx = gap if gap_x is None else gap_x
    x0, y0, x1, y1 = b[0] - gx, b[1] - gap, b[2] + gx, b[3] + gap
    for o in others:  # noqa: SIM110 - a loop: any() over a generator costs a frame per box
        if x0 < o[2] and o[0] < x1 and y0 < o[3] and o[1] < y1:
            return True
    return False
