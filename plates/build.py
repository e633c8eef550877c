"""``monge build``: plates from the catalogue to SVG, PDF and PNG.

Every plate is built completely in memory before anything is written; files are then written
atomically (temporary file and rename), so a failed build leaves earlier outputs untouched.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from drafting.errors import UserError
from drafting.plate import Plate
from drafting.sheet import Scale, Sheet, TitleBlock, parse_scale
from plates.catalogue import PLATES, PlateDef, generic_def, plate

FORMATS = ("svg", "pdf", "png")


@dataclass(frozen=True, slots=True)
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


def parse_formats(text: str) -> tuple[str, ...]:
    fmts = tuple(f.strip().lower() for f in text.split(",") if f.strip())
    bad = [f for f in fmts if f not in FORMATS]
    if not fmts or bad:
        raise UserError(f"--format {text!r}: allowed are comma lists of {', '.join(FORMATS)}, e.g. svg,pdf")
    return fmts


def title_block(pdef: PlateDef, opts: Options, plate_title: str, source: str) -> TitleBlock:
    return TitleBlock(
        title=opts.title or plate_title,
        construction=pdef.name,
        source=source,
        drawing_number=f"MONGE {list(PLATES).index(pdef.name) + 1:02d}" if pdef.name in PLATES else "MONGE",
        author=opts.author,
        institution=opts.institution,
        date=opts.date,
    )


def make_plate(pdef: PlateDef, values: dict[str, Any], opts: Options) -> Plate:
    """Build the plate in memory (no file is touched)."""
    builder = pdef.load()
    block = title_block(pdef, opts, pdef.title or pdef.description, pdef.source)
    p = builder(values, opts.sheet, opts.scale, block)
    if opts.width is not None and p.figure is not None:
        from drafting.render.figure import with_width

        p = with_width(p, opts.width)
    return p


def render_files(pdef: PlateDef, p: Plate, opts: Options) -> dict[Path, bytes | str]:
    """Every output file of one plate, in memory, keyed by path.

    ``PLATE.svg|pdf|png``; with ``--steps`` also ``PLATE-step-K.svg|png`` per step, the series as
    one multi-page ``PLATE-steps.pdf``, and the construction protocol ``PLATE-protocol.txt``.
    """
    from drafting.render import build_outputs

    files: dict[Path, bytes | str] = {}
    for name, data in build_outputs(p, pdef.name, opts.formats, dpi=opts.dpi).items():
        files[opts.out / name] = data
    if opts.steps and pdef.series and p.steps:
        series = build_outputs(p, pdef.name, opts.formats, dpi=opts.dpi, series=True)
        for name, data in series.items():
            if name == f"{pdef.name}.pdf":
                name = f"{pdef.name}-steps.pdf"
            files[opts.out / name] = data
        files[opts.out / f"{pdef.name}-protocol.txt"] = _protocol(p)
    return files


def _protocol(p: Plate) -> str:
    from drafting.steps import protocol

    return protocol(p.steps) + "\n"


def write(files: dict[Path, bytes | str]) -> None:
    """Write every file atomically; all temporary files are written before any is renamed."""
    from drafting.output import write_all

    for path in files:
        path.parent.mkdir(parents=True, exist_ok=True)
    write_all({str(path): data for path, data in files.items()})


def _values(pdef: PlateDef, args: argparse.Namespace) -> dict[str, Any]:
    c = pdef.construction
    if c is None or not c.specs:
        if args.param or args.params:
            raise UserError(f"plate {pdef.name!r} takes no parameters")
        return c.defaults if c is not None else {}
    from plates.cli import resolve_values

    # a plate may take more keys than its construction (e.g. a net's overlay): its module's SPECS
    module = importlib.import_module(pdef.builder.partition(":")[0])
    return resolve_values(c, args, getattr(module, "SPECS", None))


def _plate_def(name: str) -> PlateDef:
    """A catalogue plate, or the generic plate of a construction defined in a file."""
    from constructions.registry import from_file, is_file_name

    if not is_file_name(name):
        return plate(name)
    c = from_file(name)
    if c.draft is None:
        raise UserError(f"{name}: construction {c.name} has no graphical path (draft) to build")
    return generic_def(c)


def build_command(args: argparse.Namespace) -> int:
    if args.all == bool(args.plate):
        raise UserError("name one plate, or --all for the catalogue (see 'monge list')")
    formats = parse_formats(args.format)
    if not 10 <= args.dpi <= 2400:
        raise UserError(f"--dpi {args.dpi}: allowed are 10 to 2400")
    scale = parse_scale(args.scale)
    names = list(PLATES) if args.all else [args.plate]
    defs = [_plate_def(n) for n in names]
    tty = sys.stderr.isatty()
    built: dict[Path, bytes | str] = {}
    width = None
    if getattr(args, "width", None):
        from drafting.render.figure import parse_width

        width = parse_width(args.width)
    for i, pdef in enumerate(defs, 1):
        size = args.sheet or pdef.sheet  # "" in the catalogue: a figure, without a sheet
        if width is not None and size and not args.all:
            raise UserError(
                f"--width applies to figures built without --sheet; {pdef.name!r} is drawn on a sheet"
            )
        orientation = args.orientation or pdef.orientation
        sheet = Sheet(size, orientation, zones=bool(getattr(args, "zones", False))) if size else None  # type: ignore[arg-type]
        opts = Options(
            sheet,
            scale,
            formats,
            args.dpi,
            Path(args.out),
            args.steps,
            args.title,
            args.author or "",
            args.institution or "",
            args.date,
            width,
        )
        t = time.perf_counter()
        values = _values(pdef, args)
        p = make_plate(pdef, values, opts)
        files = render_files(pdef, p, opts)
        built.update(files)
        if args.all:
            _progress(i, len(defs), pdef.name, time.perf_counter() - t, tty)
    write(built)
    for path in sorted(built):
        print(path)
    return 0


def _progress(i: int, n: int, name: str, seconds: float, tty: bool) -> None:
    if tty:
        width = 30
        done = int(width * i / n)
        bar = "#" * done + "." * (width - done)
        end = "\n" if i == n else ""
        sys.stderr.write(f"\r[{bar}] {i}/{n} {name:<24} {seconds:.2f} s{end}")
    else:
        sys.stderr.write(f"[{i}/{n}] {name} ({seconds:.2f} s)\n")
    sys.stderr.flush()
