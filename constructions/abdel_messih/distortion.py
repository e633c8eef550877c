"""Radial distortion tables Δr′(r′) for the correction of §IV (Abdel-Messih).

A table is a CSV file: ``#`` comment lines, a header naming the columns and their units by
suffix, ``radial_distance_<unit>`` and ``radial_distortion_<unit>`` with unit ``mm``, ``cm`` or
``um`` (also ``µm``), any other column (e.g. ``field_angle_deg``) ignored, then one row per
calibrated radius. Values are converted to the paper's cm. Radial distances lie in 0 to
:data:`MAX_DISTANCE_CM` (the largest image radius a net takes), distortions within
± :data:`MAX_DISTORTION_CM` (a calibration's are micrometres): a row beyond is refused, naming
its line.

Between the rows Δr′ is interpolated by a monotone piecewise cubic (PCHIP, Fritsch & Carlson
1980 with the Fritsch–Butland derivatives): smooth (C¹) and free of overshoot, so the
interpolant never leaves the range of the two data values it lies between. Δr′(0) = 0 is
anchored at r′ = 0 (the principal point is not displaced) unless the table has a row at 0. Radii
beyond the table's last row are refused: extrapolating a calibration curve is guesswork.

The two tables shipped in ``data/`` can be selected by name (:data:`SHIPPED`).
"""

from __future__ import annotations

import bisect
import itertools
import math
import re
from collections.abc import Sequence
from pathlib import Path

from constructions.abdel_messih.params import MAX_RADIUS
from constructions.params import limit_text, parse_number
from drafting.core.errors import ParamError
from drafting.core.record import record

DATA = Path(__file__).with_name("data")

SHIPPED: dict[str, str] = {
    "usgs-osl3221-wild-rc30-uag": "usgs-osl3221-wild-rc30-uag.csv",
    "aviogon-infrared-laboratory": "aviogon-infrared-laboratory.csv",
}

# Factor from each accepted unit to cm.
TO_CM: dict[str, float] = {"cm": 1.0, "mm": 0.1, "um": 1e-4, "µm": 1e-4, "μm": 1e-4}

#: the largest radial distance of a row (cm): the largest image radius r′ of the nets
MAX_DISTANCE_CM = MAX_RADIUS
#: the largest |Δr′| of a row (cm): 10 cm, far beyond any calibrated lens
MAX_DISTORTION_CM = 10.0

_NON_FINITE = re.compile(r"[+-]?(nan|inf|infinity)", re.IGNORECASE)
_COLUMN = re.compile(r"^radial[ _]?(distance|distortion)\s*[_ (\[]\s*(cm|mm|um|µm|μm)\s*[)\]]?$")


# --- monotone cubic interpolation ---------------------------------------------------------------


@record
class Pchip:
    """A monotone piecewise-cubic Hermite interpolant through (xs, ys) with slopes ds."""

    xs: tuple[float, ...]
    ys: tuple[float, ...]
    ds: tuple[float, ...]

    def __call__(self, x: float) -> float:
        """The interpolant at x, for xs[0] ≤ x ≤ xs[-1] (ValueError outside)."""
        xs, ys, ds = self.xs, self.ys, self.ds
        if not xs[0] <= x <= xs[-1]:
            raise ValueError(f"x = {x:g} outside [{xs[0]:g}, {xs[-1]:g}]")
        i = min(max(bisect.bisect_right(xs, x) - 1, 0), len(xs) - 2)
        h = xs[i + 1] - xs[i]
        t = (x - xs[i]) / h
        t2, t3 = t * t, t * t * t
        return (
            (2 * t3 - 3 * t2 + 1) * ys[i]
            + (t3 - 2 * t2 + t) * h * ds[i]
            + (-2 * t3 + 3 * t2) * ys[i + 1]
            + (t3 - t2) * h * ds[i + 1]
        )


def _sign(v: float) -> int:
    return (v > 0) - (v < 0)


def pchip(xs: Sequence[float], ys: Sequence[float]) -> Pchip:
    """The PCHIP interpolant of strictly increasing ``xs`` (at least 2) and ``ys``.

    Interior slopes: 0 where the secants δ change sign or vanish, else the weighted harmonic
    mean of Fritsch & Butland (1984), which keeps every slope within 3× the adjacent secants and
    so each cubic piece monotone. End slopes: the non-centred three-point formula, set to 0 if it
    points against the end secant and clipped to 3× that secant where the data turn (as in
    SciPy's ``PchipInterpolator``).
    """
    x, y = [float(v) for v in xs], [float(v) for v in ys]
    m = len(x)
    if m < 2 or len(y) != m:
        raise ValueError("pchip needs at least two points and as many ys as xs")
    if any(b <= a for a, b in itertools.pairwise(x)):
        raise ValueError("pchip needs strictly increasing xs")
    h = [x[i + 1] - x[i] for i in range(m - 1)]
    delta = [(y[i + 1] - y[i]) / h[i] for i in range(m - 1)]
    if m == 2:
        return Pchip(tuple(x), tuple(y), (delta[0], delta[0]))
    d = [0.0] * m
    for i in range(1, m - 1):
        if _sign(delta[i - 1]) * _sign(delta[i]) > 0:
            w1, w2 = 2 * h[i] + h[i - 1], h[i] + 2 * h[i - 1]
            d[i] = (w1 + w2) / (w1 / delta[i - 1] + w2 / delta[i])
    d[0] = _end_slope(h[0], h[1], delta[0], delta[1])
    d[-1] = _end_slope(h[-1], h[-2], delta[-1], delta[-2])
    return Pchip(tuple(x), tuple(y), tuple(d))


