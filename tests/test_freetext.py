"""Free text in any script: the bidi runs, the shaping, the outlines, and every backend drawing them."""

from __future__ import annotations

import io
import os
import subprocess
import sys
import unicodedata
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from drafting.core.errors import FreeTextError, LetteringError, UserError
from drafting.core.record import replace
from drafting.render.sample import sample_plate
from drafting.sheet import Lettering, Sheet, TitleBlock, freetext, title_block
from drafting.sheet.paper import FilledPath

ROOT = Path(__file__).resolve().parents[1]
A3 = Sheet("A3", "landscape")

#: a name in each script (and the Latin diacritics the stroke lettering lacks)
NAMES = {
    "german": "Jürgen Groß",
    "polish": "Łucja Wróblewska",
    "danish": "Søren Ærø",
    "vietnamese": "Nguyễn Thị Ánh Tuyết",
    "greek": "Ἀριστοτέλης Σωκράτους",
    "cyrillic": "Ілля Шевченко",
    "arabic": "محمد عبد المسيح",
    "hebrew": "יעל כהן",
}


def _glyph_names(text: str) -> list[int]:
    """The glyph ids of ``text`` as shaped, in visual order (0 is .notdef)."""
    glyphs, _ = freetext._shape(freetext._prepared(text))
    return [g[0] for g in glyphs]


def _cmap_name(ch: str) -> int:
    """The glyph id the font maps ``ch`` to."""
    gid = freetext._font().hb.get_nominal_glyph(ord(ch))
    assert gid is not None, ch
    return int(gid)


SPACE = 1  # the glyph id of the space (checked below)


# --- the bidirectional runs --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "base", "levels"),
    [
        ("abc", 0, [0, 0, 0]),
        ("שלום", 1, [1, 1, 1, 1]),
        ("שלום 12", 1, [1, 1, 1, 1, 1, 2, 2]),
        ("ab אב cd", 0, [0, 0, 0, 1, 1, 0, 0, 0]),
        ("אב ab גד", 1, [1, 1, 1, 2, 2, 1, 1, 1]),
        ("عدد 12", 1, [1, 1, 1, 1, 2, 2]),  # W2: digits after Arabic letters are Arabic numbers
        ("1.5 אב", 1, [2, 2, 2, 1, 1, 1]),  # W4: one separator between digits joins them
        ("אב (c)", 1, [1, 1, 1, 1, 2, 1]),  # N1/N2: brackets between R and L take the paragraph's R
        ("ab (אב)", 0, [0, 0, 0, 0, 1, 1, 0]),
        ("אב  ", 1, [1, 1, 1, 1]),  # L1: trailing white space at the paragraph level
        ("ab ", 0, [0, 0, 0]),
        ("12 34", 0, [0, 0, 0, 0, 0]),  # no strong character: left to right
        ("אב 1-2 cd", 1, [1, 1, 1, 2, 2, 2, 1, 2, 2]),  # W4: a range of numbers stays one
        ("אב 50% cd", 1, [1, 1, 1, 2, 2, 2, 1, 2, 2]),  # W5: a terminator joins its number
        ("ab 1,5 אב", 0, [0, 0, 0, 0, 0, 0, 0, 1, 1]),  # W7: digits after Latin are Latin
        ("عدد ١٢ ab", 1, [1, 1, 1, 1, 2, 2, 1, 2, 2]),  # Arabic-Indic digits (AN) in Arabic
        ("ab - אב", 0, [0, 0, 0, 0, 0, 1, 1]),  # N2: neutrals between L and R take the paragraph's
        ("", 0, []),
        # N0: brackets enclosing a number after Hebrew go with the Hebrew, not with the Latin before
        ("abc שלום (1)", 0, [0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 1]),
        ("אב [ab] (1)", 1, [1, 1, 1, 1, 2, 2, 1, 1, 1, 2, 1]),
        ("ab (( אב", 0, [0, 0, 0, 0, 0, 0, 1, 1]),  # unpaired brackets: N1–N2 only
    ],
)
def test_bidi_levels(text: str, base: int, levels: list[int]) -> None:
    assert freetext.bidi_levels(text) == (base, levels)


def test_visual_runs_reverse_the_right_to_left_runs() -> None:
    assert freetext.visual_runs("abc") == [(0, 3, 0)]
    assert freetext.visual_runs("abc שלום def") == [(0, 4, 0), (4, 8, 1), (8, 12, 0)]
    # a number inside a right-to-left name stays left to right, on the left of what precedes it
    assert freetext.visual_runs("שלום 12") == [(5, 7, 2), (0, 5, 1)]
    assert freetext.visual_runs("محمد (s07)") == [(9, 10, 1), (6, 9, 2), (0, 6, 1)]


