"""The pictorial figures: built from the constructions' data, cropped, labelled, deterministic.

Each figure is built with its construction's default parameters (the papers' examples) and
drawn by the figure renderer; the SVG is parsed: size in mm and a viewBox from (0, 0), every label
inside it and disjoint from the others, the papers' labels present, hidden lines where something
is hidden. The geometry is checked against the analytic modules through the labelled points'
``data-x``/``data-y`` (a parallel projection keeps collinearity and ratios along a line).
"""

from __future__ import annotations

import itertools
import math
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest

from drafting.core.errors import ParamError, UserError
from drafting.render.figure import layout_figure, parse_width, render_figure, with_width
from drafting.sheet import Sheet, TitleBlock
from plates import figures
from plates.catalogue import PLATES
from plates.cli import main

NS = "{http://www.w3.org/2000/svg}"
ROOT = Path(__file__).resolve().parent.parent
LINT = Path("/work/shared/tools/plate-lint")

FIGURES = {
    "hashish-shebl-fig1": {"O", "Z", "X", "Y", "L", "π", "π₁", "N_a", "ρ", "A", "B", "ν", "φ"},
    "hashish-shebl-fig2": {"M", "V", "T", "L", "π", "γ", "N_a", "X", "Y", "Z"},
    "hashish-shebl-fig3": {"ρ", "A", "B", "P₁", "x", "y", "x₁", "y₁", "θ", "r"},
    "hashish-shebl-fig4": {"ε", "O", "A", "P", "P₁", "c", "r"},
    "abdel-messih-fig1": {"O", "N", "H", "H′", "P", "P′", "h", "c", "ν", "x", "y", "z", "x′", "y′", "π₁"},
    "abdel-messih-fig2": {"k", "k′", "A₁", "A₂", "M", "B", "A₁′", "A₂′", "M′", "B′", "O", "H′", "y", "y′"},
}


def defaults(name: str) -> dict[str, Any]:
    c = PLATES[name].construction
    return c.defaults if c is not None else {}


def build(name: str, values: dict[str, Any] | None = None, sheet: Sheet | None = None) -> Any:
    pdef = PLATES[name]
    return pdef.load()(values or defaults(name), sheet, None, TitleBlock(pdef.title, pdef.name, pdef.source))


@pytest.fixture(scope="module")
def svgs() -> dict[str, str]:
    return {name: render_figure(build(name)) for name in FIGURES}


def labels(root: ET.Element) -> list[tuple[str, float, float, float, float]]:
    out = []
    for el in root.iter():
        if "label" in (el.get("class") or "").split() and el.get("data-bbox"):
            x, y, w, h = (float(v) for v in el.get("data-bbox", "").split(","))
            out.append((el.get("data-text") or "", x, y, w, h))
    return out


def points(root: ET.Element) -> dict[str, tuple[float, float]]:
    return {
        el.get("data-label", ""): (float(el.get("data-x", "")), float(el.get("data-y", "")))
        for el in root.iter()
        if el.get("data-x") is not None
    }


def mm(v: str | None) -> float:
    m = re.fullmatch(r"([0-9.]+)mm", v or "")
    assert m, v
    return float(m.group(1))


def test_the_catalogue_lists_the_figures_without_a_sheet() -> None:
    for name in FIGURES:
        pdef = PLATES[name]
        assert pdef.sheet == "" and not pdef.series
        assert pdef.builder.startswith("plates.figures:")


@pytest.mark.parametrize("name", FIGURES)
def test_a_figure_is_cropped_labelled_and_its_labels_are_disjoint(name: str, svgs: dict[str, str]) -> None:
    root = ET.fromstring(svgs[name])
    W, H = mm(root.get("width")), mm(root.get("height"))
    assert root.get("viewBox") == f"0 0 {root.get('width', '')[:-2]} {root.get('height', '')[:-2]}"
    assert root.get("data-figure") == "true" and root.get("data-projection")
    assert 40 < W <= 150 + 10 and 20 < H <= 200 + 10  # the natural size fits the type area
    labs = labels(root)
    texts = {t for t, *_ in labs}
    assert FIGURES[name] <= texts, f"missing labels {FIGURES[name] - texts}"
    for t, x, y, w, h in labs:
        assert x >= 0 and y >= 0 and x + w <= W and y + h <= H, f"label {t!r} outside the figure"
    for a, b in itertools.combinations(labs, 2):
        ox = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
        oy = min(a[2] + a[4], b[2] + b[4]) - max(a[2], b[2])
        assert ox <= 0 or oy <= 0, f"labels {a[0]!r} and {b[0]!r} overlap"
    # no sheet: no frame, no title block, no scale bar; lettering as paths
    assert not [el for el in root.iter() if (el.get("class") or "") in ("title-block", "scale-bar", "frame")]
    assert not list(root.iter(NS + "text"))


