"""The parameters of the Hashish & Shebl constructions: keys, kinds, defaults (the paper's worked
example, §3.2), ranges and units. Light on purpose: the package's ``__init__`` reads them without
loading the analytic or the drafting modules.

The ranges bound the magnitudes as well as the geometry: coordinates within ±10,000 model units
(the paper's example is within 50), image coordinates within ±1,000, so that no value is lost
against another in floating point (a Z0 of 1e308 would put every P on the camera axis) and the
drawing fits a sheet at some ISO 5455 scale."""

from __future__ import annotations

from constructions.params import Spec, between, each, half_open_interval, open_interval

#: the ν + φ bound, in the words of the parameter check and of the drawing alike
BOUND = "choose ν + φ > 90° (at ν + φ = 90° it solves but cannot be drawn)"

NAME = "hashish-shebl"
DESCRIPTION = "Hashish & Shebl (1989): focal length c, image point P1, (x1, y1) and swing θ of a tilted photo"

#: the largest |coordinate| of a terrain point and of the centre of projection (model units)
MAX_COORD = 1e4
#: the largest |image coordinate| and focal length (model units)
MAX_IMAGE = 1e3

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
        "angle φ of the camera axis with the Y axis (ν + φ ≥ 90°; > 90° to draw)",
        "deg",
        check=half_open_interval(0, 90),
    ),
    Spec(
        "P", "vector", (40.0, 30.0, 42.5), "terrain point P = (X_P, Y_P, Z_P)", size=3, check=each(MAX_COORD)
    ),
    Spec(
        "Z0",
        "float",
        45.0,
        "height of the centre of projection O = (0, 0, Z0)",
        check=between(0, MAX_COORD, lo_open=True),
    ),
    Spec(
        "xy",
        "vector",
        (8.1, -16.4),
        "ordinary image coordinates (x, y) of P1; r = √(x² + y²)",
        size=2,
        check=each(MAX_IMAGE),
    ),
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
    Spec(
        "c",
        "float",
        24.97575,
        "focal length c = OA (the worked example's, to 5 decimals)",
        check=between(0, MAX_IMAGE, lo_open=True),
    ),
    _SHARED["Z0"],
    Spec(
        "theta",
        "float",
        20.0257,
        "swing θ between the (x, y) and (x1, y1) axes",
        "deg",
        check=between(-360, 360, "°"),
    ),
    Spec("a", "float", 0.0, "terrain plane π: Z = aX + bY − k (k from eq. 8)", check=between(-1e3, 1e3)),
    Spec("b", "float", 0.0, "terrain plane π: Z = aX + bY − k (k from eq. 8)", check=between(-1e3, 1e3)),
    Spec(
        "P",
        "vector",
        None,
        "ground point (X, Y) on π, Z from eq. 9 (default 40,30 unless xy is given)",
        size=2,
        check=each(MAX_COORD),
    ),
    Spec(
        "xy",
        "vector",
        None,
        "image coordinates (x, y) to take back to π (instead of P)",
        size=2,
        check=each(MAX_IMAGE),
    ),
)
