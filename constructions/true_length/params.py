"""The given data of ``true-length``: the end points A and B of the segment (model units).

Light on purpose: the package's ``__init__`` reads these without loading numpy or the kernel.
The defaults lie in the first quadrant and draw at 1:1 on A3.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "true-length"
DESCRIPTION = (
    "True length of a segment AB and its angles with H and V, by revolution and by an auxiliary view"
)

SPECS: tuple[Spec, ...] = (
    Spec(
        "A",
        "vector",
        (15.0, 20.0, 15.0),
        "end point A = (X, Y, Z): X depth, Y along the ground line, Z height",
        size=3,
    ),
    Spec("B", "vector", (55.0, 90.0, 60.0), "end point B = (X, Y, Z)", size=3),
)
