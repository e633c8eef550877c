"""Plane sections of surfaces of revolution with a vertical axis, drafted as the textbooks do.

A plane given by its traces is first shown *edge-on* (:func:`edge_view`): in the elevation when
it is frontal-projecting (its horizontal trace h ⊥ the ground line), else in an auxiliary
elevation whose fold is ⊥ h. In that view a horizontal plane — a *level* — is a line parallel to
the fold. It cuts the surface in a parallel circle, drawn in the plan about the axis with the
radius taken off the surface's contour (:func:`parallel_circle`), and the cutting plane in a
horizontal line whose plan is the recall line of the level's point on the edge: the two meet in
two points of the section, symmetric about the plane of symmetry through the axis ⊥ h
(:func:`level_points`). The section's true shape follows by rabatment about h
(:func:`rabat_point`). For a cone, the edge view also tells the section's kind
(:func:`conic_kind`): the edge meets both contour generators on the apex's one side (ellipse),
is parallel to one (parabola), or meets one beyond the apex (hyperbola).

The curves through the points found (ellipses by conjugate diameters, French curves) and the
divisions that place the levels are drawn with :mod:`drafting.dg.conics`, which re-exports every
public name of this module.

Everything is made of the instruments of :class:`~drafting.tools.instruments.Drafter` and the Monge
operations of :mod:`drafting.dg.monge`; results are only ever read with the scale or the protractor.
Sources: G. Monge, *Géométrie descriptive* (1799), nos. 14–22 (the plane by its traces) and
part III, *Des intersections des surfaces courbes* (sections and intersections by auxiliary
surfaces); B. L. Wellman, *Technical Descriptive Geometry* (1948), on plane sections.
"""

from __future__ import annotations

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, Parallel
from drafting.core.geometry import Circle, Line, Point
from drafting.core.record import record
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, Traces, View, aux_view, project, rabat
from drafting.tools import provenance
from drafting.tools.instruments import Drafter, Span
from drafting.tools.steps import LineClass

C = LineClass


class PlaneThroughApex(GeometryError):
    """The cutting plane passes through the cone's apex: the section degenerates."""


# ----------------------------------------------------------------------------------------------
# a plane by its traces, and the view that shows it edge-on


@record
class GivenPlane:
    """A plane by its traces through the ground-line point M, with a given point of each trace:
    H of the horizontal trace (on Z = 0), V of the vertical trace (on X = 0)."""

    traces: Traces
    M: Proj
    H: Proj
    V: Proj


def place_plane(
    d: Drafter,
    frame: MongeFrame,
    m_y: float,
    h_point: tuple[float, float],
    v_point: tuple[float, float],
    name: str = "α",
    keys: tuple[str, str, str] = ("M", "H", "V"),
) -> GivenPlane:
    """Place a plane given by its traces: M = (0, m_y, 0) where they meet the ground line,
    H = (X, Y, 0) on the horizontal trace, V = (0, Y, Z) on the vertical trace; the traces
    h and v are drawn through them (labels ``h_α``, ``v_α`` for ``name`` α). ``keys``: the
    parameters m_y, h_point and v_point are (the provenance of M, H and V)."""
    km, kh, kv = keys
    M = frame.place(d, (0.0, m_y, 0.0), "M", source=provenance.point("0", km, "0"))
    H = frame.place(
        d, (h_point[0], h_point[1], 0.0), "H", source=provenance.point(f"{kh}[0]", f"{kh}[1]", "0")
    )
    V = frame.place(
        d, (0.0, v_point[0], v_point[1]), "V", source=provenance.point("0", f"{kv}[0]", f"{kv}[1]")
    )
    h = d.ruler(M.plan, H.plan, C.GIVEN, f"h_{name}")
    v = d.ruler(M.elev, V.elev, C.GIVEN, f"v_{name}")
    d.note(f"plane {name} by its traces h_{name} = M′H′ and v_{name} = M″V″")
    return GivenPlane(Traces(h, v), M, H, V)


