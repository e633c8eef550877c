"""Abdel-Messih plates: the axis construction, the image net (and its film overlay), the map net.

Structure of the SVG (sizes in mm, labels disjoint and inside the frame, lettering as outlines),
the notes a plate must carry (non-ellipse radii, the exaggeration factor), the scale convention,
results re-measured from the SVG, and byte-identical output.
"""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from constructions.abdel_messih import analytic as am
from constructions.abdel_messih import check, solver
from constructions.abdel_messih import construction as cn
from constructions.params import resolve
from drafting.core.errors import ParamError, UserError
from drafting.core.geometry import Polyline, Segment
from drafting.render.svg import render_series, render_svg
from drafting.sheet import Sheet, TitleBlock, parse_scale
from drafting.sheet.plate import Plate
from drafting.tools.steps import LineClass
from plates import abdel_messih as pam
from plates.catalogue import PLATES

ROOT = Path(__file__).resolve().parents[1]
NS = "{http://www.w3.org/2000/svg}"
BUILDERS = {
    "abdel-messih-axes": pam.build_axes,
    "abdel-messih-image-net": pam.build_image_net,
    "abdel-messih-map-net": pam.build_map_net,
}
ISO = {"A0": (841, 1189), "A1": (594, 841), "A2": (420, 594), "A3": (297, 420), "A4": (210, 297)}


def values(**kw: str) -> dict[str, Any]:
    return resolve(pam.SPECS, kw)


def test_specs() -> None:
    """The plates' keys: the solver's, image_rays (θ′ every 10° by default) and overlay."""
    keys = [s.key for s in pam.SPECS]
    assert keys[: len(solver.SPECS)] == [s.key for s in solver.SPECS]
    assert keys[len(solver.SPECS) :] == ["image_rays", "overlay"]
    assert values()["image_rays"] == cn.EVERY_10 == tuple(10.0 * i for i in range(36))


def build(name: str, scale: str = "auto", sheet: Sheet | None = None, **kw: str) -> Plate:
    """Build a plate in memory with ``kw`` as ``--param`` strings (the plate's default sheet)."""
    pdef = PLATES[name]
    sh = sheet or Sheet(pdef.sheet, pdef.orientation)  # type: ignore[arg-type]
    vals = values(**kw)
    solver.validate(vals)
    return BUILDERS[name](vals, sh, parse_scale(scale), TitleBlock(pdef.title, name, pdef.source))


_CACHE: dict[tuple[str, tuple[tuple[str, str], ...]], tuple[Plate, str]] = {}


def plate_svg(name: str, **kw: str) -> tuple[Plate, str]:
    key = (name, tuple(sorted(kw.items())))
    if key not in _CACHE:
        p = build(name, "auto", None, **kw)
        _CACHE[key] = (p, render_svg(p))
    return _CACHE[key]


def labels(root: ET.Element) -> list[tuple[str, float, float, float, float]]:
    out = []
    for el in root.iter():
        if "label" in (el.get("class") or "").split() and el.get("data-bbox"):
            x, y, w, h = (float(t) for t in el.get("data-bbox", "").split(","))
            out.append((el.get("data-text", ""), x, y, w, h))
    return out


def points(root: ET.Element) -> dict[str, tuple[float, float]]:
    out: dict[str, tuple[float, float]] = {}
    for el in root.iter():
        if el.get("data-label") and el.get("data-x"):
            out.setdefault(
                el.get("data-label", ""), (float(el.get("data-x", "")), float(el.get("data-y", "")))
            )
    return out


def ratio(root: ET.Element) -> float:
    m = re.fullmatch(r"([0-9.]+):([0-9.]+)", root.get("data-scale", ""))
    assert m
    return float(m.group(2)) / float(m.group(1))


# -- structure, for every plate -----------------------------------------------------------------------


PLATE_CASES = [
    ("abdel-messih-axes", {}),
    ("abdel-messih-axes", {"radii": "25"}),
    ("abdel-messih-image-net", {}),
    ("abdel-messih-image-net", {"overlay": "true"}),
    ("abdel-messih-map-net", {}),
    ("abdel-messih-map-net", {"distortion": "aviogon-infrared-laboratory", "exaggerate": "20"}),
    ("abdel-messih-map-net", {"distortion": "usgs-osl3221-wild-rc30-uag", "exaggerate": "2000"}),
    ("abdel-messih-map-net", {"radii": "2,6,14,19,20,25", "nu": "45"}),
]


