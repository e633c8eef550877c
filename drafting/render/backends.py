"""The SVG, PDF and PNG backends of :data:`drafting.render.BACKENDS`.

Each takes ``(plate, stem, *, dpi, series, cache)`` and returns file name → content. ``cache``
holds what the backends of one build share: the layout (labels placed once for a whole step
series) and the render-model documents with merged strokes that the PDF and the PNG both draw.
A figure (:attr:`Plate.figure`) is laid out by :mod:`.figure`, without a sheet.
"""

from __future__ import annotations

from typing import Any

from drafting.render import model as m
from drafting.sheet.plate import Plate


def _layout(plate: Plate, cache: dict[str, Any]) -> Any:
    if "layout" not in cache:
        if plate.figure is not None:
            from drafting.render.figure import layout_figure

            cache["layout"] = layout_figure(plate)
        else:
            from drafting.render.scene import layout_plate

            cache["layout"] = layout_plate(plate)
    return cache["layout"]


def _pages(plate: Plate, series: bool) -> list[Plate]:
    return [plate.prefix(k) for k in range(1, len(plate.steps) + 1)] if series else [plate]


def _docs(plate: Plate, series: bool, merge: bool, cache: dict[str, Any]) -> list[m.Doc]:
    key = f"docs-{series}-{merge}"
    if key not in cache:
        layout = _layout(plate, cache)
        if plate.figure is not None:
            from drafting.render.figure import figure_doc

            cache[key] = [figure_doc(plate, layout, merge_strokes=merge)]
        else:
            from drafting.render.scene import scene

            cache[key] = [scene(p, layout, merge_strokes=merge) for p in _pages(plate, series)]
    docs: list[m.Doc] = cache[key]
    return docs


def docs(plate: Plate, *, series: bool = False, merge: bool = False, cache: dict[str, Any]) -> list[m.Doc]:
    """The render-model documents of one build, made once and shared through ``cache``: the
    plate, or (``series``) a page per step prefix; a figure's one document (the TikZ, beamer and
    GIF backends draw these)."""
    return _docs(plate, series, merge, cache)


def _names(stem: str, ext: str, n: int, series: bool) -> list[str]:
    return [f"{stem}-step-{k}.{ext}" for k in range(1, n + 1)] if series else [f"{stem}.{ext}"]


def svg(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    from drafting.render.svg import emit

    series = series and plate.figure is None
    docs = _docs(plate, series, False, cache)
    return dict(zip(_names(stem, "svg", len(docs), series), (emit(d) for d in docs), strict=True))


def pdf(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    """One PDF: the plate, or the step series a page per step (``STEM.pdf`` either way)."""
    from drafting.render.pdf import docs_to_pdf, plate_metadata

    series = series and plate.figure is None
    return {f"{stem}.pdf": docs_to_pdf(_docs(plate, series, True, cache), **plate_metadata(plate))}


def png(
    plate: Plate, stem: str, *, dpi: float = 150, series: bool = False, cache: dict[str, Any]
) -> dict[str, bytes | str]:
    from drafting.render.png import svg_to_png
    from drafting.render.svg import emit

    series = series and plate.figure is None
    docs = _docs(plate, series, True, cache)
    transparent = plate.transparent
    return {
        name: svg_to_png(emit(d), dpi, transparent=transparent)
        for name, d in zip(_names(stem, "png", len(docs), series), docs, strict=True)
    }
