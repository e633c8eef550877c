"""Auxiliary views and the principal lines of a plane: the working tools of the classic problems.

Built only from the instruments of :class:`~drafting.instruments.Drafter` and the Monge operations
:func:`~drafting.monge.aux_view`, :func:`~drafting.monge.project` and :func:`~drafting.monge.back`
(the change of projection plane, Olivier's *changement de plan*):

- :func:`fold_parallel`, :func:`fold_perpendicular`: a new fold line drawn parallel or perpendicular
  to a line of a view, clear of the points already drawn;
- :class:`Chain`: a principal view and the auxiliary views derived from it one after the other;
  :meth:`Chain.project` takes a given point through every view;
- :func:`true_length_view` (one new view, fold parallel to the line's projection) and
  :func:`point_view` (a second one, fold perpendicular to the true length);
- :func:`horizontal`, :func:`frontal`: the principal lines of a plane given by three points;
  :func:`edge_view`: the view along a horizontal, in which the plane shows as a line;
- :class:`SpaceLine`, :func:`join` and :func:`pierce`: a line by its two projections, and where
  it meets a plane given by lines of it, by a projecting plane through the line.

Textbook: Wellman, *Technical Descriptive Geometry* (1957), the four fundamental views (true
length and point view of a line, edge view and true size of a plane); Monge, *Géométrie
descriptive* (1799), §§ 20–27 for horizontals, frontals and the piercing point.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import combinations, pairwise

from drafting import geometry as g
from drafting.errors import GeometryError, Parallel
from drafting.geometry import Line, Point
from drafting.instruments import Drafter
from drafting.monge import ELEVATION, PLAN, MongeFrame, Proj, View, aux_view, back, project
from drafting.steps import LineClass

C = LineClass

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")

#: Below this |sin| of the angle between two lines, an intersection is not used for a choice.
GLANCING = 0.02


def sub(k: int) -> str:
    """``12`` → ``"₁₂"``: the subscript of the k-th auxiliary view's labels."""
    return str(k).translate(_SUB)


def _left(line: Line) -> tuple[float, float]:
    ux, uy = line.direction
    return uy, -ux  # the left of p→q on a y-down sheet


def _sin(a: Line, b: Line) -> float:
    (ax, ay), (bx, by) = a.direction, b.direction
    return abs(ax * by - ay * bx)


# ----------------------------------------------------------------------------------------------
# fold lines


def _fold(
    d: Drafter,
    name: str,
    base: View,
    ref: Line,
    at: Point,
    away_from: Point,
    label: str | None,
    perpendicular: bool,
    length_mm: float,
) -> View:
    """The fold of a new view: the set-square line through the freely chosen point ``at``, parallel
    (or perpendicular) to ``ref``. It is drawn directed with ``away_from`` on its left — the way
    :func:`~drafting.monge.aux_view` directs the fold it projects from — so that every recall line
    projected later extends the drawn line."""
    square = d.perpendicular if perpendicular else d.parallel
    for r in (ref, Line(ref.q, ref.p)):
        ux, uy = r.direction
        dx, dy = (-uy, ux) if perpendicular else (ux, uy)
        if Line(at, at.moved(dx, dy)).side(away_from) > 0:
            break
    # drawn ``length_mm`` on from the chosen point, so that its label finds room beside it
    fold = square(r, at, C.REFERENCE, label, reach=at.moved(length_mm * dx, length_mm * dy))
    view = aux_view(name, base, fold.q, fold.p, away_from)
    d.note(f"fold line {label or name} between views {base.name} and {name}")
    return view


def fold_parallel(
    d: Drafter,
    base: View,
    a: Point,
    b: Point,
    name: str,
    *,
    away_from: Point,
    clear_of: Sequence[Point] = (),
    gap_mm: float = 12.0,
    label: str | None = None,
) -> View:
    """A new view whose fold is drawn parallel to the line ab of ``base`` (set square on ab).

    The fold goes through a point chosen freely on the side of ab away from ``away_from``,
    ``gap_mm`` beyond the farthest of ``clear_of`` on that side (at least ``gap_mm`` from ab):
    where the fold is drawn changes no result, only where the new view lands on the sheet.
    """
    line = Line(a, b)
    side = -1.0 if line.side(away_from) > 0 else 1.0
    reach = max([0.0, *(side * line.side(p) for p in clear_of)]) + gap_mm
    lx, ly = _left(line)
    at = d.free(a.moved(side * reach * lx, side * reach * ly))
    return _fold(d, name, base, line, at, away_from, label, perpendicular=False, length_mm=g.distance(a, b))


def fold_perpendicular(
    d: Drafter,
    base: View,
    a: Point,
    b: Point,
    name: str,
    *,
    clear_of: Sequence[Point] = (),
    gap_mm: float = 12.0,
    label: str | None = None,
) -> View:
    """A new view whose fold is drawn perpendicular to the line ab of ``base``, through a point
    chosen freely on ab beyond b (seen from a), ``gap_mm`` past the farthest of ``clear_of`` (and
    of b) along a→b."""
    line = Line(a, b)
    t = max(line.param(p) for p in (b, *clear_of)) + gap_mm
    at = d.free(line.at(t), on=line)
    return _fold(d, name, base, line, at, a, label, perpendicular=True, length_mm=20.0)


