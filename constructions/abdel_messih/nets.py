"""Abdel-Messih's projective nets, drafted: the image net about H′ and the map net about H (§III).

The paper chooses the net in the image — "a net of rays through H′ and concentric circles about
H′" — and maps it: each ray through the side view (eq. 5), each circle as the ellipse whose axes
steps i)–v) give (:mod:`.construction`). This module drafts both nets with the
:class:`~drafting.tools.instruments.Drafter` on a sheet position the plate chooses:

- :class:`NetRays`: the pencil of rays, θ′ (image) and θ (map) per ray, one side given and the
  other drafted and read (:func:`.construction.ray_pencil` says which);
- :func:`draft_image_net`: the 23 × 23 cm frame, H′, the axes, the circles r′ and the rays;
- :func:`map_net_data` and :func:`draft_map_net`: the footprint of the frame, the ellipses (each
  placed from the axes drafted for it, clipped to the footprint), the arcs of the circles whose
  map is not an ellipse, and the rays through H.

Lengths on the scratch sheets are read in cm; the plate gives the sheet mm per cm (``mm``). The
layout — the sheet, the scale, the tables and the notes — is the plate's (:mod:`plates.abdel_messih`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from functools import cached_property
from typing import Any

from constructions.abdel_messih import construction as cn
from constructions.abdel_messih import distortion as dist
from constructions.abdel_messih import scratch as sc
from drafting.core.clipping import clip_circle, clip_ellipse, polygon_edges, ray_exit
from drafting.core.geometry import Ellipse, Line, Point, Polyline, intersect_line_ellipse
from drafting.core.geometry import distance as g_distance
from drafting.core.record import record
from drafting.sheet import Rect
from drafting.tools.instruments import READINGS, Drafter
from drafting.tools.steps import LineClass

C = LineClass
#: the photograph format (cm): a 23 × 23 cm aerial photograph
FORMAT = 23.0
IMAGE = "image"
MAP = "map"
TICK = 6.0  #: mm: the index tick beyond a net's boundary that carries a ray's label
NET_LABEL_H = 2.5  #: lettering height (mm) of the nets' labels
#: above this many rays a net leaves no room to letter its circles or ellipses inside it
DENSE_RAYS = 72


def read_deg(v: float) -> str:
    """An angle read, to 0.1° (−0.0 printed as 0.0)."""
    return f"{0.0 if abs(v) < 0.05 else v:.1f}°".replace("-", "−")


def given_deg(v: float) -> str:
    """A given angle, as given."""
    return f"{v:g}°".replace("-", "−")


class NetRays:
    """The nets' rays: θ′ (image) and θ (map) per ray, one of them given, the other drafted on a
    scratch sheet and read when it is first asked for (:func:`cn.ray_pencil` says which is given)."""

    def __init__(self, values: Mapping[str, Any]) -> None:
        self._cnn = float(values["c"]), float(values["nu"]), float(values["n"])
        given = cn.ray_pencil(values)
        self.given = given.given  #: "image" (θ′ given) or "map" (θ given)
        self._angles = list(given.angles)

    @cached_property
    def image(self) -> list[float]:
        """θ′ per ray (degrees): given, or drafted from θ and read (:func:`sc.image_angles`)."""
        return self._angles if self.given == "image" else sc.image_angles(*self._cnn, self._angles)

    @cached_property
    def map(self) -> list[float]:
        """θ per ray (degrees): given, or drafted from θ′ and read (:func:`sc.map_angles`)."""
        return self._angles if self.given == "map" else sc.map_angles(*self._cnn, self._angles)

    def image_labels(self) -> list[str]:
        """The rays' labels in the image: θ′ as given, or as read to 0.1°."""
        return [(given_deg if self.given == "image" else read_deg)(t) for t in self.image]

    def map_labels(self) -> list[str]:
        """The rays' labels in the map: θ as given, or as read to 0.1°."""
        return [(given_deg if self.given == "map" else read_deg)(t) for t in self.map]


# --- rays and labels, shared by the two nets -------------------------------------------------------


