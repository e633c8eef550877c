"""Surfaces as textbooks draw them, and the compound operations built on them.

Every function here is made only of the instruments of :class:`~drafting.tools.instruments.Drafter`
and the Monge operations of :mod:`drafting.dg.monge`: no coordinate arithmetic on model numbers.
Each logs its primitive operations under a group (the drafter's log), so that a checker can
re-verify them. Labels are the caller's: the kernel draws unlabelled points unless told a name.

- :func:`sphere`, :func:`vertical_cone`, :func:`frontal_cone`, :func:`cylinder` draw outlines;
- :func:`cones_by_sphere`: the common generator of a cone with a vertical axis and a cone with an
  axis parallel to Y, both with vertex O, by an auxiliary sphere about O (Hashish & Shebl, Fig. 5
  step 2);
- :func:`line_cylinder_by_plane`: a line through a point of a cylinder's axis cut by the cylinder,
  by the auxiliary plane through the line parallel to the axis, shown in true size by rabatment
  about its horizontal line (Fig. 5 step 5); :func:`line_cylinder_by_point_view`: the same for any
  line, by two auxiliary views that show the axis as a point and the cylinder as a circle;
- :func:`true_length`, :func:`true_triangle`, :func:`true_angle`, :func:`point_line_distance`.
"""

from __future__ import annotations

from drafting.core import geometry as g
from drafting.core.errors import GeometryError, NoIntersection, Parallel, Tangent, UserError
from drafting.core.geometry import Circle, Line, Point
from drafting.core.record import record
from drafting.dg.monge import ELEVATION, PLAN, MongeFrame, Proj, View, aux_view, back, project, rabat
from drafting.tools.instruments import Angle, Drafter, Length, Span, deg_of, mm_of
from drafting.tools.steps import LineClass

C = LineClass


class NoCommonGenerator(UserError, GeometryError):
    """Two cones with a common vertex share no real generator."""


def _neg(x: Angle) -> Angle:
    return (x[1], x[0]) if isinstance(x, tuple) else -x


# ----------------------------------------------------------------------------------------------
# outlines


def sphere(d: Drafter, O: Proj, radius_mm: Length, cls: LineClass = C.AUXILIARY) -> tuple[Circle, Circle]:
    """A sphere about O by its outlines: a circle of the same radius in each view."""
    with d.group("sphere by its outlines"):
        c1 = d.compass(O.plan, radius_mm, cls)
        c2 = d.compass(O.elev, radius_mm, cls)
    if d.logging:  # the protocol's words: formatted only when the log is kept
        d.note(f"sphere about O of radius {mm_of(radius_mm):.3f} mm drawn by its outlines")
    return c1, c2


def _generator(
    d: Drafter,
    apex: Point,
    axis_to: Point,
    angle_deg: Angle,
    length_mm: float,
    cls: LineClass,
    label: str | None = None,
) -> Line:
    """A generator through ``apex`` at ``angle_deg`` from the axis ray apex→axis_to (protractor)."""
    return d.lay_off_angle(apex, axis_to, angle_deg, cls, label, reach=length_mm)


def vertical_cone(
    d: Drafter,
    O: Proj,
    nu_deg: Angle,
    length_mm: float,
    up: bool = True,
    cls: LineClass = C.AUXILIARY,
    label: str | None = None,
) -> tuple[Line, Line]:
    """A cone of revolution with a vertical axis through O and semi-vertex angle ν: its two
    contour generators in the elevation, laid off with the protractor from the axis."""
    axis_to = O.elev.moved(0, -10 if up else 10)
    with d.group("cone with a vertical axis by its contour generators"):
        _axis(d, O.elev, axis_to, perpendicular=True)
        l1 = _generator(d, O.elev, axis_to, nu_deg, length_mm, cls, label)
        l2 = _generator(d, O.elev, axis_to, _neg(nu_deg), length_mm, cls)
    if d.logging:
        d.note(
            f"cone with vertical axis through O, semi-vertex angle {deg_of(nu_deg):g}°: contour generators"
        )
    return l1, l2


