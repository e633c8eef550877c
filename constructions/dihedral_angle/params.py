"""The parameters of ``dihedral-angle``: two faces ABC and ABD sharing the edge AB.

Light on purpose: the package's ``__init__`` reads them without loading drafting or analytic code.
The defaults are a textbook configuration in the first dihedral, sized to draw at 1:1 on A3.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "dihedral-angle"
DESCRIPTION = "Angle between two faces ABC and ABD sharing the edge AB, by the point view of the edge"

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (15.0, -45.0, 10.0), "end A of the common edge (X, Y, Z)", size=3),
    Spec("B", "vector", (35.0, 35.0, 30.0), "end B of the common edge (X, Y, Z)", size=3),
    Spec("C", "vector", (55.0, -20.0, 15.0), "vertex C of the first face ABC (X, Y, Z)", size=3),
    Spec("D", "vector", (10.0, 5.0, 50.0), "vertex D of the second face ABD (X, Y, Z)", size=3),
)
