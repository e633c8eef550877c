"""Benchmark of the drafting kernel.

1. 10,000 mixed drafting operations (placing points, ruler, set square, intersections line–line
   and line–circle, compass, laying off, readings with the scale and the protractor) through a
   :class:`~drafting.tools.instruments.Drafter`, exact and with the pencil's noise;
2. the same 10,000 operations done with the raw geometry functions of :mod:`drafting.core.geometry`,
   which record nothing: the ratio is the overhead of the step log (elements, extents, notes);
3. one full Hashish & Shebl construction (Fig. 5, nine steps) and 1000 re-draws of it with the
   pencil (σ = 0.2 mm, 0.1°, seeds 0…999), with the spread of the results they read.

Run: ``.venv/bin/python benchmarks/bench_kernel.py`` (or ``make bench``). Times are the best of
a few repetitions, measured with :func:`time.perf_counter`.
"""

from __future__ import annotations

import math
import random
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from constructions.hashish_shebl.construction import Given, solve
from drafting.core import geometry as g
from drafting.core.errors import GeometryError
from drafting.core.geometry import Circle, Line, Point
from drafting.dg.monge import MongeFrame
from drafting.tools.instruments import EXACT, Drafter, Pencil

OPS_PER_ROUND = 10
ROUNDS = 1000  # 10,000 operations
HS_GIVEN = Given(60, 40, (40, 30, 42.5), 45, (8.1, -16.4))
HS_FRAME = MongeFrame(150, 150, 150, 1.0)


def _data(rounds: int) -> list[tuple[float, float, float, float, float, float]]:
    rnd = random.Random(1989)
    out = []
    for _ in range(rounds):
        ax, ay = rnd.uniform(0, 100), rnd.uniform(0, 100)
        t = rnd.uniform(0, 2 * math.pi)
        length = rnd.uniform(30, 80)
        out.append((ax, ay, ax + length * math.cos(t), ay + length * math.sin(t), rnd.uniform(-40, 40), t))
    return out


DATA = _data(ROUNDS)


def drafter_mix(pencil: Pencil = EXACT) -> int:
    """10 operations a round: 2 placements, ruler, perpendicular, 2 intersections, compass,
    lay-off, a length and an angle read; a step closed every 100 rounds."""
    d = Drafter(pencil)
    step = 1
    for k, (ax, ay, bx, by, off, _t) in enumerate(DATA):
        a = d.place(ax, ay, "plan")
        b = d.place(bx, by, "plan")
        ab = d.ruler(a, b)
        c = Point((ax + bx) / 2 + off * 0.3, (ay + by) / 2 - off * 0.7, "plan")
        perp = d.perpendicular(ab, c)
        f = d.intersect(perp, ab)
        circle = d.compass(f, (a, b))
        x = d.intersect(ab, circle, nearest_to=b)
        y = d.lay_off(perp, f, 12.0)
        d.read_length("l", a, x, 2.0)
        d.read_angle("t", f, x, y)
        if (k + 1) % 100 == 0:
            d.step(step, "round")
            step += 1
    return ROUNDS * OPS_PER_ROUND


def raw_mix() -> int:
    """The same 10 operations a round with the bare geometry functions: nothing recorded."""
    for ax, ay, bx, by, off, _t in DATA:
        a = Point(ax, ay, "plan")
        b = Point(bx, by, "plan")
        ab = Line(a, b)
        c = Point((ax + bx) / 2 + off * 0.3, (ay + by) / 2 - off * 0.7, "plan")
        ux, uy = ab.direction
        perp = Line(c, Point(c.x - 10 * uy, c.y + 10 * ux, "plan"))
        f = g.intersect_lines(perp, ab)
        circle = Circle(f, g.distance(a, b))
        x = g.pick(g.intersect_line_circle(ab, circle), nearest_to=b)
        y = perp.at(perp.param(f) + 12.0)
        _ = g.distance(a, x) * 2.0
        _ = (g.heading(f, y) - g.heading(f, x) + 180.0) % 360.0 - 180.0
    return ROUNDS * OPS_PER_ROUND


def best_of(fn: Callable[[], object], repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def redraws(n: int) -> tuple[float, list[dict[str, object]], int]:
    results, failed = [], 0
    t0 = time.perf_counter()
    for seed in range(n):
        try:
            _, r = solve(HS_GIVEN, HS_FRAME, Pencil(sigma_mm=0.2, sigma_deg=0.1, seed=seed))
        except GeometryError:
            failed += 1
            continue
        results.append(r)
    return time.perf_counter() - t0, results, failed


def main() -> None:
    n = ROUNDS * OPS_PER_ROUND
    t_exact = best_of(drafter_mix)
    t_noisy = best_of(lambda: drafter_mix(Pencil(sigma_mm=0.2, sigma_deg=0.1, seed=1)))
    t_raw = best_of(raw_mix)
    t_hs = best_of(lambda: solve(HS_GIVEN, HS_FRAME), repeat=20)
    steps, exact = solve(HS_GIVEN, HS_FRAME)
    n_elements = sum(len(s.elements) for s in steps)
    t_redraw, results, failed = redraws(1000)

    rows = [
        (f"{n:,} mixed operations, Drafter, σ = 0", t_exact, f"{n / t_exact:,.0f} ops/s"),
        (f"{n:,} mixed operations, Drafter, σ = 0.2 mm/0.1°", t_noisy, f"{n / t_noisy:,.0f} ops/s"),
        (f"{n:,} mixed operations, raw geometry", t_raw, f"{n / t_raw:,.0f} ops/s"),
        ("step-log overhead (Drafter / raw)", None, f"× {t_exact / t_raw:.2f}"),
        (
            f"Hashish & Shebl Fig. 5, 9 steps ({n_elements} elements)",
            t_hs,
            f"{1 / t_hs:,.0f} constructions/s",
        ),
        (
            f"1000 pencil re-draws ({failed} failed)",
            t_redraw,
            f"{1e3 * t_redraw / 1000:.3f} ms each",
        ),
    ]
    width = max(len(r[0]) for r in rows)
    print(f"{'benchmark':<{width}}  {'time [ms]':>10}  rate")
    print("-" * (width + 32))
    for name, t, rate in rows:
        ms = f"{1000 * t:10.2f}" if t is not None else " " * 10
        print(f"{name:<{width}}  {ms}  {rate}")

    if results:
        print()
        print("spread of the 1000 re-drawn readings (σ = 0.2 mm, 0.1°; exact value in brackets):")
        for key in ("c", "x1", "y1", "theta_deg"):
            vals = [float(r[key]) for r in results]  # type: ignore[arg-type]
            print(
                f"  {key:<9} mean {statistics.fmean(vals):9.4f}  sd {statistics.stdev(vals):7.4f}"
                f"  [{float(exact[key]):.4f}]"  # type: ignore[arg-type]
            )


if __name__ == "__main__":
    main()