@pytest.mark.parametrize(("name", "kw"), PLATE_CASES, ids=lambda v: v if isinstance(v, str) else ",".join(v))
def test_svg_structure(name: str, kw: dict[str, str]) -> None:
    plate, svg = plate_svg(name, **kw)
    root = ET.fromstring(svg)
    W, H = plate.sheet.width, plate.sheet.height
    assert root.get("width") == f"{W:g}mm" and root.get("height") == f"{H:g}mm"
    assert root.get("viewBox") == f"0 0 {W:g} {H:g}"
    assert tuple(sorted((W, H))) == ISO[plate.sheet.size]
    assert not [el for el in root.iter() if el.tag == NS + "text"], "lettering must be outlines"
    labs = labels(root)
    assert len(labs) >= 5
    for text, x, y, w, h in labs:
        assert x >= 20 and y >= 10 and x + w <= W - 10 and y + h <= H - 10, text
    for i in range(len(labs)):
        for j in range(i + 1, len(labs)):
            a, b = labs[i], labs[j]
            ox = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
            oy = min(a[2] + a[4], b[2] + b[4]) - max(a[2], b[2])
            assert not (ox > 0 and oy > 0 and ox * oy > 0.05), (a[0], b[0])
    widths = {float(w) for w in re.findall(r'stroke-width="([0-9.]+)"', svg)}
    assert {plate.line_width, plate.line_width / 2} <= widths


@pytest.mark.parametrize(
    ("name", "kw"),
    [*PLATE_CASES, ("abdel-messih-map-net", {"nu": "60", "radii": "2,4,6,8,10,11.6,14"})],
    ids=lambda v: v if isinstance(v, str) else ",".join(v),
)
def test_line_work_inside_the_frame(name: str, kw: dict[str, str]) -> None:
    from drafting.sheet.layout import shape_points

    plate, _ = plate_svg(name, **kw)
    f = plate.sheet.frame
    for s in plate.steps:
        for e in s.elements:
            if e.shape.view == "sheet":  # the centring marks' inner ends (a label keep-out)
                continue
            for x, y in shape_points(e.shape):
                assert f.x < x < f.right and f.y < y < f.bottom, (s.number, e.id, e.label)


def test_scale_convention() -> None:
    """Image cm on a mm sheet: the bar's model length / mm length is 0.1 × the ratio; the map's
    terrain metres: 0.001 × the ratio (plate-lint accepts both factors)."""
    for name, factor, unit in (
        ("abdel-messih-image-net", 0.1, "cm"),
        ("abdel-messih-axes", 0.1, "cm"),
        ("abdel-messih-map-net", 0.001, "m"),
    ):
        _, svg = plate_svg(name)
        root = ET.fromstring(svg)
        bar = next(el for el in root.iter() if el.get("class") == "scale-bar")
        ml, lm = float(bar.get("data-model-length", "")), float(bar.get("data-length-mm", ""))
        assert ml / lm == pytest.approx(factor * ratio(root), rel=1e-9), name
        assert bar.get("data-unit") == unit
    assert ET.fromstring(plate_svg("abdel-messih-image-net")[1]).get("data-scale") == "1:1"
    assert ET.fromstring(plate_svg("abdel-messih-map-net")[1]).get("data-scale") == "1:10000"


