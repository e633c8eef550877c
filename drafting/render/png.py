"""PNG output through cairosvg (imported lazily), on a white background at a chosen dpi.

cairosvg draws the SVG on a cairo image surface; the pixels are then encoded here (:func:`encode`)
rather than by cairo's ``write_to_png``, whose adaptive row filters took 60 % of an A3 plate's
PNG time: non-premultiplied RGBA as cairo writes it, rows unfiltered, zlib level 3 (an A3 plate
at 150 dpi: 0.23 → 0.16 s, and a smaller file, the sheets being mostly white).

The image carries its resolution: a ``pHYs`` chunk right after ``IHDR`` with the pixels per metre,
``round(dpi / 0.0254)`` both ways, so that an image program prints it at the sheet's true size.

Before anything is rendered the image size is checked: at most :data:`MAX_SIDE_PX` pixels a side
(cairo's limit for an image surface) and :data:`MAX_PIXELS` pixels in all (4 bytes a pixel: 1 GB
of memory for the surface alone). A larger image raises :class:`~drafting.core.errors.ImageSizeError`
naming the size and the largest dpi that works for that sheet, e.g. ``dpi 1000: the A1 sheet
(841 × 594 mm) at 1000 dpi is 33110 × 23386 px, more than 32767 px a side and more than 250
million pixels; the largest dpi for it is 568``.
"""

from __future__ import annotations

import io
import math
import re
import struct
import zlib

from drafting.core.errors import ImageSizeError
from drafting.sheet.plate import Plate

DEFAULT_DPI = 150
#: The most pixels a side: cairo's image surfaces are limited to 32767.
MAX_SIDE_PX = 32767
#: The most pixels in all (ARGB, 4 bytes each: 1 GB for the surface, more while encoding).
MAX_PIXELS = 250_000_000

_INCH_PER_UNIT = {"mm": 1 / 25.4, "cm": 1 / 2.54, "in": 1.0, "pt": 1 / 72, "pc": 1 / 6}
_ROOT = re.compile(r"<svg\b[^>]*>", re.S)
_LENGTH = re.compile(r"\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(mm|cm|in|pt|pc|px)?\s*")


def _attr(tag: str, name: str) -> str | None:
    m = re.search(rf"\s{re.escape(name)}\s*=\s*(\"[^\"]*\"|'[^']*')", tag)
    return m.group(1)[1:-1] if m else None


def _length(text: str | None) -> tuple[float, float | None] | None:
    """A root length as (number, inches per unit); ``None`` per unit for px or no unit."""
    if text is None:
        return None
    m = _LENGTH.fullmatch(text)
    if not m:
        return None
    return float(m.group(1)), _INCH_PER_UNIT.get(m.group(2) or "px")


def _pixels(length: tuple[float, float | None], dpi: float) -> int:
    """Pixels of a length at ``dpi``, computed as cairosvg does (px lengths do not scale)."""
    value, coefficient = length
    return round(value * (dpi * coefficient if coefficient else 1))


def _dims(svg: str) -> tuple[tuple[float, float | None], tuple[float, float | None]] | None:
    root = _ROOT.search(svg)
    if root is None:
        return None
    w, h = _length(_attr(root.group(0), "width")), _length(_attr(root.group(0), "height"))
    return None if w is None or h is None else (w, h)


def png_size(svg: str, dpi: float) -> tuple[int, int] | None:
    """The pixel size cairosvg gives the SVG at ``dpi``, from its root ``width`` and ``height``
    (``None`` if they are missing or in units this does not read, e.g. percentages)."""
    dims = _dims(svg)
    return None if dims is None else (_pixels(dims[0], dpi), _pixels(dims[1], dpi))


def _fits(size: tuple[int, int]) -> bool:
    w, h = size
    return w <= MAX_SIDE_PX and h <= MAX_SIDE_PX and w * h <= MAX_PIXELS


def largest_dpi(svg: str) -> int | None:
    """The largest whole dpi at which the SVG's image is within the limits: 0 if not even 1 dpi
    is, ``None`` if its size is unknown or does not depend on the dpi (lengths in px)."""
    dims = _dims(svg)
    if dims is None or not dims[0][1] or not dims[1][1]:
        return None
    (wv, wc), (hv, hc) = dims
    assert wc is not None and hc is not None
    wi, hi = wv * wc, hv * hc  # inches
    if not (wi > 0 and hi > 0):
        return None
    d = int(min(MAX_SIDE_PX / max(wi, hi), math.sqrt(MAX_PIXELS / (wi * hi)))) + 2
    while d > 0 and not _fits((_pixels(dims[0], d), _pixels(dims[1], d))):
        d -= 1
    return d


def _what(svg: str) -> str:
    root = _ROOT.search(svg)
    tag = root.group(0) if root else ""
    w, h = _attr(tag, "width") or "?", _attr(tag, "height") or "?"
    size = f"{w.removesuffix('mm')} × {h.removesuffix('mm')} mm" if w.endswith("mm") else f"{w} × {h}"
    sheet = _attr(tag, "data-sheet")
    return f"the {sheet} sheet ({size})" if sheet else f"the drawing ({size})"


