"""``monge check hashish-shebl``: the graphical solution, read on the sheet, against the analytic
one and the paper's printed values; and a pencil Monte Carlo of the drawing.

This module compares the two paths, so it imports both; the graphical path itself
(:mod:`constructions.hashish_shebl.construction`) never imports the analytic one.

The pencil model (``--pencil σ``): every point the draughtsman marks is displaced by a Gaussian
of σ mm in x and y, every length read or transferred by σ mm, and every angle laid off or read
by σ_deg = σ / 50 mm in radians (a protractor of 50 mm radius read to the same σ). Samples are
drawn with seeds ``seed, seed + 1, …``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from constructions.hashish_shebl import construction, solver
from drafting.instruments import EXACT, Pencil
from drafting.monge import MongeFrame
from drafting.sheet import parse_scale
from drafting.spread import summary
from drafting.steps import protocol

KEYS = ("c", "P1", "x1", "y1", "theta_deg")
#: the ratio printed under the paper's Fig. 5
PAPER_SCALE = "1:3.852"


def _flat(d: Mapping[str, Any]) -> dict[str, float]:
    """{"c": …, "P1": [X, Y, Z], …} → {"c": …, "P1.X": …, "P1.Y": …, "P1.Z": …, …}."""
    out: dict[str, float] = {}
    for k in KEYS:
        v = d[k]
        if isinstance(v, (list, tuple)):
            for axis, x in zip("XYZ", v, strict=True):
                out[f"{k}.{axis}"] = float(x)
        else:
            out[k] = float(v)
    return out


def _pick(d: Mapping[str, Any]) -> dict[str, Any]:
    return {k: d[k] for k in KEYS}


def frame_for(scale_text: str, values: Mapping[str, Any] | None = None) -> MongeFrame:
    """A frame at ``scale_text``; ``auto`` is the plate's (the construction's layout)."""
    from constructions.hashish_shebl import HASHISH_SHEBL

    return HASHISH_SHEBL.frame(dict(values or solver.DEFAULTS), parse_scale(scale_text))


def graphical(values: Mapping[str, Any], scale_text: str = "1:1", pencil: Pencil = EXACT) -> dict[str, Any]:
    """The nine steps drafted at ``scale_text``; the results read on the sheet."""
    given = construction.Given.from_values(dict(values))
    return construction.solve(given, frame_for(scale_text, values), pencil)[1]


@dataclass(frozen=True, slots=True)
class Report:
    analytic: dict[str, Any]
    graphical: dict[str, Any]
    paper: dict[str, Any] | None
    pencil: dict[str, Any] | None

    def as_json(self) -> dict[str, Any]:
        return {
            "analytic": self.analytic,
            "graphical": self.graphical,
            "paper": self.paper,
            "pencil": self.pencil,
        }

    def table(self) -> str:
        an, gr = _flat(self.analytic), _flat(self.graphical)
        pa = _flat(self.paper) if self.paper else None
        pg = _flat(self.paper["graphical"]) if self.paper else None
        head = f"{'':<10}{'analytic':>14}{'graphical':>14}{'gr − an':>11}"
        if pa and pg:
            head += f"{'paper an.':>11}{'paper gr.':>11}{'pap.gr − an':>13}"
        lines = [head]
        for k in an:
            row = f"{k:<10}{an[k]:>14.6f}{gr[k]:>14.6f}{gr[k] - an[k]:>11.1e}"
            if pa and pg:
                row += f"{pa[k]:>11.3f}{pg[k]:>11.3f}{pg[k] - an[k]:>13.3f}"
            lines.append(row)
        if self.pencil:
            p = self.pencil
            lines.append("")
            lines.append(
                f"pencil Monte Carlo: σ = {p['sigma_mm']} mm, σ_angle = {p['sigma_deg']:.3f}°, "
                f"{p['samples']} samples ({p['failed']} spoilt), seed {p['seed']}, scale {p['scale']}"
            )
            lines.append(f"{'':<10}{'mean':>12}{'std':>10}{'95% from':>12}{'to':>10}  paper gr. inside")
            for k, st in p["stats"].items():
                inside = st.get("paper_graphical_inside")
                mark = "–" if inside is None else ("yes" if inside else "no")
                lo, hi = st["ci95"]
                lines.append(f"{k:<10}{st['mean']:>12.4f}{st['std']:>10.4f}{lo:>12.4f}{hi:>10.4f}  {mark}")
        return "\n".join(lines)


def check(
    values: Mapping[str, Any],
    *,
    pencil: float | None = None,
    samples: int = 1000,
    seed: int = 0,
    scale: str | None = None,
) -> Report:
    """Analytic, graphical (exact drafting) and paper values; with ``pencil``, the Monte Carlo."""
    an = solver.solve(dict(values))
    paper = an.get("paper")
    paper_out = None
    if paper:
        paper_out = {**_pick(paper["analytical"]), "graphical": _pick(paper["graphical"])}
    scale_text = scale or "auto"
    gr = graphical(values, scale_text)
    mc = None
    if pencil is not None and pencil > 0:
        mc = monte_carlo(values, pencil, samples, seed, scale_text, paper_out)
    return Report(_pick(an), _pick(gr), paper_out, mc)


def monte_carlo(
    values: Mapping[str, Any],
    sigma_mm: float,
    samples: int,
    seed: int,
    scale_text: str,
    paper: Mapping[str, Any] | None,
) -> dict[str, Any]:
    """Re-draw the construction ``samples`` times with the pencil; statistics of each result."""
    from constructions.checking import monte_carlo as draw_many
    from constructions.checking import scale_text as ratio
    from constructions.checking import sigma_deg

    given = construction.Given.from_values(dict(values))
    frame = frame_for(scale_text, values)
    spread = draw_many(lambda p: _flat(construction.solve(given, frame, p)[1]), sigma_mm, samples, seed)
    runs, failed = spread.runs, spread.failed
    ref = _flat(paper["graphical"]) if paper else {}
    stats: dict[str, Any] = {}
    for k, xs in runs.items():
        entry: dict[str, Any] = summary(xs)
        lo, hi = entry["ci95"]
        if k in ref:
            entry["paper_graphical"] = ref[k]
            entry["paper_graphical_inside"] = lo <= ref[k] <= hi
        stats[k] = entry
    return {
        "sigma_mm": sigma_mm,
        "sigma_deg": sigma_deg(sigma_mm),
        "samples": samples,
        "failed": failed,
        "seed": seed,
        "scale": ratio(frame),
        "stats": stats,
    }


def protocol_text(values: Mapping[str, Any]) -> str:
    """``monge protocol hashish-shebl``: the protocol of the nine steps as the plate draws them."""
    from constructions.hashish_shebl import HASHISH_SHEBL

    return protocol(HASHISH_SHEBL.place(dict(values)).steps)
