"""ISO detail views ("elements on a larger scale", ISO 128-3, scales of ISO 5455): where a view
is too dense for its labels, the region is encircled on the view by a thin continuous circle
with a capital letter, and drawn enlarged, ``A (5:1)``, in clear sheet space.

:func:`find_details` looks for a crowd: a labelled point (or a step number's element) with
:data:`CROWD` or more others within :data:`CROWD_MM` mm on the sheet; given ``needs`` (how badly
each point's label fares on the view without details), the crowd whose labels fare worst first. The region is the circle
round them, the scale the smallest of :data:`SCALES` that sets its closest two points
:data:`SPREAD_MM` mm apart (the largest when none does), lowered while the enlarged circle
finds no room; the room is the nearest place to the region, inside the frame, where no line of
the view passes and no table, note, title block or scale bar stands (a summed-area table of
the line work on a :data:`CELL` mm grid). :func:`enlarge` gives the region's line work mapped
by ``centre + k · (p − source)`` and clipped to the detail's circle: segments exactly, curves
sampled finely enough to stay within :data:`SAGITTA` mm of the true curve.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment, Shape
from drafting.core.record import record
from drafting.sheet import Rect
from drafting.sheet.labels import clip_line

#: ISO 5455 enlargement scales a detail may take
SCALES = (2, 5, 10, 20, 50)
#: a crowd: this many labelled points besides one within CROWD_MM mm of it
CROWD = 4
CROWD_MM = 12.0
#: the detail's scale sets the region's closest two points at least this far apart (mm)
SPREAD_MM = 9.0
#: the enlarged circle's radius (mm) at most, and the region's on the view
MAX_RADIUS = 75.0
MIN_REGION = 4.0
#: mm the region shrinks by, each time its enlargement finds no room
SHRINK = 1.5
MAX_REGION = 16.0
#: room (mm) kept round the region's points inside its circle
REGION_PAD = 2.5
#: the caption's cap height and the gap (mm) between circle and caption
CAPTION_H = 5.0
CAPTION_GAP = 2.0
#: clear room (mm) round the detail's circle
GAP = 3.0
CELL = 3.0
#: the most (mm) a sampled curve of a detail departs from the true one
SAGITTA = 0.005
MAX_DETAILS = 2


@record
class Detail:
    """A detail view: letter, scale ``k`` (k:1 against the view), the region's centre and radius
    on the view (sheet mm), the detail's centre on the sheet, and why it was made."""

    letter: str
    k: int
    source: tuple[float, float]
    r: float
    centre: tuple[float, float]
    reason: str

    @property
    def radius(self) -> float:
        """The detail circle's radius on the sheet (mm)."""
        return self.k * self.r

    @property
    def scale_text(self) -> str:
        return f"{self.k}:1"

    def caption_box(self) -> tuple[float, float, float, float]:
        cx, cy = self.centre
        R = self.radius
        return (cx - R, cy - R - CAPTION_GAP - CAPTION_H, cx + R, cy - R - CAPTION_GAP)

    def box(self) -> tuple[float, float, float, float]:
        """The sheet room the detail takes: its circle and its caption."""
        cx, cy = self.centre
        R = self.radius
        return (cx - R, cy - R - CAPTION_GAP - CAPTION_H, cx + R, cy + R)

    def to_detail(self, x: float, y: float) -> tuple[float, float]:
        sx, sy = self.source
        return (self.centre[0] + self.k * (x - sx), self.centre[1] + self.k * (y - sy))

    def holds(self, x: float, y: float, inset: float = 0.0) -> bool:
        """Whether the view's point (x, y) lies in the encircled region (``inset`` mm inside)."""
        return math.hypot(x - self.source[0], y - self.source[1]) <= self.r - inset


