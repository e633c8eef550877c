"""Hashish & Shebl's space figures (Figs. 1–4), from the transform's and the solver's data.

- Fig. 1 (``hashish-shebl-transform``): the frame of reference of §2.1 and the image plane ρ;
- Fig. 2 (``hashish-shebl-transform``): π's trace triangle MVT, γ and N_a (eqs. 2–7);
- Fig. 3 (``hashish-shebl``): ρ in true shape with the image axes x, y and x₁, y₁;
- Fig. 4 (``hashish-shebl``): the cylinder ε about OA and the line OP (§3.1).

The choices of terrain plane and views are described in :mod:`plates.figures`.
"""

from __future__ import annotations

import math
from typing import Any

from drafting.core.errors import ParamError
from drafting.core.vec3 import Vec3, add, cross, dot, mul, norm, sub, unit, vec3
from drafting.pictorial import Pictorial, Scene
from drafting.sheet import Scale, Sheet, TitleBlock
from drafting.sheet.plate import Plate
from drafting.tools.steps import LineClass
from plates.figures.common import SHADE, SHADE_2, figure_plate, with_title

C = LineClass

#: a, b of the terrain plane π drawn when the transform solver's a = b = 0 (see :mod:`plates.figures`)
TERRAIN_AB = (0.5, 0.5)
HS_SOURCE = "Hashish & Shebl (1989), Alexandria Eng. J."
#: Fig. 3: how far the y₁ arrow runs on beyond B, in half-formats F (room for both labels)
Y1_BEYOND_B = 0.3


def _terrain(values: dict[str, Any]) -> tuple[float, float]:
    a, b = float(values["a"]), float(values["b"])
    return TERRAIN_AB if a == 0 and b == 0 else (a, b)


class _HSFrame:
    """O, the camera axis, N_a, A, B, the image axes and π of Hashish & Shebl's §2 (eqs. 8–16)."""

    def __init__(self, nu: float, phi: float, Z0: float, c: float, a: float, b: float) -> None:
        from constructions.hashish_shebl import analytic as an

        n, p = math.radians(nu), math.radians(phi)
        self.nu, self.phi, self.Z0, self.c, self.a, self.b = nu, phi, Z0, c, a, b
        self.O: Vec3 = (0.0, 0.0, Z0)
        self.L: Vec3 = (0.0, 0.0, 0.0)
        self.axis: Vec3 = an.eq12_axis(n, p)  # towards the terrain (unit)
        self.u: Vec3 = mul(-1.0, self.axis)  # towards the image
        self.Na: Vec3 = an.nadir_axis_point(n, p, Z0)
        self.A: Vec3 = an.eq10_A(n, p, c, Z0)
        self.B: Vec3 = an.eq_B(n, c, Z0)
        self.y1: Vec3 = unit(an.eq16_y1_axis(n, p))
        self.x1: Vec3 = cross(self.u, self.y1)
        self.k = an.eq8_k(n, p, Z0, a, b)
        self.normal: Vec3 = unit((-a, -b, 1.0))  # π's upward normal


def _across(f: _HSFrame) -> Vec3:
    """The horizontal unit normal of the vertical plane through the Z axis and the camera axis."""
    return unit(cross((0.0, 0.0, 1.0), f.axis))


def _hs_transform_frame(values: dict[str, Any]) -> _HSFrame:
    a, b = _terrain(values)
    return _HSFrame(values["nu"], values["phi"], values["Z0"], values["c"], a, b)


