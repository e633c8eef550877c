"""The given data of ``vanishing-points``: the image coordinates of three vanishing points.

Light on purpose: the package's ``__init__`` reads these without loading the kernel. The
defaults are the vanishing points of a photograph taken with c = 45 mm, tilted 55° from the
nadir, its principal point at (3, −2) and a swing of 8°, of a building whose walls stand at 35°
to the principal plane, rounded to 0.1 mm.
"""

from __future__ import annotations

from constructions.params import Spec

NAME = "vanishing-points"
DESCRIPTION = (
    "Principal point, principal distance, tilt and swing of a photograph from three vanishing points"
)

_XY = "= (x, y) in the image, mm (x right, y up, about the fiducial centre)"

SPECS: tuple[Spec, ...] = (
    Spec(
        "V1", "vector", (36.7, 34.6), f"vanishing point V1 of a horizontal direction {_XY}", unit="mm", size=2
    ),
    Spec(
        "V2",
        "vector",
        (-79.1, 18.3),
        f"vanishing point V2 of the horizontal direction ⊥ V1's {_XY}",
        unit="mm",
        size=2,
    ),
    Spec(
        "V3",
        "vector",
        (11.9, -65.6),
        f"vanishing point V3 of the vertical (the nadir point) {_XY}",
        unit="mm",
        size=2,
    ),
)
