"""Abdel-Messih, §III: the axes of the ellipse k and the rays of eq. (5), drafted on the sheet.

The graphical path of the paper's nets, drafted with the kernel's instruments. The given data —
the height n·c of O (the map-scale form of §III), the nadir distance ν, the camera constant c,
the radius r′ of k′ (and its distortion Δr′, §IV), a map ray angle θ or an image ray angle θ′ —
are declared in the drafter's log and are the only things placed or laid off by number; every
result is *read* with the scale or the protractor. This module never imports
:mod:`constructions.abdel_messih.analytic` nor the solver (a test walks the imports).

The drawing (sheet x to the right is the ground y axis): the **side view** (z–y plane) with the
ground line, the nadir N″, O at n·c above it, the camera axis at ν from the vertical and the
picture plane's trace y′ through the principal point H′ at c from O (in the map-scale form the
angles, all the construction uses, are those of the true figure); the **picture plane revolved
about y′** into the drawing — the circle (k′) about H′, the chord through M′ parallel to x′ and
its end (B′), revolved points in brackets, +x′ turned clockwise from +y′ as +x from +y in the
map; the **map** below, sharing the sheet x of every y: the y axis through N, A₁, A₂, the centre
M, the minor-axis end B and the ellipse k. The rays of eq. (5) are drafted both ways: a map ray θ
to its image (:func:`ray_image`), and — the paper's direction — an image ray θ′ to its map ray
(:func:`ray_map`). Labels are the paper's; a ground point's side view carries ″ (A₁″ …).

Model lengths are cm; the frame counts model *mm* per sheet mm like every frame of the project,
so 1:1 draws 1 cm as 10 mm; readings are in cm.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

from constructions.abdel_messih import distortion
from drafting.core import geometry as g
from drafting.core.errors import Parallel, ParamError
from drafting.core.geometry import Circle, Ellipse, Line, Point
from drafting.core.record import record
from drafting.dg.monge import MongeFrame
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, READINGS, Drafter, GivenValue, Pencil, Span
from drafting.tools.steps import LineClass, Step, readings

C = LineClass
SIDE = "side"
MAP = "map"

TEXTS = {
    1: "Given (map-scale form of §III): O at height n·c above the nadir N, the camera axis at the "
    "nadir distance ν, the picture plane normal to it at distance c from O — its trace y′ through "
    "the principal point H′; H, where the axis meets the ground, recalled to the map.",
    2: "The picture plane revolved about y′ into the drawing: the circle (k′) of radius r′ about H′; "
    "i) the ends A₁′, A₂′ of its diameter on y′.",
    3: "i) The rays O A₁′ and O A₂′ meet the ground in A₁″ and A₂″, recalled to the map's y axis: "
    "A₁ and A₂, the ends of the major axis; y_A₁ and y_A₂ read with the scale.",
    4: "ii) The centre M of k, the midpoint of A₁A₂, by the perpendicular bisector; y_M read.",
    5: "iii) M′, the image of M: M recalled to the ground line (M″), the ray O M″ meets y′ in M′; "
    "y′_M′ read along y′ from H′.",
    6: "iv) The chord of (k′) through M′ parallel to x′, and its end (B′); x′_B′ read.",
    7: "v) B, the map point of B′: x_B = x′_B′·|OM″|/|OM′| by similar triangles on the ray O M″, "
    "laid off from M parallel to x; B is an end of the minor axis.",
    8: "The ellipse k drawn from its axes; the semi-axes a = |MA₂| and b = |MB| read with the scale.",
    9: "A ray of the map through H at θ and its image through H′ (eq. 5): a point R of the ray "
    "mapped through the side view (R″, R′) and by similar triangles ((R′)); θ′ read with the "
    "protractor at H′ from y′.",
    10: "A ray of the image through H′ at θ′ (given) and its map ray through H (eq. 5): a point "
    "({p}′) of the image ray; the parallel to x′ through it meets y′ in {p}′; the ray O {p}′ meets "
    "the ground in {p}″, recalled to the map's y axis; x = x′·|O{p}″|/|O{p}′| by similar triangles, "
    "laid off parallel to x: {p}; the map ray H {p}, θ read with the protractor at H from y.",
}
TEXT_2_CORRECTED = (
    "The picture plane revolved about y′ into the drawing: the displaced circle (k′) of radius r′ "
    "about H′ and the circle (e′) of radius r′ − Δr′ whose central projection it is (§IV); "
    "i) the ends A₁′, A₂′ of the diameter of (e′) on y′."
)
NON_ELLIPSE = (
    "i) The ray O A₁′ meets the ground in A₁″, recalled to the map: A₁, y_A₁ read. The ray O A₂′ "
    "does not meet the ground in front of O (r′ ≥ c·cot ν): k is a {kind}, of which A₁ is the vertex; "
    "steps ii)–v) do not apply."
)


@record
class Given:
    """The given data, lengths in cm: c, ν (degrees), n; the radius r′ of k′ and ``dr``, the
    distortion Δr′(r′) times any exaggeration (from a calibration table; the ellipse is built for
    r′ − Δr′, §IV); ``theta`` a map ray angle (at H from +y towards +x) whose image ray is drafted,
    ``theta_image`` an image ray angle (at H′ from +y′ towards +x′) whose map ray is drafted
    (``None``: no such ray), after step 8 (step 3 for a parabola or hyperbola), θ first."""

    c: float
    nu: float
    n: float
    r: float
    dr: float = 0.0
    theta: float | None = None
    theta_image: float | None = None
    #: where the data come from, by name (:mod:`drafting.tools.provenance`), and the tables they
    #: interpolate; a name missing: the parameter of that name
    sources: tuple[tuple[str, Any], ...] = ()
    tables: tuple[tuple[str, Any], ...] = ()


@record
class Setup:
    """What step 1 draws: the side view, the picture plane's trace and the map's y axis."""

    N2: Point  #: N″, the nadir in the side view (y = 0 on the ground line)
    N: Point  #: N in the map
    O: Point
    ground: Line  #: the side view's ground line, directed +y
    yaxis: Line  #: the map's y axis, directed +y
    axis: Line  #: the camera axis, O → H″
    H2: Point  #: H″
    H: Point
    H1: Point  #: H′, the principal point (on the hinge y′)
    trace: Line  #: y′, the trace of the picture plane, directed +y′
    cm: float  #: model cm per sheet mm


def _recall(d: Drafter, p: Point, view: str) -> Line:
    """The recall line through ``p`` into ``view``: perpendicular to the ground line (vertical)."""
    q = p.in_view(view)
    return d.line_through(q, Point(q.x, q.y - 10.0, view), C.RECALL, perpendicular_to=d.reference(view))


def _along(line: Line, at: Point, mm: float) -> Point:
    """The point ``mm`` from ``at`` along ``line`` (towards ``line.q``): where the rule is set."""
    return line.at(line.param(at) + mm)


def setup(d: Drafter, given: Given, frame: MongeFrame) -> Setup:
    """Step 1: the side view, the picture plane and the map's y axis (see :data:`TEXTS`)."""
    cm = frame.scale / 10.0
    nc = given.n * given.c
    _declare(d, given, frame, cm)
    N2 = d.place(frame.x0, frame.y_elev, SIDE, "N″", C.GIVEN, given="N")
    N = d.place(frame.x0, frame.y_plan, MAP, "N", C.GIVEN, given="N")
    # the ground line and the map's y axis: through N″ (N) and the given point 10 mm along +y
    ground = d.reference_line(N2, _y_plus(d, N2), C.REFERENCE, "π₁")
    yaxis = d.reference_line(N, _y_plus(d, N), C.AXIS, "y")
    # O stands n·c above N″ (given): laid off on the vertical through N″ with the scale
    vertical = d.line_through(N2, N2.moved(0.0, -10.0), C.AXIS, "z", perpendicular_to=ground)
    O = d.lay_off(vertical, N2, GivenValue(nc / cm, "n*c"), "O", C.GIVEN)
    # the camera axis at the nadir distance ν from the vertical O N″, towards +y (protractor)
    axis = d.lay_off_angle(O, N2, GivenValue(given.nu, "nu"), C.GIVEN, reach=10.0)
    H2 = d.intersect(axis, ground, label="H″", cls=C.CONSTRUCTION)
    H1 = d.lay_off(axis, O, GivenValue(given.c / cm, "c"), "H′", C.GIVEN)
    # the trace y′ ⊥ the axis through H′ (set square), directed to the side of +y: the image of
    # the ground's y axis
    stub = d.perpendicular(axis, H1, C.GIVEN)
    ux, uy = stub.direction
    sign = 1.0 if ux > 0 else -1.0
    trace = d.line_through(H1, H1.moved(10.0 * sign * ux, 10.0 * sign * uy), C.GIVEN, "y′", parallel_to=stub)
    for end in (-1.0, 1.0):  # the picture plane, drawn a quarter of c either side of H′
        d.extend(trace, _along(trace, H1, end * 0.25 * given.c / cm))
    H = d.intersect(_recall(d, H2, MAP), yaxis, label="H", cls=C.CONSTRUCTION)
    d.note(f"O laid off {nc:g} cm above N″; the axis at ν = {given.nu:g}°; H′ at c = {given.c:g} cm from O")
    return Setup(N2, N, O, ground, yaxis, axis, H2, H, H1, trace, cm)