def build_hs_fig1(
    values: dict[str, Any], sheet: Sheet | None, scale: Scale | None, title: TitleBlock
) -> Plate:
    """Hashish & Shebl Fig. 1: the frame of reference (§2.1) and the image plane (§2.2)."""
    f = _hs_transform_frame(values)
    Z0, c = f.Z0, f.c
    # A view from above π and π₁, ρ seen from its image side. For ν = 60° the face of ρ towards O
    # looks down at 30° while the default π rises at 35°: no viewer above the terrain sees both
    # faces well, so ρ is drawn as a transparent (non-occluding) sheet seen from behind.
    proj = Pictorial.trimetric(
        add(add(mul(0.45, f.u), mul(-0.85, _across(f))), (0.0, 0.0, 0.25))
    ).normalised()
    s = Scene(proj)
    # π1: the horizontal plane of reference through N_a (and L)
    xs = (min(0.0, f.A[0], f.Na[0]) - 0.45 * Z0, max(0.0, f.Na[0]) + 0.6 * Z0)
    ys = (min(0.0, f.A[1], f.Na[1]) - 0.45 * Z0, max(0.0, f.Na[1]) + 0.6 * Z0)
    s.face(  # from the corner far from L: the face's label is tried near its first corner
        [(xs[1], ys[1], 0.0), (xs[0], ys[1], 0.0), (xs[0], ys[0], 0.0), (xs[1], ys[0], 0.0)],
        C.GIVEN,
        "π₁",
        shade=SHADE,
    )
    s.axes(f.L, (xs[1] + 0.15 * Z0, ys[1] + 0.15 * Z0, 0.0), ("X", "Y", ""), hide=True)
    s.point(f.L, "L")
    s.step("The horizontal plane of reference π₁ (the XY plane) with the X and Y axes; L on the Z axis.")
    # π: the terrain plane through N_a, a parallelogram along its trace in π1 and its slope
    t = unit(cross((0.0, 0.0, 1.0), f.normal)) if abs(f.normal[2]) < 1 - 1e-12 else (1.0, 0.0, 0.0)
    g = unit(cross(f.normal, t))
    if g[2] < 0:
        g = mul(-1.0, g)
    s.parallelogram(f.Na, mul(0.75 * Z0, t), mul(0.5 * Z0, g), C.GIVEN, "π", shade=SHADE_2)
    s.segment(add(f.Na, mul(-0.75 * Z0, t)), add(f.Na, mul(0.75 * Z0, t)), C.GIVEN)  # π ∩ π₁
    s.point(f.Na, "N_a")
    s.step("The terrain plane π: Z = aX + bY − k through N_a (eqs. 8–9).")
    # the Z axis and O, the camera axis OA to N_a, ν and φ
    top = f.B[2] + 0.35 * Z0
    s.arrow((0.0, 0.0, -0.35 * Z0), (0.0, 0.0, top), "Z")
    s.point(f.O, "O")
    s.segment(f.A, f.O, C.GIVEN)
    s.segment(f.O, f.Na, C.GIVEN)
    arc = 0.28 * Z0
    s.arc(f.O, (0.0, 0.0, -1.0), f.axis, arc, C.CONSTRUCTION, "ν")
    s.segment(f.O, add(f.O, (0.0, 0.55 * Z0, 0.0)), C.CONSTRUCTION)
    s.arc(f.O, (0.0, 1.0, 0.0), f.axis, 0.42 * Z0, C.CONSTRUCTION, "φ")
    s.step("O on the Z axis; the camera axis OA meets π and π₁ in N_a; ν = ∠(OA, Z), φ = ∠(OA, Y).")
    # ρ: the image plane through A perpendicular to OA, B = ρ ∩ Z axis
    AB = norm(sub(f.B, f.A))
    lo, hi = -0.7 * c, AB + 0.3 * c
    ctr = add(f.A, mul((lo + hi) / 2, f.y1))
    s.parallelogram(
        ctr, mul(0.75 * c, f.x1), mul((hi - lo) / 2, f.y1), C.GIVEN, "ρ", shade=SHADE, occludes=False
    )
    s.point(f.A, "A")
    s.point(f.B, "B")
    s.step("The image plane ρ through A perpendicular to OA (OA = c); B = ρ ∩ Z axis.")
    return figure_plate(
        s.steps(),
        proj,
        name="hashish-shebl-fig1",
        sheet=sheet,
        scale=scale,
        title=with_title(title, "The frame of reference", f"{HS_SOURCE}, §2.1, Fig. 1"),
        notes=(f"π: a = {f.a:g}, b = {f.b:g}.",),
    )


