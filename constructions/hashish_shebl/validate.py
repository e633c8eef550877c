"""The cross-parameter checks of Hashish & Shebl's construction, apart from the analytic module
and the solver (validating a drawing's parameters imports nothing that knows its answer)."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.hashish_shebl.params import BOUND
from drafting.core.errors import ParamError

EPS = 1e-12  #: relative: P closer than this to the camera axis lies on it


def check_cones(nu: float, phi: float, key: str = "phi") -> None:
    """§3.2 step 2: Γ1 and Γ2 share real generators only if ν + φ ≥ 90°. At ν + φ = 90° the
    analytic solution exists (the camera axis in the YZ plane) but step 8 cannot draw it: the
    bound is stated alike here, on the parameter and in the drawing (:data:`params.BOUND`)."""
    if nu + phi < 90:
        raise ParamError(
            key,
            phi,
            f"cones Γ1 (ν = {nu:g}°) and Γ2 (φ = {phi:g}°) share no real generator: "
            f"ν + φ = {nu + phi:g}° < 90°; {BOUND}",
        )


def depth_and_offset(nu_deg: float, phi_deg: float, P: Any, Z0: float) -> tuple[float, float, float]:
    """(H, E, |OP|): the depth of P along the camera axis a = (√(1 − cos²φ − cos²ν), cos φ,
    −cos ν) from O = (0, 0, Z0), its distance from the axis, and |OP|."""
    nu, phi = math.radians(nu_deg), math.radians(phi_deg)
    a = (math.sqrt(max(1.0 - math.cos(phi) ** 2 - math.cos(nu) ** 2, 0.0)), math.cos(phi), -math.cos(nu))
    d = (float(P[0]), float(P[1]), float(P[2]) - Z0)
    H = sum(x * y for x, y in zip(d, a, strict=True))
    off = [x - H * y for x, y in zip(d, a, strict=True)]
    return H, math.hypot(*off), math.hypot(*d)


def validate(values: Mapping[str, Any]) -> None:
    """Cross-parameter checks: the cones, P in front of the camera and off its axis, r > 0."""
    nu, phi, P, Z0, xy = values["nu"], values["phi"], values["P"], values["Z0"], values["xy"]
    check_cones(nu, phi)
    H, E, size = depth_and_offset(nu, phi, P, Z0)
    if size == 0 or EPS * size >= E:
        raise ParamError(
            "P",
            P,
            "lies on the camera axis: its image is the principal point A for every c; move P off the axis",
        )
    if H <= 0:
        raise ParamError(
            "P",
            P,
            f"lies behind the camera (H = a·OP = {H:g} ≤ 0, so c would be ≤ 0); "
            "choose P in front of the camera, on the terrain side of O",
        )
    if math.hypot(xy[0], xy[1]) == 0:
        raise ParamError(
            "xy", xy, "r = √(x² + y²) = 0: P1 would be the principal point; choose (x, y) ≠ (0, 0)"
        )
