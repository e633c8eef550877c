"""Wall times of the ``monge`` command as a user runs it: cold processes, median of several runs.

Run: ``.venv/bin/python benchmarks/bench_cli.py``. Each command runs once to warm the bytecode
cache (as an installed package has it), then ``REPEAT`` times; the median is printed.

Goals (issues 4 and 5): ``monge --help`` and ``monge solve`` ≤ 0.15 s; a cold ``monge build`` of an
A3 plate to SVG ≤ 0.20 s, to SVG + PDF ≤ 0.40 s; 1000 pencil samples ≤ 2 s.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPEAT = 5
MONGE = [sys.executable, "-m", "plates"]


def timed(args: list[str], env: dict[str, str]) -> float:
    subprocess.run([*MONGE, *args], env=env, check=True, capture_output=True)  # warm the caches
    times = []
    for _ in range(REPEAT):
        t = time.perf_counter()
        subprocess.run([*MONGE, *args], env=env, check=True, capture_output=True)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)  # an installed package has its bytecode cached
    with tempfile.TemporaryDirectory() as out:
        env["PYTHONPYCACHEPREFIX"] = str(Path(out) / "pycache")
        rows = [
            ("monge --help", ["--help"]),
            ("monge list", ["list"]),
            ("monge solve hashish-shebl", ["solve", "hashish-shebl"]),
            ("monge solve abdel-messih", ["solve", "abdel-messih"]),
            ("monge build demo → SVG (A3)", ["build", "demo", "--format", "svg", "--out", out]),
            ("monge build demo → SVG + PDF (A3)", ["build", "demo", "--format", "svg,pdf", "--out", out]),
            ("monge build hashish-shebl → SVG", ["build", "hashish-shebl", "--format", "svg", "--out", out]),
            (
                "monge build hashish-shebl → SVG + PDF",
                ["build", "hashish-shebl", "--format", "svg,pdf", "--out", out],
            ),
            (
                "monge check hashish-shebl --pencil 0.2 --samples 1000",
                ["check", "hashish-shebl", "--pencil", "0.2"],
            ),
        ]
        width = max(len(r[0]) for r in rows)
        for name, args in rows:
            print(f"{name:<{width}}  {timed(args, env):7.3f} s")
        # a batch: the whole catalogue to SVG in one process, per plate
        from plates.catalogue import PLATES

        t = timed(["build", "--all", "--format", "svg", "--out", out], env)
        print(
            f"{'monge build --all → SVG, per plate (' + str(len(PLATES)) + ' plates)':<{width}}  {t / len(PLATES):7.3f} s"
        )


if __name__ == "__main__":
    main()