def test_visual_text_and_the_docstring_examples() -> None:
    import doctest

    assert freetext.visual_text("محمد (s07)") == "(s07) دمحم"
    assert freetext.visual_text("Ілля, יעל כהן") == "Ілля, ןהכ לעי"
    assert freetext.visual_text("Groß") == "Groß"
    assert doctest.testmod(freetext).failed == 0


_ALPHABET = "abZ אבגابت12 ().,-%"


@given(st.text(alphabet=_ALPHABET, max_size=30))
def test_visual_runs_partition_the_text(text: str) -> None:
    base, levels = freetext.bidi_levels(text)
    runs = freetext.visual_runs(text)
    covered = sorted(i for s, e, _ in runs for i in range(s, e))
    assert covered == list(range(len(text)))
    assert all(lv == levels[i] for s, e, lv in runs for i in range(s, e))
    assert all(base <= lv <= 2 for lv in levels)
    strong = [unicodedata.bidirectional(c) for c in text if unicodedata.bidirectional(c) in ("L", "R", "AL")]
    if not any(c in ("R", "AL") for c in strong):
        assert levels == [0] * len(text) and [r[0] for r in runs] == sorted(r[0] for r in runs)
    for i, c in enumerate(text):  # strong letters keep their own direction
        if unicodedata.bidirectional(c) == "L":
            assert levels[i] % 2 == 0
        elif unicodedata.bidirectional(c) in ("R", "AL"):
            assert levels[i] % 2 == 1


#: whole characters (a letter with its marks) of every script, digits, brackets, punctuation
_CLUSTERS = [*"aßŁøễǪ ΑωἀЖїЩ אב محمدلاي 0١()-.,", "שׁ", "e\u0301", "مُ"]


@given(st.lists(st.sampled_from(_CLUSTERS), min_size=1, max_size=24).map("".join).filter(str.strip))
def test_any_mix_of_the_scripts_sets_into_closed_outlines(text: str) -> None:
    fp = freetext.set_text(text, 50.0, 100.0, 3.5)
    assert fp == freetext.set_text(text, 50.0, 100.0, 3.5)  # deterministic
    assert 0 not in _glyph_names(text)
    adv = freetext.shaped_advance(text, 3.5)
    for contour in fp.contours:
        assert len(contour[0]) == 2 and all(len(seg) in (2, 6) for seg in contour[1:])
    if fp.contours:  # the ink lies about the advance, within a side bearing or a mark's overhang
        bx, by, bw, bh = fp.bbox
        assert bx >= 50.0 - 1.5 and bx + bw <= 50.0 + adv + 1.5
        assert by >= 100.0 - 6.0 and by + bh <= 100.0 + 2.0

    # the visual text is the text's characters rearranged, brackets possibly mirrored
    def key(t: str) -> list[str]:
        return sorted(t.translate(str.maketrans(")", "(")))

    assert key(freetext.visual_text(text)) == key(freetext._prepared(text))


@given(st.text(alphabet="אבגדהוזחטיכלמנסעפצקרשת ", min_size=1, max_size=20).map(str.strip).filter(bool))
def test_hebrew_alone_is_reversed_whole(text: str) -> None:
    assert freetext.visual_runs(text) == [(0, len(text), 1)]
    assert _glyph_names(text) == [_cmap_name(c) for c in reversed(text)]


# --- shaping and outlines ----------------------------------------------------------------------


@pytest.mark.parametrize("script", sorted(NAMES))
def test_each_script_gives_glyph_outlines_not_notdef(script: str) -> None:
    name = NAMES[script]
    glyphs = _glyph_names(name)
    assert 0 not in glyphs  # .notdef
    assert len(glyphs) >= len(name.replace(" ", "")) - 2  # Arabic lām-alif may ligate
    for g in glyphs:
        if g != SPACE:
            assert freetext._outline(g), g  # every letter has ink
    fp = freetext.set_text(name, 10.0, 50.0, 3.5)
    assert isinstance(fp, FilledPath) and fp.text == name
    assert sum(len(c) for c in fp.contours) > 10 * len(name.split())
    bx, _by, bw, bh = fp.bbox
    assert bx >= 10.0 - 0.5 and 3.0 < bh < 8.0 and bw > 5.0
    for contour in fp.contours:
        assert all(len(seg) in (2, 6) for seg in contour) and len(contour[0]) == 2


