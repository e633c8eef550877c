"""``monge build``: plates from the catalogue to SVG, PDF and PNG.

Every plate is built completely in memory before anything is written; files are then written
atomically (temporary file and rename), so a failed build leaves earlier outputs untouched and
no stray file. The output folder is checked before any plate is drawn.

``--all --jobs N`` builds the plates in N processes; each plate is built from its name alone, as
in one process, so the files are the same bytes (the written set is the same: all or none).

Options mean what they say or are refused: ``--steps`` needs a plate with a step series,
``--zones`` a sheet, ``--scale`` and ``--width`` are two ways of sizing a figure (give one), and a
parameter a plate does not draw (:data:`NOT_DRAWN`) is refused. With ``--all`` each plate takes
the options that apply to it.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import math
import os
import stat
import sys
import time
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from drafting.errors import MongeError, UserError
from drafting.plate import Plate
from drafting.record import record
from drafting.sheet import PREFERRED, Scale, Sheet, TitleBlock, parse_scale
from drafting.steps import Step
from plates.catalogue import PLATES, PlateDef, generic_def, plate

#: what ``--format`` takes: every backend of the render model (:data:`drafting.render.BACKENDS`)
FORMATS = ("svg", "pdf", "png", "html", "dxf")
#: the formats a step series has a file per step in (HTML and DXF hold every step in one file)
SERIES_FORMATS = ("svg", "pdf", "png")
#: the most processes ``--jobs`` starts
MAX_JOBS = 64

#: parameters a plate takes (its construction's) but does not draw: the image net is the
#: photograph's own net, which distortion does not change (it corrects the map: §IV)
NOT_DRAWN: dict[str, tuple[str, ...]] = {
    "abdel-messih-image-net": ("distortion", "exaggerate"),
    "abdel-messih-image-net-overlay": ("distortion", "exaggerate"),
}
_NOT_DRAWN_WHY = (
    "distortion and exaggerate correct the map (abdel-messih-map-net), not the image net; leave them out"
)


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


def protocol_text(steps: tuple[Step, ...] | list[Step]) -> str:
    """The construction protocol as ``monge protocol`` prints it and ``--steps`` writes it to
    ``PLATE-protocol.txt``: one text, ending in a newline."""
    from drafting.steps import protocol

    return protocol(steps) + "\n"


def render_files(pdef: PlateDef, p: Plate, opts: Options) -> dict[Path, bytes | str]:
    """Every output file of one plate, in memory, keyed by path.

    ``PLATE.svg|pdf|png``; with ``--steps`` also ``PLATE-step-K.svg|png`` per step, the series as
    one multi-page ``PLATE-steps.pdf``, and the construction protocol ``PLATE-protocol.txt``.
    """
    from drafting.render import build_outputs

    files: dict[Path, bytes | str] = {}
    for name, data in build_outputs(p, pdef.name, opts.formats, dpi=opts.dpi).items():
        files[opts.out / name] = data
    series_formats = [f for f in opts.formats if f in SERIES_FORMATS]
    if opts.steps and pdef.series and p.steps and series_formats:
        series = build_outputs(p, pdef.name, series_formats, dpi=opts.dpi, series=True)
        for name, data in series.items():
            if name == f"{pdef.name}.pdf":
                name = f"{pdef.name}-steps.pdf"
            files[opts.out / name] = data
        files[opts.out / f"{pdef.name}-protocol.txt"] = protocol_text(p.steps)
    if opts.report:
        files[opts.out / f"{pdef.name}-report.json"] = legibility_json(p)
    return files


def legibility_json(p: Plate) -> str:
    """``--report``: the legibility report of the plate (:mod:`drafting.legibility`) as JSON."""
    import json

    from drafting.legibility import report

    if p.figure is not None:
        from drafting.render.figure import layout_figure

        fl = layout_figure(p)
        data = report(fl.plate, fl.layout).as_json()
    else:
        from drafting.render.scene import layout_plate

        data = report(p, layout_plate(p)).as_json()
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


# -- the output folder -------------------------------------------------------------------------


def check_out(text: str) -> Path:
    """``--out``: a folder that exists or can be made, checked before anything is drawn."""
    if not text.strip():
        raise UserError("--out '': give an output folder, e.g. --out plates/out")
    out = Path(text)
    probe = out
    while True:
        try:
            st = probe.stat()
        except (FileNotFoundError, NotADirectoryError):
            if probe.parent == probe:
                return out
            probe = probe.parent
            continue
        except OSError as exc:
            raise UserError(f"--out {text}: cannot use {probe} ({exc.strerror})") from None
        break
    where = "it" if probe == out else str(probe)
    if not stat.S_ISDIR(st.st_mode):
        raise UserError(f"--out {text}: {where} exists and is not a folder; name a folder for the plates")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise UserError(f"--out {text}: {where} is not writable; choose another folder")
    return out


def write(files: Mapping[Path, bytes | str]) -> None:
    """Write every file atomically; all temporary files are written before any is renamed.

    Folders made for the files are removed again when the files cannot be written."""
    from drafting.output import write_all

    made: list[Path] = []
    try:
        for folder in sorted({path.parent for path in files}):
            for d in reversed([folder, *folder.parents]):
                if not d.exists():
                    try:
                        d.mkdir()
                    except OSError as exc:
                        raise UserError(f"the folder {d} cannot be made ({exc.strerror or exc})") from None
                    made.append(d)
        write_all({str(path): data for path, data in files.items()})
    except UserError:  # drafting.output's OutputError: its message names the path already
        _remove(made)
        raise
    except OSError as exc:
        _remove(made)
        name = exc.filename or next(iter(files), "")
        raise UserError(f"cannot write {name}: {exc.strerror or exc}") from None
    except BaseException:
        _remove(made)
        raise


def _remove(folders: list[Path]) -> None:
    for d in reversed(folders):
        with contextlib.suppress(OSError):  # not empty: someone else's files
            d.rmdir()


# -- one plate ---------------------------------------------------------------------------------


def _values(pdef: PlateDef, args: argparse.Namespace) -> tuple[dict[str, Any], dict[str, Any]]:
    """The plate's values and those the user gave."""
    c = pdef.construction
    if c is None or not c.specs:
        if args.param or args.params is not None:
            raise UserError(f"plate {pdef.name!r} takes no parameters")
        return (c.defaults if c is not None else {}), {}
    from plates.cli import resolve_given, show_value

    # a plate may take more keys than its construction (e.g. a net's overlay): its module's SPECS
    module = importlib.import_module(pdef.builder.partition(":")[0])
    values, given = resolve_given(c, args, getattr(module, "SPECS", None))
    unused = [k for k in NOT_DRAWN.get(pdef.name, ()) if k in given]
    if unused:
        shown = ", ".join(f"{k}={show_value(given[k])}" for k in unused)
        raise UserError(f"plate {pdef.name} does not use {shown}: {_NOT_DRAWN_WHY}")
    return values, given


