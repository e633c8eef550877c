"""The parameters of ``abdel-messih-transfer``, one image point carried over through its net
cell (:mod:`.transfer_point`): the nets' keys and the point. Light: the package's ``__init__``
reads them without loading the drafting or the analytic modules."""

from __future__ import annotations

import random
from typing import Any

from constructions.abdel_messih import params
from constructions.params import Spec

NAME = "abdel-messih-transfer"
DESCRIPTION = "Abdel-Messih: an image point carried over to the map through its net cell"
EVERY_10 = tuple(float(10 * i) for i in range(36))

SPECS: tuple[Spec, ...] = (
    *(s for s in params.SPECS if s.key != "rays"),
    Spec("image_rays", "floats", EVERY_10, "image ray angles θ′ at H′ from the y′ axis", "deg"),
    Spec("point", "vector", (3.0, 4.5), "the image point P′ = (x′, y′) about H′", "cm", size=2),
    Spec("corrected", "bool", True, "the map ellipses corrected for distortion (r′ − Δr′)"),
)


def sample(rng: random.Random) -> dict[str, Any]:
    """The default nets and a random point inside them, off H′: every parameter, as a sampler
    gives them (worksheets draw the values as they are)."""
    import math

    r = 8.9 * rng.random() ** 0.5 + 0.05
    t = rng.uniform(0.0, 360.0)
    point = (round(r * math.sin(math.radians(t)), 4), round(r * math.cos(math.radians(t)), 4))
    return {**{s.key: s.default for s in SPECS}, "point": point}