def draw_rays(
    d: Drafter, rays: Sequence[tuple[Point, Point, str | None]], cls: LineClass, crowd: float = 1.25
) -> int:
    """Draw the rays of a net, each from its start to its boundary point; a ray to be lettered
    gets a short index tick beyond the boundary with the label beside it, clear of the net.

    Where the boundary points crowd (at a narrow edge), a label is lettered only if its tick is
    at least ``crowd`` label widths from every tick lettered before (in the rays' order), so that
    no label is pushed out of its place. Returns how many labels were left out that way.
    """
    from drafting.sheet import lettering

    kept: list[Point] = []
    skipped = 0
    for start, end, label in rays:
        d.segment(start, end, cls)
        if label is None:
            continue
        ray = Line(start, end)
        t = ray.param(end)
        tip = ray.at(t + 0.5 + TICK)
        room = crowd * lettering.measure(label, NET_LABEL_H)[0]
        if any(g_distance(tip, k) < room for k in kept):
            skipped += 1
            continue
        kept.append(tip)
        d.segment(ray.at(t + 0.5), tip, cls, label)
    return skipped


def ray_direction(vertex: Point, up: Point, theta: float) -> Point:
    """A point on the ray from ``vertex`` at ``theta`` degrees clockwise (as seen) from vertex → up,
    set with the protractor on a scratch sheet (the plate draws only the ray itself)."""
    return Drafter(READINGS).lay_off_angle(vertex, up, -theta).q


def ray_labels(thetas: Sequence[float]) -> set[int]:
    """Which rays get their angle lettered: all up to 36 of them, else every k-th."""
    k = max(1, math.ceil(len(thetas) / 36))
    return set(range(0, len(thetas), k))


def radius_labels(radii: Sequence[float], rays: int) -> set[int]:
    """Which circles (ellipses) get their r′ lettered: up to 12 of them, none in a dense net."""
    if rays > DENSE_RAYS:
        return set()
    k = max(1, math.ceil(len(radii) / 12))
    return set(range(0, len(radii), k))


# --- the image net ---------------------------------------------------------------------------------


@record
class ImageNet:
    """The image net as drafted: where its frame lies on the sheet, and what could not be shown."""

    H1: Point  #: the principal point H′
    frame: Rect  #: the photograph frame on the sheet
    crowded: int  #: rays left unlettered where they crowd (:func:`draw_rays`)
    outside: tuple[float, ...]  #: radii r′ (cm) whose circles lie outside the frame


def frame_half(mm: float) -> float:
    """Half the photograph frame's side on the sheet (mm), at ``mm`` sheet mm per image cm."""
    return FORMAT / 2 * mm


def draft_image_net(
    d: Drafter,
    centre: tuple[float, float],
    mm: float,
    radii: Sequence[float],
    rays: NetRays,
    overlay: bool = False,
) -> ImageNet:
    """Steps 1–3 of the image net about H′ at ``centre`` (sheet mm), ``mm`` sheet mm per image cm.

    1. the 23 × 23 cm frame, H′, the axes x′ and y′ (and, for the ``overlay`` on film, corner
       marks for trimming outside the frame);
    2. the circles r′ about H′ with the compass, cut at the frame;
    3. the rays through H′ at θ′ from y′ with the protractor, from the innermost circle to the
       frame (θ′ given, or drafted from the given map ray θ and read: :class:`NetRays`).
    """
    net_cls = C.REFERENCE  # a net is drawn in thin lines (ISO 128: grid lines)
    cx, cy = centre
    half = frame_half(mm)
    frame_rect = Rect(cx - half, cy - half, 2 * half, 2 * half)
    images = rays.image
    ray_text = rays.image_labels()

    # -- step 1: the frame, H′, x′ and y′ ----------------------------------------------------------
    H1 = d.place(cx, cy, IMAGE, "H′", C.GIVEN)
    corners = [
        d.place(frame_rect.x, frame_rect.y, IMAGE, None, C.CONSTRUCTION),
        d.place(frame_rect.right, frame_rect.y, IMAGE, None, C.CONSTRUCTION),
        d.place(frame_rect.right, frame_rect.bottom, IMAGE, None, C.CONSTRUCTION),
        d.place(frame_rect.x, frame_rect.bottom, IMAGE, None, C.CONSTRUCTION),
    ]
    d.draw(Polyline(tuple(corners), closed=True), C.GIVEN)
    edges = polygon_edges(corners)
    up = H1.moved(0.0, -10.0)
    right = H1.moved(10.0, 0.0)
    d.segment(ray_exit(H1, H1.moved(0, 10), edges), ray_exit(H1, up, edges), C.AXIS, "y′")
    d.segment(ray_exit(H1, H1.moved(-10, 0), edges), ray_exit(H1, right, edges), C.AXIS, "x′")
    if overlay:
        _trim_marks(d, corners)
    d.step(
        1,
        f"The photograph: its {FORMAT:g} × {FORMAT:g} cm frame, the principal point H′, the axes x′ and y′.",
    )

    # -- step 2: the circles --------------------------------------------------------------------------
    lab_r = radius_labels(radii, len(images))
    outside: list[float] = []
    for i, r in enumerate(radii):
        pieces = clip_circle(H1, r * mm, frame_rect)
        for j, piece in enumerate(pieces):
            d.draw(piece, net_cls, f"{r:g}" if i in lab_r and j == 0 else None)
        if not pieces:
            outside.append(r)
            d.note(f"circle r′ = {r:g} cm lies outside the frame: not drawn")
    d.step(2, "The circles k′ of radii r′ about H′, with the compass (labelled with r′ in cm).")

    # -- step 3: the rays ---------------------------------------------------------------------------------
    lab_t = ray_labels(images)
    inner = min(radii) * mm  # the rays start on the innermost circle: H′ stays clear
    drawn: list[tuple[Point, Point, str | None]] = []
    for i, tp in enumerate(images):
        toward = ray_direction(H1, up, tp)
        end = ray_exit(H1, toward, edges)
        start = Line(H1, toward).at(inner) if inner < g_distance(H1, end) else H1
        drawn.append((start, end, ray_text[i] if i in lab_t else None))
    crowded = draw_rays(d, drawn, net_cls)
    if rays.given == "image":
        text = (
            "The rays through H′ at the given angles θ′ from y′, with the protractor (labelled with θ′); "
            "the map angle θ of each is drafted through the side view (eq. 5) and read (table)."
        )
    else:
        text = (
            "The rays through H′: for each map ray θ its image angle θ′, drafted through the side view "
            "(eq. 5) and read with the protractor, laid off at H′ from y′ (labelled with θ′)."
        )
    d.step(3, text)
    return ImageNet(H1, frame_rect, crowded, tuple(outside))