def _plate_def(name: str) -> PlateDef:
    """A catalogue plate, or the generic plate of a construction defined in a file."""
    from constructions.registry import from_file, is_file_name

    if not is_file_name(name):
        return plate(name)
    c = from_file(name)
    if c.draft is None:
        raise UserError(f"{name}: construction {c.name} has no graphical path (draft) to build")
    return generic_def(c)


@record
class Common:
    """The options every plate of a run shares."""

    scale: Scale | None
    formats: tuple[str, ...]
    dpi: int
    out: Path
    width: float | None


def _options(pdef: PlateDef, args: argparse.Namespace, common: Common) -> Options:
    size = args.sheet or pdef.sheet  # "" in the catalogue: a figure, without a sheet
    single = not args.all
    if single and common.width is not None and size:
        raise UserError(
            f"--width applies to figures built without --sheet; {pdef.name!r} is drawn on a sheet"
        )
    if single and args.zones and not size:
        raise UserError(
            f"--zones: {pdef.name} is a figure without a sheet, so it has no margin for zones; "
            "add --sheet A4 (or larger) or leave --zones out"
        )
    if single and args.steps and not pdef.series:
        raise UserError(f"--steps: plate {pdef.name} has no step series; leave --steps out")
    orientation = args.orientation or pdef.orientation
    sheet = Sheet(size, orientation, zones=bool(args.zones)) if size else None  # type: ignore[arg-type]
    return Options(
        sheet,
        common.scale,
        common.formats,
        common.dpi,
        common.out,
        args.steps,
        args.title,
        args.author or "",
        args.institution or "",
        args.date,
        common.width,
        bool(getattr(args, "report", False)),
    )


def build_one(pdef: PlateDef, args: argparse.Namespace, common: Common) -> dict[Path, bytes | str]:
    """One plate's files, in memory; a drafting failure names the parameters given."""
    from plates.cli import drawing

    opts = _options(pdef, args, common)
    values, given = _values(pdef, args)
    with drawing(given, f"plate {pdef.name} cannot be drawn", args.scale):
        return render_files(pdef, make_plate(pdef, values, opts), opts)