def frontal_cone(
    d: Drafter,
    O: Proj,
    phi_deg: Angle,
    length_mm: float,
    toward_minus_y: bool = True,
    cls: LineClass = C.AUXILIARY,
    label: str | None = None,
) -> tuple[Line, Line]:
    """A cone of revolution whose axis through O is parallel to Y, semi-vertex angle φ: its two
    contour generators in the elevation."""
    axis_to = O.elev.moved(-10 if toward_minus_y else 10, 0)
    with d.group("cone with an axis parallel to the ground line by its contour generators"):
        _axis(d, O.elev, axis_to, perpendicular=False)
        l1 = _generator(d, O.elev, axis_to, phi_deg, length_mm, cls, label)
        l2 = _generator(d, O.elev, axis_to, _neg(phi_deg), length_mm, cls)
    d.note(
        f"cone with axis through O parallel to Y, semi-vertex angle {deg_of(phi_deg):g}°: contour generators"
    )
    return l1, l2


def _axis(d: Drafter, through: Point, to: Point, *, perpendicular: bool) -> None:
    """Log the line from ``through`` towards ``to`` set with the set square on the view's
    reference (its ground line): the axis the protractor is set on. Not drawn; the protractor's
    own σ_angle stands for the error of setting it."""
    ref = d.reference(through.view)
    axis = Line(through, to)
    if ref is None:
        d._log("line", axis, (through, to))
    else:
        d._log("perpendicular" if perpendicular else "parallel", axis, (ref, through))


def offset_line(
    d: Drafter,
    line: Line,
    through: Point,
    dist_mm: Length,
    side: float,
    cls: LineClass,
    label: str | None = None,
    reach: Point | None = None,
) -> Line:
    """The parallel to ``line`` at ``dist_mm``, on its left (side > 0) or right: a perpendicular
    at ``through`` (a point of the line), the distance laid off on it, and the parallel."""
    with d.group("parallel at a distance"):
        perp = d.perpendicular(line, through)
        ahead = perp.at(perp.param(through) + 1.0)
        towards_left = line.side(ahead) > line.side(through)
        sign = 1.0 if towards_left == (side > 0) else -1.0
        if isinstance(dist_mm, (Span, tuple)):
            p = d.lay_off(perp, through, dist_mm, sign=sign)
        else:
            p = d.lay_off(perp, through, -dist_mm if sign < 0 else dist_mm)
        return d.parallel(line, p, cls, label, reach=reach)


def cylinder(
    d: Drafter,
    axis: tuple[Line, Line],
    from_: Proj,
    to: Proj,
    r_mm: Length,
    cls: LineClass = C.AUXILIARY,
    label: str | None = None,
) -> dict[str, tuple[Line, Line]]:
    """A cylinder of revolution of any axis by its contour generators: in each view the two lines
    parallel to the axis' projection at the radius, drawn from ``from_`` to ``to``."""
    out: dict[str, tuple[Line, Line]] = {}
    with d.group("cylinder by its contour generators"):
        views = ((PLAN, axis[0], from_.plan, to.plan), (ELEVATION, axis[1], from_.elev, to.elev))
        for view, ax, a, b in views:
            end = d.perpendicular(ax, b)
            pair = []
            for k, side in enumerate((1.0, -1.0)):
                gen = offset_line(
                    d, ax, a, r_mm, side, cls, label if (k == 0 and view == ELEVATION) else None
                )
                d.extend(gen, d.intersect(gen, end))
                pair.append(gen)
            out[view] = (pair[0], pair[1])
    if d.logging:
        d.note(f"cylinder of radius {mm_of(r_mm):.3f} mm about the axis: contour generators in both views")
    return out


# ----------------------------------------------------------------------------------------------
# cone ∩ cone by an auxiliary sphere


@record
class ConesCut:
    """The common generator OD of two cones, and the construction lines that found it."""

    D: Proj
    gen1: Line  #: the first cone's contour generator used (elevation)
    gen2: Line  #: the second cone's contour generator used (elevation)


