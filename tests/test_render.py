"""Rendered output: the SVG's structure, the PDF's pages and scale, PNG pixels against goldens,
byte-identical output across processes, step series, atomic writes and import cost."""

from __future__ import annotations

import hashlib
import io
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from drafting.core.geometry import Circle, Line, Point, Segment
from drafting.core.record import replace
from drafting.render import build_outputs
from drafting.render.sample import sample_plate
from drafting.render.svg import dash_array, layout_plate, render_series, render_svg, weight
from drafting.sheet import Scale, ScaleBar, Sheet, TitleBlock, default_scale_bar
from drafting.sheet.plate import Plate, ViewInfo
from drafting.tools.steps import Element, LineClass, Step
from plates.output import write_all, write_atomic, write_plate

NS = "{http://www.w3.org/2000/svg}"
INK = "{http://www.inkscape.org/namespaces/inkscape}"
ROOT = Path(__file__).resolve().parent.parent
C = LineClass


def tiny_plate() -> Plate:
    """A small A4 plate for the exact SVG golden."""
    sheet = Sheet("A4", "portrait")
    scale = Scale(2.0, "1:2")
    p, q = Point(60, 80), Point(150, 120)
    s1 = Step(
        1,
        "Given: the segment PQ.",
        (
            Element(Segment(p, q), C.GIVEN, 1, "1.1", "h_ρ"),
            Element(p, C.GIVEN, 1, "1.2", "P′"),
            Element(q, C.GIVEN, 1, "1.3", "Q″"),
        ),
    )
    s2 = Step(
        2,
        "A circle about Q and an axis.",
        (
            Element(Circle(q, 25.0), C.CONSTRUCTION, 2, "2.1", "Γ_1"),
            Element(Segment(Point(40, 150), Point(170, 150)), C.AXIS, 2, "2.2"),
            Element(Point(125, 120), C.RESULT, 2, "2.3", "(P₁)"),
        ),
    )
    return Plate(
        sheet=sheet,
        title_block=TitleBlock(title="Tiny plate", source="test", drawing_number="T-1"),
        scale=scale,
        steps=(s1, s2),
        highlight_step=2,
        views=(ViewInfo("plan", (60.0, 150.0), ("Y:+x", "X:+y"), 150.0),),
        scale_bar=default_scale_bar(sheet, scale, "mm"),
        name="tiny",
    )


@pytest.fixture(scope="module")
def sample_svg() -> str:
    return render_svg(sample_plate())


@pytest.fixture(scope="module")
def sample_root(sample_svg: str) -> ET.Element:
    return ET.fromstring(sample_svg)


def labels(root: ET.Element) -> list[tuple[str, float, float, float, float]]:
    out = []
    for el in root.iter():
        if "label" in (el.get("class") or "").split():
            x, y, w, h = (float(v) for v in el.get("data-bbox", "").split(","))
            out.append((el.get("data-text", ""), x, y, w, h))
    return out


# --- SVG structure -------------------------------------------------------------------------


def test_size_and_viewbox_in_mm(sample_root: ET.Element) -> None:
    assert sample_root.get("width") == "420mm" and sample_root.get("height") == "297mm"
    assert sample_root.get("viewBox") == "0 0 420 297"
    assert sample_root.get("data-scale") == "1:5"


@pytest.mark.parametrize(
    ("size", "orientation"),
    [("A4", "portrait"), ("A4", "landscape"), ("A2", "portrait"), ("A0", "landscape")],
)
def test_every_sheet_size(size: str, orientation: str) -> None:
    s = Sheet(size, orientation)  # type: ignore[arg-type]
    root = ET.fromstring(
        render_svg(replace(tiny_plate(), sheet=s, scale_bar=default_scale_bar(s, Scale(2.0, "1:2"))))
    )
    assert root.get("width") == f"{s.width:g}mm" and root.get("height") == f"{s.height:g}mm"
    assert root.get("viewBox") == f"0 0 {s.width:g} {s.height:g}"


def test_views_on_the_root(sample_root: ET.Element) -> None:
    assert sample_root.get("data-view-plan-origin") == "60,125"
    assert sample_root.get("data-view-plan-axes") == "Y:+x,X:+y"
    assert sample_root.get("data-view-elevation-axes") == "Y:+x,Z:-y"
    assert sample_root.get("data-view-elevation-ground-line-y") == "125"


