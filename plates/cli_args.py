"""The arguments of ``monge``'s commands (the parser itself, :func:`plates.cli.build_parser`,
builds only the command a run names)."""

from __future__ import annotations

import argparse
import re

#: the largest ``check --samples``: 100,000 noisy drawings take minutes already
MAX_SAMPLES = 100_000
DEFAULT_SAMPLES = 1000


def whole_number(text: str) -> int:
    """An argparse type: a whole number written with ASCII digits only (``int()`` also takes
    ``1_000`` and other scripts' digits)."""
    if not re.fullmatch(r"[+-]?[0-9]+", text.strip()):
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number (digits only, e.g. 1000)")
    return int(text)


NAME_HELP = "construction name (see 'monge list'), or a Python file defining one (./mine.py)"


def add_params(p: argparse.ArgumentParser) -> None:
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


def add_format(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--format",
        type=str.lower,
        choices=("table", "json", "csv"),
        default="table",
        help="output format: table, json, or csv (one row per value: key, value; default table)",
    )


def fill_params(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help=NAME_HELP)


def fill_solve(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help=NAME_HELP)
    add_params(p)
    add_format(p)


def fill_check(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help=NAME_HELP)
    add_params(p)
    p.add_argument(
        "--pencil",
        metavar="MM",
        help="pencil noise σ in sheet mm (a finite number ≥ 0): Monte Carlo re-drawing",
    )
    p.add_argument(
        "--samples",
        type=whole_number,
        metavar="N",
        help=f"Monte Carlo samples, 1 to {MAX_SAMPLES} (default {DEFAULT_SAMPLES}; needs --pencil)",
    )
    p.add_argument(
        "--seed", type=whole_number, metavar="S", help="seed of the pencil noise (default 0; needs --pencil)"
    )
    p.add_argument("--scale", default="auto", help="drawing scale: auto (the plate's, default), 1:N or N:1")
    p.add_argument(
        "--budget",
        action="store_true",
        help="each step's share of each result's variance (pencil in one step at a time)",
    )
    p.add_argument(
        "--target",
        metavar="NAME=HALF,…",
        help="the smallest ISO 5455 scale and ISO sheet at which the 95 %% half-widths meet these, e.g. c=0.05,theta=0.25",
    )
    add_format(p)


def fill_protocol(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help=NAME_HELP)
    add_params(p)
    p.add_argument(
        "--format",
        type=str.lower,
        choices=("text", "json"),
        default="text",
        help="text (the steps in words) or json (the checkable protocol: every primitive operation)",
    )
    p.add_argument(
        "--scale",
        default="auto",
        help="auto (the plate's, default), 1:N or N:1 (a scratch sheet at that scale)",
    )


def fill_build(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "plate",
        nargs="?",
        metavar="PLATE",
        help="plate name (see 'monge list'), or a Python file defining a construction (./mine.py)",
    )
    p.add_argument("--all", action="store_true", help="build every plate of the catalogue")
    p.add_argument(
        "--jobs",
        type=whole_number,
        default=1,
        metavar="N",
        help="with --all: build in N processes (the same files as one; default 1)",
    )
    p.add_argument(
        "--sheet",
        type=str.upper,
        default=None,
        help="ISO sheet A4–A0, or auto: the smallest that holds the plate at 1:1 or larger (with "
        "--scale: at that scale), A4 to A0, each in the plate's orientation first, then the other "
        "(--orientation: that one only); not for figures (default: the plate's)",
    )
    p.add_argument(
        "--orientation",
        type=str.lower,
        choices=("landscape", "portrait"),
        default=None,
        help="sheet orientation, landscape or portrait (default: the plate's)",
    )
    p.add_argument(
        "--zones",
        action="store_true",
        help="grid reference zones in the margin (ISO 5457); plates on a sheet",
    )
    p.add_argument(
        "--scale",
        default="auto",
        help="auto (largest ISO 5455 scale that fits), 1:N or N:1; not with --width",
    )
    p.add_argument(
        "--format",
        default="svg,pdf,png",
        help=(
            "comma list of svg, pdf, png, html (step player), dxf (CAD), tikz (a picture to \\input), "
            "tex (a LaTeX document), beamer (slides, a step per click), gif or apng (the steps "
            "animated) (default svg,pdf,png)"
        ),
    )
    p.add_argument(
        "--report", action="store_true", help="also write PLATE-report.json, the plate's legibility report"
    )
    p.add_argument(
        "--details",
        type=str.lower,
        choices=("auto", "none"),
        default="auto",
        help="ISO detail views (2:1 … 50:1) where labels crowd: auto, or none (default auto)",
    )
    p.add_argument(
        "--tile",
        type=str.upper,
        default=None,
        metavar="A4",
        help="also write PLATE-tiles.pdf: the plate at full scale over A4 (or A3) pages, with overlap, "
        "registration marks, page numbers and a 100 mm bar on each, to print at 100 %% and assemble",
    )
    p.add_argument("--dpi", type=whole_number, default=150, help="PNG resolution (default 150)")
    p.add_argument("--out", default="plates/out", metavar="DIR", help="output folder (default plates/out)")
    p.add_argument(
        "--steps",
        action="store_true",
        help="also build the step series, one plate per step, and the protocol (plates with a series)",
    )
    p.add_argument("--title", default=None, help="title in the title block")
    p.add_argument("--author", default=None, help="author in the title block")
    p.add_argument("--institution", default=None, help="institution in the title block")
    p.add_argument("--date", default=None, help="date in the title block (none printed unless given)")
    p.add_argument(
        "--width", default=None, help="figure width for pictorial figures, e.g. 120mm; not with --scale"
    )
    add_params(p)


def fill_rectify(p: argparse.ArgumentParser) -> None:
    """``monge rectify``'s arguments (its work: :mod:`plates.rectify`)."""
    p.add_argument("name", metavar="NAME", choices=("abdel-messih",), help="the nets: abdel-messih")
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--points", metavar="FILE.csv", help="image points: header id,x_mm,y_mm (or x_cm,y_cm)")
    what.add_argument("--image", metavar="PHOTO", help="a photograph (PNG, JPEG, TIFF) to rectify")
    what.add_argument("--study", action="store_true", help="the net method's error against net density")
    p.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                   help="set one of the nets' parameters (see 'monge params abdel-messih'); repeat for more")  # fmt: skip
    p.add_argument("--params", metavar="FILE.toml", help="read the parameters from a TOML table")
    p.add_argument("--out", default="rectified", metavar="DIR", help="output folder (default rectified)")
    p.add_argument("--method", type=str.lower, choices=("exact", "net"), default="exact",
                   help="photographs: exact (eqs. 3–4, default) or net (cell by cell)")  # fmt: skip
    size = p.add_mutually_exclusive_group()
    size.add_argument("--pixel-mm", type=float, metavar="MM", help="the photo's pixel size in mm")
    size.add_argument("--dpi", type=float, metavar="DPI", help="the photo's scan resolution")
    p.add_argument("--gsd", type=float, metavar="M", help="the map's ground sample distance in metres")
    p.add_argument("--principal-point", metavar="X,Y", default="0,0",
                   help="H′ in mm from the photo's centre, x right, y up (default 0,0)")  # fmt: skip
    p.add_argument("--format", default="svg,pdf", metavar="FMT[,FMT…]",
                   help="plate formats: svg, pdf, png, dxf (default svg,pdf)")  # fmt: skip
