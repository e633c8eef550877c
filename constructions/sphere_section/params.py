"""The parameters of ``sphere-section``: the sphere (centre O, radius R) and the cutting plane α by
its traces (the keys of ``cone-section``'s plane), with textbook defaults: a frontal-projecting
plane. Light on purpose: the package's ``__init__`` reads them without loading anything heavy."""

from __future__ import annotations

from constructions.cone_section.params import PLANE_SPECS, whole_range
from constructions.params import Spec, positive
from drafting.core.record import replace

NAME = "sphere-section"
DESCRIPTION = "Plane section of a sphere: the circle as ellipses in both views, in true size by rabatment"

_PLANE = {s.key: s for s in PLANE_SPECS}

SPECS: tuple[Spec, ...] = (
    Spec("O", "vector", (45.0, 40.0, 45.0), "centre O = (X, Y, Z) of the sphere", size=3),
    Spec("R", "float", 35.0, "radius of the sphere", check=positive),
    replace(_PLANE["M"], default=76.0),
    replace(_PLANE["H"], default=(70.0, 76.0)),
    replace(_PLANE["V"], default=(0.0, 52.0)),
    Spec(
        "levels",
        "int",
        6,
        "auxiliary horizontal planes: the circle's span divided into this many parts",
        check=whole_range(2, 16),
    ),
)