def test_right_to_left_letters_are_in_reversed_visual_order() -> None:
    hebrew = "יעל כהן"
    assert _glyph_names(hebrew) == [_cmap_name(c) for c in reversed(hebrew)]
    # Arabic: the visual order is reversed and the letters take their joining forms
    arabic = "محمد"
    shaped = _glyph_names(arabic)
    isolated = [_glyph_names(c)[0] for c in reversed(arabic)]
    assert len(shaped) == 4 and shaped != isolated
    assert all(a != b for a, b in zip(shaped, isolated, strict=True))
    # the rightmost glyph is the first letter's initial form, the leftmost the last letter's final form
    assert shaped[-1] == _cmap_name("\ufee3")  # ARABIC LETTER MEEM INITIAL FORM
    assert shaped[0] == _cmap_name("\ufeaa")  # ARABIC LETTER DAL FINAL FORM
    # its x positions grow from left to right: the first letter is drawn at the right end
    xs = [g[1] for g in freetext._shape(arabic)[0]]
    assert xs == sorted(xs)


def test_marks_ligatures_and_invisible_controls() -> None:
    # vowel points and harakat are drawn as marks, lām-alif ligates, ZWNJ breaks a join invisibly
    for text in ("שָׁלוֹם", "مُحَمَّد", "لا", "می\u200cخواهم"):
        glyphs = _glyph_names(text)
        assert 0 not in glyphs and all(freetext._outline(g) for g in glyphs if g != SPACE), text
    assert _glyph_names("لا") == [_cmap_name("\ufefb")]  # ARABIC LIGATURE LAM WITH ALEF ISOLATED FORM
    assert _glyph_names("می\u200cخواهم")[-2:] == [_cmap_name("\ufbfd"), _cmap_name("\ufee3")]  # yeh final
    for control in ("\u200c", "\u200d", "\u200e", "\u200f"):
        assert freetext.shaped_advance(f"a{control}b", 10.0) == freetext.shaped_advance("ab", 10.0)


def test_shaping_does_not_follow_the_machine_locale() -> None:
    """DejaVu Sans has Serbian and Macedonian forms of б (its locl feature): a HarfBuzz buffer
    left to guess its language takes the process's locale, so that a Serbian machine would draw
    another б. The shaper fixes the language, so every machine draws the same glyphs."""
    import uharfbuzz as hb

    def shaped(lang: str) -> list[int]:
        buf = hb.Buffer()
        buf.add_str("Обрад")
        buf.language = lang
        buf.guess_segment_properties()
        hb.shape(freetext._font().hb, buf, {})
        return [i.codepoint for i in buf.glyph_infos]

    assert shaped("sr") != shaped("und")  # the font does have the locale-dependent form
    assert _glyph_names("Обрад") == shaped("und") == [_cmap_name(c) for c in "Обрад"]


def test_a_number_in_a_right_to_left_name_reads_left_to_right() -> None:
    glyphs = _glyph_names("محمد (s07)")
    assert glyphs[:5] == [_cmap_name(c) for c in "(s07)"]  # the brackets mirrored


def test_cap_height_is_the_lettering_height() -> None:
    fp = freetext.set_text("H", 0.0, 0.0, 10.0)
    _bx, by, _bw, bh = fp.bbox
    assert by == pytest.approx(-10.0, abs=0.002) and bh == pytest.approx(10.0, abs=0.002)
    assert freetext.shaped_advance("HH", 10.0) == pytest.approx(2 * freetext.shaped_advance("H", 10.0))


@pytest.mark.parametrize("anchor", ["start", "middle", "end"])
def test_base_line_anchors(anchor: str) -> None:
    adv = freetext.shaped_advance("ŁĦ", 5.0)
    fp = freetext.set_text("ŁĦ", 100.0, 50.0, 5.0, anchor)
    left = 100.0 - {"start": 0.0, "middle": adv / 2, "end": adv}[anchor]
    assert left - 0.5 < fp.bbox[0] < left + 0.5
    assert fp.bbox[1] + fp.bbox[3] == pytest.approx(50.0, abs=0.002)  # flat feet on the base line


def test_compass_anchor_centres_the_ink() -> None:
    fp = freetext.set_text("יעל", 30.0, 40.0, 5.0, "c")
    bx, by, bw, bh = fp.bbox
    assert bx + bw / 2 == pytest.approx(30.0, abs=0.002) and by + bh / 2 == pytest.approx(40.0, abs=0.002)