# ----------------------------------------------------------------------------------------------
# chains of views


@dataclass(frozen=True, slots=True)
class Chain:
    """A principal view (plan or elevation) and the auxiliary views derived from it in turn:
    ``views[k]`` is derived from ``views[k − 1]``."""

    views: tuple[View, ...]

    def __post_init__(self) -> None:
        if not self.views or self.views[0].name not in (PLAN, ELEVATION):
            raise GeometryError("a chain of views starts with the plan or the elevation")
        for a, b in pairwise(self.views):
            if b.base != a.name:
                raise GeometryError(f"view {b.name} is not derived from {a.name}")

    @property
    def last(self) -> View:
        return self.views[-1]

    def then(self, view: View) -> Chain:
        """The chain with one more view, derived from its last."""
        return Chain((*self.views, view))

    def start(self, P: Proj) -> tuple[Point, Point]:
        """P in the principal view, and in the view paired with it."""
        return (P.plan, P.elev) if self.views[0].name == PLAN else (P.elev, P.plan)

    def project(
        self,
        d: Drafter,
        P: Proj,
        name: str | None = None,
        *,
        labels: Sequence[str | None] | None = None,
        cls: LineClass = C.CONSTRUCTION,
        known: Sequence[Point] = (),
    ) -> tuple[Point, ...]:
        """P in every auxiliary view of the chain (``known``: in the first few, already drawn).

        Labels: ``labels`` (one per auxiliary view), else ``name`` with the view's number as a
        subscript (A₁, A₂), else none.
        """
        p_base, p_prev = self.start(P)
        out: list[Point] = []
        for k, view in enumerate(self.views[1:], 1):
            if k <= len(known):
                p = known[k - 1]
            else:
                named = f"{name}{sub(k)}" if name else None
                label = labels[k - 1] if labels is not None else named
                p = project(d, view, self.views[k - 1], p_base, p_prev, label, cls)
            p_base, p_prev = p, p_base
            out.append(p)
        return tuple(out)

    def back(
        self,
        d: Drafter,
        k: int,
        p: Point,
        on: Line,
        label: str | None = None,
        cls: LineClass = C.RESULT,
    ) -> Point:
        """From a point of view ``k`` back to view ``k − 1``, where its recall line (perpendicular
        to view k's fold) meets the line ``on`` of view k − 1."""
        if not 1 <= k < len(self.views):
            raise GeometryError(f"view {k} of a chain of {len(self.views)} views has no view before it")
        return back(d, self.views[k], p, on, label=label, cls=cls if label else None)


def recall_by_height(
    d: Drafter,
    frame: MongeFrame,
    chain: Chain,
    p_base: Point,
    p1: Point,
    label: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
) -> Point:
    """A point's projection in the view paired with the chain's principal view, from its
    projections in the principal view (``p_base``) and in the first auxiliary view (``p1``): on
    the recall line from ``p_base``, at the height ``p1`` has above the first fold, transferred
    with the divider (the inverse of :func:`~drafting.monge.project`). Works where the point's
    line runs along the recall lines (a profile line), where a recall onto it would not."""
    if len(chain.views) < 2:
        raise GeometryError("a recall by height needs a chain with an auxiliary view")
    v1 = chain.views[1]
    other = frame.elevation if chain.views[0].name == PLAN else frame.plan
    recall = frame.recall(d, p_base)
    foot = d.intersect(recall, other.fold)
    ahead = recall.at(recall.param(foot) + 1.0)
    up = 1.0 if other.fold.side(ahead) > other.fold.side(foot) else -1.0
    height = v1.fold.side(p1)
    sign = up if height >= 0 else -up
    opening = d.offset(p1, v1.fold)  # the divider set on p₁'s height above the fold
    return d.lay_off(recall, foot, opening, label=label, cls=cls, sign=sign)


def true_length_view(
    d: Drafter,
    frame: MongeFrame,
    A: Proj,
    B: Proj,
    *,
    base: str = PLAN,
    name: str = "aux1",
    away_from: Point | None = None,
    clear_of: Sequence[Point] = (),
    gap_mm: float = 12.0,
    labels: tuple[str, str] = ("A", "B"),
    label: str | None = None,
) -> tuple[Chain, Point, Point]:
    """The view in which AB shows in true length: the fold parallel to A′B′ (or A″B″ for
    ``base`` the elevation), the new projections A₁, B₁. ``away_from`` defaults to the point of
    the ground line nearest the midpoint of AB's projection, so the new view moves away from the
    other principal view. Returns the chain and A₁, B₁."""
    v0 = frame.view(base)
    chain = Chain((v0,))
    a, b = chain.start(A)[0], chain.start(B)[0]
    if g.distance(a, b) <= g.TOL * g._scale(a, b):
        raise GeometryError(
            f"the {base} of {labels[0]}{labels[1]} is a point: the line is perpendicular to that projection "
            "plane and shows in true length in the other view; take the other view as the base"
        )
    if away_from is None:
        away_from = g.foot(Point((a.x + b.x) / 2, (a.y + b.y) / 2, a.view), v0.fold)
        if abs(Line(a, b).side(away_from)) <= g.TOL * g._scale(a, b):  # ab runs into the ground line
            away_from = v0.fold.at(v0.fold.param(a) + 10.0)
    v1 = fold_parallel(d, v0, a, b, name, away_from=away_from, clear_of=clear_of, gap_mm=gap_mm, label=label)
    chain = chain.then(v1)
    a1 = chain.project(d, A, labels[0])[0]
    b1 = chain.project(d, B, labels[1])[0]
    return chain, a1, b1