def test_stroke_widths_and_dashes_per_line_class(sample_root: ET.Element) -> None:
    seen = set()
    for g in sample_root.iter(NS + "g"):
        cls = g.get("class")
        if cls in {c.value for c in LineClass} and g.get(INK + "groupmode") == "layer":
            c = LineClass(cls)
            seen.add(c)
            assert float(g.get("stroke-width", "0")) == weight(c)
            dash = g.get("stroke-dasharray")
            if c is C.HIDDEN:
                assert dash == "2.75 1"  # 12d, 3d with d = 0.25 mm, less/more one d for the round caps
            elif c is C.AXIS:
                assert dash == "5.75 1 0.025 1"
            elif c is C.FOLD:
                assert dash == "5.75 1 0.025 1 0.025 1"  # ISO 128 type 05: long dash, two dots
            elif c is C.AUXILIARY:
                assert dash == "0.025 1"  # dotted: a dot of 0.1d, drawn round by its caps, every 4.1d
            else:
                assert dash is None
    assert seen == set(LineClass) - {C.RECALL}  # the sample draws every class but recall lines
    assert weight(C.GIVEN) == 2 * weight(C.CONSTRUCTION) == 0.5
    assert weight(C.GIVEN, 0.7) == 0.7 and weight(C.HIDDEN, 0.7) == 0.35
    assert weight(C.RESULT, 0.5) == 0.7 and weight(C.RESULT, 0.7) == 0.98  # extra wide: 1.4 × wide
    assert dash_array(C.HIDDEN, 0.7) == pytest.approx((12 * 0.35 - 0.35, 3 * 0.35 + 0.35))
    assert sample_root.get("stroke-linecap") == "round" and sample_root.get("stroke-linejoin") == "round"


def test_greyscale_distinguishes_given_construction_result(sample_root: ET.Element) -> None:
    def lum(colour: str) -> float:
        r, g, b = (int(colour[i : i + 2], 16) for i in (1, 3, 5))
        return 0.299 * r + 0.587 * g + 0.114 * b

    stroke = {
        g.get("class"): g.get("stroke") for g in sample_root.iter(NS + "g") if g.get("data-step") is None
    }
    cols = {}
    for g in sample_root.iter(NS + "g"):
        if g.get("class") in ("given", "result", "construction") and not g.get("id", "").startswith("step-4"):
            cols[g.get("class")] = g.get("stroke")
    assert stroke is not None
    assert lum(cols["given"]) < 10  # black
    assert 60 < lum(cols["result"]) < 110  # dark, yet lighter than the given lines
    from drafting.render.svg import HIGHLIGHT

    assert lum(HIGHLIGHT) < 90  # the highlighted step still prints dark


def test_layers_per_step_and_class(sample_root: ET.Element) -> None:
    steps = [g for g in sample_root.iter(NS + "g") if g.get("class") == "step"]
    assert [g.get("data-step") for g in steps] == ["1", "2", "3", "4"]
    for g in steps:
        assert g.get(INK + "groupmode") == "layer"
        assert g.get(INK + "label", "").startswith(f"Step {g.get('data-step')} — ")
        subs = [c for c in g if c.tag == NS + "g"]
        assert subs and all(c.get(INK + "groupmode") == "layer" for c in subs)
    assert steps[3].get("data-highlight") == "true"
    assert "The trace circle Γ₁" in steps[1].get(INK + "label", "")


def test_labels_inside_frame_disjoint_and_tall_enough(sample_root: ET.Element) -> None:
    lbls = labels(sample_root)
    texts = [t for t, *_ in lbls]
    for t in ("A″", "B′", "(A)", "(P₁)", "P₁", "Γ_1", "h_ρ", "v_ρ", "ν", "φ", "θ", "ε", "x₁"):
        assert t in texts
    for t, x, y, w, h in lbls:
        assert x >= 20 and y >= 10 and x + w <= 410 and y + h <= 287, t
        if re.search(r"[A-Z0-9]", t):
            assert h >= 2.5, t
    for i, a in enumerate(lbls):
        for b in lbls[i + 1 :]:
            ox = min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1])
            oy = min(a[2] + a[4], b[2] + b[4]) - max(a[2], b[2])
            assert ox <= 0 or oy <= 0, (a[0], b[0])


def test_label_groups_are_searchable(sample_root: ET.Element) -> None:
    for g in sample_root.iter(NS + "g"):
        if g.get("class") == "label":
            assert g.get("aria-label") == g.get("data-text")
            title = g.find(NS + "title")
            assert title is not None and title.text == g.get("data-text")