def test_fit_line_cuts_in_reading_order() -> None:
    text = "جامعة الإسكندرية، كلية الهندسة، قسم الهندسة المدنية والمساحة"
    cut, h = freetext.fit_line(text, 40.0, 3.5)
    assert h == 2.5 and cut.endswith("…") and text.startswith(cut[:-1])
    assert freetext.shaped_advance(cut, h) <= 40.0
    assert freetext.fit_line("Groß", 40.0, 3.5) == ("Groß", 3.5)


# --- the refused characters ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "named"),
    [
        ("王小明", "U+738B CJK UNIFIED IDEOGRAPH-738B"),
        ("Ali 😀", "U+1F600 GRINNING FACE"),
        ("नमस्ते", "U+0928 DEVANAGARI LETTER NA"),
        ("a\ue000b", "U+E000 (private use)"),
        ("ጤና", "U+1324 ETHIOPIC SYLLABLE THEE"),
        ("x\u1ab0y", "U+1AB0 COMBINING DOUBLED CIRCUMFLEX ACCENT"),  # a mark the font lacks, on x
    ],
)
def test_characters_outside_the_font_are_refused_by_name(text: str, named: str) -> None:
    with pytest.raises(FreeTextError) as info:
        freetext.set_text(text, 0.0, 0.0, 3.5)
    message = str(info.value)
    assert named in message and "\n" not in message
    assert "Latin" in message and "Arabic" in message and "Hebrew" in message
    assert isinstance(info.value, LetteringError) and isinstance(info.value, UserError)
    with pytest.raises(FreeTextError):
        title_block(A3, TitleBlock("t", author=text))


def test_the_error_pickles() -> None:
    import pickle

    err = FreeTextError("王", ["王"], freetext.SUPPORTED)
    again = pickle.loads(pickle.dumps(err))
    assert str(again) == str(err)


# --- the title block -------------------------------------------------------------------------


def _items(group: Any) -> list[Any]:
    out = []
    for it in group.items:
        out.extend(_items(it) if hasattr(it, "items") else [it])
    return out


def _field(block: TitleBlock, fid: str) -> Any:
    group = title_block(A3, block)
    return next(g for g in group.items if getattr(g, "id", "") == f"tb-{fid}")


def test_stroke_text_stays_stroke_lettering_and_the_rest_goes_to_outlines() -> None:
    block = TitleBlock("Pièce № 3", author="Émile Müller", institution="Łódź")
    assert all(isinstance(i, Lettering) for i in _items(_field(block, "author")))
    assert all(isinstance(i, Lettering) for i in _items(_field(block, "title")))
    inst = _items(_field(block, "institution"))
    assert isinstance(inst[0], Lettering) and isinstance(inst[1], FilledPath)  # caption, value


def test_right_to_left_value_ends_at_the_field_right_edge() -> None:
    from drafting.sheet.title_block import title_block_rect

    r = title_block_rect(A3)
    inst = _items(_field(TitleBlock("t", institution="جامعة الإسكندرية"), "institution"))[1]
    author = _items(_field(TitleBlock("t", author="Jürgen Groß"), "author"))[1]
    bx, _by, bw, _bh = inst.bbox
    assert bx + bw == pytest.approx(r.right - 1.5, abs=0.6)  # the institution is the top right field
    assert author.bbox[0] == pytest.approx(r.x + 120 / 180 * r.w + 1.5, abs=0.6)


def test_a_long_value_is_fitted_to_its_field() -> None:
    from drafting.sheet.title_block import title_block_rect

    r = title_block_rect(A3)
    long = "Ἀριστοτέλης " * 12
    fp = _items(_field(TitleBlock(long), "title"))[1]
    assert isinstance(fp, FilledPath) and fp.text.endswith("…")
    assert fp.bbox[0] >= r.x and fp.bbox[0] + fp.bbox[2] <= r.right - 1.0


# --- the backends ----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def plate() -> Any:
    p = sample_plate()
    tb = replace(p.title_block, author=NAMES["arabic"], institution=NAMES["vietnamese"], title=NAMES["greek"])
    return replace(p, title_block=tb)


@pytest.fixture(scope="module")
def outputs(plate: Any) -> dict[str, bytes | str]:
    from drafting.render import build_outputs

    return build_outputs(plate, "p", ("svg", "pdf", "png", "dxf", "html"), dpi=100)


def _author_box(plate: Any) -> tuple[float, float, float, float]:
    fp = _items(_field(plate.title_block, "author"))[1]
    assert isinstance(fp, FilledPath)
    return fp.bbox