def _check_labels(plate: Plate) -> None:
    """Labels inside the frame and disjoint, line work inside the frame."""
    from drafting.sheet.layout import shape_points

    f = plate.sheet.frame
    for s in plate.steps:
        for e in s.elements:
            if e.shape.view != "sheet":
                for x, y in shape_points(e.shape):
                    assert f.x < x < f.right and f.y < y < f.bottom, (s.number, e.id, e.label)
    root = ET.fromstring(render_svg(plate))
    W, H = plate.sheet.width, plate.sheet.height
    labs = labels(root)
    assert len(labs) >= 5
    for text, x, y, w, h in labs:
        assert x >= 20 and y >= 10 and x + w <= W - 10 and y + h <= H - 10, text
    boxes = sorted(labs, key=lambda b: b[1])
    for i, a in enumerate(boxes):
        for b in boxes[i + 1 :]:
            if b[1] >= a[1] + a[3]:
                break
            oy = min(a[2] + a[4], b[2] + b[4]) - max(a[2], b[2])
            ox = min(a[1] + a[3], b[1] + b[3]) - b[1]
            assert not (ox > 0 and oy > 0 and ox * oy > 0.05), (a[0], b[0])


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    name=st.sampled_from(sorted(BUILDERS)),
    c=st.floats(8.0, 30.0),
    nu=st.floats(3.0, 82.0),
    n=st.floats(0.2, 3.0),
    radii=st.lists(st.floats(0.2, 15.0), min_size=1, max_size=5, unique=True),
)
@example(name="abdel-messih-map-net", c=8.0, nu=3.0, n=2.0, radii=[13.0])  # the only circle crosses the frame
@example(name="abdel-messih-map-net", c=8.0, nu=3.0, n=0.5, radii=[11.5])  # the only circle touches the frame
def test_any_valid_parameters_give_a_legible_plate(
    name: str, c: float, nu: float, n: float, radii: list[float]
) -> None:
    kw = {"c": f"{c}", "nu": f"{nu}", "n": f"{n}", "radii": ",".join(f"{r}" for r in radii)}
    _check_labels(build(name, "auto", None, **kw))


# -- the axes plate --------------------------------------------------------------------------------------


def test_axes_plate_remeasured_from_the_svg() -> None:
    plate, svg = plate_svg("abdel-messih-axes")
    root = ET.fromstring(svg)
    pts = points(root)
    cm = float(root.get("data-model-per-mm", ""))  # model cm per sheet mm
    assert cm == pytest.approx(0.1 * ratio(root))
    nx, ny = (float(v) for v in root.get("data-view-map-origin", "").split(","))
    e = am.axes_map(20.0, math.radians(45.0), 0.5, 5.0)  # the middle radius of 1..9
    assert (pts["A₁"][0] - nx) * cm == pytest.approx(e.yA1, abs=0.01)
    assert (pts["A₂"][0] - nx) * cm == pytest.approx(e.yA2, abs=0.01)
    assert (pts["M"][0] - nx) * cm == pytest.approx(e.yM, abs=0.01)
    assert (pts["B"][1] - ny) * cm == pytest.approx(e.b, abs=0.01)
    assert math.dist(pts["M′"], pts["(B′)"]) * cm == pytest.approx(e.xB_image, abs=0.01)
    assert plate.tables[0].rows[0] == ("", "graphical")  # read on the sheet: no analytic column
    # the ray of the image pencil nearest 45° (θ′ = 40°) and its map ray, drafted and read
    row = next(r for r in plate.tables[0].rows if r[0] == "θ (θ′ = 40°)")
    assert row[1] == f"{check.eq5_map_angle(40.0, 45.0):.3f}°"
    theta = math.degrees(math.atan2(pts["R"][1] - pts["H"][1], pts["R"][0] - pts["H"][0]))
    assert theta == pytest.approx(check.eq5_map_angle(40.0, 45.0), abs=1e-3)  # re-measured: +y right, +x down


def test_axes_step_series() -> None:
    plate, _ = plate_svg("abdel-messih-axes")
    pages = render_series(plate)
    assert len(pages) == 9
    last = ET.fromstring(pages[-1])
    assert last.get("data-highlight-step") == "9"
    assert [s.get("data-step") for s in last.iter(NS + "g") if s.get("class") == "step"] == [
        str(k) for k in range(1, 10)
    ]


def test_axes_plate_says_when_k_is_not_an_ellipse() -> None:
    plate, _ = plate_svg("abdel-messih-axes", radii="25")
    assert any("hyperbola" in n for n in plate.notes)
    assert dict((r[0], r[1]) for r in plate.tables[0].rows)["conic"] == "hyperbola"


# -- the image net and its overlay ------------------------------------------------------------------------