def cones_by_sphere(
    d: Drafter,
    frame: MongeFrame,
    O: Proj,
    nu_deg: Angle,
    phi_deg: Angle,
    radius_mm: Length,
    *,
    labels: tuple[str | None, str | None] = (None, None),
    point: str | None = None,
    cls: LineClass = C.CONSTRUCTION,
) -> ConesCut:
    """The common generator of two cones with vertex O — the first with the vertical through O
    as axis and semi-vertex angle ν, the second with its axis through O parallel to Y and
    semi-vertex angle φ — on the side Z > Z_O, Y < Y_O, X < X_O.

    An auxiliary sphere of radius R about O cuts the first cone in a horizontal circle and the
    second in a circle of a plane Y = const; both are edge-on in the elevation, so they cross in
    D″. In the plan, the first circle is a circle about O′ of radius R·sin ν (taken from the
    elevation with the divider) and the recall line from D″ meets it in D′ (two roots: the one
    with X < X_O is taken). ``labels`` name the cones' contour generators, ``point`` the point D
    (its projections get ′ and ″); unlabelled by default. Raises :class:`NoCommonGenerator` when
    ν + φ < 90°.
    """
    frame.attach(d)
    with d.group("common generator of two cones by an auxiliary sphere about their vertex"):
        # only the sphere's contour in the elevation is used: the plan outline would be clutter
        s2 = d.compass(O.elev, radius_mm, C.AUXILIARY)
        if d.logging:
            d.note(
                f"auxiliary sphere about O of radius {mm_of(radius_mm):.3f} mm (its contour in the elevation)"
            )
        reach = 1.15 * mm_of(radius_mm)
        if d.logging:  # both contour generators of each cone, for the drawing
            g1 = vertical_cone(d, O, nu_deg, reach, label=labels[0])[0]
            g2 = frontal_cone(d, O, phi_deg, reach, label=labels[1])[0]
        else:  # only the one the construction uses
            g1 = _generator(d, O.elev, O.elev.moved(0, -10), nu_deg, reach, C.AUXILIARY)
            g2 = _generator(d, O.elev, O.elev.moved(-10, 0), phi_deg, reach, C.AUXILIARY)
        # the first cone's contour generator meets the sphere's contour at height R cos ν: the edge
        # view of circle 1
        e1 = d.intersect(g1, s2, side_of=(_horizontal(O.elev), O.elev.moved(0, -1)))
        circle1 = d.parallel(frame.ground_elev, e1)
        # the second's meets it at Y = −R cos φ: the edge view of circle 2 is a recall line
        e2 = d.intersect(g2, s2, side_of=(_vertical(O.elev), O.elev.moved(-1, 0)))
        circle2 = d.perpendicular(frame.ground_elev, e2)
        D2 = d.intersect(circle1, circle2, label=f"{point}″" if point else None)
        # plan: circle 1 in true shape about O′, radius from the elevation (|e1 to the axis|)
        axis2 = d.line_through(O.elev, O.elev.moved(0, -10), perpendicular_to=frame.ground_elev, draw=False)
        r1 = d.foot(e1, axis2)
        c1 = d.compass(O.plan, (r1, e1))
        recall = frame.recall(d, D2)
        minus_x = O.plan.moved(0, -1)  # the side X < X_O of the horizontal through O′
        try:
            D1 = d.intersect(
                recall, c1, side_of=(_horizontal(O.plan), minus_x), label=f"{point}′" if point else None
            )
        except Tangent:  # ν + φ = 90°: the generator lies in the plane X = X_O
            level = d.line_through(O.plan, O.plan.moved(10, 0), parallel_to=frame.ground_plan, draw=False)
            D1 = d.intersect(recall, level, label=f"{point}′" if point else None)
        except NoIntersection:
            nu, phi = deg_of(nu_deg), deg_of(phi_deg)
            first, second = labels[0] or "the first cone", labels[1] or "the second cone"
            raise NoCommonGenerator(
                f"cones {first} (semi-vertex angle {nu:g}°) and {second} ({phi:g}°) share no real "
                f"generator: {nu:g}° + {phi:g}° = {nu + phi:g}° < 90°; choose angles whose sum is ≥ 90°"
            ) from None
    d.note("common generator OD of the two cones by an auxiliary sphere about O")
    return ConesCut(Proj(D1, D2), g1, g2)


