"""Raster rectification against a bare numpy bilinear remap of the same output grid (issue 25:
goal ≤ 3×), one run, side by side.

The bare remap is the floor: the same output grid, the sample coordinates given (an affine map
of the grid), bilinear sampling of the same RGBA photo (:func:`plates.rectify_raster.bilinear`).
Rectification adds the coordinates: eqs. 1–2 with the distortion added (exact, with the
laboratory table) or the nets' cell transfer from the map back to the image (net).

    PYTHONPATH=. python benchmarks/bench_rectify.py
"""

from __future__ import annotations

import time

import numpy as np

from constructions.abdel_messih import distortion as dist
from constructions.abdel_messih import rectify as rc
from plates import rectify_raster as rr


def timed(fn) -> float:  # type: ignore[no-untyped-def]
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def main() -> None:
    rng = np.random.default_rng(0)
    photo = rr.Photo(rng.integers(0, 256, (2000, 2000, 4), dtype=np.uint8), 0.1)
    cam = rc.Camera(20.0, 1e5, 45.0, dist.load("aviogon-infrared-laboratory"))
    net = rc.net_of(cam, [float(r) for r in range(1, 10)], [10.0 * j for j in range(36)])
    grid = rr.Grid(-600.0, 2200.0, 2.0, 600, 800)  # 480,000 map pixels
    gx, gy = grid.centres()
    col = (gx - gx.min()) / (gx.max() - gx.min()) * 1999
    row = (gy.max() - gy) / (gy.max() - gy.min()) * 1999
    runs: dict[str, list[float]] = {"bare": [], "exact": [], "net": []}
    for _ in range(5):  # interleaved, so that a busy machine slows all three alike
        runs["bare"].append(timed(lambda: rr.bilinear(photo.rgba, col, row)))
        runs["exact"].append(timed(lambda: rr.rectify_photo(photo, cam, grid, None)))
        runs["net"].append(timed(lambda: rr.rectify_photo(photo, cam, grid, net)))
    bare, exact, by_net = (min(runs[k]) for k in ("bare", "exact", "net"))
    n = grid.cols * grid.rows
    print(f"{n} output pixels from a 2000 × 2000 RGBA photo (best of 5, interleaved)")
    print(f"bare numpy bilinear remap   {bare * 1e3:8.1f} ms")
    print(f"rectify --method exact      {exact * 1e3:8.1f} ms   {exact / bare:5.2f} ×")
    print(f"rectify --method net        {by_net * 1e3:8.1f} ms   {by_net / bare:5.2f} ×")


if __name__ == "__main__":
    main()
