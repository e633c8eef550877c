"""Lettering: glyph sources, metrics, subscripts, bounding boxes, the 2.5 mm floor, determinism."""

from __future__ import annotations

import re

import pytest

from drafting.sheet import lettering
from drafting.sheet.lettering import glyph, measure, runs, stroke_width, text_path

NUM = re.compile(r"-?\d+(?:\.\d+)?")


def coords(d: str) -> list[tuple[float, float]]:
    vals = [float(v) for v in NUM.findall(d.replace("h0", ""))]
    return list(zip(vals[::2], vals[1::2], strict=True))


GREEK = {  # the paper's letters and the Latin key of the Hershey 'greek' set that draws them
    "ν": "n", "φ": "f", "ρ": "r", "ε": "e", "Γ": "G", "π": "p", "α": "a", "γ": "g", "λ": "l",
    "μ": "m", "σ": "s", "ω": "w", "Δ": "D", "Θ": "Q", "Σ": "S", "Ω": "W", "Φ": "F", "ψ": "y",
}  # fmt: skip


@pytest.mark.parametrize(("ch", "key"), sorted(GREEK.items()))
def test_greek_letters_come_from_the_greek_set(ch: str, key: str) -> None:
    assert glyph(ch) == lettering._from_hershey("greek", key)
    assert glyph(ch) != glyph(key), f"{ch} must not be drawn as the Latin {key}"


def test_theta_is_drawn_and_differs_from_zero_and_script_theta() -> None:
    th = glyph("θ")
    assert th.strokes and th != glyph("0") and th != glyph("ϑ")
    assert len(th.strokes) == 2  # the oval and its bar


def test_primes_sit_at_cap_height_and_widen_the_text() -> None:
    for ch, n in (("′", 1), ("″", 2)):
        g = glyph(ch)
        assert len(g.strokes) == n
        ys = [y for s in g.strokes for _, y in s]
        assert min(ys) == pytest.approx(-1.0) and max(ys) < -0.6  # from the cap line, short
    assert measure("P″", 5)[0] > measure("P′", 5)[0] > measure("P", 5)[0]


def test_parentheses_enclose_the_letter() -> None:
    _d, (x, _, w, _) = text_path("(A)", 0, 0, 5)
    _, (ax, _, aw, _) = text_path("A", lettering.advance("(", 5), 0, 5)
    assert x < ax and x + w > ax + aw


def test_runs_parse_subscripts() -> None:
    assert runs("h_ρ") == [("h", 0), ("ρ", -1)]
    assert runs("Γ_1") == [("Γ", 0), ("1", -1)]
    assert runs("x_{12}") == [("x", 0), ("1", -1), ("2", -1)]
    assert runs("P₁") == [("P", 0), ("1", -1)]
    assert runs(r"a\_b") == [("a", 0), ("_", 0), ("b", 0)]
    assert runs("a_ b") == [("a", 0), ("_", 0), (" ", 0), ("b", 0)]
    assert runs("x²") == [("x", 0), ("2", 1)]


def test_unicode_and_underscore_subscripts_draw_the_same() -> None:
    assert text_path("P₁", 10, 20, 3.5) == text_path("P_1", 10, 20, 3.5)
    assert text_path("x₁", 10, 20, 3.5) == text_path("x_1", 10, 20, 3.5)


def test_subscript_is_smaller_and_dropped() -> None:
    h = 5.0
    _, (_, _y1, _, h1) = text_path("1", 0, 0, h)
    _, (_, ys, _, hs) = text_path("_1", 0, 0, h)
    d = stroke_width(h)
    # one path, one stroke width: the ink is 0.7 h high (plus the stroke), its base line 0.35 h down
    assert hs - d == pytest.approx(0.7 * (h1 - d), abs=2e-3)
    assert ys + hs == pytest.approx(0.35 * h + d / 2, abs=2e-3)


