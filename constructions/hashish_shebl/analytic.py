"""Hashish & Shebl (1989), "On orientation problems in photogrammetry": the analytic solution.

Two independent solutions of the paper's orientation problem (§3: given ν, φ, Z0, the terrain
point P and the distance r = √(x² + y²) of its image from the principal point, find the image P1,
its image coordinates (x1, y1), the focal length c and the swing θ):

* the paper's closed forms, one small function per equation, named ``eqNN_...`` after the
  paper's equation numbers, with the signs the paper leaves as ± resolved and the misprints of
  ``ERRATA.md`` corrected;
* :func:`solve_vector`, plain vector geometry that uses none of those formulas.

The printed (wrong) forms are kept as ``printed_eqNN_...`` in :mod:`.errata`, so that the tests
can show that each printed form fails on the worked example and the corrected one holds.

Frame and conventions (``../shared/NOTES.md``, which reproduce every number the paper prints):
O = (0, 0, Z0), the Z axis vertical through O; ν and φ are the angles of the camera axis with the
Z and the Y axis (direction cosines, not an azimuth). The axis towards the terrain is
``a = (+√(sin²ν − cos²φ), cos φ, −cos ν)`` (eq. 12), the image side is ``u = −a``; the image plane
ρ is perpendicular to the axis at distance c on the image side, principal point A = O + c·u
(eq. 10). The y1 axis runs from A towards B = ρ ∩ Z axis, x1 = u × ŷ1; the swing θ is such that
x = x1 cos θ + y1 sin θ and y = y1 cos θ − x1 sin θ (§2.4.iii).

Rejected roots. Two choices are made where the geometry offers two answers:

1. *The sign of the X component of the axis.* The cones Γ1 (axis Z, half-angle ν) and Γ2 (axis
   parallel to Y, half-angle φ) share two generators, ``(±√(sin²ν − cos²φ), cos φ, −cos ν)``. The
   paper's A (eq. 10) takes the + sign; on the worked example the other one gives c = 2.98886
   instead of 24.97575 and none of the printed values (:func:`rejected_roots`).
2. *The cylinder's other intersection with the line OP.* The line meets the cylinder of radius r
   about the axis in two points, ``O ∓ (r/E)·OP`` (eq. 24). The image is the one beyond O
   (t < 0 on OP, so Z_P1 > Z0 when P lies below the camera: §3.1 step 1); the other one lies
   between O and P, on the terrain side, where no image plane at positive focal length can be.

All angles taken by the ``eq``/``printed_eq`` functions are in radians; :func:`solve_closed_form`
and :func:`solve_vector` take degrees, as the parameters do. Lengths carry the paper's (unnamed)
unit. Pure ``math`` (vectors as tuples, :mod:`drafting.core.vec3`): importing this module costs
nothing measurable.
"""

from __future__ import annotations

import math
from typing import Literal

from drafting.core.errors import NoIntersection, Parallel
from drafting.core.record import record
from drafting.core.vec3 import Vec2, Vec3, add, cross, dot, mul, norm, sub, unit, vec3

# Relative tolerance below which a length counts as zero (a point on the camera axis, a ray
# parallel to a plane): far above rounding noise, far below any drawable configuration.
EPS = 1e-12


# --- the square root shared by eqs. 8-26 ----------------------------------------------------------


def axis_x_ratio(nu: float, phi: float) -> float:
    """√(sin²ν − cos²φ), the X direction cosine of the camera axis (eqs. 8, 10, 12, 15, 16 …).

    Real only when sin²ν ≥ cos²φ, i.e. ν + φ ≥ 90° for ν in (0°, 90°), φ in (0°, 90°]: the
    condition of §3.2 step 2 for the cones Γ1 and Γ2 to share real generators. Rounding at
    ν + φ = 90° (where the true value is 0) is clamped; a clearly negative radicand raises
    :class:`~drafting.core.errors.NoIntersection`.
    """
    q = math.sin(nu) ** 2 - math.cos(phi) ** 2
    if q < -1e-14:
        raise NoIntersection(
            f"cones Γ1 (ν = {math.degrees(nu):g}°) and Γ2 (φ = {math.degrees(phi):g}°) share no real"
            f" generator: ν + φ = {math.degrees(nu + phi):g}° < 90°"
        )
    return math.sqrt(max(q, 0.0))