def test_svg_carries_the_names_as_filled_paths(plate: Any, outputs: dict[str, bytes | str]) -> None:
    root = ET.fromstring(str(outputs["p.svg"]))
    ns = {"s": "http://www.w3.org/2000/svg"}
    for fid, name in (
        ("author", NAMES["arabic"]),
        ("institution", NAMES["vietnamese"]),
        ("title", NAMES["greek"]),
    ):
        group = root.find(f".//s:g[@id='tb-{fid}']", ns)
        assert group is not None
        path = group.find("s:path[@class='freetext']", ns)
        assert path is not None and path.get("aria-label") == name and path.get("fill") == "#000000"
        assert path.get("stroke") == "none" and path.get("d", "").startswith("M") and "C" in path.get("d", "")
        title = path.find("s:title", ns)
        assert title is not None and title.text == name


def test_svg_with_names_is_valid_svg_1_1(outputs: dict[str, bytes | str]) -> None:
    pytest.importorskip("svgwrite.validator2", reason="svgwrite (dev extra)")
    sys.path.insert(0, str(ROOT / "tests"))
    try:
        from test_svg_valid import _problems
    finally:
        sys.path.remove(str(ROOT / "tests"))
    assert _problems(str(outputs["p.svg"])) == []


def _dark_in(grey: np.ndarray, box: tuple[float, float, float, float], px_per_mm: float) -> int:
    x, y, w, h = box
    sub = grey[
        int(y * px_per_mm) : int((y + h) * px_per_mm) + 1, int(x * px_per_mm) : int((x + w) * px_per_mm) + 1
    ]
    return int((sub < 128).sum())


def test_png_and_pdf_have_ink_where_the_name_is(plate: Any, outputs: dict[str, bytes | str]) -> None:
    from PIL import Image

    pdfium = pytest.importorskip("pypdfium2")
    box = _author_box(plate)
    k = 100 / 25.4
    png = np.asarray(Image.open(io.BytesIO(outputs["p.png"])).convert("L"))  # type: ignore[arg-type]
    doc = pdfium.PdfDocument(outputs["p.pdf"])
    pdf = np.asarray(doc[0].render(scale=100 / 72).to_pil().convert("L"))
    blank = replace(plate, title_block=replace(plate.title_block, author=""))
    from drafting.render import build_outputs

    empty = build_outputs(blank, "p", ("png",), dpi=100)["p.png"]
    png0 = np.asarray(Image.open(io.BytesIO(empty)).convert("L"))  # type: ignore[arg-type]
    area = box[2] * box[3] * k * k
    assert _dark_in(png0, box, k) == 0
    assert _dark_in(png, box, k) > 0.1 * area
    assert _dark_in(pdf, box, k) > 0.1 * area


def test_dxf_has_solid_hatches_tagged_with_the_name(plate: Any, outputs: dict[str, bytes | str]) -> None:
    import ezdxf
    from ezdxf import bbox

    doc = ezdxf.read(io.StringIO(str(outputs["p.dxf"])))
    psp = doc.paperspace("A3 landscape")
    hatches = [e for e in psp if e.dxftype() == "HATCH" and e.has_xdata("MONGE")]
    by_text: dict[str, list[Any]] = {}
    for h in hatches:
        tags = [t.value for t in h.get_xdata("MONGE")]
        if tags[0] == "freetext":
            by_text.setdefault(tags[1], []).append(h)
    assert set(by_text) == {NAMES["arabic"], NAMES["vietnamese"], NAMES["greek"]}
    ext = bbox.extents(by_text[NAMES["arabic"]])
    x, y, w, h = _author_box(plate)
    height = A3.height
    assert ext.extmin.x == pytest.approx(x, abs=0.05) and ext.extmax.x == pytest.approx(x + w, abs=0.05)
    assert ext.extmin.y == pytest.approx(height - (y + h), abs=0.05)
    assert all(hh.dxf.solid_fill == 1 for hh in by_text[NAMES["arabic"]])


def test_html_player_shows_the_names(outputs: dict[str, bytes | str]) -> None:
    html = str(outputs["p.html"])
    assert f'class="freetext" aria-label="{NAMES["arabic"]}"' in html
    assert f'<h1 dir="auto">{NAMES["greek"]}</h1>' in html  # the page's own heading: the browser's bidi


def _build(out: Path, seed: str) -> dict[str, bytes]:
    env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(ROOT)}
    argv = ["build", "demo", "--format", "svg,pdf,dxf,png", "--dpi", "50", "--out", str(out)]
    argv += ["--author", NAMES["arabic"], "--institution", NAMES["hebrew"], "--title", NAMES["vietnamese"]]
    subprocess.run([sys.executable, "-m", "plates", *argv], env=env, check=True, capture_output=True)
    return {p.name: p.read_bytes() for p in sorted(out.iterdir())}


