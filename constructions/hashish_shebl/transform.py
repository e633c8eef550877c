"""``monge solve hashish-shebl-transform``: the equations of transformation of §2.3–2.4.

The terrain is the plane π: Z = aX + bY − k, with k from eq. (8) so that π passes through N_a,
the point where the camera axis meets the horizontal plane of reference. Give either

* a ground point ``P`` = (X, Y) — its Z comes from eq. (9) — and get its image: P1 in space
  (eq. 15), the image coordinates (x1, y1) (eqs. 19, 21, signs resolved by vector geometry) and
  the ordinary image coordinates (x, y) for the swing θ (eq. 22); or
* image coordinates ``xy`` = (x, y) and get back (x1, y1), P1 in space and the ground point P
  where the ray P1 O meets π.

Defaults: the worked example's camera (ν = 60°, φ = 40°, Z0 = 45) with its exact focal length
and swing to NOTES' decimals (c = 24.97575, θ = 20.0257°), a horizontal terrain (a = b = 0, so
k = 0 and π is the XY plane) and, when neither ``P`` nor ``xy`` is given, the ground point
P = (40, 30) (the example's X_P, Y_P, on that plane).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from constructions.hashish_shebl import analytic, params
from constructions.hashish_shebl.params import DEFAULT_P
from constructions.hashish_shebl.solver import check_cones, format_table
from drafting.core.errors import GeometryError, Parallel, ParamError

NAME = params.TRANSFORM_NAME
DESCRIPTION = params.TRANSFORM_DESCRIPTION
SPECS = params.TRANSFORM_SPECS


def _ground_point(values: Mapping[str, Any]) -> tuple[float, float] | None:
    """The (X, Y) to transform forward, or None when the image coordinates are given."""
    if values["P"] is not None and values["xy"] is not None:
        raise ParamError(
            "xy", values["xy"], "give either P (a ground point) or xy (image coordinates), not both"
        )
    if values["xy"] is not None:
        return None
    return values["P"] if values["P"] is not None else DEFAULT_P


def _args(values: Mapping[str, Any]) -> tuple[float, float, float, float, float, float, float]:
    v = values
    return (v["nu"], v["phi"], v["c"], v["Z0"], v["theta"], v["a"], v["b"])


def validate(values: Mapping[str, Any]) -> None:
    """The cones, π not through O, P in front of the camera, the ray of xy meeting π in front."""
    nu, phi, c, Z0, theta, a, b = _args(values)
    check_cones(nu, phi)
    XY = _ground_point(values)
    k = analytic.eq8_k(math.radians(nu), math.radians(phi), Z0, a, b)
    if abs(k + Z0) <= 1e-12 * max(abs(k), Z0):
        raise ParamError(
            "b",
            b,
            f"with a = {a:g} the terrain plane π: Z = aX + bY − k (k = {k:g}, eq. 8) passes through the"
            " centre of projection O; choose a, b with b·cos φ + a·√(sin²ν − cos²φ) ≠ −cos ν",
        )
    if XY is not None:
        Z = analytic.eq9_Z(math.radians(nu), math.radians(phi), Z0, a, b, XY[0], XY[1])
        H, _, size = analytic.depth_and_offset(nu, phi, (XY[0], XY[1], Z), Z0)
        if analytic.EPS * max(size, 1.0) >= H:
            raise ParamError(
                "P",
                XY,
                f"the ground point ({XY[0]:g}, {XY[1]:g}, {Z:g}) is not in front of the camera "
                f"(H = a·OP = {H:g} ≤ 0): it has no image; choose P with H > 0",
            )
        return
    xy = values["xy"]
    try:
        analytic.image_to_ground(nu, phi, c, Z0, theta, a, b, xy)
    except Parallel:
        raise ParamError(
            "xy",
            xy,
            "the ray from the image point through O is parallel to the terrain plane π (the point lies on"
            " π's vanishing line); choose (x, y) off it",
        ) from None
    except GeometryError:
        raise ParamError(
            "xy",
            xy,
            "the ray from the image point through O meets the terrain plane π only behind the camera (the"
            " point lies beyond π's vanishing line); choose (x, y) on the terrain side of it",
        ) from None


def solve(values: Mapping[str, Any]) -> dict[str, Any]:
    """Forward (P given or default) or back (xy given); both sides in one JSON-ready dict."""
    nu, phi, c, Z0, theta, a, b = _args(values)
    XY = _ground_point(values)
    if XY is not None:
        t = analytic.ground_to_image(nu, phi, c, Z0, theta, a, b, XY)
        given = "P"
    else:
        t = analytic.image_to_ground(nu, phi, c, Z0, theta, a, b, values["xy"])
        given = "xy"
    return {
        "nu": nu,
        "phi": phi,
        "c": c,
        "Z0": Z0,
        "theta": theta,
        "a": a,
        "b": b,
        "k": t.k,
        "given": given,
        "P": list(t.P),
        "xy": [t.x, t.y],
        "P1": list(t.P1),
        "x1": t.x1,
        "y1": t.y1,
        "x": t.x,
        "y": t.y,
        "A": list(t.A),
        "B": list(t.B),
        "N_a": list(t.N_a),
    }


def _vec(v: list[float]) -> str:
    return "(" + ", ".join(f"{t:.6f}" for t in v) + ")"


def table(result: Mapping[str, Any]) -> str:
    """The transformation as an aligned table, the given side first."""
    ground = [("P (X, Y, Z) on π", _vec(result["P"]))]
    image = [
        ("P1 (X, Y, Z)", _vec(result["P1"])),
        ("(x1, y1)", _vec([result["x1"], result["y1"]])),
        ("(x, y)", _vec([result["x"], result["y"]])),
    ]
    rows = ground + image if result["given"] == "P" else image[::-1] + ground
    rows += [("k (eq. 8)", f"{result['k']:.6f}"), ("N_a", _vec(result["N_a"])), ("A", _vec(result["A"]))]
    head = (
        f"Hashish & Shebl (1989), §2.4, {'ground → image' if result['given'] == 'P' else 'image → ground'}: "
        f"ν = {result['nu']:g}°, φ = {result['phi']:g}°, c = {result['c']:.10g}, Z0 = {result['Z0']:g}, "
        f"θ = {result['theta']:g}°, π: Z = {result['a']:g}X + {result['b']:g}Y − k"
    )
    return head + "\n\n" + format_table(["quantity", "value"], [list(r) for r in rows])
