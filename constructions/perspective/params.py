"""The given data of ``perspective``: a house (a box with a gable roof) standing on the ground, a
frontal picture plane and the station point (model units).

Light on purpose: the package's ``__init__`` reads these without loading the kernel. The
defaults: a box 40.3 × 25 × 30 turned about 30° to the picture plane, its ridge 7 above the
eaves, seen from a little above the ridge, 35 in front of the picture plane.
"""

from __future__ import annotations

from constructions.params import Spec, positive

NAME = "perspective"
DESCRIPTION = "Perspective of a house (box and gable roof) from plan and elevation by visual rays, its vanishing points and horizon"

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (45.0, 30.0), "corner A of the box's plan = (X, Y), on the ground Z = 0", size=2),
    Spec("B", "vector", (25.0, 65.0), "corner B = (X, Y): AB is one edge of the plan", size=2),
    Spec(
        "w", "float", 25.0, "width of the box: the edges AD, BC ⊥ AB, on the side away from S", check=positive
    ),
    Spec("h", "float", 30.0, "height of the box (the eaves)", check=positive),
    Spec(
        "roof",
        "float",
        7.0,
        "height of the ridge above the eaves: a gable roof, its ridge ∥ AB over the middle of the width",
        check=positive,
    ),
    Spec(
        "p",
        "float",
        55.0,
        "depth X of the frontal picture plane π (X = p), between the box and S",
        check=positive,
    ),
    Spec("S", "vector", (90.0, 45.0, 40.0), "station point S = (X, Y, Z), the eye, in front of π", size=3),
)