# --- §2.3: the terrain plane π and its trace triangle ----------------------------------------------


def nadir_axis_point(nu: float, phi: float, Z0: float) -> Vec3:
    """N_a, where the camera axis meets the XY plane π1 (§2.1): ``O + (Z0 / cos ν)·a``."""
    t = Z0 / math.cos(nu)
    return (t * axis_x_ratio(nu, phi), t * math.cos(phi), 0.0)


def eq2_trace_triangle(a: float, b: float, k: float) -> tuple[float, float, float]:
    """Eq. (2): the sides (VM, VT, MT) of the trace triangle of π: Z = aX + bY − k.

    V = (0, k/b, 0), M = (k/a, 0, 0) and T = (0, 0, −k) are π's intercepts with the Y, X and Z
    axes (Fig. 2); the printed forms assume a, b, k > 0.
    """
    return (
        k * math.sqrt(a * a + b * b) / (a * b),
        k * math.sqrt(1 + b * b) / b,
        k * math.sqrt(1 + a * a) / a,
    )


def eq4_gamma(a: float, b: float) -> float:
    """Eq. (4) corrected: γ = ∠TVM = cos⁻¹[a / √((1 + b²)(a² + b²))] (for a, b > 0).

    It follows from eqs. (2) and (3); the printed (1 + a²) in place of (a² + b²) does not
    (:func:`.errata.printed_eq4_gamma`).
    """
    return math.acos(a / math.sqrt((1 + b * b) * (a * a + b * b)))


def eq5_TNa_squared(nu: float, Z0: float, k: float) -> float:
    """Eq. (5): TN_a² = Z0² tan²ν + k²."""
    return Z0 * Z0 * math.tan(nu) ** 2 + k * k


def eq6_VNa_squared(nu: float, phi: float, Z0: float, k: float, b: float) -> float:
    """Eq. (6) corrected: VN_a² = k²/b² − 2 k Z0 cos φ / (b cos ν) + Z0² tan²ν."""
    return k * k / (b * b) - 2 * k * Z0 * math.cos(phi) / (b * math.cos(nu)) + Z0 * Z0 * math.tan(nu) ** 2


def eq8_k(nu: float, phi: float, Z0: float, a: float, b: float) -> float:
    """Eq. (8): k = Z0 (b cos φ + a √(sin²ν − cos²φ)) / cos ν, so that π passes through N_a."""
    return Z0 * (b * math.cos(phi) + a * axis_x_ratio(nu, phi)) / math.cos(nu)


def eq9_Z(nu: float, phi: float, Z0: float, a: float, b: float, X: float, Y: float) -> float:
    """Eq. (9): the height of the terrain plane π at (X, Y), with k from eq. (8)."""
    return a * X + b * Y - eq8_k(nu, phi, Z0, a, b)


# --- §2.4.i: the image P1 of P, via the image plane -------------------------------------------------


def eq10_A(nu: float, phi: float, c: float, Z0: float) -> Vec3:
    """Eq. (10): the principal point A = (−c√(sin²ν − cos²φ), −c cos φ, Z0 + c cos ν)."""
    return (-c * axis_x_ratio(nu, phi), -c * math.cos(phi), Z0 + c * math.cos(nu))


def eq12_axis(nu: float, phi: float) -> Vec3:
    """Eq. (12): direction cosines (α1, β1, γ1) = (√(sin²ν − cos²φ), cos φ, −cos ν) of the axis.

    They point from O towards the terrain and form a unit vector: α1² + β1² + γ1² = sin²ν + cos²ν.
    """
    return (axis_x_ratio(nu, phi), math.cos(phi), -math.cos(nu))


def eq13_image_plane(nu: float, phi: float, c: float, Z0: float, X: Vec3) -> float:
    """Eq. (13): the left-hand side X√(sin²ν − cos²φ) + Y cos φ − Z cos ν + Z0 cos ν + c of ρ.

    Zero for points of the image plane; it is the signed distance from ρ along the axis a.
    """
    return X[0] * axis_x_ratio(nu, phi) + X[1] * math.cos(phi) - X[2] * math.cos(nu) + Z0 * math.cos(nu) + c