def _vertical(p: Point) -> Line:
    return Line(p, p.moved(0, -10))


def _horizontal(p: Point) -> Line:
    return Line(p, p.moved(10, 0))


# ----------------------------------------------------------------------------------------------
# true lengths and true shapes


def height_difference(d: Drafter, P: Point, Q: Point) -> float:
    """|ΔZ| between two elevation points in sheet mm: the distance from Q″ to the horizontal
    through P″, taken with the divider — as a bare number, which a protocol checker cannot
    trace; :func:`height_span` gives the opening itself."""
    hor = Line(P, P.moved(10, 0))
    return abs(d._jitter_length(hor.side(Q)))


def height_span(d: Drafter, P: Point, Q: Point) -> Span:
    """The divider set on |ΔZ| between two elevation points: from Q″ to its foot on the
    horizontal through P″ (the T-square's line, not drawn)."""
    hor = Line(P, P.moved(10, 0))
    mm = abs(hor.side(Q))
    if not d.logging:
        return Span(Q, Q, mm)
    ref = d.reference(P.view)
    d._log("parallel", hor, (ref, P)) if ref is not None else d._log("line", hor, (P, hor.q))
    span = d.offset(Q, hor)
    return Span(span.a, span.b, mm)


def true_length(
    d: Drafter,
    frame: MongeFrame,
    P: Proj,
    Q: Proj,
    name: str,
    *,
    read: bool = True,
    draw: bool = True,
    label: str | None = None,
) -> float:
    """The true length of PQ by the right triangle on the plan: legs P′Q′ and |Z_P − Z_Q|.

    Returns the true length in sheet mm; with ``read`` it is also read with the scale as ``name``.
    """
    return true_length_span(d, frame, P, Q, name, read=read, draw=draw, label=label).mm


def true_length_span(
    d: Drafter,
    frame: MongeFrame,
    P: Proj,
    Q: Proj,
    name: str,
    *,
    read: bool = True,
    draw: bool = True,
    label: str | None = None,
) -> Span:
    """:func:`true_length`, as the opening between the ends of the hypotenuse (for the divider)."""
    frame.attach(d)
    with d.group("true length by the right triangle"):
        dz = height_span(d, P.elev, Q.elev)
        if g.distance(P.plan, Q.plan) == 0:
            if read:
                d.read_length(name, P.elev, Q.elev, frame.scale)
            return Span(P.elev, Q.elev, dz.mm)
        base = Line(P.plan, Q.plan)
        perp = d.perpendicular(base, Q.plan, draw=draw)
        t = d.lay_off(perp, Q.plan, dz)
        if draw:
            d.segment(P.plan, t, C.CONSTRUCTION, label)
        if read:
            d.read_length(name, P.plan, t, frame.scale)
        return Span(P.plan, t, g.distance(P.plan, t))


def true_triangle(
    d: Drafter,
    frame: MongeFrame,
    V: Proj,
    P: Proj,
    Q: Proj,
    at: Point,
    toward: Point,
    labels: tuple[str | None, str | None, str | None] = ("(V)", "(P)", "(Q)"),
) -> tuple[Point, Point, Point]:
    """The true shape of triangle VPQ drawn at ``at`` (the image of V), VP along ``toward`` (both
    free: anywhere on the sheet): three true lengths, then Q by two compass arcs (on the left of
    V→P). ``labels`` name the three points of the true shape."""
    with d.group("true shape of a triangle"):
        vp = true_length_span(d, frame, V, P, "", read=False)
        vq = true_length_span(d, frame, V, Q, "", read=False)
        pq = true_length_span(d, frame, P, Q, "", read=False)
        v = d.free(at, label=labels[0], cls=C.CONSTRUCTION, draw=True)
        base = d.ruler(v, d.free(toward))
        p = d.lay_off(base, v, vp, labels[1], C.CONSTRUCTION)
        q = _third(d, v, p, vq, pq, base)
        d.mark(q, labels[2], C.CONSTRUCTION)
        d.segment(v, q, C.CONSTRUCTION)
        d.segment(p, q, C.CONSTRUCTION)
    return v, p, q


