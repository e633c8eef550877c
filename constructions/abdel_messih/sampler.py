"""Random valid data for the ``abdel-messih`` axes construction (property tests): the camera
constant, the tilt and the map scale about the paper's, and in one draw of two a shipped
distortion table, exaggerated so that the correction shows. Drawn again until the values
validate and the plate fits its A2 sheet at 1:1."""

from __future__ import annotations

import random
from typing import Any

from constructions.abdel_messih.distortion import SHIPPED
from drafting.core.errors import UserError

#: draws before the sampler gives up (a layout that cannot hold the drawing must not hang a test)
TRIES = 2000


def sample(rng: random.Random) -> dict[str, Any]:
    from constructions.registry import builtin

    c = builtin()["abdel-messih"]
    for _ in range(TRIES):
        values: dict[str, Any] = {
            **c.defaults,
            "c": round(rng.uniform(15.0, 25.0), 1),
            "nu": round(rng.uniform(25.0, 55.0), 1),
            "n": round(rng.uniform(0.4, 0.6), 2),
        }
        if rng.random() < 0.5:
            values["distortion"] = rng.choice(sorted(SHIPPED))
            values["exaggerate"] = float(rng.choice((1, 10, 20)))
        try:
            c.validate(values)
        except UserError:
            continue
        if c.fits(values):
            return {k: v for k, v in values.items() if v != c.defaults.get(k)}
    raise RuntimeError(f"abdel-messih: no valid values that fit {c.layout.sheet} at 1:1 in {TRIES} draws")