def build_hs_fig2(
    values: dict[str, Any], sheet: Sheet | None, scale: Scale | None, title: TitleBlock
) -> Plate:
    """Hashish & Shebl Fig. 2: the trace triangle MVT of π, γ = ∠TVM, N_a (§2.3, eqs. 2–7)."""
    f = _hs_transform_frame(values)
    if f.a == 0 or f.b == 0 or f.k == 0:
        key = "a" if f.a == 0 else "b"
        raise ParamError(
            key,
            values[key],
            f"the terrain plane π (a = {f.a:g}, b = {f.b:g}, k = {f.k:g}) has no trace triangle MVT: "
            "it needs a ≠ 0, b ≠ 0 and k ≠ 0",
        )
    M: Vec3 = (f.k / f.a, 0.0, 0.0)
    V: Vec3 = (0.0, f.k / f.b, 0.0)
    T: Vec3 = (0.0, 0.0, -f.k)
    proj = Pictorial.dimetric().normalised()
    s = Scene(proj)
    reach = 1.25
    s.axes(
        f.L,
        (max(M[0], 0.0) * reach + 8, max(V[1], 0.0) * reach + 8, max(T[2], 0.0) * reach + 0.5 * f.Z0),
        ("X", "Y", "Z"),
        negative=(max(-M[0], 0.0) * reach, max(-V[1], 0.0) * reach, max(-T[2], 0.0) * reach),
    )
    s.point(f.L, "L")
    s.step("The axes through L.")
    s.face([M, V, T], C.GIVEN, "π", shade=SHADE)
    s.point(M, "M")
    s.point(V, "V")
    s.point(T, "T")
    s.arc(V, sub(T, V), sub(M, V), 0.38 * min(norm(sub(T, V)), norm(sub(M, V))), C.CONSTRUCTION, "γ")
    s.step("The trace triangle MVT of π: Z = aX + bY − k; γ = ∠TVM (eq. 4).")
    s.point(f.Na, "N_a")
    s.segment(T, f.Na, C.CONSTRUCTION)
    s.segment(f.L, f.Na, C.CONSTRUCTION)
    s.step("N_a on the trace MV; TN_a² = LN_a² + LT² = Z0² tan²ν + k² (eq. 5).")
    return figure_plate(
        s.steps(),
        proj,
        name="hashish-shebl-fig2",
        sheet=sheet,
        scale=scale,
        title=with_title(title, "The trace triangle of the terrain plane", f"{HS_SOURCE}, §2.3, Fig. 2"),
        notes=(f"π: a = {f.a:g}, b = {f.b:g}, k = {f.k:.4g}.",),
    )


def _hs_solution(values: dict[str, Any]) -> Any:
    from constructions.hashish_shebl import analytic as an

    return an.solve_vector(values["nu"], values["phi"], tuple(values["P"]), values["Z0"], tuple(values["xy"]))


