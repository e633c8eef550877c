"""Revolution of a point about an axis perpendicular to a projection plane.

Monge, *Géométrie descriptive* (1799): a point revolving about a vertical axis (perpendicular
to the horizontal plane H) describes a horizontal circle; the axis shows as a point O′ in the
plan, the circle in true shape about O′, and in the elevation the circle is seen edge-on as a
segment of the horizontal through P″. Likewise about an axis perpendicular to the vertical plane
V (an axis "de bout", parallel to X): it shows as a point O″ in the elevation, the circle in true
shape about O″, and in the plan the circle is edge-on, on the parallel to the ground line
through P′.

- :func:`revolve` turns a point by an angle (protractor) or until it reaches a given line of the
  view where the axis is a point (compass and ruler), and carries the new position into the
  other view by its recall line;
- :func:`make_frontal` and :func:`make_horizontal` revolve a line PQ about the axis through P
  until it is frontal (its elevation then shows the true length and the angle with H) or
  horizontal (its plan shows the true length and the angle with V);
- :func:`read_inclination` reads the acute angle of a line with a reference line (the ground
  line, a fold line) with the protractor.

Angles are as seen on the sheet, counter-clockwise positive: in the plan that is the positive
(right-handed) rotation about +Z (X towards Y), in the elevation about +X (Y towards Z).
"""

from __future__ import annotations

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Line, Point
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj
from drafting.tools.instruments import Angle, Drafter, deg_of
from drafting.tools.steps import LineClass

C = LineClass


def _pair(P: Proj, view: str) -> tuple[Point, Point]:
    """P's projection in ``view`` and in the other principal view."""
    return (P.plan, P.elev) if view == PLAN else (P.elev, P.plan)


def _proj(view: str, seen: Point, other: Point) -> Proj:
    return Proj(seen, other) if view == PLAN else Proj(other, seen)


def revolve(
    d: Drafter,
    frame: MongeFrame,
    axis: Point,
    P: Proj,
    *,
    angle_deg: Angle | None = None,
    onto: Line | None = None,
    near: Point | None = None,
    label: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
) -> Proj:
    """Revolve P about the axis that shows as the point ``axis``: a vertical axis when ``axis``
    is a plan point, an axis perpendicular to V when it is an elevation point.

    Exactly one of ``angle_deg`` (the turn, sheet-counter-clockwise in the axis' view, laid off
    with the protractor: given data, or the angle between two drawn lines) and ``onto`` (a line
    of the axis' view the point is turned onto; of the two points where the circle of P meets
    it, the one nearest ``near``, by default nearest P's projection: the smaller turn) must be
    given. In the axis' view the point moves on the circle about ``axis`` through its projection
    (drawn as the arc it sweeps); in the other view on the parallel to the ground line through
    its projection, where the recall line of the new position meets it. ``label`` (e.g.
    ``"(B)"``) labels both new projections (``(B)′``,
    ``(B)″``). Returns the revolved point.
    """
    if (angle_deg is None) == (onto is None):
        raise TypeError("revolve() needs exactly one of angle_deg= or onto=")
    if axis.view not in (PLAN, ELEVATION):
        raise GeometryError(f"a revolution axis shows as a point of the plan or the elevation, not {axis}")
    view = axis.view
    other = ELEVATION if view == PLAN else PLAN
    seen, far = _pair(P, view)
    radius = g.distance(axis, seen)
    if radius <= g.TOL * g._scale(axis, seen):  # the point lies on the axis: it stays where it is
        if label:
            d.mark(seen, f"{label}{_prime(view)}", cls)
            d.mark(far, f"{label}{_prime(other)}", cls)
        return P
    kind = "vertical axis" if view == PLAN else "axis perpendicular to V"
    with d.group(f"revolution of {label or 'a point'} about the {kind}"):
        circle = d.compass(axis, (axis, seen), draw=False)
        if angle_deg is not None:
            ray = d.lay_off_angle(axis, seen, angle_deg, C.CONSTRUCTION, reach=circle.radius)
            new = d.intersect(ray, circle, nearest_to=ray.q)
        else:
            assert onto is not None
            g.same_view(onto.p, axis)
            new = d.intersect(onto, circle, nearest_to=near if near is not None else seen)
        start = g.heading(axis, seen)
        sweep = (g.heading(axis, new) - start + 180.0) % 360.0 - 180.0
        if abs(sweep) > 1e-12:
            d.arc(circle, start, sweep, C.CONSTRUCTION)
        ground = frame.ground_elev if other == ELEVATION else frame.ground_plan
        path = d.parallel(ground, far)  # the edge view of the circle's plane
        new_far = d.intersect(frame.recall(d, new), path)
        if label:
            d.mark(new, f"{label}{_prime(view)}", cls)
            d.mark(new_far, f"{label}{_prime(other)}", cls)
    turn = f"by {deg_of(angle_deg):g}°" if angle_deg is not None else "onto the given line"
    d.note(
        f"{label or 'point'} revolved about the {kind} {turn}: circle in the {view}, parallel in the {other}"
    )
    return _proj(view, new, new_far)


def _prime(view: str) -> str:
    return "′" if view == PLAN else "″"


def make_frontal(
    d: Drafter, frame: MongeFrame, P: Proj, Q: Proj, label: str | None = None, cls: LineClass = C.CONSTRUCTION
) -> Proj:
    """Revolve Q about the vertical axis through P until PQ is frontal (parallel to V): in the
    plan Q′ turns about P′ onto the parallel to the ground line through P′. The elevation of
    P(Q) then shows PQ in true length and its angle with H. Returns the revolved Q."""
    onto = d.parallel(frame.ground_plan, P.plan)
    return revolve(d, frame, P.plan, Q, onto=onto, near=Q.plan, label=label, cls=cls)


def make_horizontal(
    d: Drafter, frame: MongeFrame, P: Proj, Q: Proj, label: str | None = None, cls: LineClass = C.CONSTRUCTION
) -> Proj:
    """Revolve Q about the axis through P perpendicular to V until PQ is horizontal: in the
    elevation Q″ turns about P″ onto the horizontal through P″. The plan of P(Q) then shows PQ
    in true length and its angle with V. Returns the revolved Q."""
    onto = d.parallel(frame.ground_elev, P.elev)
    return revolve(d, frame, P.elev, Q, onto=onto, near=Q.elev, label=label, cls=cls)


def read_inclination(
    d: Drafter, name: str, p: Point, q: Point, ref: Line, *, arc_mm: float = 10.0, reach_mm: float = 15.0
) -> float:
    """The acute angle (0°–90°) between line pq and the reference line ``ref``, read at ``p``
    with the protractor: the parallel to ``ref`` through ``p`` is drawn, and the protractor is
    laid from it towards q (set the right way round, so that the reading is positive)."""
    g.same_view(p, q, ref.p)
    if g.distance(p, q) <= g.TOL * g._scale(p, q):
        raise GeometryError(f"the line to read the inclination of has coincident points {p} and {q}")
    sign = 1.0 if ref.param(q) >= ref.param(p) else -1.0  # which way along ref q lies
    length = max(reach_mm, arc_mm + 3.0)
    base = ref if ref.side(p) == 0 else d.parallel(ref, p)  # p off the reference line: its parallel
    r = d.lay_off(base, p, sign * length, free=True)  # any point of the parallel on q's side
    sweep = (g.heading(p, q) - g.heading(p, r) + 180.0) % 360.0 - 180.0
    if sweep >= 0:
        return d.read_angle(name, p, r, q, arc_mm=arc_mm)
    return d.read_angle(name, p, q, r, arc_mm=arc_mm)