def _declare(d: Drafter, given: Given, frame: MongeFrame, cm: float) -> None:
    """Declare cm per sheet mm, the side view (y right, z up), the map (y right, x down), the data."""
    d.declare_scale(cm, "cm")
    d.declare_view(SIDE, (frame.x0, frame.y_elev), {"Y": (1 / cm, 0.0), "Z": (0.0, -1 / cm)})
    d.declare_view(MAP, (frame.x0, frame.y_plan), {"Y": (1 / cm, 0.0), "X": (0.0, 1 / cm)})
    d.datum("N", (0.0, 0.0, 0.0), provenance.frame("origin"))
    d.datum("Y+", (0.0, 10.0 * cm, 0.0), provenance.frame("Y+"))
    for table, rows in given.tables:
        d.table(table, rows)
    sources = dict(given.sources)
    for name in ("c", "nu", "n", "r", "dr", "theta", "theta_image"):
        if getattr(given, name) is not None:
            d.datum(name, getattr(given, name), sources.get(name))


def _y_plus(d: Drafter, at: Point) -> Point:
    """The given point Y+ (10 mm along +y from N) that sets the ground line: logged, not drawn, exact."""
    return d.given_point(at.moved(10.0, 0.0), "Y+")


def _ray(d: Drafter, at: Point, along: Line, q: Point | None = None) -> Point:
    """The protractor's zero ray at ``at`` to ``q`` (default 10 mm along ``along``), logged; q."""
    q = _along(along, at, 10.0) if q is None else q
    d.zero_ray(at, q, along)
    return q


