"""Random given data for the kernel ``demo`` (property tests, worksheets): the example's data
moved by a few units each, so that AB still pierces α inside the drawing and the plate keeps
its layout; rounded to 0.1 as a teacher would give them."""

from __future__ import annotations

import random
from typing import Any

from constructions.monge_demo import SPECS


def sample(rng: random.Random) -> dict[str, Any]:
    """Every coordinate of the defaults moved by up to ±6 (M by up to ±5)."""

    def near(v: float, by: float = 6.0) -> float:
        return round(v + rng.uniform(-by, by), 1)

    out: dict[str, Any] = {}
    for spec in SPECS:
        d = spec.default
        out[spec.key] = near(d, 5.0) if isinstance(d, float) else tuple(near(x) for x in d)
    return out
