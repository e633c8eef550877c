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

``--sheet auto`` (:func:`choose_sheet`) builds the plate on the ISO sheets of
:func:`auto_sheets`, smallest first, and keeps the first on which it comes out at its full scale
(1:1) or larger with every labelled element on the drawing; with ``--scale``, the first that
holds the drawing at that scale. When no sheet up to A0 does, it is a user error that names the
best sheet and scale found and the options that draw it.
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
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from drafting.errors import MongeError, UserError
from drafting.plate import Plate
from drafting.record import record, replace
from drafting.sheet import PREFERRED, SIZES, Scale, Sheet, TitleBlock, parse_scale
from drafting.steps import Step
from plates.catalogue import PLATES, PlateDef, generic_def, hook, plate

if TYPE_CHECKING:
    from drafting.monge import MongeFrame

#: what ``--format`` takes: every backend of the render model (:data:`drafting.render.BACKENDS`)
FORMATS = ("svg", "pdf", "png", "html", "dxf")
#: the formats a step series has a file per step in (HTML and DXF hold every step in one file)
SERIES_FORMATS = ("svg", "pdf", "png")
#: the most processes ``--jobs`` starts
MAX_JOBS = 64
#: ``--sheet auto`` (the CLI upper-cases keywords)
AUTO = "AUTO"
#: the ISO 216 sizes ``--sheet auto`` tries, smallest first
AUTO_SIZES = ("A4", "A3", "A2", "A1", "A0")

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
    auto: bool = False  #: --sheet auto: ``sheet`` is a first candidate; :func:`choose_sheet` picks one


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
        drawing_number=f"MONGE {PLATES.number(pdef.name):02d}" if pdef.name in PLATES else "MONGE",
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


def render_files(
    pdef: PlateDef, p: Plate, opts: Options, choice: SheetChoice | None = None
) -> dict[Path, bytes | str]:
    """Every output file of one plate, in memory, keyed by path.

    ``PLATE.svg|pdf|png``; with ``--steps`` also ``PLATE-step-K.svg|png`` per step, the series as
    one multi-page ``PLATE-steps.pdf``, and the construction protocol ``PLATE-protocol.txt``.
    ``choice``: how ``--sheet auto`` chose the sheet (the report says so).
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
        files[opts.out / f"{pdef.name}-report.json"] = legibility_json(p, choice)
    return files


def legibility_json(p: Plate, choice: SheetChoice | None = None) -> str:
    """``--report``: the legibility report of the plate (:mod:`drafting.legibility`) as JSON;
    with ``--sheet auto`` also ``sheet``: the sheet chosen and every sheet tried before it."""
    import json

    from drafting.legibility import report

    if p.figure is not None:
        from drafting.render.figure import layout_figure

        fl = layout_figure(p)
        data = report(fl.plate, fl.layout).as_json()
    else:
        from drafting.render.scene import layout_plate

        data = report(p, layout_plate(p)).as_json()
    if choice is not None:
        data["sheet"] = choice.as_json()
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"


# -- --sheet auto ------------------------------------------------------------------------------


def sheet_text(sheet: Sheet) -> str:
    """``A3 landscape``."""
    return f"{sheet.size} {sheet.orientation}"


def auto_sheets(first: str, only: str | None = None, zones: bool = False) -> tuple[Sheet, ...]:
    """The sheets ``--sheet auto`` tries, in order: A4, A3, A2, A1, A0, each in the plate's own
    orientation ``first`` and then in the other (``only``: ``--orientation``, that one alone).

    The plate's orientation comes first so that a plate keeps the arrangement it was designed
    for when both fit (the papers' plates are landscape but the image net, portrait)."""
    other = "portrait" if first == "landscape" else "landscape"
    orientations = (only,) if only else (first, other)
    return tuple(
        Sheet(size, o, zones=zones)  # type: ignore[arg-type]
        for size in AUTO_SIZES
        for o in orientations
    )


def full_scale(pdef: PlateDef, values: Mapping[str, Any]) -> Scale:
    """The scale ``--sheet auto`` wants a plate at, or larger: its catalogue entry's
    ``full_scale``, else 1:1, the scale of the model (the Abdel-Messih plates' image cm too)."""
    if pdef.full_scale:
        scale: Scale = hook(pdef.full_scale)(values)
        return scale
    return Scale(1.0, "1:1")


def _ratio(scale: Scale) -> float:
    """Model units per sheet mm as the scale's text states them (1:2 → 2): the Abdel-Messih
    plates' scales are in model cm per mm, their text in mm."""
    parsed = parse_scale(scale.text)
    return parsed.model_per_mm if parsed is not None else scale.model_per_mm


def _at_least(scale: Scale, full: Scale) -> bool:
    """``scale`` is ``full`` or an enlargement of it."""
    return _ratio(scale) <= _ratio(full) * (1 + 1e-9)


def at_least(scale: Scale, full: Scale) -> bool:
    """``scale`` is ``full`` or an enlargement of it (:func:`_at_least`; ``--tile`` asks it)."""
    return _at_least(scale, full)


@record
class Trial:
    """One sheet ``--sheet auto`` tried: the scale the plate came out at (``""``: it was not
    drawn, ``error`` says why) and the labelled elements it left outside the drawing."""

    sheet: Sheet
    scale: str
    outside: tuple[str, ...] = ()
    error: str = ""
    holds: bool = False

    def as_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"sheet": sheet_text(self.sheet), "scale": self.scale, "holds": self.holds}
        if self.outside:
            out["outside"] = list(self.outside)
        if self.error:
            out["error"] = self.error
        return out

    def short(self) -> str:
        """``A4 portrait 1:2``, ``A4 portrait 1:1 with h_ρ outside``, ``A4 portrait: does not fit``."""
        if not self.scale:
            return f"{sheet_text(self.sheet)}: does not fit"
        outside = f" with {', '.join(self.outside)} outside" if self.outside else ""
        return f"{sheet_text(self.sheet)} {self.scale}{outside}"