def _clockwise(raw: float, near: float) -> float:
    """A protractor reading (counter-clockwise as seen) as the clockwise angle within 180° of ``near``."""
    return -raw + 360.0 * round((near + raw) / 360.0)


# ----------------------------------------------------------------------------------------------
# the two point maps: map → image and image → map, through the side view


def plus_x(su: Setup, at: Point, d: Drafter | None = None) -> Line:
    """The parallel to x′ through a point of y′ in the revolved picture plane, directed +x′
    (with ``d``: set with the set square on y′, not drawn)."""
    ux, uy = su.trace.direction
    # +x′: clockwise (as seen) from +y′, i.e. (−uy, ux) on a y-down sheet
    q = at.moved(-10.0 * uy, 10.0 * ux)
    return Line(at, q) if d is None else d.line_through(at, q, perpendicular_to=su.trace, draw=False)


def _x_line_map(d: Drafter, su: Setup, at: Point) -> Line:
    """The parallel to x through a point of the map, directed +x (down the sheet, right of +y),
    set with the set square on the y axis (not drawn)."""
    return d.line_through(at, at.moved(0.0, 10.0), perpendicular_to=su.yaxis, draw=False)


def _similar(d: Drafter, O: Point, near: Point, far: Point, a: Point, b: Point) -> Point:
    """Similar triangles on the ray O → near → far: |ab| laid off perpendicular to the ray at
    ``near`` gives T; O T meets the perpendicular at ``far`` in U, and |far U| = |ab|·|O far|/|O near|.
    Returns U."""
    ray = Line(O, far)  # a ruler's line through two drawn points
    p_near = d.perpendicular(ray, near)
    T = d.divider(a, b, on=p_near, start=near)
    OT = d.ruler(O, T)
    p_far = d.perpendicular(ray, far)
    return d.intersect(OT, p_far)


