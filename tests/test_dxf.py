"""The DXF backend (:mod:`drafting.render.dxf`), read back with ezdxf.

The drawings are read back from the text the backend writes: ``audit()`` clean; nothing on layer
0; a layer per step and line class with the ISO 128 lineweight, linetype and colour of its class;
every labelled point at its model coordinates (sheet mm × model units per mm, y up from the
sheet's lower edge), for a 1:1 plate in mm and for plates in other units; the labels as text
where they were placed; OA of Fig. 5 measuring c; the paper-space sheet with its viewport at the
plate's scale. The model space is rendered by ezdxf's drawing add-on (its SVG backend, then
cairosvg: no new dependency) and compared with cairosvg's rendering of the plate's SVG without
sheet and labels: at most :data:`TOLERANCE` of the inked pixels may differ by more than one pixel
of position, while the same comparison with the last step missing must exceed it.
"""

from __future__ import annotations

import io
import os
import re
import shutil
import subprocess
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from drafting.core.record import replace

ezdxf = pytest.importorskip("ezdxf", reason="ezdxf is not installed: pip install -e '.[dev]'")

from drafting.core.geometry import Point  # noqa: E402
from drafting.render import dxf  # noqa: E402
from drafting.render import model as m  # noqa: E402
from drafting.render.html import document  # noqa: E402
from drafting.render.scene import layout_plate, scene  # noqa: E402
from drafting.render.style import COLOURS, rgb  # noqa: E402
from drafting.render.svg import emit  # noqa: E402
from drafting.sheet import Sheet, TitleBlock  # noqa: E402
from drafting.sheet.plate import Plate  # noqa: E402
from drafting.tools.steps import LineClass  # noqa: E402
from plates.catalogue import PLATES  # noqa: E402

#: the share of inked pixels (either image) farther than one pixel from ink in the other image
TOLERANCE = 0.002  # measured (HS): 0.02 % against the SVG, 0.54 % against it without step 9
DPI = 50


@cache
def plate(name: str) -> Plate:
    pdef = PLATES[name]
    c = pdef.construction
    values: dict[str, Any] = dict(c.defaults) if c is not None else {}
    sheet = Sheet(pdef.sheet, pdef.orientation) if pdef.sheet else None  # type: ignore[arg-type]
    return pdef.load()(values, sheet, None, TitleBlock(pdef.title, pdef.name, pdef.source))


@cache
def dxf_text(name: str) -> str:
    files = dxf.backend(plate(name), name, dpi=150, series=False)
    assert list(files) == [f"{name}.dxf"]
    text = files[f"{name}.dxf"]
    assert isinstance(text, str)
    return text


def read(name: str) -> Any:
    return ezdxf.read(io.StringIO(dxf_text(name)))


def model_xy(p: Plate, x: float, y: float) -> tuple[float, float]:
    """Where the module docstring says a sheet point goes: (k·x, k·(H − y)), or, for a plate
    with a model origin (x₀, y₀) (a map's N), (k·(x − x₀), k·(y₀ − y))."""
    k = p.scale.model_per_mm
    x0, y0 = p.model_origin or (0.0, p.sheet.height)
    return k * (x - x0), k * (y0 - y)


def test_backend_signature_and_determinism() -> None:
    a = dxf.backend(plate("hashish-shebl"), "hs", dpi=150, series=True)
    b = dxf.backend(plate("hashish-shebl"), "hs", dpi=72, series=False)
    assert list(a) == ["hs.dxf"]
    assert a == b  # no clock, no random GUID in the header
    text = a["hs.dxf"]
    assert isinstance(text, str)
    assert "$TDUPDATE" in text
    # through the format table, sharing the layout with the other backends of the build
    from drafting.render import build_outputs

    built = build_outputs(plate("hashish-shebl"), "hs", ["svg", "dxf"], series=True)
    assert built["hs.dxf"] == text


@pytest.mark.parametrize("name", ["hashish-shebl", "abdel-messih-axes", "hashish-shebl-fig4"])
def test_audit_clean_r2013_metric(name: str) -> None:
    doc = read(name)
    auditor = doc.audit()
    assert not auditor.has_errors, [str(e) for e in auditor.errors]
    assert not auditor.fixes, [str(f) for f in auditor.fixes]
    assert doc.dxfversion >= "AC1027"  # R2013
    assert doc.header["$MEASUREMENT"] == 1


