"""The sheet: ISO sizes and frame, title block, scales (choice, parsing, fit) and the scale bar."""

from __future__ import annotations

import pytest

from drafting.core.errors import UserError
from drafting.sheet import (
    Box,
    Group,
    Lettering,
    Prim,
    Rect,
    Scale,
    ScaleBar,
    Sheet,
    Stroke,
    TitleBlock,
    check_fit,
    choose_scale,
    default_scale_bar,
    drawing_area,
    frame,
    lettering,
    parse_scale,
    round_length,
    scale_bar,
    scale_bar_slot,
    title_block,
    title_block_rect,
)


def walk(p: Prim) -> list[Prim]:
    out: list[Prim] = [p]
    if isinstance(p, Group):
        for q in p.items:
            out += walk(q)
    return out


# --- sizes and frame -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("size", "orientation", "w", "h"),
    [
        ("A4", "portrait", 210, 297),
        ("A4", "landscape", 297, 210),
        ("A3", "landscape", 420, 297),
        ("A2", "portrait", 420, 594),
        ("A1", "landscape", 841, 594),
        ("A0", "portrait", 841, 1189),
    ],
)
def test_iso_216_sizes(size: str, orientation: str, w: float, h: float) -> None:
    s = Sheet(size, orientation)  # type: ignore[arg-type]
    assert (s.width, s.height) == (w, h)
    f = s.frame
    assert (f.x, f.y, f.right, f.bottom) == (20, 10, w - 10, h - 10)  # ISO 5457 margins


def test_bad_sheet_names_the_value() -> None:
    with pytest.raises(UserError, match=r"'A5'.*A0, A1, A2, A3, A4"):
        Sheet("A5")
    with pytest.raises(UserError, match="'sideways'"):
        Sheet("A4", "sideways")  # type: ignore[arg-type]


def test_frame_and_centring_marks() -> None:
    s = Sheet("A3", "landscape")
    g = frame(s)
    boxes = [p for p in walk(g) if isinstance(p, Box)]
    assert [(b.x, b.y, b.w, b.h, b.stroke_width) for b in boxes] == [(20, 10, 390, 277, 0.7)]
    marks = [p for p in walk(g) if isinstance(p, Stroke)]
    assert len(marks) == 4 and all(m.width == 0.7 for m in marks)
    ends = {pt for m in marks for pt in m.points}
    assert {(0.0, 148.5), (420, 148.5), (210, 0.0), (210, 297)} <= ends  # from the trimmed edge
    assert not any(isinstance(p, Lettering) for p in walk(g))


def test_grid_reference_zones() -> None:
    g = frame(Sheet("A3", "landscape", zones=True))
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    numbers = sorted({t for t in texts if t.isdigit()}, key=int)
    letters = sorted({t for t in texts if t.isalpha()})
    assert numbers == [str(k) for k in range(1, 9)]  # 390 mm from the centre in 50 mm fields: 8
    assert letters == list("ABCDEF")
    assert "I" not in texts and "O" not in texts
    assert all(p.height >= 2.5 for p in walk(g) if isinstance(p, Lettering))


# --- title block ---------------------------------------------------------------------------


def _block(**kw: object) -> TitleBlock:
    base: dict[str, object] = dict(
        title="Orientation of a tilted photograph",
        construction="hashish-shebl",
        source="Hashish & Shebl (1989), Fig. 5",
        drawing_number="MONGE-1",
        author="A. Student",
        institution="Alexandria University",
    )
    base.update(kw)
    return TitleBlock(**base)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("size", "orientation"),
    [("A3", "landscape"), ("A4", "portrait"), ("A4", "landscape"), ("A0", "landscape")],
)
def test_title_block_in_the_bottom_right_corner(size: str, orientation: str) -> None:
    s = Sheet(size, orientation)  # type: ignore[arg-type]
    r = title_block_rect(s)
    f = s.frame
    assert r.w <= 180 and r.right == f.right and r.bottom == f.bottom
    assert r.h == (36 if size == "A4" else 47)
    g = title_block(s, _block(), "1:5")
    for p in walk(g):
        if isinstance(p, Lettering):
            assert p.height >= 2.5
            w, _ = lettering.measure(p.text, p.height)
            assert r.x <= p.x and p.x + w <= r.right
        if isinstance(p, Stroke):
            for x, y in p.points:
                assert r.x - 1e-9 <= x <= r.right + 1e-9 and r.y - 1e-9 <= y <= r.bottom + 1e-9
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    for t in ("Orientation of a tilted photograph", "Hashish & Shebl (1989), Fig. 5", "1:5", size, "1/1"):
        assert t in texts


