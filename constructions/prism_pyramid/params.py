"""The given data of ``prism-pyramid-intersection`` (model units).

Light on purpose: the package's ``__init__`` reads these without loading the kernel. The
defaults: a pyramid on the triangle ABC with its apex V, bitten into by a vertical prism on DEF
that stands taller than the apex; its edge D pierces the face VCA, its walls DE and FD the
pyramid's edge VC and base edge BC: five points in one chain.
"""

from __future__ import annotations

from constructions.params import Spec, positive

NAME = "prism-pyramid-intersection"
DESCRIPTION = "Penetration line of a vertical prism and a pyramid by the piercing points of their edges"

_XY = "= (X, Y) on the ground Z = 0"

SPECS: tuple[Spec, ...] = (
    Spec("V", "vector", (35.0, 60.0, 65.0), "apex V of the pyramid = (X, Y, Z)", size=3),
    Spec("A", "vector", (10.0, 20.0), f"base vertex A of the pyramid {_XY}", size=2),
    Spec("B", "vector", (60.0, 40.0), f"base vertex B of the pyramid {_XY}", size=2),
    Spec("C", "vector", (20.0, 100.0), f"base vertex C of the pyramid {_XY}", size=2),
    Spec("D", "vector", (25.0, 70.0), f"base vertex D of the vertical prism {_XY}", size=2),
    Spec("E", "vector", (50.0, 80.0), f"base vertex E of the prism {_XY}", size=2),
    Spec("F", "vector", (32.0, 112.0), f"base vertex F of the prism {_XY}", size=2),
    Spec("k", "float", 75.0, "height of the prism (above the apex V)", check=positive),
)
