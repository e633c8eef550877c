"""Monge's two-view projection on the sheet: plan, elevation, auxiliary views, traces, rabatment.

Conventions (those of Hashish & Shebl, see NOTES): the ground line is the Y axis. The elevation
is the vertical projection on the YZ plane, seen from +X: Y to the right, Z up. The plan is the
horizontal projection, rotated about the ground line into the sheet: Y to the right, X *down*.
On the sheet (mm, y down)::

    elevation:  x = x0 + Y / s,   y = y_elev − Z / s
    plan:       x = x0 + Y / s,   y = y_plan + X / s

with ``s`` the scale in model units per sheet mm. ``y_elev == y_plan`` is the classical shared
ground line; a layout may separate them (two parallel ground lines joined by the recall lines),
which keeps views from overlapping without changing any construction.

Only :meth:`MongeFrame.place` turns model coordinates into sheet points, and it is for *given*
data. Everything else is drafted with the instruments of :class:`~drafting.tools.instruments.Drafter`,
and readings with the scale are the only way back to model numbers. :meth:`MongeFrame.attach`
states the frame in the drafter's log — the scale, the two views, and each ground line as the
line through the given points of the Y axis at Y = 0 and 10 sheet mm from it — so that a checker
can verify every point placed and every line drawn from the ground lines.

A view is a :class:`View`: a name and a directed fold line; a point's *height* in the view is its
signed distance to the left of the fold (sheet-counter-clockwise side), measured with the scale.
For the elevation that is Z, for the plan X. An auxiliary view is derived from a base view by a
new fold line drawn anywhere in it (change of projection plane): a point's new projection lies on
the recall line perpendicular to the fold, at the height the point has in the view before.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Line, Point
from drafting.core.record import field, record
from drafting.tools.instruments import Drafter, Length, Span, mm_of
from drafting.tools.steps import LineClass

C = LineClass
PLAN = "plan"
ELEVATION = "elevation"


@record
class Proj:
    """A point of space by its two projections: P′ in the plan, P″ in the elevation."""

    plan: Point
    elev: Point

    def __post_init__(self) -> None:
        if self.plan.view != PLAN or self.elev.view != ELEVATION:
            raise GeometryError(f"a projected point needs a plan and an elevation point, got {self}")


@record
class View:
    """A projection plane as drawn: its name, its fold line with the base view, and its scale.

    ``fold`` is tagged with this view and directed so that positive heights lie to its left.
    ``fold_base`` is the fold line between the base view and *its* base, as drawn in that view:
    the line from which heights are taken when projecting from ``base`` into this view.
    """

    name: str
    fold: Line
    base: str
    fold_base: Line
    scale: float


@record
class MongeFrame:
    """The placement of the two principal views on the sheet.

    ``x0`` is the sheet x of Y = 0; ``y_elev`` and ``y_plan`` the sheet y of the ground line in
    the elevation and in the plan; ``scale`` the model units per sheet mm (5.0 for 1:5).
    """

    x0: float
    y_elev: float
    y_plan: float
    scale: float
    _grounds: tuple[Line, Line] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not self.scale > 0:
            raise GeometryError(f"a frame needs a scale > 0, got {self.scale}")
        elev = Line(Point(self.x0, self.y_elev, ELEVATION), Point(self.x0 + 10, self.y_elev, ELEVATION))
        plan = Line(Point(self.x0, self.y_plan, PLAN), Point(self.x0 - 10, self.y_plan, PLAN))
        object.__setattr__(self, "_grounds", (elev, plan))

    # -- the two ground lines, as directed folds --------------------------------------------

    @property
    def ground_elev(self) -> Line:
        """The ground line in the elevation, directed +Y (Z is to its left, i.e. up)."""
        return self._grounds[0]

    @property
    def ground_plan(self) -> Line:
        """The ground line in the plan, directed −Y (X is to its left, i.e. down)."""
        return self._grounds[1]

    @property
    def elevation(self) -> View:
        return View(ELEVATION, self.ground_elev, PLAN, self.ground_plan, self.scale)

    @property
    def plan(self) -> View:
        return View(PLAN, self.ground_plan, ELEVATION, self.ground_elev, self.scale)

    def view(self, name: str) -> View:
        return self.elevation if name == ELEVATION else self.plan

    def ground(self, view: str) -> Line:
        """The ground line as drawn in ``view`` (:attr:`ground_elev` or :attr:`ground_plan`)."""
        return self.ground_elev if view == ELEVATION else self.ground_plan

    # -- the frame in the drafter's log --------------------------------------------------------

    def attach(self, d: Drafter) -> None:
        """State the frame in ``d``'s log, once: the scale (model units per sheet mm), the views
        (the sheet point of the origin, the sheet vector of one model unit along each axis), and
        the ground lines, each through the given points ``origin`` (0, 0, 0) and ``Y+`` (0, 10 s,
        0) — in the plan ``Y-`` (0, −10 s, 0) — as the T-square's reference of its view."""
        if not d.logging or self in d.attached:
            return
        d.attached.add(self)
        s = self.scale
        d.declare_scale(s)
        d.declare_view(ELEVATION, (self.x0, self.y_elev), {"Y": (1 / s, 0.0), "Z": (0.0, -1 / s)})
        d.declare_view(PLAN, (self.x0, self.y_plan), {"Y": (1 / s, 0.0), "X": (0.0, 1 / s)})
        d.datum("origin", (0.0, 0.0, 0.0), {"frame": "origin"})
        d.datum("Y+", (0.0, 10.0 * s, 0.0), {"frame": "Y+"})
        d.datum("Y-", (0.0, -10.0 * s, 0.0), {"frame": "Y-"})
        with d.group("the ground line"):
            for view, line, end in ((ELEVATION, self.ground_elev, "Y+"), (PLAN, self.ground_plan, "Y-")):
                o = d._log("place", line.p, (), None, C.REFERENCE, given="origin")
                y = d._log("place", line.q, (), None, C.REFERENCE, given=end)
                d._log("line", line, (o, y), None, C.REFERENCE)
                d.set_reference(view, line)

    # -- drawing the frame ---------------------------------------------------------------------

    def draw(self, d: Drafter, y_from: float, y_to: float, label: str = "Y") -> None:
        """Draw the ground line(s) from model Y = y_from to y_to, labelled at the right end."""
        self.attach(d)
        if not d.logging:  # the ground line is the frame: nothing to draw, nothing to read
            return
        xa, xb = self.x0 + y_from / self.scale, self.x0 + y_to / self.scale
        views = ((ELEVATION, self.y_elev, self.ground_elev), (PLAN, self.y_plan, self.ground_plan))
        for view, y, ground in views if self.y_plan != self.y_elev else views[:1]:
            # how far the ground line is drawn is free: its ends are any points on it
            a = d.free(Point(xa, y, view), on=ground)
            b = d.free(Point(xb, y, view), on=ground)
            d.segment(a, b, C.REFERENCE, label)
            d.drawn_along(ground, a, b, C.REFERENCE)  # a point found on it further out extends it
        if d.logging:  # the protocol's words: formatted only when the log is kept
            d.note(f"ground line Y drawn, scale 1 sheet mm = {self.scale:g} model units")

    # -- given data ------------------------------------------------------------------------------

    def place(
        self,
        d: Drafter,
        xyz: tuple[float, float, float],
        name: str,
        cls: LineClass = C.GIVEN,
        *,
        source: dict[str, Any] | None = None,
    ) -> Proj:
        """Place a *given* point of space by its coordinates: P′ and P″ joined by a recall line.
        ``source``: where the point comes from (:mod:`drafting.tools.provenance`; default: the
        parameter of its name)."""
        self.attach(d)
        X, Y, Z = xyz
        s = self.scale
        d.datum(name, (X, Y, Z), source)
        p1 = d.place(self.x0 + Y / s, self.y_plan + X / s, PLAN, f"{name}′", cls, given=name)
        p2 = d.place(self.x0 + Y / s, self.y_elev - Z / s, ELEVATION, f"{name}″", cls, given=name)
        d.segment(p1.in_view(ELEVATION), p2, C.RECALL)
        if d.logging:
            d.note(f"{name} = ({X:g}, {Y:g}, {Z:g}) placed as {name}′ and {name}″ with their recall line")
        return Proj(p1, p2)

    # -- recall lines ----------------------------------------------------------------------------

    def recall(self, d: Drafter, p: Point) -> Line:
        """The recall line through ``p`` (perpendicular to the ground line), in the *other* view."""
        self.attach(d)
        other = PLAN if p.view == ELEVATION else ELEVATION
        q = p.in_view(other)
        ground = self.ground_plan if other == PLAN else self.ground_elev
        # set square on the ground line: the perpendicular through p, continued into the other view
        ux, uy = ground.direction
        return d.line_through(
            q, Point(q.x - 10 * uy, q.y + 10 * ux, other), C.RECALL, perpendicular_to=ground
        )

    def to_elev(
        self, d: Drafter, p_plan: Point, on: Line, label: str | None = None, cls: LineClass | None = None
    ) -> Point:
        """The elevation of a plan point, where its recall line meets the elevation line ``on``."""
        return d.intersect(self.recall(d, p_plan), on, label=label, cls=cls)

    def to_plan(
        self, d: Drafter, p_elev: Point, on: Line, label: str | None = None, cls: LineClass | None = None
    ) -> Point:
        """The plan of an elevation point, where its recall line meets the plan line ``on``."""
        return d.intersect(self.recall(d, p_elev), on, label=label, cls=cls)

    # -- readings --------------------------------------------------------------------------------

    def read_xyz(self, d: Drafter, name: str, p: Proj, origin: Point) -> tuple[float, float, float]:
        """Read a point's coordinates with the scale: X off the plan ground line, Z off the
        elevation ground line, Y along the ground line from ``origin`` (the mark of Y = 0)."""
        self.attach(d)
        X = d.read_offset(f"X_{name}", p.plan, self.ground_plan, self.scale)
        Y = d.read_along(f"Y_{name}", origin, p.elev, self.ground_elev, self.scale)
        Z = d.read_offset(f"Z_{name}", p.elev, self.ground_elev, self.scale)
        return X, Y, Z