def test_title_block_date_only_when_given() -> None:
    s = Sheet("A3")
    texts = [p.text for p in walk(title_block(s, _block())) if isinstance(p, Lettering)]
    assert "Date" in texts and not any(t[:1].isdigit() and "-" in t for t in texts)
    texts = [p.text for p in walk(title_block(s, _block(date="2024-05-01"))) if isinstance(p, Lettering)]
    assert "2024-05-01" in texts


def test_title_block_sheet_k_of_n_and_scale_override() -> None:
    g = title_block(Sheet("A3"), _block(sheet_k=3, sheet_n=9, scale="1:3.852"), "1:5")
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    assert "3/9" in texts and "1:3.852" in texts and "1:5" not in texts


def test_long_title_shrinks_then_is_shortened() -> None:
    s = Sheet("A4", "portrait")
    long = "A very long title " * 8
    g = title_block(s, _block(title=long, source="x" * 300))
    r = title_block_rect(s)
    for p in walk(g):
        if isinstance(p, Lettering):
            assert p.height >= 2.5
            assert p.x + lettering.advance(p.text, p.height) <= r.right
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    assert any(t.endswith("…") for t in texts)


@pytest.mark.parametrize("size,orientation", [("A4", "landscape"), ("A4", "portrait"), ("A3", "landscape")])
def test_the_papers_source_is_not_cut(size: str, orientation: str) -> None:
    """The Hashish & Shebl plate's Source (106 mm at 2.5 mm) fits whole, also in A4's compact
    block, where the Source field is 117 mm wide; the longest construction name of a plate on
    a sheet fits the 63 mm Construction field whole, lettered smaller where it must but never
    below ISO 3098's 2.5 mm (``prism-pyramid-intersection``: 2.9 mm on A4)."""
    from plates.catalogue import PLATES

    source = PLATES["hashish-shebl"].source
    names = [p.construction.name for p in PLATES.values() if p.construction and p.sheet]
    longest = max(names, key=lambda n: lettering.advance(n, 3.5))
    g = title_block(Sheet(size, orientation), _block(source=source, construction=longest))  # type: ignore[arg-type]
    got = {p.text: p.height for p in walk(g) if isinstance(p, Lettering)}
    assert source in got and got[source] >= 2.5
    assert longest in got and 2.5 <= got[longest] <= 3.5  # whole, not cut with "…"


def test_drawing_area_inside_frame_clear_of_title_block() -> None:
    for size, orient in (("A3", "landscape"), ("A4", "portrait"), ("A4", "landscape"), ("A1", "portrait")):
        s = Sheet(size, orient)  # type: ignore[arg-type]
        a = drawing_area(s)
        assert s.frame.contains(a)
        assert not a.intersects(title_block_rect(s))
        x, y, room = scale_bar_slot(s)
        assert room >= 100
        slot = Rect(x, y - 5, room, 8)  # the bar, its numbers above it
        assert s.frame.contains(slot)
        assert not slot.intersects(a) and not slot.intersects(title_block_rect(s))


# --- scales --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("extent", "area", "expected"),
    [
        ((300, 200), (380, 222), "1:1"),
        ((380, 222), (380, 222), "1:1"),  # an exact fit fits
        ((381, 10), (380, 222), "1:2"),
        ((800, 200), (380, 222), "1:5"),
        ((3000, 100), (380, 222), "1:10"),
        ((10, 5), (380, 222), "20:1"),
        ((1, 1), (380, 222), "200:1"),
        ((100, 50), (380, 222), "2:1"),
        ((5e6, 10), (380, 222), "1:20000"),
        ((0, 0), (380, 222), "1:1"),
    ],
)
def test_choose_scale_largest_preferred(
    extent: tuple[float, float], area: tuple[float, float], expected: str
) -> None:
    s = choose_scale(*extent, *area)
    assert s.text == expected
    assert extent[0] / s.model_per_mm <= area[0] + 1e-9 and extent[1] / s.model_per_mm <= area[1] + 1e-9


