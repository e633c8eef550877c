"""Plates of Abdel-Messih's projective nets: the axis construction and the two nets.

- ``abdel-messih-axes``: steps i)–v) of §III for one circle k′ (the middle one of ``radii``; pass
  ``--param radii=R`` for another), and one ray of the given pencil (the one nearest 45°) with
  its corresponding ray, drafted in the side view, the revolved picture plane and the map; a
  table of the results read on the sheet beside the analytic ones. Step series with ``--steps``.
- ``abdel-messih-image-net``: the image at 1:1 — the 23 × 23 cm photograph frame, H′, the circles
  r′ of ``radii`` and the rays through H′ (by default θ′ every 10°, given). With
  ``--param overlay=true`` the same net for printing on film (see :func:`build_image_net`).
- ``abdel-messih-map-net``: the map at the scale the paper derives, 1 : h/(n·c): N, H, the map
  rays through H (by default drafted from the image rays, θ read), the ellipses (each placed
  from the axes drafted for it), the footprint of the photograph frame; with ``distortion=`` the
  uncorrected ellipses dashed, the corrected ones solid and a plot of Δr′(r′).

Rays: ``rays`` and ``image_rays``
---------------------------------
The paper chooses the net in the image: "a net of rays through H′ and concentric circles about
H′". So the three plates are driven by ``image_rays`` (θ′ at H′ from y′, default 0°, 10°, …,
350°): the image rays are the given, regular pencil, and each map ray through H is drafted from
its image ray through the side view and read with the protractor
(:func:`constructions.abdel_messih.construction.ray_map`). The solver's ``rays`` (map angles θ,
the input of ``monge solve`` and of the check's map → image part) drives them instead when it is
set to anything but its default: then the map rays are given and the image rays drafted
(:func:`~constructions.abdel_messih.construction.ray_image`). Setting both is an error (see
:func:`~constructions.abdel_messih.construction.ray_pencil`). Either way the image net is
labelled with θ′ and the map net with θ — the given angle as given, the drafted one as read to
0.1° — and the rays tables list the given angle beside the one read; the notes say which pencil
is given.

Units and scales (one convention for the three plates)
------------------------------------------------------
The paper's model unit is the cm (image cm at 1:1, map cm at the map scale); the sheet is in mm.
A plate's :class:`~drafting.sheet.Scale` counts **model cm per sheet mm**: "1:1" is
``Scale(0.1, "1:1")`` — 1 cm of the model is 10 mm on the sheet — and the scale bar is in cm, so
its ``data-model-length / data-length-mm`` is 0.1 × the ratio of ``data-scale`` (cm against
mm; plate-lint accepts that factor). ``--scale 1:2`` draws 1 cm as 5 mm. The construction frames
(:class:`~drafting.monge.MongeFrame`) keep the project's convention of model *mm* per sheet mm,
which is what :func:`drafting.layout.place_monge` and :func:`drafting.sheet.choose_scale` expect.

The map net is a map: its ``data-scale`` is the terrain scale 1 : N·k, where N = h/(n·c) is the
paper's map scale (10,000 for the defaults) and k the sheet scale of the map cm (k = 1: one map
cm is 10 mm, as the paper's second set of equations means it); ``--scale`` there names the
terrain scale (``--scale 1:20000`` draws the default map at k = 2). Its scale bar is in terrain
metres (``data-model-length / data-length-mm`` = 0.001 × the ratio: m against mm).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace
from functools import cached_property
from typing import Any

from constructions.abdel_messih import construction as cn
from constructions.abdel_messih import distortion as dist
from constructions.abdel_messih import solver
from drafting.errors import UserError
from drafting.geometry import (
    Arc,
    Circle,
    Ellipse,
    Line,
    Point,
    Polyline,
    Segment,
    intersect_line_ellipse,
    intersect_lines,
)
from drafting.geometry import distance as g_distance
from drafting.instruments import Drafter
from drafting.layout import monge_views, place_monge, tall_drawing_area
from drafting.monge import MongeFrame
from drafting.params import Spec
from drafting.plate import Plate, StepMarker, Table, ViewInfo
from drafting.sheet import (
    PREFERRED,
    Rect,
    Scale,
    Sheet,
    TitleBlock,
    default_scale_bar,
    drawing_area,
)
from drafting.steps import LineClass, Step

C = LineClass
#: the photograph format (cm): a 23 × 23 cm aerial photograph
FORMAT = 23.0
TABLE_W = 130.0  #: room (mm) kept beside the axis construction for its results table

#: the plates' keys: the solver's, ``image_rays`` (the given pencil of the nets unless ``rays``
#: is set, see the module docstring) and ``overlay`` (the image net for film)
SPECS: tuple[Spec, ...] = (
    *solver.SPECS,
    Spec(
        "image_rays",
        "floats",
        cn.EVERY_10,
        "image ray angles θ′ at H′ from the y′ axis: the nets' given rays (unless rays is set)",
        "deg",
    ),
    Spec("overlay", "bool", False, "image net for printing on film: no tables, transparent background"),
)


def _cm(scale: Scale) -> Scale:
    """The plate's scale in model cm per sheet mm, for a frame scale in model mm per sheet mm."""
    return Scale(scale.model_per_mm / 10.0, scale.text)


def _table(values: dict[str, Any]) -> dist.DistortionTable | None:
    name = values.get("distortion")
    return None if name is None else dist.load(name)


def _dr(values: dict[str, Any], table: dist.DistortionTable | None, r: float) -> float:
    """Δr′(r′) times the exaggeration factor (cm): given data, read from the calibration table."""
    return 0.0 if table is None else float(values.get("exaggerate", 1.0)) * table(r)


def _fmt(v: float | None, n: int = 4) -> str:
    if v is None:
        return "—"
    return f"{0.0 if abs(v) < 0.5 * 10**-n else v:.{n}f}".replace("-", "−")


