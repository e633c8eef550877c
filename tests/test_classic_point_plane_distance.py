"""``point-plane-distance``: analytic against hand-checkable cases, the drafting against the
analytic solution (defaults and sampled configurations), validation, the plate and the protocol."""

from __future__ import annotations

import math

import pytest

from constructions.point_plane_distance import POINT_PLANE_DISTANCE as C
from constructions.point_plane_distance.analytic import solve
from drafting.tools.steps import LineClass

NAME = "point-plane-distance"
TOL = 1e-9


def test_analytic_on_the_plane_x_plus_y_plus_z_equals_30() -> None:
    v = {"A": (30, 0, 0), "B": (0, 30, 0), "C": (0, 0, 30), "P": (20, 20, 20)}
    r = solve(v)
    assert r["distance"] == pytest.approx(30 / math.sqrt(3))
    assert r["F"] == pytest.approx([10, 10, 10])
    assert r["P_above_plane"] is True


def test_analytic_foot_of_a_point_below_a_tilted_plane() -> None:
    # the plane Z = X through the Y axis; P = (10, 5, 0) lies below it at distance 10/√2
    v = {"A": (0, 0, 0), "B": (0, 10, 0), "C": (10, 0, 10), "P": (10, 5, 0)}
    r = solve(v)
    assert r["distance"] == pytest.approx(10 / math.sqrt(2))
    assert r["F"] == pytest.approx([5, 5, 5])
    assert r["P_above_plane"] is False


def test_the_part_of_pf_under_the_plane_is_hidden_in_the_plan() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    last = steps[-1]
    hidden = [e for e in last.elements if e.cls is LineClass.HIDDEN]
    assert solve(C.defaults)["P_above_plane"] is False  # P is below: PF runs under the plane
    assert len(hidden) == 1 and hidden[0].shape.view == "plan"
    assert {e.label for e in last.elements if e.cls is LineClass.RESULT} == {"n′", "n″"}
