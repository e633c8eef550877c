"""Issue 24's table: label contacts, labels crossed by line work, leader crossings, leaders
through labels or step numbers, leader count, mean and longest leader (mm), plate by plate.

    PYTHONPATH=. python benchmarks/measure_leaders.py [--random N] [--only NAME]

Rows: ``hashish-shebl`` on A3, A4 landscape, A4 portrait; every plate of the catalogue with a
sheet; N random valid Hashish & Shebl configurations (the worksheet sampler, seeds 1..N) on A3
and on A4 landscape.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from typing import Any

from drafting.render.scene import layout_plate
from drafting.sheet import Sheet, TitleBlock
from drafting.sheet.legibility import plate_leader_measures
from plates.catalogue import PLATES


def plate(name: str, values: dict[str, Any] | None, size: str, orient: str, scale: Any = None) -> Any:
    pdef = PLATES[name]
    c = pdef.construction
    vals = dict(c.defaults) if c else {}
    if values:
        vals.update(values)
    return pdef.load()(vals, Sheet(size, orient), scale, TitleBlock("t"))  # type: ignore[arg-type]


def row(label: str, p: Any) -> tuple[str, bool]:
    t = time.perf_counter()
    lay = layout_plate(p)
    st = plate_leader_measures(p, lay)
    ms = (time.perf_counter() - t) * 1000
    details = len(getattr(lay, "details", ()) or ())
    return f"{label:44s} {p.scale.text:>6s} {st.row()} {details:2d} {ms:6.0f}", st.clean


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--random", type=int, default=10)
    ap.add_argument("--only", default="")
    a = ap.parse_args(argv)
    print(f"{'plate':44s} {'scale':>6s} con crs llx thr  n  mean  long det     ms")
    bad = 0
    cases: list[tuple[str, str, dict[str, Any] | None, str, str]] = [
        ("hashish-shebl A3", "hashish-shebl", None, "A3", "landscape"),
        ("hashish-shebl A4 landscape", "hashish-shebl", None, "A4", "landscape"),
        ("hashish-shebl A4 portrait", "hashish-shebl", None, "A4", "portrait"),
    ]
    for name in sorted(n for n, p in PLATES.items() if p.sheet and n != "hashish-shebl"):
        pd = PLATES[name]
        cases.append((name, name, None, pd.sheet, pd.orientation))
    from constructions.hashish_shebl.sampler import sample

    for k in range(1, a.random + 1):
        v = sample(random.Random(k))
        for size in ("A3", "A4"):
            cases.append(
                (f"hs random {k} {size} nu={v['nu']} phi={v['phi']}", "hashish-shebl", v, size, "landscape")
            )
    for label, name, v, size, orient in cases:
        if a.only and a.only not in label:
            continue
        text, ok = row(label, plate(name, v, size, orient))
        bad += not ok
        print(text + ("" if ok else "  *"), flush=True)
    print(f"{bad} rows short of the goal", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
