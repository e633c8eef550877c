"""A line and a plane: lines of space, the principal lines of a plane, the piercing point.

Built only from the instruments of :class:`~drafting.tools.instruments.Drafter` and the recall lines of
:class:`~drafting.dg.monge.MongeFrame`:

- :class:`SpaceLine`, :func:`join`: a line by its two projections;
- :func:`horizontal`, :func:`frontal`: the principal lines of a plane given by three points;
- :func:`pierce`: where a line meets a plane given by lines of it, by a projecting plane through
  the line;
- :func:`set_square`, :func:`draw_beyond`, :func:`segment_past`: a line drawn in parts, hidden
  where a plane face covers it.

The views derived by folds (true length, point view, edge view) are in :mod:`drafting.dg.views`,
which re-exports every public name of this module.

Textbook: Monge, *Géométrie descriptive* (1799), §§ 20–27 for horizontals, frontals and the
piercing point; Wellman, *Technical Descriptive Geometry* (1957), on visibility.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations, pairwise

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Line, Point
from drafting.core.record import record
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

C = LineClass

#: Below this |sin| of the angle between two lines, an intersection is not used for a choice.
GLANCING = 0.02


def _sin(a: Line, b: Line) -> float:
    (ax, ay), (bx, by) = a.direction, b.direction
    return abs(ax * by - ay * bx)


# ----------------------------------------------------------------------------------------------
# lines in space and the principal lines of a plane


@record
class SpaceLine:
    """A line of space by its two projections: ``plan`` and ``elev`` (neither a point)."""

    plan: Line
    elev: Line

    def __post_init__(self) -> None:
        if self.plan.view != PLAN or self.elev.view != ELEVATION:
            raise GeometryError(f"a line of space needs a plan and an elevation line, got {self}")


def join(
    d: Drafter, P: Proj, Q: Proj, cls: LineClass = C.CONSTRUCTION, label: str | None = None
) -> SpaceLine:
    """The line PQ by its projections P′Q′ and P″Q″, drawn as far as they are used (``label``:
    the line's name, primed in each view)."""
    for a, b, view in ((P.plan, Q.plan, "plan"), (P.elev, Q.elev, "elevation")):
        if g.distance(a, b) <= g.TOL * g._scale(a, b):
            raise GeometryError(
                f"the {view} of line {label or 'PQ'} is a point: give it by two points with distinct projections"
            )
    return SpaceLine(
        d.line_through(P.plan, Q.plan, cls, f"{label}′" if label else None),
        d.line_through(P.elev, Q.elev, cls, f"{label}″" if label else None),
    )


@record
class Principal:
    """A horizontal (or frontal) line of a plane: through the vertex ``at`` and the point
    ``other`` where it meets the opposite side, by its projections ``line``."""

    at: Proj
    other: Proj
    line: SpaceLine


def _principal(
    d: Drafter, frame: MongeFrame, pts: tuple[Proj, Proj, Proj], view: str, label: str, cls: LineClass
) -> Principal:
    """A line of the plane through the three points, parallel to the projection plane paired with
    ``view``: drawn parallel to the ground line in ``view`` through a vertex M, to where it meets the
    opposite side XY; that point recalled into the other view and joined to M there.

    M is the vertex of middle level (the line then meets the side between its ends); on a tie, or
    where the opposite side's other projection runs along the recall lines (a profile line), the
    vertex whose side is cut at the better angle — the draughtsman's look at the sheet.
    """
    ground = frame.ground_elev if view == ELEVATION else frame.ground_plan
    here = [P.elev if view == ELEVATION else P.plan for P in pts]
    there = [P.plan if view == ELEVATION else P.elev for P in pts]
    levels = [ground.side(p) for p in here]  # compared on the sheet, not read
    if max(levels) - min(levels) <= g.TOL * g._scale(*here):
        kind = "horizontal" if view == ELEVATION else "frontal"
        what = "elevation" if view == ELEVATION else "plan"
        raise Parallel(f"the plane is {kind}: its {what} is a line parallel to the ground line")
    middle = sorted(range(3), key=lambda k: levels[k])[1]
    best: tuple[float, int] | None = None
    for m in range(3):
        x, y = (m + 1) % 3, (m + 2) % 3
        if g.distance(here[x], here[y]) == 0 or g.distance(there[x], there[y]) == 0:
            continue
        lo, hi = sorted((levels[x], levels[y]))
        inside = 1.0 if lo <= levels[m] <= hi or m == middle else 0.5
        score = inside * abs(Line(here[x], here[y]).direction[1]) * abs(Line(there[x], there[y]).direction[0])
        if best is None or score > best[0]:
            best = (score, m)
    if best is None or best[0] <= 0:
        raise Parallel("no side of the triangle can be cut by a line parallel to the ground line")
    m = best[1]
    x, y = (m + 1) % 3, (m + 2) % 3
    first = d.parallel(ground, here[m], cls, label + ("″" if view == ELEVATION else "′"))
    P_here = d.intersect(first, d.line_through(here[x], here[y]), cls=C.CONSTRUCTION)
    P_there = d.intersect(frame.recall(d, P_here), d.line_through(there[x], there[y]), cls=C.CONSTRUCTION)
    second = d.ruler(there[m], P_there, cls, label + ("′" if view == ELEVATION else "″"))
    d.extend(first, P_here)
    M = pts[m]
    if view == ELEVATION:
        return Principal(M, Proj(P_there, P_here), SpaceLine(second, first))
    return Principal(M, Proj(P_here, P_there), SpaceLine(first, second))


def horizontal(
    d: Drafter,
    frame: MongeFrame,
    A: Proj,
    B: Proj,
    C_: Proj,
    *,
    label: str = "h",
    cls: LineClass = C.CONSTRUCTION,
) -> Principal:
    """A horizontal h of the plane ABC: in the elevation parallel to the ground line through the
    vertex of middle height, to where it meets the opposite side; that point recalled into the
    plan gives h′. Raises :class:`Parallel` for a horizontal plane (its every line is one)."""
    h = _principal(d, frame, (A, B, C_), ELEVATION, label, cls)
    d.note(f"horizontal {label} of the plane")
    return h


def frontal(
    d: Drafter,
    frame: MongeFrame,
    A: Proj,
    B: Proj,
    C_: Proj,
    *,
    label: str = "f",
    cls: LineClass = C.CONSTRUCTION,
) -> Principal:
    """A frontal f of the plane ABC: in the plan parallel to the ground line through the vertex
    of middle depth, to where it meets the opposite side; that point recalled into the elevation
    gives f″. Raises :class:`Parallel` for a frontal plane."""
    f = _principal(d, frame, (A, B, C_), PLAN, label, cls)
    d.note(f"frontal {label} of the plane")
    return f


# ----------------------------------------------------------------------------------------------
# a line pierces a plane


def _candidate(through: Line, line: SpaceLine, view: str) -> tuple[Point, Point, float] | None:
    """Where the projecting plane through ``through`` (in ``view``) cuts ``line``: the point in
    ``view`` and its recall onto the line's other projection, with a conditioning factor; None
    where the lines (nearly) run together."""
    mine, other = (line.plan, line.elev) if view == PLAN else (line.elev, line.plan)
    s1 = _sin(through, mine)
    s2 = abs(other.direction[0])  # recall lines are perpendicular to the ground line: vertical
    if s1 < GLANCING or s2 < GLANCING:
        return None
    p = g.intersect_lines(through, mine)
    q = g.intersect_lines(Line(p.in_view(other.view), p.moved(0, 10).in_view(other.view)), other)
    return p, q, s1 * s2


@record
class _Box:
    """The sheet box around some points (both views together: they share the sheet)."""

    x0: float
    x1: float
    y0: float
    y1: float

    @classmethod
    def around(cls, pts: Sequence[Point]) -> _Box:
        return cls(min(p.x for p in pts), max(p.x for p in pts), min(p.y for p in pts), max(p.y for p in pts))

    @property
    def size(self) -> float:
        return max(1e-9, self.x1 - self.x0, self.y1 - self.y0)

    def outside(self, p: Point) -> float:
        dx = max(self.x0 - p.x, 0.0, p.x - self.x1)
        dy = max(self.y0 - p.y, 0.0, p.y - self.y1)
        return float(dx + dy)


@record
class Piercing:
    """Where a line meets a plane: ``point``, and the projecting plane used — ``view`` is the
    view in which it is edge-on (its trace there is the line's projection) and ``marks`` the
    points 1, 2 on that projection."""

    point: Proj
    view: str
    marks: tuple[Point, Point]


def pierce(
    d: Drafter,
    frame: MongeFrame,
    line: SpaceLine,
    plane: Sequence[SpaceLine],
    *,
    label: str = "",
    cls: LineClass = C.RESULT,
    numbers: tuple[str, str] = ("1", "2"),
) -> Piercing:
    """Where ``line`` meets the plane that contains the lines ``plane`` (at least two of them).

    By a projecting plane through the line (Monge §§ 23–24): the vertical one, whose plan is the
    line's plan, or the one perpendicular to the vertical plane, whose elevation is the line's
    elevation — whichever cuts the plane in a better-conditioned line. That projection meets two
    lines of the plane in points 1 and 2, recalled onto their other projections; the line 1–2 there
    (the cut of the projecting plane with the plane) meets the line's other projection in the
    piercing point, which is recalled back. The choice of the projecting plane and of the two lines
    is the draughtsman's look at the sheet: points 1 and 2 well apart, on the figure rather than
    far off it, cut at fair angles. Returns the point, the view of the projecting plane and the points 1, 2 there.
    """
    best: tuple[float, str, int, int] | None = None
    profile = True
    for view in (PLAN, ELEVATION):
        through, other_proj = (line.plan, line.elev) if view == PLAN else (line.elev, line.plan)
        recall_ok = abs(through.direction[0])  # the piercing point is recalled back onto it
        if recall_ok < GLANCING:
            continue
        profile = False
        cands = [_candidate(through, ln, view) for ln in plane]
        box = _Box.around([p for ln in plane for p in (ln.plan.p, ln.plan.q, ln.elev.p, ln.elev.q)])
        for i, j in combinations(range(len(plane)), 2):
            ci, cj = cands[i], cands[j]
            if ci is None or cj is None:
                continue
            sep = g.distance(ci[1], cj[1])
            if sep <= g.TOL * g._scale(ci[1], cj[1]):
                continue
            crossing = _sin(Line(ci[1], cj[1]), other_proj)
            if crossing <= g.TOL:
                continue
            # points 1, 2 far off the figure make a drawing that no longer fits the sheet
            off = sum(box.outside(p) for p in (ci[0], ci[1], cj[0], cj[1]))
            near = (1.0 + off / box.size) ** -2
            score = min(sep / box.size, 1.0) * min(ci[2], cj[2]) * crossing * recall_ok * near
            if best is None or score > best[0]:
                best = (score, view, i, j)
    name = f"the line (to pierce in {label}) " if label else "the line "
    if profile:
        raise GeometryError(
            f"{name}is a profile line (both projections perpendicular to the ground line): "
            "no projecting plane through it can be recalled; use a profile view"
        )
    if best is None:
        raise Parallel(
            f"{name}is parallel to the plane, or no projecting plane through it cuts two of the given "
            "lines of the plane in distinct points: no piercing point found; give another line of the plane"
        )
    _, view, i, j = best
    through, other_proj = (line.plan, line.elev) if view == PLAN else (line.elev, line.plan)
    to_other = frame.to_elev if view == PLAN else frame.to_plan
    marks = ("′", "″") if view == PLAN else ("″", "′")
    ends, marks_at = [], []
    for k, n in zip((i, j), numbers, strict=True):
        ln = plane[k]
        mine, other = (ln.plan, ln.elev) if view == PLAN else (ln.elev, ln.plan)
        p = d.intersect(through, mine, label=f"{n}{marks[0]}", cls=C.CONSTRUCTION)
        marks_at.append(p)
        ends.append(to_other(d, p, other, label=f"{n}{marks[1]}", cls=C.CONSTRUCTION))
    cut = d.ruler(ends[0], ends[1], C.CONSTRUCTION)
    x_other = d.intersect(cut, other_proj, label=f"{label}{marks[1]}" if label else None, cls=cls)
    back_to = frame.to_plan if view == PLAN else frame.to_elev
    x_mine = back_to(d, x_other, through, label=f"{label}{marks[0]}" if label else None, cls=cls)
    d.note(
        f"{label or 'the piercing point'} by the projecting plane through the line's "
        f"{'plan' if view == PLAN else 'elevation'}"
    )
    point = Proj(x_mine, x_other) if view == PLAN else Proj(x_other, x_mine)
    return Piercing(point, view, (marks_at[0], marks_at[1]))


def set_square(d: Drafter, line: Line, through: Point, label: str = "") -> Line:
    """The perpendicular to ``line`` through a point, with the set square, *not drawn*: for a line
    whose drawing the caller decides afterwards (a result drawn with its visibility, and only the
    rest of it as a construction line, e.g. with :func:`draw_beyond`)."""
    g.same_view(line.p, through)
    ux, uy = line.direction
    d.note(f"{label or 'a line'}: the perpendicular to the line through the point (set square)")
    return d.line_through(through, through.moved(-10 * uy, 10 * ux), perpendicular_to=line, draw=False)


def draw_beyond(
    d: Drafter,
    p: Point,
    q: Point,
    reach: Sequence[Point],
    cls: LineClass = C.CONSTRUCTION,
    label: str | None = None,
) -> None:
    """Draw the line pq outside the segment pq on to the farthest of the points ``reach`` (points
    of the line) on either side: the construction part of a line whose segment pq is drawn
    otherwise."""
    line = Line(p, q)
    end = line.param(q)
    before = [r for r in reach if line.param(r) < 0]
    after = [r for r in reach if line.param(r) > end]
    if before:
        d.segment(min(before, key=line.param), p, cls, label)
        label = None
    if after:
        d.segment(q, max(after, key=line.param), cls, label)


# ----------------------------------------------------------------------------------------------
# visibility


def _inside(p: Point, face: Sequence[Point]) -> bool:
    sides = [Line(face[k], face[(k + 1) % len(face)]).side(p) for k in range(len(face))]
    return all(s >= 0 for s in sides) or all(s <= 0 for s in sides)


def segment_past(
    d: Drafter,
    p: Point,
    q: Point,
    face: Sequence[Point],
    behind: bool,
    cls: LineClass = C.RESULT,
    label: str | None = None,
) -> tuple[tuple[Point, Point, bool], ...]:
    """Draw the segment pq of one view past an opaque plane face (a convex polygon of that view).

    ``behind``: the segment lies behind the face as this view sees it (the draughtsman's decision
    from the other view). Then the part of pq whose projection falls inside the face is hidden
    (thin dashed) and the rest is drawn in ``cls``; the pieces meet where pq crosses the face's
    sides. Returns the pieces as (from, to, hidden); ``label`` goes on the longest visible one.
    """
    if not behind or g.distance(p, q) == 0:
        d.segment(p, q, cls, label)
        return ((p, q, False),)
    pq = Line(p, q)
    length = pq.param(q)
    cuts: list[tuple[float, Point]] = [(0.0, p), (length, q)]
    for k in range(len(face)):
        a, b = face[k], face[(k + 1) % len(face)]
        edge = Line(a, b)
        if _sin(pq, edge) <= g.TOL:
            continue
        x = g.intersect_lines(pq, edge)  # where the draughtsman sees pq cross the side
        t, u = pq.param(x), edge.param(x)
        if 0 < t < length and 0 <= u <= edge.param(b):
            x = d.intersect(pq, edge)  # the crossing, found with the ruler on the face's side
            cuts.append((pq.param(x), x))
    cuts.sort(key=lambda c: c[0])
    pieces = []
    for (t0, a), (t1, b) in pairwise(cuts):
        if t1 - t0 <= g.TOL * max(1.0, length):
            continue
        pieces.append((a, b, _inside(pq.at((t0 + t1) / 2), face)))
    visible = [pc for pc in pieces if not pc[2]]
    longest = max(visible, key=lambda pc: g.distance(pc[0], pc[1])) if visible else None
    for a, b, hidden in pieces:
        d.segment(a, b, C.HIDDEN if hidden else cls, label if (a, b, hidden) == longest else None)
    return tuple(pieces)
