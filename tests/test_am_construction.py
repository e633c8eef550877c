"""Abdel-Messih drafted with the kernel: steps i)–v) and the rays of eq. (5), graphical = analytic."""

from __future__ import annotations

import ast
import importlib.util
import math
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.abdel_messih import analytic as am
from constructions.abdel_messih import check, construction, scratch, solver
from constructions.abdel_messih.construction import Given, solve
from constructions.params import resolve
from drafting.core.errors import GeometryError, ParamError
from drafting.dg.monge import MongeFrame
from drafting.tools.steps import readings

C, NU, N = 20.0, 45.0, 0.5
DEFAULTS = resolve(solver.SPECS, {})
# NOTES.md: c = 20, ν = 45°, n = 1/2 — y_A1, y_A2, y_M, a (along y), b (x_B)
NOTES_TABLE = {
    2: (8.18182, 12.22222, 10.20202, 2.02020, 1.42134),
    6: (5.38462, 18.57143, 11.97802, 6.59341, 4.44750),
    10: (3.33333, 30.00000, 16.66667, 13.33333, 8.16497),
}
KEYS = ("yA1", "yA2", "yM", "yM_image", "xB_image", "xB", "a", "b")


def _analytic(c: float, nu: float, n: float, r: float) -> am.EllipseAxes:
    return am.axes_map(c, math.radians(nu), n, r)


def _agree(gr: dict[str, object], an: am.EllipseAxes, rel: float = 1e-9) -> None:
    size = max(1.0, *(abs(float(v)) for v in (getattr(an, k) for k in KEYS) if v is not None))
    assert gr["conic"] == an.conic
    for k in KEYS:
        want = getattr(an, k)
        got = gr[k]
        if want is None:
            assert got is None, k
        else:
            assert got == pytest.approx(want, abs=rel * size), k


# -- layering -----------------------------------------------------------------------------------


def _imports(module: str) -> set[str]:
    spec = importlib.util.find_spec(module)
    assert spec is not None and spec.origin is not None
    tree = ast.parse(Path(spec.origin).read_text(encoding="utf-8"))
    out: set[str] = set()
    package = module if spec.submodule_search_locations else module.rpartition(".")[0]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[: len(parts) - node.level + 1] + ([base] if base else []))
            out.add(base)
            out.update(f"{base}.{a.name}" for a in node.names)
    return out