def eq14_line_OP(P: Vec3, Z0: float, t: float) -> Vec3:
    """Eq. (14): the point of the line OP with parameter t (t = 0 at O, t = 1 at P).

    The paper restricts t to 0 ≤ t ≤ ∞; the image P1 has t = −c/H < 0 (eq. 15), beyond O.
    """
    return (t * P[0], t * P[1], t * (P[2] - Z0) + Z0)


def eq15_H(nu: float, phi: float, P: Vec3, Z0: float) -> float:
    """Eq. (15): H = X_P √(sin²ν − cos²φ) + Y_P cos φ + (Z0 − Z_P) cos ν, i.e. H = a·OP.

    H is the depth of P in front of the camera, measured along the axis; H > 0 for a point in
    front (the printed fraction bar over the whole expression is an OCR artefact).
    """
    return P[0] * axis_x_ratio(nu, phi) + P[1] * math.cos(phi) + (Z0 - P[2]) * math.cos(nu)


def eq15_P1(nu: float, phi: float, P: Vec3, Z0: float, c: float) -> Vec3:
    """Eq. (15): P1 = ρ ∩ OP = (−c X_P / H, −c Y_P / H, Z0 + c (Z0 − Z_P) / H)."""
    H = eq15_H(nu, phi, P, Z0)
    return (-c * P[0] / H, -c * P[1] / H, Z0 + c * (Z0 - P[2]) / H)


# --- §2.4.ii: the image coordinates (x1, y1) ---------------------------------------------------------


def eq16_y1_axis(nu: float, phi: float) -> Vec3:
    """Eq. (16): direction ratios (α2, β2, γ2) = (√(sin²ν − cos²φ), cos φ, sin ν tan ν) of the y1 axis.

    They are those of A→B: B − A = c·(α2, β2, γ2), and |(α2, β2, γ2)| = tan ν, so |AB| = c tan ν.
    """
    return (axis_x_ratio(nu, phi), math.cos(phi), math.sin(nu) * math.tan(nu))


def eq_B(nu: float, c: float, Z0: float) -> Vec3:
    """B = ρ ∩ Z axis = (0, 0, Z0 + c / cos ν) (§2.4.ii; the printed coordinates are OCR-garbled)."""
    return (0.0, 0.0, Z0 + c / math.cos(nu))


def eq18_y1_abs(nu: float, phi: float, c: float, Z0: float, P1: Vec3) -> float:
    """Eq. (18): |y1|, the projection of A P1 on the y1 axis (with Z_A, where the print has X_A)."""
    A = eq10_A(nu, phi, c, Z0)
    d = eq16_y1_axis(nu, phi)
    return abs(dot(d, sub(A, P1))) / norm(d)


def eq19_y1(nu: float, phi: float, P: Vec3, Z0: float, c: float) -> float:
    """Eq. (19), sign resolved: y1 = −c [cot ν − (Z0 − Z_P) csc ν / H].

    The paper prints ±. With the y1 axis pointing from A towards B the sign is −: the image of a
    point below the camera and in front lies on the far side of A from B (y1 = −12.635 in the
    worked example, as the paper's table has it).
    """
    H = eq15_H(nu, phi, P, Z0)
    return -c * (1 / math.tan(nu) - (Z0 - P[2]) / (math.sin(nu) * H))


def eq20_x1(r: float, y1: float, sign: Literal[1, -1]) -> float:
    """Eq. (20): x1 = ±√(r² − y1²); the sign comes from eq. (21) or the geometry."""
    return sign * math.sqrt(max(r * r - y1 * y1, 0.0))


def eq21_x1(nu: float, phi: float, P: Vec3, Z0: float, c: float) -> float:
    """Eq. (21), sign resolved: x1 = +c (X_P csc ν cos φ − Y_P csc ν √(sin²ν − cos²φ)) / H.

    The + sign belongs to x1 = u × ŷ1 (right-handed x1, y1, u): the x1 axis is then the horizontal
    (−cos φ csc ν, √(sin²ν − cos²φ) csc ν, 0).
    """
    H = eq15_H(nu, phi, P, Z0)
    s = axis_x_ratio(nu, phi)
    return c * (P[0] * math.cos(phi) - P[1] * s) / (math.sin(nu) * H)


# --- §2.4.iii: the ordinary image coordinates (x, y) ----------------------------------------------------