def _exaggeration_note(values: dict[str, Any]) -> list[str]:
    """The lines stating the exaggeration factor (none when it is 1)."""
    k = float(values.get("exaggerate", 1.0))
    if k == 1.0:
        return []
    return [f"Δr′ exaggerated ×{k:g}:", f"corrected with r′ − {k:g}·Δr′(r′)."]


class _Pencil:
    """The nets' rays: θ′ (image) and θ (map) per ray, one of them given, the other drafted on a
    scratch sheet and read when it is first asked for (:func:`cn.ray_pencil` says which is given)."""

    def __init__(self, values: dict[str, Any]) -> None:
        self._cnn = float(values["c"]), float(values["nu"]), float(values["n"])
        given = cn.ray_pencil(values)
        self.given = given.given  #: "image" (θ′ given) or "map" (θ given)
        self._angles = list(given.angles)

    @cached_property
    def image(self) -> list[float]:
        """θ′ per ray (degrees): given, or drafted from θ and read (:func:`cn.image_angles`)."""
        return self._angles if self.given == "image" else cn.image_angles(*self._cnn, self._angles)

    @cached_property
    def map(self) -> list[float]:
        """θ per ray (degrees): given, or drafted from θ′ and read (:func:`cn.map_angles`)."""
        return self._angles if self.given == "map" else cn.map_angles(*self._cnn, self._angles)

    def image_labels(self) -> list[str]:
        """The rays' labels in the image: θ′ as given, or as read to 0.1°."""
        return [(_given_deg if self.given == "image" else _deg)(t) for t in self.image]

    def map_labels(self) -> list[str]:
        """The rays' labels in the map: θ as given, or as read to 0.1°."""
        return [(_given_deg if self.given == "map" else _deg)(t) for t in self.map]

    def map_note(self) -> str:
        """The map net's line on its rays."""
        if self.given == "image":
            return (
                "Rays: θ at H from y, labelled as read; each drafted through the side view from its "
                f"image ray θ′ (given, {_pencil_text(self.image)})."
            )
        return f"Rays: θ at H from y, given ({_pencil_text(self.map)}); the image rays θ′ drafted from them."


def _pencil_text(angles: list[float]) -> str:
    """``every 10° from 0°`` for a regular pencil, else the count of rays."""
    steps = {round(b - a, 9) for a, b in itertools.pairwise(angles)}
    if len(angles) > 2 and len(steps) == 1:
        return f"every {_given_deg(steps.pop())} from {_given_deg(angles[0])}"
    return f"{len(angles)} ray{'s' if len(angles) > 1 else ''}"


def _eq5_map_deg(theta_image: float, nu: float) -> float:
    """θ of eq. (5) for θ′ (degrees): tan θ = cos ν·tan θ′, in the quadrant of θ′."""
    t, v = math.radians(theta_image), math.radians(nu)
    out = math.degrees(math.atan2(math.sin(t) * math.cos(v), math.cos(t)))
    return out + 360.0 * round((theta_image - out) / 360.0)


# ==============================================================================================
# abdel-messih-axes


MARKER_AT = {1: "O", 2: "A₂′", 3: "A₁″", 4: "M", 5: "M′", 6: "(B′)", 7: "B", 8: "k", 9: "(R′)"}


def _axes_areas(sheet: Sheet) -> tuple[Rect, tuple[float, float]]:
    """The drawing's area and the table's corner: the side view over the map is a tall drawing,
    so on a landscape sheet it takes the full height beside the title block (as Fig. 5 does)."""
    return tall_drawing_area(sheet, TABLE_W)


def build_axes(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """Plate ``abdel-messih-axes``: steps i)–v) of §III and one ray, step by step."""
    given = cn.plate_given(values)
    draw, table_at = _axes_areas(sheet)

    def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
        return cn.solve(given, frame)

    placed = place_monge(run, draw, scale, plan_views=(cn.MAP,))
    gr: dict[str, Any] = placed.result  # type: ignore[assignment]
    frame = placed.frame
    plate_scale = _cm(placed.scale)
    an = solver.solve({**values, "radii": (given.r,), "rays": (given.theta or 0.0,)})
    rows = _axes_rows(values, given, gr, an)
    notes = [
        "Map-scale form of §III, in cm:",
        f"image 1:1, map {an['map_scale']} (= n·c/h);",
        f"O at n·c = {given.n * given.c:g} cm above N,",
        f"H′ at c = {given.c:g} cm from O.",
        "″ side view, ′ picture plane,",
        "( ) revolved about y′ into the sheet.",
        *_exaggeration_note(values),
    ]
    if gr["conic"] != "ellipse":
        notes += [
            f"r′ = {given.r:g} cm ≥ c·cot ν: O A₂′ does not",
            f"meet the ground; k is a {gr['conic']},",
            "A₁ its vertex; ii)–v) do not apply.",
        ]
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=plate_scale,
        steps=placed.steps,
        views=monge_views(frame, ("side", "map"), ("y", "z", "x")),
        tables=(Table("Results read on the sheet (cm)", rows, at=table_at, height=2.5, id="results"),),
        notes=tuple(notes),
        notes_at=(table_at[0], table_at[1] + 8.0 + 5.6 * (len(rows) + 1)),
        scale_bar=default_scale_bar(sheet, plate_scale, unit="cm"),
        step_numbers=_markers(placed.steps),
        name="abdel-messih-axes",
    )