def test_labels_are_near_their_elements(sample_root: ET.Element) -> None:
    pts = {
        el.get("data-label"): (float(el.get("data-x", 0)), float(el.get("data-y", 0)))
        for el in sample_root.iter()
        if el.get("data-x")
    }
    boxes = {t: (x, y, w, h) for t, x, y, w, h in labels(sample_root)}
    for name, (px, py) in pts.items():
        x, y, w, h = boxes[name]
        gap = math_hypot(max(x - px, 0, px - x - w), max(y - py, 0, py - y - h))
        assert gap < 12, name


def math_hypot(a: float, b: float) -> float:
    return float((a * a + b * b) ** 0.5)


def test_labelled_points_carry_their_sheet_position(sample_root: ET.Element) -> None:
    plate = sample_plate()
    want = {
        e.label: e.shape for s in plate.steps for e in s.elements if e.label and isinstance(e.shape, Point)
    }
    got = {el.get("data-label"): el for el in sample_root.iter() if el.get("data-x") is not None}
    assert set(got) == set(want)
    for name, p in want.items():
        assert float(got[name].get("data-x", "nan")) == pytest.approx(p.x, abs=5e-4)
        assert float(got[name].get("data-y", "nan")) == pytest.approx(p.y, abs=5e-4)


def test_no_text_no_external_references_no_scripts(sample_svg: str, sample_root: ET.Element) -> None:
    assert not list(sample_root.iter(NS + "text"))
    assert not re.findall(r'href="(?!#)', sample_svg)
    assert "<script" not in sample_svg and "url(" not in sample_svg
    assert "<image" not in sample_svg and "@import" not in sample_svg


def test_ids_unique_and_stable(sample_root: ET.Element) -> None:
    ids = [el.get("id") for el in sample_root.iter() if el.get("id")]
    assert len(ids) == len(set(ids))
    assert "e-1.1" in ids and "e-3.2" in ids and "label-3.2" in ids and "step-4" in ids
    # the ids depend on the elements, not on how many documents were made before
    again = ET.fromstring(render_svg(sample_plate()))
    assert [el.get("id") for el in again.iter() if el.get("id")] == ids


_COORD_ATTRS = (
    "x",
    "y",
    "x1",
    "y1",
    "x2",
    "y2",
    "cx",
    "cy",
    "r",
    "rx",
    "ry",
    "width",
    "height",
    "data-x",
    "data-y",
)


def test_coordinates_rounded_to_a_micrometre(sample_root: ET.Element) -> None:
    for el in sample_root.iter():
        vals = [el.get(a) for a in _COORD_ATTRS] + [el.get("d"), el.get("points"), el.get("data-bbox")]
        for v in vals:
            for n in re.findall(r"\d+\.\d+", v or ""):
                assert len(n.split(".")[1]) <= 3, (el.tag, n)


def test_user_text_is_escaped() -> None:
    title = 'Plate <one> & "two" \x01'
    p = replace(tiny_plate(), title_block=TitleBlock(title=title, author="O'Brien & Co"))
    svg = render_svg(p)
    root = ET.fromstring(svg)
    assert root.findtext(NS + "title") == 'Plate <one> & "two" \ufffd'
    assert any(el.get("aria-label") == "O'Brien & Co" for el in root.iter())


def test_infinite_lines_are_clipped_to_the_drawing_area() -> None:
    line = Element(Line(Point(100, 100), Point(101, 100.5)), C.CONSTRUCTION, 1, "1.9")
    p = tiny_plate()
    p = replace(p, steps=(replace(p.steps[0], elements=(*p.steps[0].elements, line)), p.steps[1]))
    root = ET.fromstring(render_svg(p))
    el = next(e for e in root.iter(NS + "line") if e.get("id") == "e-1.9")
    a = p.area
    xs = sorted(float(el.get(k, "nan")) for k in ("x1", "x2"))
    assert xs == pytest.approx([a.x, a.right], abs=1e-3)


def test_dimension_elements_get_arrowheads(sample_root: ET.Element) -> None:
    dims = [g for g in sample_root.iter(NS + "g") if g.get("class") == "reading"]
    assert len(dims) == 5
    for g in dims:
        heads = [p for p in g if p.get("class") == "arrowhead"]
        assert heads and heads[0].get("stroke") == "none"