def eq22_xy(nu: float, phi: float, P: Vec3, Z0: float, c: float, theta: float) -> Vec2:
    """Eq. (22), signs resolved as in eqs. (19) and (21): (x, y) of the image of P for swing θ.

    x = (c cos θ / H)(X_P csc ν cos φ − Y_P csc ν √(sin²ν − cos²φ)) − c sin θ [cot ν − (Z0 − Z_P) csc ν / H]
    y = −c cos θ [cot ν − (Z0 − Z_P) csc ν / H] − (c sin θ / H)(X_P csc ν cos φ − Y_P csc ν √(…))
    """
    H = eq15_H(nu, phi, P, Z0)
    s = axis_x_ratio(nu, phi)
    csc = 1 / math.sin(nu)
    q = P[0] * csc * math.cos(phi) - P[1] * csc * s  # H·x1/c
    w = 1 / math.tan(nu) - (Z0 - P[2]) * csc / H  # −y1/c
    x = (c * math.cos(theta) / H) * q - c * math.sin(theta) * w
    y = -c * math.cos(theta) * w - (c * math.sin(theta) / H) * q
    return (x, y)


# --- §3.1: the orientation problem, via the cylinder of radius r ---------------------------------------


def eq23_cylinder(nu: float, phi: float, Z0: float, X: Vec3) -> float:
    """Eq. (23): the left-hand side, the squared distance of X from the camera axis (= r² on ε)."""
    d = (X[0], X[1], X[2] - Z0)
    al = eq12_axis(nu, phi)
    return dot(d, d) - dot(al, d) ** 2 / dot(al, al)


def eq24_E(nu: float, phi: float, P: Vec3, Z0: float) -> float:
    """Eq. (24): E = √(|OP|² − (a·OP)²), the distance of P from the camera axis.

    E² = X_P² + Y_P² + (Z0 − Z_P)² − [Y_P cos φ + X_P √(sin²ν − cos²φ) + (Z0 − Z_P) cos ν]²; the
    text reads cos φ in the last term (:func:`.errata.printed_eq24_E`).
    """
    H = eq15_H(nu, phi, P, Z0)
    return math.sqrt(max(P[0] ** 2 + P[1] ** 2 + (Z0 - P[2]) ** 2 - H * H, 0.0))


def eq24_P1(
    nu: float, phi: float, P: Vec3, Z0: float, r: float, root: Literal["image", "rejected"] = "image"
) -> Vec3:
    """Eq. (24), sign resolved: P1 = (−r X_P / E, −r Y_P / E, Z0 − r (Z_P − Z0) / E).

    The line OP meets the cylinder ε in two points, t = ∓ r/E on eq. (14). ``root="image"`` is the
    one beyond O (t < 0), the paper's condition Z_P1 > Z0 for P below the camera;
    ``root="rejected"`` is the other one, between O and P (it is what the printed + gives).
    """
    E = eq24_E(nu, phi, P, Z0)
    t = -r / E if root == "image" else r / E
    return eq14_line_OP(P, Z0, t)


def eq25_c(nu: float, phi: float, P: Vec3, Z0: float, r: float) -> float:
    """Eq. (25): c = r H / E, from c² = |OP1|² − r² (the right triangle O A P1 of Fig. 4)."""
    return r * eq15_H(nu, phi, P, Z0) / eq24_E(nu, phi, P, Z0)


def eq26_y1(nu: float, phi: float, P: Vec3, Z0: float, r: float) -> float:
    """Eq. (26) corrected (NOTES), sign resolved as in eq. (19):

    y1 = −r cot ν [Y_P cos φ + X_P √(sin²ν − cos²φ) − (Z0 − Z_P) sin ν tan ν] / E.

    It is eq. (19) with c from eq. (25): cos ν − sec ν = −sin ν tan ν.
    """
    s = axis_x_ratio(nu, phi)
    bracket = P[1] * math.cos(phi) + P[0] * s - (Z0 - P[2]) * math.sin(nu) * math.tan(nu)
    return -r / math.tan(nu) * bracket / eq24_E(nu, phi, P, Z0)