def _third(d: Drafter, v: Point, p: Point, vq: Length, pq: Length, base: Line) -> Point:
    left = Point(v.x + base.direction[1], v.y - base.direction[0], v.view)
    return d.intersect(d.compass(v, vq), d.compass(p, pq), side_of=(base, left))


def true_angle(
    d: Drafter, frame: MongeFrame, V: Proj, P: Proj, Q: Proj, name: str, at: Point, toward: Point
) -> float:
    """The true angle PVQ (0°–180°) between two lines through V, read with the protractor on
    the true shape of the triangle VPQ."""
    v, p, q = true_triangle(d, frame, V, P, Q, at, toward)
    return abs(d.read_angle(name, v, p, q))


def point_line_distance(
    d: Drafter, frame: MongeFrame, Q: Proj, A: Proj, B: Proj, name: str, at: Point, toward: Point
) -> float:
    """The distance from Q to the line AB: the perpendicular from Q to AB on the true shape of
    triangle ABQ, read with the scale."""
    a, b, q = true_triangle(d, frame, A, B, Q, at, toward, ("(A)", "(B)", "(Q)"))
    f = d.foot(q, Line(a, b))
    return d.read_length(name, q, f, frame.scale)


# ----------------------------------------------------------------------------------------------
# line ∩ cylinder


@record
class CylinderCut:
    """Where a line through the axis point O meets a cylinder of revolution about OD.

    ``P1`` is the root beyond O (on the side of O away from P), ``A`` the foot of P1 on the axis;
    ``rab`` holds the rabatted points ((O), (D), (P), (P1), (A)) of the auxiliary plane, ``hinge`` its
    hinge in the plan, and ``c_mm`` the true distance |OA| in sheet mm.
    """

    P1: Proj
    A: Proj
    rab: dict[str, Point]
    hinge: Line
    c_mm: float
    alpha_deg: float


