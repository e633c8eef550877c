"""The parameters of the four developments: a right solid of revolution or a regular right prism
or pyramid standing on the horizontal plane, cut by a frontal-projecting plane α given by its
traces. Light on purpose: the package's ``__init__`` reads them without loading the drafting or
analytic modules.

The solid: its base centre O = (X, Y) on Z = 0, the base radius r (a prism's or a pyramid's base
is the regular n-gon inscribed in that circle, one vertex on the frontal line through O, at the
−Y side), the height H (of the prism or cylinder; of the apex above O for the pyramid and cone);
n sides, or n equal parts of the base circle for the cylinder and the cone.

The plane α by its traces: they meet the ground line in M = (0, M, 0); P = (X, Y, 0) is a second
point of the horizontal trace h_α, V = (0, Y, Z) one of the vertical trace v_α. With Y_P = M, h_α ⊥
the ground line: α ⊥ V shows edge-on in the elevation as v_α, the textbooks' usual case (the
defaults); any other α is shown edge-on in an auxiliary elevation with its fold ⊥ h_α. With
``plane=points`` α is given by three of its points Q, R, U instead (A, B, … name the base's
vertices), and its traces are drawn through the traces of the lines QR, RU, UQ.
"""

from __future__ import annotations

from collections.abc import Callable

from constructions.params import Spec, positive


def whole_range(lo: int, hi: int) -> Callable[[int], str | None]:
    """A check for a whole number in lo … hi."""

    def check(v: int) -> str | None:
        return None if lo <= v <= hi else f"must lie in {lo} … {hi}"

    check.allowed = f"{lo} … {hi}"  # type: ignore[attr-defined]
    return check


def by(v: str) -> str | None:
    """``plane``: ``traces`` or ``points``."""
    return None if v in ("traces", "points") else "must be traces or points"


by.allowed = "traces, points"  # type: ignore[attr-defined]

#: three points of each default plane, for plane=points (the same α as the traces)
FRONT_PRISM = ((20.0, 15.0, 15.0), (50.0, 45.0, 37.5), (50.0, 25.0, 22.5))  #: Z = 0.75 (Y + 5)
FRONT_PYRAMID = ((20.0, 10.0, 10.0), (60.0, 50.0, 30.0), (60.0, 30.0, 20.0))  #: Z = 0.5 (Y + 10)

#: the largest number of sides or parts (the results l1 … l24)
MAX_N = 24


def specs(
    o: tuple[float, float],
    r: float,
    h: float,
    n: int,
    n_lo: int,
    n_hi: int,
    m: float,
    v: tuple[float, float],
    solid: str,
    points: tuple[tuple[float, float, float], ...],
) -> tuple[Spec, ...]:
    """The parameters of one development, with its defaults."""
    top = "of the apex above O" if solid in ("pyramid", "cone") else f"of the {solid}"
    parts = (
        "sides of the regular base polygon"
        if solid in ("prism", "pyramid")
        else "equal parts of the base circle"
    )
    return (
        Spec("O", "vector", o, "base centre O = (X, Y) on the horizontal plane Z = 0", size=2),
        Spec(
            "r",
            "float",
            r,
            "radius of the base circle (of the circle through the base's vertices)",
            check=positive,
        ),
        Spec("H", "float", h, f"height {top}", check=positive),
        Spec("n", "int", n, parts, check=whole_range(n_lo, n_hi)),
        Spec(
            "plane", "str", "traces", "α given by its traces (M, P, V) or by three points (Q, R, U)", check=by
        ),
        Spec("M", "float", m, "Y of the point M where the traces h_α and v_α meet the ground line"),
        Spec(
            "P",
            "vector",
            (60.0, m),
            "a second point (X, Y) of the horizontal trace h_α (Z = 0); Y = M: α is ⊥ V (frontal-projecting)",
            size=2,
        ),
        Spec(
            "V",
            "vector",
            v,
            "a second point (Y, Z) of the vertical trace v_α (X = 0)",
            size=2,
        ),
        *(
            Spec(name, "vector", xyz, f"with plane=points: point {name} = (X, Y, Z) of α", size=3)
            for name, xyz in zip("QRU", points, strict=True)  # A, B, … name the base's vertices
        ),
    )


PRISM = specs((35.0, 35.0), 22.0, 80.0, 6, 3, 12, -5.0, (65.0, 52.5), "prism", FRONT_PRISM)
CYLINDER = specs((35.0, 35.0), 21.0, 85.0, 12, 6, MAX_N, -5.0, (65.0, 52.5), "cylinder", FRONT_PRISM)
PYRAMID = specs((40.0, 40.0), 30.0, 80.0, 4, 3, 12, -10.0, (90.0, 50.0), "pyramid", FRONT_PYRAMID)
CONE = specs((40.0, 40.0), 30.0, 80.0, 12, 6, MAX_N, -10.0, (90.0, 50.0), "cone", FRONT_PYRAMID)