@record
class EdgeView:
    """A view in which a plane shows as a line: the elevation (for a frontal-projecting plane) or
    an auxiliary elevation derived from the plan, its fold ⊥ the plane's horizontal trace.

    ``edge`` is the plane in that view; ``fold_line`` the fold as drawn, a line of that view (the
    ground line in the elevation). Heights above the fold are the points' Z, as in the elevation."""

    frame: MongeFrame
    view: View
    edge: Line
    fold_line: Line

    @property
    def is_elevation(self) -> bool:
        return self.view.name == ELEVATION

    @property
    def fold(self) -> Line:
        """The fold, directed so that positive heights lie to its left."""
        return self.view.fold

    def label(self, name: str) -> str:
        """A point's label in this view: ``A″`` in the elevation, ``A₁`` in the auxiliary view."""
        return f"{name}″" if self.is_elevation else f"{name}₁"


def is_frontal_projecting(frame: MongeFrame, plane: Traces) -> bool:
    """Whether the plane is ⊥ the vertical projection plane: its horizontal trace ⊥ the ground line."""
    ux, uy = plane.h.direction
    gx, gy = frame.ground_plan.direction
    return abs(ux * gx + uy * gy) <= g.TOL


def edge_view(
    d: Drafter,
    frame: MongeFrame,
    plane: GivenPlane,
    at: Point | None = None,
    away_from: Point | None = None,
    *,
    name: str = "aux",
    labels: tuple[str, str] = ("x₁", "α₁"),
) -> EdgeView:
    """The view that shows ``plane`` edge-on.

    A frontal-projecting plane is edge-on in the elevation: its vertical trace. Any other plane
    (not parallel to the ground line) is edge-on in an auxiliary elevation whose fold ⊥ h crosses h
    at the plan point ``at``, the new view lying on the side of the fold away from ``away_from``
    (a point of the plan's drawing). The edge is drawn through M₁ (on the fold: M is on h) and V₁.
    """
    if is_frontal_projecting(frame, plane.traces):
        return EdgeView(frame, frame.elevation, plane.traces.v, frame.ground_elev)
    if at is None or away_from is None:
        raise GeometryError(
            "the plane is not frontal-projecting: its auxiliary elevation needs the point of h where its "
            "fold crosses and a point of the plan's drawing to keep clear of"
        )
    h = plane.traces.h
    perp = d.perpendicular(h, at, C.REFERENCE)
    q = d.free(perp.at(perp.param(at) + 10.0), on=perp)  # the fold's second point: anywhere on it
    view = aux_view(name, frame.plan, at, q, away_from)
    fold_line = d.line_through(at.in_view(name), q.in_view(name), C.REFERENCE, labels[0])
    d.extend(fold_line, at.in_view(name))
    ev0 = EdgeView(frame, view, fold_line, fold_line)
    m1 = to_edge(d, ev0, plane.M)
    v1 = to_edge(d, ev0, plane.V, ev0.label("V"), C.CONSTRUCTION)
    edge = d.ruler(m1, v1, C.GIVEN, labels[1])
    d.note(f"auxiliary elevation {name}: fold {labels[0]} ⊥ h, the plane edge-on as {labels[1]}")
    return EdgeView(frame, view, edge, fold_line)


def edge_view_clear_of(
    d: Drafter, frame: MongeFrame, plane: GivenPlane, axis: Point, symmetry: Line, reach_mm: float
) -> EdgeView:
    """The view that shows ``plane`` edge-on (:func:`edge_view`) beside a surface of revolution
    whose vertical axis stands at the plan point ``axis``: for a plane that is not
    frontal-projecting, the auxiliary fold crosses h at a point taken freely ``reach_mm`` along h
    from where the plan of the plane of symmetry (``symmetry``, ⊥ h through the axis) meets it,
    away from the ground line — with ``reach_mm`` over the surface's plan radius, clear of it —
    and the new view lies on the side of the fold away from the axis."""
    if is_frontal_projecting(frame, plane.traces):
        return edge_view(d, frame, plane)
    h = plane.traces.h
    F = d.intersect(symmetry, h)
    away = 1.0 if h.direction[1] > 0 else -1.0  # along h, away from the ground line
    at = d.lay_off(h, F, away * reach_mm, free=True)
    return edge_view(d, frame, plane, at, axis)