def _ray_angles(elements: Any) -> list[float]:
    """The directions of a net's rays (its unlabelled segments; the index ticks carry the labels),
    in degrees clockwise as seen from sheet-up — from y′ towards x′ in the image, from y towards
    x in the map — in [0°, 360°)."""
    out = []
    for e in elements:
        if e.label is None and isinstance(e.shape, Segment):
            dx, dy = e.shape.q.x - e.shape.p.x, e.shape.q.y - e.shape.p.y
            out.append(math.degrees(math.atan2(dx, -dy)) % 360.0)
    return out


def _svg_ray_angles(svg: str, step: int) -> list[float]:
    """The same directions parsed from the SVG: the unlabelled lines of the step's group."""
    root = ET.fromstring(svg)
    group = next(
        el for el in root.iter(NS + "g") if el.get("class") == "step" and el.get("data-step") == f"{step}"
    )
    out = []
    for el in group.iter(NS + "line"):
        if el.get("data-label"):
            continue
        x1, y1, x2, y2 = (float(el.get(k, "")) for k in ("x1", "y1", "x2", "y2"))
        out.append(math.degrees(math.atan2(x2 - x1, -(y2 - y1))) % 360.0)
    return out


def _same_angles(got: list[float], want: list[float], tol: float) -> None:
    assert len(got) == len(want)
    for g, w in zip(got, want, strict=True):
        assert (g - w + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=tol), (g, w)


def test_image_net() -> None:
    plate, svg = plate_svg("abdel-messih-image-net")
    root = ET.fromstring(svg)
    labs = {lab[0] for lab in labels(root)}
    assert {"H′", "x′", "y′", "10°", "90°", "350°", "9"} <= labs
    # the photograph frame at 1:1: 230 mm square
    frame = next(
        e.shape for e in plate.steps[0].elements if e.cls is LineClass.GIVEN and hasattr(e.shape, "closed")
    )
    xs = [p.x for p in frame.points]  # type: ignore[union-attr]
    assert max(xs) - min(xs) == pytest.approx(230.0)
    assert plate.tables and plate.tables[0].id == "rays"
    rays = plate.steps[2].elements
    assert sum(e.label is None for e in rays) == 36  # the rays, and a lettered index tick each
    assert sum(e.label is not None for e in rays) == 36
    # the paper's net: the image rays every 10° from y′, as given (issue 6)
    _same_angles(_ray_angles(rays), [10.0 * i for i in range(36)], 1e-9)
    svg_angles = _svg_ray_angles(svg, 3)
    _same_angles(svg_angles, [10.0 * i for i in range(36)], 1e-3)  # SVG: 3 decimals
    table = plate.tables[0]
    assert table.rows[0] == ("θ′", "θ read") * 3 and "θ′ given" in table.title
    assert table.rows[1][:2] == ("0°", "0.000°") and table.rows[2][:2] == ("10°", "7.107°")
    assert any("given" in n for n in plate.notes)


def test_map_net_rays_drafted_from_the_image_rays() -> None:
    """The map net's rays through H are those of the image rays every 10°, by eq. (5) to 1e-9,
    labelled with θ as read; the same pairs as the image net's."""
    plate, svg = plate_svg("abdel-messih-map-net")
    want = [check.eq5_map_angle(10.0 * i, 45.0) for i in range(36)]
    _same_angles(_ray_angles(plate.steps[1].elements), want, 1e-9)
    labs = {lab[0] for lab in labels(ET.fromstring(svg))}
    assert {"0.0°", "7.1°", "30.7°", "90.0°"} <= labs
    rays = next(t for t in plate.tables if t.id == "rays")
    assert rays.rows == plate_svg("abdel-messih-image-net")[0].tables[0].rows
    text = " ".join(" ".join(plate.notes).split())
    assert "each drafted through the side view from its image ray θ′ (given, every 10° from 0°)" in text


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    nu=st.floats(5.0, 70.0),
    image_rays=st.lists(st.floats(-180.0, 540.0), min_size=1, max_size=4, unique=True),
)
def test_nets_rays_agree_with_eq5(nu: float, image_rays: list[float]) -> None:
    """Any image pencil: the image net draws it as given, the map net the rays drafted from it."""
    kw = {"nu": f"{nu!r}", "image_rays": ",".join(f"{t!r}" for t in image_rays)}
    image = build("abdel-messih-image-net", "auto", None, **kw)
    _same_angles(_ray_angles(image.steps[2].elements), image_rays, 1e-9)
    net = build("abdel-messih-map-net", "auto", None, **kw)
    _same_angles(_ray_angles(net.steps[1].elements), [check.eq5_map_angle(t, nu) for t in image_rays], 1e-9)