def _axes_rows(
    values: dict[str, Any], given: cn.Given, gr: dict[str, Any], an: dict[str, Any]
) -> tuple[tuple[str, ...], ...]:
    e = an["ellipses"][0]
    rows: list[tuple[str, ...]] = [("", "graphical", "eqs. i)–v)")]
    names = (
        ("yA1", "y_A₁"),
        ("yA2", "y_A₂"),
        ("yM", "y_M"),
        ("yM_image", "y′_M′"),
        ("xB_image", "x′_B′"),
        ("a", "a"),
        ("b", "b = x_B"),
    )
    for key, name in names:
        rows.append((name, _fmt(gr[key]), _fmt(e[key])))
    if gr.get("theta_image_deg") is not None:
        rows.append(
            (
                f"θ′ (θ = {given.theta:g}°)",
                _fmt(gr["theta_image_deg"], 3) + "°",
                _fmt(an["rays"][0]["theta_image_deg"], 3) + "°",
            )
        )
    if given.theta_image is not None:
        rows.append(
            (
                f"θ (θ′ = {given.theta_image:g}°)",
                _fmt(gr["theta_map_deg"], 3) + "°",
                _fmt(_eq5_map_deg(given.theta_image, given.nu), 3) + "°",
            )
        )
    rows.append(("conic", str(gr["conic"]), str(e["conic"])))
    rows.append(("c, ν, n", f"{given.c:g} cm, {given.nu:g}°, {given.n:g}", ""))
    rc = given.r - given.dr
    rows.append(("r′", f"{given.r:g} cm" + (f" (r′ − Δr′ = {rc:.5f})" if given.dr else ""), ""))
    return tuple(rows)


def _markers(steps: tuple[Step, ...]) -> tuple[StepMarker, ...]:
    out = []
    for s in steps:
        want = MARKER_AT.get(s.number)
        for e in s.elements:
            if e.label == want:
                p = _anchor(e.shape)
                if p is not None:
                    out.append(StepMarker(s.number, p.x - 8.0, p.y - 8.0))
                break
    return tuple(out)


def _anchor(shape: object) -> Point | None:
    """A point of a drawn shape for its step marker: the point, a segment's end, a curve's 45° point."""
    if isinstance(shape, Point):
        return shape
    if isinstance(shape, Segment):
        return shape.q
    if isinstance(shape, Circle):
        return shape.at(45.0)
    if isinstance(shape, Ellipse):
        return shape.at(-math.pi / 4)
    return None


# ==============================================================================================
# shared by the nets

NET_MARGIN = 12.0  #: room (mm) kept around a net for its labels
IMAGE = "image"
MAP = "map"
PLOT = "plot"


def _largest_fitting(w_mm: float, h_mm: float, room_w: float, room_h: float) -> Scale:
    """The largest ISO 5455 scale, 1:1 at most, at which a w × h mm (model) extent fits the room."""
    for model_per_mm, text in PREFERRED:
        if model_per_mm < 1.0:
            continue  # a net is never enlarged: 1:1 is the paper's image scale
        if w_mm / model_per_mm <= room_w and h_mm / model_per_mm <= room_h:
            return Scale(model_per_mm, text)
    raise UserError(f"a net of {w_mm:.0f} × {h_mm:.0f} mm fits no scale on this sheet")


def _edges(corners: list[Point]) -> list[Segment]:
    return [Segment(corners[i], corners[(i + 1) % len(corners)]) for i in range(len(corners))]


def _to_boundary(vertex: Point, toward: Point, edges: list[Segment]) -> Point:
    """Where the ray from ``vertex`` through ``toward`` leaves a convex polygon around ``vertex``."""
    ray = Line(vertex, toward)
    best: tuple[float, Point] | None = None
    for e in edges:
        try:
            p = intersect_lines(ray, e.line)
        except ArithmeticError:
            continue
        t = ray.param(p)
        u = e.line.param(p)
        if t > 1e-9 and -1e-9 <= u <= e.length + 1e-9 and (best is None or t < best[0]):
            best = (t, p)
    if best is None:
        raise UserError(f"the ray from {vertex} does not leave the frame: is the vertex inside it?")
    return best[1]


def _inside(corners: list[Point], p: Point) -> bool:
    """Whether ``p`` lies inside the convex polygon ``corners`` (either orientation)."""
    return _inside_xy(corners, p.x, p.y)


def _inside_xy(corners: list[Point], x: float, y: float) -> bool:
    pos = neg = False
    n = len(corners)
    for i in range(n):
        a, b = corners[i], corners[(i + 1) % n]
        s = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x)
        pos, neg = pos or s > 0, neg or s < 0
    return not (pos and neg)


def _circle_in_rect(center: Point, r: float, rect: Rect) -> list[Circle | Arc]:
    """The parts of the circle inside ``rect``: the whole circle, or arcs between its crossings."""
    x0, y0, x1, y1 = rect.x, rect.y, rect.right, rect.bottom
    if center.x - r >= x0 and center.x + r <= x1 and center.y - r >= y0 and center.y + r <= y1:
        return [Circle(center, r)]
    angles: list[float] = []
    for x in (x0, x1):
        dx = x - center.x
        if abs(dx) < r:
            dy = math.sqrt(r * r - dx * dx)
            angles += [math.degrees(math.atan2(-s * dy, dx)) for s in (1, -1)]
    for y in (y0, y1):
        dy = y - center.y
        if abs(dy) < r:
            dx = math.sqrt(r * r - dy * dy)
            angles += [math.degrees(math.atan2(-dy, s * dx)) for s in (1, -1)]
    angles = sorted(a % 360.0 for a in angles)
    out: list[Circle | Arc] = []
    for i, a in enumerate(angles):
        b = angles[(i + 1) % len(angles)] + (360.0 if i + 1 == len(angles) else 0.0)
        mid = math.radians((a + b) / 2)
        mx, my = center.x + r * math.cos(mid), center.y - r * math.sin(mid)
        if x0 <= mx <= x1 and y0 <= my <= y1 and b - a > 1e-6:
            out.append(Arc(center, r, a, b - a))
    return out


