"""Abdel-Messih, §I: one image point carried over to the map through its net cell, drafted from
the given data alone on one sheet (the construction ``abdel-messih-transfer``), so that its
protocol is checked like every construction's.

The sheet of :mod:`.construction` (the side view with O at n·c above N, the picture plane
revolved about its trace y′, the map below): the given data are c, ν, n, the point P′ (x′, y′)
of the photograph, the two circles r′ᵢ, r′ᵢ₊₁ of its cell (with their distortions Δr′ from the
table, §IV), and the two image rays θ′ⱼ, θ′ⱼ₊₁ of its cell. Which cell holds P′ is the
draughtsman's eye (:func:`.transfer_cell.cell`: a choice of which given data to draw); each
number placed is declared with its provenance, an element of ``radii``, ``image_rays`` or
``point``, or the distortion table's value at an element of ``radii`` (:func:`cell_data`), so
that the verifier recomputes it from the parameters; everything else is drafted:

1. the side view, the trace y′, H′ and H (:func:`.construction.setup`);
2. the picture plane: the circles (k′ᵢ), (k′ᵢ₊₁) about H′, the rays θ′ⱼ, θ′ⱼ₊₁ from y′
   (protractor), and (P′) by its coordinates along y′ and parallel to x′;
3. the map rays θⱼ, θⱼ₊₁: a point of each image ray mapped through the side view
   (:func:`.construction.to_map`) and joined to H;
4. the map ellipses of the circles, of r′ − Δr′ (corrected) or r′, by steps i)–v) of §III;
5. the transfer: the protractor reads α from ray j to H′(P′), Δ′ between the image rays and Δ
   between the map rays, and lays off α·Δ/Δ′ from map ray j at H (an amount from readings);
   the ruler H′(P′) meets the circles in Qᵢ, Qᵢ₊₁ (Q₀ = H′), the new ray the ellipses in Eᵢ,
   Eᵢ₊₁ (E₀ = H); on a free line through Eᵢ the divider lays off |QᵢP′| and |QᵢQᵢ₊₁|, and the
   parallel to B Eᵢ₊₁ through A cuts the ray in P (Thales). P read with the scale, in map cm,
   and in ground metres (× h / (n c)).

Never imports :mod:`.analytic`, :mod:`.rectify` or :mod:`.solver` (a test walks the imports).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.abdel_messih import construction as cn
from constructions.abdel_messih import distortion, transfer_cell
from drafting.core.geometry import Circle, Ellipse, Line, Point
from drafting.dg.monge import MongeFrame
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.tools.logbook import FromReadings
from drafting.tools.provenance import Source
from drafting.tools.steps import LineClass, Step

C = LineClass
SIDE, MAP = cn.SIDE, cn.MAP


def cell_data(
    values: Mapping[str, Any],
) -> tuple[dict[str, float], dict[str, Source], tuple[tuple[str, Any], ...]]:
    """The given data of the point's cell (:func:`.transfer_cell.cell`), their provenance and the
    table it interpolates: ``r_in``, ``r`` (cm; the inner and the outer circle, elements of
    ``radii``; ``r_in`` = 0 for the cell about H′), their distortions ``dr_in``, ``dr`` (K·Δr′, the
    distortion table's value at that element of ``radii`` times ``exaggerate``, with a table and
    ``corrected``; else 0), the rays' angles ``theta_j``, ``theta_j1`` (degrees, elements of
    ``image_rays`` as given: laid off, θ′ and θ′ + 360° are one ray)."""
    cl = transfer_cell.cell(values)
    radii = [float(r) for r in values["radii"]]
    rays = [float(t) for t in values["image_rays"]]
    name = values.get("distortion")
    use = name is not None and bool(values.get("corrected", True))
    table = distortion.load(str(name)) if use else None
    k = float(values.get("exaggerate", 1.0))
    factor = "exaggerate" if "exaggerate" in values else None
    data: dict[str, float] = {}
    sources: dict[str, Source] = {}
    for key, index in (("r_in", cl.inner), ("r", cl.outer)):
        dkey = "d" + key
        if index is None:  # H′: the circle of radius 0, undisplaced
            data[key], sources[key] = 0.0, provenance.value("0")
            data[dkey], sources[dkey] = 0.0, provenance.value("0")
            continue
        ref = f"radii[{index}]"
        data[key], sources[key] = radii[index], provenance.value(ref)
        if table is None:
            data[dkey], sources[dkey] = 0.0, provenance.value("0")
        else:
            data[dkey], sources[dkey] = k * table(radii[index]), provenance.table(str(name), ref, factor)
    for key, index in (("theta_j", cl.ray), ("theta_j1", cl.next_ray)):
        data[key], sources[key] = rays[index], provenance.value(f"image_rays[{index}]")
    tables: tuple[tuple[str, Any], ...] = ()
    if table is not None:  # Δr′ tabulated: the table's rows, interpolated at r′, times K
        tables = ((str(name), provenance.rows(list(zip(table.curve.xs, table.curve.ys, strict=True)))),)
    return data, sources, tables


# --- drafting helpers: the construction's, without its labels ---------------------------------------


def _recall(d: Drafter, p: Point, view: str) -> Line:
    q = p.in_view(view)
    return d.line_through(q, Point(q.x, q.y - 10.0, view), C.RECALL, perpendicular_to=d.reference(view))


def _zero_ray(d: Drafter, at: Point, along: Line) -> Point:
    """The protractor's zero ray at ``at`` along ``along``, logged; a point on it."""
    q = along.at(along.param(at) + 10.0)
    d.zero_ray(at, q, along)
    return q