def test_cap_height_and_stroke_width() -> None:
    h = 3.5
    _, (_, y, _, bh) = text_path("H", 0, 0, h)
    d = stroke_width(h)
    assert d == 0.35
    assert bh == pytest.approx(h + d, abs=1e-3)
    assert y == pytest.approx(-h - d / 2, abs=1e-3)


@pytest.mark.parametrize("text", ["P′", "(P₁)", "h_ρ", "Γ_1", "A″B″", "1:3.852", "νφθρεΓπ", "g y j", "x²"])
def test_bbox_covers_every_stroke_point(text: str) -> None:
    h = 3.5
    d, (x, y, w, bh) = text_path(text, 12.3, 45.6, h)
    half = stroke_width(h) / 2
    pts = coords(d)
    assert pts
    assert min(p[0] for p in pts) - half == pytest.approx(x, abs=2e-3)
    assert max(p[0] for p in pts) + half == pytest.approx(x + w, abs=2e-3)
    assert min(p[1] for p in pts) - half == pytest.approx(y, abs=2e-3)
    assert max(p[1] for p in pts) + half == pytest.approx(y + bh, abs=2e-3)
    assert measure(text, h) == pytest.approx((w, bh), abs=2e-3)


@pytest.mark.parametrize("anchor", ["nw", "n", "ne", "w", "c", "e", "sw", "s", "se"])
def test_compass_anchors_place_the_ink_box(anchor: str) -> None:
    _, (x, y, w, h) = text_path("(A)", 100.0, 50.0, 3.5, anchor)  # type: ignore[arg-type]
    fx = 0.0 if "w" in anchor else 1.0 if "e" in anchor else 0.5
    fy = 0.0 if "n" in anchor else 1.0 if "s" in anchor else 0.5
    assert x + fx * w == pytest.approx(100.0, abs=2e-3)
    assert y + fy * h == pytest.approx(50.0, abs=2e-3)


def test_text_anchors_on_the_base_line() -> None:
    adv = lettering.advance("AB", 5)
    _d0, b0 = text_path("AB", 10, 20, 5, "start")
    _d1, b1 = text_path("AB", 10 + adv / 2, 20, 5, "middle")
    _d2, b2 = text_path("AB", 10 + adv, 20, 5, "end")
    assert b0 == pytest.approx(b1, abs=2e-3) and b0 == pytest.approx(b2, abs=2e-3)


def test_coordinates_rounded_to_a_micrometre() -> None:
    d, bbox = text_path("Distortion ×1000 (P₁)", 1 / 3, 2 / 7, 3.5)
    for v in NUM.findall(d):
        assert len(v.split(".")[1]) <= 3 if "." in v else True
    for v in bbox:
        assert round(v, 3) == v


def test_deterministic_and_cached() -> None:
    a = text_path("Γ₁ ∩ Γ₂ = (A)", 3.0, 4.0, 3.5)
    lettering._layout.cache_clear()
    lettering._lookup.cache_clear()
    lettering._fonts.cache_clear()  # the glyph file read again
    assert text_path("Γ₁ ∩ Γ₂ = (A)", 3.0, 4.0, 3.5) == a


def test_below_minimum_height_raises() -> None:
    with pytest.raises(ValueError, match=r"2\.5 mm"):
        text_path("A", 0, 0, 2.0)
    with pytest.raises(ValueError, match=r"2\.5 mm"):
        measure("A", 1.8)
    d, _ = text_path("A", 0, 0, 1.8, allow_small=True)
    assert d
    with pytest.raises(ValueError):
        text_path("A", 0, 0, 0.0, allow_small=True)
    text_path("A", 0, 0, 2.5)  # the minimum itself is allowed


