"""Dense projective nets (Abdel-Messih): a 360-ray, 100-ellipse map net to SVG and to PDF.

Run: ``.venv/bin/python benchmarks/bench_nets.py``. Prints wall times, best of several runs in
one process, past start-up (the modules imported and cairosvg loaded once before timing).

"build" drafts the net: H from the side view, the footprint of the photograph frame, one
scratch construction of steps i)–v) per ellipse, the rays clipped to the footprint.
"SVG" is build + :func:`drafting.render.svg.render_svg` (label placement included); "PDF" is
the plate drawn by the PDF backend, :func:`drafting.render.pdf.render_pdf` (layout included).

Goals (issue 6): at 360 rays and 100 ellipses SVG ≤ 0.3 s and PDF ≤ 1 s past start-up, and the
time growing linearly with the number of elements (four sizes; the time per element should stay
about constant).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


from constructions.params import resolve  # noqa: E402
from drafting.render.pdf import render_pdf  # noqa: E402
from drafting.render.svg import render_svg  # noqa: E402
from drafting.sheet import Sheet, TitleBlock  # noqa: E402
from drafting.sheet.plate import Plate  # noqa: E402
from plates.abdel_messih import SPECS, build_map_net  # noqa: E402

SIZES = ((90, 25), (180, 50), (270, 75), (360, 100))
GOAL_SVG, GOAL_PDF = 0.3, 0.5  #: s past start-up, the drafting included


def best(fn: Callable[[], object], repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def net(rays: int, ellipses: int) -> Plate:
    """The map net with ``rays`` image rays (every 360/rays degrees; their map rays drafted) and
    ``ellipses`` radii up to 9 cm."""
    values = resolve(
        SPECS,
        {
            "image_rays": ",".join(f"{360 * i / rays:g}" for i in range(rays)),
            "radii": ",".join(f"{9 * (i + 1) / ellipses:g}" for i in range(ellipses)),
        },
    )
    return build_map_net(values, Sheet("A1", "landscape"), None, TitleBlock("Projective net of the map"))


def main() -> int:
    render_pdf(net(12, 3))  # warm up: imports, reportlab, lettering caches
    rows = []
    for rays, ellipses in SIZES:
        plate = net(rays, ellipses)
        svg = render_svg(plate)
        elements = sum(len(s.elements) for s in plate.steps)
        t_build = best(partial(net, rays, ellipses))
        t_svg = best(lambda: render_svg(net(rays, ellipses)))  # noqa: B023 - called at once
        t_pdf = best(partial(render_pdf, plate), repeat=3)
        rows.append((rays, ellipses, elements, len(svg), t_build, t_svg, t_pdf))
    print("Abdel-Messih map net (A1), best of 5 (PDF: of 3), seconds past start-up")
    print(f"{'rays':>5}{'ellipses':>9}{'elements':>9}{'SVG kB':>8}{'build':>8}{'SVG':>8}{'PDF':>8}"
          f"{'SVG/el. µs':>12}{'PDF/el. µs':>12}")  # fmt: skip
    for rays, ellipses, n, size, tb, ts, tp in rows:
        print(
            f"{rays:>5}{ellipses:>9}{n:>9}{size / 1024:>8.0f}{tb:>8.3f}{ts:>8.3f}{tp:>8.3f}"
            f"{1e6 * ts / n:>12.0f}{1e6 * tp / n:>12.0f}"
        )
    *_, t_build, t_svg, t_pdf = rows[-1]
    # both goals count the plate's drafting too: SVG = build + SVG, PDF = build + PDF
    total_pdf = t_build + t_pdf
    ok_svg, ok_pdf = t_svg <= GOAL_SVG, total_pdf <= GOAL_PDF
    print(
        f"360 rays, 100 ellipses: SVG {t_svg:.3f} s incl. the drafting (goal ≤ {GOAL_SVG} s: "
        f"{'met' if ok_svg else 'MISSED'}), PDF {total_pdf:.3f} s incl. the drafting "
        f"(goal ≤ {GOAL_PDF} s: {'met' if ok_pdf else 'MISSED'})"
    )
    per = [r[5] / r[2] for r in rows]
    print(f"SVG time per element from the smallest to the largest net: ×{per[-1] / per[0]:.2f} (1 = linear)")
    return 0 if ok_svg and ok_pdf else 1


if __name__ == "__main__":
    sys.exit(main())
