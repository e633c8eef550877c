"""``monge check``: the graphical results, read on the sheet, against the analytic solution, and
the pencil Monte Carlo's report for a teacher.

The Monte Carlo itself and the :class:`Study` it draws are in :mod:`constructions.montecarlo`;
the error budget, the target scale and the conditioning warning in :mod:`constructions.budget`.
Every public name of both is importable from here too.

**The report**: per result, the exact graphical value (drafted with σ = 0) minus the analytic
one, and over the noisy drawings the mean, the standard deviation and the central 95 %
interval; for a paper's own example, the paper's graphical value as a z-score in that spread.

A construction may bring its own check (:attr:`Construction.check`, e.g. one that also compares
with a paper's printed values); the generic one compares :attr:`Construction.results`, or,
without an analytic solution, the readings of the drawing at the plate's scale with those of the
same drawing at twice that scale (a consistency check: the readings are measurements, not
numbers carried along).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.budget import (
    CONDITION_SAMPLES,
    SHEETS,
    Budget,
    Target,
    budget,
    conditioning,
    parse_targets,
    target,
)
from constructions.montecarlo import (
    MAX_SAMPLES,
    SPOILT,
    Progress,
    Spread,
    StderrProgress,
    Study,
    monte_carlo,
    scale_text,
    sigma_deg,
    study_of,
)
from constructions.protocol import Construction, flat
from drafting.core.errors import UserError as UserError  # re-exported: callers catch checking.UserError
from drafting.core.record import record
from drafting.core.spread import summary
from drafting.dg.monge import MongeFrame
from drafting.sheet import parse_scale
from drafting.tools.instruments import CAREFUL_SIGMA_MM, EXACT, PROTRACTOR_RADIUS_MM, Pencil

__all__ = [
    "CAREFUL_SIGMA_MM",
    "CONDITION_SAMPLES",
    "MAX_SAMPLES",
    "PROTRACTOR_RADIUS_MM",
    "SHEETS",
    "SPOILT",
    "Budget",
    "Progress",
    "Report",
    "Spread",
    "StderrProgress",
    "Study",
    "Target",
    "budget",
    "check",
    "conditioning",
    "monte_carlo",
    "parse_targets",
    "pencil_lines",
    "pencil_report",
    "scale_text",
    "sigma_deg",
    "stats",
    "study",
    "study_of",
    "target",
]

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
# the generic check


@record
class Report:
    """The generic check's report (see the module docstring)."""

    construction: str
    analytic: dict[str, float] | None  #: None: no analytic solution (consistency check)
    graphical: dict[str, float]
    reference: dict[str, float]  #: analytic values, or the readings at twice the scale
    reference_name: str
    scale: str
    pencil: dict[str, Any] | None
    #: result keys that only ``draft`` reads, and that only ``solve`` returns (not compared)
    draft_only: tuple[str, ...] = ()
    solve_only: tuple[str, ...] = ()

    def disagreements(self) -> list[str]:
        """Keys whose exact graphical value differs from the reference by more than
        :func:`agree_tolerance`; with an analytic solution only (the 2× scale check is a
        consistency report)."""
        if self.analytic is None:
            return []
        return [
            k
            for k in self.reference
            if k in self.graphical
            and not abs(self.graphical[k] - self.reference[k]) <= agree_tolerance(self.reference[k])
        ]

    def verdict(self) -> list[str]:
        """The lines after the table: DISAGREE per key beyond tolerance, the keys not shared."""
        out = [
            f"DISAGREE {k}: graphical {self.graphical[k]:.6f}, analytic {self.reference[k]:.6f}, "
            f"difference {self.graphical[k] - self.reference[k]:.3g} beyond ±{agree_tolerance(self.reference[k]):.1g}"
            for k in self.disagreements()
        ]
        if self.draft_only:
            out.append(f"not compared: draft reads {', '.join(self.draft_only)}, which solve does not return")
        if self.solve_only:
            out.append(f"not compared: solve returns {', '.join(self.solve_only)}, which draft does not read")
        return out

    def as_json(self) -> dict[str, Any]:
        return {
            "disagree": self.disagreements(),
            "draft_only": list(self.draft_only),
            "solve_only": list(self.solve_only),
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
        lines += self.verdict()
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
    draft_only: tuple[str, ...] = ()
    solve_only: tuple[str, ...] = ()
    if c.solve is not None:
        an = flat(c.solve(values))
        analytic: dict[str, float] | None = {k: an[k] for k in graphical if k in an}
        reference, ref_name = dict(analytic or {}), "analytic"
        drawn = flat(c.run(values, frame)[1])
        draft_only = tuple(k for k in drawn if k not in an)
        solve_only = tuple(k for k in an if k not in drawn)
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
        import sys

        # a terminal shows the command's own ticker; a log gets a line now and then
        quiet = bool(getattr(sys.stderr, "isatty", lambda: False)())
        mc = pencil_report(st, pencil, samples, seed, frame, progress=None if quiet else StderrProgress())
    return Report(
        c.name, analytic, graphical, reference, ref_name, scale_text(frame), mc, draft_only, solve_only
    )


AGREE_ABS = 1e-6  #: exact drafting agrees with the analytic solution to 1e-9; this is the check's bar


def agree_tolerance(value: float) -> float:
    """How far an exact graphical value may lie from the analytic one and still agree: 1e-6,
    relative to the value's size when that is larger than 1."""
    return AGREE_ABS * max(1.0, abs(value))


def study(c: Construction, values: Mapping[str, Any], *, with_analytic: bool = True) -> Study:
    """The construction's study for :func:`budget`, :func:`target` and :func:`conditioning`: its
    check module's (``study(values)`` next to its ``check``), or the generic one; without the
    analytic values (and without importing the analytic module) unless ``with_analytic``."""
    ref = getattr(c.check, "__doc__", "") or ""
    module = ref.partition(":")[0] if " (imported on first call)" in ref else ""
    if module:
        import importlib

        own = getattr(importlib.import_module(module), "study", None)
        if own is not None:
            return own(values, with_analytic=with_analytic)
    return study_of(c, values, with_analytic=with_analytic)
