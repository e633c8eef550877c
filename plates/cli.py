"""The ``monge`` command: list, params, solve, check, protocol, build.

Every failure ends the run with one line on stderr and no traceback: a user error (a bad
option or parameter, a construction that cannot be drawn with the parameters given, an output
that cannot be written) with exit status 2, saying what is wrong and how to fix it; a bug of
Monge itself with exit status 70 (``MONGE_DEBUG=1`` shows its traceback). Commands import only
what they need, so that ``monge --help`` and ``monge solve`` start fast (no svgwrite, no
cairosvg).

Option values that are keywords (``--format SVG``, ``--sheet a4``, ``--sheet Auto``,
``--orientation Portrait``, ``--scale AUTO``) are read case-insensitively; names (of constructions, plates, parameters) are
exact.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING, Any, NoReturn

from drafting import __version__
from drafting.core.errors import GeometryError, UserError
from plates import odd_input
from plates.cli_args import (
    DEFAULT_SAMPLES,
    MAX_SAMPLES,
    fill_build,
    fill_check,
    fill_params,
    fill_protocol,
    fill_rectify,
    fill_solve,
    whole_number,
)
from plates.console import OutputLost, json_text, silence_stdout, to_csv
from plates.console import Progress as Progress
from plates.console import emit as emit
from plates.values import DRAWN as DRAWN
from plates.values import cannot_draw as cannot_draw
from plates.values import drawing as drawing
from plates.values import show_value as show_value

if TYPE_CHECKING:  # kept out of start-up
    from constructions.protocol import Construction
    from plates.build import BuildSpec

#: a check that runs longer than this (s) shows its progress on a terminal's stderr
#: exit status of a bug in Monge (EX_SOFTWARE of sysexits.h); user errors exit with 2
EXIT_BUG = 70


class _UsageError(Exception):
    """An argparse usage error, turned into one line by :func:`main` (which knows the argv)."""

    def __init__(self, prog: str, message: str) -> None:
        super().__init__(message)
        self.prog = prog
        self.message = message


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line and exit status 2 (see :func:`main`)."""

    _showing = False

    def error(self, message: str) -> NoReturn:
        raise _UsageError(self.prog, message)

    def _get_formatter(self) -> argparse.HelpFormatter:
        # argparse makes a formatter for every argument added, to check its metavar, and each
        # asks the terminal for its width (importing shutil): only a text shown needs the width
        if self._showing:
            return super()._get_formatter()
        return argparse.HelpFormatter(self.prog, width=80)  # what checking a metavar needs

    @contextmanager
    def _shown(self) -> Iterator[None]:
        self._showing = True
        try:
            yield
        finally:
            self._showing = False

    def format_usage(self) -> str:
        with self._shown():
            return super().format_usage()

    def format_help(self) -> str:
        with self._shown():
            return super().format_help()