def test_same_bytes_across_hash_seeds(tmp_path: Path) -> None:
    a = _build(tmp_path / "a", "0")
    b = _build(tmp_path / "b", "4242")
    assert sorted(a) == ["demo.dxf", "demo.pdf", "demo.png", "demo.svg"]
    assert a == b
    assert b'class="freetext"' in a["demo.svg"]


def test_the_command_line_refuses_in_one_line_and_keeps_earlier_outputs(tmp_path: Path) -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    base = [sys.executable, "-m", "plates", "build", "demo", "--format", "svg", "--out", str(tmp_path)]
    subprocess.run([*base, "--author", "Groß"], env=env, check=True, capture_output=True)
    before = (tmp_path / "demo.svg").read_bytes()
    proc = subprocess.run([*base, "--author", "Groß 王"], env=env, capture_output=True, text=True)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and "U+738B CJK UNIFIED IDEOGRAPH-738B" in proc.stderr
    assert "Traceback" not in proc.stderr
    assert (tmp_path / "demo.svg").read_bytes() == before


# --- the font --------------------------------------------------------------------------------


def test_the_shipped_font_covers_the_scripts() -> None:
    assert _cmap_name(" ") == SPACE and not freetext._outline(SPACE)
    cmap = freetext._font().unicodes
    vietnamese = "ÀÁÂÃÈÉÊÌÍÒÓÔÕÙÚÝàáâãèéêìíòóôõùúýĂăĐđĨĩŨũƠơƯư" + "".join(
        chr(c) for c in range(0x1EA0, 0x1EFA)
    )
    alphabets = {
        "vietnamese": vietnamese,
        "latin": "ßẞŁłØøÆæŒœĐđÞþðŊŋĦħıİŞşȘșȚțĞğŽžŠšČčŘřŮůŐőŰűĄąĘęĖėĮįŲųĀāĒēĪīŌōŪū",
        "greek": "".join(chr(c) for c in range(0x0391, 0x03CA) if c != 0x03A2) + "ἀἁὠᾳῶ",
        "cyrillic": "".join(chr(c) for c in range(0x0400, 0x0460)) + "ҐґҚқҢңӘәӨөҮүҰұҺһ",
        "hebrew": "".join(chr(c) for c in range(0x05D0, 0x05EB)),
        "arabic": "".join(chr(c) for c in [*range(0x0621, 0x063B), *range(0x0640, 0x064B)])
        + "٠١٢٣٤٥٦٧٨٩پچژگکی",
    }
    for script, chars in alphabets.items():
        missing = [f"U+{ord(c):04X}" for c in chars if ord(c) not in cmap]
        assert not missing, (script, missing)
    assert freetext.FONT_FILE.stat().st_size < 250_000
    licence = freetext.LICENSE_FILE.read_text(encoding="utf-8")
    assert "Bitstream Vera" in licence and "Arev" in licence


def test_the_font_and_licence_are_package_data() -> None:
    import tomllib

    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    assert "data/*.ttf" in data["drafting.sheet"] and "data/*.txt" in data["drafting.sheet"]
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert "uharfbuzz" in " ".join(project["dependencies"])
    assert "fonttools" in " ".join(project["optional-dependencies"]["dev"])  # tools/make_font.py only


