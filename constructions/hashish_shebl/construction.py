"""Hashish & Shebl (1989), §3.2 and Fig. 5: the graphical solution in nine steps.

Every step is drafted with the kernel's instruments on the sheet; the given data (O, P, ν, φ and
the image coordinates x, y) are the only things placed or laid off by number, and each is
declared as given data in the drafter's log (``origin``, ``O``, ``P``, ``nu``, ``phi``, ``Z0``,
``x``, ``y``), so that the JSON protocol can be re-checked from them. The results — c, P₁,
(x₁, y₁) and θ — are *read* on the sheet with the scale and the protractor. This module never
imports :mod:`constructions.hashish_shebl.analytic` (a test walks the imports).

Labels follow the paper: O′, O″, P′, P″, A′, A″, P₁′, P₁″, h_ρ, v_ρ, (A), (P₁), (B), x₁, y₁, x, y, θ.
The auxiliary plane of step 5, shown in true size by rabatment, has its points in brackets:
[D], [P], [P₁], [A]. D is the point of the camera axis found on the auxiliary sphere of step 2.
The paper's step 5 says the cylinder–line intersection "gives point A"; it gives P₁ (NOTES).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from constructions.hashish_shebl.params import BOUND
from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Line, Point
from drafting.core.record import record
from drafting.dg.monge import ELEVATION, MongeFrame, line_plane, plane_perpendicular, rabat
from drafting.dg.surfaces import (
    NoCommonGenerator,
    cones_by_sphere,
    cylinder,
    line_cylinder_by_plane,
    true_length,
)
from drafting.tools import provenance
from drafting.tools.instruments import EXACT, Drafter, GivenValue, Pencil, Span
from drafting.tools.steps import LineClass, Step, readings

C = LineClass

TEXTS = {
    1: "The point O is represented by its horizontal and vertical projections O′ and O″.",
    2: "The camera axis OA is the intersection of the cones Γ1 (axis Z, semi-vertex angle ν) and "
    "Γ2 (axis through O parallel to Y, semi-vertex angle φ), found with an auxiliary sphere about O.",
    3: "The point P is represented by its projections P′ and P″; the line OP is drawn.",
    4: "The right circular cylinder ε with the camera axis as axis and radius r = √(x² + y²).",
    5: "ε ∩ OP by the auxiliary plane through OP parallel to the axis gives P₁ (the paper says A); "
    "A is the foot of P₁ on the axis.",
    6: "The image plane ρ through A perpendicular to OA, by its traces h_ρ and v_ρ.",
    7: "P₁ as the intersection of ρ with OP; its coordinates read off the views.",
    8: "ρ revolved about v_ρ into the YZ plane: (A), (P₁), (B) and the axes x₁, y₁ in true size; "
    "x₁, y₁ and c read with the scale.",
    9: "The axes x and y drawn from the given (x, y); the swing θ read with the protractor.",
}
#: the readings of the distance between P₁ of step 7 and P₁ of step 5, in the plan and the elevation
GAP = ("P1 gap plan", "P1 gap elevation")


@record
class Given:
    """The given data of §3.2: ν, φ (degrees), P, Z0, and the image coordinates (x, y) of P₁."""

    nu: float
    phi: float
    P: tuple[float, float, float]
    Z0: float
    xy: tuple[float, float]

    @classmethod
    def from_values(cls, v: dict[str, object]) -> Given:
        P = tuple(float(t) for t in v["P"])  # type: ignore[attr-defined]
        xy = tuple(float(t) for t in v["xy"])  # type: ignore[attr-defined]
        return cls(float(v["nu"]), float(v["phi"]), P, float(v["Z0"]), xy)  # type: ignore[arg-type]


def steps(given: Given, frame: MongeFrame, pencil: Pencil = EXACT) -> Iterator[Step]:
    """Draft the nine steps on ``frame``; yields each :class:`Step` as it is closed."""
    d = Drafter(pencil)
    s = frame.scale
    Y0 = given.P[1]
    ys = [0.0, Y0]
    x, y = given.xy
    for name, value in (("nu", given.nu), ("phi", given.phi), ("Z0", given.Z0)):
        d.datum(name, value)
    d.datum("x", x, provenance.value("xy[0]"))  # the image coordinates: the parameter xy's
    d.datum("y", y, provenance.value("xy[1]"))

    # -- step 1: O′ and O″ -------------------------------------------------------------------
    frame.draw(d, min(ys) - 0.9 * given.Z0, max(ys) + 0.3 * given.Z0)
    origin = d.place(frame.x0, frame.y_elev, ELEVATION, None, C.REFERENCE, given="origin")  # Y = 0
    O = frame.place(d, (0.0, 0.0, given.Z0), "O", source=provenance.point("0", "0", "Z0"))
    z_axis = d.ruler(origin, O.elev, C.AXIS, "Z")
    yield d.step(1, TEXTS[1])

    # -- step 2: the camera axis as Γ1 ∩ Γ2 -------------------------------------------------------
    # the auxiliary sphere's radius: any opening will do, but a small sphere makes the recall line
    # meet Γ1's circle at a glancing angle and K (step 5) ill-conditioned; 0.75·Z0 also keeps D″
    # clear of A″ and (A), which lie on O″A″ too
    R = GivenValue(0.75 * given.Z0 / s, "0.75*Z0")
    nu, phi = GivenValue(given.nu, "nu"), GivenValue(given.phi, "phi")
    try:
        cut = cones_by_sphere(d, frame, O, nu, phi, R, labels=("Γ1", "Γ2"), point="D")
    except NoCommonGenerator:  # in the paper's words
        raise NoCommonGenerator(
            f"cones Γ1 (ν = {given.nu:g}°) and Γ2 (φ = {given.phi:g}°) share no real generator: "
            f"ν + φ = {given.nu + given.phi:g}° < 90°; {BOUND}"
        ) from None
    D = cut.D
    if d.logging:  # the camera axis, drawn: the construction goes on from D
        axis2 = d.ruler(O.elev, D.elev, C.RESULT)
        axis1 = d.ruler(O.plan, D.plan, C.RESULT)
    yield d.step(2, TEXTS[2])

    # -- step 3: P′, P″ and the line OP -------------------------------------------------------------
    P = frame.place(d, given.P, "P")
    op2 = d.ruler(P.elev, O.elev, C.GIVEN)
    op1 = d.ruler(P.plan, O.plan, C.GIVEN)
    yield d.step(3, TEXTS[3])

    # -- step 4: the cylinder ε of radius r about the axis --------------------------------------------
    # r = √(x² + y²) by the right triangle with legs |x| and |y|, drawn beside the elevation
    # (the triangle's corner is any point beside the elevation: a free point)
    at = ELEVATION
    corner = d.free(
        Point(frame.x0 + (min(ys) - 0.8 * given.Z0) / s, frame.y_elev - 0.15 * given.Z0 / s, at),
        cls=C.CONSTRUCTION,
        draw=True,
    )
    leg1 = d.ruler(corner, corner.moved(10, 0), parallel_to=frame.ground_elev)
    t1 = d.lay_off(leg1, corner, GivenValue(abs(x) / s, "abs(x)"), cls=C.CONSTRUCTION)
    leg2 = d.perpendicular(leg1, t1)
    up = -1.0 if leg2.direction[1] > 0 else 1.0  # lay |y| off upwards, away from the plan
    t2 = d.lay_off(leg2, t1, GivenValue(up * abs(y) / s, "abs(y)"), cls=C.CONSTRUCTION)
    d.segment(corner, t2, C.CONSTRUCTION, "r")
    r_mm = Span(corner, t2, g.distance(corner, t2))  # the compass opening r, taken off the triangle
    if d.logging:  # ε by its contour generators: drawn, not used by any reading
        cylinder(d, (axis1, axis2), O, D, r_mm, label="ε")
    yield d.step(4, TEXTS[4])

    # -- step 5: ε ∩ OP by the auxiliary plane through OP parallel to the axis ----------------------
    # P₁ is labelled where step 7 finds it again; here its bracketed true-size position [P₁]
    cut5 = line_cylinder_by_plane(
        d, frame, O, D, P, r_mm, names=("P₁", "A"), cls=C.RESULT, rab="[{}]", label_p1=False, hinge_point="K"
    )
    A = cut5.A
    if d.logging:
        d.extend(axis1, A.plan)
        d.extend(axis2, A.elev)
    yield d.step(5, TEXTS[5])

    # -- step 6: ρ ⊥ OA through A by its traces ----------------------------------------------------------
    rho = plane_perpendicular(d, frame, A, O, labels=("h_ρ", "v_ρ"))
    yield d.step(6, TEXTS[6])

    # -- step 7: P₁ = ρ ∩ OP, and its coordinates ---------------------------------------------------------
    P1 = line_plane(d, frame, rho, O, P, label="P₁", cls=C.RESULT)
    d.extend(op1, P1.plan)
    d.extend(op2, P1.elev)
    gap = max(g.distance(P1.plan, cut5.P1.plan), g.distance(P1.elev, cut5.P1.elev))
    # the check of the paper's step 5 against step 7: how far apart the two P₁ are, read with the scale
    d.read_length(GAP[0], P1.plan, cut5.P1.plan, s)
    d.read_length(GAP[1], P1.elev, cut5.P1.elev, s)
    if d.logging:  # the protocol's words: formatted only when the log is kept
        d.note(f"P₁ of step 7 coincides with P₁ of step 5 within {gap:.2e} mm")
    frame.read_xyz(d, "P1", P1, origin)
    yield d.step(7, TEXTS[7])

    # -- step 8: ρ revolved about v_ρ into the YZ plane ----------------------------------------------------
    xa_mm = d.offset(A.plan, frame.ground_plan)  # distance of A from the YZ plane, with the divider
    xp_mm = d.offset(P1.plan, frame.ground_plan)
    if xa_mm.mm <= g.TOL * g._scale(A.plan):
        # ν + φ = 90°: Γ1 and Γ2 touch along a generator in the YZ plane, so OA lies in it and
        # ρ ⊥ OA stands edge-on in the elevation: revolving it about v_ρ is a quarter turn either
        # way, and which way (the image seen from the front or from behind) is undetermined
        raise GeometryError(
            f"ν + φ = {given.nu + given.phi:g}°: the camera axis lies in the YZ plane, so the image plane ρ "
            "is seen edge-on in the elevation and step 8 cannot revolve it about v_ρ into YZ "
            f"(either way is a quarter turn); {BOUND}"
        )
    rA = rabat(d, rho.v, A.elev, xa_mm, "(A)")
    rP1 = rabat(d, rho.v, P1.elev, xp_mm, "(P₁)")
    B = d.intersect(rho.v, z_axis, label="(B)", cls=C.RESULT)  # B on the Z axis stays put: (B) = B″
    y1 = d.ruler(rA, B, C.RESULT, "y₁")
    x1_line = d.perpendicular(y1, rA, C.RESULT)
    # x₁ = u × y₁: seen from +X (the elevation) it points clockwise from y₁
    ux, uy = y1.direction
    x1_dir = d.line_through(
        rA, Point(rA.x - uy * 10, rA.y + ux * 10, ELEVATION), perpendicular_to=y1, draw=False
    )
    x1_plus = d.lay_off(x1_dir, rA, 12.0, "x₁", C.RESULT, free=True)  # the arrow end: anywhere on x₁
    d.extend(x1_line, x1_plus)
    if d.logging:  # the feet, for the drawing: the scale reads along the axes
        d.foot(rP1, y1)
        d.foot(rP1, x1_line)
    d.read_along("x1", rA, rP1, x1_dir, s)
    d.read_along("y1", rA, rP1, y1, s)
    true_length(d, frame, O, A, "c")
    d.read_length("Z_B", origin, B, s)
    yield d.step(8, TEXTS[8])

    # -- step 9: the x and y axes from the given (x, y), and θ ---------------------------------------------
    x_plus = _x_axis(d, rA, rP1, x / s, y / s)
    d.read_angle("theta", rA, x1_plus, x_plus, arc_mm=10.0, label="θ")  # the result, named at its arc
    yield d.step(9, TEXTS[9])


def _x_axis(d: Drafter, a: Point, p1: Point, x_mm: float, y_mm: float) -> Point:
    """Draw the x and y axes through (A) such that (P₁) has image coordinates (x, y); return a
    point on the positive x axis.

    The foot Q of (P₁) on the x axis is at |x| from (A) and |y| from (P₁); it lies to the right
    of (A)→(P₁) when x·y > 0.
    """
    r_mm = abs(complex(x_mm, y_mm))
    if abs(y_mm) <= 1e-9 * r_mm:  # (P₁) on the x axis
        xdir = Line(a, p1) if x_mm > 0 else Line(p1, a)
        q = d.lay_off(xdir, a, 12.0, "x", C.RESULT, free=True)
        d.ruler(a, q, C.RESULT)
        return q
    if abs(x_mm) <= 1e-9 * r_mm:  # (P₁) on the y axis
        ydir = Line(a, p1) if y_mm > 0 else Line(p1, a)
        ux, uy = ydir.direction
        xdir = d.line_through(
            a, Point(a.x - uy * 10, a.y + ux * 10, a.view), perpendicular_to=ydir, draw=False
        )
        q = d.lay_off(xdir, a, 12.0, "x", C.RESULT, free=True)
        d.ruler(a, q, C.RESULT)
        return q
    # Q: at |x| from (A) and |y| from (P₁); the two arcs cross at the right angle AQP₁, so the
    # intersection is well conditioned however small x or y
    ap = Line(a, p1)
    left = Point(a.x + ap.direction[1], a.y - ap.direction[0], a.view)
    right = Point(2 * a.x - left.x, 2 * a.y - left.y, a.view)
    arc_a = d.compass(a, GivenValue(abs(x_mm), "abs(x)"), draw=False)
    arc_p = d.compass(p1, GivenValue(abs(y_mm), "abs(y)"), draw=False)
    q = d.intersect(arc_a, arc_p, side_of=(ap, right if x_mm * y_mm > 0 else left))
    d.arc_mark(arc_a, q)
    d.arc_mark(arc_p, q)
    xaxis = d.ruler(a, q, C.RESULT) if x_mm > 0 else d.ruler(q, a, C.RESULT)
    # the arrow ends of the axes: anywhere on them
    plus = d.lay_off(
        Line(a, q) if x_mm > 0 else Line(q, a), a, max(abs(x_mm), 12.0), "x", C.RESULT, free=True
    )
    d.extend(xaxis, plus)
    if not d.logging:  # the y axis and the foot's leg are drawn, not read
        return plus
    d.segment(q, p1, C.CONSTRUCTION)
    yaxis = d.perpendicular(xaxis, a, C.RESULT)
    ax = Line(a, plus)
    ux, uy = ax.direction
    ydir = d.line_through(a, Point(a.x + uy * 10, a.y - ux * 10, a.view), perpendicular_to=ax, draw=False)
    y_plus = d.lay_off(ydir, a, 12.0, "y", C.RESULT, free=True)
    d.extend(yaxis, y_plus)
    return plus


def solve(
    given: Given, frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, object]]:
    """Draft all nine steps; return them and the graphical results read on the sheet."""
    done = tuple(steps(given, frame, pencil))
    r = {k: v.value for k, v in readings(done).items()}
    result: dict[str, object] = {
        "c": r["c"],
        "P1": [r["X_P1"], r["Y_P1"], r["Z_P1"]],
        "x1": r["x1"],
        "y1": r["y1"],
        "theta_deg": r["theta"],
        "B_Z": r["Z_B"],
        "gap_mm": max(r[GAP[0]], r[GAP[1]]) / frame.scale,
    }
    return done, result


def draft(
    values: Mapping[str, object], frame: MongeFrame, pencil: Pencil = EXACT
) -> tuple[tuple[Step, ...], dict[str, object]]:
    """The construction protocol's ``draft``: the nine steps for parameter values."""
    return solve(Given.from_values(dict(values)), frame, pencil)