def _plus_x(d: Drafter, su: cn.Setup, at: Point) -> Line:
    """The parallel to x′ through a point of y′, directed +x′ (clockwise from +y′ as seen)."""
    ux, uy = su.trace.direction
    return d.line_through(at, at.moved(-10.0 * uy, 10.0 * ux), perpendicular_to=su.trace, draw=False)


def _ellipse(d: Drafter, su: cn.Setup, r_name: str, dr_name: str, r: float, dr: float) -> Ellipse:
    """Steps i)–v) of §III for the circle r′ (of r′ − Δr′ when Δr′ ≠ 0): the map ellipse."""
    cm = su.cm
    end = d.lay_off(su.trace, su.H1, GivenValue(r / cm, r_name))
    if dr:
        end = d.lay_off(su.trace, end, GivenValue(-dr / cm, dr_name))
    k1 = d.compass(su.H1, (su.H1, end), C.CONSTRUCTION)
    far = 2.0 * k1.radius
    A1p = d.intersect(su.trace, k1, nearest_to=su.trace.at(su.trace.param(su.H1) - far))
    A2p = d.intersect(su.trace, k1, nearest_to=su.trace.at(su.trace.param(su.H1) + far))
    ends = []
    for Ap in (A1p, A2p):
        As = d.intersect(d.ruler(su.O, Ap), su.ground)
        ends.append(d.intersect(_recall(d, As, MAP), su.yaxis))
    A1, A2 = ends
    F = d.free(A1.moved(0.7 * (A2.x - A1.x), 0.7 * (A2.y - A1.y)), on=su.yaxis)
    c1 = d.compass(A1, (A1, F), draw=False)
    c2 = d.compass(A2, (A1, F), draw=False)
    X1 = d.intersect(c1, c2, side_of=(su.yaxis, A1.moved(0.0, -10.0)))
    X2 = d.intersect(c1, c2, side_of=(su.yaxis, A1.moved(0.0, 10.0)))
    M = d.intersect(d.ruler(X1, X2), su.yaxis)
    M2 = d.intersect(_recall(d, M, SIDE), su.ground)
    M1 = d.intersect(d.ruler(su.O, M2), su.trace)
    chord = d.perpendicular(su.trace, M1)
    probe = _plus_x(d, su, M1)
    Br = d.intersect(chord, k1, side_of=(su.trace, probe.at(probe.param(M1) + 10.0)))
    B = _minor_axis_end(d, su, M, M1, M2, Br)
    return d.ellipse(M, A2, B, C.RESULT)


def _minor_axis_end(d: Drafter, su: cn.Setup, M: Point, M1: Point, M2: Point, Br: Point) -> Point:
    """Step v) unlabelled: B at x′_B′·|OM″|/|OM′| from M parallel to x (similar triangles on O M″)."""
    ray = Line(su.O, M2)
    p_near = d.perpendicular(ray, M1)
    T = d.divider(M1, Br, on=p_near, start=M1)
    U = d.intersect(d.ruler(su.O, T), d.perpendicular(ray, M2))
    xline = d.line_through(M, M.moved(0.0, 10.0), perpendicular_to=su.yaxis, draw=False)
    B = d.divider(M2, U, on=xline, start=M)
    d.extend(d.perpendicular(su.yaxis, M, C.CONSTRUCTION), B)
    return B


def _map_ray(d: Drafter, su: cn.Setup, name: str, theta: float) -> tuple[Point, Point]:
    """The image ray at θ′ (the datum ``name``) from y′ at H′, and its map ray through H: a point
    on each."""
    zero = _zero_ray(d, su.H1, su.trace)
    ray = d.lay_off_angle(su.H1, zero, GivenValue(-theta, f"-{name}"), C.GIVEN)
    horizon = cn.horizon_mm(su)
    rho = 0.5 * min(math.dist((su.O.x, su.O.y), (su.H1.x, su.H1.y)), horizon)
    Rr = d.lay_off(ray, su.H1, rho, free=True)
    R = cn.to_map(d, su, Rr)
    d.ruler(su.H, R, C.CONSTRUCTION)
    return Rr, R


