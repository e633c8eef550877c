"""Random valid, well-conditioned configurations of the Hashish & Shebl construction: for
worksheets (a variant per student) and property tests.

A configuration is drawn near the paper's example (see :func:`_candidate`) and kept when it passes
:func:`~constructions.hashish_shebl.solver.validate`, avoids the drafting's degenerate cases (P′
near the ground line or O′, a grazing cylinder cut, O′P′ nearly perpendicular to O′A′) and
drafts without error on the plate's frame.
"""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.hashish_shebl import solver
from drafting.core.errors import GeometryError, UserError

ATTEMPTS = 200


def _candidate(rng: random.Random) -> dict[str, Any]:
    """Near the paper's example (ν 60°, φ 40°, P (40, 30, 42.5), Z0 45, (x, y) (8.1, −16.4)),
    so that the drawing keeps the example's proportions and fits its sheet at 1:1."""
    nu = rng.uniform(52.0, 68.0)
    phi = rng.uniform(max(92.0 - nu, 30.0), 50.0)
    Z0 = rng.uniform(38.0, 52.0)
    X, Y = rng.uniform(30.0, 50.0), rng.uniform(20.0, 40.0)
    r, ang = rng.uniform(14.0, 22.0), rng.uniform(0.0, 2 * math.pi)
    return {
        "nu": round(nu, 1),
        "phi": round(phi, 1),
        "P": (round(X, 1), round(Y, 1), round(rng.uniform(0.75, 1.0) * Z0, 1)),
        "Z0": round(Z0, 1),
        "xy": (round(r * math.cos(ang), 1), round(r * math.sin(ang), 1)),
    }


def well_conditioned(values: dict[str, Any]) -> bool:
    """Valid and clear of the drafting's degenerate cases (see the module docstring)."""
    try:
        solver.validate(values)
    except UserError:
        return False
    X, Y, _ = values["P"]
    x, y = values["xy"]
    Z0 = values["Z0"]
    if abs(X) <= 0.05 * Z0 or math.hypot(X, Y) <= 0.1 * Z0 or min(abs(x), abs(y)) < 0.05 * Z0:
        return False
    an = solver.solve(values)
    A = an["A"]
    cosine = abs(X * A[0] + Y * A[1]) / (math.hypot(X, Y) * math.hypot(A[0], A[1]))
    return bool(an["alpha_deg"] < 70.0 and cosine > 0.1 and 5.0 < an["c"] < 3 * Z0)


def sample(rng: random.Random) -> dict[str, Any]:
    """A valid, well-conditioned configuration that drafts on the plate's frame."""
    from constructions.hashish_shebl import HASHISH_SHEBL

    for _ in range(ATTEMPTS):
        values = _candidate(rng)
        if not well_conditioned(values):
            continue
        try:
            HASHISH_SHEBL.place(values)
        except (GeometryError, UserError):
            continue
        return values
    raise RuntimeError(f"no drawable configuration in {ATTEMPTS} attempts")  # pragma: no cover
