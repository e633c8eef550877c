"""The ``monge`` command: list, solve, check, build, protocol.

Every user error ends the run with exit status 2 and one line on stderr that says what is wrong
and how to fix it. Commands import only what they need, so that ``monge --help`` and
``monge solve`` start fast (no svgwrite, no cairosvg).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from drafting.errors import GeometryError, UserError


class _Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors are one line and exit status 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: {message} (see '{self.prog} --help')\n")


def _add_params(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--param",
        action="extend",
        nargs="+",
        default=[],
        metavar="KEY=VALUE",
        help="set a parameter (vectors as comma lists, angles in degrees); repeatable",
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
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    sub.add_parser("list", help="list the constructions and plates")

    p = sub.add_parser("solve", help="the analytic solution of a construction")
    p.add_argument("name", metavar="NAME", help="construction name (see 'monge list')")
    _add_params(p)
    _add_format(p)

    p = sub.add_parser("check", help="graphical (read on the sheet) against analytic and the paper's values")
    p.add_argument("name", metavar="NAME")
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
    p.add_argument("name", metavar="NAME")
    _add_params(p)

    p = sub.add_parser("build", help="build plates to SVG, PDF and PNG")
    p.add_argument("plate", nargs="?", metavar="PLATE", help="plate name (see 'monge list')")
    p.add_argument("--all", action="store_true", help="build every plate of the catalogue")
    p.add_argument("--sheet", default=None, help="ISO sheet A4–A0 (default: the plate's)")
    p.add_argument("--orientation", choices=("landscape", "portrait"), default=None)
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


def _values(name: str, args: argparse.Namespace, specs: Any = None) -> tuple[Any, dict[str, Any]]:
    """Load construction ``name`` and resolve its parameters from --params and --param
    (against ``specs`` when given: a plate's keys, a superset of its construction's)."""
    from constructions import SOLVERS, load
    from drafting.params import parse_assignments, read_toml, resolve

    if name not in SOLVERS:
        known = ", ".join(SOLVERS)
        raise UserError(f"unknown construction {name!r}; choose one of: {known} (see 'monge list')")
    mod = load(name)
    toml = read_toml(args.params) if args.params else None
    values = resolve(specs or mod.SPECS, parse_assignments(args.param), toml, construction=name)
    mod.validate(values)
    return mod, values


def cmd_list(args: argparse.Namespace) -> int:
    from constructions import SOLVERS
    from plates.catalogue import PLATES

    width = max(len(n) for n in [*SOLVERS, *PLATES])
    print("constructions (monge solve / check NAME):")
    for name, (_mod, desc) in SOLVERS.items():
        print(f"  {name:<{width}}  {desc}")
    print("plates (monge build PLATE):")
    for name, plate in PLATES.items():
        print(f"  {name:<{width}}  {plate.description}")
    return 0


def cmd_solve(args: argparse.Namespace) -> int:
    mod, values = _values(args.name, args)
    result = mod.solve(values)
    if args.format == "json":
        print(json.dumps(result, indent=2, ensure_ascii=False))
    else:
        print(mod.table(result))
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from plates.catalogue import checker

    check = checker(args.name)
    _mod, values = _values(args.name, args)
    if args.pencil is not None and not args.pencil >= 0:
        raise UserError(f"--pencil {args.pencil}: the pencil's σ must be ≥ 0 mm")
    if args.samples < 1:
        raise UserError(f"--samples {args.samples}: need at least 1 sample")
    report = check(values, pencil=args.pencil, samples=args.samples, seed=args.seed, scale=args.scale)
    if args.format == "json":
        print(json.dumps(report.as_json(), indent=2, ensure_ascii=False))
    else:
        print(report.table())
    return 0


def cmd_protocol(args: argparse.Namespace) -> int:
    from plates.catalogue import protocol

    make = protocol(args.name)
    _mod, values = _values(args.name, args)
    print(make(values))
    return 0


def cmd_build(args: argparse.Namespace) -> int:
    from plates.build import build_command

    return build_command(args)


COMMANDS = {
    "list": cmd_list,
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
