"""Abdel-Messih: eqs. (1)–(5), steps i)–v) against brute-force central projection, the NOTES
table, the conic type, and the ``monge solve abdel-messih`` parameters."""

from __future__ import annotations

import math

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from constructions.abdel_messih import analytic as am
from constructions.abdel_messih import solver
from constructions.params import resolve
from drafting.core.errors import ParamError, UserError

C, H, NU, N = 20.0, 100000.0, math.radians(45.0), 0.5

# NOTES.md: c = 20, ν = 45°, n = 1/2.
NOTES_TABLE = {
    2: (8.18182, 12.22222, 10.20202, 2.02020, 1.42134),
    6: (5.38462, 18.57143, 11.97802, 6.59341, 4.44750),
    10: (3.33333, 30.00000, 16.66667, 13.33333, 8.16497),
}


@pytest.mark.parametrize("r", sorted(NOTES_TABLE))
def test_notes_table_to_5_decimals(r: int) -> None:
    e = am.axes_map(C, NU, N, float(r))
    assert e.conic == "ellipse"
    got = (e.yA1, e.yA2, e.yM, e.a, e.b)
    for g, w in zip(got, NOTES_TABLE[r], strict=True):
        assert g is not None and abs(g - w) <= 0.5e-5 + 1e-12


@pytest.mark.parametrize(
    ("c", "h", "nu_deg", "n"),
    [(20.0, 100000.0, 45.0, 0.5), (15.3, 300000.0, 20.0, 2.0), (8.8, 50000.0, 70.0, 1.0)],
)
def test_h_form_and_n_form_agree(c: float, h: float, nu_deg: float, n: float) -> None:
    nu = math.radians(nu_deg)
    k = n * c / h  # ground cm → map cm
    for r in (0.5, 2.0, 0.6 * c / math.tan(nu)):
        g, m = am.axes_ground(c, h, nu, r), am.axes_map(c, nu, n, r)
        for name in ("yA1", "yA2", "yM", "xB", "a", "b"):
            gv, mv = getattr(g, name), getattr(m, name)
            assert gv is not None and mv is not None
            assert abs(gv * k - mv) <= 1e-9 * max(1.0, abs(mv)), name
        assert g.yM_image is not None and m.yM_image is not None
        assert g.xB_image is not None and m.xB_image is not None
        assert abs(g.yM_image - m.yM_image) <= 1e-9 and abs(g.xB_image - m.xB_image) <= 1e-9


@pytest.mark.parametrize(
    ("c", "h", "nu_deg", "n", "radii"),
    [
        (20.0, 100000.0, 45.0, 0.5, (1.0, 2.0, 6.0, 10.0, 15.0)),
        (15.3, 300000.0, 20.0, 2.0, (1.0, 5.0, 20.0)),
        (8.8, 50000.0, 70.0, 1.0, (0.5, 1.5, 2.5)),
    ],
)
def test_brute_force_projection_matches_steps(
    c: float, h: float, nu_deg: float, n: float, radii: tuple[float, ...]
) -> None:
    """3600 points of k′ projected through O to the ground and fitted: centre and axes to 1e-9."""
    nu = math.radians(nu_deg)
    for r in radii:
        e = am.axes_map(c, nu, n, r)
        assert e.conic == "ellipse" and e.yM is not None and e.a is not None and e.b is not None
        pts = am.project_circle_to_map(c, h, nu, n, r, samples=3600)
        assert pts.shape == (3600, 2)
        fit = am.fit_conic(pts)
        assert fit.kind == "ellipse" and fit.centre is not None
        assert fit.semi_axis_y is not None and fit.semi_axis_x is not None and fit.angle_deg is not None
        assert abs(fit.centre[0]) <= 1e-9
        assert abs(fit.centre[1] - e.yM) <= 1e-9
        assert abs(fit.semi_axis_y - e.a) <= 1e-9
        assert abs(fit.semi_axis_x - e.b) <= 1e-9
        assert abs(fit.angle_deg) <= 1e-9  # axes along y and x