def _zero(su: Setup, a: Point, b: Point) -> bool:
    """Whether two marked points coincide (no offset: no triangle to draw)."""
    return g.distance(a, b) <= 1e-12 / su.cm


def to_image(d: Drafter, su: Setup, R: Point, name: str = "") -> tuple[Point, Point]:
    """The image of a map point R: (R′ on y′, (R′) in the revolved picture plane). R recalled to
    the ground line gives R″; the ray O R″ meets y′ in R′; x′ = x·|OR′|/|OR″| by similar triangles,
    laid off from R′ parallel to x′. ``name`` labels R″, R′ and (R′) (none if empty)."""

    def lab(text: str) -> str | None:
        return text if name else None

    R2 = d.intersect(_recall(d, R, SIDE), su.ground, label=lab(f"{name}″"), cls=C.CONSTRUCTION)
    ray = d.ruler(su.O, R2)
    R1 = d.intersect(ray, su.trace, label=lab(f"{name}′"), cls=C.CONSTRUCTION)
    F = d.foot(R, su.yaxis)
    if _zero(su, F, R):  # R on the y axis: its image is on y′
        return R1, R1
    U = _similar(d, su.O, R2, R1, F, R)
    sign = 1.0 if su.yaxis.side(R) < 0 else -1.0  # +x lies below the y axis (right of +y)
    chord = d.perpendicular(su.trace, R1)
    Rr = d.divider(R1, U, on=plus_x(su, R1, d), start=R1, sign=sign, label=lab(f"({name}′)"), cls=C.RESULT)
    d.extend(chord, Rr)
    return R1, Rr


def to_map(d: Drafter, su: Setup, Pr: Point, name: str = "") -> Point:
    """The map point of a point (P′) of the revolved picture plane (its ray must reach the
    ground): its foot P′ on y′; the ray O P′ meets the ground in P″, recalled to the y axis (F);
    x = x′·|OP″|/|OP′| by similar triangles, laid off from F parallel to x on the side of (P′).
    ``name`` labels P, P′ and P″ (none if empty)."""
    P1 = d.foot(Pr, su.trace)
    if name and not _zero(su, P1, Pr):
        d.mark(P1, f"{name}′", C.CONSTRUCTION)
    ray = d.ruler(su.O, P1)
    P2 = d.intersect(ray, su.ground, label=f"{name}″" if name else None, cls=C.CONSTRUCTION)
    F = d.intersect(_recall(d, P2, MAP), su.yaxis)
    if _zero(su, P1, Pr):
        return d.mark(F, name or None, C.RESULT)
    U = _similar(d, su.O, P1, P2, P1, Pr)
    sign = 1.0 if plus_x(su, P1).param(Pr) > 0 else -1.0
    xpar = d.perpendicular(su.yaxis, F)
    P = d.divider(P2, U, on=_x_line_map(d, su, F), start=F, sign=sign, label=name or None, cls=C.RESULT)
    d.extend(xpar, P)
    return P


def meets_ground(su: Setup, through: Point) -> str:
    """What the ray from O through a point of y′ does: ``"ellipse"`` when it meets the ground in
    front of O, ``"parabola"`` when it runs parallel to it, ``"hyperbola"`` when it meets it behind
    O (only the line does). Named after the conic the circle through that point maps to."""
    ray = Line(su.O, through)
    try:
        p = g.intersect_lines(ray, su.ground)
    except Parallel:
        return "parabola"
    return "ellipse" if ray.param(p) > 0 else "hyperbola"


# ----------------------------------------------------------------------------------------------
# the construction