def test_units_follow_the_scale() -> None:
    # HS is drawn 1:1 at one model unit a mm; the AM image net 1:1 at 0.1 units a mm (cm);
    # the map net 1:10000 at 10 units a mm (m)
    assert read("hashish-shebl").header["$INSUNITS"] == 4
    assert read("abdel-messih-axes").header["$INSUNITS"] == 5
    assert read("abdel-messih-map-net").header["$INSUNITS"] == 6
    assert dxf.model_unit("1:1", 2.0) == 0  # 2 mm a unit: no DXF unit


def test_nothing_on_layer_0() -> None:
    doc = read("hashish-shebl")
    on0 = [(lay.name, e.dxftype()) for lay in doc.layouts for e in lay if e.dxf.layer == "0"]
    assert on0 == []
    assert len(doc.modelspace()) > 100


@pytest.mark.parametrize("name", ["hashish-shebl", "hashish-shebl-fig4"])
def test_layers_per_step_and_class(name: str) -> None:
    p = plate(name)
    doc = read(name)
    wanted = {(e.step, e.cls) for s in p.steps for e in s.elements}
    names = {layer.dxf.name for layer in doc.layers}
    step_layers = {n for n in names if re.fullmatch(r"S\d\d-[A-Z]+", n)}
    doc_m = document(p)[0]
    subs = {
        (sub.step, sub.cls or "labels")
        for lay in doc_m.layers
        if lay.kind == "step"
        for sub in lay.items
        if isinstance(sub, m.Layer)
    }
    assert {(step, cls.value) for step, cls in wanted} <= subs
    assert step_layers == {f"S{step:02d}-{what.upper()}" for step, what in subs}
    for step, cls in wanted:
        layer = doc.layers.get(f"S{step:02d}-{cls.value.upper()}")
        expected_w = {LineClass.RESULT: 70, LineClass.GIVEN: 50}.get(cls, 25)  # extra wide, wide, thin
        assert layer.dxf.lineweight == expected_w, (layer.dxf.name, layer.dxf.lineweight)
        expected_lt = {LineClass.HIDDEN: "DASHED", LineClass.AXIS: "DASHDOT", LineClass.AUXILIARY: "DOT"}.get(
            cls, "Continuous"
        )
        assert layer.dxf.linetype == expected_lt, layer.dxf.name
        assert layer.rgb == tuple(round(255 * c) for c in rgb(COLOURS[cls])), layer.dxf.name
    for lt in ("DASHED", "DASHDOT", "DOT"):
        assert lt in doc.linetypes


def test_dashed_entities_scaled_to_the_sheet() -> None:
    # fig. 4 has hidden lines and an axis at 1.25:1, the plate auxiliary (dotted) lines at 1:1:
    # the dashes have their ISO length on paper
    seen = set()
    for name in ("hashish-shebl-fig4", "hashish-shebl"):
        p = plate(name)
        doc = read(name)
        k = document(p)[1].model_per_mm
        assert doc.header["$LTSCALE"] == 1.0
        assert doc.header["$PSLTSCALE"] == 0
        for e in doc.modelspace():
            layer = doc.layers.get(e.dxf.layer)
            lt = layer.dxf.linetype
            if lt in ("DASHED", "DASHDOT", "DOT") and e.dxftype() in ("LINE", "ARC", "LWPOLYLINE"):
                d = layer.dxf.lineweight / 100
                dash = {"DASHED": 12 * d / 1.27, "DASHDOT": 24 * d / 2.54, "DOT": 4.1 * d / 0.508}[lt]
                assert e.dxf.ltscale == pytest.approx(dash * k, rel=1e-5), e.dxf.layer
                seen.add(lt)
    assert seen == {"DASHED", "DASHDOT", "DOT"}


def _labelled_points(p: Plate) -> list[tuple[str, int, LineClass, float, float]]:
    return [
        (e.label, e.step, e.cls, e.shape.x, e.shape.y)
        for s in p.steps
        for e in s.elements
        if e.label and isinstance(e.shape, Point)
    ]


