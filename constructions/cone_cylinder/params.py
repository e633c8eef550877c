"""The given data of ``cone-cylinder-intersection`` (model units).

Light on purpose: the package's ``__init__`` reads these without loading the kernel. The
defaults: an oblique cone on a circle of the ground and an oblique cylinder, also on the ground,
that leans through it: every auxiliary plane through the points dividing the cylinder's base
circle cuts the cone, and the curve of intersection has two loops (the cylinder enters the
cone and leaves it).
"""

from __future__ import annotations

from constructions.params import Spec, positive

NAME = "cone-cylinder-intersection"
DESCRIPTION = "Intersection of an oblique cone and an oblique cylinder by auxiliary planes through the apex"

SPECS: tuple[Spec, ...] = (
    Spec("S", "vector", (40.0, 60.0, 80.0), "apex S of the cone = (X, Y, Z)", size=3),
    Spec("O1", "vector", (40.0, 60.0), "centre of the cone's base circle (X, Y) on the ground", size=2),
    Spec("r1", "float", 35.0, "radius of the cone's base circle", check=positive),
    Spec("O2", "vector", (44.0, 108.0), "centre of the cylinder's base circle (X, Y) on the ground", size=2),
    Spec(
        "G",
        "vector",
        (27.0, 37.0, 71.0),
        "centre of the cylinder's top circle = (X, Y, Z): its generators ∥ O2G",
        size=3,
    ),
    Spec("r2", "float", 8.0, "radius of the cylinder's circles", check=positive),
    Spec("n", "int", 12, "the number of equal parts the cylinder's base circle is divided into (even, 8–24)"),
    Spec("read", "floats", (0.0, 6.0), "the division points whose two points of the curve are read"),
)