def _is_module(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except (ModuleNotFoundError, AttributeError):  # ``pkg.module.function``
        return False


def test_construction_never_reaches_the_analytic_module() -> None:
    """Walk the project imports from construction.py: neither analytic.py nor solver.py is reached."""
    seen: set[str] = set()
    todo = ["constructions.abdel_messih.construction"]
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        for dep in _imports(m):
            if dep.split(".")[0] in ("constructions", "drafting", "plates") and _is_module(dep):
                todo.append(dep)
    assert "constructions.abdel_messih.analytic" not in seen
    assert "constructions.abdel_messih.solver" not in seen
    assert "constructions.abdel_messih.distortion" in seen  # the data, allowed


# -- steps i)–v) --------------------------------------------------------------------------------------


@pytest.mark.parametrize("scale", [1.0, 0.5, 2.0, 3.852])
def test_paper_defaults_graphical_equals_analytic(scale: float) -> None:
    frame = MongeFrame(120.0, 160.0, 330.0, scale)
    for r in range(1, 10):
        _, gr = solve(Given(C, NU, N, float(r)), frame)
        _agree(gr, _analytic(C, NU, N, float(r)))


@pytest.mark.parametrize("r", sorted(NOTES_TABLE))
def test_notes_table_to_5_decimals_from_the_sheet(r: int) -> None:
    gr = construction.axes(Given(C, NU, N, float(r)))
    got = (gr["yA1"], gr["yA2"], gr["yM"], gr["a"], gr["b"])
    for g, w in zip(got, NOTES_TABLE[r], strict=True):
        assert round(float(g), 5) == pytest.approx(w, abs=1e-12)  # type: ignore[arg-type]


@settings(max_examples=100, deadline=None)
@given(
    c=st.floats(5.0, 40.0),
    nu=st.floats(3.0, 80.0),
    n=st.floats(0.1, 5.0),
    f=st.floats(0.02, 0.95),
)
def test_graphical_equals_analytic(c: float, nu: float, n: float, f: float) -> None:
    r = f * c / math.tan(math.radians(nu))
    _, gr = solve(Given(c, nu, n, r), MongeFrame(200.0, 150.0, 300.0, n * c / 5.0))
    _agree(gr, _analytic(c, nu, n, r))


@pytest.mark.parametrize(("r", "kind"), [(20.0, "parabola"), (25.0, "hyperbola"), (40.0, "hyperbola")])
def test_non_ellipse_radii_are_named_not_dropped(r: float, kind: str) -> None:
    steps, gr = solve(Given(C, NU, N, r, theta=30.0), construction.SCRATCH)
    an = _analytic(C, NU, N, r)
    assert an.conic == kind and gr["conic"] == kind
    assert gr["yA1"] == pytest.approx(an.yA1, abs=1e-9)
    assert all(gr[k] is None for k in KEYS if k != "yA1")
    assert kind in steps[2].text and "A₁" in steps[2].labelled()
    assert [s.number for s in steps] == [1, 2, 3, 4]  # the ray follows as step 4
    assert gr["theta_image_deg"] == pytest.approx(
        math.degrees(am.eq5_image_angle(math.radians(30.0), math.radians(NU))), abs=1e-9
    )


def test_distortion_builds_the_ellipse_of_the_undisplaced_circle() -> None:
    """IV: to k′ of radius r′ corresponds the ellipse of e′, radius r′ − Δr′."""
    steps, gr = solve(Given(C, NU, N, 6.0, dr=-0.035), construction.SCRATCH)
    _agree(gr, _analytic(C, NU, N, 6.035))
    assert {"(k′)", "(e′)"} <= set(steps[1].labelled())


def test_nine_steps_with_the_papers_labels() -> None:
    steps, _ = solve(Given(C, NU, N, 6.0, theta=40.0), construction.SCRATCH)
    assert [s.number for s in steps] == list(range(1, 10))
    want = {
        1: {"O", "N″", "N", "H′", "H″", "H", "y′"},
        2: {"(k′)", "A₁′", "A₂′"},
        3: {"A₁″", "A₂″", "A₁", "A₂"},
        4: {"M"},
        5: {"M″", "M′"},
        6: {"(B′)"},
        7: {"B"},
        8: {"k"},
        9: {"θ", "R", "R″", "R′", "(R′)", "θ′"},
    }
    for s in steps:
        assert want[s.number] <= set(s.labelled()), (s.number, set(s.labelled()))
    labels = [e.label for s in steps for e in s.elements if e.label]
    assert len(labels) == len(set(labels)), "every label is drawn once"


def test_results_are_readings_not_copies() -> None:
    """Each result is a reading, and each reading a measure of drawn elements: re-measured from
    the elements it names it gives its value (the full check of every element: test_protocol_verify)."""
    steps, gr = solve(Given(C, NU, N, 6.0, theta=40.0), construction.SCRATCH)
    r = readings(steps)
    ops = {o.id: o.shape for s in steps for o in s.log}
    cm = construction.SCRATCH.scale / 10.0
    for k in ("yA1", "yA2", "yM", "yM_image", "xB_image", "a", "b"):
        assert r[k].instrument == "scale" and gr[k] == r[k].value
        shapes = [ops[i] for i in r[k].of]
        if r[k].measure == "distance":
            remeasured = math.dist((shapes[0].x, shapes[0].y), (shapes[1].x, shapes[1].y)) * cm
        else:
            p, axis, origin = shapes
            remeasured = (axis.param(p) - axis.param(origin)) * cm
        assert remeasured == pytest.approx(r[k].value, abs=1e-9), k
    raw = r["theta_image (protractor)"]
    assert raw.instrument == "protractor" and raw.measure == "angle" and len(raw.of) == 2
    l1, l2 = (ops[i] for i in raw.of)
    sweep = (
        math.degrees(
            math.atan2(-l2.direction[1], l2.direction[0]) - math.atan2(-l1.direction[1], l1.direction[0])
        )
        + 180
    ) % 360 - 180
    assert sweep == pytest.approx(raw.value, abs=1e-9)
    assert gr["theta_image_deg"] == pytest.approx(-raw.value % 360.0, abs=1e-12)  # clockwise as seen


# -- rays, eq. (5) ----------------------------------------------------------------------------------------


def _eq5(theta: float, nu: float) -> float:
    return math.degrees(am.eq5_image_angle(math.radians(theta), math.radians(nu)))


def test_default_rays_to_1e9() -> None:
    thetas = [float(t) for t in DEFAULTS["rays"]]
    got = scratch.image_angles(C, NU, N, thetas)
    for t, g in zip(thetas, got, strict=True):
        assert g == pytest.approx(_eq5(t, NU), abs=1e-9), t


@settings(max_examples=100, deadline=None)
@given(
    c=st.floats(5.0, 40.0),
    nu=st.floats(1.0, 85.0),
    n=st.floats(0.1, 5.0),
    thetas=st.lists(st.floats(-360.0, 720.0), min_size=1, max_size=6),
)
def test_rays_graphical_equals_eq5(c: float, nu: float, n: float, thetas: list[float]) -> None:
    got = scratch.image_angles(c, nu, n, thetas)
    for t, g in zip(thetas, got, strict=True):
        assert g == pytest.approx(_eq5(t, nu), abs=1e-9), t


def _eq5_map(theta_image: float, nu: float) -> float:
    """θ for θ′ by eq. (5), independently of check.eq5_map_angle: the θ within 90° of θ′ whose
    image angle (analytic.eq5_image_angle) is θ′."""
    t = math.radians(theta_image)
    base = math.degrees(math.atan(math.cos(math.radians(nu)) * math.tan(t))) if math.cos(t) else 90.0
    return min((base + 180.0 * k for k in range(-8, 9)), key=lambda v: abs(v - theta_image))


def test_default_image_rays_to_1e9() -> None:
    """The paper's direction: the image pencil every 10° (the plates' default) drafted to the map."""
    got = scratch.map_angles(C, NU, N, construction.EVERY_10)
    for t, g in zip(construction.EVERY_10, got, strict=True):
        assert g == pytest.approx(_eq5_map(t, NU), abs=1e-9), t
        assert g == pytest.approx(check.eq5_map_angle(t, NU), abs=1e-9), t
        assert _eq5(g, NU) == pytest.approx(t, abs=1e-9), t  # and back through eq. (5)
    assert got[9] == pytest.approx(90.0, abs=1e-12) and got[18] == pytest.approx(180.0, abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(
    c=st.floats(5.0, 40.0),
    nu=st.floats(1.0, 85.0),
    n=st.floats(0.1, 5.0),
    thetas=st.lists(st.floats(-360.0, 720.0), min_size=1, max_size=6),
)
def test_image_rays_graphical_equals_eq5(c: float, nu: float, n: float, thetas: list[float]) -> None:
    """Image → map: θ drafted from θ′ through the side view, read at H, agrees with eq. (5)."""
    got = scratch.map_angles(c, nu, n, thetas)
    for t, g in zip(thetas, got, strict=True):
        assert g == pytest.approx(_eq5_map(t, nu), abs=1e-9), t
        assert _eq5(g, nu) == pytest.approx(t, abs=1e-9), t


def test_image_ray_step_drafts_the_map_ray() -> None:
    """Given θ′: step 9 lays the image ray off at H′, maps a point of it through the side view and
    reads θ at H with the protractor; with both rays, θ → θ′ is step 9 and θ′ → θ step 10."""
    steps, gr = solve(Given(C, NU, N, 6.0, theta_image=40.0), construction.SCRATCH)
    assert [s.number for s in steps] == list(range(1, 10))
    assert {"θ′", "(R′)", "R′", "R″", "R", "θ"} <= set(steps[-1].labelled())
    raw = readings(steps)["theta_map (protractor)"]
    assert raw.instrument == "protractor" and gr["theta_map_deg"] == pytest.approx(-raw.value, abs=1e-12)
    assert gr["theta_map_deg"] == pytest.approx(_eq5_map(40.0, NU), abs=1e-9)
    assert "theta_image_deg" not in gr
    steps, gr = solve(Given(C, NU, N, 6.0, theta=40.0, theta_image=40.0), construction.SCRATCH)
    assert [s.number for s in steps] == list(range(1, 11))
    assert {"(S′)", "S′", "S″", "S"} <= set(steps[-1].labelled()) and "(S′)" in steps[-1].text
    labels = [e.label for s in steps for e in s.elements if e.label]
    assert len(labels) == len(set(labels)), "every label is drawn once"
    assert gr["theta_map_deg"] == pytest.approx(_eq5_map(40.0, NU), abs=1e-9)
    assert gr["theta_image_deg"] == pytest.approx(_eq5(40.0, NU), abs=1e-9)
    # beyond the ellipses (r′ ≥ c·cot ν) the ray still follows, as step 4
    steps, gr = solve(Given(C, NU, N, 25.0, theta_image=-70.0), construction.SCRATCH)
    assert [s.number for s in steps] == [1, 2, 3, 4]
    assert gr["theta_map_deg"] == pytest.approx(_eq5_map(-70.0, NU), abs=1e-9)


def test_ray_pencil_rule() -> None:
    """image_rays drives the plates unless rays is set to anything but its default; not both."""
    rays_default = next(s.default for s in solver.SPECS if s.key == "rays")
    assert rays_default == construction.EVERY_10
    assert construction.ray_pencil(DEFAULTS) == construction.RayPencil("image", construction.EVERY_10)
    assert construction.ray_pencil({**DEFAULTS, "image_rays": (5.0, 15.0)}).angles == (5.0, 15.0)
    mine = construction.ray_pencil({**DEFAULTS, "rays": (0.0, 45.0)})
    assert mine == construction.RayPencil("map", (0.0, 45.0))
    with pytest.raises(ParamError, match="not both"):
        construction.ray_pencil({**DEFAULTS, "rays": (0.0, 45.0), "image_rays": (5.0,)})
    g = construction.plate_given(DEFAULTS)
    assert (g.theta, g.theta_image) == (None, 40.0)
    g = construction.plate_given({**DEFAULTS, "rays": (10.0, 50.0)})
    assert (g.theta, g.theta_image) == (50.0, None)


def test_map_points_agree_with_eqs_3_and_4() -> None:
    pts = [(11.5, 11.5), (-11.5, -11.5), (0.0, 0.0), (3.0, 0.0), (-2.0, 7.0)]
    nu = math.radians(NU)
    for (xi, yi), got in zip(pts, scratch.map_points(C, NU, N, pts), strict=True):
        assert got is not None
        y = am.eq3_ground_y(yi, C, N * C, nu)
        assert got == pytest.approx((am.eq4_ground_x(xi, y, C, N * C, nu), y), abs=1e-9)
    assert scratch.map_points(C, NU, N, [(0.0, 20.0), (1.0, 25.0)]) == [None, None]
    assert construction.principal_point(C, NU, N) == pytest.approx(N * C * math.tan(nu), abs=1e-12)


# -- the check --------------------------------------------------------------------------------------------


def test_check_report_defaults() -> None:
    rep = check.check(DEFAULTS)
    assert rep.max_ellipse_diff < 1e-9 and rep.max_ray_diff < 1e-9
    assert len(rep.ellipses) == 9 and len(rep.rays) == 36 and len(rep.image_rays) == 36
    for r in rep.image_rays:  # image → map: θ′ every 10°, θ drafted and read
        assert r["graphical_deg"] == pytest.approx(_eq5_map(r["theta_image_deg"], NU), abs=1e-9)
    assert [r["theta_image_deg"] for r in rep.image_rays] == list(construction.EVERY_10)
    for e in rep.ellipses:
        assert e["conic"] == {"analytic": "ellipse", "graphical": "ellipse", "brute_force": "ellipse"}
        for k, v in e["brute_force"].items():
            assert v == pytest.approx(e["analytic"][k], abs=1e-8), k
    data = rep.as_json()
    assert set(data) == {"map_scale", "ellipses", "rays", "image_rays", "pencil"}
    assert data["map_scale"] == "1:10000"
    text = rep.table()
    assert "brute force" in text and "max |graphical − analytic|" in text and "eq. (5)" in text
    assert "map → image" in text and "image → map" in text
    rep = check.check({**DEFAULTS, "nu": 60.0, "image_rays": (25.0, 95.0)})
    assert [r["theta_image_deg"] for r in rep.image_rays] == [25.0, 95.0] and rep.max_ray_diff < 1e-9


def test_check_reports_non_ellipses_and_distortion() -> None:
    rep = check.check(resolve(solver.SPECS, {"radii": "2,20,25"}))
    assert [e["conic"]["graphical"] for e in rep.ellipses] == ["ellipse", "parabola", "hyperbola"]
    assert [e["conic"]["brute_force"] for e in rep.ellipses] == ["ellipse", "parabola", "hyperbola"]
    assert "parabola" in rep.table() and "hyperbola" in rep.table()
    # ν = 55°: c·cot ν = 14.00 cm; the table's +375 µm at 14.5 cm, ×10, keeps r′ − Δr′ beyond it
    vals = resolve(
        solver.SPECS,
        {"nu": "55", "radii": "2,14.5", "distortion": "aviogon-infrared-laboratory", "exaggerate": "10"},
    )
    rep = check.check(vals)
    assert [e["conic"]["graphical"] for e in rep.ellipses] == ["ellipse", "hyperbola"]
    assert rep.max_ellipse_diff < 1e-9
    assert rep.ellipses[0]["r_corrected"] == pytest.approx(2.0 + 10 * 0.0100, abs=2e-3)


def test_pencil_monte_carlo() -> None:
    rep = check.check(DEFAULTS, pencil=0.2, samples=20, seed=3, scale="1:1")
    p = rep.pencil
    assert p is not None and p["samples"] == 20 and set(p["stats"]) == {f"{r}" for r in range(1, 10)}
    st6 = p["stats"]["6"]["a"]
    assert st6["std"] > 0 and abs(st6["mean"] - st6["analytic"]) < 0.5
    assert abs(st6["exact_minus_analytic"]) < 1e-9 and st6["half95"] > 0 and st6["unit"] == "cm"
    text = rep.table()
    assert "pencil Monte Carlo" in text and "spoilt" in text and "exact−an" in text


def test_protocol_text() -> None:
    text = check.protocol_text(DEFAULTS)
    for k in range(1, 10):
        assert f"\n{k}. " in f"\n{text}"
    assert "perpendicular bisector" in text and "yM" in text


@settings(max_examples=40, deadline=None)
@given(
    c=st.floats(8.0, 30.0),
    nu=st.floats(3.0, 82.0),
    n=st.floats(0.2, 3.0),
    r=st.floats(0.2, 15.0),
    theta=st.floats(0.0, 359.0),
)
def test_scratch_readings_are_those_of_the_logged_drawing(
    c: float, nu: float, n: float, r: float, theta: float
) -> None:
    """The nets' scratch draftings read without the drawing and the log (their default,
    drafting.tools.pencil.READINGS): the same readings, to the bit, as the logged drawing's."""
    from drafting.tools.instruments import EXACT

    def both(f: Any, *args: Any) -> None:
        try:
            logged = f(*args, EXACT)
        except GeometryError as exc:
            with pytest.raises(type(exc)):
                f(*args)
            return
        assert f(*args) == logged

    both(scratch.map_angles, c, nu, n, [theta, (theta + 97.0) % 360])
    both(scratch.image_angles, c, nu, n, [theta])
    both(scratch.map_points, c, nu, n, [(r * 0.7, -r * 0.7), (-r, 0.3)])
    both(construction.axes, Given(c, nu, n, r, 0.01 * r))
