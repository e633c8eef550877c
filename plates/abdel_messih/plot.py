"""The map net's plot of the radial distortion Δr′(r′): the calibration table's points, its
interpolant and the net's radii, placed by coordinates in a rectangle of the sheet (the values
are data, not drafted)."""

from __future__ import annotations

import math
from collections.abc import Sequence

from constructions.abdel_messih import distortion as dist
from drafting.core.geometry import Point, Polyline
from drafting.sheet import Rect
from drafting.tools.instruments import Drafter
from drafting.tools.steps import LineClass

C = LineClass
PLOT = "plot"  #: the plot's view
PLOT_H = 85.0  #: height (mm) of the plot


def nice_ticks(lo: float, hi: float, ticks: int = 5) -> tuple[float, float, float]:
    """A round tick step and the range it covers, for data in [lo, hi]."""
    span = max(hi - lo, 1e-12)
    raw = span / ticks
    k = 10 ** math.floor(math.log10(raw))
    step = next(m * k for m in (1, 2, 5, 10) if m * k >= raw)
    return math.floor(lo / step) * step, math.ceil(hi / step) * step, step


def distortion_plot(d: Drafter, table: dist.DistortionTable, radii: Sequence[float], rect: Rect) -> None:
    """Δr′ (µm) against r′ (cm) in ``rect``: axes with ticks, the table's points, the PCHIP curve,
    and the net's ``radii`` (those the table covers)."""
    um = 1e4  # µm per cm
    r_hi = table.r_max
    d_lo = min(0.0, *(v * um for v in table.dr))
    d_hi = max(0.0, *(v * um for v in table.dr))
    x_lo, x_hi, x_step = nice_ticks(0.0, r_hi, 5)
    y_lo, y_hi, y_step = nice_ticks(d_lo, d_hi, 4)

    def at(r: float, dr_um: float) -> Point:
        x = rect.x + (r - x_lo) / (x_hi - x_lo) * rect.w
        y = rect.bottom - (dr_um - y_lo) / (y_hi - y_lo) * rect.h
        return Point(x, y, PLOT)

    d.segment(at(x_lo, 0.0), at(x_hi, 0.0), C.REFERENCE, "r′ [cm]")
    d.segment(at(0.0, y_lo), at(0.0, y_hi), C.REFERENCE, "Δr′ [µm]")
    v = x_lo
    while v <= x_hi + 1e-9:
        d.mark(at(v, 0.0), f"{v:g}" if v else None, C.REFERENCE)
        v += x_step
    v = y_lo
    while v <= y_hi + 1e-9:
        if abs(v) > 1e-9:
            d.mark(at(0.0, v), f"{v:g}".replace("-", "−"), C.REFERENCE)
        v += y_step
    samples = 120
    curve = tuple(at(r_hi * i / samples, table(r_hi * i / samples) * um) for i in range(samples + 1))
    d.draw(Polyline(curve), C.RESULT)
    for r, dr in zip(table.r, table.dr, strict=True):
        d.mark(at(r, dr * um), None, C.GIVEN)
    for r in radii:
        if r <= r_hi:
            d.mark(at(r, table(r) * um), None, C.RESULT)
