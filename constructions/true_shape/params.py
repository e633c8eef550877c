"""The given data of ``true-shape``: the triangle ABC (model units).

Light on purpose: the package's ``__init__`` reads these without loading numpy or the kernel.
The defaults: a triangle in the first quadrant, inclined to both projection planes.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "true-shape"
DESCRIPTION = "True shape of a triangle ABC by rabatment about a horizontal: sides, angles and area"

SPECS: tuple[Spec, ...] = (
    Spec(
        "A",
        "vector",
        (15.0, 10.0, 25.0),
        "vertex A = (X, Y, Z): X depth, Y along the ground line, Z height",
        size=3,
    ),
    Spec("B", "vector", (55.0, 65.0, 60.0), "vertex B", size=3),
    Spec("C", "vector", (20.0, 100.0, 10.0), "vertex C", size=3),
)
