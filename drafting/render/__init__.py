"""Renderers: a :class:`~drafting.plate.Plate` to SVG (:mod:`.svg`), PDF (:mod:`.pdf`), PNG (:mod:`.png`).

Only :mod:`.pdf` and :mod:`.png` use cairosvg, imported inside their functions, so importing this
package (and writing SVG) never loads it.

:func:`build_outputs` renders everything a build asks for into memory, :func:`write_plate` then
writes it atomically (:func:`drafting.output.write_all`): a build that fails leaves earlier files
untouched. File names: ``STEM.svg``, ``STEM.pdf``, ``STEM.png``; for a step series
``STEM-step-K.svg`` and ``STEM-step-K.png`` per step and one multi-page ``STEM.pdf``. A figure
(:attr:`Plate.figure`) is drawn by :mod:`.figure`, without a sheet.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

from drafting.plate import Plate
from drafting.render.svg import Layout, layout_plate, render_series, render_svg

FORMATS = ("svg", "pdf", "png")

__all__ = [
    "FORMATS",
    "Layout",
    "build_outputs",
    "layout_plate",
    "render_series",
    "render_svg",
    "write_plate",
]


def build_outputs(
    plate: Plate, stem: str, formats: Iterable[str] = ("svg",), *, dpi: float = 150, series: bool = False
) -> dict[str, bytes | str]:
    """File name → content for the requested formats (see the module docstring for names)."""
    fmts = list(dict.fromkeys(formats))
    bad = [f for f in fmts if f not in FORMATS]
    if bad:
        from drafting.errors import UserError

        raise UserError(f"format {','.join(bad)}: allowed formats are {', '.join(FORMATS)}")
    if plate.figure is not None:  # a pictorial figure: no sheet, cropped (no step series)
        from drafting.render.figure import figure_outputs

        return figure_outputs(plate, stem, fmts, dpi=dpi)
    files: dict[str, bytes | str] = {}
    raster = "pdf" in fmts or "png" in fmts
    if series and plate.steps:
        layout = layout_plate(plate)
        n = len(plate.steps)
        if "svg" in fmts:
            for k in range(1, n + 1):
                files[f"{stem}-step-{k}.svg"] = render_svg(plate.prefix(k), layout)
        if raster:
            # the raster outputs draw from the same layout, with merged strokes (faster in cairosvg)
            pages = [render_svg(plate.prefix(k), layout, merge_strokes=True) for k in range(1, n + 1)]
            if "pdf" in fmts:
                from drafting.render.pdf import plate_metadata, svgs_to_pdf

                files[f"{stem}.pdf"] = svgs_to_pdf(pages, **plate_metadata(plate))
            if "png" in fmts:
                from drafting.render.png import svg_to_png

                for k, page in enumerate(pages, 1):
                    files[f"{stem}-step-{k}.png"] = svg_to_png(page, dpi, transparent=plate.transparent)
        return files
    layout = layout_plate(plate)
    if "svg" in fmts:
        files[f"{stem}.svg"] = render_svg(plate, layout)
    if raster:
        merged = render_svg(plate, layout, merge_strokes=True)
        if "pdf" in fmts:
            from drafting.render.pdf import plate_metadata, svg_to_pdf

            files[f"{stem}.pdf"] = svg_to_pdf(merged, **plate_metadata(plate))
        if "png" in fmts:
            from drafting.render.png import svg_to_png

            files[f"{stem}.png"] = svg_to_png(merged, dpi, transparent=plate.transparent)
    return files


def write_plate(
    plate: Plate,
    out_dir: str | os.PathLike[str],
    stem: str,
    formats: Iterable[str] = ("svg",),
    *,
    dpi: float = 150,
    series: bool = False,
) -> list[Path]:
    """Render and write the plate's files into ``out_dir`` atomically; returns the paths written."""
    from drafting.output import write_all

    files = build_outputs(plate, stem, formats, dpi=dpi, series=series)
    out = Path(out_dir)
    return write_all({out / name: data for name, data in files.items()})
