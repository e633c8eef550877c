"""``monge check hashish-shebl``: the graphical solution, read on the sheet, against the analytic
one and the paper's printed values; a pencil Monte Carlo of the drawing, its error budget by
step, the scale a target precision needs, and a warning for ill-conditioned configurations.

This module compares the two paths, so it imports both; the graphical path itself
(:mod:`constructions.hashish_shebl.construction`) never imports the analytic one.

The pencil model is the kernel's (:mod:`drafting.tools.instruments`, :mod:`constructions.checking`):
every hand movement is noisy, σ mm for points and lengths, σ_angle = σ / 50 mm in radians for
directions and angles. For the paper's own example the paper's graphical values (§3.3) are
placed in the spread of careful drawings as z-scores.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from constructions.checking import Budget, Study, conditioning, pencil_lines, pencil_report
from constructions.checking import budget as error_budget
from constructions.guard import drawing
from constructions.hashish_shebl import construction
from constructions.hashish_shebl.paper import PAPER, is_example
from constructions.hashish_shebl.params import NAME, SPECS
from drafting.core.errors import UserError
from drafting.core.record import record
from drafting.dg.monge import MongeFrame
from drafting.sheet import Scale, Sheet, parse_scale
from drafting.tools.instruments import CAREFUL_SIGMA_MM, EXACT, Pencil
from drafting.tools.steps import protocol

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

    return HASHISH_SHEBL.frame(dict(values or {s.key: s.default for s in SPECS}), parse_scale(scale_text))


def graphical(values: Mapping[str, Any], scale_text: str = "1:1", pencil: Pencil = EXACT) -> dict[str, Any]:
    """The nine steps drafted at ``scale_text``; the results read on the sheet."""
    return _draw(values, frame_for(scale_text, values), pencil)


def _draw(values: Mapping[str, Any], frame: MongeFrame, pencil: Pencil = EXACT) -> dict[str, Any]:
    """The nine steps drafted on ``frame`` with the analytic solution out of reach (the guard)."""
    given = construction.Given.from_values(dict(values))
    with drawing(NAME):
        return construction.solve(given, frame, pencil)[1]


#: the results whose spread tells that a configuration is ill-conditioned: c (relative) and θ
CONDITION_LIMITS = {"c": ("rel", 0.2), "theta_deg": ("abs", 20.0)}
LABELS = {"c": "c", "P1.X": "X_P₁", "P1.Y": "Y_P₁", "P1.Z": "Z_P₁", "x1": "x₁", "y1": "y₁", "theta_deg": "θ"}


@record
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
            lines += ["", *pencil_lines(self.pencil)]
        return "\n".join(lines)


def study(values: Mapping[str, Any], *, with_analytic: bool = True) -> Study:
    """The Monte Carlo's view of the nine steps for ``values``: the flat results, the analytic
    values (unless ``with_analytic`` is false: a plate's conditioning note needs none, and a plate
    is built without the analytic module), the paper's graphical ones (its example only), the
    limits of a well-conditioned drawing and, for the warning, the angle α between the camera
    axis and OP, read as c = r cot α from the drawing's c and the given r = √(x² + y²)."""
    import math

    from constructions.hashish_shebl import HASHISH_SHEBL

    vals = dict(values)
    exact = _draw(vals, HASHISH_SHEBL.frame(vals, None))
    an = None
    if with_analytic:
        from constructions.hashish_shebl import solver

        an = _flat(_pick(solver.solve(vals)))
    paper = PAPER if is_example(vals) else None
    alpha = math.degrees(math.atan2(math.hypot(*vals["xy"]), exact["c"]))

    def draw(frame: MongeFrame, pencil: Pencil) -> dict[str, float]:
        return _flat(_draw(vals, frame, pencil))

    def fits(scale: Scale, sheet: Sheet) -> bool:
        try:
            HASHISH_SHEBL.place(vals, sheet, scale)
        except UserError:
            return False
        return True

    keys = tuple(_flat(exact))
    return Study(
        HASHISH_SHEBL.name,
        vals,
        draw,
        lambda scale: HASHISH_SHEBL.frame(vals, scale),
        keys,
        {k: "deg" if k == "theta_deg" else "" for k in keys},
        an,
        _flat(_pick(paper["graphical"])) if paper else None,
        steps=tuple(range(1, 10)),
        fits=fits,
        limits=CONDITION_LIMITS,
        context=f"α = {alpha:.1f}° between the camera axis and OP (c = r·cot α)",
        labels=LABELS,
    )


def check(
    values: Mapping[str, Any],
    *,
    pencil: float | None = None,
    samples: int = 1000,
    seed: int = 0,
    scale: str | None = None,
) -> Report:
    """Analytic, graphical (exact drafting) and paper values; with ``pencil``, the Monte Carlo."""
    from constructions.hashish_shebl import solver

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
    paper: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """Re-draw the construction ``samples`` times with the pencil: the teacher's statistics of
    each result (:func:`constructions.checking.pencil_report`)."""
    st = study(values)
    return pencil_report(st, sigma_mm, samples, seed, frame_for(scale_text, values))


def budget(
    values: Mapping[str, Any],
    sigma_mm: float = CAREFUL_SIGMA_MM,
    samples: int = 1000,
    seed: int = 0,
    scale_text: str = "auto",
) -> Budget:
    """Each of the nine steps' share of each result's variance (:func:`constructions.checking.budget`)."""
    return error_budget(study(values), sigma_mm, samples, seed, frame_for(scale_text, values))


def warning(values: Mapping[str, Any], frame: MongeFrame | None = None) -> str | None:
    """One line when the drawing at its plate scale (or ``frame``'s) is ill-conditioned for a
    careful pencil (c spread beyond 20 % or θ beyond 20°, 95 %, or a tenth of the drawings
    spoilt), else ``None``: for the CLI's stderr and the plate's note."""
    return conditioning(study(values), frame=frame)


def protocol_text(values: Mapping[str, Any]) -> str:
    """``monge protocol hashish-shebl``: the protocol of the nine steps as the plate draws them."""
    from constructions.hashish_shebl import HASHISH_SHEBL

    return protocol(HASHISH_SHEBL.place(dict(values)).steps)