def _trim_marks(d: Drafter, corners: list[Point], length: float = 8.0, gap: float = 3.0) -> None:
    """Corner marks outside the photograph frame, along its edges: where the film is trimmed."""
    for k, p in enumerate(corners):
        sx = -1.0 if k in (0, 3) else 1.0
        sy = -1.0 if k in (0, 1) else 1.0
        d.segment(p.moved(sx * gap, 0.0), p.moved(sx * (gap + length), 0.0), C.REFERENCE)
        d.segment(p.moved(0.0, sy * gap), p.moved(0.0, sy * (gap + length)), C.REFERENCE)


# --- the map net: its data, drafted on scratch sheets -----------------------------------------------


def distortion_table(values: Mapping[str, Any]) -> dist.DistortionTable | None:
    """The calibration table named by ``distortion``, if any."""
    name = values.get("distortion")
    return None if name is None else dist.load(name)


@record
class MapNetData:
    """The map net's data, in map cm, every length drafted and read on a scratch sheet."""

    yH: float
    footprint: list[tuple[float, float]]  #: the photograph frame's corners mapped
    cut: float | None  #: y′ at which the frame was cut short of the horizon, if it was
    ellipses: list[tuple[float, float, dict[str, Any]]]  #: (r′, r′ − KΔr′, axes read)
    plain: list[dict[str, Any]]  #: the uncorrected axes (distortion given), else empty
    arcs: list[tuple[float, str, list[list[tuple[float, float]]]]]  #: (r′, conic, map polylines)
    table: dist.DistortionTable | None  #: the distortion table, if one is given

    def extent(self) -> tuple[float, float, float, float]:
        """(x0, x1, y0, y1), map cm: the photograph frame's footprint, N and H; every ellipse
        and arc is clipped to the footprint."""
        xs = [0.0] + [p[0] for p in self.footprint]
        ys = [0.0, self.yH] + [p[1] for p in self.footprint]
        return min(xs), max(xs), min(ys), max(ys)


def frame_cut(c: float, nu: float) -> float | None:
    """y′ at which the photograph is cut before its horizon (y′ = c·cot ν), or None if it is not."""
    horizon = c / math.tan(math.radians(nu))
    limit = 0.75 * horizon
    return limit if limit < FORMAT / 2 else None


