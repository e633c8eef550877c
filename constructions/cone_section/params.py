"""The parameters of ``cone-section``: the cone (apex S, base radius r) and the cutting plane α by
its traces, with textbook defaults (a frontal-projecting plane cutting an ellipse). Light on
purpose: the package's ``__init__`` reads them without loading the drafting or analytic modules.

The plane is given as in the textbooks, by its traces: h_α (on the horizontal plane) and v_α (on
the vertical plane) meet the ground line in M; H is a second point of h_α, V a second point of
v_α. With H on the recall line of M (Y_H = Y_M), h_α ⊥ the ground line: α is frontal-projecting
and shows edge-on in the elevation; any other α is shown edge-on in an auxiliary elevation.
"""

from __future__ import annotations

from collections.abc import Callable

from constructions.params import Spec, positive

NAME = "cone-section"
DESCRIPTION = (
    "Plane section of a right circular cone: ellipse, parabola or hyperbola, in both views and in true shape"
)


def whole_range(lo: int, hi: int) -> Callable[[int], str | None]:
    """A check for a whole number in lo … hi."""

    def check(v: int) -> str | None:
        return None if lo <= v <= hi else f"must lie in {lo} … {hi}"

    check.allowed = f"{lo} … {hi}"  # type: ignore[attr-defined]
    return check


#: the cutting plane α by its traces, shared with ``sphere-section``
PLANE_SPECS: tuple[Spec, ...] = (
    Spec("M", "float", 85.0, "Y of the point M where the traces h_α and v_α meet the ground line"),
    Spec(
        "H",
        "vector",
        (75.0, 85.0),
        "a second point (X, Y) of the horizontal trace h_α (Z = 0); Y = M: α is frontal-projecting",
        size=2,
    ),
    Spec("V", "vector", (0.0, 60.0), "a second point (Y, Z) of the vertical trace v_α (X = 0)", size=2),
)

SPECS: tuple[Spec, ...] = (
    Spec(
        "S",
        "vector",
        (45.0, 40.0, 85.0),
        "apex S = (X, Y, Z); the cone's axis is the vertical through S",
        size=3,
    ),
    Spec("r", "float", 35.0, "radius of the base circle, on the horizontal plane Z = 0", check=positive),
    *PLANE_SPECS,
    Spec(
        "levels",
        "int",
        6,
        "auxiliary horizontal planes: the section's span divided into this many parts",
        check=whole_range(2, 16),
    ),
)