def _clip_ellipse(ell: Ellipse, corners: list[Point], samples: int = 360) -> list[Ellipse | Polyline]:
    """The parts of an ellipse inside a convex polygon: the ellipse itself when it lies inside,
    else polylines through its points inside, their ends found on the boundary by bisection."""
    ts = [2 * math.pi * i / samples for i in range(samples)]
    (ux, uy), (vx, vy) = ell.u, ell.v
    cx, cy = ell.center.x, ell.center.y
    inside = [
        _inside_xy(
            corners, cx + math.cos(t) * ux + math.sin(t) * vx, cy + math.cos(t) * uy + math.sin(t) * vy
        )
        for t in ts
    ]
    if all(inside):
        return [ell]
    if not any(inside):
        return []

    def crossing(t_in: float, t_out: float) -> Point:
        for _ in range(50):
            mid = (t_in + t_out) / 2
            if _inside(corners, ell.at(mid)):
                t_in = mid
            else:
                t_out = mid
        return ell.at(t_in)

    k0 = next(i for i in range(samples) if inside[i] and not inside[i - 1])  # a run's first sample
    runs: list[list[Point]] = []
    step = 2 * math.pi / samples
    for j in range(samples):
        i = (k0 + j) % samples
        t = ts[i] + (2 * math.pi if i < k0 else 0.0)
        if inside[i]:
            if not inside[i - 1]:
                runs.append([crossing(t, t - step)])
            runs[-1].append(ell.at(t))
            if not inside[(i + 1) % samples]:
                runs[-1].append(crossing(t, t + step))
    return [Polyline(tuple(r)) for r in runs if len(r) >= 2]


TICK = 6.0  #: mm: the index tick beyond a net's boundary that carries a ray's label
NET_LABEL_H = 2.5  #: lettering height (mm) of the nets' labels


def _rays(
    d: Drafter, rays: list[tuple[Point, Point, str | None]], cls: LineClass, crowd: float = 1.25
) -> int:
    """Draw the rays of a net, each from its start to its boundary point; a ray to be lettered
    gets a short index tick beyond the boundary with the label beside it, clear of the net.

    Where the boundary points crowd (at a narrow edge), a label is lettered only if its tick is
    at least ``crowd`` label widths from every tick lettered before (in the rays' order), so that
    no label is pushed out of its place. Returns how many labels were left out that way.
    """
    from drafting import lettering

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


def _ray_direction(vertex: Point, up: Point, theta: float) -> Point:
    """A point on the ray from ``vertex`` at ``theta`` degrees clockwise (as seen) from vertex → up,
    set with the protractor on a scratch sheet (the plate draws only the ray itself)."""
    return Drafter().lay_off_angle(vertex, up, -theta).q


def _ray_labels(thetas: list[float]) -> set[int]:
    """Which rays get their angle lettered: all up to 36 of them, else every k-th."""
    k = max(1, math.ceil(len(thetas) / 36))
    return set(range(0, len(thetas), k))


#: above this many rays a net leaves no room to letter its circles or ellipses inside it
DENSE_RAYS = 72


def _radius_labels(radii: list[float], rays: int) -> set[int]:
    """Which circles (ellipses) get their r′ lettered: up to 12 of them, none in a dense net."""
    if rays > DENSE_RAYS:
        return set()
    k = max(1, math.ceil(len(radii) / 12))
    return set(range(0, len(radii), k))


def _crowded_note(skipped: int) -> list[str]:
    if not skipped:
        return []
    return [f"{skipped} ray{'s' if skipped > 1 else ''} not lettered where the rays crowd at the frame."]


def _radii_note(radii: list[float], rays: int) -> list[str]:
    """In a dense net the radii are stated instead of lettered."""
    if rays <= DENSE_RAYS or not radii:
        return []
    rs = sorted(radii)
    steps = {round(b - a, 9) for a, b in itertools.pairwise(rs)}
    every = f", every {steps.pop():g} cm" if len(steps) == 1 else ""
    return [f"{len(rs)} circles r′ = {rs[0]:g} … {rs[-1]:g} cm{every}, from H′ outwards (not lettered)."]


def _wrap(lines: list[str], width_mm: float, height: float = 3.5) -> list[str]:
    """Notes broken at spaces so that each line is at most ``width_mm`` long at ``height``."""
    from drafting import lettering

    out: list[str] = []
    for line in lines:
        words = line.split(" ")
        cur = ""
        for w in words:
            trial = f"{cur} {w}" if cur else w
            if cur and lettering.advance(trial, height) > width_mm:
                out.append(cur)
                cur = "  " + w
            else:
                cur = trial
        out.append(cur)
    return out


def _deg(v: float) -> str:
    """An angle read, to 0.1° (−0.0 printed as 0.0)."""
    return f"{0.0 if abs(v) < 0.05 else v:.1f}°".replace("-", "−")


def _given_deg(v: float) -> str:
    """A given angle, as given."""
    return f"{v:g}°".replace("-", "−")


# ==============================================================================================
# abdel-messih-image-net