def test_scale_bar_in_the_svg(sample_root: ET.Element) -> None:
    [bar] = [g for g in sample_root.iter(NS + "g") if g.get("class") == "scale-bar"]
    ml, lm = float(bar.get("data-model-length", "0")), float(bar.get("data-length-mm", "0"))
    assert (ml, lm) == (500.0, 100.0)
    xs = []
    for r in bar.iter(NS + "rect"):
        xs += [float(r.get("x", "0")), float(r.get("x", "0")) + float(r.get("width", "0"))]
    assert max(xs) - min(xs) == pytest.approx(100.0, abs=1e-3)


def test_step_numbers_tables_notes(sample_root: ET.Element) -> None:
    marks = [g for g in sample_root.iter(NS + "g") if g.get("class") == "step-number"]
    assert [g.get("data-step") for g in marks] == ["1", "2", "3", "4"]
    [table] = [g for g in sample_root.iter(NS + "g") if g.get("class") == "table"]
    assert table.get("id") == "readings"
    notes = [g for g in sample_root.iter(NS + "g") if g.get("class") == "notes"]
    assert notes and any(el.get("aria-label") == "Distortion exaggerated ×1000" for el in notes[0].iter())
    lay = layout_plate(sample_plate())
    area = sample_plate().area
    assert area.contains(lay.tables[0]) and lay.notes is not None and area.contains(lay.notes)
    assert not lay.tables[0].intersects(lay.notes)


def test_golden_svg(regen_goldens: bool, goldens: Path) -> None:
    svg = render_svg(tiny_plate())
    path = goldens / "tiny.svg"
    if regen_goldens:
        path.write_text(svg, encoding="utf-8")
    assert path.read_text(encoding="utf-8") == svg, "SVG output changed: check it, then --regen-goldens"


# --- step series ---------------------------------------------------------------------------


def test_step_series_pages() -> None:
    plate = sample_plate()
    pages = render_series(plate)
    assert len(pages) == 4
    boxes: dict[str, str] = {}
    for k, svg in enumerate(pages, 1):
        root = ET.fromstring(svg)
        assert root.get("data-steps") == ",".join(str(i) for i in range(1, k + 1))
        assert root.get("data-highlight-step") == str(k)
        assert any(t.get("aria-label") == f"Sheet: {k}/4" for t in root.iter())
        for g in root.iter(NS + "g"):
            if g.get("class") == "label":
                # a label never moves from one page to the next
                assert boxes.setdefault(g.get("data-for", ""), g.get("data-bbox", "")) == g.get("data-bbox")
    with pytest.raises(ValueError):
        plate.prefix(5)


# --- PDF -----------------------------------------------------------------------------------


def _pdf_reader(data: bytes):  # type: ignore[no-untyped-def]
    import pypdf

    return pypdf.PdfReader(io.BytesIO(data))


def test_pdf_page_is_the_sheet() -> None:
    from drafting.render.pdf import render_pdf

    data = render_pdf(sample_plate())
    r = _pdf_reader(data)
    assert len(r.pages) == 1
    box = r.pages[0].mediabox
    assert float(box.width) == pytest.approx(420 / 25.4 * 72, abs=0.01)  # 1190.55 pt
    assert float(box.height) == pytest.approx(297 / 25.4 * 72, abs=0.01)  # 841.89 pt
    meta = r.metadata
    assert meta is not None and meta.title == "Sample plate: every shape, class and label"
    # no clock time: reportlab's invariant mode writes one fixed date (2000-01-01) or none
    for key in ("/CreationDate", "/ModDate"):
        assert meta.get(key) in (None, "D:20000101000000+00'00'")


def test_pdf_a4_portrait_page() -> None:
    from drafting.render.pdf import render_pdf

    box = _pdf_reader(render_pdf(tiny_plate())).pages[0].mediabox
    assert (float(box.width), float(box.height)) == pytest.approx((595.28, 841.89), abs=0.01)


def test_series_pdf_has_a_page_per_step() -> None:
    from drafting.render.pdf import docs_to_pdf, render_series_pdf

    data = render_series_pdf(sample_plate())
    r = _pdf_reader(data)
    assert len(r.pages) == 4
    assert all(float(p.mediabox.width) == pytest.approx(1190.55, abs=0.01) for p in r.pages)
    with pytest.raises(ValueError):
        docs_to_pdf([])


