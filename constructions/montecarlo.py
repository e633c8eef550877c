"""The pencil Monte Carlo shared by every construction, and the :class:`Study`: what it needs to
know of a construction.

**The pencil** (:class:`drafting.tools.instruments.Pencil`): every hand movement is noisy — a point
marked lands σ mm off in x and y, a ruler misses each of its two points by σ across the edge, a
set-square line (a parallel, a perpendicular, a recall line) is σ_angle off in direction, a
compass opening or a divider transfer is σ off in length, an angle laid off or
read is σ_angle off, a length read with the scale σ off. σ_angle = σ / 50 mm in radians (the
same σ on the arc of a protractor of 50 mm radius, :func:`drafting.tools.instruments.angle_sigma`).
The careful draughtsman's σ is :data:`drafting.tools.instruments.CAREFUL_SIGMA_MM` = 0.1 mm: half a
thin line's width, what the eye resolves at reading distance. Sample *i* is drawn with the seed
``seed + i``, without the step log (readings only).

**A spoilt drawing** (:data:`SPOILT`): a noisy re-drawing that cannot be finished. It is
counted, not averaged.

What the Monte Carlo is used for — the check's report, the error budget, the target scale, the
conditioning warning — is in :mod:`constructions.checking` and :mod:`constructions.budget`.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable, Mapping
from typing import Any

from constructions.protocol import Construction, flat
from drafting.core.errors import GeometryError, UserError
from drafting.core.record import field, record
from drafting.dg.monge import MongeFrame
from drafting.sheet import Scale, Sheet
from drafting.tools.instruments import Pencil, angle_sigma

__all__ = [
    "MAX_SAMPLES",
    "SPOILT",
    "Progress",
    "Spread",
    "StderrProgress",
    "Study",
    "monte_carlo",
    "scale_text",
    "sigma_deg",
    "study_of",
]

#: the most Monte Carlo samples a check draws (1000 take about half a second)
MAX_SAMPLES = 100_000
SPOILT = (
    "spoilt: a noisy re-drawing that cannot be finished — two elements that must meet no longer do "
    "(a circle misses a line, two lines run parallel, an arc no longer cuts its line) or a result "
    "changes kind (an ellipse becomes a hyperbola)"
)
#: samples of the ill-conditioning test (:func:`conditioning`)
Progress = Callable[[int, int], None]


def sigma_deg(sigma_mm: float) -> float:
    """The protractor's σ for a pencil of σ mm: read on a 50 mm radius."""
    return angle_sigma(sigma_mm)


def scale_text(frame: MongeFrame) -> str:
    return f"1:{frame.scale:g}" if frame.scale >= 1 else f"{1 / frame.scale:g}:1"


class StderrProgress:
    """Progress of a long Monte Carlo on stderr: nothing during the first second, then the count
    of samples drawn, on one line."""

    def __init__(self, what: str = "pencil Monte Carlo", after_s: float = 1.0, every_s: float = 10.0) -> None:
        self.what, self.after_s, self.t0, self.shown = what, after_s, time.perf_counter(), False
        self.every_s, self.last = every_s, -math.inf
        self.tty = bool(getattr(sys.stderr, "isatty", lambda: False)())

    def __call__(self, done: int, total: int) -> None:
        now = time.perf_counter() - self.t0
        if now < self.after_s:
            return
        if self.tty:  # one line, rewritten in place
            end = "\n" if done == total else ""
            print(f"\r{self.what}: {done}/{total} samples", end=end, file=sys.stderr, flush=True)
        elif now - self.last >= self.every_s or (done == total and self.last > -math.inf):
            # a log or a pipe: a plain line every every_s seconds, and the last one
            print(f"{self.what}: {done}/{total} samples, {now:.0f} s", file=sys.stderr, flush=True)
            self.last = now
        self.shown = done < total


@record
class Spread:
    """The results of ``samples`` noisy drawings: values by key, and how many were spoilt (an
    intersection lost, a circle that no longer meets a line: the drawing cannot be finished)."""

    runs: dict[str, list[float]]
    failed: int
    samples: int


def _check_samples(samples: int) -> None:
    if not 1 <= samples <= MAX_SAMPLES:
        raise UserError(f"{samples} Monte Carlo samples: choose 1 to {MAX_SAMPLES}")


