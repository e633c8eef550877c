"""Abdel-Messih, §I: an image point carried over to the map through the nets, drafted.

The paper's graphical rectification with the kernel's instruments, on one scratch sheet holding
the image net (about H′, image cm at 10 mm) and the map net (about N, map cm at 10 mm); the nets'
data are those the plates draft (:func:`.nets.map_net_data`: each ellipse's axes drafted by steps
i)–v) and read; :class:`.nets.NetRays`: each map ray drafted from its image ray and read). For
each given image point P′ (placed by its coordinates):

1. its cell: the protractor at H′ reads the angle from y′ to P′, which names the rays θ′ⱼ and
   θ′ⱼ₊₁ either side; the ruler H′P′ meets the circles rᵢ and rᵢ₊₁ about H′ either side of P′
   in Qᵢ and Qᵢ₊₁ (Q₀ = H′ in the innermost cell);
2. the angle fraction: the protractor reads α from ray j to H′P′ and Δ′ between the rays; at H
   it reads Δ between the map rays j and j + 1 and lays off α·Δ/Δ′ from ray j: the ray H T;
3. the radial fraction: H T meets the ellipses of circles i and i + 1 in Eᵢ and Eᵢ₊₁ (E₀ = H);
   on a line through Eᵢ (in a direction chosen freely) the divider lays off |QᵢP′| and
   |QᵢQᵢ₊₁| (A and B); the parallel to B Eᵢ₊₁ through A cuts H T in T (Thales), so that
   |EᵢT| : |EᵢEᵢ₊₁| = |QᵢP′| : |QᵢQᵢ₊₁|;
4. T read with the scale: x across, y along the map's y axis from N, in ground metres.

This module never imports :mod:`.analytic` nor :mod:`.rectify` (a test walks the imports); with
exact drafting it agrees with :meth:`.rectify.Net.to_ground` to 1e-9 (a test).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from constructions.abdel_messih.nets import MapNetData, NetRays, map_net_data
from drafting.errors import UserError
from drafting.geometry import Circle, Ellipse, Line, Point
from drafting.instruments import EXACT, Drafter, GivenValue, Pencil
from drafting.record import record
from drafting.steps import LineClass, Step

C = LineClass
IMAGE, MAP = "image", "map"
MM = 10.0  #: sheet mm per cm, image and map alike, on the scratch sheet
H1_AT = (130.0, 130.0)  #: H′ on the scratch sheet
N_AT = (420.0, 330.0)  #: N on the scratch sheet


@record
class Transferred:
    """One point carried over: its id, the image point given (cm), the map point read (ground m),
    and its cell (ray j, circle i: the inner ray and circle, 0 = H′)."""

    id: str
    x_image: float
    y_image: float
    x_m: float
    y_m: float
    ray: int
    circle: int


@record
class NetSheet:
    """The two nets as drawn on the scratch sheet, ready for transfers."""

    H1: Point
    H: Point
    N: Point
    up1: Point  #: a point on +y′ from H′
    radii: list[float]  #: image circles, increasing
    circles: list[Circle]
    image_rays: list[tuple[float, Point]]  #: (θ′, a point on the ray), θ′ increasing in [0, 360)
    map_rays: list[Point]  #: a point on map ray j
    ellipses: list[Ellipse]  #: the map ellipse of circle i
    yaxis: Line
    down: Line  #: the y axis directed −y: x read as the offset to its left
    ground_m_per_mm: float


def _ellipse_axes(net: MapNetData, corrected: bool) -> list[tuple[float, dict[str, Any]]]:
    """(r′, axes read) per circle that maps to an ellipse: corrected (r′ − K·Δr′) or plain."""
    if corrected or net.table is None:
        return [(r, e) for r, _rc, e in net.ellipses]
    return [(r, e) for (r, _rc, _e), e in zip(net.ellipses, net.plain, strict=True)]


def draw_nets(d: Drafter, values: Mapping[str, Any], corrected: bool = True) -> NetSheet:
    """Step 1: the image net (H′, the circles r′ with the compass, the rays θ′ with the
    protractor) and the map net (N, the y axis, H, the ellipses from their axes, the map rays θ
    at H), from the nets' drafted data."""
    c, h, n = float(values["c"]), float(values["h"]), float(values["n"])
    net = map_net_data(values)
    rays = NetRays(values)
    axes = sorted(_ellipse_axes(net, corrected), key=lambda t: t[0])
    if not axes:
        raise UserError("no circle of the nets maps to an ellipse: add smaller radii")
    H1 = d.place(H1_AT[0], H1_AT[1], IMAGE, "H′", C.GIVEN)
    up1 = H1.moved(0.0, -10.0)
    circles = [d.compass(H1, GivenValue(r * MM, f"{r!r}*10"), C.REFERENCE) for r, _ in axes]
    order = sorted(range(len(rays.image)), key=lambda k: rays.image[k] % 360.0)
    image_rays: list[tuple[float, Point]] = []
    map_dirs: list[float] = []
    reach = max(r for r, _ in axes) * MM
    for k in order:
        t = rays.image[k] % 360.0
        ray = d.lay_off_angle(H1, up1, GivenValue(-t, f"-({t!r})"), C.REFERENCE, reach=reach)
        image_rays.append((t, ray.q))
        map_dirs.append(rays.map[k])
    N = d.place(N_AT[0], N_AT[1], MAP, "N", C.GIVEN)
    yaxis = d.line_through(N, N.moved(0.0, -10.0), C.AXIS, "y")
    down = Line(N, N.moved(0.0, 10.0))
    H = d.lay_off(yaxis, N, GivenValue(net.yH * MM, "yH*10"), "H", C.CONSTRUCTION)  # read off the side view
    ellipses = []
    for _r, e in axes:
        M = d.lay_off(yaxis, N, GivenValue(float(e["yM"]) * MM, "yM*10"))
        A = d.lay_off(yaxis, M, GivenValue(float(e["a"]) * MM, "a*10"))
        xline = d.perpendicular(yaxis, M, draw=False)
        B = d.lay_off(xline, M, GivenValue(float(e["b"]) * MM, "b*10"), sign=_plus_x(xline, M))
        ellipses.append(d.ellipse(M, A, B, C.REFERENCE))
    upH = H.moved(0.0, -10.0)
    far = 3.0 * max(max(float(e["a"]), float(e["b"])) for _, e in axes) * MM
    map_rays = [
        d.lay_off_angle(H, upH, GivenValue(-t, f"-({t!r})"), C.REFERENCE, reach=far).q for t in map_dirs
    ]
    d.step(1, "The nets: image circles r′ and rays θ′ about H′; map ellipses and rays θ about H.")
    return NetSheet(
        H1, H, N, up1, [r for r, _ in axes], circles, image_rays, map_rays, ellipses, yaxis, down,
        h / (n * c) / 100.0 / MM,
    )  # fmt: skip