def _fills_and_strokes(
    data: bytes,
) -> tuple[list[tuple[float, float, float, float]], list[tuple[float, float, float, float]]]:
    """Rectangles (x0, y0, x1, y1 in pt, page space) of the ``re`` operators, split by fill and stroke."""
    from pypdf.generic import ContentStream

    r = _pdf_reader(data)
    page = r.pages[0]
    ops = ContentStream(page.get_contents(), r).operations
    ctm = (1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    stack = []
    pending: list[tuple[float, float, float, float]] = []
    fills, strokes = [], []

    def apply(m: tuple[float, ...], x: float, y: float) -> tuple[float, float]:
        a, b, c, d, e, f = m
        return a * x + c * y + e, b * x + d * y + f

    for operands, op in ops:
        if op == b"q":
            stack.append(ctm)
        elif op == b"Q":
            ctm = stack.pop()
        elif op == b"cm":
            a2, b2, c2, d2, e2, f2 = (float(v) for v in operands)
            a, b, c, d, e, f = ctm
            ctm = (
                a2 * a + b2 * c,
                a2 * b + b2 * d,
                c2 * a + d2 * c,
                c2 * b + d2 * d,
                e2 * a + f2 * c + e,
                e2 * b + f2 * d + f,
            )
        elif op == b"re":
            x, y, w, h = (float(v) for v in operands)
            (x0, y0), (x1, y1) = apply(ctm, x, y), apply(ctm, x + w, y + h)
            pending.append((min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1)))
        elif op in (b"f", b"f*", b"F"):
            fills += pending
            pending = []
        elif op in (b"S", b"s"):
            strokes += pending
            pending = []
        elif op == b"n":
            pending = []
    return fills, strokes


def test_a_100_mm_scale_bar_measures_100_mm_in_the_pdf() -> None:
    from drafting.render.pdf import render_pdf

    sheet = Sheet("A3", "landscape")
    scale = Scale(5.0, "1:5")
    plate = Plate(sheet, TitleBlock("Scale bar"), scale, scale_bar=ScaleBar(500.0, 40.0, 200.0, "mm"))
    fills, strokes = _fills_and_strokes(render_pdf(plate))
    pt = 72 / 25.4
    bar_h = 2.0 * pt
    filled = [f for f in fills if abs((f[3] - f[1]) - bar_h) < 0.01]
    assert len(filled) == 3  # five segments, three of them filled
    span = (max(f[2] for f in filled) - min(f[0] for f in filled)) / pt
    assert span == pytest.approx(100.0, abs=0.005)
    [outline] = [s for s in strokes if abs((s[3] - s[1]) - bar_h) < 0.01]
    assert (outline[2] - outline[0]) / pt == pytest.approx(100.0, abs=0.005)
    assert outline[0] / pt == pytest.approx(40.0, abs=0.005)  # at its place on the sheet


# --- PNG -----------------------------------------------------------------------------------


def _image(data: bytes):  # type: ignore[no-untyped-def]
    from PIL import Image

    return Image.open(io.BytesIO(data)).convert("RGB")


def changed_pixels(a: bytes, b: bytes, threshold: int = 48) -> int:
    """How many pixels differ by more than ``threshold`` in any channel (a count, not a mean)."""
    from PIL import ImageChops

    ia, ib = _image(a), _image(b)
    assert ia.size == ib.size
    diff = ImageChops.difference(ia, ib).convert("L").point(lambda v: 255 if v > threshold else 0)
    return int(sum(diff.histogram()[255:]))


def test_png_size_and_white_background() -> None:
    from drafting.render.png import render_png

    img = _image(render_png(tiny_plate(), dpi=150))
    assert img.size == (1240, 1754)  # A4 at 150 dpi
    assert img.getpixel((3, 3)) == (255, 255, 255)
    from PIL import Image

    raw = Image.open(io.BytesIO(render_png(tiny_plate(), dpi=30)))
    assert raw.mode == "RGBA" and raw.getpixel((2, 2)) == (255, 255, 255, 255)  # opaque white


@pytest.mark.parametrize(
    ("name", "make", "dpi"),
    [("sample-a3-60dpi.png", sample_plate, 60), ("tiny-a4-75dpi.png", tiny_plate, 75)],
)
def test_png_golden(name: str, make, dpi: int, regen_goldens: bool, goldens: Path) -> None:  # type: ignore[no-untyped-def]
    from drafting.render.png import render_png

    png = render_png(make(), dpi=dpi)
    path = goldens / name
    if regen_goldens:
        path.write_bytes(png)
    n = changed_pixels(path.read_bytes(), png)
    assert n <= 25, f"{n} pixels changed against {name}: check the output, then --regen-goldens"


