"""The parameters of the Hashish & Shebl constructions: keys, kinds, defaults (the paper's worked
example, §3.2), ranges and units. Light on purpose: the package's ``__init__`` reads them without
loading the analytic or the drafting modules."""

from __future__ import annotations

from drafting.params import Spec, half_open_interval, open_interval, positive

NAME = "hashish-shebl"
DESCRIPTION = "Hashish & Shebl (1989): focal length c, image point P1, (x1, y1) and swing θ of a tilted photo"

SPECS: tuple[Spec, ...] = (
    Spec(
        "nu",
        "float",
        60.0,
        "tilt ν: angle of the camera axis with the Z axis",
        "deg",
        check=open_interval(0, 90),
    ),
    Spec(
        "phi",
        "float",
        40.0,
        "angle φ of the camera axis with the Y axis (ν + φ ≥ 90°)",
        "deg",
        check=half_open_interval(0, 90),
    ),
    Spec("P", "vector", (40.0, 30.0, 42.5), "terrain point P = (X_P, Y_P, Z_P)", size=3),
    Spec("Z0", "float", 45.0, "height of the centre of projection O = (0, 0, Z0)", check=positive),
    Spec("xy", "vector", (8.1, -16.4), "ordinary image coordinates (x, y) of P1; r = √(x² + y²)", size=2),
)


TRANSFORM_NAME = "hashish-shebl-transform"
TRANSFORM_DESCRIPTION = (
    "Hashish & Shebl (1989) §2.3–2.4: ground point on the terrain plane π ↔ image coordinates"
)

DEFAULT_P: tuple[float, float] = (40.0, 30.0)

_SHARED = {s.key: s for s in SPECS}

TRANSFORM_SPECS: tuple[Spec, ...] = (
    _SHARED["nu"],
    _SHARED["phi"],
    Spec("c", "float", 24.97575, "focal length c = OA (the worked example's, to 5 decimals)", check=positive),
    _SHARED["Z0"],
    Spec("theta", "float", 20.0257, "swing θ between the (x, y) and (x1, y1) axes", "deg"),
    Spec("a", "float", 0.0, "terrain plane π: Z = aX + bY − k (k from eq. 8)"),
    Spec("b", "float", 0.0, "terrain plane π: Z = aX + bY − k (k from eq. 8)"),
    Spec(
        "P",
        "vector",
        None,
        "ground point (X, Y) on π, Z from eq. 9 (default 40,30 unless xy is given)",
        size=2,
    ),
    Spec("xy", "vector", None, "image coordinates (x, y) to take back to π (instead of P)", size=2),
)
