"""The step series as an animation: ``--format gif`` writes ``STEM.gif``, ``--format apng``
``STEM.apng`` (an animated PNG), through Pillow (imported here, lazily).

One frame per step: frame k is page k of the step series (steps 1..k, step k highlighted, as
``--steps`` draws it), rasterised at ``--dpi`` on white by :mod:`drafting.render.png`; a figure's
frame k shows its first k steps. Each frame is shown :data:`STEP_MS`, the last one
:data:`LAST_MS`, and the animation loops. All frames share one palette of at most
:data:`COLOURS` colours (made from every frame, so no step's colours are lost; no dithering, so
the line work stays crisp and the file small), and Pillow writes only the region that changed
from one frame to the next (GIF and APNG alike). The bytes depend only on the plate and the dpi.

Why Pillow, a runtime dependency for these two formats only: GIF needs LZW compression and a
palette quantiser, APNG frame control chunks; Pillow has all three, is maintained, installs from
wheels everywhere, and is imported only when an animation is asked for.
"""

from __future__ import annotations

import io
from typing import Any

from drafting.core.record import replace
from drafting.render import model as m
from drafting.sheet.plate import Plate

__all__ = ["COLOURS", "LAST_MS", "STEP_MS", "apng_backend", "backend", "frames"]

STEP_MS = 1500  #: how long a step's frame is shown (ms)
LAST_MS = 5000  #: the last frame, the whole construction, held longer
COLOURS = 128  #: the palette: black, greys, the result blue, the highlight red and their antialiasing (64 moved the 5:1 detail views' grey lines across the ink threshold)


def _step_docs(plate: Plate, cache: dict[str, Any]) -> list[m.Doc]:
    """One render-model document per step: the step series' pages, or a figure's step prefixes."""
    from drafting.render.backends import docs

    if plate.figure is None:
        return (
            docs(plate, series=True, merge=True, cache=cache)
            if plate.steps
            else docs(plate, merge=True, cache=cache)
        )
    from drafting.render.figure import figure_doc, layout_figure

    fl = layout_figure(plate)
    n = len(fl.plate.steps)
    if n == 0:
        return [figure_doc(plate, fl, merge_strokes=True)]
    return [
        figure_doc(plate, replace(fl, plate=fl.plate.prefix(k)), merge_strokes=True) for k in range(1, n + 1)
    ]


def frames(plate: Plate, dpi: float, cache: dict[str, Any]) -> list[Any]:
    """The animation's frames as Pillow images in one shared palette (mode ``P``)."""
    from PIL import Image

    from drafting.render.png import svg_to_png
    from drafting.render.svg import emit

    rgb = [Image.open(io.BytesIO(svg_to_png(emit(d), dpi))).convert("RGB") for d in _step_docs(plate, cache)]
    # the palette from every frame: a strip of each one, nearest-neighbour so no colour is invented
    w, h = rgb[0].size
    k = max(1, round((w * h / 250_000) ** 0.5))
    thumbs = [f.resize((max(1, w // k), max(1, h // k)), Image.Resampling.NEAREST) for f in rgb]
    tw, th = thumbs[0].size
    strip = Image.new("RGB", (tw, th * len(thumbs)), "white")
    for i, t in enumerate(thumbs):
        strip.paste(t, (0, i * th))
    palette = strip.quantize(COLOURS, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    return [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in rgb]


def _save(images: list[Any], fmt: str, dpi: float) -> bytes:
    buf = io.BytesIO()
    durations = [STEP_MS] * (len(images) - 1) + [LAST_MS]
    extra: dict[str, Any] = (
        {"disposal": 1} if fmt == "GIF" else {"disposal": 0, "blend": 0, "default_image": False}
    )
    images[0].save(
        buf,
        format=fmt,
        save_all=True,
        append_images=images[1:],
        duration=durations,
        loop=0,
        optimize=False,
        **extra,
    )
    return buf.getvalue()


def backend(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    """``STEM.gif``: a frame per step, looping, the last frame held longer."""
    return {f"{stem}.gif": _save(_cached_frames(plate, dpi, cache), "GIF", dpi)}


def apng_backend(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    """``STEM.apng``: the same animation as an animated PNG (full colour readers, no 256 limit)."""
    return {f"{stem}.apng": _save(_cached_frames(plate, dpi, cache), "PNG", dpi)}


def _cached_frames(plate: Plate, dpi: float, cache: dict[str, Any]) -> list[Any]:
    key = f"gif-frames-{dpi}"
    if key not in cache:
        cache[key] = frames(plate, dpi, cache)
    out: list[Any] = cache[key]
    return out
