"""``monge check``: the graphical results, read on the sheet, against the analytic solution; the
pencil Monte Carlo shared by every construction.

The pencil model (``--pencil σ``): every point the draughtsman marks is displaced by a Gaussian
of σ mm in x and y, every length read or transferred by σ mm, and every angle laid off or read
by σ_deg = σ / 50 mm in radians (a protractor of 50 mm radius read to the same σ). Sample *i* is
drawn with the seed ``seed + i``.

A construction may bring its own check (:attr:`Construction.check`, e.g. one that also compares
with a paper's printed values); the generic one compares :attr:`Construction.results`, or,
without an analytic solution, the readings of the drawing at the plate's scale with those of the
same drawing at twice that scale (a consistency check: the readings are measurements, not
numbers carried along).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from constructions.protocol import Construction, flat
from drafting.errors import GeometryError, UserError
from drafting.instruments import Pencil
from drafting.monge import MongeFrame
from drafting.sheet import parse_scale
from drafting.spread import summary

PROTRACTOR_RADIUS_MM = 50.0


def sigma_deg(sigma_mm: float) -> float:
    """The protractor's σ for a pencil of σ mm: read on a 50 mm radius."""
    return math.degrees(sigma_mm / PROTRACTOR_RADIUS_MM)


def scale_text(frame: MongeFrame) -> str:
    return f"1:{frame.scale:g}" if frame.scale >= 1 else f"{1 / frame.scale:g}:1"


@dataclass(frozen=True, slots=True)
class Spread:
    """The results of ``samples`` noisy drawings: values by key, and how many were spoilt (an
    intersection lost, a circle that no longer meets a line: the drawing cannot be finished)."""

    runs: dict[str, list[float]]
    failed: int
    samples: int


def monte_carlo(
    draw: Callable[[Pencil], Mapping[str, float]], sigma_mm: float, samples: int, seed: int
) -> Spread:
    """Re-draw ``samples`` times with the pencil; ``draw(pencil)`` returns the flat results."""
    sd = sigma_deg(sigma_mm)
    runs: dict[str, list[float]] = {}
    failed = 0
    for i in range(samples):
        try:
            res = draw(Pencil(sigma_mm, sd, seed + i))
        except GeometryError:  # the noisy drawing lost an intersection: a spoilt drawing
            failed += 1
            continue
        for k, v in res.items():
            runs.setdefault(k, []).append(v)
    if failed == samples:
        raise UserError(f"--pencil {sigma_mm}: every one of {samples} noisy drawings failed; use a smaller σ")
    return Spread(runs, failed, samples)


@dataclass(frozen=True, slots=True)
class Report:
    """The generic check's report (see the module docstring)."""

    construction: str
    analytic: dict[str, float] | None  #: None: no analytic solution (consistency check)
    graphical: dict[str, float]
    reference: dict[str, float]  #: analytic values, or the readings at twice the scale
    reference_name: str
    scale: str
    pencil: dict[str, Any] | None

    def as_json(self) -> dict[str, Any]:
        return {
            "construction": self.construction,
            "scale": self.scale,
            "analytic": self.analytic,
            "graphical": self.graphical,
            "reference": self.reference_name,
            "graphical_minus_reference": {
                k: self.graphical[k] - self.reference[k] for k in self.reference if k in self.graphical
            },
            "pencil": self.pencil,
        }

    def table(self) -> str:
        ref = self.reference_name
        keys = [k for k in self.reference if k in self.graphical]
        kw = max([10, *(len(k) + 2 for k in keys)])
        cells = {k: (f"{self.reference[k]:.6f}", f"{self.graphical[k]:.6f}") for k in keys}
        w = max([14, *(len(c) + 2 for pair in cells.values() for c in pair)])
        lines = [
            f"{self.construction} at {self.scale}",
            f"{'':<{kw}}{ref:>{w}}{'graphical':>{w}}{'gr − ' + ref[:2]:>11}",
        ]
        for k in keys:
            a, g = cells[k]
            lines.append(f"{k:<{kw}}{a:>{w}}{g:>{w}}{self.graphical[k] - self.reference[k]:>11.1e}")
        if self.pencil:
            lines += ["", *pencil_lines(self.pencil, kw)]
        return "\n".join(lines)


def pencil_lines(p: Mapping[str, Any], kw: int = 10) -> list[str]:
    lines = [
        f"pencil Monte Carlo: σ = {p['sigma_mm']} mm, σ_angle = {p['sigma_deg']:.3f}°, "
        f"{p['samples']} samples ({p['failed']} spoilt), seed {p['seed']}, scale {p['scale']}",
        f"{'':<{kw}}{'mean':>12}{'std':>10}{'95% from':>12}{'to':>10}",
    ]
    for k, st in p["stats"].items():
        lo, hi = st["ci95"]
        lines.append(f"{k:<{kw}}{st['mean']:>12.4f}{st['std']:>10.4f}{lo:>12.4f}{hi:>10.4f}")
    return lines


def stats(spread: Spread) -> dict[str, Any]:
    return {k: summary(xs) for k, xs in spread.runs.items()}


def check(
    c: Construction,
    values: Mapping[str, Any],
    *,
    pencil: float | None = None,
    samples: int = 1000,
    seed: int = 0,
    scale: str | None = None,
) -> Any:
    """``monge check NAME``: the construction's own check, or the generic one."""
    if c.check is not None:
        return c.check(values, pencil=pencil, samples=samples, seed=seed, scale=scale)
    frame = c.frame(values, parse_scale(scale or "auto"))
    keys = [r.key for r in c.results]

    def read(frame: MongeFrame, p: Pencil | None = None) -> dict[str, float]:
        got = flat(c.run(values, frame, p)[1])
        return {k: got[k] for k in keys if k in got} if keys else got

    graphical = read(frame)
    if c.solve is not None:
        an = flat(c.solve(values))
        analytic: dict[str, float] | None = {k: an[k] for k in graphical if k in an}
        reference, ref_name = dict(analytic or {}), "analytic"
    else:
        analytic = None
        double = MongeFrame(frame.x0, frame.y_elev, frame.y_plan, frame.scale / 2)
        reference, ref_name = read(double), "at 2× scale"
    mc = None
    if pencil is not None and pencil > 0:
        spread = monte_carlo(lambda p: read(frame, p), pencil, samples, seed)
        mc = {
            "sigma_mm": pencil,
            "sigma_deg": sigma_deg(pencil),
            "samples": samples,
            "failed": spread.failed,
            "seed": seed,
            "scale": scale_text(frame),
            "stats": stats(spread),
        }
    return Report(c.name, analytic, graphical, reference, ref_name, scale_text(frame), mc)
