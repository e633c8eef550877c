"""Random well-conditioned configurations of ``shadow`` (worksheets, property tests).

The prism: side 20–35, height 15–45, θ between 10° and 80° and at least 5° from 45° (no face
parallel to the light in plan), the base in front of V. The segment: at least 25 long, ends in
the first dihedral, to the right of the prism's shadow (so that neither shadow falls on the other
solid). Every point at least 4 units off the bisector plane X = Z (its shadow clearly on H or V);
the whole construction fits A3 at 1:1.
"""

from __future__ import annotations

import random
from typing import Any

import numpy as np

from constructions.shadow.analytic import cast, prism


def _r(x: float) -> float:
    return round(x, 1)


def sample(rng: random.Random) -> dict[str, Any]:
    """Valid values (see the module docstring); rejects and redraws internally."""
    while True:
        theta = _r(rng.uniform(10, 80))
        if abs(theta - 45) < 5:
            continue
        values: dict[str, Any] = {
            "K": (_r(rng.uniform(5, 40)), _r(rng.uniform(-70, -40))),
            "a": _r(rng.uniform(20, 35)),
            "theta": theta,
            "h": _r(rng.uniform(15, 45)),
        }
        corners = prism(values)
        reach = max(float(cast(p)[0][1]) for p in corners.values())
        A = (_r(rng.uniform(3, 60)), _r(rng.uniform(reach + 10, reach + 45)), _r(rng.uniform(3, 55)))
        B = (_r(rng.uniform(3, 60)), _r(rng.uniform(reach + 10, reach + 45)), _r(rng.uniform(3, 55)))
        if np.linalg.norm(np.subtract(A, B)) < 25:
            continue
        values["A"], values["B"] = A, B
        pts = [np.array(A), np.array(B)] + [p for k, p in corners.items() if int(k) >= 5]
        if min(abs(p[0] - p[2]) for p in pts) < 4:
            continue
        if fits(values):
            return values


def fits(values: dict[str, Any]) -> bool:
    """Whether the whole construction draws at 1:1 on A3."""
    from constructions.shadow import SHADOW
    from drafting.core.errors import UserError
    from drafting.sheet import parse_scale

    try:
        SHADOW.place(values, scale=parse_scale("1:1"))
    except UserError:
        return False
    return True
