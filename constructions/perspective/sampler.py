"""Random well-conditioned given data for ``perspective`` (worksheets, property tests)."""

from __future__ import annotations

import math
import random
from typing import Any

from constructions.perspective.geometry import NAMES, corners
from drafting.core.errors import ParamError


def sample(rng: random.Random) -> dict[str, Any]:
    """A house 20–45 × 15–30 × 15–35, its ridge 0.4–0.9 of the half width above the eaves,
    turned 20°–70° to π, in the first quadrant behind π, the station point 35–60 in front of π,
    from 10 below to 20 above the eaves, no corner within 5 of its profile plane; the drawing
    (its vanishing points included) fits A3 at 1:1."""
    from constructions.perspective import PERSPECTIVE

    while True:
        L, w, h = rng.uniform(20, 45), round(rng.uniform(15, 30), 1), round(rng.uniform(15, 35), 1)
        turn = math.radians(rng.uniform(20, 70)) * rng.choice((1, -1))
        A = (round(rng.uniform(25, 45), 1), round(rng.uniform(20, 50), 1))
        B = (round(A[0] - L * math.sin(abs(turn)), 1), round(A[1] + L * math.cos(turn), 1))
        p = round(max(A[0], B[0]) + rng.uniform(5, 15), 1)
        S = (
            round(p + rng.uniform(35, 55), 1),
            round(rng.uniform(20, 80), 1),
            round(h + rng.uniform(-10, 20), 1),
        )
        roof = round(rng.uniform(0.4, 0.9) * w / 2, 1)
        values = {"A": A, "B": B, "w": w, "h": h, "roof": roof, "p": p, "S": S}
        if S[2] <= 2:
            continue
        P = corners(values)
        if min(P[k][0] for k in NAMES) < 3 or max(P[k][0] for k in NAMES) >= p - 2:
            continue
        if min(abs(P[k][1] - S[1]) for k in NAMES) < 5:
            continue
        try:
            PERSPECTIVE.validate(values)
        except ParamError:
            continue
        if PERSPECTIVE.fits(values):
            return values