def test_pixel_count_notices_a_missing_line(goldens: Path) -> None:
    from drafting.render.png import render_png

    plate = sample_plate()
    s1 = plate.steps[0]
    without = replace(
        plate, steps=(replace(s1, elements=s1.elements[:1] + s1.elements[2:]), *plate.steps[1:])
    )
    n = changed_pixels(render_png(plate, dpi=60), render_png(without, dpi=60))
    assert n > 60  # one 95 mm wide line missing


# --- determinism ---------------------------------------------------------------------------

_DIGEST = """
import hashlib, sys
sys.path.insert(0, {root!r})
from drafting.render.sample import sample_plate
from drafting.render.svg import render_svg, render_series
from drafting.render.pdf import render_pdf, render_series_pdf
from drafting.render.png import svg_to_png
p = sample_plate()
svg = render_svg(p)
for data in (svg.encode(), render_pdf(p), render_series_pdf(p), svg_to_png(svg, 40)):
    print(hashlib.sha256(data).hexdigest())
"""


def test_bytes_identical_across_processes_and_hash_seeds() -> None:
    code = _DIGEST.format(root=str(ROOT))
    outs = []
    for seed in ("0", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        res = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
        )
        outs.append(res.stdout.split())
    assert len(outs[0]) == 4 and outs[0] == outs[1]
    assert outs[0][0] == hashlib.sha256(render_svg(sample_plate()).encode()).hexdigest()


def test_import_cost_stays_low() -> None:
    code = (
        "import sys; import drafting.sheet.plate, drafting.render.svg;"
        "print(' '.join(m for m in ('cairosvg', 'cairocffi', 'svgwrite', 'numpy', 'shapely', 'HersheyFonts') if m in sys.modules))"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert res.stdout.strip() == ""


# --- writing files -------------------------------------------------------------------------


def test_build_outputs_names() -> None:
    files = build_outputs(sample_plate(), "sample", ("svg", "pdf"), series=True)
    assert sorted(files) == [
        "sample-step-1.svg",
        "sample-step-2.svg",
        "sample-step-3.svg",
        "sample-step-4.svg",
        "sample.pdf",
    ]
    files = build_outputs(tiny_plate(), "tiny", ("svg", "png"), dpi=20)
    assert sorted(files) == ["tiny.png", "tiny.svg"]
    from drafting.core.errors import UserError

    with pytest.raises(UserError, match="tiff"):
        build_outputs(tiny_plate(), "tiny", ("svg", "tiff"))


def test_write_plate(tmp_path: Path) -> None:
    paths = write_plate(tiny_plate(), tmp_path / "out", "tiny", ("svg", "pdf"))
    assert [p.name for p in paths] == ["tiny.svg", "tiny.pdf"]
    assert (tmp_path / "out" / "tiny.svg").read_text(encoding="utf-8") == render_svg(tiny_plate())
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["tiny.pdf", "tiny.svg"]


def test_atomic_write_leaves_the_old_file_on_failure(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    target = tmp_path / "plate.svg"
    write_atomic(target, "old")
    assert target.read_text() == "old"

    def boom(src: object, dst: object) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError, match="disk full"):
        write_atomic(target, "new")
    monkeypatch.undo()
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["plate.svg"]  # no temporary file left


def test_failed_build_touches_no_file(tmp_path: Path) -> None:
    a, b = tmp_path / "a.svg", tmp_path / "b.pdf"
    write_all({a: "old a", b: b"old b"})
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("x")
    with pytest.raises(OSError):
        write_all({a: "new a", blocker / "c.png": b"new c", b: b"new b"})
    assert a.read_text() == "old a" and b.read_bytes() == b"old b"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.svg", "b.pdf", "not-a-dir"]


def test_merged_strokes_look_the_same() -> None:
    from drafting.render.png import svg_to_png

    plate = sample_plate()
    merged = render_svg(plate, merge_strokes=True)
    assert 'class="merged"' in merged and len(merged) < len(render_svg(plate))
    assert changed_pixels(svg_to_png(render_svg(plate), 60), svg_to_png(merged, 60)) <= 5


def test_non_finite_coordinates_are_refused_with_the_element() -> None:
    bad = Element(Segment(Point(10, 10), Point(float("nan"), 20)), C.CONSTRUCTION, 1, "1.7", "k")
    p = tiny_plate()
    p = replace(p, steps=(replace(p.steps[0], elements=(*p.steps[0].elements, bad)),))
    with pytest.raises(ValueError, match=r"element 1\.7 \(step 1, label 'k'\)"):
        render_svg(p)
