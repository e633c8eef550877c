"""``monge build``: plates from the catalogue to SVG, PDF and PNG.

Every plate is built completely in memory before anything is written; files are then written
atomically (temporary file and rename), so a failed build leaves earlier outputs untouched and
no stray file. The output folder is checked before any plate is drawn.

``--all --jobs N`` builds the plates in N processes; each plate is built from its name alone, as
in one process, so the files are the same bytes (the written set is the same: all or none).

Options mean what they say or are refused: ``--steps`` needs a plate with a step series,
``--zones`` a sheet, ``--scale`` and ``--width`` are two ways of sizing a figure (give one), and a
parameter a plate does not draw (:attr:`PlateDef.not_drawn`) is refused. With ``--all`` each plate takes
the options that apply to it.

``--sheet auto`` (:func:`choose_sheet`) builds the plate on the ISO sheets of
:func:`auto_sheets`, smallest first, and keeps the first on which it comes out at its full scale
(1:1) or larger with every labelled element on the drawing; with ``--scale``, the first that
holds the drawing at that scale. When no sheet up to A0 does, it is a user error that names the
best sheet and scale found and the options that draw it.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

from drafting.core.errors import MongeError, UserError
from drafting.core.record import record, replace
from drafting.sheet import PREFERRED, SIZES, Scale, Sheet, parse_scale
from drafting.sheet.plate import Plate
from plates.catalogue import PLATES, PlateDef, generic_def, plate
from plates.files import check_out, render_files
from plates.options import Options, make_plate
from plates.sheet_choice import AUTO, SheetChoice, at_least, choose_sheet, full_scale, sheet_text

#: the most processes ``--jobs`` starts
MAX_JOBS = 64


@record
class BuildSpec:
    """What to build, as plain data: what the command line parsed, what :func:`plates.api.build`
    was given, and what a ``--jobs`` worker receives (it pickles as plain values).

    ``params``: ``KEY=VALUE`` assignments over the table of the TOML file ``params_file``
    (``values``: Python values by key, over both);
    ``sheet``: an ISO size, ``"AUTO"`` or ``None`` (the plate's); ``scale``: ``"auto"``,
    ``1:N`` or ``N:1``; ``width``: a figure's width (``"120mm"``); ``every``: the whole
    catalogue is built, each plate taking the options that apply to it."""

    params: tuple[str, ...] = ()
    params_file: str | None = None
    values: tuple[tuple[str, Any], ...] = ()  #: Python values by key, over ``params``
    sheet: str | None = None
    orientation: str | None = None
    zones: bool = False
    scale: str = "auto"
    width: str | None = None
    formats: tuple[str, ...] = ("svg", "pdf", "png")
    dpi: int = 150
    out: str = "plates/out"
    steps: bool = False
    title: str | None = None
    author: str | None = None
    institution: str | None = None
    date: str | None = None
    report: bool = False
    every: bool = False
    jobs: int = 1
    details: str = "auto"  #: ISO detail views where labels crowd (``"auto"``) or ``"none"``
    tile: str | None = None  #: also the plate at full scale over pages of this size (``"A4"``)


def parse_formats(text: str | Sequence[str]) -> tuple[str, ...]:
    """``svg,pdf`` (or a sequence of names) → the formats, each one a backend's."""
    from drafting.render import BUILTIN, all_backends

    items = [f for t in ([text] if isinstance(text, str) else text) for f in t.split(",")]
    fmts = tuple(dict.fromkeys(f.strip().lower() for f in items if f.strip()))
    known = BUILTIN if all(f in BUILTIN for f in fmts) else all_backends()
    bad = [f for f in fmts if f not in known]
    if not fmts or bad:
        shown = text if isinstance(text, str) else ",".join(text)
        raise UserError(
            f"--format {shown!r}: allowed are comma lists of {', '.join(all_backends())}, e.g. svg,pdf"
        )
    return fmts


def _values(pdef: PlateDef, spec: BuildSpec) -> tuple[dict[str, Any], dict[str, Any]]:
    """The plate's values and those the user gave."""
    c = pdef.construction
    if c is None or not c.specs:
        if spec.params or spec.values or spec.params_file is not None:
            raise UserError(f"plate {pdef.name!r} takes no parameters")
        return (c.defaults if c is not None else {}), {}
    from plates.values import resolve_given, show_value

    values, given = resolve_given(c, spec.params, spec.params_file, pdef.specs(), dict(spec.values))
    unused = [k for k in pdef.not_drawn if k in given]
    if unused:
        shown = ", ".join(f"{k}={show_value(given[k])}" for k in unused)
        raise UserError(f"plate {pdef.name} does not use {shown}: {pdef.not_drawn_why}")
    return values, given


def plate_def(name: str) -> PlateDef:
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
    """The options every plate of a run shares, parsed."""

    scale: Scale | None
    formats: tuple[str, ...]
    dpi: int
    out: Path
    width: float | None


def common_options(spec: BuildSpec, out: bool = True) -> Common:
    """The options of ``spec`` that every plate shares, checked: a clear error for a bad one
    (``out``: the output folder too, before anything is drawn)."""
    fmts = parse_formats(spec.formats)
    if not 10 <= spec.dpi <= 2400:
        raise UserError(f"--dpi {spec.dpi}: allowed are 10 to 2400")
    if not 1 <= spec.jobs <= MAX_JOBS:
        raise UserError(f"--jobs {spec.jobs}: allowed are 1 to {MAX_JOBS} processes")
    if spec.jobs > 1 and not spec.every:
        raise UserError(f"--jobs {spec.jobs}: applies to --all (one plate is built in one process)")
    if spec.sheet is not None and spec.sheet != AUTO and spec.sheet not in SIZES:
        raise UserError(
            f"--sheet {spec.sheet!r}: allowed sizes are {', '.join(SIZES)}, or auto "
            "(the smallest that holds the plate at 1:1)"
        )
    if spec.tile is not None:
        from plates.tile import TILE_SIZES

        if spec.tile not in TILE_SIZES:
            raise UserError(f"--tile {spec.tile}: allowed page sizes are {', '.join(TILE_SIZES)}")
    scale = parse_scale(spec.scale)
    width = None
    if spec.width is not None:
        from drafting.render.figure import parse_width

        width = parse_width(spec.width)
        if scale is not None:
            raise UserError(
                f"--scale {spec.scale} and --width {spec.width} both size the figure; give one of them"
            )
    return Common(scale, fmts, spec.dpi, check_out(spec.out) if out else Path(spec.out), width)


def _options(pdef: PlateDef, spec: BuildSpec, common: Common) -> Options:
    single = not spec.every
    auto = spec.sheet == AUTO and bool(pdef.sheet)
    if spec.sheet == AUTO and not pdef.sheet and single:
        raise UserError(
            f"--sheet auto: {pdef.name} is a figure, built without a sheet; leave --sheet out "
            "(--width 120mm sizes it) or name a sheet, e.g. --sheet A4"
        )
    # "" in the catalogue: a figure, without a sheet (also with --all --sheet auto)
    size = pdef.sheet if spec.sheet == AUTO else (spec.sheet or pdef.sheet)
    if single and common.width is not None and size:
        raise UserError(
            f"--width applies to figures built without --sheet; {pdef.name!r} is drawn on a sheet"
        )
    if single and spec.zones and not size:
        raise UserError(
            f"--zones: {pdef.name} is a figure without a sheet, so it has no margin for zones; "
            "add --sheet A4 (or larger) or leave --zones out"
        )
    if single and spec.steps and not pdef.series:
        raise UserError(f"--steps: plate {pdef.name} has no step series; leave --steps out")
    orientation = spec.orientation or pdef.orientation
    sheet = Sheet(size, orientation, zones=bool(spec.zones)) if size else None  # type: ignore[arg-type]
    return Options(
        sheet,
        common.scale,
        common.formats,
        common.dpi,
        common.out,
        spec.steps,
        spec.title,
        spec.author or "",
        spec.institution or "",
        spec.date,
        common.width,
        spec.report,
        auto,
        spec.details,
    )


@record
class Made:
    """A plate built in memory from a :class:`BuildSpec`: its options, the parameter values
    and, with ``--sheet auto``, how the sheet was chosen."""

    options: Options
    values: dict[str, Any]
    given: dict[str, Any]  #: the values the user gave (a failure names them)
    plate: Plate
    choice: SheetChoice | None = None


def prepare(pdef: PlateDef, spec: BuildSpec, common: Common) -> Made:
    """The plate ``pdef`` built in memory as ``spec`` says (no file is touched); a drafting
    failure is a user error naming the parameters given."""
    from plates.values import drawing

    opts = _options(pdef, spec, common)
    values, given = _values(pdef, spec)
    with drawing(given, f"plate {pdef.name} cannot be drawn", spec.scale):
        if not opts.auto:
            return Made(opts, values, given, make_plate(pdef, values, opts))
        choice = choose_sheet(pdef, values, opts, spec.orientation)
        return Made(opts, values, given, choice.plate, choice)


def build_one(pdef: PlateDef, spec: BuildSpec, common: Common) -> tuple[dict[Path, bytes | str], str]:
    """One plate's files, in memory, and with ``--sheet auto`` the line saying which sheet it
    chose; a drafting failure names the parameters given."""
    from plates.values import drawing

    made = prepare(pdef, spec, common)
    with drawing(made.given, f"plate {pdef.name} cannot be drawn", spec.scale):
        if made.choice is None:
            opts, note = made.options, _scale_note(pdef, made.values, made.plate, common)
            files = render_files(pdef, made.plate, opts)
        else:
            opts, note = replace(made.options, sheet=made.choice.sheet), made.choice.note()
            files = render_files(pdef, made.plate, opts, made.choice)
        # --tile A4: the plate at full scale over A4 pages (with --all: the plates on a sheet)
        if spec.tile and (pdef.sheet or not spec.every):
            from plates.tile import tiled_files

            files.update(tiled_files(pdef, made.plate, made.values, opts, spec.tile))
        return files, note


def _scale_note(pdef: PlateDef, values: Mapping[str, Any], p: Plate, common: Common) -> str:
    """When the automatic scale of a plate on its sheet is below the plate's own (a drawing
    that does not fit the sheet at 1:1): a note saying so, for stderr; else ""."""
    if common.scale is not None or p.figure is not None or not pdef.sheet:
        return ""
    full = full_scale(pdef, values)
    if at_least(p.scale, full):
        return ""
    return (
        f"note: {pdef.name} is drawn at {p.scale.text} on {sheet_text(p.sheet)}: it does not fit at "
        f"{full.text} (detail views enlarge where labels crowd; --sheet auto finds a sheet for {full.text})"
    )


def _job(name: str, spec: BuildSpec, common: Common) -> tuple[str, Any, float]:
    """A ``--jobs`` worker: ``("ok", (files, note), seconds)`` or ``("error", message, seconds)``.

    Errors come back as their one-line message: Monge's errors carry their own arguments and do
    not survive pickling as themselves."""
    t = time.perf_counter()
    try:
        built = build_one(plate_def(name), spec, common)
    except (MongeError, ArithmeticError) as exc:
        message = str(exc) if isinstance(exc, UserError) else f"plate {name}: {exc}"
        return "error", message, time.perf_counter() - t
    except Exception as exc:
        return "bug", f"plate {name}: {type(exc).__name__}: {exc}", time.perf_counter() - t
    return "ok", built, time.perf_counter() - t


def _is_iso(scale: Scale) -> bool:
    return any(math.isclose(scale.model_per_mm, m, rel_tol=1e-9) for m, _ in PREFERRED)


def build_files(names: Sequence[str], spec: BuildSpec) -> dict[Path, bytes | str]:
    """Every file of the plates ``names`` (catalogue names or construction files), in memory, in
    catalogue order; notes (the sheet ``--sheet auto`` chose, a scale outside ISO 5455) and the
    progress of a catalogue build go to stderr. Nothing is written."""
    common = common_options(spec)
    defs = [plate_def(n) for n in names]
    figures = [d.name for d in defs if not d.sheet]
    if spec.every and spec.sheet == AUTO and figures:
        print(
            f"monge: note: --sheet auto: the {len(figures)} figures ({figures[0]} …) have no sheet and "
            "are built without one (--sheet A4 puts them on a sheet)",
            file=sys.stderr,
        )
    built = build_all(defs, spec, common)
    if common.scale is not None and not _is_iso(common.scale):
        print(
            f"monge: note: {common.scale.text} is not an ISO 5455 scale; the drawing is at "
            f"{common.scale.text}, lettering and line weights keep their print size (a reduced "
            "drawing gets crowded)",
            file=sys.stderr,
        )
    return built


def catalogue_names() -> list[str]:
    """Every plate of the catalogue, in its order (``--all``)."""
    return list(PLATES)


def build_all(defs: list[PlateDef], spec: BuildSpec, common: Common) -> dict[Path, bytes | str]:
    """Every plate's files, in catalogue order, in this process or in ``--jobs`` processes."""
    tty = sys.stderr.isatty()
    results: dict[int, dict[Path, bytes | str]] = {}
    if spec.jobs == 1:
        for i, pdef in enumerate(defs):
            t = time.perf_counter()
            results[i], note = build_one(pdef, spec, common)
            if spec.every:
                _progress(i + 1, len(defs), pdef.name, time.perf_counter() - t, tty, note)
            elif note.startswith("note: "):  # the scale fell below the plate's own
                print(f"monge: {note}", file=sys.stderr)
            elif note:
                print(f"monge: --sheet auto: {pdef.name} on {note}", file=sys.stderr)
    else:
        for done, (i, (files, note), seconds) in enumerate(_parallel(defs, spec, common), 1):
            results[i] = files
            _progress(done, len(defs), defs[i].name, seconds, tty, note)
    built: dict[Path, bytes | str] = {}
    for i in range(len(defs)):
        built.update(results[i])
    return built


def _parallel(
    defs: list[PlateDef], spec: BuildSpec, common: Common
) -> Iterator[tuple[int, tuple[dict[Path, bytes | str], str], float]]:
    """``(index, (files, note), seconds)`` per plate as the worker processes finish them."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    method = "fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn"
    jobs = min(spec.jobs, len(defs))
    with ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context(method)) as pool:
        futures = {pool.submit(_job, d.name, spec, common): i for i, d in enumerate(defs)}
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


def _progress(i: int, n: int, name: str, seconds: float, tty: bool, note: str = "") -> None:
    """One plate done; ``note``: the sheet ``--sheet auto`` chose (on a terminal, the sheet and
    scale only: the bar is one line)."""
    if tty:
        width = 30
        done = int(width * i / n)
        bar = "#" * done + "." * (width - done)
        end = "\n" if i == n else ""
        on = f" on {note.split(' (')[0]}" if note else ""
        sys.stderr.write(f"\r[{bar}] {i}/{n} {name:<24} {seconds:.2f} s{on:<28}{end}")
    else:
        on = f": on {note}" if note else ""
        sys.stderr.write(f"[{i}/{n}] {name} ({seconds:.2f} s){on}\n")
    sys.stderr.flush()
