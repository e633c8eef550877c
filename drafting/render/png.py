"""PNG output through cairosvg (imported lazily), on a white background at a chosen dpi.

The image carries its resolution: a ``pHYs`` chunk right after ``IHDR`` with the pixels per metre,
``round(dpi / 0.0254)`` both ways (cairo writes none), so that an image program prints it at the
sheet's true size.

Before anything is rendered the image size is checked: at most :data:`MAX_SIDE_PX` pixels a side
(cairo's limit for an image surface) and :data:`MAX_PIXELS` pixels in all (4 bytes a pixel: 1 GB
of memory for the surface alone). A larger image raises :class:`~drafting.errors.ImageSizeError`
naming the size and the largest dpi that works for that sheet, e.g. ``dpi 1000: the A1 sheet
(841 × 594 mm) at 1000 dpi is 33110 × 23386 px, more than 32767 px a side and more than 250
million pixels; the largest dpi for it is 568``.
"""

from __future__ import annotations

import math
import re
import struct
import zlib

from drafting.errors import ImageSizeError
from drafting.plate import Plate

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
    """Raise :class:`~drafting.errors.ImageSizeError` if the SVG at ``dpi`` is too large an image."""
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


def with_dpi(png: bytes, dpi: float) -> bytes:
    """The PNG with a ``pHYs`` chunk for ``dpi`` right after ``IHDR`` (replacing any it had)."""
    if png[:8] != b"\x89PNG\r\n\x1a\n" or png[12:16] != b"IHDR":
        raise ValueError("not a PNG image")
    ppm = round(dpi / 0.0254)
    phys = _chunk(b"pHYs", struct.pack(">IIB", ppm, ppm, 1))  # unit 1: the metre
    ihdr_end = 8 + 12 + struct.unpack(">I", png[8:12])[0]
    out = [png[:ihdr_end], phys]
    i = ihdr_end
    while i + 8 <= len(png):  # copy the other chunks, dropping an old pHYs
        n = struct.unpack(">I", png[i : i + 4])[0]
        kind = png[i + 4 : i + 8]
        if kind == b"IDAT":
            out.append(png[i:])
            break
        if kind != b"pHYs":
            out.append(png[i : i + 12 + n])
        i += 12 + n
    return b"".join(out)


def svg_to_png(svg: str, dpi: float = DEFAULT_DPI, *, transparent: bool = False) -> bytes:
    """Rasterise an SVG document (sized in mm) at ``dpi`` on white (or, with ``transparent``, on
    nothing: an RGBA image for printing on film); A3 at 150 dpi is 2480 × 1754 px.

    The PNG records ``dpi`` (``pHYs``). Raises :class:`~drafting.errors.ImageSizeError` before
    rendering if the image would exceed :data:`MAX_SIDE_PX` a side or :data:`MAX_PIXELS` in all.
    """
    if not (dpi > 0 and math.isfinite(dpi)):
        raise ValueError(f"dpi must be > 0, got {dpi!r}")
    check_size(svg, dpi)
    import cairosvg

    background = None if transparent else "white"
    out = cairosvg.svg2png(bytestring=svg.encode("utf-8"), dpi=dpi, background_color=background)
    assert isinstance(out, bytes)
    return with_dpi(out, dpi)


def render_png(plate: Plate, dpi: float = DEFAULT_DPI) -> bytes:
    """The plate as a PNG image."""
    from drafting.render.svg import render_svg

    return svg_to_png(render_svg(plate, merge_strokes=True), dpi, transparent=plate.transparent)