@pytest.mark.parametrize(
    "name", ["hashish-shebl-fig1", "hashish-shebl-fig2", "hashish-shebl-fig4", "abdel-messih-fig1"]
)
def test_what_lies_behind_is_dashed(name: str, svgs: dict[str, str]) -> None:
    root = ET.fromstring(svgs[name])
    hidden = [g for g in root.iter(NS + "g") if g.get("class") == "hidden"]
    assert hidden and all(g.get("stroke-dasharray") for g in hidden)
    assert sum(len(list(g)) for g in hidden) >= 1


def test_the_planes_are_shaded(svgs: dict[str, str]) -> None:
    root = ET.fromstring(svgs["hashish-shebl-fig1"])
    fills = [el for el in root.iter(NS + "polygon") if el.get("class") == "fill"]
    assert len(fills) >= 4  # π₁, π in two pieces (cut along N_a's trace), ρ
    assert all(el.get("stroke") == "none" and el.get("fill", "").startswith("#") for el in fills)


def test_figure_geometry_agrees_with_the_analytic_solution(svgs: dict[str, str]) -> None:
    from constructions.hashish_shebl import analytic

    sol = analytic.solve_vector(60.0, 40.0, (40.0, 30.0, 42.5), 45.0, (8.1, -16.4))
    # Fig. 3 is ρ in true shape, x to the right, y up: P₁ − A is (x, y) at the figure's scale
    root = ET.fromstring(svgs["hashish-shebl-fig3"])
    pts = points(root)
    k = 1.0 / float(root.get("data-model-per-mm", ""))
    (ax, ay), (px, py) = pts["A"], pts["P₁"]
    xy = ((px - ax) / k, -(py - ay) / k)
    th = math.radians(sol.theta_deg)
    x = sol.x1 * math.cos(th) + sol.y1 * math.sin(th)
    y = sol.y1 * math.cos(th) - sol.x1 * math.sin(th)
    assert xy == pytest.approx((x, y), abs=2e-3)  # coordinates are written to 0.001 mm
    assert math.hypot(*xy) == pytest.approx(sol.r, abs=2e-3)
    # Fig. 1: B and O on the vertical Z axis; Fig. 4: O, A and P₁, P on their lines
    p1 = points(ET.fromstring(svgs["hashish-shebl-fig1"]))
    assert p1["B"][0] == pytest.approx(p1["O"][0], abs=2e-3) == pytest.approx(p1["L"][0], abs=2e-3)
    p4 = points(ET.fromstring(svgs["hashish-shebl-fig4"]))
    assert _collinear(p4["P"], p4["O"], p4["P₁"])


def test_abdel_messih_images_lie_on_the_rays_from_O(svgs: dict[str, str]) -> None:
    pts = points(ET.fromstring(svgs["abdel-messih-fig2"]))
    for g in ("A₁", "A₂", "M", "B"):
        assert _collinear(pts["O"], pts[g + "′"], pts[g]), g
    pts = points(ET.fromstring(svgs["abdel-messih-fig1"]))
    assert _collinear(pts["O"], pts["P′"], pts["P"])
    assert _collinear(pts["O"], pts["H′"], pts["H"])


def _collinear(a: tuple[float, float], b: tuple[float, float], c: tuple[float, float]) -> bool:
    cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return abs(cross) / max(math.dist(a, c), 1e-9) < 5e-3


def test_two_builds_are_byte_identical(svgs: dict[str, str]) -> None:
    for name in ("hashish-shebl-fig1", "abdel-messih-fig2"):
        assert render_figure(build(name)) == svgs[name]


