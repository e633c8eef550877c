"""PNG output: the image records its dpi (pHYs), and too large an image is refused before rendering."""

from __future__ import annotations

import io
import struct
import zlib

import pytest

from drafting.core.errors import ImageSizeError, UserError
from drafting.render import png
from drafting.render.png import check_size, largest_dpi, png_size, svg_to_png

Image = pytest.importorskip("PIL.Image", reason="pillow (the dev extra) reads the PNGs back")


def _svg(w: str, h: str, extra: str = "") -> str:
    return (
        f'<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" version="1.1" '
        f'width="{w}" height="{h}" viewBox="0 0 20 10"{extra}><rect x="2" y="2" width="5" height="5" '
        'fill="#000"/></svg>\n'
    )


def _chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    out, i = [], 8
    while i < len(data):
        (n,) = struct.unpack(">I", data[i : i + 4])
        kind, body = data[i + 4 : i + 8], data[i + 8 : i + 8 + n]
        (crc,) = struct.unpack(">I", data[i + 8 + n : i + 12 + n])
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF, kind
        out.append((kind, body))
        i += 12 + n
    return out


@pytest.mark.parametrize("dpi", [40, 72, 96, 150, 300, 600, 127.5])
def test_png_records_its_dpi(dpi: float) -> None:
    data = svg_to_png(_svg("20mm", "10mm"), dpi)
    chunks = _chunks(data)
    assert [k for k, _ in chunks[:2]] == [b"IHDR", b"pHYs"]
    assert [k for k, _ in chunks].count(b"pHYs") == 1
    ppm = round(dpi / 0.0254)
    assert chunks[1][1] == struct.pack(">IIB", ppm, ppm, 1)
    im = Image.open(io.BytesIO(data))
    assert im.info["dpi"] == pytest.approx((dpi, dpi), abs=0.02)
    assert im.size == (round(20 / 25.4 * dpi), round(10 / 25.4 * dpi))
    im.load()  # the image data is intact


def test_transparent_png_records_its_dpi_too() -> None:
    im = Image.open(io.BytesIO(svg_to_png(_svg("20mm", "10mm"), 150, transparent=True)))
    assert im.mode == "RGBA" and im.info["dpi"] == pytest.approx((150, 150), abs=0.02)


def test_render_png_of_a_plate_records_its_dpi() -> None:
    from drafting.render.sample import sample_plate

    im = Image.open(io.BytesIO(png.render_png(sample_plate(), dpi=30)))
    assert im.info["dpi"] == pytest.approx((30, 30), abs=0.02)


def test_png_size_is_what_cairosvg_makes() -> None:
    for w, h, dpi in (("420mm", "297mm", 150), ("122.226mm", "102.574mm", 96), ("2in", "1in", 50)):
        svg = _svg(w, h)
        im = Image.open(io.BytesIO(svg_to_png(svg, dpi)))
        assert png_size(svg, dpi) == im.size
    assert png_size(_svg("420mm", "297mm"), 150) == (2480, 1754)
    assert png_size(_svg("100%", "100%"), 150) is None
    assert png_size("<svg/>", 150) is None