def monte_carlo(
    draw: Callable[[Pencil], Mapping[str, float]],
    sigma_mm: float,
    samples: int,
    seed: int,
    *,
    steps: frozenset[int] | None = None,
    progress: Progress | None = None,
) -> Spread:
    """Re-draw ``samples`` times with the pencil (noise only in ``steps``, if given);
    ``draw(pencil)`` returns the flat results. A drawing that raises :class:`GeometryError` is
    spoilt."""
    _check_samples(samples)
    sd = angle_sigma(sigma_mm)
    runs: dict[str, list[float]] = {}
    failed = 0
    for i in range(samples):
        try:
            res = draw(Pencil(sigma_mm, sd, seed + i, steps=steps, log=False))
        except GeometryError:  # the noisy drawing lost an intersection: a spoilt drawing
            failed += 1
        else:
            for k, v in res.items():
                runs.setdefault(k, []).append(v)
        if progress is not None and ((i + 1) % 50 == 0 or i + 1 == samples):
            progress(i + 1, samples)
    if failed == samples:
        raise UserError(
            f"σ = {sigma_mm} mm: every one of {samples} noisy drawings was spoilt; use a smaller σ"
        )
    return Spread(runs, failed, samples)


# ----------------------------------------------------------------------------------------------
# a study: what the Monte Carlo needs to know of a construction


@record
class Study:
    """A construction's results as the Monte Carlo sees them.

    ``draw(frame, pencil)`` drafts and returns the flat results; ``frame_at(scale)`` the frame at
    a scale (``None``: the plate's); ``keys`` the results, ``units`` their units (``"deg"`` or the
    model unit's name), ``analytic`` the analytic values, ``paper`` a paper's graphical values
    (its own example only); ``steps`` the step numbers; ``fits(scale, sheet)`` whether the drawing
    fits a sheet at a scale; ``limits`` the spreads (95 % half-width; ``("rel", f)`` relative to
    the value, ``("abs", x)``) beyond which the drawing is ill-conditioned; ``context`` one more
    clause for that warning (``"α = 88.8°"``).
    """

    construction: str
    params: Mapping[str, Any]
    draw: Callable[[MongeFrame, Pencil], Mapping[str, float]]
    frame_at: Callable[[Scale | None], MongeFrame]
    keys: tuple[str, ...]
    units: Mapping[str, str]
    analytic: Mapping[str, float] | None = None
    paper: Mapping[str, float] | None = None
    steps: tuple[int, ...] = ()
    fits: Callable[[Scale, Sheet], bool] | None = None
    limits: Mapping[str, tuple[str, float]] = field(default_factory=dict)
    context: str = ""
    labels: Mapping[str, str] = field(default_factory=dict)

    def unit(self, key: str) -> str:
        u = self.units.get(key, "")
        return "°" if u == "deg" else u

    def spread(
        self,
        sigma_mm: float,
        samples: int,
        seed: int,
        frame: MongeFrame | None = None,
        *,
        steps: frozenset[int] | None = None,
        progress: Progress | None = None,
    ) -> Spread:
        at = frame if frame is not None else self.frame_at(None)
        keys = self.keys

        def one(p: Pencil) -> dict[str, float]:
            got = self.draw(at, p)
            return {k: got[k] for k in keys if k in got}

        return monte_carlo(one, sigma_mm, samples, seed, steps=steps, progress=progress)


def study_of(c: Construction, values: Mapping[str, Any], *, with_analytic: bool = True) -> Study:
    """The generic study of a construction: its :attr:`Construction.results` (or every reading),
    against its analytic solution if it has one and ``with_analytic`` is true."""
    if c.draft is None:
        raise TypeError(f"construction {c.name} has no graphical path")
    keys = [r.key for r in c.results]
    steps, result = c.run(values, c.frame(values, Scale(1.0, "1:1")))
    got = flat(result)
    keys = [k for k in keys if k in got] if keys else list(got)
    solution = None
    if with_analytic and c.solve is not None:
        an = flat(c.solve(values))
        solution = {k: an[k] for k in keys if k in an}

    def draw(frame: MongeFrame, pencil: Pencil) -> dict[str, float]:
        return flat(c.run(values, frame, pencil)[1])

    return Study(
        c.name,
        values,
        draw,
        lambda scale: c.frame(values, scale),
        tuple(keys),
        {r.key: r.unit for r in c.results},
        solution,
        steps=tuple(s.number for s in steps),
        fits=_fits(c, values),
        labels={r.key: r.label or r.key for r in c.results},
    )


def _fits(c: Construction, values: Mapping[str, Any]) -> Callable[[Scale, Sheet], bool]:
    def fits(scale: Scale, sheet: Sheet) -> bool:
        try:
            c.place(values, sheet, scale)
        except UserError:
            return False
        return True

    return fits
