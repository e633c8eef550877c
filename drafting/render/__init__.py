"""Renderers: a :class:`~drafting.plate.Plate` laid out once into the render model
(:mod:`.scene` → :mod:`.model`), then drawn by one backend per format.

:data:`BACKENDS` maps a format to the module and function that draws it (``module:function``,
imported on first use, as matplotlib's backend table): SVG (:mod:`.svg`), PDF drawn directly
(:mod:`.pdf`, reportlab), PNG (:mod:`.png`, cairosvg from the SVG), HTML step player
(:mod:`.html`), DXF (:mod:`.dxf`, ezdxf), TikZ and a LaTeX document (:mod:`.tikz`), beamer
slides (:mod:`.beamer`) and the step series as GIF or APNG (:mod:`.gif`, Pillow). Each backend function takes ``(plate, stem,
series=…, dpi=…, cache=…)`` and returns file name → content; ``cache`` shares the layout and the
documents between the backends of one build.

:func:`build_outputs` renders everything a build asks for into memory, :func:`write_plate` then
writes it atomically (:func:`drafting.output.write_all`): a build that fails leaves earlier files
untouched. File names: ``STEM.svg``, ``STEM.pdf``, ``STEM.png``; for a step series
``STEM-step-K.svg`` and ``STEM-step-K.png`` per step and one multi-page ``STEM.pdf``; ``STEM.tikz``,
``STEM.tex``, ``STEM-slides.tex`` (beamer), ``STEM.gif`` and ``STEM.apng`` (the step series). A figure
(:attr:`Plate.figure`) is drawn by :mod:`.figure`, without a sheet.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from drafting.plate import Plate

#: format → the backend's ``module:function``
BACKENDS: dict[str, str] = {
    "svg": "drafting.render.backends:svg",
    "pdf": "drafting.render.backends:pdf",
    "png": "drafting.render.backends:png",
    "html": "drafting.render.html:backend",
    "dxf": "drafting.render.dxf:backend",
    "tikz": "drafting.render.tikz:backend",
    "tex": "drafting.render.tikz:tex_backend",
    "beamer": "drafting.render.beamer:backend",
    "gif": "drafting.render.gif:backend",
    "apng": "drafting.render.gif:apng_backend",
}
FORMATS = tuple(BACKENDS)

__all__ = ["BACKENDS", "FORMATS", "backend", "build_outputs", "write_plate"]


def backend(fmt: str) -> Callable[..., dict[str, bytes | str]]:
    """The function that draws format ``fmt`` (imported on first use)."""
    module, _, func = BACKENDS[fmt].partition(":")
    fn: Callable[..., dict[str, bytes | str]] = getattr(importlib.import_module(module), func)
    return fn


def build_outputs(
    plate: Plate, stem: str, formats: Iterable[str] = ("svg",), *, dpi: float = 150, series: bool = False
) -> dict[str, bytes | str]:
    """File name → content for the requested formats (see the module docstring for names)."""
    fmts = list(dict.fromkeys(f.lower() for f in formats))
    bad = [f for f in fmts if f not in BACKENDS]
    if bad:
        from drafting.errors import UserError

        raise UserError(f"format {','.join(bad)}: allowed formats are {', '.join(FORMATS)}")
    files: dict[str, bytes | str] = {}
    cache: dict[str, Any] = {}
    for fmt in fmts:
        files.update(backend(fmt)(plate, stem, dpi=dpi, series=series and bool(plate.steps), cache=cache))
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