def test_identical_across_processes_and_hash_seeds(tmp_path: Path) -> None:
    outs = []
    for seed in ("1", "2"):
        out = tmp_path / seed
        subprocess.run(
            [
                sys.executable,
                "-m",
                "plates",
                "build",
                "hashish-shebl-fig4",
                "--format",
                "svg",
                "--out",
                str(out),
            ],
            cwd=ROOT,
            check=True,
            capture_output=True,
            env={"PYTHONHASHSEED": seed, "PATH": "/usr/bin:/bin"},
        )
        outs.append((out / "hashish-shebl-fig4.svg").read_bytes())
    assert outs[0] == outs[1]


def test_width_120mm_scales_the_figure_to_the_column(tmp_path: Path) -> None:
    assert (
        main(["build", "hashish-shebl-fig2", "--format", "svg", "--width", "120mm", "--out", str(tmp_path)])
        == 0
    )
    root = ET.parse(tmp_path / "hashish-shebl-fig2.svg").getroot()
    assert root.get("width") == "120mm"
    assert root.get("viewBox", "").split()[:3] == ["0", "0", "120"]
    W, H = 120.0, mm(root.get("height"))
    labs = labels(root)
    assert labs and all(x >= 0 and x + w <= W and y >= 0 and y + h <= H for _, x, y, w, h in labs)
    # the lettering keeps its height: labels as tall as at the natural size
    natural = labels(ET.fromstring(render_figure(build("hashish-shebl-fig2"))))
    assert {t: h for t, *_, h in labs} == {t: h for t, *_, h in natural}


def test_width_forms_and_errors() -> None:
    assert parse_width("120mm") == 120.0
    assert parse_width("12cm") == 120.0
    assert parse_width("4in") == pytest.approx(101.6)
    assert parse_width(" 90 ") == 90.0
    with pytest.raises(UserError, match="give a length"):
        parse_width("wide")
    with pytest.raises(UserError, match="20 mm to 1000 mm"):
        parse_width("5mm")
    plate = build("hashish-shebl-fig3")
    narrow = layout_figure(with_width(plate, 60.0))
    assert narrow.width == 60.0
    assert (
        main(["build", "hashish-shebl", "--width", "120mm", "--format", "svg", "--out", "/nonexistent"]) == 2
    )


def test_with_a_sheet_a_figure_is_a_plate_with_a_title_block(tmp_path: Path) -> None:
    p = build("abdel-messih-fig1", sheet=Sheet("A4", "landscape"))
    assert p.figure is None and p.sheet.size == "A4"
    assert p.notes and p.notes[0].startswith("Pictorial: ")
    assert (
        main(["build", "hashish-shebl-fig3", "--sheet", "A4", "--format", "svg", "--out", str(tmp_path)]) == 0
    )
    root = ET.parse(tmp_path / "hashish-shebl-fig3.svg").getroot()
    assert root.get("width") == "297mm" and root.get("data-figure") is None


@pytest.mark.skipif(not LINT.exists() or shutil.which("python3") is None, reason="plate-lint not available")
def test_plate_lint_figure_passes(tmp_path: Path, svgs: dict[str, str]) -> None:
    files = []
    for name, svg in svgs.items():
        f = tmp_path / f"{name}.svg"
        f.write_text(svg, encoding="utf-8")
        files.append(str(f))
    out = subprocess.run([str(LINT), "--figure", *files], capture_output=True, text=True)
    assert out.returncode == 0, out.stdout


def test_terrain_defaults_and_errors() -> None:
    assert figures.hashish_shebl._terrain({"a": 0.0, "b": 0.0}) == figures.TERRAIN_AB
    assert figures.hashish_shebl._terrain({"a": 0.2, "b": 0.0}) == (0.2, 0.0)
    with pytest.raises(ParamError, match="no trace triangle"):
        build("hashish-shebl-fig2", {**defaults("hashish-shebl-fig2"), "a": 0.3, "b": 0.0})
    with pytest.raises(ParamError, match="not an ellipse"):
        build("abdel-messih-fig2", {**defaults("abdel-messih-fig2"), "radii": (25.0,)})


def test_other_parameters_draw_other_figures() -> None:
    v = {**defaults("hashish-shebl-fig1"), "nu": 70.0, "phi": 30.0, "a": 0.2, "b": -0.1}
    a = render_figure(build("hashish-shebl-fig1", v))
    assert a != render_figure(build("hashish-shebl-fig1"))
    assert {"O", "A", "B", "N_a"} <= {t for t, *_ in labels(ET.fromstring(a))}