@record
class SheetChoice:
    """What ``--sheet auto`` chose: the sheet, the plate built on it, every sheet tried (the
    chosen one last) and the scale it wanted (``forced``: ``--scale``)."""

    sheet: Sheet
    plate: Plate
    tried: tuple[Trial, ...]
    wanted: str
    forced: bool

    def as_json(self) -> dict[str, Any]:
        return {
            "size": self.sheet.size,
            "orientation": self.sheet.orientation,
            "chosen_by": "--sheet auto",
            "wanted": ("" if self.forced else "at least ") + self.wanted,
            "tried": [t.as_json() for t in self.tried],
        }

    def note(self) -> str:
        """``A3 landscape at 1:1 (A4 landscape 1:2, A4 portrait 1:2)``."""
        before = self.tried[:-1]
        listed = ", ".join(t.short() for t in before)
        if len(before) > 2 and not any(t.scale for t in before):
            listed = f"it does not fit the {len(before)} sheets before"
        return f"{sheet_text(self.sheet)} at {self.plate.scale.text}" + (f" ({listed})" if listed else "")


#: what ``--sheet auto`` tries on a sheet before it builds the plate there: the layout alone,
#: its scale and the labelled lines it leaves wholly outside (``--scale``: at that scale)
Probe = Callable[[Sheet, Scale | None], tuple[Scale, tuple[str, ...]]]


def _drafted(pdef: PlateDef, values: Mapping[str, Any]) -> tuple[frozenset[str] | None, Probe | None]:
    """For a construction whose layout fits its points and cuts its lines at the drawing's
    edge (``fit_points``, :func:`drafting.layout.clip_steps`), drafted once on the trial frame:
    its labels (a labelled line wholly outside the drawing is dropped from the plate, so a label
    drafted here and absent from the plate is outside) and, for a plate whose catalogue entry
    names one (the Hashish & Shebl plate: its notes redraw the construction 30 times and its
    step numbers are placed like labels), the probe of its layout, from this one trial drawing.
    ``(None, None)`` for the other plates, whose every element stays on the plate."""
    c = pdef.construction
    if c is None or c.draft is None or not c.layout.fit_points:
        return None, None
    from drafting.instruments import EXACT
    from drafting.layout import TRIAL_FRAME

    draft = c.draft

    def run(frame: MongeFrame) -> tuple[tuple[Step, ...], object]:
        return draft(dict(values), frame, EXACT)

    trial = run(TRIAL_FRAME)[0]
    labels = frozenset(e.label for s in trial for e in s.elements if e.label)
    return labels, (hook(pdef.probe)(run, trial) if pdef.probe else None)


@record
class _Unlabelled:
    """A layout without labels: the legibility report's ``outside`` reads the plate's elements
    only, so the sheets tried need not place their labels (the chosen one is laid out when it
    is rendered)."""

    labels: dict[str, Any]


def _outside(p: Plate, drafted: frozenset[str] | None) -> tuple[str, ...]:
    """The labelled elements the plate does not show on its drawing: dropped at the drawing's
    edge (see :func:`_drafted`) or, in the legibility report, wholly outside it."""
    shown = {e.label for s in p.steps for e in s.elements if e.label}
    dropped = sorted(drafted - shown) if drafted is not None else []
    if dropped:
        return tuple(dropped)
    from drafting.legibility import report

    return report(p, _Unlabelled({})).outside