def test_choose_scale_only_iso_5455_values() -> None:
    seen = {choose_scale(w, w / 2, 380, 222).text for w in (0.1 * 1.37**k for k in range(60))}
    allowed = {"1:1"} | {f"1:{m * 10**k}" for m in (2, 5, 10) for k in range(8)}
    allowed |= {f"{m * 10**k}:1" for m in (2, 5, 10) for k in range(8)}
    assert seen <= allowed


@pytest.mark.parametrize(
    ("text", "model_per_mm", "shown"),
    [
        ("1:5", 5.0, "1:5"),
        ("1:3.852", 3.852, "1:3.852"),
        ("2:1", 0.5, "2:1"),
        ("1:1", 1.0, "1:1"),
        (" 1 : 10 ", 10.0, "1:10"),
        ("1:2.50", 2.5, "1:2.5"),
        ("10:1", 0.1, "10:1"),
    ],
)
def test_parse_scale(text: str, model_per_mm: float, shown: str) -> None:
    s = parse_scale(text)
    assert s is not None
    assert s.model_per_mm == pytest.approx(model_per_mm, rel=1e-15)
    assert s.text == shown


def test_parse_scale_auto() -> None:
    assert parse_scale("auto") is None
    assert parse_scale("AUTO") is None


@pytest.mark.parametrize(
    "text", ["1:0", "0:1", "3:4", "abc", "1:-5", "", "1:5:2", "1/5", "1:", ":5", "1:5mm"]
)
def test_parse_scale_rejects_with_the_value_and_the_forms(text: str) -> None:
    with pytest.raises(UserError, match=r"1:N.*N:1") as exc:
        parse_scale(text)
    assert repr(text) in str(exc.value)


def test_scale_conversions() -> None:
    s = Scale(3.852, "1:3.852")
    assert s.to_sheet(38.52) == pytest.approx(10.0)
    assert s.to_model(10.0) == pytest.approx(38.52)
    with pytest.raises(ValueError):
        Scale(0.0, "1:0")


def test_check_fit() -> None:
    ok = check_fit(300, 200, 380, 222, Scale(1.0, "1:1"))
    assert ok.fits and (ok.drawn_w, ok.drawn_h) == (300, 200)
    bad = check_fit(300, 200, 380, 222, Scale(0.5, "2:1"))
    assert not bad.fits and bad.would_fit.text == "1:1"
    msg = bad.message(Scale(0.5, "2:1"), 380, 222)
    assert "2:1" in msg and "600.0 x 400.0" in msg and "380.0 x 222.0" in msg
    assert "use a scale of 1:1 or smaller (or the automatic scale)" in msg
    assert "--" not in msg  # the kernel speaks of values; the command line names its own flags


@pytest.mark.parametrize(
    ("module", "names"),
    [
        (
            "paper",
            "SIZES FILING_MARGIN MARGIN FRAME_WIDTH Orientation Rect Sheet Stroke Box Lettering FilledPath Group Prim",
        ),
        ("scale", "Scale number_text PREFERRED choose_scale parse_scale Fit check_fit"),
        (
            "title_block",
            "TITLE_BLOCK_MAX_WIDTH CAPTION_H VALUE_H TITLE_H TitleBlock title_block_rect title_block fit_line",
        ),
    ],
)
def test_split_modules_are_reexported_by_sheet(module: str, names: str) -> None:
    """drafting.sheet re-exports each name of the modules it was split into (same object)."""
    import importlib

    from drafting import sheet

    mod = importlib.import_module(f"drafting.sheet.{module}")
    own = {n for n, v in vars(mod).items() if getattr(v, "__module__", None) == mod.__name__ and n[0] != "_"}
    assert own <= set(names.split())  # a new class or function there is listed here too
    for name in names.split():
        assert getattr(sheet, name) is getattr(mod, name), f"drafting.sheet.{module}.{name}"
    assert set(sheet.__all__) <= set(vars(sheet))


# --- scale bar -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("scale", "max_mm", "length"),
    [
        (Scale(5.0, "1:5"), 100, 500),
        (Scale(3.852, "1:3.852"), 100, 200),
        (Scale(0.5, "2:1"), 100, 50),
        (Scale(1.0, "1:1"), 100, 100),
        (Scale(2.0, "1:2"), 100, 200),
        (Scale(0.05, "20:1"), 80, 2),
        (Scale(20000.0, "1:20000"), 100, 2_000_000),
    ],
)
def test_round_length(scale: Scale, max_mm: float, length: float) -> None:
    assert round_length(scale, max_mm) == pytest.approx(length)
    assert scale.to_sheet(round_length(scale, max_mm)) <= max_mm + 1e-9