# ----------------------------------------------------------------------------------------------
# auxiliary views


def aux_view(name: str, base: View, p: Point, q: Point, away_from: Point) -> View:
    """A new projection plane whose fold line is drawn through p, q in the ``base`` view.

    The fold is directed so that ``away_from`` (a point of the base view's drawing) lies to its
    right: the new view's heights are laid off on the other side.
    """
    g.same_view(p, q, away_from)
    fold_b = Line(p, q)
    if fold_b.side(away_from) > 0:
        fold_b = Line(q, p)
    fold = Line(fold_b.p.in_view(name), fold_b.q.in_view(name))
    reverse = Line(fold_b.q, fold_b.p)
    return View(name, fold, base.name, reverse, base.scale)


def project(
    d: Drafter,
    new: View,
    base: View,
    p_base: Point,
    p_prev: Point,
    label: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
) -> Point:
    """The projection of a point in the auxiliary view ``new`` (derived from ``base``).

    ``p_base`` is the point in the base view, ``p_prev`` in the view the base was derived from.
    Drafted as the textbook does it: the recall line through ``p_base`` perpendicular to the new
    fold, and the height of ``p_prev`` above the old fold transferred with the divider.
    """
    if new.base != base.name:
        raise GeometryError(f"view {new.name} is not derived from {base.name}")
    g.same_view(p_base, new.fold_base.p)
    with d.group(f"{label or 'a point'} projected into view {new.name}"):
        h = d._jitter_length(base.fold_base.side(p_prev))  # the divider set on the height
        opening = d.offset(p_prev, base.fold_base)
        fold_in_base = new.fold_base
        perp = d.perpendicular(fold_in_base, p_base, C.CONSTRUCTION)
        foot_b = g.intersect_lines(perp, fold_in_base)
        d._log("intersect", foot_b, (perp, fold_in_base))
        foot = foot_b.in_view(new.name)
        recall = Line(foot, perp.at(perp.param(foot_b) + 1.0).in_view(new.name))
        # positive heights lie to the left of the new fold
        sign = 1.0 if new.fold.side(recall.q) > 0 else -1.0
        pt = recall.at(sign * h)
        pt = d._jitter(pt)
        d._log("lay_off", pt, (perp, foot_b), label, cls, amount=opening)
        if h != 0:
            d.segment(foot, pt, C.CONSTRUCTION)
        d.draw(pt, cls, label)
    if d.logging:
        d.note(f"{label or 'point'} projected into view {new.name}: height {h:.3f} mm transferred")
    return pt


