"""The ``monge worksheet`` and ``monge grade`` commands (see :mod:`plates.worksheet`)."""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from collections.abc import Callable
from pathlib import Path

from drafting.core.errors import UserError

SHEETS = ("A4", "A3")


def subcommands(
    whole_number: Callable[[str], int],
) -> tuple[tuple[str, str, Callable[[argparse.ArgumentParser], None]], ...]:
    """``worksheet`` and ``grade``: name, help line and arguments (see :func:`plates.cli.build_parser`)."""

    def worksheet(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "names", metavar="NAME[,NAME…]", help="constructions with a sampler (see 'monge list')"
        )
        who = p.add_mutually_exclusive_group(required=True)
        who.add_argument("--variants", type=whole_number, metavar="N", help="variants numbered 1…N")
        who.add_argument(
            "--students", metavar="FILE.csv", help="a class list with a header 'id' (and 'name')"
        )
        p.add_argument(
            "--seed", type=whole_number, required=True, metavar="S", help="the set's seed (print it)"
        )
        p.add_argument("--sheet", type=str.upper, choices=SHEETS, default="A3", help="A4 or A3 (default A3)")
        p.add_argument(
            "--orientation",
            type=str.lower,
            choices=("landscape", "portrait"),
            default="landscape",
            help="sheet orientation (default landscape)",
        )
        p.add_argument(
            "--pencil",
            type=float,
            metavar="MM",
            help="σ of the draughtsman for the tolerances (default: careful)",
        )
        p.add_argument("--jobs", type=whole_number, default=1, metavar="N", help="processes (default 1)")
        p.add_argument(
            "--out", default="worksheets", metavar="DIR", help="output folder (default worksheets)"
        )
        p.add_argument("--title", default=None, help="title in the title blocks")

    def grade(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "answers", metavar="DIR/answers.csv", help="the answers.csv that monge worksheet wrote"
        )
        p.add_argument(
            "submissions",
            metavar="SUBMISSIONS.csv",
            help="columns student,quantity,value (and optionally variant); exit status 1 when lines are refused",
        )
        p.add_argument(
            "--format",
            type=str.lower,
            choices=("table", "csv"),
            default="table",
            help="output (default table)",
        )

    return (
        ("worksheet", "a variant per student: worksheets, the answer key, a Moodle quiz", worksheet),
        ("grade", "grade submitted answers against a worksheet set's answers.csv", grade),
    )


def cmd_worksheet(args: argparse.Namespace) -> int:
    from drafting.sheet import Sheet
    from plates import worksheet as ws
    from plates.console import emit
    from plates.files import check_out, write

    names = [n.strip() for n in args.names.split(",") if n.strip()]
    if not names:
        raise UserError(f"worksheet {args.names!r}: name at least one construction, e.g. hashish-shebl")
    if args.pencil is not None and not (args.pencil > 0 and args.pencil < 5):
        raise UserError(f"--pencil {args.pencil}: the pencil's σ must lie in (0, 5) sheet mm, e.g. 0.2")
    if not 1 <= args.jobs <= 64:
        raise UserError(f"--jobs {args.jobs}: allowed are 1 to 64")
    students = ws.read_students(args.students) if args.students else ws.numbered(args.variants)
    out = check_out(args.out)
    sheet = Sheet(args.sheet, args.orientation)
    t = time.perf_counter()
    files, vs = ws.build_worksheets(
        names, students, args.seed, sheet, args.pencil, args.jobs, args.title, ws.progress_printer("variants")
    )
    write({Path(out) / name: data for name, data in files.items()})
    for name in files:
        emit(str(Path(out) / name))
    rejected = sum(v.rejected for v in vs)
    scales = ", ".join(f"{n} at {s}" for s, n in sorted(Counter(v.scale for v in vs).items()))
    left = sum(len(v.left_out) for v in vs)
    graded = sum(len(v.answers) for v in vs)
    print(
        f"monge: {len(vs)} variants ({len(students)} students × {len(names)} constructions; {scales}), "
        f"{graded} quantities graded, {left} too loose to grade (listed on the key), "
        f"{rejected} drawn configurations rejected (not at 1:1 on {sheet.size}, too few quantities "
        f"to grade, or a repeat), {time.perf_counter() - t:.1f} s",
        file=sys.stderr,
    )
    return 0


def cmd_grade(args: argparse.Namespace) -> int:
    from plates import grading
    from plates.console import emit

    g = grading.grade(args.answers, args.submissions)
    for note in g.notes:
        print(f"monge: {note}", file=sys.stderr)
    for p in g.problems:
        print(f"monge: submissions {args.submissions}: line {p.line}: {p.message}", file=sys.stderr)
    emit(grading.grade_csv(g).rstrip("\n") if args.format == "csv" else grading.grade_table(g))
    if g.problems:
        print(
            f"monge: {len(g.problems)} line(s) of {args.submissions} refused (above); every other line is "
            "graded; exit status 1",
            file=sys.stderr,
        )
        return 1
    return 0