def point_view(
    d: Drafter,
    frame: MongeFrame,
    A: Proj,
    B: Proj,
    *,
    base: str = PLAN,
    names: tuple[str, str] = ("aux1", "aux2"),
    away_from: Point | None = None,
    clear_of: Sequence[Point] = (),
    gap_mm: tuple[float, float] = (12.0, 12.0),
    labels: tuple[str, str] = ("A", "B"),
    fold_labels: tuple[str | None, str | None] = (None, None),
    point_label: str | None = None,
) -> tuple[Chain, tuple[Point, Point], Point]:
    """The point view of AB by two successive auxiliary views: the first shows AB in true length
    (fold ∥ A′B′), the second has its fold perpendicular to A₁B₁, beyond B₁, and shows AB as a
    point. ``clear_of``: points of the base view the first view keeps clear of. Returns the chain,
    (A₁, B₁) and the point view A₂ (= B₂), labelled ``point_label`` (default "A₂ = B₂")."""
    chain, a1, b1 = true_length_view(
        d,
        frame,
        A,
        B,
        base=base,
        name=names[0],
        away_from=away_from,
        clear_of=clear_of,
        gap_mm=gap_mm[0],
        labels=labels,
        label=fold_labels[0],
    )
    v2 = fold_perpendicular(d, chain.last, a1, b1, names[1], gap_mm=gap_mm[1], label=fold_labels[1])
    chain = chain.then(v2)
    text = point_label if point_label is not None else f"{labels[0]}₂ = {labels[1]}₂"
    a2 = chain.project(d, A, labels=(None, text), known=(a1,))[1]
    # B₂ falls on A₂: B is projected too (its recall line is part of the construction), unlabelled
    chain.project(d, B, labels=(None, None), known=(b1,))
    return chain, (a1, b1), a2


# ----------------------------------------------------------------------------------------------
# lines in space and the principal lines of a plane


@dataclass(frozen=True, slots=True)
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


@dataclass(frozen=True, slots=True)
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


def edge_view(
    d: Drafter,
    frame: MongeFrame,
    A: Proj,
    B: Proj,
    C_: Proj,
    *,
    name: str = "aux1",
    labels: tuple[str, str, str] = ("A", "B", "C"),
    gap_mm: float = 12.0,
    clear_of: Sequence[Point] = (),
    fold_label: str | None = None,
    h_label: str = "h",
) -> tuple[Chain, Principal, tuple[Point, Point, Point]]:
    """The edge view of the plane ABC: a horizontal h of the plane, and a new view whose fold is
    perpendicular to h′, beyond the plan. h shows as a point there, so the whole plane as a line.
    Returns the chain, the horizontal and A₁, B₁, C₁."""
    h = horizontal(d, frame, A, B, C_, label=h_label)
    far = h.other.plan if g.distance(h.at.plan, h.other.plan) > 0 else h.at.plan
    pts = [A.plan, B.plan, C_.plan, *clear_of]
    v1 = fold_perpendicular(
        d, frame.plan, h.at.plan, far, name, clear_of=pts, gap_mm=gap_mm, label=fold_label
    )
    chain = Chain((frame.plan, v1))
    out = tuple(chain.project(d, P, n)[0] for P, n in zip((A, B, C_), labels, strict=True))
    return chain, h, (out[0], out[1], out[2])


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


@dataclass(frozen=True, slots=True)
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


@dataclass(frozen=True, slots=True)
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


def back_through(d: Drafter, chain: Chain, p: Point, on: Sequence[Line], label: str | None = None) -> Point:
    """Carry a point of the chain's last view back to the principal view, one view at a time:
    in each earlier view it lies on the line ``on[k]`` (``on[0]``: the principal view's).
    Labels only the last point found."""
    if len(on) != len(chain.views) - 1:
        raise GeometryError(
            f"back_through needs one line per earlier view, got {len(on)} for {len(chain.views) - 1}"
        )
    for k in range(len(chain.views) - 1, 0, -1):
        p = chain.back(d, k, p, on[k - 1], label=label if k == 1 else None, cls=C.CONSTRUCTION)
    return p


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
