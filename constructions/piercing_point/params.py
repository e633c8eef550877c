"""The given data of ``piercing-point``: the triangle ABC and the line DE (model units).

Light on purpose: the package's ``__init__`` reads these without loading numpy or the kernel.
The defaults: DE pierces the triangle inside it, passing in front of an edge in each view.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "piercing-point"
DESCRIPTION = "Point where a line DE pierces the plane of a triangle ABC, and the line's visibility"

_XYZ = "= (X, Y, Z): X depth, Y along the ground line, Z height"

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (10.0, 10.0, 15.0), f"vertex A of the triangle {_XYZ}", size=3),
    Spec("B", "vector", (55.0, 55.0, 60.0), "vertex B of the triangle", size=3),
    Spec("C", "vector", (20.0, 105.0, 20.0), "vertex C of the triangle", size=3),
    Spec("D", "vector", (55.0, 25.0, 20.0), f"point D of the line {_XYZ}", size=3),
    Spec("E", "vector", (5.0, 90.0, 45.0), "point E of the line", size=3),
)