def test_map_rays_given_instead() -> None:
    """rays set (and image_rays not): the map rays are given and the image rays drafted."""
    plate = build("abdel-messih-image-net", rays="0,45,90")
    _same_angles(
        _ray_angles(plate.steps[2].elements),
        [am.eq5_image_angle(math.radians(t), math.radians(45.0)) * 180 / math.pi for t in (0, 45, 90)],
        1e-9,
    )
    assert plate.tables[0].rows[0] == ("θ", "θ′ read") * 3 and "map θ given" in plate.tables[0].title
    net = build("abdel-messih-map-net", rays="0,45,90")
    _same_angles(_ray_angles(net.steps[1].elements), [0.0, 45.0, 90.0], 1e-9)
    assert {e.label for e in net.steps[1].elements if e.label} == {"0°", "45°", "90°"}
    axes = build("abdel-messih-axes", rays="0,45,90")
    assert any(r[0] == "θ′ (θ = 45°)" for r in axes.tables[0].rows)
    for name in BUILDERS:
        with pytest.raises(ParamError, match="not both"):
            build(name, rays="0,45", image_rays="0,30")


def test_overlay_plate() -> None:
    plate, svg = plate_svg("abdel-messih-image-net", overlay="true")
    assert plate.name == "abdel-messih-image-net-overlay" and "overlay" in plate.title_block.title
    assert plate.tables == () and plate.scale.text == "1:1"
    assert any("film" in n for n in plate.notes)
    net = [e for s in plate.steps[1:] for e in s.elements]
    assert net and all(e.cls is LineClass.REFERENCE for e in net)  # thin black lines
    root = ET.fromstring(svg)
    W, H = plate.sheet.width, plate.sheet.height
    # no background: nothing fills the sheet
    for el in root.iter(NS + "rect"):
        assert not (
            el.get("fill") and float(el.get("width", 0)) >= W - 1 and float(el.get("height", 0)) >= H - 1
        )
    assert root.get("fill") == "none"
    with pytest.raises(UserError, match="overlay is 1:1"):
        build("abdel-messih-image-net", sheet=Sheet("A4", "portrait"), overlay="true")
    with pytest.raises(UserError, match="printed at 1:1"):
        build("abdel-messih-image-net", scale="1:2", overlay="true")


# -- the map net -----------------------------------------------------------------------------------------------


def test_map_net_remeasured() -> None:
    plate, svg = plate_svg("abdel-messih-map-net")
    root = ET.fromstring(svg)
    pts = points(root)
    mm_per_map_cm = 10.0 * 10000.0 / ratio(root)  # 10 mm at the paper's scale 1:10000
    assert (pts["N"][1] - pts["H"][1]) / mm_per_map_cm == pytest.approx(10.0, abs=1e-3)
    ells = [e.shape for e in plate.steps[2].elements if e.cls is LineClass.REFERENCE]
    assert len(ells) == 9
    for r, ell in zip(range(1, 10), ells, strict=True):
        a, b, _ = ell.axes()  # type: ignore[union-attr]
        want = am.axes_map(20.0, math.radians(45.0), 0.5, float(r))
        assert a / mm_per_map_cm == pytest.approx(want.a, abs=1e-9)
        assert b / mm_per_map_cm == pytest.approx(want.b, abs=1e-9)
    assert plate.notes and not any("exaggerated" in n for n in plate.notes)


@pytest.mark.parametrize("table", ["aviogon-infrared-laboratory", "usgs-osl3221-wild-rc30-uag"])
def test_map_net_with_distortion(table: str) -> None:
    plate, svg = plate_svg("abdel-messih-map-net", distortion=table, exaggerate="20")
    kinds = [e.cls for e in plate.steps[2].elements]
    assert kinds.count(LineClass.HIDDEN) == 9 and kinds.count(LineClass.REFERENCE) == 9
    assert any("exaggerated ×20" in n for n in plate.notes)
    assert any(e.shape.view == "plot" for e in plate.steps[3].elements)  # the curve Δr′(r′)
    labs = {lab[0] for lab in labels(ET.fromstring(svg))}
    assert {"r′ [cm]", "Δr′ [µm]"} <= labs
    assert 'aria-label="Δr′ exaggerated ×20:"' in svg