def steps(given: Given, frame: MongeFrame, pencil: Pencil = EXACT) -> Iterator[Step]:
    """Draft steps i)–v) of §III for one circle k′ (and, with ``given.theta``, one ray)."""
    d = Drafter(pencil)
    su = setup(d, given, frame)
    cm = su.cm
    yield d.step(1, TEXTS[1])

    # -- step 2: (k′) about H′; A₁′ and A₂′ on y′ ------------------------------------------------------
    r_end = d.lay_off(su.trace, su.H1, GivenValue(given.r / cm, "r"))
    k1 = d.compass(su.H1, (su.H1, r_end), C.GIVEN, "(k′)")
    if given.dr:  # §IV: the ellipse of the displaced circle k′ is that of (e′), radius r′ − Δr′
        e_end = d.lay_off(su.trace, r_end, GivenValue(-given.dr / cm, "dr"))
        k1 = d.compass(su.H1, (su.H1, e_end), C.GIVEN, "(e′)")
    far = 2.0 * k1.radius
    A1p = d.intersect(su.trace, k1, nearest_to=_along(su.trace, su.H1, -far), label="A₁′", cls=C.GIVEN)
    A2p = d.intersect(su.trace, k1, nearest_to=_along(su.trace, su.H1, far), label="A₂′", cls=C.GIVEN)
    yield d.step(2, TEXT_2_CORRECTED if given.dr else TEXTS[2])

    # -- step 3: A₁ and A₂ ----------------------------------------------------------------------------
    ray1 = d.ruler(su.O, A1p)
    A1s = d.intersect(ray1, su.ground, label="A₁″", cls=C.CONSTRUCTION)
    A1 = d.intersect(_recall(d, A1s, MAP), su.yaxis, label="A₁", cls=C.RESULT)
    d.read_along("yA1", su.N, A1, su.yaxis, cm, "cm")
    ray2 = d.ruler(su.O, A2p)
    # whether O A₂′ descends to the ground: its angle below the horizontal through O
    level = _ray(d, su.O, su.ground, su.O.moved(10.0, 0.0))
    depression = -d.read_angle("depression_A2", su.O, level, A2p, arc_mm=6.0)
    kind = meets_ground(su, A2p)
    number = 4
    if kind != "ellipse":
        d.note(f"the ray O A₂′ does not meet the ground in front of O ({depression:.4f}°): k is a {kind}")
        yield d.step(3, NON_ELLIPSE.format(kind=kind))
    else:
        A2s = d.intersect(ray2, su.ground, label="A₂″", cls=C.CONSTRUCTION)
        A2 = d.intersect(_recall(d, A2s, MAP), su.yaxis, label="A₂", cls=C.RESULT)
        d.read_along("yA2", su.N, A2, su.yaxis, cm, "cm")
        yield d.step(3, TEXTS[3])

        # -- step 4: M by the perpendicular bisector of A₁A₂ -------------------------------------------
        # any opening over half |A₁A₂|: to a point chosen freely on the y axis
        F = d.free(A1.moved(0.7 * (A2.x - A1.x), 0.7 * (A2.y - A1.y)), on=su.yaxis)
        opening = Span(A1, F, g.distance(A1, F))  # the compass set to |A₁F|, wherever F is
        c1 = d.compass(A1, opening, draw=False)
        c2 = d.compass(A2, opening, draw=False)
        X1 = d.intersect(c1, c2, side_of=(su.yaxis, A1.moved(0.0, -10.0)))
        X2 = d.intersect(c1, c2, side_of=(su.yaxis, A1.moved(0.0, 10.0)))
        for circle in (c1, c2):  # the short arcs a draughtsman swings
            for X in (X1, X2):
                _arc_through(d, circle, X)
        bisector = d.ruler(X1, X2)
        M = d.intersect(bisector, su.yaxis, label="M", cls=C.RESULT)
        d.read_along("yM", su.N, M, su.yaxis, cm, "cm")
        yield d.step(4, TEXTS[4])

        # -- step 5: M′ -----------------------------------------------------------------------------------
        M2 = d.intersect(_recall(d, M, SIDE), su.ground, label="M″", cls=C.CONSTRUCTION)
        OM = d.ruler(su.O, M2)
        M1 = d.intersect(OM, su.trace, label="M′", cls=C.RESULT)
        d.read_along("yM_image", su.H1, M1, su.trace, cm, "cm")
        yield d.step(5, TEXTS[5])

        # -- step 6: the chord through M′ parallel to x′, and (B′) ------------------------------------------
        chord = d.perpendicular(su.trace, M1, C.CONSTRUCTION)
        probe = _along(plus_x(su, M1), M1, 10.0)
        Br = d.intersect(chord, k1, side_of=(su.trace, probe), label="(B′)", cls=C.RESULT)
        d.read_length("xB_image", M1, Br, cm, "cm")
        yield d.step(6, TEXTS[6])

        # -- step 7: B by similar triangles on the ray O M″ -----------------------------------------------
        B = minor_axis_end(d, su, M, M1, M2, Br)
        d.read_length("xB", M, B, cm, "cm")
        yield d.step(7, TEXTS[7])

        # -- step 8: the ellipse from its axes ------------------------------------------------------------
        ellipse_from_axes(d, M, A2, B, C.RESULT, "k")
        d.segment(A1, A2, C.AXIS)
        d.read_length("a", M, A2, cm, "cm")
        d.read_length("b", M, B, cm, "cm")
        yield d.step(8, TEXTS[8])
        number = 9

    # -- a ray θ and its image; an image ray θ′ and its map ray ------------------------------------------
    if given.theta is not None:
        ray_image(d, su, given.theta, "theta_image", label=True)
        yield d.step(number, TEXTS[9])
        number += 1
    if given.theta_image is not None:
        letter = "R" if given.theta is None else "S"  # the labels of step 9 are R's
        ray_map(d, su, given.theta_image, "theta_map", letter=letter, rays=given.theta is None)
        yield d.step(number, TEXTS[10].format(p=letter))


