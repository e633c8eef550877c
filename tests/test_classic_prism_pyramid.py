"""``prism-pyramid-intersection``: the analytic points on both solids' surfaces and in order, the
drafted points against them (at the defaults, a case of two chains and over sampled solids, on
the plate's frame), the visibility of every drawn part against a numpy ray cast, the named
degenerate cases, the CLI and the protocol."""

from __future__ import annotations

import random
from typing import Any

import numpy as np
import pytest
from classic_support import assert_one_line_error, run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.prism_pyramid.analytic import piercings, points3, solve
from constructions.prism_pyramid.topology import chains, faces_of, segments
from constructions.protocol import flat
from constructions.registry import get
from drafting.core.geometry import Segment
from drafting.tools.steps import LineClass

NAME = "prism-pyramid-intersection"
C = get(NAME)
#: the prism passes through the pyramid's corner C: two chains, seven points
THROUGH = {**C.defaults, "D": (28.0, 62.0), "E": (55.0, 85.0), "F": (12.0, 95.0)}


def halfspaces(
    values: dict[str, Any],
) -> tuple[list[tuple[np.ndarray, float]], list[tuple[np.ndarray, float]]]:
    """The pyramid's and the prism's bounding planes (n·x ≤ c inside), by numpy from the values."""
    P = {k: np.array(v) for k, v in points3(values).items()}
    k = float(values["k"])

    def solid(faces: list[tuple[np.ndarray, ...]]) -> list[tuple[np.ndarray, float]]:
        centre = np.mean([p for f in faces for p in f], axis=0)
        out = []
        for a, b, c in faces:
            n = np.cross(b - a, c - a)
            n = n / np.linalg.norm(n)
            if n @ centre > n @ a:
                n = -n
            out.append((n, float(n @ a)))
        return out

    up = np.array([0, 0, k])
    pyr = solid([(P["A"], P["B"], P["C"])] + [(P["V"], P[f[1]], P[f[2]]) for f in ("VAB", "VBC", "VCA")])
    pri = solid(
        [(P["D"], P["E"], P["F"]), (P["D"] + up, P["E"] + up, P["F"] + up)]
        + [(P[w[0]], P[w[1]], P[w[1]] + up) for w in ("DE", "EF", "FD")]
    )
    return pyr, pri


def on_boundary(x: np.ndarray, solid: list[tuple[np.ndarray, float]], tol: float = 1e-9) -> bool:
    gaps = [c - n @ x for n, c in solid]
    return min(gaps) > -tol and min(abs(g) for g in gaps) < tol


@pytest.mark.parametrize("values", [C.defaults, THROUGH], ids=["defaults", "through"])
def test_analytic_points_lie_on_both_solids_and_join_on_common_faces(values: dict[str, Any]) -> None:
    pyr, pri = halfspaces(values)
    r = solve(values)
    pts = [np.array(r[f"I{i + 1}"]) for i in range(r["count"])]
    for x in pts:
        assert on_boundary(x, pyr) and on_boundary(x, pri)
    # every joined pair lies on one face of each: its midpoint too
    keys = [tuple(k.split("×")) for k in r["keys"]]
    where = dict(zip(keys, pts, strict=True))
    for a, b in segments(chains(keys)):
        m = (where[a] + where[b]) / 2
        assert on_boundary(m, pyr) and on_boundary(m, pri)
        assert faces_of(a)[0] & faces_of(b)[0] and faces_of(a)[1] & faces_of(b)[1]


def test_the_cases_by_hand() -> None:
    assert solve(C.defaults)["keys"] == ["BC×DE", "VC×DE", "D×VCA", "VC×FD", "BC×FD"]
    # VC meets FD at t = 7/13 from V: (35 − 15t, 60 + 40t, 65(1 − t))
    assert solve(C.defaults)["I4"] == pytest.approx([35 - 105 / 13, 60 + 280 / 13, 30.0])
    through = solve(THROUGH)
    assert through["count"] == 7 and len(chains([tuple(k.split("×")) for k in through["keys"]])) == 2


def compare(values: dict[str, Any]) -> Any:
    __tracebackhide__ = True
    placed = C.place(values)
    assert placed.scale.model_per_mm <= 1.0, f"does not fit A3 at 1:1: {placed.scale.text}"
    got, want = flat(placed.result), flat(solve(values))  # type: ignore[arg-type]
    keys = [k for k in want if k.startswith("I")]
    assert sorted(k for k in got) == sorted(keys)
    for k in keys:
        assert got[k] == pytest.approx(want[k], abs=1e-9), k
    return placed


def test_graphical_equals_analytic_at_the_defaults_and_through() -> None:
    assert compare(C.defaults).scale.text == "1:1"
    compare(THROUGH)