def build_image_net(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """Plate ``abdel-messih-image-net``: the image net at 1:1 in the 23 × 23 cm frame.

    The circles r′ about H′ and the rays through H′ at θ′ (``image_rays``, labelled with θ′)
    are the given net, drawn with the compass and the protractor; the rays table lists each θ′
    beside the map angle θ drafted from it through the side view and read
    (:func:`constructions.abdel_messih.construction.map_angles`). With ``rays`` set (module
    docstring) each ray is instead the image of a map ray θ, its angle θ′ drafted and read
    (:func:`~constructions.abdel_messih.construction.image_angles`), then laid off at H′.

    ``overlay=true``: the net for printing on film and laying over a 23 × 23 cm contact print. It
    keeps the sheet's frame and title block, which identify the film and lie outside the
    photograph frame (the film is trimmed along it), and the scale bar, which checks the print
    at 100 %; it drops the table, draws the net in thin black lines, adds corner marks for
    trimming, and is always 1:1 (a sheet too small for that is an error). Its plate name is
    ``abdel-messih-image-net-overlay``. The SVG (and PDF) have no background; a PNG keeps its
    transparency only if it is rasterised without the white fill that
    :func:`drafting.render.png.svg_to_png` applies to every plate.

    ``overlay`` is not a key of the solver: :data:`SPECS` adds it, for a build command that
    resolves a plate's parameters with its builder module's ``SPECS``.
    """
    overlay = bool(values.get("overlay", False))
    radii = [float(r) for r in values["radii"]]
    pencil = _Pencil(values)
    images = pencil.image
    ray_text = pencil.image_labels()
    area = drawing_area(sheet)
    side = FORMAT * 10.0  # model mm
    notes_h = 40.0 if overlay else 72.0
    room_w, room_h = area.w - 2 * NET_MARGIN, area.h - 2 * NET_MARGIN - notes_h
    if overlay and scale is not None and scale.model_per_mm != 1.0:
        raise UserError(f"--scale {scale.text}: the overlay is printed at 1:1; leave --scale out")
    if scale is None:
        scale = _largest_fitting(side, side, room_w, room_h)
    if overlay and scale.model_per_mm != 1.0:
        raise UserError(
            f"the overlay is 1:1 and its {side:.0f} mm frame does not fit a {sheet.size} "
            f"{sheet.orientation} sheet; use --sheet A3 --orientation portrait or larger"
        )
    if side / scale.model_per_mm > room_w + 1e-9 or side / scale.model_per_mm > room_h + 1e-9:
        raise UserError(
            f"--scale {scale.text}: the {FORMAT:g} cm frame does not fit the sheet; use --scale auto"
        )
    mm = 10.0 / scale.model_per_mm  # sheet mm per image cm
    half = FORMAT / 2 * mm
    cx = area.x + area.w / 2
    cy = area.y + NET_MARGIN + half
    frame_rect = Rect(cx - half, cy - half, 2 * half, 2 * half)
    net_cls = C.REFERENCE  # a net is drawn in thin lines (ISO 128: grid lines)
    d = Drafter()

    # -- step 1: the frame, H′, x′ and y′ ----------------------------------------------------------
    H1 = d.place(cx, cy, IMAGE, "H′", C.GIVEN)
    corners = [
        d.place(frame_rect.x, frame_rect.y, IMAGE, None, C.CONSTRUCTION),
        d.place(frame_rect.right, frame_rect.y, IMAGE, None, C.CONSTRUCTION),
        d.place(frame_rect.right, frame_rect.bottom, IMAGE, None, C.CONSTRUCTION),
        d.place(frame_rect.x, frame_rect.bottom, IMAGE, None, C.CONSTRUCTION),
    ]
    d.draw(Polyline(tuple(corners), closed=True), C.GIVEN)
    edges = _edges(corners)
    up = H1.moved(0.0, -10.0)
    right = H1.moved(10.0, 0.0)
    d.segment(_to_boundary(H1, H1.moved(0, 10), edges), _to_boundary(H1, up, edges), C.AXIS, "y′")
    d.segment(_to_boundary(H1, H1.moved(-10, 0), edges), _to_boundary(H1, right, edges), C.AXIS, "x′")
    if overlay:
        _trim_marks(d, corners)
    d.step(
        1,
        f"The photograph: its {FORMAT:g} × {FORMAT:g} cm frame, the principal point H′, the axes x′ and y′.",
    )

    # -- step 2: the circles --------------------------------------------------------------------------
    lab_r = _radius_labels(radii, len(images))
    outside: list[float] = []
    for i, r in enumerate(radii):
        pieces = _circle_in_rect(H1, r * mm, frame_rect)
        for j, piece in enumerate(pieces):
            d.draw(piece, net_cls, f"{r:g}" if i in lab_r and j == 0 else None)
        if not pieces:
            outside.append(r)
            d.note(f"circle r′ = {r:g} cm lies outside the frame: not drawn")
    d.step(2, "The circles k′ of radii r′ about H′, with the compass (labelled with r′ in cm).")

    # -- step 3: the rays ---------------------------------------------------------------------------------
    lab_t = _ray_labels(images)
    inner = min(radii) * mm  # the rays start on the innermost circle: H′ stays clear
    rays: list[tuple[Point, Point, str | None]] = []
    for i, tp in enumerate(images):
        toward = _ray_direction(H1, up, tp)
        end = _to_boundary(H1, toward, edges)
        start = Line(H1, toward).at(inner) if inner < g_distance(H1, end) else H1
        rays.append((start, end, ray_text[i] if i in lab_t else None))
    crowded = _rays(d, rays, net_cls)
    if pencil.given == "image":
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
    steps = d.steps
    tables: tuple[Table, ...] = ()
    top = frame_rect.bottom + NET_MARGIN + 2.0
    if not overlay and len(images) <= 36:
        tables = (_ray_table(pencil, (area.x + NET_MARGIN, top)),)
    notes_x = area.x + NET_MARGIN
    if tables:
        from drafting.render.svg import table_size

        notes_x = max(area.x + area.w / 2 + 4.0, area.x + NET_MARGIN + table_size(tables[0])[0] + 6.0)
    notes_at = (notes_x, top)
    notes = [
        *_image_notes(values, overlay, scale, pencil.given, bool(tables)),
        *_outside_note(outside),
        *_radii_note(radii, len(images)),
        *_crowded_note(crowded),
    ]
    notes = _wrap(notes, area.right - notes_x - 2.0)
    plate_scale = _cm(scale)
    return Plate(
        sheet=sheet,
        title_block=replace(title, title=title.title + (" — overlay for film" if overlay else "")),
        scale=plate_scale,
        steps=steps,
        views=(ViewInfo(IMAGE, (H1.x, H1.y), ("x′:+x", "y′:-y")),),
        tables=tables,
        notes=tuple(notes),
        notes_at=notes_at,
        scale_bar=default_scale_bar(sheet, plate_scale, unit="cm"),
        label_height=NET_LABEL_H,
        name="abdel-messih-image-net-overlay" if overlay else "abdel-messih-image-net",
        transparent=overlay,
    )


def _trim_marks(d: Drafter, corners: list[Point], length: float = 8.0, gap: float = 3.0) -> None:
    """Corner marks outside the photograph frame, along its edges: where the film is trimmed."""
    for k, p in enumerate(corners):
        sx = -1.0 if k in (0, 3) else 1.0
        sy = -1.0 if k in (0, 1) else 1.0
        d.segment(p.moved(sx * gap, 0.0), p.moved(sx * (gap + length), 0.0), C.REFERENCE)
        d.segment(p.moved(0.0, sy * gap), p.moved(0.0, sy * (gap + length)), C.REFERENCE)


def _image_notes(values: dict[str, Any], overlay: bool, scale: Scale, given: str, table: bool) -> list[str]:
    c, nu, n = values["c"], values["nu"], values["n"]
    lines = [f"Image at {scale.text}, lengths in cm; c = {c:g} cm, ν = {nu:g}°, n = {n:g}."]
    if given == "image" and not table:
        lines += ["Circles: r′ in cm. Rays: θ′ at H′ from y′, given."]
    elif given == "image":
        lines += [
            "Circles: r′ in cm. Rays: θ′ at H′ from y′, given; the map angle θ of each drafted "
            "through the side view (eq. 5) and read with the protractor (table)."
        ]
    else:
        lines += [
            "Circles: r′ in cm. Rays: θ′, the image of the given map ray θ (eq. 5), drafted "
            "through the side view and read with the protractor."
        ]
    if overlay:
        lines = [
            "For printing on film at 100 % (no page scaling): the bar must read 10 cm.",
            "Trim along the corner marks; lay the net on the contact print with",
            "H′ on the principal point and y′ along the principal vertical.",
            *lines,
        ]
    return lines


def _ray_table(pencil: _Pencil, at: tuple[float, float], height: float = 2.5) -> Table:
    """The given angle and the one read for it (θ′ given, θ read; or θ given, θ′ read), in three
    pairs of columns."""
    if pencil.given == "image":
        given, read, head = pencil.image, pencil.map, ("θ′", "θ read")
        title = "Rays: image θ′ given, map θ read (degrees)"
    else:
        given, read, head = pencil.map, pencil.image, ("θ", "θ′ read")
        title = "Rays: map θ given, image θ′ read (degrees)"
    rows: list[tuple[str, ...]] = [head * 3]
    per = math.ceil(len(given) / 3)
    for i in range(per):
        row: list[str] = []
        for j in range(3):
            k = i + j * per
            row += [_given_deg(given[k]), _fmt(read[k], 3) + "°"] if k < len(given) else ["", ""]
        rows.append(tuple(row))
    return Table(title, tuple(rows), at=at, height=height, id="rays")


# ==============================================================================================
# abdel-messih-map-net

PLOT_COLUMN = 190.0  #: width (mm) of the column beside the map net: plot, table, notes
PLOT_H = 85.0


@dataclass(frozen=True, slots=True)
class _Net:
    """The map net's data, in map cm, every length drafted and read on a scratch sheet."""

    yH: float
    footprint: list[tuple[float, float]]  #: the photograph frame's corners mapped
    cut: float | None  #: y′ at which the frame was cut short of the horizon, if it was
    ellipses: list[tuple[float, float, dict[str, Any]]]  #: (r′, r′ − KΔr′, axes read)
    plain: list[dict[str, Any]]  #: the uncorrected axes (distortion given), else empty
    arcs: list[tuple[float, str, list[list[tuple[float, float]]]]]  #: (r′, conic, map polylines)


def _frame_cut(c: float, nu: float) -> float | None:
    """y′ at which the photograph is cut before its horizon (y′ = c·cot ν), or None if it is not."""
    horizon = c / math.tan(math.radians(nu))
    limit = 0.75 * horizon
    return limit if limit < FORMAT / 2 else None


def _net_data(values: dict[str, Any]) -> _Net:
    c, nu, n = float(values["c"]), float(values["nu"]), float(values["n"])
    table = _table(values)
    yH = cn.principal_point(c, nu, n)
    half = FORMAT / 2
    cut = _frame_cut(c, nu)
    top = half if cut is None else cut
    corners = cn.map_points(c, nu, n, [(-half, -half), (half, -half), (half, top), (-half, top)])
    footprint = [p for p in corners if p is not None]
    ellipses: list[tuple[float, float, dict[str, Any]]] = []
    plain: list[dict[str, Any]] = []
    arcs: list[tuple[float, str, list[list[tuple[float, float]]]]] = []
    for r in values["radii"]:
        dr = _dr(values, table, r)
        res = cn.axes(cn.Given(c, nu, n, r, dr))
        if res["conic"] == "ellipse":
            ellipses.append((r, r - dr, res))
            if table is not None:
                plain.append(cn.axes(cn.Given(c, nu, n, r)))
        else:
            arcs.append((r, str(res["conic"]), _conic_arc(c, nu, n, r - dr, footprint, top)))
    return _Net(yH, footprint, cut, ellipses, plain, arcs)


def _conic_arc(
    c: float, nu: float, n: float, r: float, footprint: list[tuple[float, float]], top: float
) -> list[list[tuple[float, float]]]:
    """The map of the circle r′ where it is not an ellipse: points of the circle within the
    (possibly cut) photograph frame, each mapped by the drafting of :func:`cn.map_points`, in runs."""
    m = 240
    pts = [(r * math.sin(2 * math.pi * i / m), -r * math.cos(2 * math.pi * i / m)) for i in range(m + 1)]
    keep = [(x, y) if abs(x) <= FORMAT / 2 and -FORMAT / 2 <= y <= top else None for x, y in pts]
    mapped = cn.map_points(c, nu, n, [p for p in keep if p is not None])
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


def _map_extent(net: _Net) -> tuple[float, float, float, float]:
    """The map net's extent (map cm): the photograph frame's footprint, N and H; every ellipse
    and arc is clipped to the footprint."""
    xs = [0.0] + [p[0] for p in net.footprint]
    ys = [0.0, net.yH] + [p[1] for p in net.footprint]
    return min(xs), max(xs), min(ys), max(ys)


def _terrain_scale(N: float, k: float) -> Scale:
    """The map's terrain scale 1 : N·k, in terrain metres per sheet mm."""
    den = N * k
    text = f"1:{round(den)}" if math.isclose(den, round(den), rel_tol=1e-12) else f"1:{den:.10g}"
    return Scale(den / 1000.0, text)


def build_map_net(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """Plate ``abdel-messih-map-net``: the map net at the paper's scale 1 : h/(n·c).

    N and the axes; H from the side view; the rays θ through H — each drafted from its image ray
    θ′ of ``image_rays`` and read (:func:`constructions.abdel_messih.construction.map_angles`),
    or given by ``rays`` (module docstring) —, labelled with θ, clipped to the footprint of the
    photograph frame (its corners mapped through the side view); the ellipse of each circle r′,
    placed from the axes drafted for it (one scratch construction per ellipse, steps i)–v),
    read with the scale and laid off here). With a distortion table the ellipses of r′ − K·Δr′
    are solid and those of r′ dashed, and a plot of Δr′(r′) stands beside the map.
    A radius whose map is not an ellipse is drawn as the arc of its conic inside the footprint,
    and a note says so.
    """
    c, h, n = float(values["c"]), float(values["h"]), float(values["n"])
    N = h / (n * c)
    table = _table(values)
    net = _net_data(values)
    pencil = _Pencil(values)
    thetas = pencil.map
    ray_text = pencil.map_labels()
    area = drawing_area(sheet)
    column = PLOT_COLUMN if sheet.width >= 400 else 0.0
    room = Rect(area.x, area.y, area.w - column, area.h)
    x0, x1, y0, y1 = _map_extent(net)
    w_mm, h_mm = (x1 - x0) * 10.0, (y1 - y0) * 10.0  # map mm
    rw, rh = room.w - 2 * NET_MARGIN, room.h - 2 * NET_MARGIN
    if scale is None:
        k = _largest_fitting(w_mm, h_mm, rw, rh).model_per_mm
    else:
        k = scale.model_per_mm / N
        if w_mm / k > rw + 1e-9 or h_mm / k > rh + 1e-9:
            fit = _terrain_scale(N, _largest_fitting(w_mm, h_mm, rw, rh).model_per_mm)
            raise UserError(
                f"--scale {scale.text}: the map net would be {w_mm / k:.0f} × {h_mm / k:.0f} mm, the room is "
                f"{rw:.0f} × {rh:.0f} mm; use --scale {fit.text} or smaller (terrain scale), or --scale auto"
            )
    mm = 10.0 / k  # sheet mm per map cm
    xN = room.x + room.w / 2 - (x0 + x1) / 2 * mm
    yN = room.y + room.h / 2 + (y0 + y1) / 2 * mm
    d = Drafter()

    def plot(x: float, y: float) -> Point:
        """A map point from its coordinates read on a scratch sheet: y up the y axis, x across,
        with the scale laid along the axis (which transfers lengths and draws nothing)."""
        foot = d.lay_off(scale_y, N0, y * mm)
        return d.lay_off(Line(foot, foot.moved(10.0, 0.0)), foot, x * mm)

    # -- step 1: N, the axes, H and the photograph's footprint ----------------------------------------
    N0 = d.place(xN, yN, MAP, "N", C.GIVEN)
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
    scratch = Drafter()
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
        inner = solid[i0] if net.ellipses[i0][1] <= inscribed else None
    edges = _edges(corners)
    up = H.moved(0.0, -10.0)
    lab_t = _ray_labels(thetas)
    rays: list[tuple[Point, Point, str | None]] = []
    for i, t in enumerate(thetas):
        toward = _ray_direction(H, up, t)
        end = _to_boundary(H, toward, edges)
        start = H
        if inner is not None:
            ray = Line(H, toward)
            start = max(intersect_line_ellipse(ray, inner), key=ray.param)
        rays.append((start, end, ray_text[i] if i in lab_t else None))
    crowded = _rays(d, rays, C.REFERENCE)
    if pencil.given == "image":
        text = (
            "The rays through H at the map angles θ from y (labelled with θ), each drafted from its image "
            "ray θ′ through the side view (eq. 5) and read, laid off with the protractor to the frame's footprint."
        )
    else:
        text = "The rays through H at the given map angles θ from y, with the protractor, to the frame's footprint."
    d.step(2, text)

    # -- step 3: the ellipses --------------------------------------------------------------------------------
    lab_r = _radius_labels([e[0] for e in net.ellipses], len(thetas))
    outside: list[float] = []

    def parts(ell: Ellipse, r: float) -> list[Ellipse | Polyline]:
        return [ell] if r <= inscribed else _clip_ellipse(ell, corners)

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
        + ("; dashed: uncorrected, solid: corrected for distortion (IV)." if table else "."),
    )
    tables: list[Table] = []
    notes = [
        *_map_notes(values, net, N, k, table, outside),
        pencil.map_note(),
        *_radii_note([float(r) for r in values["radii"]], len(thetas)),
        *_crowded_note(crowded),
    ]
    col_x = area.right - column + 6.0
    notes_at = None
    if table is not None and column:
        _distortion_plot(d, table, values, Rect(col_x + 14.0, area.y + 8.0, column - 30.0, PLOT_H))
        d.step(4, f"The radial distortion Δr′(r′) of the table {table.source} (data points and interpolant).")
    if column:
        y_tab = area.y + (PLOT_H + 30.0 if table is not None else 4.0)
        if len(net.ellipses) <= 12:
            tables.append(_ellipse_table(net, (col_x, y_tab), float(values.get("exaggerate", 1.0))))
            y_tab += 8.0 + 4.9 * (len(net.ellipses) + 1) + 10.0
        if len(thetas) <= 36:
            from drafting.render.svg import table_size

            tables.append(_ray_table(pencil, (col_x, y_tab)))
            y_tab += table_size(tables[-1])[1] + 10.0
        notes_at = (col_x, y_tab)
        notes = _wrap(notes, area.right - col_x - 2.0)
    plate_scale = _terrain_scale(N, k)
    return Plate(
        sheet=sheet,
        title_block=title,
        scale=plate_scale,
        steps=d.steps,
        views=(ViewInfo(MAP, (N0.x, N0.y), ("x:+x", "y:-y")),),
        tables=tuple(tables),
        notes=tuple(notes),
        notes_at=notes_at,
        scale_bar=default_scale_bar(sheet, plate_scale, unit="m"),
        label_height=NET_LABEL_H,
        name="abdel-messih-map-net",
    )


def _ellipse_table(net: _Net, at: tuple[float, float], k: float) -> Table:
    """r′, the radius the ellipse is built for, and its axes as read (map cm)."""
    corr = "r′ − Δr′" if k == 1.0 else f"r′ − {k:g}Δr′"
    rows: list[tuple[str, ...]] = [("r′", corr, "y_M", "a", "b")]
    for r, rc, e in net.ellipses:
        rows.append((f"{r:g}", f"{rc:.6f}", _fmt(e["yM"]), _fmt(e["a"]), _fmt(e["b"])))
    return Table("Ellipse axes drafted and read (map cm)", tuple(rows), at=at, height=2.5, id="ellipses")


def _map_notes(
    values: dict[str, Any],
    net: _Net,
    N: float,
    k: float,
    table: dist.DistortionTable | None,
    outside: list[float],
) -> list[str]:
    c, nu, n = values["c"], values["nu"], values["n"]
    lines = [
        f"Map scale {_terrain_scale(N, 1.0).text} = n·c/h (c = {c:g} cm, ν = {nu:g}°, n = {n:g});",
        f"map cm of the paper's second equations: 1 map cm = {10.0 / k:g} mm.",
        "Each ellipse placed from its axes, drafted by steps i)–v).",
    ]
    if table is not None:
        lines.append(f"Distortion: {table.source}. Dashed: r′; solid: r′ − Δr′.")
        lines.append("Plot: Δr′ in µm as tabulated; crosses: the table's rows, rings: the net's radii.")
    lines += _exaggeration_note(values)
    horizon = float(c) / math.tan(math.radians(float(nu)))
    groups: dict[tuple[str, bool], list[float]] = {}
    for r, kind, runs in net.arcs:
        groups.setdefault((kind, bool(runs)), []).append(r)
    for (kind, drawn), rs in groups.items():
        where = "drawn as arcs inside the frame" if drawn else "outside the frame: not drawn"
        many = len(rs) > 1
        lines.append(
            f"r′ = {', '.join(f'{r:g}' for r in rs)} cm ≥ c·cot ν = {horizon:.4g} cm: "
            f"{'their maps are ' + kind + 's' if many else 'its map is a ' + kind}, "
            f"{where if many else where.replace('arcs', 'its arc')}."
        )
    lines += _outside_note(outside)
    if net.cut is not None:
        lines.append(f"Frame cut at y′ = {net.cut:.2f} cm, short of the horizon y′ = c·cot ν.")
    return lines


def _outside_note(outside: list[float]) -> list[str]:
    if not outside:
        return []
    rs = ", ".join(f"{r:g}" for r in outside)
    return [f"r′ = {rs} cm: outside the photograph frame, not drawn."]


def _nice(lo: float, hi: float, ticks: int = 5) -> tuple[float, float, float]:
    """A round tick step and the range it covers, for data in [lo, hi]."""
    span = max(hi - lo, 1e-12)
    raw = span / ticks
    k = 10 ** math.floor(math.log10(raw))
    step = next(m * k for m in (1, 2, 5, 10) if m * k >= raw)
    return math.floor(lo / step) * step, math.ceil(hi / step) * step, step


def _distortion_plot(d: Drafter, table: dist.DistortionTable, values: dict[str, Any], rect: Rect) -> None:
    """Δr′ (µm) against r′ (cm): axes with ticks, the table's points, the PCHIP curve, and the net's radii.

    The Δr′ values are data: placed by coordinates."""
    um = 1e4  # µm per cm
    r_hi = table.r_max
    d_lo = min(0.0, *(v * um for v in table.dr))
    d_hi = max(0.0, *(v * um for v in table.dr))
    x_lo, x_hi, x_step = _nice(0.0, r_hi, 5)
    y_lo, y_hi, y_step = _nice(d_lo, d_hi, 4)

    def at(r: float, dr_um: float) -> Point:
        x = rect.x + (r - x_lo) / (x_hi - x_lo) * rect.w
        y = rect.bottom - (dr_um - y_lo) / (y_hi - y_lo) * rect.h
        return Point(x, y, PLOT)

    d.segment(at(x_lo, 0.0), at(x_hi, 0.0), C.REFERENCE, "r′ [cm]")
    d.segment(at(0.0, y_lo), at(0.0, y_hi), C.REFERENCE, "Δr′ [µm]")
    v = x_lo
    while v <= x_hi + 1e-9:
        d.mark(at(v, 0.0), f"{v:g}" if v else None, C.REFERENCE)
        v += x_step
    v = y_lo
    while v <= y_hi + 1e-9:
        if abs(v) > 1e-9:
            d.mark(at(0.0, v), f"{v:g}".replace("-", "−"), C.REFERENCE)
        v += y_step
    samples = 120
    curve = tuple(at(r_hi * i / samples, table(r_hi * i / samples) * um) for i in range(samples + 1))
    d.draw(Polyline(curve), C.RESULT)
    for r, dr in zip(table.r, table.dr, strict=True):
        d.mark(at(r, dr * um), None, C.GIVEN)
    for r in values["radii"]:
        if r <= r_hi:
            d.mark(at(r, table(r) * um), None, C.RESULT)


def build_image_net_overlay(
    values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock
) -> Plate:
    """``abdel-messih-image-net-overlay``: the image net with ``overlay=true``, for film."""
    return build_image_net({**values, "overlay": True}, sheet, scale, title)