def eq27_theta(x: float, y: float, x1: float, y1: float) -> float:
    """Eq. (27), corrected: the swing θ (radians, in (−π, π]) from (x, y) and (x1, y1).

    From §2.4.iii, x y1 − y x1 = r² sin θ and x x1 + y y1 = r² cos θ; the paper keeps only the
    first (θ = sin⁻¹[(x y1 − y x1)/r²]), which cannot tell θ from 180° − θ, and names the swing φ.
    """
    return math.atan2(x * y1 - y * x1, x * x1 + y * y1)


# --- the two solutions of the orientation problem -------------------------------------------------------


@record
class Solution:
    """The solution of the orientation problem of §3 (lengths in the paper's unit, angles in degrees).

    ``alpha_deg`` is the angle at O between the camera axis OA and OP1 (c = r cot α, NOTES on
    Fig. 5); ``axis`` is the unit vector a from O towards the terrain; ``x1_axis``/``y1_axis`` the
    unit vectors of the image axes; ``OP1`` the length |OP1| = r / sin α.
    """

    c: float
    P1: Vec3
    x1: float
    y1: float
    theta_deg: float
    A: Vec3
    B: Vec3
    r: float
    E: float
    H: float
    alpha_deg: float
    OP1: float
    axis: Vec3
    x1_axis: Vec3
    y1_axis: Vec3


def solve_closed_form(nu_deg: float, phi_deg: float, P: Vec3, Z0: float, xy: Vec2) -> Solution:
    """The paper's analytical solution (§3.1) from its equations alone.

    c by eq. (25), P1 by eq. (24) (checked against eq. 15 in the tests), y1 by eq. (26), x1 by
    eq. (21) with that c, θ by eq. (27); A by eq. (10), B on the Z axis, the axes by eqs. (12) and (16).
    """
    nu, phi = math.radians(nu_deg), math.radians(phi_deg)
    P = vec3(P)
    x, y = float(xy[0]), float(xy[1])
    r = math.hypot(x, y)
    H = eq15_H(nu, phi, P, Z0)
    E = eq24_E(nu, phi, P, Z0)
    c = eq25_c(nu, phi, P, Z0, r)
    P1 = eq24_P1(nu, phi, P, Z0, r)
    y1 = eq26_y1(nu, phi, P, Z0, r)
    x1 = eq21_x1(nu, phi, P, Z0, c)
    theta = eq27_theta(x, y, x1, y1)
    s = axis_x_ratio(nu, phi)
    # x1 axis of eq. (21): the horizontal (−cos φ csc ν, √(sin²ν − cos²φ) csc ν, 0).
    x1_axis = (-math.cos(phi) / math.sin(nu), s / math.sin(nu), 0.0)
    return Solution(
        c=c,
        P1=P1,
        x1=x1,
        y1=y1,
        theta_deg=math.degrees(theta),
        A=eq10_A(nu, phi, c, Z0),
        B=eq_B(nu, c, Z0),
        r=r,
        E=E,
        H=H,
        alpha_deg=math.degrees(math.atan2(r, c)),
        OP1=math.hypot(r, c),
        axis=eq12_axis(nu, phi),
        x1_axis=x1_axis,
        y1_axis=mul(1 / math.tan(nu), eq16_y1_axis(nu, phi)),
    )


def camera_axis(nu_deg: float, phi_deg: float, sign: Literal[1, -1] = 1) -> Vec3:
    """The unit vector of the camera axis from O towards the terrain, a common generator of Γ1, Γ2.

    Its angle with the Z axis (downwards taken as the cone's generator) is ν: a_z = −cos ν; with
    the Y axis it is φ: a_y = cos φ; a_x follows from |a| = 1, with the chosen ``sign`` (+1 is the
    paper's, −1 the rejected root).
    """
    nu, phi = math.radians(nu_deg), math.radians(phi_deg)
    ax2 = 1.0 - math.cos(phi) ** 2 - math.cos(nu) ** 2
    return (sign * math.sqrt(max(ax2, 0.0)), math.cos(phi), -math.cos(nu))