@pytest.mark.parametrize("scale", [Scale(5.0, "1:5"), Scale(3.852, "1:3.852"), Scale(0.5, "2:1")])
def test_scale_bar_spans_its_stated_length(scale: Scale) -> None:
    bar = default_scale_bar(Sheet("A3"), scale, unit="mm")
    g = scale_bar(bar, scale)
    attrs = dict(g.attrs)
    ml, lm = float(attrs["data-model-length"]), float(attrs["data-length-mm"])
    assert ml == bar.model_length
    assert ml / lm == pytest.approx(scale.model_per_mm, rel=1e-8)
    boxes = [p for p in walk(g) if isinstance(p, Box)]
    xs = [b.x for b in boxes] + [b.x + b.w for b in boxes]
    assert min(xs) == pytest.approx(bar.x) and max(xs) - min(xs) == pytest.approx(lm, abs=1e-9)
    filled = [b for b in boxes if b.fill]
    open_ = [b for b in boxes if not b.fill]
    assert filled and len(open_) == 1  # alternating filled segments on one outline
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    assert "0" in texts and scale.text in texts and "mm" in texts
    assert all(p.height >= 2.5 for p in walk(g) if isinstance(p, Lettering))


def test_scale_bar_divisions_at_round_values() -> None:
    g = scale_bar(ScaleBar(500.0, 30, 250), Scale(5.0, "1:5"))
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    assert texts[:6] == ["0", "100", "200", "300", "400", "500"]
    g = scale_bar(ScaleBar(200.0, 30, 250), Scale(3.852, "1:3.852"))
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    assert texts[:5] == ["0", "50", "100", "150", "200"]
    with pytest.raises(ValueError):
        scale_bar(ScaleBar(0.0, 30, 250), Scale(1.0, "1:1"))


@pytest.mark.parametrize("unit", ["", "mm"])
def test_scale_bar_lettering_inside_its_extent_and_apart(unit: str) -> None:
    from drafting.sheet import scale_bar_extent

    scale = Scale(1.0, "1:1")
    bar = ScaleBar(100.0, 30.0, 260.0, unit)
    g = scale_bar(bar, scale)
    ext = scale_bar_extent(bar, scale)
    boxes = []
    for p in walk(g):
        if isinstance(p, Lettering):
            _, b = lettering.text_path(p.text, p.x, p.y, p.height, p.anchor)
            assert ext.x - 1e-6 <= b[0] and b[0] + b[2] <= ext.right + 1e-6, p.text
            assert ext.y - 1e-6 <= b[1] and b[1] + b[3] <= ext.bottom + 1e-6, p.text
            boxes.append((p.text, b))
    for i, (ta, a) in enumerate(boxes):
        for tb, b in boxes[i + 1 :]:
            apart = a[0] + a[2] <= b[0] or b[0] + b[2] <= a[0] or a[1] + a[3] <= b[1] or b[1] + b[3] <= a[1]
            assert apart, (ta, tb)


@pytest.mark.parametrize("size", ["A4", "A3"])
def test_no_catalogue_source_is_cut(size: str) -> None:
    """Every plate's Source is lettered whole or kept to its citation (the part before its
    colon), never cut with an ellipsis."""
    from plates.catalogue import PLATES

    for name, pdef in PLATES.items():
        if not pdef.sheet:
            continue
        g = title_block(Sheet(size), _block(source=pdef.source))  # type: ignore[arg-type]
        texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
        assert not any(t.endswith("…") for t in texts), (name, texts)
        assert any(pdef.source.startswith(t) for t in texts), name


def test_a_long_source_keeps_its_citation() -> None:
    source = "Monge, Géométrie descriptive (1799), §§ 27–28: the plane perpendicular to a line, " * 2
    g = title_block(Sheet("A3"), _block(source=source))
    texts = [p.text for p in walk(g) if isinstance(p, Lettering)]
    assert "Monge, Géométrie descriptive (1799), §§ 27–28" in texts