@pytest.mark.parametrize(
    ("text", "named"),
    [
        ("x😀", "'😀' (U+1F600)"),
        ("a漢b", "'漢' (U+6F22)"),
        ("漢字 漢", "'漢' (U+6F22), '字' (U+5B57);"),  # each character once
        ("P_😀", "'😀' (U+1F600)"),  # in a subscript too
        ("\ue000", "'\\ue000' (U+E000)"),  # private use: no longer drawn as a silent space
        ("\udcff", "'\\udcff' (U+DCFF)"),  # a lone surrogate (undecodable bytes in argv)
    ],
)
def test_undrawable_characters_raise_a_clear_error(text: str, named: str) -> None:
    from drafting.core.errors import LetteringError, UserError

    with pytest.raises(LetteringError) as info:
        text_path(text, 0, 0, 3.5)
    assert isinstance(info.value, UserError)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(f"text {text!r} has characters the stroke lettering cannot draw: {named}")
    assert msg.endswith("use Latin, Greek or Russian Cyrillic letters, digits and common signs")
    for f in (lettering.advance, measure):
        with pytest.raises(LetteringError):
            f(text, 3.5)
    assert lettering.undrawable(text) == info.value.chars


def test_undrawable_error_names_each_character_once_and_cuts_long_texts() -> None:
    from drafting.core.errors import LetteringError

    text = "A" * 100 + "".join(chr(0x4E00 + i) for i in range(20)) * 3
    with pytest.raises(LetteringError) as info:
        lettering.advance(text, 3.5)
    assert len(info.value.chars) == 20
    msg = str(info.value)
    assert "…" in msg and "and 12 more" in msg and len(msg) < 400


def test_glyph_of_an_undrawable_character_raises() -> None:
    from drafting.core.errors import LetteringError

    with pytest.raises(LetteringError, match=r"U\+1F600"):
        glyph("😀")


@pytest.mark.parametrize(
    "text", ["Начертательная геометрия", "ЁЛКА ёлка", "Съёмка: этюд № 5", "ЙЦУКЕН йцукен"]
)
def test_cyrillic_is_drawn(text: str) -> None:
    d, (_, _, w, h) = text_path(text, 0, 0, 5)
    assert d and w > 0 and h > 0
    assert lettering.undrawable(text) == []


def test_every_russian_letter_is_its_own_glyph() -> None:
    letters = "АБВГДЕЁЖЗИЙКЛМНОПРСТУФХЦЧШЩЪЫЬЭЮЯабвгдеёжзийклмнопрстуфхцчшщъыьэюя"
    glyphs = [glyph(c) for c in letters]
    assert all(g.strokes for g in glyphs)
    assert len({(g.strokes, g.advance) for g in glyphs}) == len(letters)
    assert glyph("Й") != glyph("И") and glyph("й") != glyph("и")
    assert len(glyph("Ё").strokes) == len(glyph("Е").strokes) + 2  # the diaeresis' two dots
    # small letters sit at the x-height (э is the capital Э brought down): lower than the capitals
    for small, cap in (("э", "Э"), ("а", "А"), ("я", "Я")):
        top_small = min(y for s in glyph(small).strokes for _, y in s)
        top_cap = min(y for s in glyph(cap).strokes for _, y in s)
        assert top_small > top_cap + 0.25


def test_cyrillic_is_not_drawn_with_latin_glyphs() -> None:
    for cyr, lat in zip("АВЕКМНОРСТХаеорсух", "ABEKMHOPCTXaeopcyx", strict=True):
        assert glyph(cyr) != glyph(lat)


def test_composed_and_decomposed_accents_draw_the_same() -> None:
    assert text_path("e\u0301te\u0301", 1, 2, 3.5) == text_path("été", 1, 2, 3.5)
    assert text_path("Е\u0308ж", 1, 2, 3.5) == text_path("Ёж", 1, 2, 3.5)


def test_compatibility_sequences_and_new_signs() -> None:
    assert glyph("№").advance == pytest.approx(glyph("N").advance + glyph("o").advance)
    assert glyph("½").advance == pytest.approx(2 * glyph("1").advance + glyph("/").advance)
    for ch, key in (("∩", "g"), ("∪", "e"), ("⊂", "d"), ("⊃", "f"), ("∃", "v")):
        assert glyph(ch) == lettering._from_hershey("mathlow", key)


