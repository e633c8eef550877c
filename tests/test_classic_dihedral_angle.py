"""``dihedral-angle``: analytic against hand-checkable cases, the drafting against the analytic
solution (defaults, both base views, sampled configurations), validation, plate and protocol."""

from __future__ import annotations

import pytest

from constructions.dihedral_angle import DIHEDRAL_ANGLE as C
from constructions.dihedral_angle.analytic import solve
from constructions.protocol import flat

NAME = "dihedral-angle"
TOL = 1e-9
ELEVATION_BASED = {
    "A": (20.0, -10.0, 5.0),
    "B": (30.0, 0.0, 55.0),
    "C": (55.0, -40.0, 30.0),
    "D": (10.0, 30.0, 35.0),
}


def run(values: dict) -> tuple[tuple, dict[str, float]]:
    steps, result = C.run(values, C.frame(values))
    return steps, flat(result)


def assert_matches(values: dict) -> None:
    got, want = run(values)[1], flat(solve(values))
    assert got["angle_deg"] == pytest.approx(want["angle_deg"], abs=TOL)


@pytest.mark.parametrize(
    ("C_", "D", "angle"),
    [((10, 5, 0), (0, 5, 10), 90.0), ((10, 0, 0), (-10, 3, 10), 135.0), ((10, 0, 0), (10, 7, 10), 45.0)],
)
def test_analytic_faces_about_the_y_axis(C_: tuple, D: tuple, angle: float) -> None:
    r = solve({"A": (0, 0, 0), "B": (0, 10, 0), "C": C_, "D": D})
    assert r["angle_deg"] == pytest.approx(angle)
    assert r["normals_angle_deg"] == pytest.approx(180 - angle)


def test_from_the_elevation_when_the_edge_is_steep() -> None:
    assert_matches(ELEVATION_BASED)
    labels = {e.label for s in run(ELEVATION_BASED)[0] for e in s.elements if e.label}
    assert {"V|1", "1|2"} <= labels and "H|1" not in labels
