"""``point-line-distance``: analytic against hand-checkable cases, the drafting against the
analytic solution (defaults and sampled configurations), validation, the plate and the protocol."""

from __future__ import annotations

import math

import pytest

from constructions.point_line_distance import POINT_LINE_DISTANCE as C
from constructions.point_line_distance.analytic import solve
from drafting.tools.steps import LineClass

NAME = "point-line-distance"
TOL = 1e-9


def test_analytic_distance_to_the_y_axis_direction() -> None:
    # AB along Y through the origin; P = (3, 5, 4) is 5 from it, its foot (0, 5, 0)
    r = solve({"A": (0, 0, 0), "B": (0, 10, 0), "P": (3, 5, 4)})
    assert r["distance"] == pytest.approx(5.0)
    assert r["F"] == pytest.approx([0, 5, 0])
    assert r["t"] == pytest.approx(0.5)


def test_analytic_foot_beyond_b() -> None:
    # AB along the diagonal (1, 1, 1); P = (6, 6, 6) + a perpendicular offset (1, −1, 0)
    r = solve({"A": (0, 0, 0), "B": (3, 3, 3), "P": (7, 5, 6)})
    assert r["F"] == pytest.approx([6, 6, 6])
    assert r["distance"] == pytest.approx(math.sqrt(2))
    assert r["t"] == pytest.approx(2.0)


def test_the_plane_rho_is_drawn_by_two_horizontals_and_a_frontal() -> None:
    steps, _ = C.run(C.defaults, C.frame(C.defaults))
    labels = {e.label for e in steps[1].elements if e.label}
    assert {"h′", "h″", "f′", "f″", "k′", "k″", "Q′", "Q″"} <= labels
    assert {e.label for e in steps[-1].elements if e.cls is LineClass.CONSTRUCTION and e.label} == {"[PF]"}