def map_net_data(values: Mapping[str, Any]) -> MapNetData:
    """H, the footprint and the axes of every ellipse (r′ − K·Δr′ with a distortion table, and
    r′ uncorrected beside them), each drafted on a scratch sheet (:func:`cn.axes`) and read."""
    c, nu, n = float(values["c"]), float(values["nu"]), float(values["n"])
    table = distortion_table(values)
    k = float(values.get("exaggerate", 1.0))
    yH = cn.principal_point(c, nu, n)
    half = FORMAT / 2
    cut = frame_cut(c, nu)
    top = half if cut is None else cut
    corners = sc.map_points(c, nu, n, [(-half, -half), (half, -half), (half, top), (-half, top)])
    footprint = [p for p in corners if p is not None]
    ellipses: list[tuple[float, float, dict[str, Any]]] = []
    plain: list[dict[str, Any]] = []
    arcs: list[tuple[float, str, list[list[tuple[float, float]]]]] = []
    for r in values["radii"]:
        dr = 0.0 if table is None else k * table(r)  # Δr′(r′) × K: given data, from the table
        res = cn.axes(cn.Given(c, nu, n, r, dr))
        if res["conic"] == "ellipse":
            ellipses.append((r, r - dr, res))
            if table is not None:
                plain.append(cn.axes(cn.Given(c, nu, n, r)))
        else:
            arcs.append((r, str(res["conic"]), conic_arc(c, nu, n, r - dr, top)))
    return MapNetData(yH, footprint, cut, ellipses, plain, arcs, table)


def conic_arc(c: float, nu: float, n: float, r: float, top: float) -> list[list[tuple[float, float]]]:
    """The map of the circle r′ where it is not an ellipse: points of the circle within the
    photograph frame (cut at y′ = ``top``), each mapped by the drafting of :func:`sc.map_points`,
    in runs."""
    m = 240
    pts = [(r * math.sin(2 * math.pi * i / m), -r * math.cos(2 * math.pi * i / m)) for i in range(m + 1)]
    keep = [(x, y) if abs(x) <= FORMAT / 2 and -FORMAT / 2 <= y <= top else None for x, y in pts]
    mapped = sc.map_points(c, nu, n, [p for p in keep if p is not None])
    it = iter(mapped)
    runs: list[list[tuple[float, float]]] = [[]]
    for p in keep:
        q = next(it) if p is not None else None
        if q is None:
            if runs[-1]:
                runs.append([])
            continue
        runs[-1].append(q)
    return [run for run in runs if len(run) >= 2]


# --- the map net, drafted ------------------------------------------------------------------------------


@record
class MapNet:
    """The map net as drafted: N on the sheet, and what could not be shown."""

    N: Point  #: the nadir N, the map's origin
    crowded: int  #: rays left unlettered where they crowd (:func:`draw_rays`)
    outside: tuple[float, ...]  #: radii r′ (cm) whose ellipses lie outside the footprint


