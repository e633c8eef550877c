"""What the pencil Monte Carlo (:mod:`constructions.montecarlo`) tells a teacher of a drawing:
:func:`budget` splits each result's variance by step (noise in one step at a time);
:func:`target` finds the smallest ISO 5455 scale, and the smallest ISO sheet that holds the
drawing at it, at which the 95 % half-widths meet given targets; :func:`conditioning` says, in
one line, when a configuration's drawing is ill-conditioned at its plate scale.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from constructions.montecarlo import Progress, Study, scale_text
from drafting.core.errors import UserError
from drafting.core.record import field, record
from drafting.core.spread import summary
from drafting.dg.monge import MongeFrame
from drafting.sheet import PREFERRED, SIZES, Scale, Sheet
from drafting.tools.instruments import CAREFUL_SIGMA_MM, READINGS

__all__ = [
    "CONDITION_SAMPLES",
    "SHEETS",
    "Budget",
    "Target",
    "budget",
    "conditioning",
    "parse_targets",
    "target",
]

#: samples of the ill-conditioning test (:func:`conditioning`)
CONDITION_SAMPLES = 200


# ----------------------------------------------------------------------------------------------
# the error budget


@record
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


@record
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
    exact = study.draw(frame, READINGS)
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
