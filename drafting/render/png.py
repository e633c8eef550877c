"""PNG output through cairosvg (imported lazily), on a white background at a chosen dpi."""

from __future__ import annotations

from drafting.plate import Plate

DEFAULT_DPI = 150


def svg_to_png(svg: str, dpi: float = DEFAULT_DPI, *, transparent: bool = False) -> bytes:
    """Rasterise an SVG document (sized in mm) at ``dpi`` on white (or, with ``transparent``, on
    nothing: an RGBA image for printing on film); A3 at 150 dpi is 2480 × 1754 px."""
    if not dpi > 0:
        raise ValueError(f"dpi must be > 0, got {dpi!r}")
    import cairosvg

    background = None if transparent else "white"
    out = cairosvg.svg2png(bytestring=svg.encode("utf-8"), dpi=dpi, background_color=background)
    assert isinstance(out, bytes)
    return out


def render_png(plate: Plate, dpi: float = DEFAULT_DPI) -> bytes:
    """The plate as a PNG image."""
    from drafting.render.svg import render_svg

    return svg_to_png(render_svg(plate, merge_strokes=True), dpi, transparent=plate.transparent)
