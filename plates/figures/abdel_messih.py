"""Abdel-Messih's space figures (Figs. 1–2), from the ``abdel-messih`` construction's data.

- Fig. 1: an oblique image over a horizontal terrain π₁ (§II);
- Fig. 2: the circle k′ about H′ and its map, the ellipse k (§III).

The figures keep c, ν, r′ and θ and draw the scene for a flying height h_fig =
:data:`HEIGHT_OVER_C` · c (see :mod:`plates.figures`).
"""

from __future__ import annotations

import math
from typing import Any

from drafting.core.errors import GeometryError, ParamError
from drafting.core.vec3 import Vec3, add, dot, mul, sub
from drafting.pictorial import Ellipse3, Pictorial, Scene
from drafting.sheet import Scale, Sheet, TitleBlock
from drafting.sheet.plate import Plate
from drafting.tools.steps import LineClass
from plates.figures.common import SHADE, SHADE_2, figure_plate, with_title

C = LineClass

#: the flying height drawn, in units of c
HEIGHT_OVER_C = (2.0, 1.3)  #: Figs. 1 and 2 (raised where the picture plane needs it)
#: half the side of the picture's format in units of c (23 cm for c = 20 cm)
FORMAT_OVER_C = 0.575
AM_SOURCE = "Abdel-Messih, Projective nets corrected for radial distortion"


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
        return add(self.O, mul(self.c / dot(d, self.axis), d))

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


def _am_ground(s: Scene, ys: tuple[float, float], xs: tuple[float, float]) -> None:
    """The horizontal terrain π₁ over ``xs`` × ``ys``, shaded."""
    s.face(
        [(xs[0], ys[0], 0.0), (xs[1], ys[0], 0.0), (xs[1], ys[1], 0.0), (xs[0], ys[1], 0.0)],
        C.GIVEN,
        "π₁",
        shade=SHADE,
    )


def _am_picture(s: Scene, f: _AMFrame, half: float) -> None:
    """The patch of the picture plane of half-side ``half`` about H′, shaded a shade darker."""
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
    _am_ground(s, ys, xs)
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
        title=with_title(title, "Oblique image over a horizontal terrain", f"{AM_SOURCE}, §II, Fig. 1"),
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
    _am_ground(s, ys, xs)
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
        title=with_title(title, "The circle k′ and its map, the ellipse k", f"{AM_SOURCE}, §III, Fig. 2"),
        unit_mm=10.0,
        unit="cm",
        notes=(f"Drawn for h = {f.h / c:.3g}·c; r′ = {r:g} cm.",),
    )
