"""The parameters of ``point-line-distance``: the line by two points A, B and the point P.

Light on purpose: the package's ``__init__`` reads them without loading drafting or analytic code.
The defaults are a textbook configuration in the first dihedral, sized to draw at 1:1 on A3.
"""

from __future__ import annotations

from drafting.params import Spec

NAME = "point-line-distance"
DESCRIPTION = (
    "Distance from a point P to a line AB: the plane through P perpendicular to AB, its piercing point F"
)

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (10.0, 25.0, 40.0), "point A of the line (X, Y, Z)", size=3),
    Spec("B", "vector", (70.0, -45.0, 15.0), "point B of the line (X, Y, Z)", size=3),
    Spec("P", "vector", (10.0, -35.0, 45.0), "the point P (X, Y, Z)", size=3),
)