@pytest.mark.parametrize("name", ["hashish-shebl", "abdel-messih-axes", "demo"])
def test_labelled_points_at_model_coordinates(name: str) -> None:
    p = plate(name)
    doc = read(name)
    found: dict[tuple[str, str], Any] = {}
    for e in doc.modelspace().query("POINT"):
        if e.has_xdata(dxf.APPID):
            _id, label = (t.value for t in e.get_xdata(dxf.APPID))
            found[(label, e.dxf.layer)] = e.dxf.location
    expected = _labelled_points(p)
    assert expected
    for label, step, cls, x, y in expected:
        loc = found[(label, f"S{step:02d}-{cls.value.upper()}")]
        X, Y = model_xy(p, x, y)
        assert loc.x == pytest.approx(X, abs=1e-9) and loc.y == pytest.approx(Y, abs=1e-9), label


def test_labels_are_text_where_placed() -> None:
    p = plate("hashish-shebl")
    doc = read("hashish-shebl")
    layout = layout_plate(p)
    style = doc.styles.get(dxf.STYLE)
    assert style.dxf.font == dxf.FONT
    texts = {}
    assert len(doc.modelspace().query("MTEXT")) == 0
    for e in doc.modelspace().query("TEXT"):
        if e.has_xdata(dxf.APPID):
            texts[e.get_xdata(dxf.APPID)[0].value] = e
    by_id = {e.id: (s.number, e) for s in p.steps for e in s.elements}
    assert len(layout.labels) > 20
    for lab in layout.labels.values():
        t = texts[lab.id]
        step, _ = by_id[lab.id]
        assert t.dxf.layer == f"S{step:02d}-LABELS"
        assert t.dxf.style == dxf.STYLE
        X, Y = model_xy(p, lab.x, lab.y)
        assert t.dxf.text == dxf.dxf_text(lab.text)
        assert t.get_align_enum().name == "MIDDLE_CENTER"
        at = t.dxf.align_point
        assert t.dxf.height == pytest.approx(lab.height * p.scale.model_per_mm)
        assert (at.x, at.y) == pytest.approx((X, Y), abs=1e-9), lab.text
    # the markup and the characters LibreCAD's fonts lack are written on the line, in ASCII
    assert dxf.dxf_text("h_ρ") == "hρ"
    assert dxf.dxf_text("x_{12}") == "x12"
    assert dxf.dxf_text("P₁″") == 'P1"'
    assert dxf.dxf_text("X_P₁") == "XP1"
    assert dxf.dxf_text("A′ −5 H|1") == "A' -5 H/1"
    assert "hρ" in {t.dxf.text for t in doc.modelspace().query("TEXT")}


def test_oa_of_fig5_measures_c() -> None:
    # step 8 draws the true length of OA on the plan: the right triangle's hypotenuse from O′
    from constructions.hashish_shebl import solver

    p = plate("hashish-shebl")
    doc = read("hashish-shebl")
    c = solver.solve(PLATES["hashish-shebl"].construction.defaults)["c"]  # type: ignore[union-attr]
    o1 = next((x, y) for label, _s, _c, x, y in _labelled_points(p) if label == "O′")
    O = ezdxf.math.Vec3(*model_xy(p, *o1))
    lines = [
        e
        for e in doc.modelspace().query('LINE[layer=="S08-CONSTRUCTION"]')
        if e.dxf.start.isclose(O, abs_tol=1e-9) or e.dxf.end.isclose(O, abs_tol=1e-9)
    ]
    assert len(lines) == 1
    length = lines[0].dxf.start.distance(lines[0].dxf.end)
    assert length == pytest.approx(c, rel=1e-9)
    reading = next(r for s in p.steps for r in s.readings if r.name == "c")
    assert reading.step == 8 and length == pytest.approx(reading.value, rel=1e-12)