def back(
    d: Drafter, new: View, p_new: Point, on: Line, label: str | None = None, cls: LineClass | None = None
) -> Point:
    """From a point of view ``new`` back to its base view, where the recall line meets ``on``."""
    g.same_view(p_new, new.fold.p)
    ux, uy = new.fold.direction
    q = p_new.in_view(on.view)
    recall = d.line_through(q, Point(q.x - uy, q.y + ux, on.view), perpendicular_to=new.fold)
    return d.intersect(recall, on, label=label, cls=cls)


# ----------------------------------------------------------------------------------------------
# traces and planes


@record
class Traces:
    """A plane by its traces: ``h`` in the plan (on XY), ``v`` in the elevation (on YZ)."""

    h: Line
    v: Line


def trace_h(d: Drafter, frame: MongeFrame, P: Proj, Q: Proj, label: str | None = None) -> Proj:
    """The horizontal trace of line PQ (where it meets Z = 0).

    A vertical line (its plan a point) meets Z = 0 at its plan point, whose elevation is on the
    ground line.
    """
    frame.attach(d)
    cls = C.CONSTRUCTION if label else None
    if g.isclose(P.plan, Q.plan, g.TOL * g._scale(P.plan, Q.plan)):
        h1 = d.mark(P.plan, label, C.CONSTRUCTION) if label else P.plan
        return Proj(h1, d.intersect(frame.recall(d, h1), frame.ground_elev))
    l2 = d.line_through(P.elev, Q.elev)
    h2 = d.intersect(l2, frame.ground_elev)
    l1 = d.line_through(P.plan, Q.plan)
    h1 = frame.to_plan(d, h2, l1, label=label, cls=cls)
    return Proj(h1, h2)