def test_steps_points_correspond() -> None:
    """A1, A2 are the maps of the ends of the y′ diameter; B′ lies on k′ and B is its map."""
    r = 6.0
    g = am.axes_ground(C, H, NU, r)
    assert g.yA2 is not None and g.yM is not None and g.xB is not None and g.xB_image is not None
    assert g.yM_image is not None
    x1, y1 = am.image_of_ground_point(C, H, NU, 0.0, g.yA1)
    x2, y2 = am.image_of_ground_point(C, H, NU, 0.0, g.yA2)
    assert abs(x1) <= 1e-12 and abs(y1 + r) <= 1e-9
    assert abs(x2) <= 1e-12 and abs(y2 - r) <= 1e-9
    _xm, ym = am.image_of_ground_point(C, H, NU, 0.0, g.yM)
    assert abs(ym - g.yM_image) <= 1e-9
    xb, yb = am.image_of_ground_point(C, H, NU, g.xB, g.yM)
    assert abs(xb - g.xB_image) <= 1e-9 and abs(math.hypot(xb, yb) - r) <= 1e-9


@settings(max_examples=300, deadline=None)
@given(
    st.floats(5.0, 50.0),
    st.floats(1e3, 1e6),
    st.floats(1.0, 80.0),
    st.floats(-2.0, 2.0),
    st.floats(-2.0, 2.0),
)
def test_eqs_1_to_4_against_vector_projection(c: float, h: float, nu_deg: float, u: float, w: float) -> None:
    nu = math.radians(nu_deg)
    x, y = u * h, w * h
    assume(h * math.cos(nu) + y * math.sin(nu) > 0.05 * math.hypot(h, y))  # in front of the camera
    xi, yi = am.image_of_ground_point(c, h, nu, x, y)
    assert abs(am.eq1_image_y(y, c, h, nu) - yi) <= 1e-9 * max(1.0, abs(yi))
    assert abs(am.eq2_image_x(x, y, c, h, nu) - xi) <= 1e-9 * max(1.0, abs(xi))
    assert abs(am.eq3_ground_y(yi, c, h, nu) - y) <= 1e-9 * max(h, abs(y))
    assert abs(am.eq4_ground_x(xi, y, c, h, nu) - x) <= 1e-9 * max(h, abs(x))


@pytest.mark.parametrize("nu_deg", [10.0, 45.0, 75.0])
def test_eq5_against_projected_ray_points(nu_deg: float) -> None:
    """Points of the map ray from H at angle θ project onto the image ray at θ′ of eq. (5)."""
    nu = math.radians(nu_deg)
    yH = H * math.tan(nu)
    reach = 0.5 * (yH + H / math.tan(nu))  # stay in front of the vanishing line y = −h cot ν
    for theta_deg in range(0, 360, 15):
        t = math.radians(theta_deg)
        want = am.eq5_image_angle(t, nu)
        assert abs(want - t) < math.pi / 2
        for s in (0.01, 0.3, 1.0):
            x, y = s * reach * math.sin(t), yH + s * reach * math.cos(t)
            xi, yi = am.image_of_ground_point(C, H, nu, x, y)
            got = math.atan2(xi, yi)
            assert abs((got - want + math.pi) % (2 * math.pi) - math.pi) <= 1e-9
            # tan θ′ = sec ν tan θ, where defined
            if abs(math.cos(t)) > 1e-6:
                assert abs(math.tan(got) - math.tan(t) / math.cos(nu)) <= 1e-9 * max(1.0, abs(math.tan(got)))


def test_conic_type_at_and_beyond_the_limit() -> None:
    limit = C / math.tan(NU)  # c cot ν = 20
    assert am.conic_type(C, NU, 0.999 * limit) == "ellipse"
    assert am.conic_type(C, NU, limit) == "parabola"
    assert am.conic_type(C, NU, limit * (1 + 1e-12)) == "parabola"
    assert am.conic_type(C, NU, 1.001 * limit) == "hyperbola"
    e = am.axes_map(C, NU, N, limit)
    assert e.conic == "parabola" and e.yA2 is None and e.a is None and e.b is None
    assert abs(e.yA1) <= 1e-12  # A1 falls on the nadir for ν = 45°, r′ = c
    # brute force agrees: the fitted conic's discriminant B² − 4AC
    for r, kind in ((0.9 * limit, "ellipse"), (limit, "parabola"), (1.25 * limit, "hyperbola")):
        pts = am.project_circle_to_map(C, H, NU, N, r, min_depth=1e-3)
        assert am.fit_conic(pts).kind == kind
        assert am.conic_type(C, NU, r) == kind


# --- the solver module -----------------------------------------------------------------------------


def _values(**overrides: str) -> dict:
    values = resolve(solver.SPECS, overrides)
    solver.validate(values)
    return values