def frontal_line(d: Drafter, frame: MongeFrame, plane: GivenPlane, frontal_plan: Line) -> Line:
    """The elevation of the frontal line of ``plane`` in the frontal plane whose plan is
    ``frontal_plan`` (a line ∥ the ground line): through the point N on the ground line recalled
    from where ``frontal_plan`` meets h, parallel to v (the frontals of a plane are parallel to
    its vertical trace)."""
    N1 = d.intersect(frontal_plan, plane.traces.h)
    N2 = d.intersect(frame.recall(d, N1), frame.ground_elev)
    return d.parallel(plane.traces.v, N2)


def to_edge(
    d: Drafter, ev: EdgeView, P: Proj, label: str | None = None, cls: LineClass = C.CONSTRUCTION
) -> Point:
    """A point of space (by its two projections) in the edge view: its elevation, or its
    projection into the auxiliary view (recall ⊥ the fold, height taken from the elevation)."""
    if ev.is_elevation:
        if label:
            d.mark(P.elev, label, cls)
        return P.elev
    p = project(d, ev.view, ev.frame.plan, P.plan, P.elev, label, cls)
    d.extend(ev.fold_line, g.foot(P.plan.in_view(ev.view.name), ev.fold_line))
    return p


def recall_to_plan(d: Drafter, ev: EdgeView, p: Point) -> Line:
    """The recall line of an edge-view point, in the plan (⊥ the fold)."""
    if ev.is_elevation:
        return ev.frame.recall(d, p)
    ux, uy = ev.fold.direction
    q = p.in_view(PLAN)
    fold = Line(ev.fold_line.p.in_view(PLAN), ev.fold_line.q.in_view(PLAN))
    return d.line_through(q, Point(q.x - 10 * uy, q.y + 10 * ux, PLAN), C.RECALL, perpendicular_to=fold)


def height(d: Drafter, ev: EdgeView, p: Point) -> tuple[Span, float]:
    """The height of an edge-view point above the fold: the divider's opening from the point to
    the fold, and its sign (+1 above the fold, −1 below)."""
    return d.offset(p, ev.fold), 1.0 if ev.fold.side(p) >= 0 else -1.0


def at_height(
    d: Drafter,
    frame: MongeFrame,
    p_plan: Point,
    h: tuple[Span, float],
    label: str | None = None,
    cls: LineClass | None = None,
) -> Point:
    """The elevation of a point known by its plan and its height (:func:`height`): on the recall
    line from the plan, the height laid off above the ground line with the divider."""
    recall = frame.recall(d, p_plan)
    foot = d.intersect(recall, frame.ground_elev)
    up = -1.0 if recall.direction[1] > 0 else 1.0  # the sheet's y runs down, heights up
    span, sign = h
    return d.lay_off(recall, foot, span, label=label, cls=cls, sign=up * sign)


def from_edge(
    d: Drafter,
    ev: EdgeView,
    p: Point,
    on: Line | Circle,
    *,
    nearest_to: Point | None = None,
    side_of: tuple[Line, Point] | None = None,
    name: str | None = None,
    cls: LineClass = C.RESULT,
) -> Proj:
    """A point found in the edge view, back in the plan (where its recall line meets ``on``, a plan
    line or circle; the root by ``nearest_to`` or ``side_of``) and in the elevation (the point
    itself, or the plan's recall at the height read in the edge view)."""
    recall = recall_to_plan(d, ev, p)
    label, mark = (f"{name}′", cls) if name else (None, None)
    if isinstance(on, Line):
        p1 = d.intersect(recall, on, label=label, cls=mark)
    else:
        p1 = d.intersect(recall, on, nearest_to=nearest_to, side_of=side_of, label=label, cls=mark)
    if ev.is_elevation:
        if name:
            d.mark(p, f"{name}″", cls)
        return Proj(p1, p)
    p2 = at_height(d, ev.frame, p1, height(d, ev, p), f"{name}″" if name else None, cls if name else None)
    return Proj(p1, p2)


