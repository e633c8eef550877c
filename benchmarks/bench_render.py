"""Renderer timings: the sample plate and a dense stress plate to SVG and PDF.

Run: ``.venv/bin/python benchmarks/bench_render.py``. Prints wall times (best of several runs
in-process; single runs for the cold subprocess figures, which include Python's start-up).

Goals (issue 4): SVG writing linear in the number of elements; a plate to SVG well under 0.1 s
in-process; a cold build of an A3 plate to SVG ≤ 0.20 s, to SVG+PDF ≤ 0.40 s.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from drafting.render.pdf import render_pdf  # noqa: E402
from drafting.render.sample import sample_plate, stress_plate  # noqa: E402
from drafting.render.svg import layout_plate, render_svg  # noqa: E402


def best(fn: Callable[[], object], repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


COLD = """
import sys, time
sys.path.insert(0, {root!r})
from plates.output import write_plate
from drafting.render.sample import sample_plate
write_plate(sample_plate(), {out!r}, "sample", {formats!r})
"""


def cold(formats: tuple[str, ...], runs: int = 5) -> float:
    """Median wall time of a fresh interpreter building the sample plate's files.

    Byte code is cached (in a temporary PYTHONPYCACHEPREFIX, as an installed package has its
    .pyc files) even where PYTHONDONTWRITEBYTECODE is set; the first, compiling run is not counted.
    """
    times = []
    with tempfile.TemporaryDirectory() as out, tempfile.TemporaryDirectory() as cache:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
        env["PYTHONPYCACHEPREFIX"] = cache
        code = COLD.format(root=str(ROOT), out=out, formats=formats)
        for i in range(runs + 1):
            t = time.perf_counter()
            subprocess.run([sys.executable, "-c", code], check=True, env=env)
            if i:
                times.append(time.perf_counter() - t)
    return statistics.median(times)


def main() -> None:
    rows: list[tuple[str, float]] = []
    plate = sample_plate()
    render_svg(plate)  # warm the glyph caches
    rows.append(("sample A3 plate → SVG (in-process, warm)", best(lambda: render_svg(plate), 20)))
    rows.append(("  of which layout (labels, tables)", best(lambda: layout_plate(plate), 20)))
    render_pdf(plate)
    rows.append(("sample A3 plate → PDF (in-process)", best(lambda: render_pdf(plate), 5)))
    from drafting.render.png import svg_to_png

    a3 = render_svg(plate, merge_strokes=True)
    rows.append(("sample A3 plate → PNG at 150 dpi (in-process)", best(lambda: svg_to_png(a3, 150), 3)))
    batch = [sample_plate(scale_text=t) for t in ("1:5", "1:2", "1:3.852", "1:10", "2:1")] * 4
    t = time.perf_counter()
    for p in batch:
        render_svg(p)
    rows.append(("batch of 20 plates → SVG, per plate", (time.perf_counter() - t) / len(batch)))
    rows.append(("cold process: sample plate → SVG file", cold(("svg",))))
    rows.append(("cold process: sample plate → SVG + PDF files", cold(("svg", "pdf"))))

    sizes = (5_000, 10_000, 20_000, 40_000)
    per: list[float] = []
    for n in sizes:
        sp = stress_plate(n)
        dt = best(lambda sp=sp: render_svg(sp), 3)
        per.append(dt / n * 1e6)
        rows.append((f"stress plate, {n:,} segments → SVG", dt))
    sp20 = stress_plate(20_000)
    rows.append(
        (
            "stress plate, 20,000 segments → PDF (render_pdf, merged strokes)",
            best(lambda: render_pdf(sp20), 3),
        )
    )
    width = max(len(r[0]) for r in rows)
    for name, dt in rows:
        print(f"{name:<{width}}  {dt * 1000:8.1f} ms")
    print(
        f"SVG time per segment (µs) at {', '.join(f'{n:,}' for n in sizes)}: "
        + ", ".join(f"{v:.2f}" for v in per)
    )


if __name__ == "__main__":
    main()
