"""Figures: the seed papers' space figures as pictorial drawings, from the constructions' data.

Each builder takes the parameters of a construction (``monge solve NAME``; defaults are the
papers' examples), computes the 3D configuration from the analytic modules (these figures are
illustrations, not constructions) and draws it with :mod:`drafting.pictorial`, hidden lines
dashed. Without ``--sheet`` a builder returns a figure (:class:`~drafting.plate.Figure`: no
title block, cropped, ``--width`` for a book's column); with a sheet, a plate with the figure
fitted to its drawing area, a title block and a note naming the projection.

- ``hashish-shebl-fig1`` (``hashish-shebl-transform``): the frame of reference of §2.1 — O on the
  Z axis, the camera axis OA meeting the terrain plane π in N_a, the horizontal plane π₁ through
  N_a meeting the Z axis in L, the X and Y axes, the image plane ρ with A and B; ν and φ.
- ``hashish-shebl-fig2`` (``hashish-shebl-transform``): π's trace triangle MVT with γ = ∠TVM,
  N_a on MV and the right triangle T L N_a of eq. (5).
- ``hashish-shebl-fig3`` (``hashish-shebl``): the image plane ρ in true shape with the ordinary
  axes x, y (through the fiducial marks), the axes x₁, y₁ (y₁ towards B), A, B, P₁, r and θ.
- ``hashish-shebl-fig4`` (``hashish-shebl``): the analytical solution (§3.1) — the cylinder ε of
  radius r about OA, the line OP produced beyond O to P₁ on ε, the right triangle O A P₁ with
  c = OA and r = AP₁.
- ``abdel-messih-fig1`` (``abdel-messih``): an oblique image over a horizontal terrain π₁ (§II) —
  O, N, H, H′, h = NO, c = OH′, ν, the axes x, y, z and x′, y′, a ground point P with its image P′.
- ``abdel-messih-fig2`` (``abdel-messih``): the circle k′ about H′ and the ellipse k of §III with
  A₁, A₂, M, B and their images A₁′, A₂′, M′, B′, the rays from O and the cone's outline.

Choices (documented here because the papers leave them to the figure):

- **The terrain plane of Figs. 1–2.** The transform solver's default terrain is horizontal
  (a = b = 0), on which π and π₁ coincide and π has no trace triangle. When *both* a and b have
  their solver defaults 0 these figures draw π with ``a = b = 0.5`` (:data:`TERRAIN_AB`): the paper's
  case a, b, k > 0 of eq. (2), T below L. Any other a, b are drawn as given (Fig. 2 needs a ≠ 0,
  b ≠ 0).
- **Views.** Fig. 1: a trimetric from above π and π₁, derived from the camera axis (so it follows
  ν, φ); ρ is drawn as a transparent sheet seen from its image side — for ν = 60° the face of ρ
  towards O looks down at 30° while the default π rises at 35°, and no viewpoint above the terrain
  sees both faces well. Fig. 2: the ISO 5456-3 dimetric, from outside the tetrahedron L M V T, so
  the axes behind π are dashed. Fig. 3: the orthogonal view along the camera axis, ρ in true
  shape (x to the right, y up). Fig. 4: the isometric drawing from the octant (+, −, +), the end
  at ρ in front: OP₁ inside the solid cylinder and the far end circle's back half dashed.
  Abdel-Messih: a trimetric from above the terrain on O's side of the picture plane (an oblique
  view with the principal plane frontal sees the picture plane open only when its receding axis
  falls on the camera axis's image).
- **Abdel-Messih's proportions.** With the paper's c = 20 cm and h = 1 km the picture would be a
  speck near O. The figures keep c, ν, r′ and θ exactly and draw the scene for a flying height
  h_fig = :data:`HEIGHT_OVER_C` · c (raised if the picture plane's patch needs it to stay above the
  terrain): the picture is then at 1 : 1 of the photograph and the terrain at h_fig/h of the
  ground (every relation of §II–III holds at any h). The circle and the ray are the ones the
  ``abdel-messih-axes`` plate draws: the middle radius of ``radii`` (its distortion applied as
  there, r′ − exaggerate·Δr′) and the ray of ``rays`` nearest 45°.
- **Sizes and lettering.** A figure's natural size is the largest scale 1 : N (N of
  :data:`NATURAL_STEPS` × 10ᵏ) at which it fits a 150 × 200 mm type area, or ``--scale``;
  ``--width`` scales it to a column. Labels are 2.5 mm (ISO 3098's smallest height: a book's
  figure is small), 3.5 mm on a sheet.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from drafting.errors import GeometryError, ParamError
from drafting.pictorial import (
    Ellipse3,
    Pictorial,
    Scene,
    Vec3,
    add,
    cross,
    extent,
    mul,
    norm,
    sub,
    transform_steps,
    unit,
)
from drafting.plate import Figure, Plate
from drafting.sheet import Scale, Sheet, TitleBlock, choose_scale, drawing_area
from drafting.steps import LineClass, Step

C = LineClass

#: a, b of the terrain plane π drawn when the transform solver's a = b = 0 (see the module docstring)
TERRAIN_AB = (0.5, 0.5)
#: Abdel-Messih figures: the flying height drawn, in units of c
HEIGHT_OVER_C = (2.0, 1.3)  #: Figs. 1 and 2 (raised where the picture plane needs it)
#: half the side of the picture's format in units of c (23 cm for c = 20 cm)
FORMAT_OVER_C = 0.575
#: the type area (mm) a figure's natural size fits
TYPE_AREA = (150.0, 200.0)
#: room (mm) kept around a figure on a sheet for its labels
SHEET_LABEL_ROOM = 15.0
SHADE = "#ececec"  #: light grey of the shaded planes
SHADE_2 = "#e2e2e2"  #: a second plane, a shade darker
LABEL_H = 2.5  #: a figure's lettering (ISO 3098's smallest height: a book's figure is small)
SHEET_LABEL_H = 3.5  #: on a sheet, as the plates
PLACEHOLDER = Sheet("A4", "portrait")  #: a figure's plate carries a sheet it does not draw

HS_SOURCE = "Hashish & Shebl (1989), Alexandria Eng. J."
AM_SOURCE = "Abdel-Messih, Projective nets corrected for radial distortion"


# --- assembling a figure ----------------------------------------------------------------------


def _ratio(scale: Scale) -> float:
    """The N of a scale 1 : N (model mm per sheet mm), as --scale and choose_scale give it."""
    return scale.model_per_mm


def figure_plate(
    steps: tuple[Step, ...],
    proj: Pictorial,
    *,
    name: str,
    sheet: Sheet | None,
    scale: Scale | None,
    title: TitleBlock,
    unit_mm: float = 1.0,
    unit: str = "",
    notes: Sequence[str] = (),
) -> Plate:
    """The plate of a figure whose ``steps`` are drawn at 1 model unit = 1 sheet unit.

    ``unit_mm``: sheet mm of one model unit at 1 : 1 (1 for the unit-less lengths of Hashish &
    Shebl, 10 for Abdel-Messih's cm). Without a sheet: a :class:`~drafting.plate.Figure` at
    ``scale`` or its natural scale. With a sheet: fitted to its drawing area, centred.
    """
    x0, y0, x1, y1 = extent(steps)
    w, h = (x1 - x0) * unit_mm, (y1 - y0) * unit_mm
    if sheet is None:
        room = TYPE_AREA
    else:
        area = drawing_area(sheet)
        room = (area.w - 2 * SHEET_LABEL_ROOM, area.h - 2 * SHEET_LABEL_ROOM)
    s = (
        scale
        if scale is not None
        else (choose_scale(w, h, *room) if sheet is not None else natural_scale(w, h))
    )
    k = unit_mm / _ratio(s)  # sheet mm per model unit
    plate_scale = Scale(_ratio(s) / unit_mm, s.text)
    if sheet is None:
        return Plate(
            sheet=PLACEHOLDER,
            title_block=title,
            scale=plate_scale,
            steps=transform_steps(steps, k),
            label_height=LABEL_H,
            name=name,
            figure=Figure(projection=proj.describe()),
        )
    area = drawing_area(sheet)
    dx = area.x + area.w / 2 - k * (x0 + x1) / 2
    dy = area.y + area.h / 2 - k * (y0 + y1) / 2
    from drafting.sheet import default_scale_bar

    text = [f"Pictorial: {proj.describe()}.", *notes]
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=plate_scale,
        steps=transform_steps(steps, k, dx, dy),
        notes=tuple(text),
        notes_at=(area.x + 2.0, area.y + 4.0),
        scale_bar=default_scale_bar(sheet, plate_scale, unit=unit),
        label_height=SHEET_LABEL_H,
        name=name,
    )


#: the steps of a figure's natural scale 1 : N, N = step × 10^k (ISO 5455's 1, 2, 5 and between)
NATURAL_STEPS = (1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0)


def natural_scale(w_mm: float, h_mm: float, room: tuple[float, float] = TYPE_AREA) -> Scale:
    """The largest scale 1 : N (N of :data:`NATURAL_STEPS`) at which w × h mm at 1 : 1 fit ``room``."""
    need = max(w_mm / room[0], h_mm / room[1], 1e-9)
    k = math.floor(math.log10(need)) - 1
    while True:
        for m in NATURAL_STEPS:
            n = m * 10.0**k
            if n >= need * (1 - 1e-12):
                text = f"{n:.6g}"
                return Scale(n, f"1:{text}") if n >= 1 else Scale(n, f"{1 / n:.6g}:1")
        k += 1


def _title(title: TitleBlock, text: str, source: str) -> TitleBlock:
    """The catalogue's title block, filled where the catalogue left it empty."""
    from dataclasses import replace

    return replace(title, title=title.title or text, source=title.source or source)


# --- Hashish & Shebl ------------------------------------------------------------------------------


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
        title=_title(title, "The frame of reference", f"{HS_SOURCE}, §2.1, Fig. 1"),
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
        title=_title(title, "The trace triangle of the terrain plane", f"{HS_SOURCE}, §2.3, Fig. 2"),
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
        return (d[0] * ex[0] + d[1] * ex[1] + d[2] * ex[2], d[0] * ey[0] + d[1] * ey[1] + d[2] * ey[2])

    r = sol.r
    (xb, yb), (xp, yp) = coords(B), coords(P1)
    F = 1.3 * max(r, abs(xp), abs(yp))  # the photograph's half-format: P₁ on it, A at its centre
    m = 0.2 * F
    xlo, xhi = min(-F, xb) - m, max(F, xb) + m
    ylo, yhi = -F - m, max(F, yb) + m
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
    AB = norm(sub(B, A))
    s.arrow(add(A, mul(-0.8 * F, y1)), add(A, mul(AB + 0.12 * F, y1)), "y₁")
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
        title=_title(title, "The image coordinate systems", f"{HS_SOURCE}, §2.2 and §2.4.ii, Fig. 3"),
    )


