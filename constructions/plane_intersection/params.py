"""The given data of ``plane-intersection``: two triangles ABC and DEF (model units).

Light on purpose: the package's ``__init__`` reads these without loading numpy or the kernel.
The defaults: two triangles that interlock, an edge of each piercing the other.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "plane-intersection"
DESCRIPTION = "Common segment of two crossing triangles ABC and DEF, and the visibility of their edges"

_XYZ = "= (X, Y, Z): X depth, Y along the ground line, Z height"

SPECS: tuple[Spec, ...] = (
    Spec("A", "vector", (10.0, 10.0, 15.0), f"vertex A of the first triangle {_XYZ}", size=3),
    Spec("B", "vector", (55.0, 55.0, 60.0), "vertex B of the first triangle", size=3),
    Spec("C", "vector", (20.0, 105.0, 20.0), "vertex C of the first triangle", size=3),
    Spec("D", "vector", (50.0, 15.0, 50.0), f"vertex D of the second triangle {_XYZ}", size=3),
    Spec("E", "vector", (5.0, 60.0, 10.0), "vertex E of the second triangle", size=3),
    Spec("F", "vector", (45.0, 100.0, 35.0), "vertex F of the second triangle", size=3),
)