def elevation_of(
    d: Drafter, ev: EdgeView, p_edge: Point, p_plan: Point, name: str | None = None, cls: LineClass = C.RESULT
) -> Point:
    """The elevation of a point known in the edge view and in the plan."""
    if ev.is_elevation:
        if name:
            d.mark(p_edge, f"{name}″", cls)
        return p_edge
    return at_height(
        d, ev.frame, p_plan, height(d, ev, p_edge), f"{name}″" if name else None, cls if name else None
    )


# ----------------------------------------------------------------------------------------------
# levels: horizontal auxiliary planes


def level(d: Drafter, ev: EdgeView, through: Point, cls: LineClass = C.AUXILIARY) -> Line:
    """The horizontal plane through an edge-view point: the parallel to the fold."""
    return d.parallel(ev.fold, through, cls)


def parallel_circle(
    d: Drafter,
    ev: EdgeView,
    axis_plan: Point,
    axis_edge: Line,
    level_line: Line,
    contour: Line | Circle,
    *,
    side: Point | None = None,
    cls: LineClass = C.AUXILIARY,
) -> Circle:
    """The circle a level cuts from a surface of revolution with a vertical axis, drawn in the
    plan about the axis: its radius is taken with the compass from the edge view, between the
    axis and the point where the level meets the contour (a generator line, or a circle: then the
    root on the side of the axis where ``side`` lies)."""
    if isinstance(contour, Line):
        r = d.intersect(level_line, contour)
    else:
        if side is None:
            raise GeometryError("a circular contour needs the side of the axis to take the radius on")
        r = d.intersect(level_line, contour, side_of=(axis_edge, side))
    f = d.intersect(level_line, axis_edge)
    return d.compass(axis_plan, (f, r), cls)


def beside(line: Line, sign: float = 1.0) -> Point:
    """A reference point to the left (sign > 0) or right of ``line``, to choose a root by side."""
    ux, uy = line.direction
    return Point(line.p.x + sign * uy, line.p.y - sign * ux, line.view)


def level_points(
    d: Drafter,
    ev: EdgeView,
    p: Point,
    circle: Circle,
    symmetry: Line,
    cls: LineClass = C.CONSTRUCTION,
    names: tuple[str | None, str | None] = (None, None),
    label_elevation: bool = True,
) -> tuple[Proj, Proj]:
    """The two points of a section on the level through the edge-view point ``p``: where the
    recall of ``p`` meets the level's parallel circle in the plan, left and right of the plan of
    the plane of symmetry (in that order); their elevations by the height of ``p`` (in the
    elevation itself both are ``p``: ``label_elevation=False`` leaves them unlabelled there)."""
    recall = recall_to_plan(d, ev, p)
    out = []
    for sign, name in zip((1.0, -1.0), names, strict=True):
        label = f"{name}′" if name else None
        p1 = d.intersect(recall, circle, side_of=(symmetry, beside(symmetry, sign)), label=label, cls=cls)
        p2 = elevation_of(d, ev, p, p1, name if label_elevation else None, cls)
        out.append(Proj(p1, p2))
    return out[0], out[1]


# ----------------------------------------------------------------------------------------------
# cones: the kind of a section