def test_accented_and_symbols() -> None:
    assert len(glyph("é").strokes) == len(glyph("e").strokes) + 1
    assert glyph("×") == lettering._from_hershey("mathlow", "#")
    assert glyph("°").strokes
    assert glyph("—").advance > glyph("–").advance > glyph("-").advance


def test_spaces_have_no_ink() -> None:
    d, bbox = text_path("   ", 5, 6, 3.5)
    assert d == "" and bbox == (5.0, 6.0, 0.0, 0.0)
    assert measure(" ", 3.5) == (0.0, 0.0)


def test_unknown_anchor() -> None:
    with pytest.raises(ValueError, match="anchor"):
        text_path("A", 0, 0, 3.5, "middle-ish")  # type: ignore[arg-type]


# --- title-block fitting (drafting.sheet.title_block.fit_line) ----------------------------------------


def _old_fit_line(text: str, width: float, nominal: float) -> tuple[str, float]:
    """The quadratic fitting this replaces, kept to check that normal titles fit as before."""
    import math

    if not text:
        return text, nominal
    adv = lettering.advance(text, nominal)
    if adv <= width:
        return text, nominal
    h = max(lettering.MIN_HEIGHT_MM, math.floor(nominal * width / adv * 10) / 10)
    if lettering.advance(text, h) <= width:
        return text, h
    cut = text
    while cut and lettering.advance(cut + "…", h) > width:
        cut = cut[:-1]
    return cut.rstrip() + "…", h


@pytest.mark.parametrize(
    "title",
    [
        "Hashish & Shebl (1989), Fig. 5: focal length and swing of a tilted photograph",
        "Descriptive geometry " * 12,
        "Начертательная геометрия: проекции точки, прямой и плоскости на две плоскости " * 2,
        "True length of AB, the traces of the plane α and the rabatment about h′ " * 3,
        "Short",
    ],
)
@pytest.mark.parametrize("width", [27.0, 64.0, 127.0, 177.0])
def test_title_fitting_is_unchanged_for_normal_titles(title: str, width: float) -> None:
    from drafting.sheet.title_block import fit_line

    for nominal in (3.5, 5.0):
        assert fit_line(title, width, nominal) == _old_fit_line(title, width, nominal)


def test_a_10000_character_title_fits_in_under_a_second() -> None:
    import time

    from drafting.sheet import Group, Lettering, Sheet, TitleBlock, title_block

    title = ("Descriptive geometry " * 500)[:10_000]
    t = time.perf_counter()
    for sheet in (Sheet("A3"), Sheet("A4")):
        group = title_block(sheet, TitleBlock(title=title, author=title, source=title))
    assert time.perf_counter() - t < 1.0
    # the rule: at 2.5 mm, cut after the last whole word part that leaves room for "…"
    field = next(g for g in group.items if isinstance(g, Group) and g.id == "tb-title")
    text = field.items[1]
    assert isinstance(text, Lettering)
    assert text.height == lettering.MIN_HEIGHT_MM
    assert text.text.endswith("…") and title.startswith(text.text[:-1])
    assert 20 < len(text.text) < 200


def test_overlong_text_is_cut_with_an_ellipsis_at_the_field_width() -> None:
    from drafting.sheet.title_block import fit_line

    title = "x" * 10_000
    text, h = fit_line(title, 100.0, 5.0)
    assert h == 2.5 and text.endswith("…")
    assert lettering.advance(text, h) <= 100.0
    assert lettering.advance(text[:-1] + "x…", h) > 100.0  # one character more would not fit