def minor_axis_end(d: Drafter, su: Setup, M: Point, M1: Point, M2: Point, Br: Point) -> Point:
    """Step v): B at x_B = x′_B′·|OM″|/|OM′| from M parallel to x (similar triangles on O M″)."""
    U = _similar(d, su.O, M1, M2, M1, Br)
    xpar = d.perpendicular(su.yaxis, M, C.CONSTRUCTION)
    B = d.divider(M2, U, on=_x_line_map(d, su, M), start=M, label="B", cls=C.RESULT)
    d.extend(xpar, B)
    return B


def _arc_through(d: Drafter, circle: Circle, p: Point, half_mm: float = 6.0) -> None:
    """Draw a short arc of ``circle`` centred on its point ``p`` (about 2·half_mm long)."""
    mid = g.heading(circle.center, p)
    half = math.degrees(min(half_mm / circle.radius, 0.5))
    d.arc(circle, mid - half, 2 * half, C.CONSTRUCTION)


def ellipse_from_axes(
    d: Drafter, M: Point, A: Point, B: Point, cls: LineClass = C.RESULT, label: str | None = None
) -> Ellipse:
    """Draw the ellipse with centre M through the ends A and B of two conjugate semi-diameters
    (here the semi-axes), as an ellipsograph set to |MA| and |MB| draws it."""
    e = d.ellipse(M, A, B, cls, label)
    d.note(f"ellipse {label or ''} drawn about M through the axis ends".replace("  ", " "))
    return e


def ray_image(d: Drafter, su: Setup, theta: float, name: str, *, label: bool = False) -> float:
    """Draft the image of the map ray through H at ``theta`` (degrees, from +y towards +x) and
    return θ′: the protractor's reading ``name (protractor)`` at H′ from +y′ to (R′), clockwise as
    seen, within 180° of θ. R, any point of the ray, is taken at ρ = n·c/2 from H: inside the map,
    clear of the vanishing line (n·c/(sin ν cos ν) ≥ 2·n·c from H); (R′) is its image."""
    H = su.H
    angle = GivenValue(-theta, "-theta") if label else GivenValue(-theta, f"-({theta!r})")
    cls = C.GIVEN if label else C.CONSTRUCTION
    ray = d.lay_off_angle(H, _ray(d, H, su.yaxis), angle, cls, "θ" if label else None)
    rho = 0.5 * g.distance(su.N2, su.O)  # R: any point of the ray (see above)
    R = d.lay_off(ray, H, rho, "R" if label else None, C.CONSTRUCTION, free=True)
    _, Rr = to_image(d, su, R, "R" if label else "")
    d.ruler(su.H1, Rr, C.RESULT, "θ′" if label else None)
    arc = min(12.0, 0.5 * g.distance(su.H1, Rr))
    raw = d.read_angle(f"{name} (protractor)", su.H1, _ray(d, su.H1, su.trace), Rr, arc_mm=arc)
    return _clockwise(raw, theta)  # clockwise as seen is positive