def test_map_net_reports_every_radius_it_does_not_draw_as_an_ellipse() -> None:
    plate, _ = plate_svg("abdel-messih-map-net", radii="2,6,14,19,20,25", nu="45")
    text = " ".join(" ".join(plate.notes).split())
    assert "parabola" in text and "hyperbola" in text and "19" in text
    # with a larger tilt, circles inside the frame map to hyperbola arcs drawn inside the footprint
    p2 = build("abdel-messih-map-net", nu="60", radii="4,8,11.6,14")
    text2 = " ".join(" ".join(p2.notes).split())
    assert "r′ = 11.6, 14 cm ≥ c·cot ν = 11.55 cm: their maps are hyperbolas, drawn as arcs" in text2
    assert "Frame cut" in text2
    assert any(isinstance(e.shape, Polyline) and e.label == "11.6" for e in p2.steps[2].elements)


def test_map_net_forced_scale() -> None:
    plate = build("abdel-messih-map-net", scale="1:20000")
    assert plate.scale.text == "1:20000"
    with pytest.raises(UserError, match="use --scale 1:10000 or smaller"):
        build("abdel-messih-map-net", scale="1:5000")


# -- the nets drafted by the construction, without a plate -------------------------------------------------------


def test_nets_draft_without_plates_renderers_or_the_analytic_module() -> None:
    """constructions.abdel_messih.nets drafts both nets on its own: it loads no plate, no
    renderer, no shapely and no analytic module (the drawing finds its results on the sheet)."""
    code = """
import json, sys
from constructions.abdel_messih import nets
from constructions.abdel_messih.params import SPECS
from drafting.tools.instruments import Drafter
from constructions.params import resolve
v = resolve(SPECS, {"distortion": "aviogon-infrared-laboratory"})
nets.draft_image_net(Drafter(), (150.0, 150.0), 10.0, v["radii"], nets.NetRays(v))
nets.draft_map_net(Drafter(), (300.0, 400.0), 10.0, nets.map_net_data(v), nets.NetRays(v))
print(json.dumps(sorted(sys.modules)))
"""
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    loaded = json.loads(out.stdout)
    assert "constructions.abdel_messih.nets" in loaded
    bad = [
        m
        for m in loaded
        if "analytic" in m.split(".")
        or m.split(".")[0] in {"plates", "shapely", "svgwrite", "cairosvg"}
        or m.startswith("drafting.render")
    ]
    assert not bad


def _on_rect_edge(p: Any, r: Any, tol: float = 1e-9) -> bool:
    inside = r.x - tol <= p.x <= r.right + tol and r.y - tol <= p.y <= r.bottom + tol
    edge = min(abs(p.x - r.x), abs(p.x - r.right), abs(p.y - r.y), abs(p.y - r.bottom)) <= tol
    return inside and edge


def _to_edges(p: Any, edges: list[Segment]) -> float:
    """The distance (mm) from ``p`` to the nearest of the polygon's ``edges`` (as lines)."""
    return min(abs(e.line.side(p)) for e in edges)