def test_a_cut_never_splits_lettering_markup() -> None:
    from drafting.sheet.title_block import fit_line

    for title in ("P_{12} " * 40, "h_ρ " * 60, r"a\_b " * 60, "Γ_1 and " * 40, "ab_ " * 40, "ab_ " * 41):
        text, h = fit_line(title, 60.0, 3.5)
        assert text.endswith("…")
        body = text[:-1]
        assert body.count("_{") == body.count("}")  # no group left open
        assert runs(text)[-1] == ("…", 0)  # the ellipsis is not drawn as a subscript
        assert runs(text)[:-1] == runs(title)[: len(runs(text)) - 1]  # the same characters as drawn
        assert lettering.advance(text, h) <= 60.0


def test_a_cut_after_a_lone_underscore_keeps_it_literal() -> None:
    from drafting.sheet.title_block import fit_line

    text, h = fit_line("ab_ " * 40, 30.0, 3.5)
    assert text == "ab_ ab_ ab\\_…" and h == 2.5  # not "ab_…", which would subscript the ellipsis
    assert runs(text)[-2:] == [("_", 0), ("…", 0)]


def test_cut_points_follow_the_markup_and_add_up_like_advance() -> None:
    text = r"P_{12}x_ρ\_a"
    points = lettering.cut_points(text)
    assert [i for i, _ in points] == [0, 1, 6, 7, 9, 11, 12]
    for i, a in points:
        assert a == lettering.advance(text[:i], 1.0)


def test_parsing_is_linear_for_many_open_groups() -> None:
    import time

    text = "_{" * 20_000
    t = time.perf_counter()
    assert len(runs(text)) == 40_000
    assert time.perf_counter() - t < 0.5


@pytest.mark.parametrize("text", ["120.034°", "P₁″", "Rays: image θ′ given, map θ read", "i.", "H"])
def test_stroke_points_format_each_shared_coordinate_once(text: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """The points of placed lettering, each coordinate as the path data writes it (point by
    point), a coordinate shared by several points formatted once, a text placed again not again."""
    pl = lettering.place(text, 101.2345, 57.0009, 3.5)
    calls: list[float] = []
    real = lettering._f

    def fmt(v: float) -> str:
        calls.append(v)
        return real(v)

    monkeypatch.setattr(lettering, "_f", fmt)
    lettering._stroke_points.cache_clear()
    got, bbox = lettering._stroke_points(text, 101.2345, 57.0009, 3.5, "start", False)
    (ox, oy), h = pl.origin, pl.unit
    assert got == tuple(
        "L".join(f"{real(ox + px * h)},{real(oy + py * h)}" for px, py in st) for st in pl.strokes
    )
    assert bbox == pl.bbox
    xs = {px for st in pl.strokes for px, _ in st}
    ys = {py for st in pl.strokes for _, py in st}
    assert len(calls) == len(xs) + len(ys) < 2 * sum(len(st) for st in pl.strokes)
    assert lettering._stroke_points(text, 101.2345, 57.0009, 3.5, "start", False) == (got, bbox)
    assert len(calls) == len(xs) + len(ys)  # the second time from the cache
    d, _ = lettering.text_path(text, 101.2345, 57.0009, 3.5)
    assert d == "".join("M" + st + ("" if "L" in st else "h0") for st in got)


@pytest.mark.parametrize("text", ["P₁″", "x_{12} + y^2", "θ = 28.81°", "(A) Γ1", "i. j;"])
def test_glyph_runs_rebuild_the_texts_strokes(text: str) -> None:
    """Each glyph of ``glyph_runs``, its strokes scaled by s and moved to (x, dy), gives the
    strokes ``place`` lays out, in order: what the PDF letters glyph by glyph is the text."""
    pl = lettering.place(text, 0.0, 0.0, 1.0, allow_small=True)
    rebuilt = [
        tuple((x + px * s, dy + py * s) for px, py in st)
        for ch, x, dy, s in lettering.glyph_runs(text)
        for st in lettering.glyph(ch).strokes
    ]
    assert len(rebuilt) == len(pl.strokes)
    for a, b in zip(rebuilt, pl.strokes, strict=True):
        assert [c for p in a for c in p] == pytest.approx([c for p in b for c in p], abs=1e-12)
