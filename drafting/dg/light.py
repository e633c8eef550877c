"""Shadows on the planes of projection under the conventional light of descriptive geometry.

The conventional light: parallel rays along the body diagonal of a cube standing on H against V,
from the upper left front to the lower right back — the direction :data:`LIGHT` = (−1, 1, −1) in
the frame's model coordinates (X towards the viewer, Y along the ground line to the right, Z up).
Both projections of a ray make 45° with the ground line: in the elevation the ray descends to
the right, in the plan (drawn with X down) it rises to the right, towards the ground line. The
draughtsman draws them with the 45° set square; nothing here uses :data:`LIGHT` as a number.

The shadow of a point P is where its ray first meets a plane of projection: the ray's
horizontal trace (on H) or its vertical trace (on V), whichever the ray reaches first — the one
met first going right along the ground line. The other trace is the *virtual* shadow (behind V
or under H), which a broken shadow of a segment needs: the shadow of AB with A on H and B on V
runs on H from Aₛ towards B's virtual shadow on H up to the ground line at K, and on V from K to
Bₛ. Labels: Aₛ′ for a shadow on H (its plan; its elevation lies on the ground line), Aₛ″ for one
on V, (Bₛ)′ for a virtual shadow.

Textbook: Monge, *Géométrie descriptive* (1799), § 130 ff. (theory of shadows); the 45° convention
as in every course of *ombres* since Leroy, *Traité de géométrie descriptive* (1834).
"""

from __future__ import annotations

from typing import Literal

from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Point
from drafting.core.record import field, record
from drafting.dg.monge import MongeFrame, Proj
from drafting.dg.views import SpaceLine
from drafting.tools.instruments import Drafter, GivenValue
from drafting.tools.steps import LineClass

C = LineClass

#: The conventional light's direction in model coordinates (X, Y, Z), not normalised.
LIGHT: tuple[float, float, float] = (-1.0, 1.0, -1.0)

#: The 45° of the light's projections with the ground line: the set square's angle, part of the
#: problem's data (the convention), not a number the construction found.
ANGLE = GivenValue(45.0, "45")

Plane = Literal["H", "V"]


@record
class Shadow:
    """The shadow of a point: ``point`` on the plane ``on`` (its two projections) and the ray
    that casts it. A point lying on a plane of projection is its own shadow and has no ray
    (:func:`lying_on`)."""

    point: Proj
    on: Plane
    name: str
    ray: SpaceLine | None = None
    #: the virtual shadow once drawn (:func:`virtual`), so that it is drawn once however often used
    drawn: dict[str, Proj] = field(default_factory=dict, compare=False, repr=False)


def lying_on(P: Proj, on: Plane, name: str) -> Shadow:
    """The shadow of a point that lies on H (or V): the point itself."""
    return Shadow(P, on, name)


def ray(d: Drafter, frame: MongeFrame, P: Proj, cls: LineClass = C.CONSTRUCTION) -> SpaceLine:
    """The light ray through P: the 45° set square on the ground line's direction, through P′
    (rising to the right) and through P″ (descending to the right)."""
    lines = []
    for p, ground, angle in ((P.plan, frame.ground_plan, ANGLE), (P.elev, frame.ground_elev, -ANGLE)):
        # the set square slides on the T-square, which lies along the ground line, pointing right
        along = d.line_through(p, p.moved(10, 0), parallel_to=ground, draw=False)
        lines.append(d.lay_off_angle(p, along.q, angle, cls, reach=10.0))
    return SpaceLine(lines[0], lines[1])