def conic_kind(ev: EdgeView, contour: tuple[Line, Line], apex: Point, below: Point) -> str:
    """``"ellipse"``, ``"parabola"`` or ``"hyperbola"``: the section of a cone with a vertical axis
    by the plane seen edge-on in ``ev``, whose contour generators through the apex are
    ``contour``; ``below`` is a point of the axis on the nappe of the drawing (e.g. the base's centre).

    The edge meets both generators on that nappe (ellipse: the plane is less steep than the
    generators), is parallel to one (parabola: as steep), or meets one beyond the apex
    (hyperbola). Raises :class:`PlaneThroughApex` when the edge passes through the apex.
    """
    size = g._scale(apex, below, ev.edge.p)
    if abs(ev.edge.side(apex)) <= g.TOL * size:
        raise PlaneThroughApex(
            f"the cutting plane passes through the apex ({abs(ev.edge.side(apex)):.2e} mm off it in the "
            "edge view): the section is a point or a pair of generators"
        )
    ux, uy = ev.fold.direction
    apex_level = Line(apex, Point(apex.x + 10 * ux, apex.y + 10 * uy, apex.view))
    ref = apex_level.side(below)
    sides = []
    for gen in contour:
        try:
            p = g.intersect_lines(ev.edge, gen)
        except Parallel:
            return "parabola"
        sides.append(apex_level.side(p) * ref > 0)
    return "ellipse" if sides[0] == sides[1] else "hyperbola"


# ----------------------------------------------------------------------------------------------
# true shape by rabatment about the horizontal trace


def rabat_point(
    d: Drafter,
    frame: MongeFrame,
    hinge: Line,
    P: Proj,
    label: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
    *,
    far: bool = False,
    triangle: bool = False,
) -> Point:
    """A point of a plane revolved about the plane's horizontal trace into the plan.

    Its height is taken off the elevation with the divider; the true distance from the hinge is
    the hypotenuse of the right triangle on the perpendicular from the plan point to the hinge
    (:func:`drafting.dg.monge.rabat`). The revolution brings the plane down on the side of the hinge
    where the plan points lie, or, with ``far``, on the other side (the plane turned the obtuse
    way, which keeps the true shape clear of the plan). A point on the trace stays where it is.
    """
    if abs(hinge.side(P.plan)) <= g.TOL * g._scale(P.plan, hinge.p):
        return d.mark(P.plan, label, cls) if label else P.plan
    dist = d.offset(P.elev, frame.ground_elev)
    if not far:
        return rabat(d, hinge, P.plan, dist, label, cls, triangle=triangle)
    perp = d.perpendicular(hinge, P.plan)
    f = d.intersect(perp, hinge)
    leg = d.parallel(hinge, P.plan)
    t = d.lay_off(leg, P.plan, dist)
    if triangle:
        d.segment(f, t, C.CONSTRUCTION)
    arc = d.compass(f, (f, t), draw=False)
    other = -1.0 if hinge.side(P.plan) > 0 else 1.0
    out = d.intersect(perp, arc, side_of=(hinge, beside(hinge, other)), label=label, cls=cls)
    d.arc_mark(arc, out)
    d.note(
        f"{label or 'point'} revolved about the hinge, to its far side: true distance from the right triangle"
    )
    return out