def draft_map_net(
    d: Drafter, origin: tuple[float, float], mm: float, net: MapNetData, rays: NetRays
) -> MapNet:
    """Steps 1–3 of the map net with N at ``origin`` (sheet mm), ``mm`` sheet mm per map cm.

    1. N, the axes x and y, H (read off the side view) and the footprint of the photograph frame;
    2. the rays through H at θ from y, to the footprint (θ drafted from the given image ray θ′
       and read, or given: :class:`NetRays`), from the innermost ellipse if its circle lies in
       the frame;
    3. the ellipses, each from its axes as read (laid off along the y axis with the scale);
       with a distortion table the uncorrected ones dashed; the arcs of the circles whose map
       is not an ellipse.
    """
    x0, x1, _y0, y1 = net.extent()
    thetas = rays.map
    ray_text = rays.map_labels()

    def plot(x: float, y: float) -> Point:
        """A map point from its coordinates read on a scratch sheet: y up the y axis, x across,
        with the scale laid along the axis (which transfers lengths and draws nothing)."""
        foot = d.lay_off(scale_y, N0, y * mm)
        return d.lay_off(Line(foot, foot.moved(10.0, 0.0)), foot, x * mm)

    # -- step 1: N, the axes, H and the photograph's footprint ----------------------------------------
    N0 = d.place(origin[0], origin[1], MAP, "N", C.GIVEN)
    yaxis = d.line_through(N0, N0.moved(0.0, -10.0), C.AXIS, "y")
    scale_y = Line(N0, N0.moved(0.0, -1.0))  # the scale's edge along the y axis, not a drawn line
    xaxis = d.line_through(N0, N0.moved(10.0, 0.0), C.AXIS, "x")
    H = d.mark(plot(0.0, net.yH), "H", C.RESULT)
    d.extend(yaxis, plot(0.0, y1))
    d.extend(xaxis, plot(x0, 0.0))
    d.extend(xaxis, plot(x1, 0.0))
    corners = [plot(x, y) for x, y in net.footprint]
    d.draw(Polyline(tuple(corners), closed=True), C.REFERENCE, "photograph frame")
    d.step(1, "The map: the nadir N, the axes x and y, H (read off the side view), and the photograph "
           "frame's footprint (its corners mapped through the side view).")  # fmt: skip

    # -- step 2: the rays through H ----------------------------------------------------------------------
    # the ellipses are constructed first (drawn in step 3): the rays start on the innermost one
    scratch = Drafter(READINGS)  # only the ellipses count: no drawing, no log
    plain = [
        cn.ellipse_from_axes(scratch, plot(0.0, e["yM"]), plot(0.0, e["yM"] + e["a"]), plot(e["b"], e["yM"]))
        for e in net.plain
    ]
    solid = [
        cn.ellipse_from_axes(scratch, plot(0.0, e["yM"]), plot(0.0, e["yM"] + e["a"]), plot(e["b"], e["yM"]))
        for _, _, e in net.ellipses
    ]
    # a circle about H′ inside the frame maps to an ellipse inside the footprint: only the
    # circles that cross the frame's edges need their ellipses clipped; and the rays start on
    # the innermost ellipse if its circle is one of the former
    inscribed = min(FORMAT / 2, FORMAT / 2 if net.cut is None else net.cut)
    inner = None
    if solid:
        i0 = min(range(len(solid)), key=lambda i: net.ellipses[i][1])
        # strictly inside: the ray to where a circle touching the frame meets it would have no length
        inner = solid[i0] if net.ellipses[i0][1] < inscribed else None
    edges = polygon_edges(corners)
    up = H.moved(0.0, -10.0)
    lab_t = ray_labels(thetas)
    drawn: list[tuple[Point, Point, str | None]] = []
    for i, t in enumerate(thetas):
        toward = ray_direction(H, up, t)
        end = ray_exit(H, toward, edges)
        start = H
        if inner is not None:
            ray = Line(H, toward)
            start = max(intersect_line_ellipse(ray, inner), key=ray.param)
        drawn.append((start, end, ray_text[i] if i in lab_t else None))
    crowded = draw_rays(d, drawn, C.REFERENCE)
    if rays.given == "image":
        text = (
            "The rays through H at the map angles θ from y (labelled with θ), each drafted from its image "
            "ray θ′ through the side view (eq. 5) and read, laid off with the protractor to the frame's footprint."
        )
    else:
        text = "The rays through H at the given map angles θ from y, with the protractor, to the frame's footprint."
    d.step(2, text)

    # -- step 3: the ellipses --------------------------------------------------------------------------------
    lab_r = radius_labels([e[0] for e in net.ellipses], len(thetas))
    outside: list[float] = []

    def parts(ell: Ellipse, r: float) -> list[Ellipse | Polyline]:
        return [ell] if r <= inscribed else clip_ellipse(ell, corners)

    for ell, (r, _rc, _e) in zip(plain, net.ellipses, strict=False):  # plain: empty without a table
        for piece in parts(ell, r):
            d.draw(piece, C.HIDDEN)
    for i, ((r, rc, _e), ell) in enumerate(zip(net.ellipses, solid, strict=True)):
        pieces = parts(ell, rc)
        if not pieces:
            outside.append(r)
        for j, piece in enumerate(pieces):
            d.draw(piece, C.REFERENCE, f"{r:g}" if i in lab_r and j == 0 else None)
    for r, _kind, runs in net.arcs:
        for j, run in enumerate(runs):
            d.draw(Polyline(tuple(plot(x, y) for x, y in run)), C.REFERENCE, f"{r:g}" if j == 0 else None)
    d.step(
        3,
        "The ellipses k of the circles r′ (labelled with r′ in cm), each placed from its axes "
        "drafted by steps i)–v) and read with the scale"
        + ("; dashed: uncorrected, solid: corrected for distortion (IV)." if net.table is not None else "."),
    )
    return MapNet(N0, crowded, tuple(outside))