@pytest.mark.parametrize("name", ["hashish-shebl", "abdel-messih-map-net"])
def test_paper_space_sheet_and_viewport(name: str) -> None:
    p = plate(name)
    doc = read(name)
    k = p.scale.model_per_mm
    W, H = p.sheet.width, p.sheet.height
    layout = doc.paperspace(f"{p.sheet.size} {p.sheet.orientation}")
    assert (layout.dxf.paper_width, layout.dxf.paper_height) == pytest.approx((W, H))
    vps = [v for v in layout.query("VIEWPORT") if v.dxf.id != 1]  # id 1: the layout's own
    assert len(vps) == 1
    vp = vps[0]
    assert vp.dxf.layer == "VIEWPORT"
    assert (vp.dxf.width, vp.dxf.height) == pytest.approx((W, H))
    assert vp.dxf.view_height == pytest.approx(k * H)  # one paper mm shows k model units
    centre = model_xy(p, W / 2, H / 2)  # the viewport shows the sheet's middle
    assert (vp.dxf.view_center_point.x, vp.dxf.view_center_point.y) == pytest.approx(centre)
    layers = {e.dxf.layer for e in layout}
    assert {"SHEET", "ANNOTATIONS", "VIEWPORT"} <= layers
    texts = {e.dxf.text for e in layout.query('TEXT[layer=="SHEET"]')}
    assert p.title_block.title in texts
    # the frame: a closed polyline of 0.7 mm around the drawing space
    frames = [e for e in layout.query('LWPOLYLINE[layer=="SHEET"]') if e.closed and e.dxf.lineweight >= 50]
    assert frames
    if name == "hashish-shebl":
        assert any(t.dxf.text == "24.976" for t in layout.query('TEXT[layer=="ANNOTATIONS"]'))


@pytest.mark.parametrize("name", sorted(PLATES))
def test_every_catalogue_plate_builds(name: str) -> None:
    doc = read(name)
    assert not doc.audit().has_errors
    assert len(doc.modelspace()) > 0
    assert all(e.dxf.layer != "0" for lay in doc.layouts for e in lay)


# --- rendered pixels -------------------------------------------------------------------------


def _ink(png: bytes) -> np.ndarray:
    """The image's grey levels (0 black … 255 white)."""
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=np.int16)


def _dilate(a: np.ndarray) -> np.ndarray:
    out = a.copy()
    out[1:, :] |= a[:-1, :]
    out[:-1, :] |= a[1:, :]
    out[:, 1:] |= out[:, :-1].copy()
    out[:, :-1] |= out[:, 1:].copy()
    return out


#: a pixel is ink below INK; the other image "has it" when it shows a trace (below TRACE) within
#: one pixel: a thin grey line on a pixel row renders 159 in one renderer and 161 in the other
INK, TRACE = 160, 224


def changed_share(a: np.ndarray, b: np.ndarray) -> float:
    """The share of inked pixels (in either image) with no trace of ink within one pixel in the other."""
    assert a.shape == b.shape
    ia, ib = a < INK, b < INK
    changed = (ia & ~_dilate(b < TRACE)) | (ib & ~_dilate(a < TRACE))
    return float(changed.sum()) / max(1, int((ia | ib).sum()))


def _reference(p: Plate, upto: int | None = None) -> bytes:
    """cairosvg's PNG of the plate's step layers without labels (the DXF's model space)."""
    from drafting.render.png import svg_to_png

    doc = scene(p)
    steps = [layer for layer in doc.layers if layer.kind == "step"][:upto]
    layers = tuple(
        replace(layer, items=tuple(s for s in layer.items if isinstance(s, m.Layer) and s.kind != "labels"))
        for layer in steps
    )
    return svg_to_png(emit(replace(doc, layers=layers)), DPI)


def _dxf_render(p: Plate, doc: Any) -> bytes:
    import cairosvg
    from ezdxf.addons.drawing import Frontend, RenderContext, config, layout, svg

    for layer in doc.layers:  # the views' line work only (detail views: their own DETAIL_* layers)
        if layer.dxf.name.endswith("-LABELS") or layer.dxf.name.startswith("DETAIL"):
            layer.off()
    k = p.scale.model_per_mm
    W, H = p.sheet.width, p.sheet.height
    backend = svg.SVGBackend()
    cfg = config.Configuration(
        background_policy=config.BackgroundPolicy.WHITE, color_policy=config.ColorPolicy.COLOR
    )
    Frontend(RenderContext(doc), backend, config=cfg).draw_layout(doc.modelspace())
    page = layout.Page(W, H, layout.Units.mm, margins=layout.Margins.all(0))
    box = ezdxf.math.BoundingBox2d([model_xy(p, 0.0, H), model_xy(p, W, 0.0)])
    text = backend.get_string(page, settings=layout.Settings(fit_page=False, scale=1 / k), render_box=box)
    out = cairosvg.svg2png(bytestring=text.encode(), dpi=DPI, background_color="white")
    assert isinstance(out, bytes)
    return out


