"""Auxiliary views: the working tools of the classic problems.

Built only from the instruments of :class:`~drafting.tools.instruments.Drafter` and the Monge operations
:func:`~drafting.dg.monge.aux_view`, :func:`~drafting.dg.monge.project` and :func:`~drafting.dg.monge.back`
(the change of projection plane, Olivier's *changement de plan*):

- :func:`fold_parallel`, :func:`fold_perpendicular`: a new fold line drawn parallel or perpendicular
  to a line of a view, clear of the points already drawn;
- :class:`Chain`: a principal view and the auxiliary views derived from it one after the other;
  :meth:`Chain.project` takes a given point through every view, :func:`back_through` a point of
  its last view back to the first;
- :func:`true_length_view` (one new view, fold parallel to the line's projection) and
  :func:`point_view` (a second one, fold perpendicular to the true length);
- :func:`edge_view`: the view along a horizontal of a plane, in which the plane shows as a line.

Lines of space, the principal lines of a plane (:func:`horizontal`, :func:`frontal`), the
piercing point (:func:`pierce`) and a line drawn past a plane face (:func:`segment_past`) are in
:mod:`drafting.dg.piercing`; every public name of it is importable from here too.

Textbook: Wellman, *Technical Descriptive Geometry* (1957), the four fundamental views (true
length and point view of a line, edge view and true size of a plane).
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import pairwise

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Line, Point
from drafting.core.record import record
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, View, aux_view, back, project
from drafting.dg.piercing import (
    GLANCING,
    Piercing,
    Principal,
    SpaceLine,
    draw_beyond,
    frontal,
    horizontal,
    join,
    pierce,
    segment_past,
    set_square,
)
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

__all__ = [
    "GLANCING",
    "Chain",
    "Piercing",
    "Principal",
    "SpaceLine",
    "back_through",
    "draw_beyond",
    "edge_view",
    "fold_parallel",
    "fold_perpendicular",
    "frontal",
    "horizontal",
    "join",
    "pierce",
    "point_view",
    "recall_by_height",
    "segment_past",
    "set_square",
    "sub",
    "true_length_view",
]

C = LineClass

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def sub(k: int) -> str:
    """``12`` → ``"₁₂"``: the subscript of the k-th auxiliary view's labels."""
    return str(k).translate(_SUB)


def _left(line: Line) -> tuple[float, float]:
    ux, uy = line.direction
    return uy, -ux  # the left of p→q on a y-down sheet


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
    :func:`~drafting.dg.monge.aux_view` directs the fold it projects from — so that every recall line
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


@record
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
    with the divider (the inverse of :func:`~drafting.dg.monge.project`). Works where the point's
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
# the edge view of a plane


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