def _subcommands() -> tuple[tuple[str, str, Callable[[argparse.ArgumentParser], None]], ...]:
    """Each command's name, help line and arguments, in the order of ``monge --help``."""
    from plates.worksheet_cli import subcommands

    return (
        ("list", "list the constructions and plates", lambda p: None),
        ("params", "a construction's parameters: defaults, ranges, units", fill_params),
        ("solve", "the analytic solution of a construction", fill_solve),
        ("check", "graphical (read on the sheet) against analytic and the paper's values", fill_check),
        ("protocol", "the construction protocol: what each step drew", fill_protocol),
        ("build", "build plates to SVG, PDF and PNG", fill_build),
        *subcommands(whole_number),
        ("rectify", "image points and photographs to the map through the nets", fill_rectify),
    )


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The ``monge`` parser; with ``command``, the parser of that command alone: what a run of it
    needs (:func:`_command_in`). With :class:`_Parser`'s cheap metavar checks a run's parser is
    built in 1.1 ms cold, the whole one took 3.4 ms."""
    parser = _Parser(
        prog="monge",
        description="Descriptive-geometry drafting: classical photogrammetric constructions as printable plates.",
    )
    parser.add_argument(
        "--version", action="version", version=f"monge {__version__}", help="print the version"
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser, help="what to do")
    sub.required = True
    for name, help_, fill in _subcommands():
        if command is None or command == name:
            fill(sub.add_parser(name, help=help_))
    return parser


def _command_in(argv: Sequence[str]) -> str | None:
    """The command ``argv`` names (its first word that is not an option), if it names one and
    no help is asked for before it (``monge -h build`` lists every command); else ``None``."""
    for a in argv:
        if a in ("-h", "--help"):
            return None
        if not a.startswith("-"):
            return a if a in COMMANDS else None
    return None


# -- parameters --------------------------------------------------------------------------------


def resolve_given(
    construction: Construction, args: argparse.Namespace, specs: Any = None
) -> tuple[dict[str, Any], dict[str, Any]]:
    """The construction's parameters from ``--params`` and ``--param`` (:func:`plates.values.resolve_given`)."""
    from plates.values import resolve_given as resolve

    return resolve(construction, args.param, args.params, specs)


def _construction(name: str) -> Construction:
    from constructions.registry import get

    return get(name)


# -- output: plates/console.py -------------------------------------------------------------

# -- commands ----------------------------------------------------------------------------------


def cmd_list(args: argparse.Namespace) -> int:
    from constructions.registry import all_constructions
    from plates.catalogue import PLATES

    table = all_constructions()
    width = max(len(n) for n in [*table, *PLATES])
    lines = ["constructions (monge params / solve / check / protocol NAME):"]
    for name, c in table.items():
        can = [w for w, ok in (("solve", c.solve), ("check", c.draft), ("protocol", c.draft)) if ok]
        lines.append(f"  {name:<{width}}  {c.description} [{', '.join(can)}]")
    lines.append("plates (monge build PLATE):")
    for name, plate in PLATES.items():
        lines.append(f"  {name:<{width}}  {plate.description}")
    emit("\n".join(lines))
    return 0


def cmd_params(args: argparse.Namespace) -> int:
    from constructions.params import describe_table

    c = _construction(args.name)
    emit(f"{c.name}: {c.description}\n{describe_table(c.specs)}")
    return 0


def _formatted(result: Any, fmt: str, table: Callable[[Any], str] | None) -> str:
    if fmt == "csv":
        return to_csv(result)
    if fmt == "json" or table is None:
        return json_text(result)
    return table(result)


def cmd_solve(args: argparse.Namespace) -> int:
    c = _construction(args.name)
    if c.solve is None:
        raise UserError(f"{c.name} has no analytic solution; 'monge check {args.name}' checks its readings")
    values, given = resolve_given(c, args)
    with drawing(given, "the construction cannot be solved"):
        result = c.solve(values)
    emit(_formatted(result, args.format, c.table))
    return 0


def _drawable(c: Construction, command: str) -> None:
    if c.draft is None:
        raise UserError(
            f"{c.name} is solved analytically only (no drawing to {command}); try 'monge solve {c.name}'"
        )


def pencil_sigma(text: str | None) -> float | None:
    """``--pencil``: a finite number ≥ 0 (sheet mm), or ``None``."""
    from constructions.params import parse_number

    if text is None:
        return None
    sigma = parse_number(text)
    if sigma is None or not sigma >= 0 or sigma == float("inf"):
        raise UserError(f"--pencil {text}: the pencil's σ must be a finite number ≥ 0 (sheet mm, e.g. 0.2)")
    return sigma


