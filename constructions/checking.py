"""``monge check``: the graphical results, read on the sheet, against the analytic solution; the
pencil Monte Carlo shared by every construction, and what it tells a teacher.

**The pencil** (:class:`drafting.instruments.Pencil`): every hand movement is noisy — a point
marked lands σ mm off in x and y, a ruler misses each of its two points by σ across the edge, a
set-square line (a parallel, a perpendicular, a recall line) is σ_angle off in direction, a
compass opening or a divider transfer is σ off in length, an angle laid off or
read is σ_angle off, a length read with the scale σ off. σ_angle = σ / 50 mm in radians (the
same σ on the arc of a protractor of 50 mm radius, :func:`drafting.instruments.angle_sigma`).
The careful draughtsman's σ is :data:`drafting.instruments.CAREFUL_SIGMA_MM` = 0.1 mm: half a
thin line's width, what the eye resolves at reading distance. Sample *i* is drawn with the seed
``seed + i``, without the step log (readings only).

**A spoilt drawing** (:data:`SPOILT`): a noisy re-drawing that cannot be finished. It is
counted, not averaged.

**The report**: per result, the exact graphical value (drafted with σ = 0) minus the analytic
one, and over the noisy drawings the mean, the standard deviation and the central 95 %
interval; for a paper's own example, the paper's graphical value as a z-score in that spread.
:func:`budget` splits each result's variance by step (noise in one step at a time);
:func:`target` finds the smallest ISO 5455 scale, and the smallest ISO sheet that holds the
drawing at it, at which the 95 % half-widths meet given targets; :func:`conditioning` says, in
one line, when a configuration's drawing is ill-conditioned at its plate scale.

A construction may bring its own check (:attr:`Construction.check`, e.g. one that also compares
with a paper's printed values); the generic one compares :attr:`Construction.results`, or,
without an analytic solution, the readings of the drawing at the plate's scale with those of the
same drawing at twice that scale (a consistency check: the readings are measurements, not
numbers carried along).
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from constructions.protocol import Construction, flat
from drafting.errors import GeometryError, UserError
from drafting.instruments import CAREFUL_SIGMA_MM, EXACT, PROTRACTOR_RADIUS_MM, Pencil, angle_sigma
from drafting.monge import MongeFrame
from drafting.sheet import PREFERRED, SIZES, Scale, Sheet, parse_scale
from drafting.spread import summary

__all__ = [
    "CAREFUL_SIGMA_MM",
    "MAX_SAMPLES",
    "PROTRACTOR_RADIUS_MM",
    "SPOILT",
    "Budget",
    "Report",
    "Spread",
    "Study",
    "Target",
    "budget",
    "check",
    "conditioning",
    "monte_carlo",
    "pencil_report",
    "sigma_deg",
    "study_of",
    "target",
]

#: the most Monte Carlo samples a check draws (1000 take about half a second)
MAX_SAMPLES = 100_000
SPOILT = (
    "spoilt: a noisy re-drawing that cannot be finished — two elements that must meet no longer do "
    "(a circle misses a line, two lines run parallel, an arc no longer cuts its line) or a result "
    "changes kind (an ellipse becomes a hyperbola)"
)
#: samples of the ill-conditioning test (:func:`conditioning`)
CONDITION_SAMPLES = 200
Progress = Callable[[int, int], None]


def sigma_deg(sigma_mm: float) -> float:
    """The protractor's σ for a pencil of σ mm: read on a 50 mm radius."""
    return angle_sigma(sigma_mm)


def scale_text(frame: MongeFrame) -> str:
    return f"1:{frame.scale:g}" if frame.scale >= 1 else f"{1 / frame.scale:g}:1"


class StderrProgress:
    """Progress of a long Monte Carlo on stderr: nothing during the first second, then the count
    of samples drawn, on one line."""

    def __init__(self, what: str = "pencil Monte Carlo", after_s: float = 1.0) -> None:
        self.what, self.after_s, self.t0, self.shown = what, after_s, time.perf_counter(), False

    def __call__(self, done: int, total: int) -> None:
        if time.perf_counter() - self.t0 < self.after_s:
            return
        end = "\n" if done == total else ""
        print(f"\r{self.what}: {done}/{total} samples", end=end, file=sys.stderr, flush=True)
        self.shown = done < total


@dataclass(frozen=True, slots=True)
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


@dataclass(frozen=True)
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