def build_hs_fig3(
    values: dict[str, Any], sheet: Sheet | None, scale: Scale | None, title: TitleBlock
) -> Plate:
    """Hashish & Shebl Fig. 3: the image plane ρ with the systems x, y and x₁, y₁ (§2.2, 2.4.ii)."""
    sol = _hs_solution(values)
    A, B, P1 = sol.A, sol.B, sol.P1
    x1, y1 = sol.x1_axis, sol.y1_axis
    u = unit(cross(x1, y1))  # towards the image side, away from O
    th = math.radians(sol.theta_deg)
    # x = x1 cos θ + y1 sin θ, y = y1 cos θ − x1 sin θ (§2.4.iii): the unit vectors of x and y
    ex = add(mul(math.cos(th), x1), mul(math.sin(th), y1))
    ey = add(mul(-math.sin(th), x1), mul(math.cos(th), y1))
    # ρ in true shape, seen from the image side: x to the right, y up
    proj = Pictorial.orthographic(u, up=ey, name="orthogonal view along the camera axis: ρ in true shape")
    s = Scene(proj)

    def at(px: float, py: float) -> Vec3:
        return add(A, add(mul(px, ex), mul(py, ey)))

    def coords(X: Vec3) -> tuple[float, float]:
        d = sub(X, A)
        return (dot(d, ex), dot(d, ey))

    r = sol.r
    xp, yp = coords(P1)
    F = 1.3 * max(r, abs(xp), abs(yp))  # the photograph's half-format: P₁ on it, A at its centre
    AB = norm(sub(B, A))
    tip = add(A, mul(AB + Y1_BEYOND_B * F, y1))  # the y₁ arrow's tip: B's label and y₁'s apart
    xt, yt = coords(tip)
    m = 0.2 * F
    xlo, xhi = min(-F, xt) - m, max(F, xt) + m
    ylo, yhi = min(-F, yt) - m, max(F, yt) + m
    s.face([at(xlo, ylo), at(xhi, ylo), at(xhi, yhi), at(xlo, yhi)], C.GIVEN, "ρ", shade=SHADE)
    s.polyline([at(-F, -F), at(F, -F), at(F, F), at(-F, F)], C.GIVEN, closed=True)
    tick = 0.08 * F
    for px, py, dx, dy in ((-F, 0.0, 1, 0), (F, 0.0, -1, 0), (0.0, -F, 0, 1), (0.0, F, 0, -1)):
        # a fiducial mark: a small triangle on the frame's edge pointing inwards (dx, dy)
        ax, ay = -dy * tick / 2, dx * tick / 2
        s.polyline(
            [at(px + ax, py + ay), at(px - ax, py - ay), at(px + dx * tick, py + dy * tick)],
            C.GIVEN,
            closed=True,
        )
    s.step("The image plane ρ and the photograph in it with its fiducial marks.")
    s.arrow(at(-F, 0.0), at(F + 0.12 * F, 0.0), "x")
    s.arrow(at(0.0, -F), at(0.0, F + 0.12 * F), "y")
    s.point(A, "A")
    s.step("The ordinary image axes x, y: the lines joining the fiducial marks, through A.")
    s.arrow(add(A, mul(-0.8 * F, y1)), tip, "y₁")
    s.arrow(add(A, mul(-0.8 * F, x1)), add(A, mul(0.95 * F, x1)), "x₁")
    s.point(B, "B")
    s.arc(A, ey, y1, 0.55 * r, C.CONSTRUCTION, "θ")
    s.step("The axes x₁, y₁: y₁ along AB, x₁ perpendicular to it; the swing θ between y and y₁.")
    s.point(P1, "P₁", C.RESULT)
    s.segment(A, P1, C.GIVEN, "r")
    f1 = add(A, mul(sol.x1, x1))
    f2 = add(A, mul(sol.y1, y1))
    s.segment(P1, f1, C.CONSTRUCTION)
    s.segment(P1, f2, C.CONSTRUCTION)
    s.step("P₁ with its coordinates x₁, y₁ and r = AP₁ = √(x² + y²).")
    return figure_plate(
        s.steps(),
        proj,
        name="hashish-shebl-fig3",
        sheet=sheet,
        scale=scale,
        title=with_title(title, "The image coordinate systems", f"{HS_SOURCE}, §2.2 and §2.4.ii, Fig. 3"),
    )


def build_hs_fig4(
    values: dict[str, Any], sheet: Sheet | None, scale: Scale | None, title: TitleBlock
) -> Plate:
    """Hashish & Shebl Fig. 4: the cylinder ε about OA and the line OP (§3.1, eqs. 23–25)."""
    sol = _hs_solution(values)
    Z0 = float(values["Z0"])
    O: Vec3 = (0.0, 0.0, Z0)
    P = vec3(values["P"])
    A, P1 = sol.A, sol.P1
    u = mul(-1.0, sol.axis)
    proj = Pictorial.isometric((1, -1, 1)).normalised().named("isometric drawing")
    s = Scene(proj)
    s.cylinder(O, A, sol.r, C.GIVEN, "ε")
    s.step("The right circular cylinder ε of radius r = √(x² + y²) about the camera axis OA.")
    s.segment(add(O, mul(-0.35 * sol.c, u)), add(A, mul(0.3 * sol.c, u)), C.AXIS, hide=False)
    s.segment(O, A, C.AXIS, "c", hide=False)
    s.point(O, "O")
    s.point(A, "A")
    s.step("The camera axis OA; c = OA.")
    s.segment(P, O, C.GIVEN)
    s.segment(O, P1, C.GIVEN)
    s.point(P, "P")
    s.step("The line OP, produced beyond O.")
    s.point(P1, "P₁", C.RESULT)
    s.segment(A, P1, C.GIVEN, "r")
    q = 0.22 * sol.r
    da, dp = unit(sub(O, A)), unit(sub(P1, A))
    s.polyline([add(A, mul(q, da)), add(A, add(mul(q, da), mul(q, dp))), add(A, mul(q, dp))], C.CONSTRUCTION)
    s.step("P₁ = ε ∩ OP beyond O; the right triangle O A P₁: c² = OP₁² − r² (eq. 25).")
    return figure_plate(
        s.steps(),
        proj,
        name="hashish-shebl-fig4",
        sheet=sheet,
        scale=scale,
        title=with_title(title, "The analytical solution: cylinder and line", f"{HS_SOURCE}, §3.1, Fig. 4"),
    )