def solve_vector(
    nu_deg: float, phi_deg: float, P: Vec3, Z0: float, xy: Vec2, sign: Literal[1, -1] = 1
) -> Solution:
    """The orientation problem by plain vector geometry, independent of the paper's formulas.

    a = camera axis (unit), u = −a; P1 is the point of line OP beyond O whose distance from the
    axis is r; c is the projection of OP1 on u; A = O + c u; B = ρ ∩ Z axis (a line–plane
    intersection); ŷ1 = (B − A)/|B − A|, x̂1 = u × ŷ1; (x1, y1) = ((P1 − A)·x̂1, (P1 − A)·ŷ1);
    θ = atan2(x y1 − y x1, x x1 + y y1). ``sign=-1`` takes the other common generator of the
    cones (the rejected root).

    Raises :class:`~drafting.core.errors.NoIntersection` when P lies on the camera axis and
    :class:`~drafting.core.errors.Parallel` when the Z axis is parallel to ρ.
    """
    O: Vec3 = (0.0, 0.0, float(Z0))
    a = camera_axis(nu_deg, phi_deg, sign)
    u = mul(-1.0, a)
    x, y = float(xy[0]), float(xy[1])
    r = math.hypot(x, y)
    d = sub(vec3(P), O)
    H = dot(d, a)
    perp = sub(d, mul(H, a))
    E = norm(perp)
    if EPS * norm(d) >= E:
        raise NoIntersection(f"P = {P} lies on the camera axis: its image is the principal point for any c")
    # The two points of OP at distance r from the axis are O ± (r/E)·OP; the image is beyond O.
    P1 = sub(O, mul(r / E, d))
    c = dot(sub(P1, O), u)
    A = add(O, mul(c, u))
    # B: the Z axis O + s·(0, 0, 1) meets ρ, the plane through A normal to a.
    ez: Vec3 = (0.0, 0.0, 1.0)
    den = dot(ez, a)
    if abs(den) <= EPS:
        raise Parallel("the Z axis is parallel to the image plane ρ (ν = 90°): no point B")
    B = add(O, mul(dot(sub(A, O), a) / den, ez))
    y1_axis = unit(sub(B, A))
    x1_axis = cross(u, y1_axis)
    AP1 = sub(P1, A)
    x1, y1 = dot(AP1, x1_axis), dot(AP1, y1_axis)
    OP1 = sub(P1, O)
    return Solution(
        c=c,
        P1=P1,
        x1=x1,
        y1=y1,
        theta_deg=math.degrees(math.atan2(x * y1 - y * x1, x * x1 + y * y1)),
        A=A,
        B=B,
        r=r,
        E=E,
        H=H,
        alpha_deg=math.degrees(math.atan2(norm(cross(u, OP1)), dot(u, OP1))),
        OP1=norm(OP1),
        axis=a,
        x1_axis=x1_axis,
        y1_axis=y1_axis,
    )


def depth_and_offset(nu_deg: float, phi_deg: float, P: Vec3, Z0: float) -> tuple[float, float, float]:
    """(H, E, |OP|): the depth a·OP of P along the camera axis, its distance from the axis, |OP|.

    H ≤ 0: P is not in front of the camera (c = r H / E would be ≤ 0); E = 0: P is on the axis.
    """
    a = camera_axis(nu_deg, phi_deg)
    d = (float(P[0]), float(P[1]), float(P[2]) - Z0)
    H = dot(d, a)
    return H, norm(sub(d, mul(H, a))), norm(d)


@record
class RejectedRoots:
    """The two answers the solution discards (see the module docstring).

    ``c_other_axis`` is the focal length the other common generator of Γ1 and Γ2 would give
    (negative when P would lie behind that camera); ``P1_other_cylinder`` the cylinder's second
    intersection with the line OP, between O and P.
    """

    c_other_axis: float
    P1_other_cylinder: Vec3


def rejected_roots(nu_deg: float, phi_deg: float, P: Vec3, Z0: float, xy: Vec2) -> RejectedRoots:
    """The rejected roots of the worked problem: c = 2.98886 and P1 = (14.835, 11.126, 43.454) there."""
    a = camera_axis(nu_deg, phi_deg, -1)
    d = (P[0], P[1], P[2] - Z0)
    H = dot(d, a)
    E = norm(sub(d, mul(H, a)))
    r = math.hypot(xy[0], xy[1])
    nu, phi = math.radians(nu_deg), math.radians(phi_deg)
    return RejectedRoots(
        c_other_axis=r * H / E, P1_other_cylinder=eq24_P1(nu, phi, vec3(P), Z0, r, "rejected")
    )


