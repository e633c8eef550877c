"""The parameters of ``cylinders-intersection``: a vertical cylinder of revolution standing on the
horizontal plane and a horizontal frontal one (its axis ∥ the ground line) passing through it, with
textbook defaults (the thinner cylinder penetrating the other, axes skew). Light on purpose."""

from __future__ import annotations

from collections.abc import Callable

from constructions.cone_section.params import whole_range
from constructions.params import Spec, positive

NAME = "cylinders-intersection"
DESCRIPTION = (
    "Intersection of two cylinders of revolution (vertical and horizontal frontal) by auxiliary planes"
)

#: the most auxiliary planes whose points are reported (``P1`` … ``P6``)
MAX_PLANES = 6


def _planes(v: tuple[float, ...]) -> str | None:
    return None if 1 <= len(v) <= MAX_PLANES else f"must list 1 … {MAX_PLANES} depths"


_planes.allowed = f"1 … {MAX_PLANES} depths"  # type: ignore[attr-defined]


def _divisions() -> Callable[[int], str | None]:
    inner = whole_range(8, 32)

    def check(v: int) -> str | None:
        return inner(v) or (None if v % 4 == 0 else "must be a multiple of 4 (the circle's quarter points)")

    check.allowed = "8 … 32, a multiple of 4"  # type: ignore[attr-defined]
    return check


SPECS: tuple[Spec, ...] = (
    Spec("O1", "vector", (40.0, 40.0), "the vertical cylinder's axis: its plan (X, Y)", size=2),
    Spec("r1", "float", 28.0, "the vertical cylinder's radius", check=positive),
    Spec("h1", "float", 75.0, "the vertical cylinder's height (its base on Z = 0)", check=positive),
    Spec("O2", "vector", (46.0, 36.0), "the horizontal cylinder's axis (∥ Y): its (X, Z)", size=2),
    Spec("r2", "float", 16.0, "the horizontal cylinder's radius", check=positive),
    Spec("Y2", "vector", (0.0, 80.0), "the horizontal cylinder's ends: Y from, Y to", size=2),
    Spec(
        "planes",
        "floats",
        (36.0, 46.0, 56.0),
        "depths X of the auxiliary frontal planes whose points P1, P2 … are read",
        check=_planes,
    ),
    Spec(
        "divisions",
        "int",
        12,
        "the horizontal cylinder's circle divided into this many parts (auxiliary planes)",
        check=_divisions(),
    ),
)
