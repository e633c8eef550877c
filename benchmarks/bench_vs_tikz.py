"""Monge against TikZ, side by side in one run: cold processes, medians, ratios to pdflatex.

The peer is ``../shared/peers/am-net-tikz.tex`` (the Abdel-Messih map net in TikZ, A3) when it
exists beside the checkout, else the path given as the first argument. Without ``pdflatex`` on
the PATH the script says so and times Monge alone. Run: ``python benchmarks/bench_vs_tikz.py
[PEER.tex] [--runs N]``.
"""

from __future__ import annotations

import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: the command under test; MONGE_MODULE=drafting times a checkout from before the CLI moved to plates
MONGE = [sys.executable, "-m", os.environ.get("MONGE_MODULE", "plates")]
PEER = ROOT.parent / "shared" / "peers" / "am-net-tikz.tex"

CASES = [
    ("build abdel-messih-map-net --format svg", ["build", "abdel-messih-map-net", "--format", "svg"]),
    ("build abdel-messih-map-net --format svg,pdf", ["build", "abdel-messih-map-net", "--format", "svg,pdf"]),
    ("build abdel-messih-map-net --format pdf", ["build", "abdel-messih-map-net", "--format", "pdf"]),
    ("build hashish-shebl --format svg", ["build", "hashish-shebl", "--format", "svg"]),
    ("build hashish-shebl --format svg,pdf", ["build", "hashish-shebl", "--format", "svg,pdf"]),
    ("solve hashish-shebl", ["solve", "hashish-shebl"]),
    ("--help", ["--help"]),
]


def _time(cmd: list[str], cwd: str) -> float:
    t = time.perf_counter()
    subprocess.run(cmd, cwd=cwd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def main(argv: list[str]) -> int:
    runs = 11
    if "--runs" in argv:
        runs = int(argv[argv.index("--runs") + 1])
        del argv[argv.index("--runs") : argv.index("--runs") + 2]
    peer = Path(argv[0]) if argv else PEER
    pdflatex = shutil.which("pdflatex")
    # as installed (the Makefile compiles the bytecode): a module edited since is not timed compiling
    subprocess.run(
        [
            sys.executable,
            "-m",
            "compileall",
            "-q",
            *(str(ROOT / p) for p in ("drafting", "constructions", "plates")),
        ],
        check=True,
    )
    with tempfile.TemporaryDirectory() as tmp:
        rows: list[tuple[str, list[float]]] = []
        tex = None
        if pdflatex and peer.exists():
            tex = Path(tmp) / "peer.tex"
            tex.write_text(peer.read_text(encoding="utf-8"), encoding="utf-8")
            tex_cmd = [pdflatex, "-interaction=batchmode", "-halt-on-error", tex.name]
        elif not pdflatex:
            print("pdflatex is not on the PATH: timing Monge alone (apt-get install texlive-pictures)")
        else:
            print(f"peer {peer} not found: timing Monge alone")
        samples: dict[str, list[float]] = {name: [] for name, _ in CASES}
        tikz: list[float] = []
        for _ in range(runs):  # interleaved, so that a drift of the machine hits all alike
            if tex is not None:
                tikz.append(_time(tex_cmd, tmp))
            for name, args in CASES:
                samples[name].append(
                    _time([*MONGE, *args, "--out", tmp] if args[0] == "build" else [*MONGE, *args], tmp)
                )
        base = statistics.median(tikz) if tikz else None
        if base is not None:
            rows.append(("pdflatex am-net-tikz.tex", tikz))
        rows += [(name, samples[name]) for name, _ in CASES]
        print(f"{'command':<48}{'median s':>10}{'× pdflatex':>12}")
        for name, xs in rows:
            med = statistics.median(xs)
            ratio = f"{med / base:.2f}" if base else "–"
            print(f"{name:<48}{med:>10.3f}{ratio:>12}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