def check_size(svg: str, dpi: float) -> None:
    """Raise :class:`~drafting.core.errors.ImageSizeError` if the SVG at ``dpi`` is too large an image."""
    size = png_size(svg, dpi)
    if size is None or _fits(size):
        return
    w, h = size
    over = []
    if max(w, h) > MAX_SIDE_PX:
        over.append(f"{MAX_SIDE_PX} px a side")
    if w * h > MAX_PIXELS:
        over.append(f"{MAX_PIXELS // 1_000_000} million pixels")
    best = largest_dpi(svg)
    msg = (
        f"dpi {dpi:g}: {_what(svg)} at {dpi:g} dpi is {w} × {h} px, more than {' and more than '.join(over)}"
    )
    if best is not None:
        msg += f"; the largest dpi for it is {best}" if best else "; no dpi of 1 or more is small enough"
    raise ImageSizeError(dpi, w, h, best, msg)


def _chunk(kind: bytes, data: bytes) -> bytes:
    return (
        struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    )


#: zlib's level for the image data: 3 compresses a plate (mostly white) as well as 6, twice as fast
ZLIB_LEVEL = 3


#: an alpha byte strictly between 0 and 255: a pixel partly covered, premultiplied by cairo
_PARTIAL = re.compile(b"[\x01-\xfe]")


def _unpremultiply(row: bytearray, alpha: bytes) -> None:
    """cairo's premultiplied pixels of ``row`` (RGBA; ``alpha`` its alpha bytes) made straight, in
    place, by cairo's own rule; opaque and clear pixels (alpha 255 or 0) need nothing."""
    for m in _PARTIAL.finditer(alpha):
        k = m.start()
        a, i = alpha[k], 4 * m.start()
        row[i] = (row[i] * 255 + a // 2) // a
        row[i + 1] = (row[i + 1] * 255 + a // 2) // a
        row[i + 2] = (row[i + 2] * 255 + a // 2) // a


def encode(data: bytes, width: int, height: int, stride: int, dpi: float) -> bytes:
    """A PNG (8-bit RGBA, with ``pHYs`` for ``dpi``) of cairo's ARGB32 pixels ``data``: native-endian
    premultiplied B, G, R, A bytes (on the little-endian machines Monge runs on), ``stride`` bytes
    a row."""
    if struct.pack("=I", 1)[0] != 1:  # pragma: no cover - big-endian: A, R, G, B in memory
        raise NotImplementedError("PNG encoding of cairo pixels on a big-endian machine")
    n = 4 * width
    rows = []
    for y in range(height):
        src = data[y * stride : y * stride + n]
        row = bytearray(n)
        row[0::4], row[1::4], row[2::4], row[3::4] = src[2::4], src[1::4], src[0::4], src[3::4]
        alpha = src[3::4]
        if alpha.count(255) < width:  # a row not wholly opaque: some pixels may be partly covered
            _unpremultiply(row, alpha)
        rows.append(b"\0")  # filter type 0 (none)
        rows.append(bytes(row))
    ppm = round(dpi / 0.0254)
    return b"".join(
        (
            b"\x89PNG\r\n\x1a\n",
            _chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)),
            _chunk(b"pHYs", struct.pack(">IIB", ppm, ppm, 1)),  # unit 1: the metre
            _chunk(b"IDAT", zlib.compress(b"".join(rows), ZLIB_LEVEL)),
            _chunk(b"IEND", b""),
        )
    )


def _raster(svg: bytes, dpi: float, background: str | None) -> bytes:
    """cairosvg's drawing of ``svg``, encoded by :func:`encode`."""
    from cairosvg.surface import PNGSurface

    out: list[bytes] = []

    class _Pixels(PNGSurface):
        def finish(self) -> None:
            surface = self.cairo
            surface.flush()
            out.append(
                encode(
                    bytes(surface.get_data()),
                    surface.get_width(),
                    surface.get_height(),
                    surface.get_stride(),
                    dpi,
                )
            )
            super(PNGSurface, self).finish()  # the base Surface's finish: cairo's PNG is not written

    _Pixels.convert(bytestring=svg, dpi=dpi, background_color=background, write_to=io.BytesIO())
    return out[0]


def svg_to_png(svg: str, dpi: float = DEFAULT_DPI, *, transparent: bool = False) -> bytes:
    """Rasterise an SVG document (sized in mm) at ``dpi`` on white (or, with ``transparent``, on
    nothing: an RGBA image for printing on film); A3 at 150 dpi is 2480 × 1754 px.

    The PNG records ``dpi`` (``pHYs``). Raises :class:`~drafting.core.errors.ImageSizeError` before
    rendering if the image would exceed :data:`MAX_SIDE_PX` a side or :data:`MAX_PIXELS` in all.
    """
    if not (dpi > 0 and math.isfinite(dpi)):
        raise ValueError(f"dpi must be > 0, got {dpi!r}")
    check_size(svg, dpi)
    return _raster(svg.encode("utf-8"), dpi, None if transparent else "white")


def render_png(plate: Plate, dpi: float = DEFAULT_DPI) -> bytes:
    """The plate as a PNG image."""
    from drafting.render.svg import render_svg

    return svg_to_png(render_svg(plate, merge_strokes=True), dpi, transparent=plate.transparent)