def test_model_space_renders_like_the_svg() -> None:
    p = plate("hashish-shebl")
    got = _ink(_dxf_render(p, read("hashish-shebl")))
    want = _ink(_reference(p))
    assert got.shape == want.shape
    share = changed_share(got, want)
    assert share < TOLERANCE, f"{share:.3%} of the inked pixels differ (tolerance {TOLERANCE:.1%})"
    # the comparison sees a step missing: without step 9 the SVG differs by more
    fewer = _ink(_reference(p, upto=len(p.steps) - 1))
    assert changed_share(got, fewer) > TOLERANCE
    assert changed_share(got, fewer) > 2 * share


def test_dxf_bytes_identical_across_hash_seeds(tmp_path: Path) -> None:
    """ezdxf adds its CLASS records from a set: the writer orders them, so the hash seed of the
    process does not change the file."""
    import os
    import subprocess
    import sys

    outs = []
    for seed in ("1", "999"):
        out = tmp_path / seed
        env = dict(os.environ, PYTHONHASHSEED=seed)
        subprocess.run(
            [sys.executable, "-m", "plates", "build", "demo", "--format", "dxf", "--out", str(out)],
            check=True,
            env=env,
            capture_output=True,
        )
        outs.append((out / "demo.dxf").read_bytes())
    assert outs[0] == outs[1]


# -- outside readers: LibreCAD ---------------------------------------------------------------------

LFF = Path("/usr/share/librecad/fonts/iso3098.lff")
READERS = ("hashish-shebl", "true-length", "skew-lines", "abdel-messih-axes", "hashish-shebl-fig1")


def _texts(doc: Any) -> set[str]:
    out: set[str] = set()
    for layout in [doc.modelspace(), *doc.layouts]:
        for t in layout.query("TEXT MTEXT"):
            out.add(t.dxf.text if t.dxftype() == "TEXT" else t.text)
    return out


@pytest.mark.skipif(not LFF.is_file(), reason="LibreCAD's fonts are not installed (apt install librecad)")
@pytest.mark.parametrize("name", READERS)
def test_every_character_is_in_librecads_font(name: str) -> None:
    """LibreCAD draws ◆ for a character its font lacks: every TEXT is in iso3098.lff's glyphs."""
    import re

    glyphs = {int(h, 16) for h in re.findall(r"^\[#?([0-9A-Fa-f]{4,5})\]", LFF.read_text("utf-8"), re.M)}
    missing = {ch for text in _texts(read(name)) for ch in text if ch != " " and ord(ch) not in glyphs}
    assert not missing, "".join(sorted(missing))


def test_header_extents_and_limits_are_the_sheet() -> None:
    p = plate("hashish-shebl")
    doc = read("hashish-shebl")
    k = p.scale.model_per_mm
    w, h = k * p.sheet.width, k * p.sheet.height
    assert tuple(doc.header["$EXTMIN"])[:2] == (0.0, 0.0)
    assert tuple(doc.header["$EXTMAX"])[:2] == pytest.approx((w, h))
    assert tuple(doc.header["$LIMMAX"]) == pytest.approx((w, h))
    assert tuple(doc.header["$PLIMMAX"]) == pytest.approx((p.sheet.width, p.sheet.height))


@pytest.mark.skipif(
    shutil.which("librecad") is None, reason="LibreCAD is not installed (apt install librecad)"
)
def test_librecad_prints_the_plate_to_an_a3_pdf(tmp_path: Path) -> None:
    src = tmp_path / "hs.dxf"
    src.write_text(dxf_text("hashish-shebl"), encoding="utf-8")
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen", "XDG_RUNTIME_DIR": str(tmp_path)}
    subprocess.run(
        ["librecad", "dxf2pdf", "-a", str(src)], cwd=tmp_path, env=env, capture_output=True, timeout=120
    )
    pdf = tmp_path / "hs.pdf"
    assert pdf.is_file() and pdf.stat().st_size > 20_000  # the drawing, not an empty page
    if shutil.which("pdfinfo"):
        info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True).stdout
        assert "(A3)" in info