def line_cylinder_by_plane(
    d: Drafter,
    frame: MongeFrame,
    O: Proj,
    D: Proj,
    P: Proj,
    r_mm: Length,
    *,
    names: tuple[str | None, str | None] = (None, None),
    cls: LineClass = C.RESULT,
    rab: str | None = None,
    label_p1: bool = True,
    hinge_point: str | None = None,
) -> CylinderCut:
    """Line OP ∩ the cylinder of radius r about the axis OD, by the auxiliary plane through OP
    parallel to the axis — which, since OP and the axis both pass through O, is the plane ODP.

    The plane is revolved about its horizontal line through O into the horizontal plane through O
    (the plan): there it cuts the cylinder in the two generators parallel to O(D) at distance r,
    and (P₁) is where O(P), produced beyond O, meets the one on the far side from (P). (A) is the foot
    of (P₁) on O(D). Both are brought back by the perpendicular to the hinge (the affinity of the
    rabatment has its axis through O), then into the elevation by their recall lines.

    ``names`` label the cut point and its foot in the plan and the elevation (with ′ and ″),
    ``rab`` (a format such as ``"[{}]"``) the rabatted points D, P and those two, and
    ``hinge_point`` the point of the hinge found in the elevation; all unlabelled by default.
    """
    if _on(P.plan, O.plan, D.plan) and _on(P.elev, O.elev, D.elev):
        raise Parallel(
            f"line OP (P′ {P.plan}, P″ {P.elev}) is parallel to the cylinder axis OD (D′ {D.plan}, "
            f"D″ {D.elev}): it is the axis itself and meets the cylinder nowhere"
        )
    if g.distance(O.plan, P.plan) == 0:
        raise GeometryError(
            "the plan of OP is a point (P on the vertical through O): revolve about another line"
        )
    frame.attach(d)

    def lab(name: str | None, fmt: str | None = "{}′") -> str | None:
        return fmt.format(name) if name and fmt else None

    first, foot = names
    with d.group("a line through a point of the axis meets a cylinder, by the plane through both"):
        # the horizontal through O of the plane ODP: where the horizontal through O″ meets D″P″
        hor2 = d.parallel(frame.ground_elev, O.elev)
        dp2 = d.ruler(D.elev, P.elev)
        dp1 = d.ruler(D.plan, P.plan)
        K2 = d.intersect(hor2, dp2, label=lab(hinge_point, "{}″"), cls=C.CONSTRUCTION)
        K1 = frame.to_plan(d, K2, dp1, label=lab(hinge_point), cls=C.CONSTRUCTION)
        hinge = d.ruler(O.plan, K1, C.AXIS)
        # revolve D and P about the hinge: their heights above O taken from the elevation
        rD = _rabat(d, hinge, D.plan, height_span(d, O.elev, D.elev), lab("D", rab))
        rP = _rabat(d, hinge, P.plan, height_span(d, O.elev, P.elev), lab("P", rab))
        axis = d.ruler(O.plan, rD, C.AXIS)
        ray = d.ruler(rP, O.plan)
        far = -1.0 if axis.side(rP) > 0 else 1.0  # the generator on the side away from (P)
        gen = offset_line(d, axis, O.plan, r_mm, far, C.AUXILIARY)
        rP1 = d.intersect(ray, gen, label=lab(first, rab), cls=C.CONSTRUCTION)
        if ray.param(rP1) < ray.param(O.plan):  # Line rP→O: beyond O means past O
            raise GeometryError("the generator meets OP before O: P lies behind the camera")
        rA = d.foot(rP1, axis, label=lab(foot, rab))
        c_mm = g.distance(O.plan, rA)
        # back to the plan and the elevation
        op1 = d.line_through(O.plan, P.plan)
        od1 = d.line_through(O.plan, D.plan)
        P1p = d.intersect(d.perpendicular(hinge, rP1), op1, label=lab(first) if label_p1 else None, cls=cls)
        A1p = d.intersect(d.perpendicular(hinge, rA), od1, label=lab(foot), cls=cls)
        op2 = d.line_through(O.elev, P.elev)
        od2 = d.line_through(O.elev, D.elev)
        P1e = frame.to_elev(d, P1p, op2, label=lab(first, "{}″") if label_p1 else None, cls=cls)
        A1e = frame.to_elev(d, A1p, od2, label=lab(foot, "{}″"), cls=cls)
    hd = g.heading(O.plan, rD) - g.heading(O.plan, rP1)
    alpha = abs((hd + 180.0) % 360.0 - 180.0)
    d.note("the line meets the cylinder: the auxiliary plane through it parallel to the axis, in true size")
    return CylinderCut(
        Proj(P1p, P1e), Proj(A1p, A1e), {"(D)": rD, "(P)": rP, "(P1)": rP1, "(A)": rA}, hinge, c_mm, alpha
    )


def _on(p: Point, a: Point, b: Point) -> bool:
    """Whether ``p`` lies (within rounding) on the projection of line ab, a point if a = b."""
    tol = g.TOL * g._scale(p, a, b)
    if g.distance(a, b) <= tol:
        return g.distance(p, a) <= tol
    return abs(Line(a, b).side(p)) <= tol


def _rabat(d: Drafter, hinge: Line, p: Point, dist: Length, label: str | None) -> Point:
    return rabat(d, hinge, p, dist, label, C.CONSTRUCTION)