def test_ascii_plates_do_not_load_the_shaper() -> None:
    code = (
        "import sys\nfrom drafting.render.sample import sample_plate\nfrom drafting.render.svg import render_svg\n"
        "render_svg(sample_plate())\nprint('uharfbuzz' in sys.modules, 'fontTools' in sys.modules)\n"
        "from drafting.sheet import freetext\nfreetext.set_text('محمد', 0, 0, 3.5)\n"
        "print('uharfbuzz' in sys.modules, 'fontTools' in sys.modules)"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    assert proc.stdout.split() == ["False", "False", "True", "False"]  # HarfBuzz alone sets the text


# --- a class from many countries -------------------------------------------------------------


def test_a_worksheet_set_for_a_class_list_in_every_script(tmp_path: Path) -> None:
    from constructions.registry import get
    from plates import worksheet as ws
    from plates import worksheet_pages

    pdfium = pytest.importorskip("pypdfium2")
    csv_text = "id,name\n" + "".join(f"s{i},{name}\n" for i, name in enumerate(NAMES.values(), 1))
    csv_text += "s9,Émilie Du Châtelet\n"  # stroke lettering, as before
    path = tmp_path / "class.csv"
    path.write_text(csv_text, encoding="utf-8")
    students = ws.read_students(path)
    assert [s.name for s in students][:8] == list(NAMES.values())
    files, variants = ws.build_worksheets(["true-length"], students, 11, A3)
    assert len(variants) == 9
    quiz = str(files["quiz.xml"])
    assert all(name in quiz for name in NAMES.values())
    k = 60 / 25.4
    for pdf_name in ("worksheets.pdf", "key.pdf"):
        doc = pdfium.PdfDocument(files[pdf_name])
        assert len(doc) == 9
        for i, student in enumerate(students):
            block = worksheet_pages._title(get("true-length"), variants[i], 11, None, pdf_name == "key.pdf")
            group = title_block(A3, block)
            value = next(g for g in group.items if getattr(g, "id", "") == "tb-author").items[1]
            assert isinstance(value, FilledPath if student.name in NAMES.values() else Lettering)
            box = value.bbox if isinstance(value, FilledPath) else None
            if box is not None:
                grey = np.asarray(doc[i].render(scale=60 / 72).to_pil().convert("L"))
                assert _dark_in(grey, box, k) > 0.05 * box[2] * box[3] * k * k, (pdf_name, student)


def test_pdf_metadata_and_text_layer_keep_the_names(outputs: dict[str, bytes | str]) -> None:
    import pypdf

    reader = pypdf.PdfReader(io.BytesIO(outputs["p.pdf"]))  # type: ignore[arg-type]
    meta = reader.metadata
    assert meta is not None and meta.author == NAMES["arabic"] and meta.title == NAMES["greek"]
    # the invisible text layer: a teacher finds a student's name in the PDF, in reading order
    text = reader.pages[0].extract_text()
    for name in (NAMES["arabic"], NAMES["vietnamese"], NAMES["greek"]):
        assert name in text, name


def test_pdftotext_finds_the_names(tmp_path: Path, outputs: dict[str, bytes | str]) -> None:
    import shutil

    if shutil.which("pdftotext") is None:
        pytest.skip("pdftotext (poppler-utils) is not installed")
    (tmp_path / "p.pdf").write_bytes(outputs["p.pdf"])  # type: ignore[arg-type]
    out = subprocess.run(
        ["pdftotext", str(tmp_path / "p.pdf"), "-"], capture_output=True, text=True, check=True
    )
    text = "".join(ch for ch in out.stdout if unicodedata.category(ch) != "Cf")  # its bidi embedding marks
    assert all(name in text for name in (NAMES["arabic"], NAMES["vietnamese"], NAMES["greek"]))


def test_a_class_list_with_an_undrawable_name_is_refused_at_its_line(tmp_path: Path) -> None:
    from plates import worksheet as ws

    path = tmp_path / "class.csv"
    path.write_text("id,name\ns1,Ada\ns2,محمد\ns3,王小明\n", encoding="utf-8")
    with pytest.raises(UserError, match=r"class\.csv: line 4: text '王小明 \(s3\)' .*U\+738B CJK") as info:
        ws.read_students(path)
    assert "\n" not in str(info.value)


def test_the_shipped_font_is_what_the_tool_makes(tmp_path: Path) -> None:
    source = Path("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
    if not source.exists():
        pytest.skip("fonts-dejavu-core (Debian) is not installed")
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import make_font
    finally:
        sys.path.remove(str(ROOT / "tools"))
    made = make_font.main(str(source), tmp_path)
    assert made.read_bytes() == freetext.FONT_FILE.read_bytes()
    assert (tmp_path / freetext.LICENSE_FILE.name).read_bytes() == freetext.LICENSE_FILE.read_bytes()


# --- tables and notes ----------------------------------------------------------------------


def test_tables_and_notes_letter_free_text_in_outlines() -> None:
    from drafting.render.scene import layout_plate, scene, table_size
    from drafting.sheet.freetext import wrap
    from drafting.sheet.plate import Table

    rows = (("wielkość", "wartość"), ("długość |AB|", "76.8"), ("الطول", "٧٦٫٨"), ("|AB|", "76.8"))
    table = Table("Wyniki — النتائج", rows, id="wyniki")
    p = sample_plate()
    p = replace(p, tables=(table,), notes=("Zniekształcenie powiększone ×1000",))
    doc = scene(p, layout_plate(p))
    groups: dict[str, Any] = {}

    def walk(items: Any) -> None:
        for it in items:
            if getattr(it, "id", None) in ("wyniki", "notes"):
                groups[it.id] = it
            walk(getattr(it, "items", ()))

    walk(doc.layers)
    cells = _items(groups["wyniki"])
    filled = {c.text: c for c in cells if isinstance(c, FilledPath)}
    stroked = {c.text for c in cells if isinstance(c, Lettering)}
    assert set(filled) == {"Wyniki — النتائج", "długość |AB|", "الطول", "٧٦٫٨"}
    assert {"76.8", "|AB|", "wielkość", "wartość"} <= stroked  # ś, ć: the stroke accents
    w, _h, cols = table_size(table)
    box = next(c for c in cells if type(c).__name__ == "Box")
    # every cell's ink inside the table; the right-to-left cell flush with its column's right edge
    for c in filled.values():
        assert box.x <= c.bbox[0] and c.bbox[0] + c.bbox[2] <= box.x + w + 1e-6
    arabic = filled["الطول"]
    assert arabic.bbox[0] + arabic.bbox[2] == pytest.approx(box.x + cols[0] - 1.2, abs=0.5)
    assert isinstance(_items(groups["notes"])[0], FilledPath)
    lines = wrap(["Narysuj rzut prostej łączącej punkty A i B, a następnie jej ślady"], 60.0, 2.5, indent="")
    assert len(lines) >= 2 and all(freetext.advance(line, 2.5) <= 60.0 for line in lines)


def test_an_outside_reader_draws_the_dxf_names_with_their_holes(
    plate: Any, outputs: dict[str, bytes | str]
) -> None:
    """ezdxf's drawing add-on (a reader of its own, not the writer's code) renders the paper space:
    the author's hatches ink about as much of their box as the PNG does (filled holes would ink far
    more, missing hatches nothing)."""
    import ezdxf
    from ezdxf.addons.drawing import Frontend, RenderContext, config, layout, svg
    from PIL import Image

    from drafting.render.png import svg_to_png

    doc = ezdxf.read(io.StringIO(str(outputs["p.dxf"])))
    backend = svg.SVGBackend()
    cfg = config.Configuration(background_policy=config.BackgroundPolicy.WHITE)
    Frontend(RenderContext(doc), backend, config=cfg).draw_layout(doc.paperspace("A3 landscape"))
    page = layout.Page(A3.width, A3.height, layout.Units.mm)
    text = backend.get_string(page, settings=layout.Settings(fit_page=False, scale=1.0))
    grey = np.asarray(Image.open(io.BytesIO(svg_to_png(text, 100))).convert("L"))
    png = np.asarray(Image.open(io.BytesIO(outputs["p.png"])).convert("L"))  # type: ignore[arg-type]
    assert grey.shape == png.shape
    k = 100 / 25.4
    for fid in ("author", "title", "institution"):
        box = _items(_field(plate.title_block, fid))[1].bbox
        ours, theirs = _dark_in(png, box, k), _dark_in(grey, box, k)
        assert theirs == pytest.approx(ours, rel=0.1), fid


@pytest.mark.parametrize("sheet", [A3, Sheet("A4", "landscape")], ids=["A3", "A4"])
@pytest.mark.parametrize("name", [*NAMES.values(), "ẠẬẶỆỊỌỘỢỤỰỴ", "جيم يقع ئج"])
def test_outline_values_keep_clear_of_their_field_lines_and_captions(sheet: Sheet, name: str) -> None:
    from drafting.sheet import lettering
    from drafting.sheet.title_block import title_block_rect

    r = title_block_rect(sheet)
    group = title_block(sheet, TitleBlock(name, author=name, institution=name))
    rows = sorted(
        {round(it.points[0][1], 3) for it in group.items if type(it).__name__ == "Stroke"} | {r.bottom}
    )
    for g in group.items:
        if getattr(g, "id", "") not in ("tb-title", "tb-author", "tb-institution"):
            continue
        caption, value = g.items
        assert isinstance(value, FilledPath)
        cap = lettering.place(caption.text, caption.x, caption.y, caption.height).bbox
        bottom = value.bbox[1] + value.bbox[3]
        line = min(y for y in rows if y > cap[1])  # the field's bottom line
        assert bottom <= line - 0.5, (g.id, bottom, line)
        assert value.bbox[1] >= cap[1] + cap[3] + 0.3, (g.id, value.bbox, cap)  # below its caption
        assert r.x + 1.0 <= value.bbox[0] and value.bbox[0] + value.bbox[2] <= r.right - 1.0