def draft(
    values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, object]]:
    """The construction protocol's ``draft`` (see the module docstring); results ``x_map``,
    ``y_map`` (map cm, read) and ``x_m``, ``y_m`` (ground metres)."""
    c, h, nu, n = (float(values[k]) for k in ("c", "h", "nu", "n"))
    x, y = (float(v) for v in values["point"])
    cd, sources, tables = cell_data(values)
    d = Drafter(pencil)
    given = cn.Given(c, nu, n, cd["r"], cd["dr"], sources=tuple(sources.items()), tables=tables)
    su = cn.setup(d, given, frame)  # declares c, ν, n, r, Δr′ (and the table)
    for key in ("r_in", "dr_in", "theta_j", "theta_j1"):
        d.datum(key, cd[key], sources[key])
    d.datum("x_image", x, provenance.value("point[0]"))
    d.datum("y_image", y, provenance.value("point[1]"))
    d.step(1, cn.TEXTS[1])
    cm = su.cm

    # -- 2: the picture plane: the cell's circles and rays, and (P′) -----------------------------------
    circles: list[Circle | None] = []
    for r_key, r in (("r_in", cd["r_in"]), ("r", cd["r"])):
        if r == 0:
            circles.append(None)
            continue
        end = d.lay_off(su.trace, su.H1, GivenValue(r / cm, r_key))
        circles.append(d.compass(su.H1, (su.H1, end), C.GIVEN))
    on_y = d.lay_off(su.trace, su.H1, GivenValue(y / cm, "y_image")) if y else su.H1
    P1 = d.lay_off(_plus_x(d, su, on_y), on_y, GivenValue(x / cm, "x_image"), "(P′)", C.GIVEN) if x else on_y
    if not x:
        d.mark(P1, "(P′)", C.GIVEN)
    d.step(2, "The picture plane revolved: the circles r′ᵢ, r′ᵢ₊₁ of the cell about H′ and the point "
           "(P′) by its coordinates x′, y′.")  # fmt: skip

    # -- 3: the rays of the cell, image and map ---------------------------------------------------------
    Rj, Sj = _map_ray(d, su, "theta_j", cd["theta_j"])
    Rj1, Sj1 = _map_ray(d, su, "theta_j1", cd["theta_j1"])
    d.step(3, "The image rays θ′ⱼ, θ′ⱼ₊₁ of the cell at H′ and their map rays through H (a point of "
           "each mapped through the side view).")  # fmt: skip

    # -- 4: the ellipses of the cell ------------------------------------------------------------------------
    e_in = None if cd["r_in"] == 0 else _ellipse(d, su, "r_in", "dr_in", cd["r_in"], cd["dr_in"])
    e_out = _ellipse(d, su, "r", "dr", cd["r"], cd["dr"])
    d.step(4, "The map ellipses of the cell's circles by steps i)–v)"
           + (" (of r′ − Δr′, corrected for distortion)." if cd["dr"] else "."))  # fmt: skip

    # -- 5: the transfer ---------------------------------------------------------------------------------------
    if math.hypot(x, y) == 0.0:
        P = d.mark(su.H, "P", C.RESULT)
    else:
        alpha = d.read_angle("alpha", su.H1, Rj, P1)
        delta_image = d.read_angle("delta_image", su.H1, Rj, Rj1)
        delta_map = d.read_angle("delta_map", su.H, Sj, Sj1)
        turn = FromReadings(alpha * delta_map / delta_image, "alpha*delta_map/delta_image")
        far = 1e4  # mm: a point far ahead on the ray picks the ellipses' roots on its side
        HT = d.lay_off_angle(su.H, Sj, turn, C.CONSTRUCTION, reach=10.0)
        ahead = HT.at(HT.param(su.H) + far)
        HP = d.ruler(su.H1, P1, C.CONSTRUCTION)
        beyond = HP.at(HP.param(su.H1) + 4.0 * (circles[1].radius if circles[1] else 1.0))
        Q0 = su.H1 if circles[0] is None else d.intersect(HP, circles[0], nearest_to=beyond)
        Q1 = d.intersect(HP, circles[1], nearest_to=beyond)  # type: ignore[arg-type]
        E0 = su.H if e_in is None else d.intersect(HT, e_in, nearest_to=ahead)
        E1 = d.intersect(HT, e_out, nearest_to=ahead)
        F = d.free(E0.moved(-8.0, -14.0))
        aux = d.ruler(E0, F, C.CONSTRUCTION)
        A = d.divider(Q0, P1, on=aux, start=E0)
        B = d.divider(Q0, Q1, on=aux, start=E0)
        BE = d.ruler(B, E1, C.CONSTRUCTION)
        P = d.intersect(d.parallel(BE, A, C.CONSTRUCTION), HT, label="P", cls=C.RESULT)
    down = Line(su.yaxis.q, su.yaxis.p)  # x as the offset left of −y: +x downwards
    xm = d.read_offset("x_map", P, down, cm, "cm")
    ym = d.read_along("y_map", su.N, P, su.yaxis, cm, "cm")
    d.step(5, "The transfer: α·Δ/Δ′ laid off at H from map ray j with the protractor; |QᵢP′| : |QᵢQᵢ₊₁| "
           "carried to Eᵢ Eᵢ₊₁ with the divider and Thales' parallel: P, read with the scale.")  # fmt: skip
    ground = h / (n * c) / 100.0  # m per map cm
    return tuple(d.steps), {"x_map": xm, "y_map": ym, "x_m": xm * ground, "y_m": ym * ground}