def _job(name: str, args: argparse.Namespace, common: Common) -> tuple[str, Any, float]:
    """A ``--jobs`` worker: ``("ok", files, seconds)`` or ``("error", message, seconds)``.

    Errors come back as their one-line message: Monge's errors carry their own arguments and do
    not survive pickling as themselves."""
    t = time.perf_counter()
    try:
        files = build_one(_plate_def(name), args, common)
    except (MongeError, ArithmeticError) as exc:
        message = str(exc) if isinstance(exc, UserError) else f"plate {name}: {exc}"
        return "error", message, time.perf_counter() - t
    except Exception as exc:
        return "bug", f"plate {name}: {type(exc).__name__}: {exc}", time.perf_counter() - t
    return "ok", files, time.perf_counter() - t


def _is_iso(scale: Scale) -> bool:
    return any(math.isclose(scale.model_per_mm, m, rel_tol=1e-9) for m, _ in PREFERRED)


def build_command(args: argparse.Namespace) -> int:
    if args.all == bool(args.plate):
        taken = [p for p in args.param if "=" not in p]
        hint = (
            f"; --param took {taken[0]!r} as its KEY=VALUE: was that PLATE?" if taken and not args.all else ""
        )
        raise UserError(f"name one plate, or --all for the catalogue (see 'monge list'){hint}")
    formats = parse_formats(args.format)
    if not 10 <= args.dpi <= 2400:
        raise UserError(f"--dpi {args.dpi}: allowed are 10 to 2400")
    if not 1 <= args.jobs <= MAX_JOBS:
        raise UserError(f"--jobs {args.jobs}: allowed are 1 to {MAX_JOBS} processes")
    if args.jobs > 1 and not args.all:
        raise UserError(f"--jobs {args.jobs}: applies to --all (one plate is built in one process)")
    scale = parse_scale(args.scale)
    width = None
    if args.width is not None:
        from drafting.render.figure import parse_width

        width = parse_width(args.width)
        if scale is not None:
            raise UserError(
                f"--scale {args.scale} and --width {args.width} both size the figure; give one of them"
            )
    out = check_out(args.out)
    names = list(PLATES) if args.all else [args.plate]
    defs = [_plate_def(n) for n in names]
    common = Common(scale, formats, args.dpi, out, width)
    built = _build_all(defs, args, common)
    if scale is not None and not _is_iso(scale):
        print(
            f"monge: note: {scale.text} is not an ISO 5455 scale; the drawing is at {scale.text}, "
            "lettering and line weights keep their print size (a reduced drawing gets crowded)",
            file=sys.stderr,
        )
    write(built)
    from plates.cli import emit

    emit("\n".join(str(path) for path in sorted(built)))
    return 0


def _build_all(defs: list[PlateDef], args: argparse.Namespace, common: Common) -> dict[Path, bytes | str]:
    """Every plate's files, in catalogue order, in this process or in ``--jobs`` processes."""
    tty = sys.stderr.isatty()
    results: dict[int, dict[Path, bytes | str]] = {}
    if args.jobs == 1:
        for i, pdef in enumerate(defs):
            t = time.perf_counter()
            results[i] = build_one(pdef, args, common)
            if args.all:
                _progress(i + 1, len(defs), pdef.name, time.perf_counter() - t, tty)
    else:
        for done, (i, files, seconds) in enumerate(_parallel(defs, args, common), 1):
            results[i] = files
            _progress(done, len(defs), defs[i].name, seconds, tty)
    built: dict[Path, bytes | str] = {}
    for i in range(len(defs)):
        built.update(results[i])
    return built


def _parallel(
    defs: list[PlateDef], args: argparse.Namespace, common: Common
) -> Iterator[tuple[int, dict[Path, bytes | str], float]]:
    """``(index, files, seconds)`` per plate as the worker processes finish them."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
    jobs = min(args.jobs, len(defs))
    plain = argparse.Namespace(**vars(args))
    with ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context(method)) as pool:
        futures = {pool.submit(_job, d.name, plain, common): i for i, d in enumerate(defs)}
        try:
            for future in as_completed(futures):
                kind, payload, seconds = future.result()
                if kind == "error":
                    raise UserError(payload)
                if kind == "bug":
                    raise RuntimeError(payload)
                yield futures[future], payload, seconds
        except BaseException:
            pool.shutdown(wait=True, cancel_futures=True)
            raise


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
