"""The parameters of ``shadow``: a segment AB and a square prism standing on H.

The prism's base is the square 1234 on H: corner 1 = (X, Y, 0) is given by ``K``, the edge 1–2
of length ``a`` makes the angle ``theta`` with the ground line (turning from +Y towards the
viewer, +X), and the square lies on the viewer's side of the edge 1–2; the top face 5678 (5 over
1, …) is at the height ``h``. Light on purpose: the package's ``__init__`` reads this without
loading drafting or analytic code.
"""

from __future__ import annotations

from constructions.params import Spec, open_interval, positive

NAME = "shadow"
DESCRIPTION = (
    "Shadows on H and V of a segment and of a square prism standing on H, under the conventional 45° light"
)

SPECS: tuple[Spec, ...] = (
    Spec(
        "A", "vector", (15.0, 10.0, 45.0), "end A of the segment (X, Y, Z), in front of V and above H", size=3
    ),
    Spec(
        "B", "vector", (50.0, 35.0, 10.0), "end B of the segment (X, Y, Z), in front of V and above H", size=3
    ),
    Spec("K", "vector", (20.0, -60.0), "corner 1 of the prism's base on H (X, Y)", size=2),
    Spec("a", "float", 30.0, "side of the prism's square base", check=positive),
    Spec(
        "theta",
        "float",
        30.0,
        "angle of the base edge 1–2 with the ground line, towards the viewer",
        "deg",
        check=open_interval(0, 90),
    ),
    Spec("h", "float", 28.0, "height of the prism", check=positive),
)

#: the shadow points, in the order of the results
POINTS: tuple[str, ...] = ("A", "B", "5", "6", "7", "8")
