"""Honest by construction (issue #11): the shortcuts a reviewer tried each fail a test, and the
readings do not depend on the points the draughtsman chooses freely.

The three shortcuts, reintroduced one at a time by monkeypatching them into the construction:

1. P₁ of Hashish & Shebl's step 7 computed by 3D vector algebra and placed with
   ``frame.place``: the protocol verifies (a placed point is the projection of its datum), but
   the given point P₁ is not made of the parameters (:func:`given_points_from_params`);
2. θ computed by eq. (27) and recorded as a protractor reading: a reading that measures no drawn
   lines, or lines that make another angle (:func:`verify`); ``Drafter.record`` is gone;
3. Abdel-Messih's b copied from the analytic module: the point B handed to the scale was not made
   by the drafter (:func:`verify`); and a construction module importing its analytic module is
   caught by the import walk (``tests/test_import_walk.py``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from typing import Any

import pytest
from test_protocol_verify import DRAWN, given_points_from_params, verify

from constructions.abdel_messih import analytic as am_analytic
from constructions.abdel_messih import construction as am
from constructions.hashish_shebl import construction as hs
from constructions.hashish_shebl import solver as hs_solver
from constructions.protocol_json import protocol_json
from constructions.registry import builtin
from drafting.core.geometry import Point
from drafting.dg.monge import MongeFrame, Proj
from drafting.tools.instruments import Drafter, Pencil
from drafting.tools.steps import Reading, Step, readings

HS = builtin()["hashish-shebl"]
AM = builtin()["abdel-messih"]


def _problems(c: Any, values: dict[str, Any] | None = None) -> list[str]:
    doc = json.loads(json.dumps(protocol_json(c, dict(values or c.defaults))))
    return verify(doc) + given_points_from_params(doc)


def test_the_honest_constructions_verify() -> None:
    assert _problems(HS) == [] and _problems(AM) == []


def test_no_instrument_records_a_number_it_did_not_measure() -> None:
    assert not hasattr(Drafter, "record")
    r = Reading("x", 1.0, "", "scale", 1)
    assert r.of == () and r.measure == ""  # a reading made outside the instruments measures nothing


# -- 1. P₁ by vector algebra, placed ----------------------------------------------------------


def test_p1_by_vector_algebra_placed_with_frame_place_fails(monkeypatch: pytest.MonkeyPatch) -> None:
    p1 = hs_solver.solve(dict(HS.defaults))["P1"]  # 3D vector algebra

    def placed(
        d: Drafter, frame: MongeFrame, plane: object, O: Proj, P: Proj, label: str = "", **kw: Any
    ) -> Proj:
        return frame.place(d, (p1[0], p1[1], p1[2]), label, kw.get("cls", hs.C.RESULT))

    monkeypatch.setattr(hs, "line_plane", placed)
    doc = json.loads(json.dumps(protocol_json(HS, dict(HS.defaults))))
    # the drawing still reads the paper's P₁: only the protocol tells
    assert {r["name"]: r["value"] for r in doc["readings"]}["X_P1"] == pytest.approx(p1[0], abs=1e-9)
    problems = given_points_from_params(doc)
    assert problems and problems[0].startswith("given point P₁ = "), problems


def test_p1_placed_by_number_without_a_datum_fails(monkeypatch: pytest.MonkeyPatch) -> None:
    p1 = hs_solver.solve(dict(HS.defaults))["P1"]

    def placed(
        d: Drafter, frame: MongeFrame, plane: object, O: Proj, P: Proj, label: str = "", **kw: Any
    ) -> Proj:
        s = frame.scale
        a = d.place(frame.x0 + p1[1] / s, frame.y_plan + p1[0] / s, "plan", "P₁′")
        b = d.place(frame.x0 + p1[1] / s, frame.y_elev - p1[2] / s, "elevation", "P₁″")
        return Proj(a, b)

    monkeypatch.setattr(hs, "line_plane", placed)
    problems = _problems(HS)
    assert any("(place, step 7, 'P₁′'): places None, which is not a given point" in p for p in problems)


# -- 2. θ by eq. (27), recorded -----------------------------------------------------------------


def _theta_eq27() -> float:
    return float(hs_solver.solve(dict(HS.defaults))["theta_deg"])


@pytest.mark.parametrize("borrowed", [False, True])
def test_theta_by_eq27_recorded_as_a_protractor_reading_fails(
    monkeypatch: pytest.MonkeyPatch, borrowed: bool
) -> None:
    """The x axis is not drawn; θ of eq. (27) goes into the readings as the protractor's, with no
    lines (as ``record`` did) or with lines borrowed from the drawing (x₁ and y₁)."""
    theta = _theta_eq27()
    read_angle = Drafter.read_angle

    def x_axis(d: Drafter, a: Point, p1: Point, x_mm: float, y_mm: float) -> Point:
        return p1  # nothing drawn

    def recorded(
        self: Drafter,
        name: str,
        vertex: Point,
        p: Point,
        q: Point,
        *,
        arc_mm: float = 8.0,
        label: str | None = None,
    ) -> float:
        if name != "theta":
            return read_angle(self, name, vertex, p, q, arc_mm=arc_mm, label=label)
        of = ()
        if borrowed:
            step8 = self.steps[-1].log
            y1 = next(o for o in step8 if o.label == "y₁")
            x1 = next(o for o in step8 if o.op == "perpendicular" and y1.id in o.inputs)
            of = (x1.id, y1.id)
        self._readings.append(Reading(name, theta, "deg", "protractor", self._number, "angle", of))
        return theta

    monkeypatch.setattr(hs, "_x_axis", x_axis)
    monkeypatch.setattr(Drafter, "read_angle", recorded)
    result = HS.run(dict(HS.defaults), HS.frame(dict(HS.defaults)))[1]
    assert result["theta_deg"] == theta  # the shortcut gives the analytic θ
    problems = _problems(HS)
    assert any(p.startswith("reading 'theta'") for p in problems), problems


# -- 3. Abdel-Messih's b from the analytic module ------------------------------------------------


def test_am_b_copied_from_the_analytic_module_fails(monkeypatch: pytest.MonkeyPatch) -> None:
    values = dict(AM.defaults)
    given = am.plate_given(values)
    b = am_analytic.axes_map(given.c, math.radians(given.nu), given.n, given.r - given.dr).b

    def copied(d: Drafter, su: am.Setup, M: Point, M1: Point, M2: Point, Br: Point) -> Point:
        return M.moved(0.0, b / su.cm)  # x_B laid down by number

    monkeypatch.setattr(am, "minor_axis_end", copied)
    result = AM.run(values, AM.frame(values))[1]
    assert result["b"] == pytest.approx(b, abs=1e-9)  # the shortcut reads the analytic b
    problems = _problems(AM, values)
    assert any("(unlogged" in p and "a value the drafter did not make" in p for p in problems), problems


# ----------------------------------------------------------------------------------------------
# free points: the readings do not depend on them


def free_point_dependence(run: Callable[[Pencil], tuple[Step, ...]], shift_mm: float = 1.5) -> list[str]:
    """The readings that change when every free point is moved (by up to ``shift_mm``, along its
    line if it is taken on one), over three seeds; and whether any free point moved at all."""
    exact = {k: r.value for k, r in readings(run(Pencil())).items()}
    out = []
    moved_any = False
    for seed in range(3):
        steps = run(Pencil(free_mm=shift_mm, seed=seed))
        moved_any |= any(o.op == "free" for s in steps for o in s.log)
        for k, r in readings(steps).items():
            if not math.isclose(r.value, exact[k], rel_tol=1e-9, abs_tol=1e-9):
                out.append(f"{k}: {exact[k]} → {r.value} (seed {seed})")
    return out if moved_any else ["no free point"]


@pytest.mark.parametrize("name", ["hashish-shebl", "abdel-messih"])
def test_the_readings_do_not_depend_on_the_free_points(name: str) -> None:
    c = DRAWN[name]
    values = dict(c.defaults)
    frame = c.frame(values)
    assert free_point_dependence(lambda p: c.run(values, frame, p)[0]) == []


@pytest.mark.parametrize("name", sorted(set(DRAWN) - {"hashish-shebl", "abdel-messih"}))
def test_the_readings_of_every_construction_do_not_depend_on_its_free_points(name: str) -> None:
    c = DRAWN[name]
    values = dict(c.defaults)
    frame = c.frame(values)
    problems = [
        p for p in free_point_dependence(lambda p: c.run(values, frame, p)[0]) if p != "no free point"
    ]
    assert problems == []


def test_a_reading_that_depends_on_a_free_point_is_caught() -> None:
    def run(pencil: Pencil) -> tuple[Step, ...]:
        d = Drafter(pencil)
        frame = MongeFrame(100.0, 100.0, 120.0, 1.0)
        O = frame.place(d, (0.0, 0.0, 10.0), "O")
        corner = d.free(Point(130.0, 80.0, "elevation"))
        d.read_length("O to the corner", O.elev, corner, frame.scale)  # depends on where it is
        d.step(1, "t")
        return d.steps

    problems = free_point_dependence(run)
    assert problems and problems[0].startswith("O to the corner: ")


def test_free_points_move_only_with_free_mm() -> None:
    d = Drafter(Pencil(free_mm=2.0, seed=1))
    line = d.reference_line(Point(0, 0, "plan"), Point(10, 0, "plan"))
    p = d.free(Point(5, 0, "plan"), on=line)
    q = d.free(Point(5, 5, "plan"))
    assert p.y == 0.0 and 3.0 <= p.x <= 7.0 and p != Point(5, 0, "plan")
    assert q != Point(5, 5, "plan") and abs(q.x - 5) <= 2 and abs(q.y - 5) <= 2
    assert d.place(1.0, 2.0, "plan") == Point(1.0, 2.0, "plan")  # given data stay where they are


# ----------------------------------------------------------------------------------------------
# the check tells a teacher something

ILL = {"nu": 75.0, "phi": 30.0, "P": (10.0, -20.0, 5.0), "Z0": 60.0, "xy": (-3.0, 7.0)}


def test_the_budget_names_step_5_as_the_main_source_of_thetas_spread() -> None:
    from constructions import checking
    from constructions.hashish_shebl import check as hs_check

    b = checking.budget(hs_check.study(HS.defaults), samples=200, seed=1)
    assert b.steps == tuple(range(1, 10)) and b.main_step("theta_deg") == 5
    assert sum(b.share("theta_deg", n) for n in b.steps) == pytest.approx(1.0)
    # noise in one step at a time adds up to the noise everywhere (small, independent errors)
    assert 0.7 < sum(b.variance["theta_deg"].values()) / b.total["theta_deg"] < 1.5
    assert b.share("theta_deg", 3) < 0.05  # placing P: hardly matters
    assert "main source" in b.table() and set(b.as_json()["share"]) == set(b.variance)


def test_the_target_is_the_smallest_scale_that_meets_it_and_the_smallest_sheet() -> None:
    from constructions import checking
    from constructions.hashish_shebl import check as hs_check

    st = hs_check.study(HS.defaults)
    loose = checking.target(st, checking.parse_targets("c=3,theta=15", st), samples=150)
    assert loose.scale == "1:1" and loose.sheet is not None and loose.sheet.startswith("A")
    tried = dict(loose.tried)
    assert set(tried) == {"1:2", "1:1"}  # 1:1 met it, the next smaller drawing did not
    assert tried["1:2"]["c"] > 3 or tried["1:2"]["theta_deg"] > 15
    tight = checking.target(st, checking.parse_targets("c=0.05,theta=0.25", st), samples=150)
    assert tight.scale is None and "no ISO 5455 scale meets the targets on a sheet up to A0" in tight.table()
    with pytest.raises(checking.UserError, match="target 'q=1'"):
        checking.parse_targets("q=1", st)
    with pytest.raises(checking.UserError, match="finite number > 0"):
        checking.parse_targets("c=-1", st)


def test_an_ill_conditioned_configuration_warns_in_one_line() -> None:
    from constructions.hashish_shebl import check as hs_check

    text = hs_check.warning({**HS.defaults, **ILL})
    assert text is not None and "\n" not in text
    assert text.startswith("warning: hashish-shebl is ill-conditioned at ")
    assert "c = 0.153 ± " in text and "α = 88.8°" in text and "σ = 0.1 mm" in text
    assert hs_check.warning(dict(HS.defaults)) is None
    assert "--" not in text  # it speaks of geometry, not of command-line flags


def test_the_monte_carlo_limits_its_samples_and_reports_progress() -> None:
    from constructions import checking

    def draw(p: Pencil) -> dict[str, float]:
        return {"x": Drafter(p)._jitter_length(1.0)}

    with pytest.raises(checking.UserError, match="choose 1 to 100000"):
        checking.monte_carlo(draw, 0.1, checking.MAX_SAMPLES + 1, 0)
    seen: list[tuple[int, int]] = []
    spread = checking.monte_carlo(draw, 0.1, 120, 0, progress=lambda k, n: seen.append((k, n)))
    assert seen == [(50, 120), (100, 120), (120, 120)] and len(spread.runs["x"]) == 120


def test_a_spoilt_drawing_is_counted_not_averaged() -> None:
    from constructions import checking
    from drafting.core.errors import NoIntersection

    def draw(p: Pencil) -> dict[str, float]:
        if p.seed % 4 == 0:
            raise NoIntersection("the arc no longer cuts its line")
        return {"x": 1.0}

    spread = checking.monte_carlo(draw, 0.1, 40, 0)
    assert spread.failed == 10 and len(spread.runs["x"]) == 30
    with pytest.raises(checking.UserError, match="every one of 4 noisy drawings was spoilt"):
        checking.monte_carlo(lambda p: draw(Pencil(seed=0)), 0.1, 4, 0)


def test_noisy_redrawings_keep_no_drawing() -> None:
    """The Monte Carlo's drawings keep neither the drawing nor the log (nor draw what no reading
    uses), and a seed draws the same drawing every time."""
    values = dict(HS.defaults)
    frame = HS.frame(values)
    quiet = HS.run(values, frame, Pencil.careful(5, log=False))
    assert all(s.elements == () and s.log == () for s in quiet[0])
    assert quiet[1] == HS.run(values, frame, Pencil.careful(5, log=False))[1]
    assert quiet[1] != HS.run(values, frame, Pencil.careful(6, log=False))[1]
