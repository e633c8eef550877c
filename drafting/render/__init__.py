"""Renderers: a :class:`~drafting.sheet.plate.Plate` laid out once into the render model
(:mod:`.scene` → :mod:`.model`), then drawn by one backend per format.

:data:`BUILTIN` maps a format to its :class:`BackendInfo`: the module and function that draws it
(``module:function``, imported on first use, as matplotlib's backend table), the file suffix and
whether a step series gets a file per step. :func:`backends` adds those of installed
distributions (entry-point group ``monge.backends``, each naming a :class:`BackendInfo`); a
backend function is a :class:`Backend`: SVG (:mod:`.svg`), PDF drawn directly
(:mod:`.pdf`, reportlab), PNG (:mod:`.png`, cairosvg from the SVG), HTML step player
(:mod:`.html`), DXF (:mod:`.dxf`, ezdxf), TikZ and a LaTeX document (:mod:`.tikz`), beamer
slides (:mod:`.beamer`) and the step series as GIF or APNG (:mod:`.gif`, Pillow). Each
backend function takes ``(plate, stem,
series=…, dpi=…, cache=…)`` and returns file name → content; ``cache`` shares the layout and the
documents between the backends of one build.

:func:`build_outputs` renders everything a build asks for into memory, :func:`plates.output.write_plate` then
writes it atomically (:func:`plates.output.write_all`): a build that fails leaves earlier files
untouched. File names: ``STEM.svg``, ``STEM.pdf``, ``STEM.png``; for a step series
``STEM-step-K.svg`` and ``STEM-step-K.png`` per step and one multi-page ``STEM.pdf``;
``STEM.tikz``, ``STEM.tex``, ``STEM-slides.tex`` (beamer), ``STEM.gif`` and ``STEM.apng`` (the
step series). A figure
(:attr:`Plate.figure`) is drawn by :mod:`.figure`, without a sheet.
"""

from __future__ import annotations

import importlib
from collections.abc import Iterable
from typing import Any, Protocol

from drafting.core.errors import UserError
from drafting.core.record import record
from drafting.sheet.plate import Plate

#: the entry-point group of installed backends; each entry point names a :class:`BackendInfo`
ENTRY_POINT_GROUP = "monge.backends"


class Backend(Protocol):
    """A backend function: the plate (or its step series) as file name → content."""

    def __call__(
        self, plate: Plate, stem: str, *, dpi: float, series: bool, cache: dict[str, Any]
    ) -> dict[str, bytes | str]: ...


@record
class BackendInfo:
    """One output format: ``target`` (``module:function``, a :class:`Backend`), the ``suffix``
    of its files, whether a step series has a file per step (``series``; else one file holds
    every step, or none) and a line about it."""

    name: str
    target: str
    suffix: str
    series: bool = False
    description: str = ""

    def load(self) -> Backend:
        """The backend function, its module imported now."""
        module, _, func = self.target.partition(":")
        fn: Backend = getattr(importlib.import_module(module), func)
        return fn


#: the formats Monge ships, by name
BUILTIN: dict[str, BackendInfo] = {
    b.name: b
    for b in (
        BackendInfo("svg", "drafting.render.backends:svg", ".svg", True, "SVG 1.1"),
        BackendInfo(
            "pdf", "drafting.render.backends:pdf", ".pdf", True, "PDF (a multi-page PDF for a series)"
        ),
        BackendInfo("png", "drafting.render.backends:png", ".png", True, "PNG at --dpi"),
        BackendInfo("html", "drafting.render.html:backend", ".html", False, "the HTML step player"),
        BackendInfo("dxf", "drafting.render.dxf:backend", ".dxf", False, "DXF for CAD, a layer per step"),
        BackendInfo(
            "tikz", "drafting.render.tikz:backend", ".tikz", False, "a tikzpicture to \\input in LaTeX"
        ),
        BackendInfo(
            "tex", "drafting.render.tikz:tex_backend", ".tex", False, "a LaTeX document of the picture"
        ),
        BackendInfo(
            "beamer", "drafting.render.beamer:backend", "-slides.tex", False, "beamer slides, a step each"
        ),
        BackendInfo("gif", "drafting.render.gif:backend", ".gif", False, "the step series animated"),
        BackendInfo("apng", "drafting.render.gif:apng_backend", ".apng", False, "the step series as APNG"),
    )
}
#: format → the backend's ``module:function`` (the built-in ones)
BACKENDS: dict[str, str] = {name: b.target for name, b in BUILTIN.items()}
FORMATS = tuple(BUILTIN)

__all__ = [
    "BACKENDS",
    "BUILTIN",
    "FORMATS",
    "Backend",
    "BackendInfo",
    "all_backends",
    "backend",
    "build_outputs",
    "info",
]

_ALL: dict[str, BackendInfo] | None = None


def all_backends() -> dict[str, BackendInfo]:
    """The built-in formats, then those of installed distributions (read once, on first call)."""
    global _ALL
    if _ALL is None:
        from importlib.metadata import entry_points

        table = dict(BUILTIN)
        for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
            try:
                info = ep.load()
            except Exception as exc:  # a broken plug-in is the user's error, not a crash
                raise UserError(
                    f"backend entry point {ep.name} = {ep.value}: cannot be loaded ({exc})"
                ) from None
            if not isinstance(info, BackendInfo):
                raise UserError(
                    f"backend entry point {ep.name} = {ep.value}: names {type(info).__name__}, "
                    "not a drafting.render.BackendInfo"
                )
            if info.name in table:
                raise UserError(
                    f"backend entry point {ep.name}: a format {info.name!r} is already registered"
                )
            table[info.name] = info
        _ALL = table
    return _ALL


def info(fmt: str) -> BackendInfo:
    """Format ``fmt``'s backend (installed distributions are looked at only for a format that is
    not built in: reading entry points costs start-up time)."""
    found = BUILTIN.get(fmt) or all_backends().get(fmt)
    if found is None:
        raise UserError(f"format {fmt}: allowed formats are {', '.join(all_backends())}")
    return found


def backend(fmt: str) -> Backend:
    """The function that draws format ``fmt`` (imported on first use)."""
    return info(fmt).load()


def build_outputs(
    plate: Plate, stem: str, formats: Iterable[str] = ("svg",), *, dpi: float = 150, series: bool = False
) -> dict[str, bytes | str]:
    """File name → content for the requested formats (see the module docstring for names)."""
    fmts = list(dict.fromkeys(f.lower() for f in formats))
    files: dict[str, bytes | str] = {}
    cache: dict[str, Any] = {}
    draw = [backend(f) for f in fmts]  # an unknown format fails before anything is drawn
    for fn in draw:
        files.update(fn(plate, stem, dpi=dpi, series=series and bool(plate.steps), cache=cache))
    return files