def line_cylinder_by_point_view(
    d: Drafter,
    frame: MongeFrame,
    O: Proj,
    D: Proj,
    P: Proj,
    Q: Proj,
    r_mm: Length,
    *,
    offset_mm: float = 30.0,
) -> tuple[Proj, Proj]:
    """Line PQ ∩ the cylinder of radius r about the axis OD, for any line, by the point view of
    the axis: an auxiliary view with its fold parallel to O′D′ shows the axis in true length, a
    second with its fold perpendicular to that shows it as a point and the cylinder as a circle.
    The line's projection there meets the circle; the two points go back view by view.
    Returns both roots, ordered along P→Q. The fold lines are free: anywhere, of their direction.
    """
    frame.attach(d)
    with d.group("a line meets a cylinder, by the point view of its axis"):
        return _by_point_view(d, frame, O, D, P, Q, r_mm, offset_mm)


def _by_point_view(
    d: Drafter, frame: MongeFrame, O: Proj, D: Proj, P: Proj, Q: Proj, r_mm: Length, offset_mm: float
) -> tuple[Proj, Proj]:
    base: View = frame.plan
    # first fold: parallel to O′D′, offset_mm away from the plan's points
    od1 = Line(O.plan, D.plan)
    away = -1.0 if od1.side(P.plan) > 0 else 1.0
    f1a = d.free(_offset_point(od1, O.plan, offset_mm, away))
    f1b = Point(f1a.x + od1.direction[0] * 10, f1a.y + od1.direction[1] * 10, PLAN)
    d.line_through(f1a, f1b, parallel_to=od1, draw=False)
    v1 = aux_view("aux1", base, f1a, f1b, away_from=O.plan)
    O_1 = project(d, v1, base, O.plan, O.elev, "O₁")
    D_1 = project(d, v1, base, D.plan, D.elev, "D₁")
    P_1 = project(d, v1, base, P.plan, P.elev, "P₁")
    Q_1 = project(d, v1, base, Q.plan, Q.elev, "Q₁")
    # second fold: perpendicular to O₁D₁, beyond D₁
    ax1 = Line(O_1, D_1)
    f2a = d.free(ax1.at(ax1.param(D_1) + offset_mm), on=ax1)
    f2b = Point(f2a.x - ax1.direction[1] * 10, f2a.y + ax1.direction[0] * 10, "aux1")
    d.line_through(f2a, f2b, perpendicular_to=ax1, draw=False)
    v2 = aux_view("aux2", v1, f2a, f2b, away_from=O_1)
    O_2 = project(d, v2, v1, O_1, O.plan, "O₂")
    P_2 = project(d, v2, v1, P_1, P.plan, "P₂")
    Q_2 = project(d, v2, v1, Q_1, Q.plan, "Q₂")
    if g.distance(P_2, Q_2) <= g.TOL * g._scale(P_2, Q_2):
        raise Parallel(
            f"line PQ (P′ {P.plan}, Q′ {Q.plan}) is parallel to the cylinder axis OD (O′ {O.plan}, "
            f"D′ {D.plan}): it shows as a point in the axis' point view and meets the cylinder nowhere "
            "or lies on it"
        )
    circle = d.compass(O_2, r_mm, C.AUXILIARY)
    pq2 = d.line_through(P_2, Q_2, draw=False)
    roots = g.intersect_line_circle(pq2, circle)
    out = []
    pq1 = d.line_through(P_1, Q_1)
    pq_plan = d.line_through(P.plan, Q.plan)
    pq_elev = d.line_through(P.elev, Q.elev)
    for root in roots:
        r2 = d.intersect(pq2, circle, nearest_to=root, cls=C.CONSTRUCTION)
        r1 = back(d, v2, r2, pq1)
        rp = back(d, v1, r1, pq_plan)
        re = frame.to_elev(d, rp, pq_elev)
        out.append(Proj(rp, re))
    return out[0], out[1]


def _offset_point(line: Line, through: Point, dist: float, side: float) -> Point:
    ux, uy = line.direction
    lx, ly = uy, -ux  # left of the line as seen on the sheet
    return Point(through.x + side * dist * lx, through.y + side * dist * ly, through.view)