@settings(max_examples=25, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_graphical_equals_analytic_on_sampled_solids(seed: int) -> None:
    assert C.sample is not None
    values = C.sample(random.Random(seed))
    check_visibility(values, compare(values))


# -- visibility against a numpy ray cast -------------------------------------------------------------


def segments3(values: dict[str, Any]) -> list[tuple[np.ndarray, np.ndarray]]:
    """Every straight line of the drawing in space: the solids' edges and the penetration line's parts."""
    P = {k: np.array(v) for k, v in points3(values).items()}
    up = np.array([0, 0, float(values["k"])])
    out = [(P["V"], P[x]) for x in "ABC"] + [(P[a], P[b]) for a, b in ("AB", "BC", "CA")]
    for a, b in ("DE", "EF", "FD"):
        out += [(P[a], P[b]), (P[a] + up, P[b] + up), (P[a], P[a] + up)]
    pts = piercings(values)
    out += [(np.array(pts[a]), np.array(pts[b])) for a, b in segments(chains(list(pts)))]
    return out


def blocked(x: np.ndarray, toward: np.ndarray, solid: list[tuple[np.ndarray, float]]) -> bool:
    """Sampled: some point of the ray beyond x lies inside the solid."""
    ys = x + np.linspace(1e-3, 200, 4000)[:, None] * toward
    inside = np.ones(len(ys), dtype=bool)
    for n, c in solid:
        inside &= ys @ n < c - 1e-9
    return bool(inside.any())


def check_visibility(values: dict[str, Any], placed: Any) -> int:
    """Every part drawn in step 5 is dashed exactly when the ray towards the viewer from its
    midpoint runs through a solid (up from the plan, to the front from the elevation); returns
    the number of hidden parts."""
    __tracebackhide__ = True
    frame, s = placed.frame, placed.frame.scale
    pyr, pri = halfspaces(values)
    lines3 = segments3(values)
    hidden = 0
    for el in placed.steps[4].elements:
        if not isinstance(el.shape, Segment) or el.cls not in (
            LineClass.GIVEN,
            LineClass.RESULT,
            LineClass.HIDDEN,
        ):
            continue
        p, q = el.shape.p, el.shape.q
        plan = p.view == "plan"
        if not plan and p.y == frame.y_elev and q.y == frame.y_elev:
            continue  # the ground line's parts are drawn without visibility
        if plan:  # (Y, X) of the midpoint; the lines' plans
            m = np.array([((p.x + q.x) / 2 - frame.x0) * s, ((p.y + q.y) / 2 - frame.y_plan) * s])
            axes, toward = [1, 0], np.array([0, 0, 1.0])
        else:  # (Y, Z); the lines' elevations
            m = np.array([((p.x + q.x) / 2 - frame.x0) * s, (frame.y_elev - (p.y + q.y) / 2) * s])
            axes, toward = [1, 2], np.array([1.0, 0, 0])
        xs = []
        for a, b in lines3:
            a2, b2 = a[axes], b[axes]
            d = b2 - a2
            if np.linalg.norm(d) < 1e-9:
                continue
            t = (m - a2) @ d / (d @ d)
            if -1e-9 <= t <= 1 + 1e-9 and np.linalg.norm(a2 + t * d - m) < 1e-6:
                xs.append(a + t * (b - a))
        assert xs, f"no line of the solids is drawn at {m} in the {p.view}"
        # lines drawn one over the other (a wall's penetration line under the prism's top edge
        # in the plan): the part drawn is one of them, seen or hidden as that one is
        hides = {bool(blocked(x, toward, pyr) or blocked(x, toward, pri)) for x in xs}
        assert (el.cls is LineClass.HIDDEN) in hides, (p.view, el.cls, xs)
        hidden += el.cls is LineClass.HIDDEN
    return hidden


@pytest.mark.parametrize("values", [C.defaults, THROUGH], ids=["defaults", "through"])
def test_visibility_in_both_views(values: dict[str, Any]) -> None:
    assert check_visibility(values, C.place(values)) >= 3


@pytest.mark.parametrize("seed", range(3))
def test_the_readings_do_not_depend_on_the_freely_chosen_points(seed: int) -> None:
    from drafting.tools.instruments import Pencil

    frame = C.frame(C.defaults)
    exact = flat(C.run(C.defaults, frame)[1])
    moved = flat(C.run(C.defaults, frame, Pencil(free_mm=5.0, seed=seed))[1])
    assert moved == pytest.approx(exact, abs=1e-9)


@pytest.mark.parametrize(
    ("params", "words"),
    [
        (["k=60"], "taller than the apex"),
        (["V=35,60,0"], "above the ground"),
        (["C=35,30"], "proper triangle"),
        (["D=120,70", "E=140,80", "F=125,110"], "do not penetrate"),
        (["A=10,60"], "profile plane"),
    ],
)
def test_degenerate_cases_exit_2_with_one_line(
    capsys: pytest.CaptureFixture[str], params: list[str], words: str
) -> None:
    assert_one_line_error(capsys, NAME, params, words)


def test_check_and_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run_cli(capsys, "check", NAME)
    assert code == 0 and "I5.Z" in out and "I6" not in out
    code, _, _ = run_cli(capsys, "protocol", NAME)
    assert code == 0


def test_the_protocol_log_is_checkable() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    assert unchecked_operations(steps) == []
    assert len(steps) == 5
