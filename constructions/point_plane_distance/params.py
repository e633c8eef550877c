"""The parameters of ``point-plane-distance``: the plane by three points A, B, C and the point P.

Light on purpose: the package's ``__init__`` reads them without loading drafting or analytic code.
The defaults are a textbook configuration in the first dihedral (all points in front of V and
above H), sized to draw at 1:1 on A3.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "point-plane-distance"
DESCRIPTION = (
    "Distance from a point P to the plane ABC: the perpendicular by a horizontal and a frontal, its foot F"
)

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (55.0, -55.0, 30.0), "vertex A of the plane's triangle (X, Y, Z)", size=3),
    Spec("B", "vector", (10.0, -30.0, 10.0), "vertex B of the plane's triangle (X, Y, Z)", size=3),
    Spec("C", "vector", (5.0, 45.0, 50.0), "vertex C of the plane's triangle (X, Y, Z)", size=3),
    Spec("P", "vector", (40.0, 15.0, 5.0), "the point P (X, Y, Z)", size=3),
)