def horizon_mm(su: Setup) -> float:
    """|H′V′| in sheet mm: V′ (the horizontal through O meets y′, y′ = c·cot ν) images the
    ground's points at infinity ahead; only points below it map to the ground in front of O."""
    level = Line(su.O, su.O.moved(10.0, 0.0))
    try:
        V = g.intersect_lines(level, su.trace)
    except Parallel:  # the picture plane is vertical (ν = 90°): no horizon ahead
        return math.inf
    return su.trace.param(V) - su.trace.param(su.H1)


def ray_map(
    d: Drafter, su: Setup, theta_image: float, name: str, *, letter: str = "", rays: bool = True
) -> float:
    """Draft the map ray through H for the image ray through H′ at ``theta_image`` (degrees,
    +y′ towards +x′, clockwise as seen) and return θ, the reverse of :func:`ray_image`: the
    protractor's reading ``name (protractor)`` at H from +y to R, within 180° of θ′. (R′), any
    point of the image ray well below the picture's horizon, is taken at ρ′ = ½·min(c, c·cot ν)
    from H′; R is its map point (:func:`to_map`). ``letter`` names the points (none if empty);
    ``rays`` labels the rays θ′ and θ when ``letter`` is given."""
    H1 = su.H1
    lab = bool(letter)
    cls = C.GIVEN if lab else C.CONSTRUCTION
    angle = GivenValue(-theta_image, "-theta_image" if lab else f"-({theta_image!r})")
    ray = d.lay_off_angle(H1, _ray(d, H1, su.trace), angle, cls, "θ′" if lab and rays else None)
    rho = 0.5 * min(g.distance(su.O, H1), horizon_mm(su))  # (R′): any point of the ray well inside
    Rr = d.lay_off(ray, H1, rho, f"({letter}′)" if lab else None, C.CONSTRUCTION, free=True)
    R = to_map(d, su, Rr, letter)
    d.ruler(su.H, R, C.RESULT, "θ" if lab and rays else None)
    arc = min(12.0, 0.5 * g.distance(su.H, R))
    raw = d.read_angle(f"{name} (protractor)", su.H, _ray(d, su.H, su.yaxis), R, arc_mm=arc)
    return _clockwise(raw, theta_image)  # clockwise as seen is positive


# ----------------------------------------------------------------------------------------------
# results

KEYS = ("yA1", "yA2", "yM", "yM_image", "xB_image", "xB", "a", "b")


def conic_of(depression_deg: float, ellipse: bool) -> str:
    """The conic k from step 3: an ellipse when A₂ was found; else, by the depression of O A₂′
    read there, a parabola when it runs parallel to the ground (|sin| ≤ TOL), else a hyperbola."""
    if ellipse:
        return "ellipse"
    return "parabola" if abs(math.sin(math.radians(depression_deg))) <= g.TOL else "hyperbola"


def solve(
    given: Given, frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, object]]:
    """Draft the steps; return them and the results read on the sheet (cm, degrees): ``conic``
    (:func:`conic_of`), ``depression_A2_deg`` (the ray O A₂′ below the horizontal), :data:`KEYS`
    (for a parabola or hyperbola only ``yA1``, the others ``None``), ``theta_image_deg`` for a map
    ray θ and ``theta_map_deg`` for an image ray θ′ (the protractor's readings, clockwise)."""
    done = tuple(steps(given, frame, pencil))
    r = {k: v.value for k, v in readings(done).items()}
    out: dict[str, object] = {"conic": conic_of(r["depression_A2"], "yA2" in r)}
    out["depression_A2_deg"] = r["depression_A2"]
    for k in KEYS:
        out[k] = r.get(k)
    if given.theta is not None:
        out["theta_image_deg"] = _clockwise(r["theta_image (protractor)"], given.theta)
    if given.theta_image is not None:
        out["theta_map_deg"] = _clockwise(r["theta_map (protractor)"], given.theta_image)
    return done, out


#: A sheet for drafting off the plates (the check, the dense nets): 1:1, the map on its own y axis.
SCRATCH = MongeFrame(100.0, 150.0, 300.0, 1.0)
Floats = Sequence[float]