def _end_slope(h0: float, h1: float, d0: float, d1: float) -> float:
    s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
    if _sign(s) != _sign(d0):
        return 0.0
    if _sign(d0) != _sign(d1) and abs(s) > abs(3 * d0):
        return 3 * d0
    return s


# --- distortion tables --------------------------------------------------------------------------


@record
class DistortionTable:
    """A radial distortion table in cm: ``r`` the radial distances, ``dr`` the distortions Δr′.

    ``source`` is what the user gave (a shipped name or a path). Calling the table interpolates.
    """

    source: str
    r: tuple[float, ...]
    dr: tuple[float, ...]
    curve: Pchip

    @property
    def r_max(self) -> float:
        return self.r[-1]

    def __call__(self, r: float, key: str = "radii") -> float:
        """Δr′(r′) in cm; r′ beyond the last tabulated radius is a ParamError on ``key``."""
        if r < 0 or r > self.r[-1]:
            raise ParamError(
                key,
                r,
                f"r′ = {r:g} cm lies outside the distortion table {self.source} "
                f"(0 to {self.r[-1]:g} cm); choose radii within it",
            )
        return self.curve(r)


def resolve_path(name_or_path: str) -> Path:
    """A shipped table's file for its name, else the path as given."""
    if name_or_path in SHIPPED:
        return DATA / SHIPPED[name_or_path]
    return Path(name_or_path)


def load(name_or_path: str, key: str = "distortion") -> DistortionTable:
    """Read a distortion table by shipped name or path; every problem is a ParamError on ``key``."""
    path = resolve_path(name_or_path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        names = ", ".join(SHIPPED)
        raise ParamError(
            key, name_or_path, f"no such file; give a CSV path or a shipped table: {names}"
        ) from None
    except IsADirectoryError:
        raise ParamError(key, name_or_path, "is a directory; give a CSV file") from None
    except OSError as exc:
        raise ParamError(key, name_or_path, f"cannot be read ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise ParamError(key, name_or_path, "is not UTF-8 text; give a CSV file") from None
    return parse(text, name_or_path, key)


def _column(name: str) -> tuple[str, str] | None:
    m = _COLUMN.match(name.strip().lower())
    return (m.group(1), m.group(2)) if m else None


def parse(text: str, source: str, key: str = "distortion") -> DistortionTable:
    """Parse the CSV ``text`` of a distortion table (see the module docstring)."""

    def fail(problem: str) -> ParamError:
        return ParamError(key, source, problem)

    lines = [(i + 1, ln.strip()) for i, ln in enumerate(text.splitlines())]
    lines = [(i, ln) for i, ln in lines if ln and not ln.startswith("#")]
    if not lines:
        raise fail("is empty: expected a header radial_distance_mm,radial_distortion_um and rows")
    head_no, head = lines[0]
    names = [c.strip() for c in head.split(",")]
    cols: dict[str, tuple[int, str]] = {}
    for j, name in enumerate(names):
        found = _column(name)
        if found and found[0] not in cols:
            cols[found[0]] = (j, found[1])
    if "distance" not in cols or "distortion" not in cols:
        raise fail(
            f"line {head_no}: header {head!r} does not name the columns with units; expected e.g. "
            "radial_distance_mm,radial_distortion_um (units mm, cm or um)"
        )
    (jr, ur), (jd, ud) = cols["distance"], cols["distortion"]
    r: list[float] = []
    dr: list[float] = []
    for no, ln in lines[1:]:
        cells = [c.strip() for c in ln.split(",")]
        if len(cells) != len(names):
            raise fail(f"line {no}: {len(cells)} columns where the header has {len(names)}")
        values = []
        for j in (jr, jd):
            v = parse_number(cells[j])
            if v is None and not _NON_FINITE.fullmatch(cells[j]):
                raise fail(f"line {no}: {cells[j]!r} is not a number")
            if v is None or not math.isfinite(v):
                raise fail(f"line {no}: {cells[j]!r} is not a finite number")
            values.append(v)
        if values[0] * TO_CM[ur] > MAX_DISTANCE_CM:
            raise fail(
                f"line {no}: radial distance {limit_text(values[0])} {ur} is beyond "
                f"{limit_text(MAX_DISTANCE_CM / TO_CM[ur])} {ur} "
                f"({MAX_DISTANCE_CM:g} cm, the largest image radius); check the column's unit"
            )
        if abs(values[1]) * TO_CM[ud] > MAX_DISTORTION_CM:
            raise fail(
                f"line {no}: radial distortion {limit_text(values[1])} {ud} lies outside "
                f"±{limit_text(MAX_DISTORTION_CM / TO_CM[ud])} {ud} ({MAX_DISTORTION_CM:g} cm); "
                "check the column's unit"
            )
        r.append(values[0] * TO_CM[ur])
        dr.append(values[1] * TO_CM[ud])
    if len(r) < 2:
        raise fail(f"has {len(r)} data row{'s' if len(r) != 1 else ''}; a table needs at least 2")
    if r[0] < 0:
        raise fail(f"radial distance {r[0] / TO_CM[ur]:g} {ur} is negative")
    for i in range(1, len(r)):
        if r[i] <= r[i - 1]:
            raise fail(
                f"radial distance is not increasing: {r[i] / TO_CM[ur]:g} {ur} follows "
                f"{r[i - 1] / TO_CM[ur]:g} {ur}; sort the rows by radius, without repeats"
            )
    knots_r, knots_dr = (r, dr) if r[0] == 0 else ([0.0, *r], [0.0, *dr])
    return DistortionTable(source, tuple(r), tuple(dr), pchip(knots_r, knots_dr))