def shadow(
    d: Drafter,
    frame: MongeFrame,
    P: Proj,
    name: str,
    *,
    cls: LineClass = C.RESULT,
    light: SpaceLine | None = None,
) -> Shadow:
    """The shadow of P on H or V, whichever its ray meets first (see the module docstring).

    The ray's elevation meets the ground line in h″, its plan meets the ground line in v′; the
    ray goes to the right, so the trace met first is the one further left. Its other projection
    is found on the recall line: on H, h′ on the ray's plan; on V, v″ on the ray's elevation.
    ``light``: the ray, if already drawn.
    """
    r = light or ray(d, frame, P)
    # the draughtsman sees where each projection of the ray will meet the ground line, and draws
    # the ray only to the trace it meets first
    first_h = g.intersect_lines(r.elev, frame.ground_elev).x <= g.intersect_lines(r.plan, frame.ground_plan).x
    on: Plane
    if first_h:  # a point on H is its own shadow
        h2 = d.intersect(r.elev, frame.ground_elev, cls=C.CONSTRUCTION)
        s1 = frame.to_plan(d, h2, r.plan, label=f"{name}ₛ′", cls=cls)
        point, on = Proj(s1, h2), "H"
    else:
        v1 = d.intersect(r.plan, frame.ground_plan, cls=C.CONSTRUCTION)
        s2 = frame.to_elev(d, v1, r.elev, label=f"{name}ₛ″", cls=cls)
        point, on = Proj(v1, s2), "V"
    d.note(f"shadow of {name} on {on}: the trace of its light ray met first")
    return Shadow(point, on, name, r)


def virtual(d: Drafter, frame: MongeFrame, s: Shadow, on: Plane) -> Proj:
    """The virtual shadow of a point on the plane it does not reach first (behind V or under H),
    labelled (Aₛ)′ or (Aₛ)″; for ``on`` its real plane, the shadow itself."""
    if on == s.on:
        return s.point
    if on in s.drawn:
        return s.drawn[on]
    if s.ray is None:
        raise GeometryError(f"{s.name} lies on {s.on}: it casts no virtual shadow on the other plane")
    if on == "H":  # the ray's elevation continued to the ground line, recalled onto its plan
        h2 = d.intersect(s.ray.elev, frame.ground_elev, cls=C.CONSTRUCTION)
        out = Proj(frame.to_plan(d, h2, s.ray.plan, label=f"({s.name}ₛ)′", cls=C.CONSTRUCTION), h2)
    else:
        v1 = d.intersect(s.ray.plan, frame.ground_plan, cls=C.CONSTRUCTION)
        out = Proj(v1, frame.to_elev(d, v1, s.ray.elev, label=f"({s.name}ₛ)″", cls=C.CONSTRUCTION))
    s.drawn[on] = out
    return out


@record
class SegmentShadow:
    """The shadow of a segment: its pieces on H (in the plan) and on V (in the elevation), each
    as the two end points, and the break point K on the ground line (``None`` if unbroken)."""

    on_h: tuple[Point, Point] | None
    on_v: tuple[Point, Point] | None
    brk: Proj | None


def shadow_segment(
    d: Drafter,
    frame: MongeFrame,
    a: Shadow,
    b: Shadow,
    *,
    cls: LineClass = C.RESULT,
    label: str | None = None,
    brk: str | None = "K",
) -> SegmentShadow:
    """The shadow of the segment AB from the shadows of its ends.

    On one plane: the segment AₛBₛ in that plane's view. On two (say Aₛ on H, Bₛ on V): the
    line from Aₛ′ to B's virtual shadow on H crosses the ground line in the break point K′; the
    shadow is AₛK on H, and KBₛ on V (K″ is K′ recalled onto the ground line). ``label``: the
    shadow line's, ``brk``: the break point's (on the plan's ground line).
    """
    if a.on == b.on:
        pa, pb = (a.point.plan, b.point.plan) if a.on == "H" else (a.point.elev, b.point.elev)
        if pa != pb:
            d.segment(pa, pb, cls, label)
        return SegmentShadow((pa, pb), None, None) if a.on == "H" else SegmentShadow(None, (pa, pb), None)
    on_h, on_v = (a, b) if a.on == "H" else (b, a)
    far = virtual(d, frame, on_v, "H")
    to_far = d.line_through(on_h.point.plan, far.plan, C.CONSTRUCTION)
    k1 = d.intersect(to_far, frame.ground_plan, label=brk, cls=C.CONSTRUCTION)
    k2 = d.intersect(frame.recall(d, k1), frame.ground_elev)
    d.segment(on_h.point.plan, k1, cls, label)
    d.segment(k2, on_v.point.elev, cls)
    d.segment(k1, far.plan, C.HIDDEN)  # the virtual part, behind V
    d.note(f"shadow of {a.name}{b.name} broken at the ground line in K")
    return SegmentShadow((on_h.point.plan, k1), (k2, on_v.point.elev), Proj(k1, k2))