def test_default_json_shape() -> None:
    out = solver.solve(_values())
    assert set(out) == {"ellipses", "rays", "map_scale"}
    assert out["map_scale"] == "1:10000"
    assert [e["r_image"] for e in out["ellipses"]] == [float(i) for i in range(1, 10)]
    keys = {"r_image", "r_corrected", "yA1", "yA2", "yM", "yM_image", "xB_image", "a", "b", "conic"}
    for e in out["ellipses"]:
        assert set(e) == keys and e["conic"] == "ellipse" and e["r_corrected"] == e["r_image"]
    assert len(out["rays"]) == 36
    assert set(out["rays"][0]) == {"theta_map_deg", "theta_image_deg"}
    by_theta = {r["theta_map_deg"]: r["theta_image_deg"] for r in out["rays"]}
    for fixed in (0.0, 90.0, 180.0, 270.0):
        assert abs(by_theta[fixed] - fixed) <= 1e-9
    assert abs(by_theta[10.0] - 14.00194) <= 0.5e-5
    two = out["ellipses"][1]
    assert abs(two["yA1"] - 8.18182) <= 0.5e-5 and abs(two["b"] - 1.42134) <= 0.5e-5
    text = solver.table(out)
    assert "1:10000" in text and "ellipse" in text


def test_non_ellipse_radii_are_reported_not_dropped() -> None:
    out = solver.solve(_values(radii="19,20,25"))
    kinds = [e["conic"] for e in out["ellipses"]]
    assert kinds == ["ellipse", "parabola", "hyperbola"]
    for e in out["ellipses"][1:]:
        assert e["yA1"] is not None
        assert all(e[k] is None for k in ("yA2", "yM", "yM_image", "xB_image", "a", "b"))
    assert "parabola" in solver.table(out) and "hyperbola" in solver.table(out)


def test_distortion_correction_and_exaggeration() -> None:
    from constructions.abdel_messih import distortion

    table = distortion.load("aviogon-infrared-laboratory")
    out = solver.solve(_values(distortion="aviogon-infrared-laboratory", exaggerate="10", radii="6"))
    e = out["ellipses"][0]
    dr = table(6.0)
    assert abs(dr - (-0.024)) <= 1e-12  # the 60 mm row: −240 µm
    assert abs(e["r_corrected"] - (6.0 - 10 * dr)) <= 1e-12
    want = am.axes_map(C, NU, N, 6.0 - 10 * dr)
    assert abs(e["a"] - want.a) <= 1e-12 and abs(e["b"] - want.b) <= 1e-12


def test_map_scale_text() -> None:
    assert solver.solve(_values(h="50000", radii="1"))["map_scale"] == "1:5000"
    assert solver.solve(_values(n="0.3", radii="1"))["map_scale"] == "1:16666.7"


@pytest.mark.parametrize(
    ("overrides", "key", "pieces"),
    [
        ({"c": "0"}, "c", ["c=0", "> 0"]),
        ({"h": "-1"}, "h", ["h=-1", "> 0"]),
        ({"n": "0"}, "n", ["n=0", "> 0"]),
        ({"nu": "0"}, "nu", ["nu=0", "(0°, 90°)"]),
        ({"nu": "90"}, "nu", ["nu=90", "(0°, 90°)"]),
        ({"radii": "1,-2,3"}, "radii", ["radii=1,-2,3", "> 0", "-2"]),
        ({"radii": "0"}, "radii", ["radii=0", "> 0"]),
        ({"radii": "1,x"}, "radii", ["numbers"]),
        ({"exaggerate": "0"}, "exaggerate", ["exaggerate=0", "> 0"]),
        ({"rays": "nan"}, "rays", ["finite"]),
        ({"distortion": "no-such-table"}, "distortion", ["distortion=no-such-table", "no such file"]),
        (
            {"distortion": "usgs-osl3221-wild-rc30-uag", "radii": "5,13"},
            "radii",
            ["13", "outside the distortion table", "12.882"],
        ),
        (
            {"distortion": "aviogon-infrared-laboratory", "radii": "15", "exaggerate": "400"},
            "exaggerate",
            ["exaggerate=400", "≤ 0"],
        ),
    ],
)
def test_validation_messages(overrides: dict[str, str], key: str, pieces: list[str]) -> None:
    with pytest.raises(UserError) as info:
        _values(**overrides)
    assert isinstance(info.value, ParamError) and info.value.key == key
    msg = str(info.value)
    assert "\n" not in msg
    for piece in pieces:
        assert piece in msg


def test_solver_module_imports_no_numpy_or_renderer() -> None:
    import subprocess
    import sys

    code = (
        "import sys, constructions.abdel_messih.solver;"
        "print(sorted(m for m in ('svgwrite', 'cairosvg', 'shapely', 'numpy') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