def rabat_by_edge(
    d: Drafter,
    ev: EdgeView,
    hinge: Line,
    pivot: Point,
    p_edge: Point,
    p_plan: Point,
    label: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
    *,
    far: bool = False,
) -> Point:
    """A point of the plane seen edge-on in ``ev`` revolved about the plane's horizontal trace
    ``hinge`` into the plan, by the edge view: h shows there as the point ``pivot`` (the edge on
    the fold), so |pivot p_edge| is the true distance from h. The compass swings it down onto the
    fold; the recall of that point (∥ h in the plan) meets the perpendicular from the plan point
    to h in the revolved point — on the side of h where the plan point lies, or, with ``far``, on
    the other side. A point on the trace stays where it is."""
    if g.distance(pivot, p_edge) <= g.TOL * g._scale(pivot, p_edge):
        return d.mark(p_plan, label, cls) if label else p_plan
    fold = ev.fold_line
    circle = d.compass(pivot, (pivot, p_edge), draw=False)
    ahead = fold.param(p_edge) > fold.param(pivot)  # the plan point's side of h, seen along the fold
    towards = 1.0 if ahead != far else -1.0
    landing = d.intersect(fold, circle, nearest_to=fold.at(fold.param(pivot) + towards))
    start = g.heading(pivot, p_edge)
    sweep = (g.heading(pivot, landing) - start + 180.0) % 360.0 - 180.0
    d.arc(circle, start, sweep, C.CONSTRUCTION)
    recall = recall_to_plan(d, ev, landing)
    perp = d.perpendicular(hinge, p_plan)
    out = d.intersect(recall, perp, label=label, cls=cls)
    d.note(
        f"{label or 'point'} revolved about the trace: its distance from it swung onto the fold in the edge view"
    )
    return out


# ----------------------------------------------------------------------------------------------
# a section being drafted


@record
class Revolution:
    """A surface of revolution with a vertical axis, as drawn: its axis in the plan (a point) and
    in the edge view, and a meridian contour in the edge view — a contour generator (a cone), or
    the meridian circle (a sphere; ``side``: a point on the side of the axis to take radii on)."""

    axis_plan: Point
    axis_edge: Line
    contour: Line | Circle
    side: Point | None = None


class Section:
    """A plane section of a :class:`Revolution` being drafted, point by point.

    It holds the drafter, the edge view, the surface, the plane's horizontal trace (the hinge of
    the rabatment) and the plan of the plane of symmetry (⊥ the trace through the axis), and
    remembers where each point found lies in the edge view, for the rabatment.
    """

    def __init__(
        self, d: Drafter, ev: EdgeView, surface: Revolution, hinge: Line, symmetry: Line, far: bool = True
    ) -> None:
        self.d, self.ev, self.surface, self.hinge, self.symmetry, self.far = (
            d,
            ev,
            surface,
            hinge,
            symmetry,
            far,
        )
        self.edge_of: dict[Proj, Point] = {}
        self._pivot: Point | None = None

    @property
    def frame(self) -> MongeFrame:
        return self.ev.frame

    def found(self, p: Point, name: str, cls: LineClass = C.RESULT) -> Proj:
        """A point found in the edge view, on the plane of symmetry (labelled there when the edge
        view is an auxiliary one), brought into the plan and the elevation."""
        if not self.ev.is_elevation:
            self.d.mark(p, f"{name}₁", cls)
        P = from_edge(self.d, self.ev, p, self.symmetry, name=name, cls=cls)
        self.edge_of[P] = p
        return P

    def on_level(
        self, p: Point, cls: LineClass = C.CONSTRUCTION, names: tuple[str | None, str | None] = (None, None)
    ) -> tuple[Proj, Proj]:
        """The section's two points on the level through the edge point ``p`` (left, right)."""
        d, ev, s = self.d, self.ev, self.surface
        lvl = level(d, ev, p)
        circle = parallel_circle(d, ev, s.axis_plan, s.axis_edge, lvl, s.contour, side=s.side)
        pair = level_points(d, ev, p, circle, self.symmetry, cls, names, label_elevation=not ev.is_elevation)
        for P in pair:
            self.edge_of[P] = p
        return pair

    def rabat(self, P: Proj, label: str | None = None, cls: LineClass = C.CONSTRUCTION) -> Point:
        """P revolved about the trace by the edge view (:func:`rabat_by_edge`)."""
        d, ev = self.d, self.ev
        if self._pivot is None:
            self._pivot = d.intersect(ev.edge, ev.fold_line)
        p_edge = P.elev if ev.is_elevation else self.edge_of.get(P) or to_edge(d, ev, P)
        return rabat_by_edge(d, ev, self.hinge, self._pivot, p_edge, P.plan, label, cls, far=self.far)