class Room:
    """Where line work runs, on a grid: a summed-area table answers "is this box clear?" at once."""

    def __init__(self, polylines: Sequence[Sequence[tuple[float, float]]], frame: Rect) -> None:
        self.frame = frame
        nx, ny = int(frame.w / CELL) + 2, int(frame.h / CELL) + 2
        self.nx, self.ny = nx, ny
        grid = [[0] * nx for _ in range(ny)]
        x0, y0 = frame.x, frame.y
        for pl in polylines:
            for (ax, ay), (bx, by) in itertools.pairwise(pl):
                n = max(1, math.ceil(math.hypot(bx - ax, by - ay) / (CELL / 2)))
                for i in range(n + 1):
                    t = i / n
                    gx = int((ax + t * (bx - ax) - x0) // CELL)
                    gy = int((ay + t * (by - ay) - y0) // CELL)
                    if 0 <= gx < nx and 0 <= gy < ny:
                        grid[gy][gx] = 1
        sat = [[0] * (nx + 1) for _ in range(ny + 1)]
        for j in range(ny):
            row, above, out = grid[j], sat[j], sat[j + 1]
            acc = 0
            for i in range(nx):
                acc += row[i]
                out[i + 1] = above[i + 1] + acc
        self.sat = sat

    def clear(self, b: tuple[float, float, float, float]) -> bool:
        f = self.frame
        if b[0] < f.x or b[1] < f.y or b[2] > f.right or b[3] > f.bottom:
            return False
        i0 = max(0, int((b[0] - f.x) // CELL))
        j0 = max(0, int((b[1] - f.y) // CELL))
        i1 = min(self.nx, int((b[2] - f.x) // CELL) + 1)
        j1 = min(self.ny, int((b[3] - f.y) // CELL) + 1)
        s = self.sat
        return s[j1][i1] - s[j0][i1] - s[j1][i0] + s[j0][i0] == 0


def _meets(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def find_details(
    points: Sequence[tuple[str, float, float]],
    polylines: Sequence[Sequence[tuple[float, float]]],
    frame: Rect,
    keep_out: Sequence[Rect],
    most: int = MAX_DETAILS,
    needs: Mapping[str, float] | None = None,
) -> list[Detail]:
    """The detail views a plate needs (see the module docstring), ``most`` of them at most:
    ``points`` are the labelled points and step numbers' elements (name, x, y) on the sheet,
    ``polylines`` the view's line work, ``frame`` where details may go, ``keep_out`` what they
    keep clear of. ``needs``, by point name, how badly its label fares on the view without
    details (its leader's length beyond the shortest, :func:`drafting.sheet.detail_plan.needs`):
    the crowd whose labels fare worst is taken first, a crowd whose labels all fare well last."""
    pts = sorted(points, key=lambda p: (p[1], p[2], p[0]))
    if not any(sum(1 for q in pts if math.hypot(q[1] - p[1], q[2] - p[2]) <= CROWD_MM) > CROWD for p in pts):
        return []  # no crowd: the line work need not be indexed
    room = Room(polylines, frame)
    keep = [(r.x - GAP, r.y - GAP, r.right + GAP, r.bottom + GAP) for r in keep_out]
    taken: set[int] = set()
    out: list[Detail] = []
    for letter in "ABCDEFGH"[:most]:
        best: tuple[float, int, float, int] | None = None
        for i, (_, x, y) in enumerate(pts):
            if i in taken:
                continue
            near = [
                j for j, q in enumerate(pts) if j not in taken and math.hypot(q[1] - x, q[2] - y) <= CROWD_MM
            ]
            spread = sum(math.hypot(pts[j][1] - x, pts[j][2] - y) for j in near)
            need = round(sum(needs.get(pts[j][0], 0.0) for j in near), 3) if needs else 0.0
            key = (need, len(near), -spread, -i)
            if len(near) > CROWD and (best is None or key > best):
                best = key
        if best is None:
            break
        i = -best[3]
        x, y = pts[i][1], pts[i][2]
        crowd = [
            j for j, q in enumerate(pts) if j not in taken and math.hypot(q[1] - x, q[2] - y) <= CROWD_MM
        ]
        xs = [pts[j][1] for j in crowd]
        ys = [pts[j][2] for j in crowd]
        sx, sy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
        r = max(math.hypot(pts[j][1] - sx, pts[j][2] - sy) for j in crowd) + REGION_PAD
        r = min(max(r, MIN_REGION), MAX_REGION)
        closest = min(
            (
                math.hypot(pts[a][1] - pts[b][1], pts[a][2] - pts[b][2])
                for a in crowd
                for b in crowd
                if a < b and math.hypot(pts[a][1] - pts[b][1], pts[a][2] - pts[b][2]) > 0.5
            ),
            default=CROWD_MM,
        )
        want = next((k for k in SCALES if k * max(closest, 0.5) >= SPREAD_MM), SCALES[-1])
        detail = None
        for k in [s for s in SCALES if s <= want][::-1]:
            # at a larger scale the region may shrink to fit the sheet, while it holds a crowd
            rk = min(r, MAX_RADIUS / k)
            while detail is None:
                held = [j for j in crowd if math.hypot(pts[j][1] - sx, pts[j][2] - sy) <= rk - 1.0]
                if rk < MIN_REGION or len(held) <= CROWD:
                    break
                spot = _spot(room, keep + [d.box() for d in out], (sx, sy), k * rk)
                if spot is None:
                    rk -= SHRINK
                    continue
                names = ", ".join(sorted({pts[j][0] for j in held}))
                reason = (
                    f"{len(held)} labelled points within {rk:.1f} mm on the view ({names}), "
                    f"the closest {closest:.1f} mm apart: {k * closest:.1f} mm at {k}:1"
                )
                detail = Detail(letter, k, (round(sx, 3), round(sy, 3)), round(rk, 3), spot, reason)
                r = rk
            if detail is not None:
                break
        if detail is None:
            break
        out.append(detail)
        taken.update(j for j, q in enumerate(pts) if detail.holds(q[1], q[2]))
        keep.append(_grown((sx - r, sy - r, sx + r, sy + r), GAP))
    return out


def _grown(b: tuple[float, float, float, float], g: float) -> tuple[float, float, float, float]:
    return (b[0] - g, b[1] - g, b[2] + g, b[3] + g)


def _spot(
    room: Room, keep: Sequence[tuple[float, float, float, float]], source: tuple[float, float], R: float
) -> tuple[float, float] | None:
    """The nearest centre to ``source`` for a detail circle of radius ``R`` (with its caption)
    where no line passes and nothing kept out stands; ``None`` when there is none."""
    f = room.frame
    step = max(3.0, R / 6)
    top = R + CAPTION_GAP + CAPTION_H + GAP
    spots = []
    y = f.y + top
    while y <= f.bottom - R - GAP + 1e-9:
        x = f.x + R + GAP
        while x <= f.right - R - GAP + 1e-9:
            spots.append((math.hypot(x - source[0], y - source[1]), x, y))
            x += step
        y += step
    spots.sort()
    for _, x, y in spots:  # the nearest first: the first clear one wins
        b = (x - R - GAP, y - top, x + R + GAP, y + R + GAP)
        if room.clear(b) and not any(_meets(b, k) for k in keep):
            return (round(x, 3), round(y, 3))
    return None


# --- the enlarged line work ----------------------------------------------------------------


def _clip_segment(
    p: tuple[float, float], q: tuple[float, float], c: tuple[float, float], R: float
) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """The part of p–q inside the circle (c, R), or ``None``."""
    dx, dy = q[0] - p[0], q[1] - p[1]
    fx, fy = p[0] - c[0], p[1] - c[1]
    a = dx * dx + dy * dy
    if a == 0:
        return None
    b = 2 * (fx * dx + fy * dy)
    cc = fx * fx + fy * fy - R * R
    disc = b * b - 4 * a * cc
    if disc <= 0:
        return None
    sq = math.sqrt(disc)
    t0, t1 = max(0.0, (-b - sq) / (2 * a)), min(1.0, (-b + sq) / (2 * a))
    if t1 <= t0:
        return None
    return (p[0] + t0 * dx, p[1] + t0 * dy), (p[0] + t1 * dx, p[1] + t1 * dy)


def _sampled(shape: Shape, k: float) -> list[list[tuple[float, float]]]:
    """A curve as polylines on the view, fine enough that ``k`` times enlarged its chords stay
    within :data:`SAGITTA` mm of it."""
    if isinstance(shape, (Circle, Arc)):
        R = shape.radius * k
        step = 2 * math.acos(max(-1.0, 1 - SAGITTA / R)) if R > SAGITTA else math.pi / 2
        start, sweep = (0.0, 360.0) if isinstance(shape, Circle) else (shape.start_deg, shape.sweep_deg)
        n = max(2, math.ceil(math.radians(abs(sweep)) / step) + 1)
        c = shape.center
        pts = []
        for i in range(n):
            t = math.radians(start + sweep * i / (n - 1))
            pts.append((c.x + shape.radius * math.cos(t), c.y - shape.radius * math.sin(t)))
        return [pts]
    if isinstance(shape, Ellipse):
        a, _, _ = shape.axes()
        R = a * k
        step = 2 * math.acos(max(-1.0, 1 - SAGITTA / R)) if R > SAGITTA else math.pi / 2
        n = max(8, math.ceil(2 * math.pi / step) + 1)
        return [[(p.x, p.y) for p in (shape.at(2 * math.pi * i / (n - 1)) for i in range(n))]]
    raise TypeError(type(shape).__name__)


def enlarge(
    shape: Shape, detail: Detail, area: Rect
) -> tuple[list[tuple[float, float]], list[list[tuple[float, float]]]]:
    """The shape in the detail: (its points inside the circle, its line work as polylines clipped
    to the circle), in sheet mm."""
    d = detail
    c, R = d.centre, d.radius
    if isinstance(shape, Point):
        if d.holds(shape.x, shape.y):
            return [d.to_detail(shape.x, shape.y)], []
        return [], []
    if isinstance(shape, (Line, Ray)):
        seg = clip_line(shape, area)
        if seg is None:
            return [], []
        shape = seg
    if isinstance(shape, Segment):
        chains = [[(shape.p.x, shape.p.y), (shape.q.x, shape.q.y)]]
    elif isinstance(shape, Polyline):
        pts = [(p.x, p.y) for p in shape.points]
        chains = [[*pts, pts[0]] if shape.closed else pts]
    else:
        chains = _sampled(shape, d.k)
    # quick reject: no point of the shape's box near the region
    sx, sy = d.source
    out: list[list[tuple[float, float]]] = []
    for chain in chains:
        xs = [p[0] for p in chain]
        ys = [p[1] for p in chain]
        if min(xs) > sx + d.r or max(xs) < sx - d.r or min(ys) > sy + d.r or max(ys) < sy - d.r:
            continue
        run: list[tuple[float, float]] = []
        for a, b in itertools.pairwise(chain):
            got = _clip_segment(d.to_detail(*a), d.to_detail(*b), c, R)
            if got is None:
                if len(run) > 1:
                    out.append(run)
                run = []
                continue
            p, q = got
            if run and math.hypot(run[-1][0] - p[0], run[-1][1] - p[1]) < 1e-9:
                run.append(q)
            else:
                if len(run) > 1:
                    out.append(run)
                run = [p, q]
        if len(run) > 1:
            out.append(run)
    return [], out
