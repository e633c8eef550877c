"""``monge solve hashish-shebl``: the orientation problem of Hashish & Shebl (1989), §3.

Given ν, φ, Z0, the terrain point P and the image coordinates (x, y) of its image (only
r = √(x² + y²) enters c, P1, x1, y1), print c, P1, (x1, y1), θ and the auxiliary points A, B.
The defaults are the paper's worked example (§3.2); for it the output also carries the values the
paper prints (``"paper"``), analytical and graphical.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from constructions.hashish_shebl import analytic
from constructions.hashish_shebl.paper import PAPER as PAPER
from constructions.hashish_shebl.paper import is_example
from constructions.hashish_shebl.params import DESCRIPTION as DESCRIPTION
from constructions.hashish_shebl.params import NAME as NAME
from constructions.hashish_shebl.params import SPECS as SPECS
from constructions.hashish_shebl.validate import check_cones as check_cones
from constructions.hashish_shebl.validate import validate as validate

DEFAULTS: dict[str, Any] = {s.key: s.default for s in SPECS}


def dms(deg: float) -> str:
    """20.0257025 → "20°01′32.5″" (degrees, minutes, seconds to a tenth)."""
    tenths = round(abs(deg) * 36000)
    d, rest = divmod(tenths, 36000)
    m, s = divmod(rest, 600)
    return f"{'-' if deg < 0 else ''}{d}°{m:02d}′{s // 10:02d}.{s % 10}″"


def _list(v: Sequence[float]) -> list[float]:
    return [float(t) for t in v]


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """The vector-geometry solution (it agrees with the closed forms to 1e-9), JSON-ready."""
    nu, phi, P, Z0, xy = values["nu"], values["phi"], values["P"], values["Z0"], values["xy"]
    sol = analytic.solve_vector(nu, phi, P, Z0, xy)
    rej = analytic.rejected_roots(nu, phi, P, Z0, xy)
    return {
        "nu": nu,
        "phi": phi,
        "P": _list(P),
        "Z0": Z0,
        "xy": _list(xy),
        "c": sol.c,
        "P1": _list(sol.P1),
        "x1": sol.x1,
        "y1": sol.y1,
        "theta_deg": sol.theta_deg,
        "theta_dms": dms(sol.theta_deg),
        "A": _list(sol.A),
        "B": _list(sol.B),
        "r": sol.r,
        "E": sol.E,
        "H": sol.H,
        "alpha_deg": sol.alpha_deg,
        "OP1": sol.OP1,
        "axis": _list(sol.axis),
        "rejected": {"c_other_axis": rej.c_other_axis, "P1_other_cylinder": _list(rej.P1_other_cylinder)},
        "paper": PAPER if is_example(values) else None,
    }


def _fmt(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, (list, tuple)):
        return "(" + ", ".join(f"{t:.5f}" for t in v) + ")"
    if isinstance(v, float):
        return f"{v:.5f}"
    return str(v)


def format_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """Columns padded to their widest cell, a rule under the header."""
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    lines = [
        "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip()
        for row in [header, *rows]
    ]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def table(result: Mapping[str, Any]) -> str:
    """The solution as an aligned table; with the paper's columns for the paper's example."""
    paper = result.get("paper")
    ana = paper["analytical"] if paper else {}
    gra = paper["graphical"] if paper else {}
    rows = [
        ("c", result["c"], ana.get("c"), gra.get("c")),
        ("P1 (X, Y, Z)", result["P1"], ana.get("P1"), gra.get("P1")),
        ("x1", result["x1"], ana.get("x1"), gra.get("x1")),
        ("y1", result["y1"], ana.get("y1"), gra.get("y1")),
        ("θ [deg]", result["theta_deg"], ana.get("theta_deg"), gra.get("theta_deg")),
        ("θ", result["theta_dms"], ana.get("theta"), gra.get("theta")),
        ("A", result["A"], None, None),
        ("B", result["B"], None, None),
        ("r", result["r"], None, None),
        ("α = ∠(OA, OP1) [deg]", result["alpha_deg"], None, None),
        ("|OP1|", result["OP1"], None, None),
    ]
    header = (
        ["quantity", "solution", "paper, analytical", "paper, graphical"]
        if paper
        else ["quantity", "solution"]
    )
    n = len(header)
    body = [[_fmt(v) for v in row[:n]] for row in rows]
    given = (
        f"ν = {result['nu']:g}°, φ = {result['phi']:g}°, P = ({', '.join(f'{v:g}' for v in result['P'])}), "
        f"Z0 = {result['Z0']:g}, (x, y) = ({result['xy'][0]:g}, {result['xy'][1]:g})"
    )
    rej = result["rejected"]
    note = (
        f"rejected roots: other axis sign gives c = {rej['c_other_axis']:.5f}; "
        f"other cylinder point P1 = {_fmt(rej['P1_other_cylinder'])}"
    )
    return f"Hashish & Shebl (1989), §3: {given}\n\n{format_table(header, body)}\n\n{note}"