def cmd_check(args: argparse.Namespace) -> int:
    from constructions.checking import check

    c = _construction(args.name)
    _drawable(c, "check")
    sigma = pencil_sigma(args.pencil)
    noisy = sigma is not None and sigma > 0
    studies = bool(args.budget or args.target is not None)  # an empty --target is refused
    for option, value in (("--samples", args.samples), ("--seed", args.seed)):
        if value is not None and not noisy and not studies:
            raise UserError(
                f"{option} {value}: applies to the pencil Monte Carlo only; give --pencil σ > 0 "
                f"(e.g. --pencil 0.2 {option} {value}) or leave {option} out"
            )
    samples = DEFAULT_SAMPLES if args.samples is None else args.samples
    if not 1 <= samples <= MAX_SAMPLES:
        raise UserError(f"--samples {samples}: allowed are 1 to {MAX_SAMPLES} noisy drawings")
    seed = 0 if args.seed is None else args.seed
    values, given = resolve_given(c, args)
    what = f"monge check {c.name}" + (f": {samples} noisy drawings (σ = {sigma:g} mm)" if noisy else "")
    from constructions import checking
    from drafting.sheet import parse_scale

    with drawing(given, scale=args.scale), Progress(what):
        report = check(c, values, pencil=sigma, samples=samples, seed=seed, scale=args.scale)
        extra: list[Any] = []
        st = checking.study(c, values)
        at = st.frame_at(parse_scale(args.scale))
        sig = sigma if sigma is not None and noisy else checking.CAREFUL_SIGMA_MM
        if args.budget:
            extra.append(
                checking.budget(st, sig, samples, seed, at, progress=checking.StderrProgress("error budget"))
            )
        if args.target is not None:
            extra.append(
                checking.target(st, checking.parse_targets(args.target, st), sig, min(samples, 400), seed)
            )
        warning = checking.conditioning(st, frame=at)
    if args.format == "table":
        emit("\n\n".join([report.table(), *(x.table() for x in extra)]))
    elif extra:
        data = {"check": report.as_json(), **{type(x).__name__.lower(): x.as_json() for x in extra}}
        emit(_formatted(data, args.format, None))
    else:
        emit(_formatted(report.as_json(), args.format, None))
    if warning:
        print(f"monge: {warning}", file=sys.stderr)  # exit 0: the drawing is possible, just rough
    return odd_input.disagree_status(report)


def cmd_protocol(args: argparse.Namespace) -> int:
    from plates.files import protocol_text

    c = _construction(args.name)
    _drawable(c, "protocol")
    values, given = resolve_given(c, args)
    if args.format == "json":
        from constructions.protocol_json import protocol_json
        from drafting.sheet import parse_scale

        scale = parse_scale(args.scale)
        with drawing(given, scale=args.scale):
            data = protocol_json(c, values, scale)
        emit(json.dumps(data, indent=1, ensure_ascii=False))
        return 0
    if args.scale.lower() != "auto":
        raise UserError(
            f"--scale {args.scale}: the text protocol is the plate's; use --format json for a scale"
        )
    with drawing(given):
        text = protocol_text(c.place(values).steps)
    emit(text.removesuffix("\n"))
    return 0


def cmd_build(args: argparse.Namespace) -> int:
    from plates import api
    from plates.build import catalogue_names

    if args.all == bool(args.plate):
        taken = [p for p in args.param if "=" not in p]
        hint = (
            f"; --param took {taken[0]!r} as its KEY=VALUE: was that PLATE?" if taken and not args.all else ""
        )
        raise UserError(f"name one plate, or --all for the catalogue (see 'monge list'){hint}")
    paths = api.run(catalogue_names() if args.all else [args.plate], build_spec(args))
    emit("\n".join(str(path) for path in paths))
    return 0


def build_spec(args: argparse.Namespace) -> BuildSpec:
    """What ``monge build``'s options ask for, as the plain :class:`~plates.build.BuildSpec`
    handed down to the API (and pickled to ``--jobs`` workers)."""
    from plates.build import BuildSpec

    return BuildSpec(
        params=tuple(args.param),
        params_file=args.params,
        sheet=args.sheet,
        orientation=args.orientation,
        zones=args.zones,
        scale=args.scale,
        width=args.width,
        formats=(args.format,),
        dpi=args.dpi,
        out=args.out,
        steps=args.steps,
        title=args.title,
        author=args.author,
        institution=args.institution,
        date=args.date,
        report=args.report,
        every=args.all,
        jobs=args.jobs,
        details=args.details,
        tile=args.tile,
    )