# --- §2.4 equations of transformation, forward and back ----------------------------------------------


@record
class Transformed:
    """A terrain point P on π and its image: P1 in space, (x1, y1) and (x, y) in ρ."""

    P: Vec3
    P1: Vec3
    x1: float
    y1: float
    x: float
    y: float
    k: float
    A: Vec3
    B: Vec3
    N_a: Vec3


def ground_to_image(
    nu_deg: float, phi_deg: float, c: float, Z0: float, theta_deg: float, a: float, b: float, XY: Vec2
) -> Transformed:
    """§2.4 forward: P = (X, Y, Z from eq. 9) → P1 (eq. 15), (x1, y1) (eqs. 19, 21), (x, y) (eq. 22).

    Raises :class:`~drafting.core.errors.NoIntersection` when P is not in front of the camera (H ≤ 0).
    """
    nu, phi, theta = math.radians(nu_deg), math.radians(phi_deg), math.radians(theta_deg)
    k = eq8_k(nu, phi, Z0, a, b)
    P = (float(XY[0]), float(XY[1]), eq9_Z(nu, phi, Z0, a, b, XY[0], XY[1]))
    H = eq15_H(nu, phi, P, Z0)
    if EPS * max(norm((P[0], P[1], P[2] - Z0)), 1.0) >= H:
        raise NoIntersection(f"P = {P} is not in front of the camera: H = a·OP = {H:g} ≤ 0")
    x, y = eq22_xy(nu, phi, P, Z0, c, theta)
    return Transformed(
        P=P,
        P1=eq15_P1(nu, phi, P, Z0, c),
        x1=eq21_x1(nu, phi, P, Z0, c),
        y1=eq19_y1(nu, phi, P, Z0, c),
        x=x,
        y=y,
        k=k,
        A=eq10_A(nu, phi, c, Z0),
        B=eq_B(nu, c, Z0),
        N_a=nadir_axis_point(nu, phi, Z0),
    )


def image_to_ground(
    nu_deg: float, phi_deg: float, c: float, Z0: float, theta_deg: float, a: float, b: float, xy: Vec2
) -> Transformed:
    """§2.4 back: (x, y) → (x1, y1) (inverse rotation) → P1 = A + x1 x̂1 + y1 ŷ1 → ray P1 O ∩ π.

    Raises :class:`~drafting.core.errors.Parallel` when the ray is parallel to π and
    :class:`~drafting.core.errors.NoIntersection` when it meets π only behind the camera (on the image
    side of O): the image point then lies beyond π's vanishing line.
    """
    nu, phi, theta = math.radians(nu_deg), math.radians(phi_deg), math.radians(theta_deg)
    x, y = float(xy[0]), float(xy[1])
    x1 = x * math.cos(theta) - y * math.sin(theta)
    y1 = x * math.sin(theta) + y * math.cos(theta)
    O: Vec3 = (0.0, 0.0, float(Z0))
    A = eq10_A(nu, phi, c, Z0)
    s = axis_x_ratio(nu, phi)
    x1_axis: Vec3 = (-math.cos(phi) / math.sin(nu), s / math.sin(nu), 0.0)
    y1_axis = mul(1 / math.tan(nu), eq16_y1_axis(nu, phi))
    P1 = add(A, add(mul(x1, x1_axis), mul(y1, y1_axis)))
    k = eq8_k(nu, phi, Z0, a, b)
    # π: n·X = k with n = (a, b, −1); the ray O + t (O − P1), t > 0, runs from O towards the terrain.
    n: Vec3 = (a, b, -1.0)
    ray = sub(O, P1)
    den = dot(n, ray)
    if abs(den) <= EPS * norm(n) * norm(ray):
        raise Parallel(f"the ray from P1 = {P1} through O is parallel to the terrain plane π")
    t = (k - dot(n, O)) / den
    if t <= 0:
        raise NoIntersection(f"the ray from P1 = {P1} through O meets π only behind the camera (t = {t:g})")
    return Transformed(
        P=add(O, mul(t, ray)),
        P1=P1,
        x1=x1,
        y1=y1,
        x=x,
        y=y,
        k=k,
        A=A,
        B=eq_B(nu, c, Z0),
        N_a=nadir_axis_point(nu, phi, Z0),
    )