def test_image_net_drafted_at_any_place_and_scale() -> None:
    """The image net about a given H′: circles cut at the frame, those outside it reported, the
    rays from the innermost circle to the frame at the given θ′, every other ray lettered."""
    from constructions.abdel_messih import nets
    from drafting.core.clipping import clip_circle
    from drafting.core.geometry import Arc, Circle
    from drafting.tools.instruments import Drafter

    v = values(image_rays=",".join(str(t) for t in range(0, 360, 5)))  # 72 rays
    rays = nets.NetRays(v)
    radii = [1.0, 6.0, 11.5, 14.0, 17.0]  # 11.5 touches the edges, 17 > 11.5·√2 lies outside
    d = Drafter()
    net = nets.draft_image_net(d, (123.0, 145.0), 5.0, radii, rays)  # 1:2
    assert [s.number for s in d.steps] == [1, 2, 3]
    assert (net.H1.x, net.H1.y) == (123.0, 145.0)
    assert (net.frame.w, net.frame.h) == (115.0, 115.0)  # 23 cm at 5 mm per cm
    assert net.outside == (17.0,)
    circles = [e for e in d.steps[1].elements if isinstance(e.shape, (Circle, Arc))]
    want = [p for r in radii for p in clip_circle(net.H1, r * 5.0, net.frame)]
    assert [e.shape for e in circles] == want
    assert {e.label for e in circles if e.label} == {"1", "6", "11.5", "14"}
    ray_segs = [e.shape for e in d.steps[2].elements if e.label is None]
    assert len(ray_segs) == 72
    for seg, theta in zip(ray_segs, rays.image, strict=True):
        assert isinstance(seg, Segment)
        assert math.dist((seg.p.x, seg.p.y), (net.H1.x, net.H1.y)) == pytest.approx(5.0)  # r′ = 1 cm
        assert _on_rect_edge(seg.q, net.frame)
        # θ′ clockwise (as seen) from y′, which points up the sheet
        got = math.degrees(math.atan2(seg.q.x - net.H1.x, net.H1.y - seg.q.y))
        assert (got - theta + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=1e-9)
    lettered = [e.label for e in d.steps[2].elements if e.label]
    assert lettered == [f"{t}°" for t in range(0, 360, 10)]  # 72 rays: every other one
    assert net.crowded == 0


def test_map_net_rays_and_ellipses_stay_inside_the_footprint() -> None:
    """The map net about a given N: the rays end on the frame's footprint, and every ellipse
    (cut where its circle crosses the frame) stays inside it."""
    from constructions.abdel_messih import nets
    from drafting.core.clipping import inside_convex, polygon_edges
    from drafting.core.geometry import Ellipse
    from drafting.tools.instruments import Drafter

    v = values(nu="60", radii="2,5,8,11,14")
    data = nets.map_net_data(v)
    assert data.cut is not None  # tilted far enough for the frame to be cut before the horizon
    d = Drafter()
    net = nets.draft_map_net(d, (200.0, 300.0), 10.0, data, nets.NetRays(v))
    assert [s.number for s in d.steps] == [1, 2, 3]
    assert (net.N.x, net.N.y) == (200.0, 300.0)
    frame = next(e.shape for e in d.steps[0].elements if e.label == "photograph frame")
    assert isinstance(frame, Polyline) and frame.closed
    corners = list(frame.points)
    edges = polygon_edges(corners)
    rays = [e.shape for e in d.steps[1].elements if e.label is None]
    assert len(rays) == 36
    for seg in rays:
        assert isinstance(seg, Segment)
        assert _to_edges(seg.q, edges) <= 1e-9
    pieces = [e.shape for e in d.steps[2].elements]
    assert pieces
    for piece in pieces:
        if isinstance(piece, Ellipse):
            pts = [piece.at(2 * math.pi * i / 64) for i in range(64)]
        else:
            assert isinstance(piece, Polyline)
            pts = list(piece.points)
        for p in pts:
            assert inside_convex(corners, p) or _to_edges(p, edges) <= 1e-6


# -- determinism ---------------------------------------------------------------------------------------------------


def test_byte_identical_across_runs(tmp_path: Path) -> None:
    """Two builds in this process give the same bytes, and so do two fresh processes with
    different hash seeds (the CLI's output)."""
    for name in BUILDERS:
        assert render_svg(build(name)) == render_svg(build(name)), name
    outs = []
    for seed in ("1", "12345"):
        out = tmp_path / seed
        code = (
            "import sys; from plates.cli import main;"
            f"sys.exit(main(['build', 'abdel-messih-map-net', '--format', 'svg', '--out', {str(out)!r},"
            " '--param', 'distortion=aviogon-infrared-laboratory', '--param', 'exaggerate=20']))"
        )
        env = {**os.environ, "PYTHONHASHSEED": seed}
        subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT, env=env, capture_output=True)
        outs.append((out / "abdel-messih-map-net.svg").read_bytes())
    assert outs[0] == outs[1]