def _plus_x(xline: Line, M: Point) -> float:
    """The sign that lays off towards +x (to the right of +y on the sheet)."""
    return 1.0 if xline.param(M.moved(10.0, 0.0)) > xline.param(M) else -1.0


def _clockwise(raw: float) -> float:
    """A protractor reading (counter-clockwise as seen) as a clockwise angle in [0, 360)."""
    return (-raw) % 360.0


def transfer_point(d: Drafter, s: NetSheet, pid: str, x: float, y: float) -> Transferred:
    """Steps 2–4 for the image point (x′, y′) cm (see the module docstring)."""
    P = d.place(s.H1.x + x * MM, s.H1.y - y * MM, IMAGE, f"{pid}′", C.GIVEN)
    # -- the cell ----------------------------------------------------------------------------------
    k = s.ground_m_per_mm
    if math.dist((P.x, P.y), (s.H1.x, s.H1.y)) <= 1e-12:  # P′ at H′: its map point is H
        d.mark(s.H, pid, C.RESULT)
        return Transferred(pid, x, y, 0.0, d.read_along(f"y[{pid}]", s.N, s.H, s.yaxis, k, "m"), 0, 0)
    tp = _clockwise(d.read_angle(f"theta_image[{pid}]", s.H1, s.up1, P))
    m = len(s.image_rays)
    j = max((k for k in range(m) if s.image_rays[k][0] <= tp), default=m - 1)
    j1 = (j + 1) % m
    r = math.dist((P.x, P.y), (s.H1.x, s.H1.y)) / MM  # only which circles: the divider does the rest
    if r > s.radii[-1] * (1 + 1e-12):
        raise UserError(
            f"image point {pid} at r′ = {r:.4g} cm lies outside the nets (r′ ≤ {s.radii[-1]:g} cm)"
        )
    i = sum(1 for rr in s.radii if rr <= r)
    i = min(i, len(s.radii) - 1) if r >= s.radii[-1] else i
    # -- the angle fraction ------------------------------------------------------------------------
    Rj, Rj1 = s.image_rays[j][1], s.image_rays[j1][1]
    alpha = d.read_angle(f"alpha[{pid}]", s.H1, Rj, P)
    delta1 = d.read_angle(f"delta_image[{pid}]", s.H1, Rj, Rj1)
    Sj, Sj1 = s.map_rays[j], s.map_rays[j1]
    delta = d.read_angle(f"delta_map[{pid}]", s.H, Sj, Sj1)
    if delta1 > 0 or delta > 0:  # the reading is counter-clockwise: the cell spans more than 180°
        raise UserError(f"image point {pid} lies in a cell wider than 180° of the rays: give more rays")
    turn = alpha * delta / delta1 if delta1 else 0.0
    far = 2.0 * math.dist((Sj.x, Sj.y), (s.H.x, s.H.y))
    HT = d.lay_off_angle(s.H, Sj, turn, C.CONSTRUCTION, reach=far)
    # -- the radial fraction -----------------------------------------------------------------------
    HP = d.ruler(s.H1, P, C.CONSTRUCTION)
    beyond = HP.at(HP.param(s.H1) + 4 * s.radii[-1] * MM)
    Qi = s.H1 if i == 0 else d.intersect(HP, s.circles[i - 1], nearest_to=beyond)
    Qi1 = d.intersect(HP, s.circles[i], nearest_to=beyond)
    ahead = HT.at(HT.param(s.H) + far)
    Ei = s.H if i == 0 else d.intersect(HT, s.ellipses[i - 1], nearest_to=ahead)
    Ei1 = d.intersect(HT, s.ellipses[i], nearest_to=ahead)
    F = d.free(Ei.moved(-8.0, -14.0))  # any direction off the ray
    aux = d.ruler(Ei, F, C.CONSTRUCTION)
    A = d.divider(Qi, P, on=aux, start=Ei)
    B = d.divider(Qi, Qi1, on=aux, start=Ei)
    BE = d.ruler(B, Ei1, C.CONSTRUCTION)
    T = d.intersect(d.parallel(BE, A, C.CONSTRUCTION), HT, label=pid, cls=C.RESULT)
    # -- read ----------------------------------------------------------------------------------------
    gx = d.read_offset(f"x[{pid}]", T, s.down, k, "m")
    gy = d.read_along(f"y[{pid}]", s.N, T, s.yaxis, k, "m")
    return Transferred(pid, x, y, gx, gy, j, i)


def draft_transfer(
    values: Mapping[str, Any],
    points: Sequence[tuple[str, float, float]],
    corrected: bool = True,
    pencil: Pencil = EXACT,
) -> tuple[tuple[Step, ...], list[Transferred]]:
    """Draft the nets and carry each (id, x′ cm, y′ cm) over; the steps and the points read."""
    d = Drafter(pencil)
    s = draw_nets(d, values, corrected)
    out = [transfer_point(d, s, pid, x, y) for pid, x, y in points]
    d.step(2, "Each image point carried over cell by cell: the angle fraction with the protractor, "
           "the radial fraction with the divider (Thales), read with the scale.")  # fmt: skip
    return tuple(d.steps), out