def trace_v(d: Drafter, frame: MongeFrame, P: Proj, Q: Proj, label: str | None = None) -> Proj:
    """The vertical trace of line PQ (where it meets X = 0).

    A line perpendicular to the vertical plane (its elevation a point) meets X = 0 at its
    elevation point, whose plan is on the ground line.
    """
    frame.attach(d)
    cls = C.CONSTRUCTION if label else None
    if g.isclose(P.elev, Q.elev, g.TOL * g._scale(P.elev, Q.elev)):
        v2 = d.mark(P.elev, label, C.CONSTRUCTION) if label else P.elev
        return Proj(d.intersect(frame.recall(d, v2), frame.ground_plan), v2)
    l1 = d.line_through(P.plan, Q.plan)
    v1 = d.intersect(l1, frame.ground_plan)
    l2 = d.line_through(P.elev, Q.elev)
    v2 = frame.to_elev(d, v1, l2, label=label, cls=cls)
    return Proj(v1, v2)


def plane_perpendicular(
    d: Drafter,
    frame: MongeFrame,
    A: Proj,
    O: Proj,
    labels: tuple[str, str] = ("h", "v"),
    cls: LineClass = C.RESULT,
) -> Traces:
    """The plane through A perpendicular to line OA, by its traces ``h`` (plan) and ``v`` (elevation).

    Its horizontal lines are perpendicular to O′A′ in the plan; the one through A meets the
    vertical projection plane (X = 0) in a point W of v. Then v ⊥ O″A″ through W″, and h ⊥ O′A′
    through the point M where v meets the ground line.
    """
    frame.attach(d)
    with d.group("plane through a point perpendicular to a line, by its traces"):
        oa1 = Line(O.plan, A.plan)
        hor1 = d.perpendicular(oa1, A.plan)  # plan of the horizontal line of the plane through A
        hor2 = d.parallel(frame.ground_elev, A.elev)  # its elevation
        w1 = d.intersect(hor1, frame.ground_plan)
        w2 = frame.to_elev(d, w1, hor2)
        oa2 = Line(O.elev, A.elev)
        ux, uy = oa2.direction
        v = d.line_through(w2, w2.moved(-10 * uy, 10 * ux), cls, labels[1], perpendicular_to=oa2)
        m2 = d.intersect(v, frame.ground_elev)
        m1 = d.intersect(frame.recall(d, m2), frame.ground_plan)
        ux, uy = oa1.direction
        h = d.line_through(m1, m1.moved(-10 * uy, 10 * ux), cls, labels[0], perpendicular_to=oa1)
        d.extend(h, m1)
        d.extend(v, w2)
    if d.logging:
        d.note(f"plane through A ⊥ OA by its traces {labels[0]} and {labels[1]}")
    return Traces(h, v)


def line_plane(
    d: Drafter, frame: MongeFrame, plane: Traces, P: Proj, Q: Proj, label: str = "", cls: LineClass = C.RESULT
) -> Proj:
    """Line PQ ∩ plane, by the vertical projecting plane through PQ.

    The projecting plane's plan is P′Q′; it cuts the plane in a line through the points where
    P′Q′ meets h (on Z = 0) and the ground line (on X = 0); the elevation of that line meets P″Q″.
    """
    frame.attach(d)
    with d.group("a line meets a plane, by the projecting plane through the line"):
        l1 = d.line_through(P.plan, Q.plan)
        a1 = d.intersect(l1, plane.h)
        a2 = d.intersect(frame.recall(d, a1), frame.ground_elev)
        try:
            b1 = d.intersect(l1, frame.ground_plan)
        except Parallel:  # PQ is a frontal line: its projecting plane is parallel to v's plane
            cut2 = d.parallel(plane.v, a2)
        else:
            b2 = frame.to_elev(d, b1, plane.v)
            cut2 = d.ruler(a2, b2)
        l2 = d.line_through(P.elev, Q.elev)
        x2 = d.intersect(cut2, l2, label=f"{label}″" if label else None, cls=cls)
        x1 = frame.to_plan(d, x2, l1, label=f"{label}′" if label else None, cls=cls)
    return Proj(x1, x2)


