"""The ``monge`` command: list, params, solve, check, protocol, build.

Every user error ends the run with exit status 2 and one line on stderr that says what is wrong
and how to fix it. Commands import only what they need, so that ``monge --help`` and
``monge solve`` start fast (no svgwrite, no cairosvg).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NoReturn

from drafting import __version__
from drafting.errors import GeometryError, UserError

if TYPE_CHECKING:  # kept out of start-up
    from constructions.protocol import Construction


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: {message} (see '{self.prog} --help')\n")


NAME_HELP = "construction name (see 'monge list'), or a Python file defining one (./mine.py)"


def _add_params(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="set one parameter (vectors as comma lists, angles in degrees); repeat for more",
    )
    p.add_argument(
        "--params", metavar="FILE.toml", help="read parameters from a TOML table; --param overrides it"
    )


def _add_format(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--format", choices=("table", "json"), default="table", help="output format (default table)"
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="monge",
        description="Descriptive-geometry drafting: classical photogrammetric constructions as printable plates.",
    )
    parser.add_argument("--version", action="version", version=f"monge {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    sub.add_parser("list", help="list the constructions and plates")

    p = sub.add_parser("params", help="a construction's parameters: defaults, ranges, units")
    p.add_argument("name", metavar="NAME", help=NAME_HELP)

    p = sub.add_parser("solve", help="the analytic solution of a construction")
    p.add_argument("name", metavar="NAME", help=NAME_HELP)
    _add_params(p)
    _add_format(p)

    p = sub.add_parser("check", help="graphical (read on the sheet) against analytic and the paper's values")
    p.add_argument("name", metavar="NAME", help=NAME_HELP)
    _add_params(p)
    p.add_argument(
        "--pencil", type=float, metavar="MM", help="pencil noise σ in sheet mm: Monte Carlo re-drawing"
    )
    p.add_argument(
        "--samples", type=int, default=1000, metavar="N", help="Monte Carlo samples (default 1000)"
    )
    p.add_argument("--seed", type=int, default=0, metavar="S", help="seed of the pencil noise (default 0)")
    p.add_argument("--scale", default="auto", help="drawing scale: auto (the plate's, default), 1:N or N:1")
    _add_format(p)

    p = sub.add_parser("protocol", help="the construction protocol: what each step drew")
    p.add_argument("name", metavar="NAME", help=NAME_HELP)
    _add_params(p)

    p = sub.add_parser("build", help="build plates to SVG, PDF and PNG")
    p.add_argument(
        "plate",
        nargs="?",
        metavar="PLATE",
        help="plate name (see 'monge list'), or a Python file defining a construction (./mine.py)",
    )
    p.add_argument("--all", action="store_true", help="build every plate of the catalogue")
    p.add_argument("--sheet", default=None, help="ISO sheet A4–A0 (default: the plate's)")
    p.add_argument("--orientation", choices=("landscape", "portrait"), default=None, help="sheet orientation")
    p.add_argument("--zones", action="store_true", help="grid reference zones in the margin (ISO 5457)")
    p.add_argument("--scale", default="auto", help="auto (largest ISO 5455 scale that fits), 1:N or N:1")
    p.add_argument("--format", default="svg,pdf,png", help="comma list of svg, pdf, png (default all three)")
    p.add_argument("--dpi", type=int, default=150, help="PNG resolution (default 150)")
    p.add_argument("--out", default="plates/out", metavar="DIR", help="output folder (default plates/out)")
    p.add_argument("--steps", action="store_true", help="also build the step series, one plate per step")
    p.add_argument("--title", default=None, help="title in the title block")
    p.add_argument("--author", default=None, help="author in the title block")
    p.add_argument("--institution", default=None, help="institution in the title block")
    p.add_argument("--date", default=None, help="date in the title block (none printed unless given)")
    p.add_argument("--width", default=None, help="figure width for pictorial figures, e.g. 120mm")
    _add_params(p)
    return parser


# ----------------------------------------------------------------------------------------------


def resolve_values(construction: Construction, args: argparse.Namespace, specs: Any = None) -> dict[str, Any]:
    """The construction's parameters from --params and --param (against ``specs`` when given:
    a plate's keys, a superset of its construction's), validated."""
    from drafting.params import parse_assignments, read_toml, resolve

    toml = read_toml(args.params) if args.params else None
    values = resolve(
        specs or construction.specs, parse_assignments(args.param), toml, construction=construction.name
    )
    construction.validate(values)
    return values


def _construction(name: str) -> Construction:
    from constructions.registry import get

    return get(name)


def cmd_list(args: argparse.Namespace) -> int:
    from constructions.registry import all_constructions
    from plates.catalogue import PLATES

    table = all_constructions()
    width = max(len(n) for n in [*table, *PLATES])
    print("constructions (monge params / solve / check / protocol NAME):")
    for name, c in table.items():
        can = [w for w, ok in (("solve", c.solve), ("check", c.draft), ("protocol", c.draft)) if ok]
        print(f"  {name:<{width}}  {c.description} [{', '.join(can)}]")
    print("plates (monge build PLATE):")
    for name, plate in PLATES.items():
        print(f"  {name:<{width}}  {plate.description}")
    return 0


def cmd_params(args: argparse.Namespace) -> int:
    from drafting.params import describe_table

    c = _construction(args.name)
    print(f"{c.name}: {c.description}")
    print(describe_table(c.specs))
    return 0


def cmd_solve(args: argparse.Namespace) -> int:
    c = _construction(args.name)
    if c.solve is None:
        raise UserError(f"{c.name} has no analytic solution; 'monge check {args.name}' checks its readings")
    values = resolve_values(c, args)
    result = c.solve(values)
    if args.format == "json":
        print(json.dumps(result, indent=2, ensure_ascii=False))
    elif c.table is not None:
        print(c.table(result))
    else:
        print(json.dumps(result, indent=2, ensure_ascii=False))
    return 0


def _drawable(c: Construction, command: str) -> None:
    if c.draft is None:
        raise UserError(
            f"{c.name} is solved analytically only (no drawing to {command}); try 'monge solve {c.name}'"
        )


def cmd_check(args: argparse.Namespace) -> int:
    from constructions.checking import check

    c = _construction(args.name)
    _drawable(c, "check")
    values = resolve_values(c, args)
    if args.pencil is not None and not args.pencil >= 0:
        raise UserError(f"--pencil {args.pencil}: the pencil's σ must be ≥ 0 mm")
    if args.samples < 1:
        raise UserError(f"--samples {args.samples}: need at least 1 sample")
    report = check(c, values, pencil=args.pencil, samples=args.samples, seed=args.seed, scale=args.scale)
    if args.format == "json":
        print(json.dumps(report.as_json(), indent=2, ensure_ascii=False))
    else:
        print(report.table())
    return 0


def cmd_protocol(args: argparse.Namespace) -> int:
    from drafting.steps import protocol

    c = _construction(args.name)
    _drawable(c, "protocol")
    values = resolve_values(c, args)
    print(protocol(c.place(values).steps))
    return 0


def cmd_build(args: argparse.Namespace) -> int:
    from plates.build import build_command

    return build_command(args)


COMMANDS = {
    "list": cmd_list,
    "params": cmd_params,
    "solve": cmd_solve,
    "check": cmd_check,
    "protocol": cmd_protocol,
    "build": cmd_build,
}


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except UserError as exc:
        print(f"monge: {exc}", file=sys.stderr)
        return 2
    except GeometryError as exc:
        print(f"monge: the construction cannot be drawn with these parameters: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. `monge list | head -1`
        return 0
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
