"""Central projection on the sheet: the triangle of three vanishing points, and the visual ray.

Drafting operations only (the instruments of :class:`~drafting.tools.instruments.Drafter`):

- :func:`altitude`, :func:`orthocentre`: the principal point of a photograph is the orthocentre
  of the vanishing points of three mutually perpendicular directions (the foot of the centre of
  projection O on the image plane sees every side of the triangle under a right angle from O);
- :func:`thales_circle`: the circle on a segment as diameter, the locus of the right angle over
  it — on V₁V₂ it holds the centre of projection revolved about the horizon into the image;
- :func:`right_triangle_leg`: the leg of a right triangle from its hypotenuse and the other leg
  (compass and set square), the way the principal distance c comes out of the revolved centre;
- :func:`image_of`: the image of a point on a vertical picture plane whose plan is a line:
  the visual ray's plan meets the plane's trace, the recall line meets the ray's elevation.

Textbook: Fritz Hohenberg, *Konstruktive Geometrie in der Technik* (1956), §§ 56–60 (Perspektive,
Fluchtpunkte; Rekonstruktion aus drei Fluchtpunkten); E. H. Thompson, "The geometrical theory
of the camera and its application in photogrammetry", *Photogrammetric Record* 2 (1957).
"""

from __future__ import annotations

from drafting.core.geometry import Circle, Line, Point
from drafting.dg.conics import midpoint
from drafting.dg.monge import MongeFrame, Proj
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

__all__ = ["altitude", "image_of", "orthocentre", "right_triangle_leg", "thales_circle"]

C = LineClass


def altitude(
    d: Drafter, apex: Point, a: Point, b: Point, cls: LineClass = C.CONSTRUCTION, label: str | None = None
) -> Line:
    """The altitude of a triangle from ``apex`` on the side ab: the set square laid on ab and slid
    to ``apex``, drawn from the apex through its foot on ab.

    >>> from drafting.core.geometry import Point
    >>> d = Drafter()
    >>> h = altitude(d, Point(0, 10, "v"), Point(-5, 0, "v"), Point(5, 0, "v"))
    >>> abs(h.direction[0]) < 1e-12
    True
    """
    side = d.line_through(a, b)
    return d.perpendicular(side, apex, cls, label)


def orthocentre(
    d: Drafter,
    a: Point,
    b: Point,
    c: Point,
    *,
    label: str | None = None,
    cls: LineClass = C.RESULT,
) -> tuple[Point, Line, Line]:
    """The orthocentre of the triangle abc, where the altitudes from c (on ab) and from a (on bc)
    cross; returns it with those two altitudes (the first one is the principal line of a photo
    whose vanishing point of the vertical is c)."""
    hc = altitude(d, c, a, b)
    ha = altitude(d, a, b, c)
    return d.intersect(hc, ha, label=label, cls=cls), hc, ha


def thales_circle(
    d: Drafter, a: Point, b: Point, cls: LineClass = C.CONSTRUCTION, label: str | None = None
) -> tuple[Circle, Point]:
    """The circle on ab as diameter (Thales): about the midpoint of ab (found with compass and
    ruler), through a. Returns the circle and its centre."""
    m = midpoint(d, a, b)
    return d.compass(m, (m, a), cls, label), m


def right_triangle_leg(
    d: Drafter,
    foot: Point,
    apex: Point,
    hypotenuse: tuple[Point, Point],
    *,
    near: Point | None = None,
    label: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
) -> Point:
    """The right triangle with its right angle at ``foot``, one leg ``foot``–``apex`` and the
    hypotenuse as long as the opening ``hypotenuse``: the perpendicular to foot–apex at ``foot``
    (set square) cut by the circle about ``apex`` of that opening. Returns the third vertex (the
    root nearer ``near``, if given, else the one to the left of foot→apex); its distance from
    ``foot`` is the other leg."""
    leg = d.line_through(foot, apex)
    across = d.perpendicular(leg, foot, cls)
    arc = d.compass(apex, hypotenuse, draw=False)
    ux, uy = leg.direction
    rule = {"nearest_to": near} if near is not None else {"side_of": (leg, foot.moved(uy, -ux))}
    p = d.intersect(across, arc, **rule, label=label, cls=cls if label else None)
    d.arc_mark(arc, p, cls=cls)
    return p


def image_of(
    d: Drafter,
    frame: MongeFrame,
    S: Proj,
    P: Proj,
    trace: Line,
    *,
    label: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
) -> Proj:
    """The image of P on a vertical picture plane with the plan ``trace``, seen from the station
    point S: the plan S′P′ of the visual ray meets the trace in p′ (the plane is edge-on in the
    plan), and p′'s recall line meets the ray's elevation S″P″ in p″. Returns the image point
    by its plan and elevation (``label``: ``p`` gives ``p′`` and ``p″``)."""
    ray_plan = d.ruler(S.plan, P.plan, cls)
    p1 = d.intersect(ray_plan, trace, label=f"{label}′" if label else None, cls=cls if label else None)
    ray_elev = d.ruler(S.elev, P.elev, cls)
    p2 = frame.to_elev(d, p1, ray_elev, label=f"{label}″" if label else None, cls=cls if label else None)
    return Proj(p1, p2)
