"""The parameters of ``skew-lines``: two lines, AB and CD, each by two points.

Light on purpose: the package's ``__init__`` reads them without loading drafting or analytic code.
The defaults are a textbook configuration in the first dihedral, sized to draw at 1:1 on A3.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "skew-lines"
DESCRIPTION = (
    "Shortest distance between two skew lines AB and CD by the point view of AB; the common perpendicular MN"
)

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (20.0, -50.0, 30.0), "point A of the first line (X, Y, Z)", size=3),
    Spec("B", "vector", (25.0, 40.0, 50.0), "point B of the first line (X, Y, Z)", size=3),
    Spec("C", "vector", (55.0, -35.0, 35.0), "point C of the second line (X, Y, Z)", size=3),
    Spec("D", "vector", (30.0, 20.0, 20.0), "point D of the second line (X, Y, Z)", size=3),
)