def study_of(c: Construction, values: Mapping[str, Any]) -> Study:
    """The generic study of a construction: its :attr:`Construction.results` (or every reading),
    against its analytic solution if it has one."""
    if c.draft is None:
        raise TypeError(f"construction {c.name} has no graphical path")
    keys = [r.key for r in c.results]
    steps, result = c.run(values, c.frame(values, Scale(1.0, "1:1")))
    got = flat(result)
    keys = [k for k in keys if k in got] if keys else list(got)
    analytic = None
    if c.solve is not None:
        an = flat(c.solve(values))
        analytic = {k: an[k] for k in keys if k in an}

    def draw(frame: MongeFrame, pencil: Pencil) -> dict[str, float]:
        return flat(c.run(values, frame, pencil)[1])

    return Study(
        c.name,
        values,
        draw,
        lambda scale: c.frame(values, scale),
        tuple(keys),
        {r.key: r.unit for r in c.results},
        analytic,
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


# ----------------------------------------------------------------------------------------------
# the teacher's numbers


def pencil_report(
    study: Study,
    sigma_mm: float,
    samples: int,
    seed: int,
    frame: MongeFrame,
    *,
    progress: Progress | None = None,
) -> dict[str, Any]:
    """The Monte Carlo at ``frame``'s scale, as the check reports it (JSON-ready): the header
    (parameters, scale, σ, σ_angle, samples, units), and per result the exact graphical value,
    exact − analytic, mean, std, the 95 % interval and its half-width, and — for a paper's
    example — the paper's graphical value and its z-score, (paper − mean) / std."""
    exact = {k: v for k, v in study.draw(frame, EXACT).items() if k in study.keys}
    spread = study.spread(sigma_mm, samples, seed, frame, progress=progress)
    stats: dict[str, Any] = {}
    for k in study.keys:
        xs = spread.runs.get(k)
        if not xs:
            continue
        entry: dict[str, Any] = summary(xs)
        lo, hi = entry["ci95"]
        entry["half95"] = (hi - lo) / 2
        entry["unit"] = study.units.get(k, "")
        if k in exact:
            entry["exact"] = exact[k]
        if study.analytic and k in study.analytic:
            entry["analytic"] = study.analytic[k]
            if k in exact:
                entry["exact_minus_analytic"] = exact[k] - study.analytic[k]
        if study.paper and k in study.paper:
            p = study.paper[k]
            entry["paper_graphical"] = p
            entry["paper_z"] = (p - entry["mean"]) / entry["std"] if entry["std"] > 0 else None
        stats[k] = entry
    return {
        "construction": study.construction,
        "params": {k: list(v) if isinstance(v, tuple) else v for k, v in study.params.items()},
        "sigma_mm": sigma_mm,
        "sigma_deg": sigma_deg(sigma_mm),
        "samples": samples,
        "failed": spread.failed,
        "spoilt": SPOILT,
        "seed": seed,
        "scale": scale_text(frame),
        "units": {k: study.units.get(k, "") for k in study.keys},
        "stats": stats,
    }


def _f(v: float | None, w: int, d: int = 4) -> str:
    return f"{'–':>{w}}" if v is None else f"{v:>{w}.{d}f}"


def pencil_lines(p: Mapping[str, Any], kw: int = 10) -> list[str]:
    """The Monte Carlo's text: a header, then one row per result."""
    params = ", ".join(f"{k} = {_show(v)}" for k, v in p.get("params", {}).items())
    units = sorted({u or "model units" for u in p.get("units", {}).values()} - {"deg"})
    lines = [
        f"pencil Monte Carlo: {p['samples']} noisy drawings at {p['scale']}, σ = {p['sigma_mm']:g} mm, "
        f"σ_angle = {p['sigma_deg']:.3f}°, seed {p['seed']}",
    ]
    if params:
        lines.append(f"  parameters: {params}")
    lines.append(f"  units: lengths in {', '.join(units) or 'model units'}, angles in degrees")
    lines.append(f"  {p['failed']} spoilt ({SPOILT.partition(': ')[2]})")
    has_paper = any("paper_z" in st for st in p["stats"].values())
    head = f"{'':<{kw}}{'exact−an':>10}{'mean':>12}{'std':>10}{'95% from':>12}{'to':>11}{'±':>9}"
    lines.append(head + (f"{'paper gr.':>11}{'z':>7}" if has_paper else ""))
    for k, st in p["stats"].items():
        lo, hi = st["ci95"]
        d = st.get("exact_minus_analytic")
        row = (
            f"{k:<{kw}}{'–' if d is None else f'{d:.1e}':>10}{_f(st['mean'], 12)}{_f(st['std'], 10)}"
            f"{_f(lo, 12)}{_f(hi, 11)}{_f(st['half95'], 9)}"
        )
        if has_paper:
            z = st.get("paper_z")
            row += f"{_f(st.get('paper_graphical'), 11, 3)}{_f(z, 7, 1)}"
        lines.append(row)
    if has_paper:
        lines.append("  z: the paper's graphical value in the spread of careful drawings, (paper − mean)/std")
    return lines


def _show(v: Any) -> str:
    if isinstance(v, (list, tuple)):
        return ",".join(_show(x) for x in v)
    return f"{v:g}" if isinstance(v, float) else str(v)


# ----------------------------------------------------------------------------------------------
# the error budget


@dataclass(frozen=True, slots=True)
class Budget:
    """Each step's share of each result's variance: the variance with noise in that step only,
    over the sum of those variances; ``total`` the variance with noise everywhere (the shares
    add up to it when the steps' errors are independent and small)."""

    construction: str
    scale: str
    sigma_mm: float
    samples: int
    steps: tuple[int, ...]
    variance: dict[str, dict[int, float]]
    total: dict[str, float]

    def share(self, key: str, step: int) -> float:
        s = sum(self.variance[key].values())
        return self.variance[key][step] / s if s > 0 else 0.0

    def main_step(self, key: str) -> int:
        return max(self.steps, key=lambda n: self.variance[key][n])

    def as_json(self) -> dict[str, Any]:
        return {
            "construction": self.construction,
            "scale": self.scale,
            "sigma_mm": self.sigma_mm,
            "samples": self.samples,
            "share": {k: {str(n): self.share(k, n) for n in self.steps} for k in self.variance},
            "variance": {k: {str(n): v for n, v in by.items()} for k, by in self.variance.items()},
            "total_variance": self.total,
        }

    def table(self) -> str:
        kw = max([8, *(len(k) + 2 for k in self.variance)])
        lines = [
            f"error budget of {self.construction} at {self.scale}: each step's share of each result's "
            f"variance (σ = {self.sigma_mm:g} mm in that step only, {self.samples} drawings per step)",
            f"{'':<{kw}}" + "".join(f"{'step ' + str(n):>9}" for n in self.steps) + f"{'Σ/total':>9}",
        ]
        for k, by in self.variance.items():
            parts = sum(by.values())
            ratio = parts / self.total[k] if self.total.get(k) else float("nan")
            row = "".join(f"{100 * self.share(k, n):>8.1f}%" for n in self.steps)
            lines.append(f"{k:<{kw}}{row}{ratio:>9.2f}")
        lines.append("  main source: " + "; ".join(f"{k}: step {self.main_step(k)}" for k in self.variance))
        return "\n".join(lines)


def budget(
    study: Study,
    sigma_mm: float = CAREFUL_SIGMA_MM,
    samples: int = 1000,
    seed: int = 0,
    frame: MongeFrame | None = None,
    *,
    progress: Progress | None = None,
) -> Budget:
    """The error budget at ``frame``'s scale (the plate's by default): the Monte Carlo with noise
    in one step at a time, and once in all of them."""
    at = frame if frame is not None else study.frame_at(None)
    variance: dict[str, dict[int, float]] = {k: {} for k in study.keys}
    for n in study.steps:
        spread = study.spread(sigma_mm, samples, seed, at, steps=frozenset({n}), progress=progress)
        for k in study.keys:
            xs = spread.runs.get(k, [])
            variance[k][n] = _var(xs)
    everywhere = study.spread(sigma_mm, samples, seed, at, progress=progress)
    total = {k: _var(everywhere.runs.get(k, [])) for k in study.keys}
    variance = {k: v for k, v in variance.items() if v}
    return Budget(study.construction, scale_text(at), sigma_mm, samples, study.steps, variance, total)


def _var(xs: Sequence[float]) -> float:
    n = len(xs)
    if n < 2:
        return 0.0
    m = sum(xs) / n
    return sum((x - m) ** 2 for x in xs) / (n - 1)


# ----------------------------------------------------------------------------------------------
# the scale a target needs


@dataclass(frozen=True, slots=True)
class Target:
    """The smallest ISO 5455 scale at which every 95 % half-width meets its target, and the
    smallest ISO sheet that holds the drawing at that scale (``None``: none up to A0)."""

    construction: str
    targets: dict[str, float]
    sigma_mm: float
    samples: int
    scale: str | None
    sheet: str | None
    half95: dict[str, float]
    tried: list[tuple[str, dict[str, float]]]
    units: dict[str, str]
    labels: dict[str, str] = field(default_factory=dict)

    def as_json(self) -> dict[str, Any]:
        return {
            "construction": self.construction,
            "targets": self.targets,
            "sigma_mm": self.sigma_mm,
            "samples": self.samples,
            "scale": self.scale,
            "sheet": self.sheet,
            "half95": self.half95,
            "tried": [{"scale": s, "half95": h} for s, h in self.tried],
        }

    def table(self) -> str:
        name = self.labels.get
        want = ", ".join(
            f"{name(k, k)} ± {v:g}{_unit(self.units.get(k, ''))}" for k, v in self.targets.items()
        )
        lines = [
            f"target of {self.construction}: 95 % half-widths {want} with a pencil of σ = {self.sigma_mm:g} mm "
            f"({self.samples} drawings per scale)"
        ]
        for s, h in self.tried:
            cells = ", ".join(f"{name(k, k)} ± {v:.4g}{_unit(self.units.get(k, ''))}" for k, v in h.items())
            lines.append(f"  {s:>8}: {cells}")
        if self.scale is None:
            lines.append("  no ISO 5455 scale meets the targets on a sheet up to A0")
        elif self.sheet is None:
            lines.append(
                f"  the targets need {self.scale}, and the drawing at {self.scale} fits no sheet up to A0"
            )
        else:
            lines.append(f"  smallest scale: {self.scale}, on {self.sheet}")
        return "\n".join(lines)


def _unit(u: str) -> str:
    return "°" if u == "deg" else (f" {u}" if u else "")


def parse_targets(text: str, study: Study) -> dict[str, float]:
    """``"c=0.05,theta=0.25"`` → ``{"c": 0.05, "theta_deg": 0.25}``: a name is a result key, the
    key without ``_deg``, with ``_`` for ``.`` (``P1_X``), or its label; :class:`UserError` for an
    unknown name or a half-width that is not a finite number > 0."""
    names: dict[str, str] = {}
    for k in study.keys:
        for alias in (k, k.removesuffix("_deg"), k.replace(".", "_"), study.labels.get(k, k)):
            names.setdefault(alias, k)
    out: dict[str, float] = {}
    for item in filter(None, (t.strip() for t in text.split(","))):
        name, sep, value = item.partition("=")
        key = names.get(name.strip())
        if not sep or key is None:
            raise UserError(f"target {item!r}: give NAME=HALF_WIDTH, NAME one of {', '.join(study.keys)}")
        try:
            v = float(value)
        except ValueError:
            raise UserError(f"target {item!r}: {value.strip()!r} is not a number") from None
        if not (v > 0 and math.isfinite(v)):
            raise UserError(f"target {item!r}: a half-width must be a finite number > 0")
        out[key] = v
    if not out:
        raise UserError(f"no targets in {text!r}: give e.g. {study.keys[0]}=0.05")
    return out


SHEETS = tuple(s for s in ("A4", "A3", "A2", "A1", "A0") if s in SIZES)


def target(
    study: Study,
    targets: Mapping[str, float],
    sigma_mm: float = CAREFUL_SIGMA_MM,
    samples: int = 400,
    seed: int = 0,
    *,
    progress: Progress | None = None,
) -> Target:
    """The smallest ISO 5455 scale (the smallest drawing) at which every result's 95 % half-width
    is within its target, and the smallest ISO sheet (A4 … A0, either orientation) that holds the
    drawing at that scale. Starting at the plate's scale, the search goes to smaller drawings while
    the targets are met and to larger ones until they are, or the drawing no longer fits A0."""
    bad = [k for k in targets if k not in study.keys]
    if bad:
        raise UserError(f"targets {', '.join(bad)}: no such result; choose among {', '.join(study.keys)}")
    order = sorted(PREFERRED, key=lambda t: -t[0])  # smallest drawing first
    start = study.frame_at(None).scale
    i = min(range(len(order)), key=lambda j: abs(math.log(order[j][0] / start)))
    tried: dict[int, dict[str, float]] = {}

    def half(j: int) -> dict[str, float]:
        if j not in tried:
            scale = Scale(*order[j])
            spread = study.spread(sigma_mm, samples, seed, study.frame_at(scale), progress=progress)
            out = {}
            for k in targets:
                xs = sorted(spread.runs.get(k, []))
                st = summary(xs) if xs else {"ci95": [math.inf, -math.inf]}
                lo, hi = st["ci95"]  # type: ignore[misc]
                out[k] = (hi - lo) / 2
            tried[j] = out
        return tried[j]

    def meets(j: int) -> bool:
        return all(half(j)[k] <= t for k, t in targets.items())

    def sheet(j: int) -> str | None:
        if study.fits is None:
            return None
        scale = Scale(*order[j])
        for size in SHEETS:
            for orientation in ("landscape", "portrait"):
                if study.fits(scale, Sheet(size, orientation)):
                    return f"{size} {orientation}"
        return None

    found: int | None = None
    if meets(i):
        found = i
        while found > 0 and meets(found - 1):
            found -= 1
    else:
        j = i + 1
        while j < len(order):
            if sheet(j) is None and study.fits is not None:  # larger still will not fit either
                break
            if meets(j):
                found = j
                break
            j += 1
    scale_name = order[found][1] if found is not None else None
    on = sheet(found) if found is not None else None
    if found is not None and on is None and study.fits is not None:
        scale_name = None  # meets the targets only on a sheet larger than A0
    rows = [(order[j][1], tried[j]) for j in sorted(tried)]
    return Target(
        study.construction,
        dict(targets),
        sigma_mm,
        samples,
        scale_name,
        on,
        tried[found] if found is not None else {},
        rows,
        {k: study.units.get(k, "") for k in targets},
        {k: study.labels.get(k, k) for k in targets},
    )


# ----------------------------------------------------------------------------------------------
# ill-conditioned configurations


def conditioning(
    study: Study,
    sigma_mm: float = CAREFUL_SIGMA_MM,
    samples: int = CONDITION_SAMPLES,
    seed: int = 0,
    frame: MongeFrame | None = None,
) -> str | None:
    """One line when the drawing at ``frame``'s scale (default: the plate's) is ill-conditioned:
    a careful pencil spreads a result beyond its limit (:attr:`Study.limits`), or spoils more than
    a tenth of the drawings; ``None`` otherwise. The line states the spread a careful pencil gives."""
    frame = frame if frame is not None else study.frame_at(None)
    exact = study.draw(frame, EXACT)
    try:
        spread = study.spread(sigma_mm, samples, seed, frame)
    except UserError:
        return (
            f"warning: {study.construction} cannot be drawn at {scale_text(frame)} by a careful pencil "
            f"(σ = {sigma_mm:g} mm): every one of {samples} drawings was spoilt"
        )
    bad = []
    for k, (kind, limit) in study.limits.items():
        xs = spread.runs.get(k)
        if not xs or k not in exact:
            continue
        lo, hi = summary(xs)["ci95"]  # type: ignore[misc]
        h = (hi - lo) / 2
        if (h > limit * abs(exact[k])) if kind == "rel" else (h > limit):
            bad.append(
                f"{study.labels.get(k, k)} = {exact[k]:.4g} ± {h:.2g}{study.unit(k) if study.unit(k) == '°' else ''}"
            )
    spoilt = spread.failed / samples
    if not bad and spoilt <= 0.1:
        return None
    what = ", ".join(bad) if bad else "its results"
    extra = f"; {study.context}" if study.context else ""
    lost = f", {100 * spoilt:.0f} % of the drawings spoilt" if spoilt > 0.1 else ""
    return (
        f"warning: {study.construction} is ill-conditioned at {scale_text(frame)}: a careful pencil "
        f"(σ = {sigma_mm:g} mm) gives {what} (95 %){lost}{extra}"
    )


# ----------------------------------------------------------------------------------------------
# the generic check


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
        st = Study(
            c.name,
            values,
            lambda f, p: read(f, p),
            lambda s: frame if s is None else c.frame(values, s),
            tuple(graphical),
            {r.key: r.unit for r in c.results},
            analytic,
        )
        mc = pencil_report(st, pencil, samples, seed, frame)
    return Report(c.name, analytic, graphical, reference, ref_name, scale_text(frame), mc)


def study(c: Construction, values: Mapping[str, Any]) -> Study:
    """The construction's study for :func:`budget`, :func:`target` and :func:`conditioning`: its
    check module's (``study(values)`` next to its ``check``), or the generic one."""
    ref = getattr(c.check, "__doc__", "") or ""
    module = ref.partition(":")[0] if " (imported on first call)" in ref else ""
    if module:
        import importlib

        own = getattr(importlib.import_module(module), "study", None)
        if own is not None:
            return own(values)
    return study_of(c, values)
