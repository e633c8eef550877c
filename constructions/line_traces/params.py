"""The given data of ``line-traces``: two points A and B of the line (model units).

Light on purpose: the package's ``__init__`` reads these without loading numpy or the kernel.
The defaults give a line through the quadrants II, I and IV that draws at 1:1 on A3.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "line-traces"
DESCRIPTION = "Horizontal and vertical traces of a line AB, and the quadrants it passes through"

SPECS: tuple[Spec, ...] = (
    Spec(
        "A",
        "vector",
        (10.0, 10.0, 40.0),
        "point A = (X, Y, Z): X depth, Y along the ground line, Z height",
        size=3,
    ),
    Spec("B", "vector", (30.0, 70.0, 15.0), "point B = (X, Y, Z)", size=3),
)

#: the quadrants by the signs of X (in front of V) and Z (above H)
QUADRANTS = {(1, 1): "I", (-1, 1): "II", (-1, -1): "III", (1, -1): "IV"}