# ----------------------------------------------------------------------------------------------
# rabatment


def rabat(
    d: Drafter,
    hinge: Line,
    p_proj: Point,
    dist_mm: Length,
    label: str | None = None,
    cls: LineClass = C.RESULT,
    triangle: bool = True,
) -> Point:
    """Revolve a point of a plane about the plane's trace ``hinge`` into the projection plane.

    ``p_proj`` is the point's projection on that projection plane and ``dist_mm`` its distance
    from it: a length taken with the divider from the other view (a :class:`Span`, e.g.
    :meth:`Drafter.offset`), or given data. The rabatted point lies on the
    perpendicular from ``p_proj`` to the hinge, at the true distance from the hinge: the
    hypotenuse of the right triangle with legs |p_proj F| and ``dist_mm``, drawn on the sheet.
    The point goes to the side of the hinge where ``p_proj`` lies (the acute revolution).
    """
    with d.group(f"rabatment of {label or 'a point'} about the hinge"):
        perp = d.perpendicular(hinge, p_proj)
        f = d.intersect(perp, hinge)
        off = g.distance(f, p_proj)
        if off <= g.TOL * g._scale(f, p_proj):  # within rounding: the side of the hinge is undetermined
            raise GeometryError(
                f"{label or 'the point'} projects onto the hinge {hinge} ({off:.2e} mm off it): its plane is "
                "perpendicular to the projection plane (or the point lies on the hinge), so the revolution "
                "has no side; revolve about another trace"
            )
        # the right triangle: at p_proj, along the hinge's direction, lay off the distance
        leg = d.parallel(hinge, p_proj, reach=None)
        t = d.lay_off(leg, p_proj, _positive(dist_mm))
        if triangle:
            d.segment(f, t, C.CONSTRUCTION)
        arc = d.compass(f, (f, t), draw=False)
        # of the two roots, the one beyond p_proj seen from the hinge (robust under pencil noise)
        out = d.intersect(perp, arc, nearest_to=p_proj, label=label, cls=cls)
    if d.logging:
        d.note(f"{label or 'point'} revolved about the hinge: true distance from the right triangle")
    return out


def counter_rabat(
    d: Drafter,
    hinge: Line,
    rabatted: Point,
    known_rab: Point,
    known_proj: Point,
    label: str | None = None,
    cls: LineClass = C.RESULT,
) -> Point:
    """The projection of a point from its rabatted position, by the affinity with axis the hinge.

    ``known_rab``/``known_proj`` are one point of the plane in both positions. The line through
    the two rabatted points meets the hinge in a fixed point S; the projection lies on S–known_proj,
    where the perpendicular from the rabatted point to the hinge meets it.
    """
    with d.group(f"{label or 'a point'} brought back from the rabatment"):
        joint = d.ruler(known_rab, rabatted)
        s = d.intersect(joint, hinge)
        image = d.ruler(s, known_proj)
        perp = d.perpendicular(hinge, rabatted)
        return d.intersect(perp, image, label=label, cls=cls)


def _positive(x: Length) -> Length:
    """A length laid off on the positive side: a number or given data by its absolute value."""
    if isinstance(x, (Span, tuple)):
        return x
    if mm_of(x) >= 0:
        return x
    return -x


def place_given(
    d: Drafter, frame: MongeFrame, points: Mapping[str, tuple[float, float, float]], margin: float = 15.0
) -> tuple[Point, dict[str, Proj]]:
    """The ground line drawn ``margin`` model units past the given points' Y range, the mark of
    Y = 0 placed (the datum ``origin``), and each given point placed by name, in order: the first
    step of a construction on given points. Returns the origin mark and the projections."""
    ys = [p[1] for p in points.values()]
    frame.draw(d, min(ys) - margin, max(ys) + margin)
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    return origin, {k: frame.place(d, xyz, k) for k, xyz in points.items()}
