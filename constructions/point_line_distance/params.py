"""The parameters of ``point-line-distance``: the line by two points A, B and the point P.

Light on purpose: the package's ``__init__`` reads them without loading drafting or analytic code.
The defaults are a textbook configuration in the first dihedral, sized to draw at 1:1 on A3 and
fill its room beside the results table (the drawing about 128 × 166 mm of 200 × 251 mm: issue 13
asks ≥ 60 % in one direction; the earlier (10, 25, 40), (70, −45, 15), (10, −35, 45), the same
figure at 1/1.4, filled 50 × 48 %).
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "point-line-distance"
DESCRIPTION = (
    "Distance from a point P to a line AB: the plane through P perpendicular to AB, its piercing point F"
)

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (14.0, 35.0, 56.0), "point A of the line (X, Y, Z)", size=3),
    Spec("B", "vector", (98.0, -63.0, 21.0), "point B of the line (X, Y, Z)", size=3),
    Spec("P", "vector", (14.0, -49.0, 63.0), "the point P (X, Y, Z)", size=3),
)