def _try(
    pdef: PlateDef,
    values: dict[str, Any],
    opts: Options,
    full: Scale,
    drafted: frozenset[str] | None,
    probe: Probe | None = None,
) -> tuple[Plate | None, Trial]:
    """The plate built on ``opts.sheet`` and whether it holds: at ``opts.scale`` (forced) or at
    ``full`` or larger, every labelled element on the drawing. With a ``probe`` the plate is
    built only where its layout holds (and checked again, built)."""
    assert opts.sheet is not None
    try:
        if probe is not None:
            scale, outside = probe(opts.sheet, opts.scale)
            if opts.scale is None and not _at_least(scale, full):
                return None, Trial(opts.sheet, scale.text)
            if outside:
                return None, Trial(opts.sheet, scale.text, outside)
        p = make_plate(pdef, values, opts)
    except UserError as exc:  # it does not fit this sheet (at the forced scale)
        return None, Trial(opts.sheet, "", error=" ".join(str(exc).split()))
    if opts.scale is None and not _at_least(p.scale, full):
        return p, Trial(opts.sheet, p.scale.text)  # too small: no need to look for what is outside
    outside = _outside(p, drafted)
    return p, Trial(opts.sheet, p.scale.text, outside, holds=not outside)


def choose_sheet(pdef: PlateDef, values: dict[str, Any], opts: Options, only: str | None) -> SheetChoice:
    """``--sheet auto``: the first sheet of :func:`auto_sheets` on which the plate holds (see
    :func:`_try`). A sheet on which the plate comes out enlarged but with a labelled element
    outside is tried again at each smaller ISO 5455 scale down to the full one, before the next
    sheet: the scale is lowered before an element is declared outside.

    Each sheet is a build of the plate in memory (nothing is rendered), or for the Hashish &
    Shebl plate its layout alone from one trial drawing, the plate being built on the sheet
    chosen only (:func:`_drafted`). Raises :class:`UserError` when no sheet up to A0 holds it,
    naming the best sheet and scale found."""
    assert opts.sheet is not None
    full = opts.scale or full_scale(pdef, values)
    drafted, probe = _drafted(pdef, values)
    tried: list[Trial] = []
    for sheet in auto_sheets(opts.sheet.orientation, only, opts.sheet.zones):
        at = replace(opts, sheet=sheet)
        p, trial = _try(pdef, values, at, full, drafted, probe)
        tried.append(trial)
        came = parse_scale(trial.scale) if trial.scale else None
        if came is not None and trial.outside and opts.scale is None and _ratio(came) < _ratio(full):
            lower = [t for m, t in PREFERRED if _ratio(came) < m <= _ratio(full) * (1 + 1e-9)]
            for text in lower:
                p, trial = _try(pdef, values, replace(at, scale=parse_scale(text)), full, drafted, probe)
                tried.append(trial)
                if trial.holds:
                    break
        if p is not None and trial.holds:
            return SheetChoice(sheet, p, tuple(tried), full.text, opts.scale is not None)
    raise UserError(_none_holds(pdef, tried, full, opts.scale is not None, only))


def _none_holds(pdef: PlateDef, tried: list[Trial], full: Scale, forced: bool, only: str | None) -> str:
    """The one line when no sheet holds the plate: the best that was found, and what draws it."""
    sheets = f"no ISO sheet up to A0{f' in {only}' if only else ''}"
    if forced:
        last = tried[-1]
        why = last.error or (
            f"{', '.join(last.outside)} outside the drawing; give a smaller --scale or leave --scale out"
        )
        return (
            f"--sheet auto --scale {full.text}: {sheets} holds {pdef.name} at {full.text}; "
            f"on {sheet_text(last.sheet)}: {why}"
        )
    drawn = [t for t in tried if t.scale]
    if not drawn:
        return (
            f"--sheet auto: {sheets} holds {pdef.name}; on {sheet_text(tried[-1].sheet)}: {tried[-1].error}"
        )
    clean = [t for t in drawn if not t.outside]
    best = min(clean or drawn, key=lambda t: _ratio(parse_scale(t.scale) or full))
    # the first of the largest scale: the smallest sheet that draws it
    best = next(t for t in clean or drawn if t.scale == best.scale)
    cut = any(t.outside for t in drawn)
    on = " with every labelled element on the drawing" if cut else ""
    sheet = f"--sheet {best.sheet.size} --orientation {best.sheet.orientation}"
    fix = (
        f"give --sheet auto --scale {best.scale} (the smallest sheet at {best.scale}) or {sheet}"
        if not best.outside
        else f"give {sheet} (a note names what is outside)"
    )
    return (
        f"--sheet auto: {sheets} holds {pdef.name} at {full.text} or larger{on}; "
        f"the best is {best.short()}: {fix}"
    )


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
    single = not args.all
    auto = args.sheet == AUTO and bool(pdef.sheet)
    if args.sheet == AUTO and not pdef.sheet and single:
        raise UserError(
            f"--sheet auto: {pdef.name} is a figure, built without a sheet; leave --sheet out "
            "(--width 120mm sizes it) or name a sheet, e.g. --sheet A4"
        )
    # "" in the catalogue: a figure, without a sheet (also with --all --sheet auto)
    size = pdef.sheet if args.sheet == AUTO else (args.sheet or pdef.sheet)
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
        auto,
    )