def cmd_worksheet(args: argparse.Namespace) -> int:
    from plates.worksheet_cli import cmd_worksheet as run

    return run(args)


def cmd_grade(args: argparse.Namespace) -> int:
    from plates.worksheet_cli import cmd_grade as run

    return run(args)


def cmd_rectify(args: argparse.Namespace) -> int:
    from plates.rectify import cmd_rectify as run

    return run(args)


COMMANDS = {
    "rectify": cmd_rectify,
    "list": cmd_list,
    "worksheet": cmd_worksheet,
    "grade": cmd_grade,
    "params": cmd_params,
    "solve": cmd_solve,
    "check": cmd_check,
    "protocol": cmd_protocol,
    "build": cmd_build,
}


#: the kernel speaks of values; the command line names its options for them
_CLI_WORDS = (
    ("use a scale of ", "use --scale "),
    ("(or the automatic scale)", "(or --scale auto)"),
    ("parameter file ", "--params "),
    ("parameter assignment ", "--param "),
    ("expected KEY=VALUE, e.g. nu=60", "expected KEY=VALUE, e.g. --param nu=60"),
    ("figure width ", "--width "),
    (
        "a figure width applies to figures drawn without a sheet",
        "--width applies to figures built without --sheet",
    ),
)


def cli_words(message: str) -> str:
    """A kernel message in the command line's words (its options named)."""
    for kernel, cli in _CLI_WORDS:
        message = message.replace(kernel, cli)
    return message


def _usage_hint(argv: Sequence[str], message: str) -> str:
    """What a usage error probably means, from the command line as typed."""
    taken = [argv[i + 1] for i, a in enumerate(argv[:-1]) if a == "--param" and "=" not in argv[i + 1]]
    if "required: NAME" in message and taken:
        return f"; --param took {taken[0]!r} as its KEY=VALUE: was that NAME? (--param takes one KEY=VALUE)"
    if "unrecognized arguments" in message and any("=" in a and not a.startswith("-") for a in argv):
        return "; --param takes one KEY=VALUE: repeat it for more (--param nu=35 --param phi=70)"
    return odd_input.command_hint(message, COMMANDS)


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(_command_in(argv))
    try:
        args = parser.parse_args(argv)
    except _UsageError as exc:
        prog = exc.prog
        print(f"{prog}: {exc.message}{_usage_hint(argv, exc.message)} (see '{prog} --help')", file=sys.stderr)
        return 2
    try:
        odd_input.check_source_date_epoch()
        return COMMANDS[args.command](args)
    except UserError as exc:
        print(f"monge: {cli_words(' '.join(str(exc).split()))}", file=sys.stderr)
        return 2
    except GeometryError as exc:  # not inside a drawing(...) block: no parameters to name
        print(f"monge: the construction cannot be drawn: {exc}", file=sys.stderr)
        return 2
    except (BrokenPipeError, OutputLost) as exc:
        silence_stdout()
        if isinstance(exc, BrokenPipeError) or isinstance(exc.exc, BrokenPipeError):
            return 0  # e.g. `monge list | head -1`: the reader has what it wanted
        print(f"monge: cannot write to standard output: {exc.exc.strerror or exc.exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("monge: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:
        if os.environ.get("MONGE_DEBUG"):
            raise
        print(
            f"monge: internal error (a bug in Monge, please report it with the command line): "
            f"{type(exc).__name__}: {' '.join(str(exc).split())}; MONGE_DEBUG=1 shows the traceback",
            file=sys.stderr,
        )
        return EXIT_BUG


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
