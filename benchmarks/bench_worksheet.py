"""The worksheet run of a class, against another checkout of Monge, side by side.

Run: ``.venv/bin/python benchmarks/bench_worksheet.py --vs /path/to/other/checkout`` (a
``git worktree add --detach /tmp/ref d9c3785`` is the usual one). Each run is one cold
``monge worksheet hashish-shebl --variants N --seed S`` process; this checkout's and the other's
alternate (A B A B …), so that a machine whose speed drifts moves both alike, and the figure
is the median of the pairwise ratios A/B (user + system CPU seconds of the child).

Goal (issue 24): the 300-student run is at most 1.2× the checkout before the label search
and the detail views (d9c3785). ``--variants 300`` is that run; fewer variants (the default
30) measure the same per-variant work sooner.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]


def cpu_seconds(root: Path, args: list[str], out: str) -> float:
    """User + system CPU seconds of one cold ``python -m plates`` run from ``root``."""
    env = {**os.environ, "PYTHONPATH": str(root)}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(
        [sys.executable, "-m", "plates", *args, "--out", out],
        cwd=root,
        env=env,
        check=True,
        capture_output=True,
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--vs", type=Path, required=True, help="the other checkout (B)")
    p.add_argument("--variants", type=int, default=30)
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--runs", type=int, default=3, help="pairs of runs")
    ns = p.parse_args(argv)
    args = ["worksheet", "hashish-shebl", "--variants", str(ns.variants), "--seed", str(ns.seed)]
    a_times, b_times, ratios = [], [], []
    with tempfile.TemporaryDirectory() as out:
        for root in (HERE, ns.vs):  # warm the bytecode caches
            cpu_seconds(root, [*args[:2], "--variants", "1", *args[4:]], out)
        for _ in range(ns.runs):
            a = cpu_seconds(HERE, args, out)
            b = cpu_seconds(ns.vs.resolve(), args, out)
            a_times.append(a)
            b_times.append(b)
            ratios.append(a / b)
    print(f"monge {' '.join(args)}")
    print(f"  A {HERE}: median {statistics.median(a_times):.2f} s CPU")
    print(f"  B {ns.vs}: median {statistics.median(b_times):.2f} s CPU")
    print(f"  A/B median {statistics.median(ratios):.3f} (pairs: {', '.join(f'{r:.3f}' for r in ratios)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