def test_an_a1_sheet_at_1000_dpi_is_refused_with_the_largest_dpi_that_works(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import cairosvg

    def never(*args: object, **kw: object) -> bytes:
        raise AssertionError("rendered although too large")

    monkeypatch.setattr(cairosvg, "svg2png", never)
    svg = _svg("841mm", "594mm", ' data-sheet="A1" data-orientation="landscape"')
    with pytest.raises(ImageSizeError) as info:
        svg_to_png(svg, 1000)
    err = info.value
    assert isinstance(err, UserError)
    assert (err.width_px, err.height_px, err.dpi) == (33110, 23386, 1000)
    assert str(err) == (
        "dpi 1000: the A1 sheet (841 × 594 mm) at 1000 dpi is 33110 × 23386 px, more than 32767 px a side "
        "and more than 250 million pixels; the largest dpi for it is 568"
    )
    assert err.max_dpi == 568 == largest_dpi(svg)
    check_size(svg, 568)  # the largest works
    with pytest.raises(ImageSizeError):
        check_size(svg, 569)


@pytest.mark.parametrize(
    ("size", "w", "h"),
    [("A0", 1189, 841), ("A1", 841, 594), ("A2", 594, 420), ("A3", 420, 297), ("A4", 297, 210)],
)
def test_largest_dpi_is_the_boundary(size: str, w: int, h: int) -> None:
    for svg in (_svg(f"{w}mm", f"{h}mm"), _svg(f"{h}mm", f"{w}mm")):
        best = largest_dpi(svg)
        assert best is not None and best > 0
        ok, over = png_size(svg, best), png_size(svg, best + 1)
        assert ok is not None and over is not None
        assert max(ok) <= png.MAX_SIDE_PX and ok[0] * ok[1] <= png.MAX_PIXELS
        assert max(over) > png.MAX_SIDE_PX or over[0] * over[1] > png.MAX_PIXELS


def test_only_the_side_limit() -> None:
    svg = _svg("2000mm", "10mm", ' data-figure="true"')
    with pytest.raises(ImageSizeError) as info:
        check_size(svg, 600)
    msg = str(info.value)
    assert msg.startswith(
        "dpi 600: the drawing (2000 × 10 mm) at 600 dpi is 47244 × 236 px, more than 32767 px a side;"
    )
    assert "million" not in msg
    assert info.value.max_dpi == 416


def test_a0_and_a4_pass_at_the_default_dpi() -> None:
    for w, h in ((1189, 841), (210, 297)):
        check_size(_svg(f"{w}mm", f"{h}mm"), 150)  # no error


def test_bad_dpi_is_a_value_error() -> None:
    for dpi in (0, -1, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="dpi"):
            svg_to_png(_svg("20mm", "10mm"), dpi)


def _cairo_png(svg: str, dpi: float, transparent: bool) -> bytes:
    """The same drawing encoded by cairo itself (``write_to_png``): the reference for our encoder."""
    import cairosvg

    out = cairosvg.svg2png(
        bytestring=svg.encode(), dpi=dpi, background_color=None if transparent else "white"
    )
    assert isinstance(out, bytes)
    return out


def _rgba(data: bytes) -> bytes:
    return Image.open(io.BytesIO(data)).convert("RGBA").tobytes()


@pytest.mark.parametrize(
    ("name", "dpi"), [("hashish-shebl", 60), ("abdel-messih-image-net-overlay", 40), ("demo", 33)]
)
def test_the_encoder_gives_cairos_pixels(name: str, dpi: float) -> None:
    """Pixel for pixel what cairo writes, also where the film overlay is partly transparent (the
    premultiplied alpha undone as cairo undoes it) and at a dpi whose last row and column are
    partly covered."""
    from drafting.render.svg import render_svg
    from drafting.sheet import Sheet, TitleBlock
    from plates.catalogue import PLATES

    pdef = PLATES[name]
    c = pdef.construction
    plate = pdef.load()(
        dict(c.defaults) if c else {}, Sheet(pdef.sheet, pdef.orientation), None, TitleBlock("t")
    )  # type: ignore[arg-type]
    svg = render_svg(plate, merge_strokes=True)
    ours = svg_to_png(svg, dpi, transparent=plate.transparent)
    theirs = _cairo_png(svg, dpi, plate.transparent)
    assert Image.open(io.BytesIO(ours)).size == Image.open(io.BytesIO(theirs)).size
    assert _rgba(ours) == _rgba(theirs)
    alpha = Image.open(io.BytesIO(ours)).getchannel("A")
    assert alpha.getextrema()[0] < 255  # the comparison covers partly covered pixels


def test_encode_undoes_premultiplied_alpha() -> None:
    # one row of two pixels, B G R A premultiplied: opaque red, half-covered white (128/255)
    data = bytes([0, 0, 255, 255, 128, 128, 128, 128])
    im = Image.open(io.BytesIO(png.encode(data, 2, 1, 8, 96)))
    assert im.mode == "RGBA"
    assert [im.getpixel((0, 0)), im.getpixel((1, 0))] == [(255, 0, 0, 255), (255, 255, 255, 128)]
    assert im.info["dpi"] == pytest.approx((96, 96), abs=0.02)
