"""What one plate is built with (:class:`Options`: the sheet, scale, formats, title-block fields)
and the plate made from it in memory (:func:`make_plate`); no file is touched here."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

from drafting.core.record import record, replace
from drafting.sheet import Scale, Sheet, TitleBlock
from drafting.sheet.plate import Plate
from plates.catalogue import PLATES, PlateDef

T = TypeVar("T")


@record
class Options:
    sheet: Sheet | None  #: None: a figure (a catalogue entry with sheet "") built without a sheet
    scale: Scale | None
    formats: tuple[str, ...]
    dpi: int
    out: Path
    steps: bool
    title: str | None = None
    author: str = ""
    institution: str = ""
    date: str | None = None
    width: float | None = None  #: --width of a figure, in mm
    report: bool = False  #: --report: PLATE-report.json, the legibility report
    auto: bool = False  #: --sheet auto: ``sheet`` is a first candidate; :func:`choose_sheet` picks one
    details: str = "auto"  #: --details: ISO detail views where labels crowd (auto) or none


def title_block(pdef: PlateDef, opts: Options, plate_title: str, source: str) -> TitleBlock:
    return TitleBlock(
        title=opts.title or plate_title,
        construction=pdef.name,
        source=source,
        drawing_number=f"MONGE {PLATES.number(pdef.name):02d}" if pdef.name in PLATES else "MONGE",
        author=opts.author,
        institution=opts.institution,
        date=opts.date,
    )


def drawn(pdef: PlateDef, build: Callable[[], T]) -> T:
    """``build()`` with the analytic solution out of reach (:func:`constructions.guard.drawing`:
    no ``*.analytic`` import, no analytic source opened, no process started, the kernel sealed),
    unless the plate is a figure of the equations (:attr:`PlateDef.from_equations`). A plate is
    what was drawn and read: a plate builder that reached for the answer fails here."""
    if pdef.from_equations:
        return build()
    from constructions.guard import drawing

    with drawing(pdef.name):
        return build()


def make_plate(pdef: PlateDef, values: dict[str, Any], opts: Options) -> Plate:
    """Build the plate in memory (no file is touched)."""
    builder = pdef.load()
    block = title_block(pdef, opts, pdef.title or pdef.description, pdef.source)
    p = drawn(pdef, lambda: builder(values, opts.sheet, opts.scale, block))
    if opts.details != p.details:
        p = replace(p, details=opts.details)
    if opts.width is not None and p.figure is not None:
        from drafting.render.figure import with_width

        p = with_width(p, opts.width)
    return p
