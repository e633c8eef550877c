"""Hashish & Shebl (1989): closed forms vs vector geometry, the paper's numbers, the errata,
and the validation of ``monge solve hashish-shebl`` parameters."""

from __future__ import annotations

import math
from collections.abc import Sequence

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from constructions.hashish_shebl import analytic as hs
from constructions.hashish_shebl import errata, solver
from constructions.params import resolve
from drafting.core.errors import NoIntersection, ParamError

NU, PHI, P, Z0, XY = 60.0, 40.0, (40.0, 30.0, 42.5), 45.0, (8.1, -16.4)
nu, phi = math.radians(NU), math.radians(PHI)


def close(a: float, b: float, scale: float = 1.0, tol: float = 1e-9) -> bool:
    return abs(a - b) <= tol * max(1.0, scale, abs(a), abs(b))


def assert_vec_close(a: Sequence[float], b: Sequence[float], scale: float = 1.0, tol: float = 1e-9) -> None:
    __tracebackhide__ = True
    assert len(a) == len(b)
    for p, q in zip(a, b, strict=True):
        assert close(p, q, scale, tol), f"{a} != {b} (tol {tol})"


def angle_diff_deg(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


@pytest.fixture(scope="module")
def exact() -> hs.Solution:
    return hs.solve_vector(NU, PHI, P, Z0, XY)


# --- closed forms vs vector geometry, over random valid configurations --------------------------


@st.composite
def configurations(
    draw: st.DrawFn,
) -> tuple[float, float, tuple[float, float, float], float, tuple[float, float]]:
    nu_d = draw(st.floats(5.0, 85.0))
    phi_d = draw(st.floats(max(5.0, 91.0 - nu_d), 90.0))  # ν + φ ≥ 91°: a margin over the limit
    z0 = draw(st.floats(1.0, 1000.0))
    X = draw(st.floats(-1000.0, 1000.0))
    Y = draw(st.floats(-1000.0, 1000.0))
    Zp = draw(st.floats(-1000.0, z0 - 0.01))  # below the camera
    r = draw(st.floats(0.1, 100.0))
    psi = draw(st.floats(-math.pi, math.pi))
    Pp = (X, Y, Zp)
    H, E, size = hs.depth_and_offset(nu_d, phi_d, Pp, z0)
    # In front of the camera, clearly off its axis and clearly off the plane through O parallel
    # to ρ: elsewhere c = rH/E is near 0 or ∞ and tolerances lose their meaning.
    assume(0.05 * size < H and 0.05 * size < E)
    return nu_d, phi_d, Pp, z0, (r * math.cos(psi), r * math.sin(psi))


@settings(max_examples=500, deadline=None)
@given(configurations())
def test_closed_forms_agree_with_vector_geometry(cfg) -> None:
    nu_d, phi_d, Pp, z0, xy = cfg
    v = hs.solve_vector(nu_d, phi_d, Pp, z0, xy)
    f = hs.solve_closed_form(nu_d, phi_d, Pp, z0, xy)
    L = max(v.c, v.r, v.OP1, abs(z0))
    for name in ("c", "x1", "y1", "r", "E", "H", "OP1"):
        assert close(getattr(f, name), getattr(v, name), L), name
    for name in ("P1", "A", "B", "axis", "x1_axis", "y1_axis"):
        assert_vec_close(getattr(f, name), getattr(v, name), L)
    assert angle_diff_deg(f.theta_deg, v.theta_deg) <= 1e-9 * 360
    assert angle_diff_deg(f.alpha_deg, v.alpha_deg) <= 1e-9 * 360

    n, p = math.radians(nu_d), math.radians(phi_d)
    c = v.c
    # eq. 15 (via ρ, given c) and eq. 24 (via the cylinder, given r) give the same P1
    assert_vec_close(hs.eq15_P1(n, p, Pp, z0, c), v.P1, L)
    # eqs. 19 (c) and 26 (r) give the same y1; eq. 20 and eq. 21 the same x1
    assert close(hs.eq19_y1(n, p, Pp, z0, c), v.y1, L)
    assert close(hs.eq20_x1(v.r, v.y1, 1 if v.x1 >= 0 else -1), hs.eq21_x1(n, p, Pp, z0, c), L, 1e-7)
    # eq. 18 |y1|, eq. 13 (P1 on ρ), eq. 23 (P1 on the cylinder ε)
    assert close(hs.eq18_y1_abs(n, p, c, z0, v.P1), abs(v.y1), L)
    assert close(hs.eq13_image_plane(n, p, c, z0, v.P1), 0.0, L)
    assert close(hs.eq23_cylinder(n, p, z0, v.P1), v.r**2, L * L)
    # eq. 16 direction ratios are parallel to A→B, with |(α2, β2, γ2)| = tan ν
    d16 = hs.eq16_y1_axis(n, p)
    assert close(math.hypot(*d16), math.tan(n), math.tan(n))
    assert_vec_close([q / math.tan(n) for q in d16], v.y1_axis)
    # eq. 22 with θ from eq. 27 gives back the (x, y) we started from
    x, y = hs.eq22_xy(n, p, Pp, z0, c, math.radians(f.theta_deg))
    assert close(x, xy[0], L) and close(y, xy[1], L)
    # the image lies beyond O: Z_P1 > Z0 for P below the camera (§3.1 step 1)
    assert v.P1[2] > z0
    assert c > 0


@settings(max_examples=200, deadline=None)
@given(configurations())
def test_rotation_of_eq22_matches_x1_y1(cfg) -> None:
    """§2.4.iii: x = x1 cos θ + y1 sin θ, y = y1 cos θ − x1 sin θ for the solved θ."""
    nu_d, phi_d, Pp, z0, xy = cfg
    v = hs.solve_vector(nu_d, phi_d, Pp, z0, xy)
    t = math.radians(v.theta_deg)
    assert close(v.x1 * math.cos(t) + v.y1 * math.sin(t), xy[0], v.r)
    assert close(v.y1 * math.cos(t) - v.x1 * math.sin(t), xy[1], v.r)


# --- the worked example ------------------------------------------------------------------------

# NOTES.md, "exact (vector geometry)" column, to its printed decimals.
NOTES_EXACT = {
    "c": 24.97575,
    "P1": (-24.73499, -18.55124, 46.54594),
    "x1": 13.22631,
    "y1": -12.63466,
    "theta_deg": 20.02570,
    "A": (-10.08897, -19.13254, 57.48788),
    "B": (0.0, 0.0, 94.95151),
    "alpha_deg": 36.21757,
    "OP1": 30.95736,
    "r": 18.29125,
}


@pytest.mark.parametrize("name", sorted(NOTES_EXACT))
def test_notes_exact_values(exact: hs.Solution, name: str) -> None:
    want = NOTES_EXACT[name]
    got = getattr(exact, name)
    if isinstance(want, tuple):
        for g, w in zip(got, want, strict=True):
            assert abs(g - w) <= 0.5e-5 + 1e-12
    else:
        assert abs(got - want) <= 0.5e-5 + 1e-12


def test_notes_theta_in_dms(exact: hs.Solution) -> None:
    assert solver.dms(exact.theta_deg) == "20°01′32.5″"


def test_worked_example_internally_consistent(exact: hs.Solution) -> None:
    """The closed forms and the vector geometry agree to 1e-9 on the paper's own data."""
    f = hs.solve_closed_form(NU, PHI, P, Z0, XY)
    for name in ("c", "x1", "y1", "theta_deg", "r", "E", "H", "alpha_deg", "OP1"):
        assert abs(getattr(f, name) - getattr(exact, name)) <= 1e-9, name
    for name in ("P1", "A", "B"):
        assert_vec_close(getattr(f, name), getattr(exact, name))
    assert abs(exact.x1**2 + exact.y1**2 - exact.r**2) <= 1e-9
    # NOTES on Fig. 5: |OP1| = r / sin α, c = r cot α
    a = math.radians(exact.alpha_deg)
    assert abs(exact.OP1 - exact.r / math.sin(a)) <= 1e-9
    assert abs(exact.c - exact.r / math.tan(a)) <= 1e-9


def test_paper_analytical_column(exact: hs.Solution) -> None:
    ana = solver.PAPER["analytical"]
    assert abs(exact.c - ana["c"]) <= 0.005
    for g, w in zip(exact.P1, ana["P1"], strict=True):
        assert abs(g - w) <= 0.005
    assert abs(exact.x1 - ana["x1"]) <= 0.005
    assert abs(exact.y1 - ana["y1"]) <= 0.005
    # θ to ±0.25°: with (x, y) given to ±0.05, θ is only known within 19.82°–20.24°
    assert abs(exact.theta_deg - ana["theta_deg"]) <= 0.25


def test_paper_graphical_column_within_drawing_accuracy(exact: hs.Solution) -> None:
    gra = solver.PAPER["graphical"]
    assert abs(exact.c - gra["c"]) <= 0.1
    for g, w in zip(exact.P1, gra["P1"], strict=True):
        assert abs(g - w) <= 0.1
    assert abs(exact.x1 - gra["x1"]) <= 0.1 and abs(exact.y1 - gra["y1"]) <= 0.1
    assert abs(exact.theta_deg - gra["theta_deg"]) <= 0.25


def test_theta_uncertainty_from_rounded_xy() -> None:
    """NOTES: with x, y known to ±0.05, θ may lie anywhere in about 19.82°–20.24°."""
    thetas = [
        hs.solve_vector(NU, PHI, P, Z0, (XY[0] + dx, XY[1] + dy)).theta_deg
        for dx in (-0.05, 0.0, 0.05)
        for dy in (-0.05, 0.0, 0.05)
    ]
    assert 19.81 < min(thetas) < 19.83 and 20.23 < max(thetas) < 20.25
    assert min(thetas) < solver.PAPER["analytical"]["theta_deg"] < max(thetas)


def test_rejected_roots_documented() -> None:
    rej = hs.rejected_roots(NU, PHI, P, Z0, XY)
    assert round(rej.c_other_axis, 3) == 2.989
    other = hs.solve_vector(NU, PHI, P, Z0, XY, sign=-1)
    assert abs(other.c - rej.c_other_axis) <= 1e-9
    # the cylinder's other point lies between O and P (terrain side, below O)
    assert_vec_close(rej.P1_other_cylinder, (24.73499, 18.55124, 43.45406), tol=1e-6)
    assert rej.P1_other_cylinder[2] < Z0


# --- errata: the printed form fails, the corrected form holds --------------------------------------


def test_erratum_eq4_gamma() -> None:
    a, b, k = 2.0, 1.5, 3.0
    V, T, M = (0.0, k / b, 0.0), (0.0, 0.0, -k), (k / a, 0.0, 0.0)
    VT = [t - v for t, v in zip(T, V, strict=True)]
    VM = [m - v for m, v in zip(M, V, strict=True)]
    true = math.acos(sum(p * q for p, q in zip(VT, VM, strict=True)) / math.hypot(*VT) / math.hypot(*VM))
    assert abs(hs.eq4_gamma(a, b) - true) <= 1e-12
    assert abs(errata.printed_eq4_gamma(a, b) - true) > 0.01
    # eq. 2 (the sides) and eq. 3 (law of cosines) are right: they give the corrected eq. 4
    VMl, VTl, MTl = hs.eq2_trace_triangle(a, b, k)
    assert abs(VMl - math.hypot(*VM)) <= 1e-12 and abs(VTl - math.hypot(*VT)) <= 1e-12
    assert abs(MTl**2 - (VTl**2 + VMl**2 - 2 * VTl * VMl * math.cos(true))) <= 1e-9


def test_erratum_eq6_VNa() -> None:
    a, b = 0.1, 0.2
    k = hs.eq8_k(nu, phi, Z0, a, b)
    Na = hs.nadir_axis_point(nu, phi, Z0)
    V = (0.0, k / b, 0.0)
    T = (0.0, 0.0, -k)
    true = sum((p - q) ** 2 for p, q in zip(Na, V, strict=True))
    assert abs(hs.eq6_VNa_squared(nu, phi, Z0, k, b) - true) <= 1e-9 * true
    gamma = hs.eq4_gamma(a, b)
    assert abs(errata.printed_eq6_VNa_squared(nu, phi, Z0, k, b, gamma) - true) > 1.0
    # eq. 5 holds, and eq. 7 (law of cosines at V) closes with the corrected eqs. 4 and 6
    TNa2 = sum((p - q) ** 2 for p, q in zip(Na, T, strict=True))
    assert abs(hs.eq5_TNa_squared(nu, Z0, k) - TNa2) <= 1e-9 * TNa2
    VT = hs.eq2_trace_triangle(a, b, k)[1]
    VNa = math.sqrt(true)
    assert abs(TNa2 - (true + VT**2 - 2 * VNa * VT * math.cos(gamma))) <= 1e-9 * TNa2


def test_eq8_plane_passes_through_Na() -> None:
    for a, b in [(0.0, 0.0), (0.1, 0.2), (-0.3, 0.05)]:
        Na = hs.nadir_axis_point(nu, phi, Z0)
        assert abs(hs.eq9_Z(nu, phi, Z0, a, b, Na[0], Na[1]) - Na[2]) <= 1e-12


def test_erratum_eq14_parameter_range(exact: hs.Solution) -> None:
    """Eq. 14 says 0 ≤ t ≤ ∞, but P1 (eq. 15) has t = −c/H < 0: it lies beyond O."""
    t = -exact.c / hs.eq15_H(nu, phi, P, Z0)
    assert t < 0
    assert_vec_close(hs.eq14_line_OP(P, Z0, t), exact.P1)


def test_erratum_eq15_fraction_bar(exact: hs.Solution) -> None:
    """Read literally, the printed fraction is 1 and H = X_P: P1 then misses ρ (eq. 13)."""
    c = exact.c
    H_literal = P[0]
    P1_literal = (-c * P[0] / H_literal, -c * P[1] / H_literal, Z0 + c * (Z0 - P[2]) / H_literal)
    assert abs(hs.eq13_image_plane(nu, phi, c, Z0, P1_literal)) > 0.2  # 0.243 off ρ
    assert abs(hs.eq13_image_plane(nu, phi, c, Z0, hs.eq15_P1(nu, phi, P, Z0, c))) <= 1e-12
    assert abs(hs.eq15_H(nu, phi, P, Z0) - exact.H) <= 1e-12


def test_erratum_eq18_XA(exact: hs.Solution) -> None:
    c, A, P1 = exact.c, exact.A, exact.P1
    a2, b2, g2 = hs.eq16_y1_axis(nu, phi)
    norm = math.sqrt(a2 * a2 + b2 * b2 + g2 * g2)
    printed = abs(a2 * (A[0] - P1[0]) + b2 * (A[1] - P1[1]) + g2 * (A[0] - P1[2])) / norm
    assert abs(printed - abs(exact.y1)) > 1.0
    assert abs(hs.eq18_y1_abs(nu, phi, c, Z0, P1) - abs(exact.y1)) <= 1e-9


def test_erratum_eq21_root(exact: hs.Solution) -> None:
    assert abs(errata.printed_eq21_x1(nu, phi, P, Z0, exact.c) - 13.226) > 1.0
    assert abs(hs.eq21_x1(nu, phi, P, Z0, exact.c) - exact.x1) <= 1e-9


def test_erratum_eq22_cos_theta(exact: hs.Solution) -> None:
    t = math.radians(exact.theta_deg)
    xp, _ = errata.printed_eq22_xy(nu, phi, P, Z0, exact.c, t)
    assert abs(xp - XY[0]) > 1.0
    x, y = hs.eq22_xy(nu, phi, P, Z0, exact.c, t)
    assert abs(x - XY[0]) <= 1e-9 and abs(y - XY[1]) <= 1e-9


def test_erratum_eq24_cos_phi(exact: hs.Solution) -> None:
    Ep = errata.printed_eq24_E(nu, phi, P, Z0)
    assert abs(Ep - exact.E) > 0.5
    assert abs(exact.r * exact.H / Ep - 24.975) > 0.5  # eq. 25 with it misses the paper's c
    assert abs(hs.eq24_E(nu, phi, P, Z0) - exact.E) <= 1e-9
    assert abs(hs.eq25_c(nu, phi, P, Z0, exact.r) - exact.c) <= 1e-9


def test_erratum_eq24_sign_and_step1(exact: hs.Solution) -> None:
    """The printed + is the rejected root; §3.1 step 1's "Zp > Z0" means Z_P1 > Z0."""
    printed = errata.printed_eq24_P1(nu, phi, P, Z0, exact.r)
    assert printed[2] < Z0  # between O and P: not the image
    assert abs(hs.eq13_image_plane(nu, phi, exact.c, Z0, printed)) > 1.0
    image = hs.eq24_P1(nu, phi, P, Z0, exact.r)
    assert_vec_close(image, exact.P1)
    assert image[2] > Z0 and not P[2] > Z0  # Z_P1 > Z0 holds; Z_P > Z0 does not


def test_erratum_eq26(exact: hs.Solution) -> None:
    printed = errata.printed_eq26_y1(nu, phi, P, Z0, exact.r)
    assert abs(abs(printed) - 12.634) > 1.0
    assert abs(hs.eq26_y1(nu, phi, P, Z0, exact.r) - exact.y1) <= 1e-9
    assert abs(abs(hs.eq26_y1(nu, phi, P, Z0, exact.r)) - 12.634) <= 0.005


def test_erratum_eq27_quadrant(exact: hs.Solution) -> None:
    """sin⁻¹ cannot tell θ from 180° − θ: with a swing of 150° it answers 30°."""
    t = math.radians(150.0)
    x = exact.x1 * math.cos(t) + exact.y1 * math.sin(t)
    y = exact.y1 * math.cos(t) - exact.x1 * math.sin(t)
    s = hs.solve_vector(NU, PHI, P, Z0, (x, y))
    assert abs(s.theta_deg - 150.0) <= 1e-9
    assert abs(math.degrees(errata.printed_eq27_theta(x, y, s.x1, s.y1)) - 30.0) <= 1e-9
    assert abs(math.degrees(hs.eq27_theta(x, y, s.x1, s.y1)) - 150.0) <= 1e-9
    # in the worked example both forms agree (θ < 90°)
    assert abs(math.degrees(errata.printed_eq27_theta(*XY, exact.x1, exact.y1)) - exact.theta_deg) <= 1e-9


def test_erratum_paper_theta_below_its_own_x1_y1() -> None:
    """The paper's 19°59′53″ is 1′40″ below θ from its own rounded x1, y1 by its eq. 27.

    (The rounded x1, y1 are not exactly at distance r, so the atan2 form gives 1′42.5″.)
    """
    ana = solver.PAPER["analytical"]
    own = math.degrees(errata.printed_eq27_theta(*XY, ana["x1"], ana["y1"]))
    assert abs((own - ana["theta_deg"]) * 3600 - 100) <= 1.0
    both = math.degrees(hs.eq27_theta(*XY, ana["x1"], ana["y1"]))
    assert abs((both - ana["theta_deg"]) * 3600 - 102.5) <= 0.5


def test_erratum_paper_Z_P1_rounding(exact: hs.Solution) -> None:
    """Z_P1 = 46.549: the paper's rounded X, Y put into eq. 13 give 46.5486; on OP it is 46.546."""
    X, Y, Zpaper = solver.PAPER["analytical"]["P1"]
    s = hs.axis_x_ratio(nu, phi)
    Z_plane = (X * s + Y * math.cos(phi) + Z0 * math.cos(nu) + exact.c) / math.cos(nu)
    assert round(Z_plane, 4) == 46.5486
    assert round(Z_plane, 3) == Zpaper
    assert round(exact.P1[2], 3) == 46.546
    assert abs(exact.P1[2] - Zpaper) > 0.0025  # not a rounding of the exact value


def test_erratum_step5_gives_P1_not_A(exact: hs.Solution) -> None:
    """§3.2 step 5: ε ∩ OP is P1; A is on the axis (distance 0 from it, not r) and off OP."""
    assert abs(hs.eq23_cylinder(nu, phi, Z0, exact.P1) - exact.r**2) <= 1e-9
    assert abs(hs.eq23_cylinder(nu, phi, Z0, exact.A)) <= 1e-9
    d = (P[0], P[1], P[2] - Z0)
    OA = (exact.A[0], exact.A[1], exact.A[2] - Z0)
    cross = (d[1] * OA[2] - d[2] * OA[1], d[2] * OA[0] - d[0] * OA[2], d[0] * OA[1] - d[1] * OA[0])
    assert math.hypot(*cross) / math.hypot(*d) > 1.0  # A is not on the line OP


def test_no_real_generator_raises() -> None:
    with pytest.raises(NoIntersection, match="share no real generator"):
        hs.axis_x_ratio(math.radians(30), math.radians(40))


# --- parameter validation of the solver module -------------------------------------------------------


def _validate(**overrides: str) -> None:
    values = resolve(solver.SPECS, overrides)
    solver.validate(values)


@pytest.mark.parametrize(
    ("overrides", "key", "pieces"),
    [
        ({"nu": "0"}, "nu", ["nu=0", "(0°, 90°)"]),
        ({"nu": "90"}, "nu", ["nu=90", "(0°, 90°)"]),
        ({"phi": "0"}, "phi", ["phi=0", "(0°, 90°]"]),
        ({"phi": "91"}, "phi", ["phi=91", "(0°, 90°]"]),
        (
            {"nu": "30", "phi": "40"},
            "phi",
            [
                "cones Γ1 (ν = 30°) and Γ2 (φ = 40°) share no real generator",
                "ν + φ = 70° < 90°",
                "choose ν + φ > 90° (at ν + φ = 90° it solves but cannot be drawn)",
            ],
        ),
        ({"Z0": "0"}, "Z0", ["Z0=0", "> 0"]),
        ({"Z0": "-5"}, "Z0", ["Z0=-5", "> 0"]),
        ({"P": "-40,-30,50"}, "P", ["P=-40,-30,50", "behind the camera", "c would be ≤ 0"]),
        ({"P": "0,0,45"}, "P", ["P=0,0,45", "camera axis"]),
        (
            {"P": f"{10 * hs.camera_axis(60, 40)[0]!r},{10 * hs.camera_axis(60, 40)[1]!r},{45 - 5}"},
            "P",
            ["camera axis"],
        ),
        ({"xy": "0,0"}, "xy", ["xy=0,0", "r = √(x² + y²) = 0"]),
        ({"P": "1,2"}, "P", ["P=1,2", "3 comma-separated numbers"]),
        ({"nu": "nan"}, "nu", ["nu=nan", "finite"]),
    ],
)
def test_validation_messages(overrides: dict[str, str], key: str, pieces: list[str]) -> None:
    with pytest.raises(ParamError) as info:
        _validate(**overrides)
    assert info.value.key == key
    msg = str(info.value)
    assert "\n" not in msg
    for piece in pieces:
        assert piece in msg


def test_limit_nu_plus_phi_90_is_valid() -> None:
    _validate(nu="50", phi="40")
    v = resolve(solver.SPECS, {"nu": "50", "phi": "40"})
    s = hs.solve_vector(v["nu"], v["phi"], v["P"], v["Z0"], v["xy"])
    assert s.axis[0] == 0.0 and s.c > 0


def test_solver_json_keys_and_paper_only_for_defaults() -> None:
    values = resolve(solver.SPECS)
    solver.validate(values)
    out = solver.solve(values)
    for key in ("c", "P1", "x1", "y1", "theta_deg", "A", "B", "r", "paper", "nu", "phi", "P", "Z0", "xy"):
        assert key in out
    assert out["paper"]["analytical"]["c"] == 24.975
    assert len(out["P1"]) == 3
    other = resolve(solver.SPECS, {"xy": "8,-16"})
    assert solver.solve(other)["paper"] is None
    text = solver.table(out)
    assert "24.97575" in text and "19°59′53″" in text


def test_solver_module_imports_no_renderer() -> None:
    import subprocess
    import sys

    code = (
        "import sys, constructions.hashish_shebl.solver, constructions.hashish_shebl.transform;"
        "print(sorted(m for m in ('svgwrite', 'cairosvg', 'shapely', 'numpy') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