def build_hs_fig4(
    values: dict[str, Any], sheet: Sheet | None, scale: Scale | None, title: TitleBlock
) -> Plate:
    """Hashish & Shebl Fig. 4: the cylinder ε about OA and the line OP (§3.1, eqs. 23–25)."""
    sol = _hs_solution(values)
    Z0 = float(values["Z0"])
    O: Vec3 = (0.0, 0.0, Z0)
    P: Vec3 = tuple(float(v) for v in values["P"])  # type: ignore[assignment]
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
        title=_title(title, "The analytical solution: cylinder and line", f"{HS_SOURCE}, §3.1, Fig. 4"),
    )


# --- Abdel-Messih -------------------------------------------------------------------------------------


def _am_given(values: dict[str, Any]) -> tuple[float, float, float, float]:
    """(c, ν, r′ − Δr′, θ): the circle and the ray of the ``abdel-messih-axes`` plate — the middle
    one of ``radii`` (Δr′ from the distortion table times ``exaggerate``) and the ray of ``rays``
    nearest 45°."""
    radii = [float(r) for r in values["radii"]]
    r = radii[len(radii) // 2]
    dr = 0.0
    if values.get("distortion") is not None:
        from constructions.abdel_messih import distortion

        dr = float(values.get("exaggerate", 1.0)) * distortion.load(values["distortion"])(r)
    rays = [float(t) for t in values["rays"]]
    theta = min(rays, key=lambda t: abs(t - 45.0))
    return float(values["c"]), float(values["nu"]), r - dr, theta


class _AMFrame:
    """O, N, H, H′ and the picture's axes (§II) for a flying height h_fig = ``height`` · c, or
    higher if the picture plane's patch of half-side ``half`` needs it to stay above the terrain."""

    def __init__(self, c: float, nu: float, height: float, half: float) -> None:
        from constructions.abdel_messih import analytic as an

        self.c, self.nu = c, nu
        n = math.radians(nu)
        # high enough that the picture's format stays clear above the terrain, for any ν
        self.h = max(height * c, 1.1 * (c * math.cos(n) + half * math.sin(n)))
        self.half = half
        pf = an.PictureFrame.of(c, self.h, math.radians(nu))
        self.O: Vec3 = pf.O
        self.N: Vec3 = (0.0, 0.0, 0.0)
        self.Hp: Vec3 = pf.H_image
        self.axis: Vec3 = pf.axis
        self.xp: Vec3 = pf.x_image
        self.yp: Vec3 = pf.y_image
        self.H: Vec3 = (0.0, self.h * math.tan(math.radians(nu)), 0.0)

    def image(self, X: Vec3) -> Vec3:
        """The central projection of ground point X on the picture plane (the ray OX cut by it)."""
        d = sub(X, self.O)
        return add(self.O, mul(self.c / (d[0] * self.axis[0] + d[1] * self.axis[1] + d[2] * self.axis[2]), d))

    def ground(self, Xp: Vec3) -> Vec3:
        """The ground point whose image is Xp: the ray O Xp produced to z = 0."""
        d = sub(Xp, self.O)
        if d[2] >= 0:
            raise GeometryError(f"the image point {Xp} has no ground point: its ray from O does not descend")
        return add(self.O, mul(-self.O[2] / d[2], d))

    def picture(self, x: float, y: float) -> Vec3:
        return add(self.Hp, add(mul(x, self.xp), mul(y, self.yp)))


def _am_proj() -> Pictorial:
    """A trimetric view from above the terrain, on O's side of the picture plane, y to the right.

    An oblique view with the principal plane (y, z) frontal sees the picture plane (normal
    (0, sin ν, −cos ν)) open only when its receding axis is drawn near the camera axis's image —
    on it for one ν — so these figures use an orthogonal axonometry: viewing direction d with
    d·(0, −sin ν, cos ν) > 0 (O's side), d_z > 0, and d·ŷ′ ≠ 0 (x′ and the camera axis apart).
    """
    return Pictorial.trimetric((0.7, -0.25, 0.65)).normalised()


def _am_ground(s: Scene, f: _AMFrame, ys: tuple[float, float], xs: tuple[float, float]) -> None:
    s.face(
        [(xs[0], ys[0], 0.0), (xs[1], ys[0], 0.0), (xs[1], ys[1], 0.0), (xs[0], ys[1], 0.0)],
        C.GIVEN,
        "π₁",
        shade=SHADE,
    )


def _am_picture(s: Scene, f: _AMFrame, half: float) -> None:
    corners = [f.picture(sx * half, sy * half) for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    s.face(corners, C.GIVEN, None, shade=SHADE_2)


def build_am_fig1(
    values: dict[str, Any], sheet: Sheet | None, scale: Scale | None, title: TitleBlock
) -> Plate:
    """Abdel-Messih Fig. 1: an oblique image over a horizontal terrain π₁ (§II, eqs. 1–5)."""
    from constructions.abdel_messih import analytic as an

    c, nu, r, theta = _am_given(values)
    f = _AMFrame(c, nu, HEIGHT_OVER_C[0], max(0.35 * c, 1.4 * r))
    tp = an.eq5_image_angle(math.radians(theta), math.radians(nu))
    Pp = f.picture(r * math.sin(tp), r * math.cos(tp))
    P = f.ground(Pp)
    proj = _am_proj()
    s = Scene(proj)
    half = f.half  # a patch of the picture plane about H′
    ys = (-0.15 * f.h, max(P[1], f.H[1]) + 0.15 * f.h)
    xs = (-0.2 * f.h, max(P[0], 0.0) + 0.12 * f.h)
    _am_ground(s, f, ys, xs)
    s.arrow(f.N, (0.0, ys[1] + 0.15 * f.h, 0.0), "y")
    s.arrow(f.N, (xs[1] + 0.12 * f.h, 0.0, 0.0), "x")
    s.point(f.N, "N")
    s.point(f.H, "H")
    s.step("The horizontal terrain π₁ with the ground axes: N the nadir, y in the principal plane.")
    s.arrow((0.0, 0.0, 0.0), (0.0, 0.0, f.h + 0.3 * f.h), "z", hide=True)
    s.segment(f.N, f.O, C.GIVEN, "h")
    s.point(f.O, "O")
    s.segment(f.O, f.Hp, C.GIVEN, "c")
    s.segment(f.Hp, f.H, C.AXIS, hide=False)
    s.arc(f.O, (0.0, 0.0, -1.0), f.axis, 0.3 * c, C.CONSTRUCTION, "ν")
    s.step("O at the flying height h = NO; the camera axis OH′ (c = OH′) at the nadir distance ν.")
    _am_picture(s, f, half)
    s.arrow(f.picture(0.0, -half * 0.9), f.picture(0.0, half * 1.6), "y′")
    s.arrow(f.picture(-half * 0.9, 0.0), f.picture(half * 1.7, 0.0), "x′")
    s.point(f.Hp, "H′")
    s.step("The picture plane normal to the camera axis through the principal point H′: x′, y′.")
    s.segment(f.O, P, C.CONSTRUCTION)
    s.point(P, "P")
    s.point(Pp, "P′", C.RESULT)
    s.step("A terrain point P (x, y) and its image P′ (x′, y′) on the ray OP (eqs. 1–4).")
    return figure_plate(
        s.steps(),
        proj,
        name="abdel-messih-fig1",
        sheet=sheet,
        scale=scale,
        title=_title(title, "Oblique image over a horizontal terrain", f"{AM_SOURCE}, §II, Fig. 1"),
        unit_mm=10.0,
        unit="cm",
        notes=(f"Drawn for h = {f.h / c:.3g}·c: the picture as the photograph, the terrain at h/h_true.",),
    )


def build_am_fig2(
    values: dict[str, Any], sheet: Sheet | None, scale: Scale | None, title: TitleBlock
) -> Plate:
    """Abdel-Messih Fig. 2: the circle k′ and the ellipse k with their axes' ends (§III, i)–v))."""
    from constructions.abdel_messih import analytic as an

    c, nu, r, _theta = _am_given(values)
    f = _AMFrame(c, nu, HEIGHT_OVER_C[1], min(1.75 * r, FORMAT_OVER_C * c))
    e = an.axes_ground(c, f.h, math.radians(nu), r)
    if (
        e.conic != "ellipse"
        or e.yA2 is None
        or e.yM is None
        or e.yM_image is None
        or e.xB_image is None
        or e.b is None
    ):
        raise ParamError(
            "radii",
            values["radii"],
            f"the circle r′ = {r:g} cm maps to a {e.conic}, not an ellipse: choose r′ < c·cot ν "
            f"= {c / math.tan(math.radians(nu)):g} cm",
        )
    A1: Vec3 = (0.0, e.yA1, 0.0)
    A2: Vec3 = (0.0, e.yA2, 0.0)
    M: Vec3 = (0.0, e.yM, 0.0)
    B: Vec3 = (e.b, e.yM, 0.0)
    A1p, A2p = f.picture(0.0, -r), f.picture(0.0, r)
    Mp = f.picture(0.0, e.yM_image)
    Bp = f.picture(e.xB_image, e.yM_image)
    proj = _am_proj()
    s = Scene(proj)
    # the picture first: its crowded labels are placed before the ground's, which have room
    half = f.half
    _am_picture(s, f, half)
    chord = math.sqrt(max(r * r - e.yM_image**2, 0.0))
    s.point(f.Hp, "H′")
    for X, lab in ((Mp, "M′"), (Bp, "B′"), (A1p, "A₁′"), (A2p, "A₂′")):
        s.point(X, lab, C.GIVEN)
    s.point(f.O, "O")
    s.arrow(f.picture(0.0, -0.9 * half), f.picture(0.0, 1.3 * half), "y′")
    kp = Ellipse3.circle(f.Hp, f.axis, r, first=f.xp)
    s.ellipse(kp, C.GIVEN, "k′")
    s.segment(f.picture(-chord, e.yM_image), Bp, C.CONSTRUCTION)
    s.step(
        "The picture plane with the circle k′ about H′ (radius r′) and A₁′, A₂′, M′, B′ on the y′ axis and k′."
    )
    ys = (min(0.0, e.yA1 - 0.3 * f.h), e.yA2 + 0.2 * f.h)
    xs = (-(e.b + 0.25 * f.h), e.b + 0.3 * f.h)
    _am_ground(s, f, ys, xs)
    s.arrow((0.0, ys[0] + 0.1 * f.h, 0.0), (0.0, ys[1] + 0.12 * f.h, 0.0), "y")
    k = Ellipse3(M, (0.0, (e.yA2 - e.yA1) / 2, 0.0), (e.b, 0.0, 0.0))
    s.ellipse(k, C.GIVEN, "k")
    s.segment((-e.b, e.yM, 0.0), B, C.CONSTRUCTION)
    for X, lab in ((A1, "A₁"), (A2, "A₂"), (M, "M"), (B, "B")):
        s.point(X, lab, C.RESULT)
    s.point(f.H, "H")
    s.step(
        "The ellipse k in π₁: its major axis A₁A₂ on the y axis, its centre M, B an end of its minor axis."
    )
    # the cone's outline generators, drawn from k′ on (from O they would crowd k′'s points)
    for _V, Q in s.outline(f.O, k):
        s.segment(f.image(Q), Q, C.CONSTRUCTION)
    for X in (A1, A2, M, B):
        s.segment(f.O, X, C.CONSTRUCTION)
    s.step("The cone of revolution from O over k′ cuts π₁ in k; the rays OA₁, OA₂, OM, OB.")
    return figure_plate(
        s.steps(),
        proj,
        name="abdel-messih-fig2",
        sheet=sheet,
        scale=scale,
        title=_title(title, "The circle k′ and its map, the ellipse k", f"{AM_SOURCE}, §III, Fig. 2"),
        unit_mm=10.0,
        unit="cm",
        notes=(f"Drawn for h = {f.h / c:.3g}·c; r′ = {r:g} cm.",),
    )