def build_one(pdef: PlateDef, args: argparse.Namespace, common: Common) -> dict[Path, bytes | str]:
    """One plate's files, in memory; a drafting failure names the parameters given."""
    return _build_one(pdef, args, common)[0]


def _build_one(
    pdef: PlateDef, args: argparse.Namespace, common: Common
) -> tuple[dict[Path, bytes | str], str]:
    """:func:`build_one`, and with ``--sheet auto`` the line saying which sheet it chose."""
    from plates.cli import drawing

    opts = _options(pdef, args, common)
    values, given = _values(pdef, args)
    with drawing(given, f"plate {pdef.name} cannot be drawn", args.scale):
        if not opts.auto:
            plate, note = make_plate(pdef, values, opts), ""
            files = render_files(pdef, plate, opts)
        else:
            choice = choose_sheet(pdef, values, opts, args.orientation)
            plate, note = choice.plate, choice.note()
            files = render_files(pdef, plate, replace(opts, sheet=choice.sheet), choice)
        # --tile A4: the plate at full scale over A4 pages (with --all: the plates on a sheet)
        if getattr(args, "tile", None) and (pdef.sheet or not args.all):
            from plates.tile import tiled_files

            files.update(tiled_files(pdef, plate, values, opts, args.tile))
        return files, note


def _job(name: str, args: argparse.Namespace, common: Common) -> tuple[str, Any, float]:
    """A ``--jobs`` worker: ``("ok", (files, note), seconds)`` or ``("error", message, seconds)``.

    Errors come back as their one-line message: Monge's errors carry their own arguments and do
    not survive pickling as themselves."""
    t = time.perf_counter()
    try:
        built = _build_one(_plate_def(name), args, common)
    except (MongeError, ArithmeticError) as exc:
        message = str(exc) if isinstance(exc, UserError) else f"plate {name}: {exc}"
        return "error", message, time.perf_counter() - t
    except Exception as exc:
        return "bug", f"plate {name}: {type(exc).__name__}: {exc}", time.perf_counter() - t
    return "ok", built, time.perf_counter() - t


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
    if args.sheet is not None and args.sheet != AUTO and args.sheet not in SIZES:
        raise UserError(
            f"--sheet {args.sheet!r}: allowed sizes are {', '.join(SIZES)}, or auto "
            "(the smallest that holds the plate at 1:1)"
        )
    tile = getattr(args, "tile", None)
    if tile is not None:
        from plates.tile import TILE_SIZES

        if tile not in TILE_SIZES:
            raise UserError(f"--tile {tile}: allowed page sizes are {', '.join(TILE_SIZES)}")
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
    figures = [d.name for d in defs if not d.sheet]
    if args.all and args.sheet == AUTO and figures:
        print(
            f"monge: note: --sheet auto: the {len(figures)} figures ({figures[0]} …) have no sheet and "
            "are built without one (--sheet A4 puts them on a sheet)",
            file=sys.stderr,
        )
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
            results[i], note = _build_one(pdef, args, common)
            if args.all:
                _progress(i + 1, len(defs), pdef.name, time.perf_counter() - t, tty, note)
            elif note:
                print(f"monge: --sheet auto: {pdef.name} on {note}", file=sys.stderr)
    else:
        for done, (i, (files, note), seconds) in enumerate(_parallel(defs, args, common), 1):
            results[i] = files
            _progress(done, len(defs), defs[i].name, seconds, tty, note)
    built: dict[Path, bytes | str] = {}
    for i in range(len(defs)):
        built.update(results[i])
    return built


def _parallel(
    defs: list[PlateDef], args: argparse.Namespace, common: Common
) -> Iterator[tuple[int, tuple[dict[Path, bytes | str], str], float]]:
    """``(index, (files, note), seconds)`` per plate as the worker processes finish them."""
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