def axes(given: Given, pencil: Pencil = READINGS, frame: MongeFrame = SCRATCH) -> dict[str, object]:
    """The results of steps i)–v) for one circle, drafted on a scratch sheet (no ray); by default
    exactly and without the drawing (:data:`~drafting.tools.pencil.READINGS`): only the readings count."""
    return solve(Given(given.c, given.nu, given.n, given.r, given.dr), frame, pencil)[1]


def corrected(values: Mapping[str, Any], r: float) -> float:
    """K·Δr′(r′) in cm for the radius r′: the distortion table's value (given data, interpolated)
    times the exaggeration factor K; 0 without a table."""
    name = values.get("distortion")
    if name is None:
        return 0.0
    return float(values.get("exaggerate", 1.0)) * distortion.load(name)(r)


#: the default of both ray keys, ``rays`` (θ) and ``image_rays`` (θ′): 0°, 10°, …, 350°
EVERY_10 = tuple(float(10 * i) for i in range(36))


@record
class RayPencil:
    """The pencil of rays the plates draw: ``given`` ``"image"`` (the image rays θ′, a regular
    pencil about H′ as the paper's net, each drafted to the map by :func:`ray_map`) or ``"map"``
    (the map rays θ, each drafted to the image by :func:`ray_image`), and its angles (degrees)."""

    given: str
    angles: tuple[float, ...]


def ray_pencil(values: Mapping[str, Any]) -> RayPencil:
    """The plates' rule: the image pencil ``image_rays`` (default 0°, 10°, …, 350°) is given,
    unless ``rays`` (the map angles θ) is set to anything but its default; not both. A key missing
    from ``values`` (the solver's specs have no ``image_rays``) counts as its default."""
    rays = tuple(float(t) for t in values.get("rays", EVERY_10))
    image = tuple(float(t) for t in values.get("image_rays", EVERY_10))
    if rays != EVERY_10:
        if image != EVERY_10:
            raise ParamError(
                "rays",
                rays,
                "give the nets either rays (map angles θ) or image_rays (image angles θ′), not both",
            )
        return RayPencil("map", rays)
    return RayPencil("image", image)


def plate_given(values: Mapping[str, Any]) -> Given:
    """What the axes plate draws for the net's parameters: the middle one of ``radii`` (with its
    distortion) and the ray nearest 45° of the given pencil (:func:`ray_pencil`)."""
    radii = [float(r) for r in values["radii"]]
    r = radii[len(radii) // 2]
    pencil = ray_pencil(values)
    ray = min(pencil.angles, key=lambda t: abs(t - 45.0))
    theta, theta_image = (ray, None) if pencil.given == "map" else (None, ray)
    c, nu, n = float(values["c"]), float(values["nu"]), float(values["n"])
    key = "rays" if pencil.given == "map" else "image_rays"
    sources: dict[str, Any] = {
        "r": provenance.value(f"radii[{len(radii) // 2}]"),
        "theta" if theta is not None else "theta_image": provenance.value(
            f"{key}[{pencil.angles.index(ray)}]"
        ),
        "dr": provenance.value("0"),
    }
    tables: tuple[tuple[str, Any], ...] = ()
    name = values.get("distortion")
    if name is not None:  # Δr′ tabulated: the table's rows, interpolated at r′, times K
        curve = distortion.load(name).curve
        tables = ((str(name), provenance.rows(list(zip(curve.xs, curve.ys, strict=True)))),)
        factor = "exaggerate" if "exaggerate" in values else None
        sources["dr"] = provenance.table(str(name), sources["r"]["value"], factor)
    dr = corrected(values, r)
    return Given(c, nu, n, r, dr, theta, theta_image, tuple(sources.items()), tables)


def principal_point(c: float, nu: float, n: float) -> float:
    """y_H in map cm: where the camera axis meets the ground, read off the side view."""
    d = Drafter(READINGS)
    su = setup(d, Given(c, nu, n, 1.0), SCRATCH)
    return d.read_along("yH", su.N2, su.H2, su.ground, su.cm, "cm")


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, object]]:
    """The construction protocol's ``draft``: steps i)–v) and one ray for the plate's circle
    (:func:`plate_given`)."""
    return solve(plate_given(values), frame, pencil)
