"""The construction ``abdel-messih-transfer``: one image point carried over through its net cell,
drafted from the given data alone, against the vectorised net transfer, and its protocol checked
with the amount from readings (the protractor's proportion)."""

from __future__ import annotations

import ast
import copy
import json
import math
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_protocol_verify import given_points_from_params, verify

from constructions.abdel_messih import TRANSFER
from constructions.abdel_messih import rectify as rc
from constructions.abdel_messih.construction import SCRATCH
from constructions.abdel_messih.transfer_params import EVERY_10
from constructions.abdel_messih.transfer_point import draft
from constructions.protocol_json import protocol_json

ROOT = Path(__file__).resolve().parents[1]


def values(**kw: Any) -> dict[str, Any]:
    v = {**TRANSFER.defaults, **kw}
    TRANSFER.validate(v)
    return v


@settings(max_examples=25, deadline=None)
@given(
    r=st.floats(0.05, 8.99),
    t=st.floats(0.0, 360.0),
    table=st.sampled_from([None, "aviogon-infrared-laboratory"]),
    corrected=st.booleans(),
)
def test_the_drafted_point_agrees_with_the_vectorised_transfer(
    r: float, t: float, table: str | None, corrected: bool
) -> None:
    v = values(
        point=(r * math.sin(math.radians(t)), r * math.cos(math.radians(t))),
        distortion=table,
        corrected=corrected,
    )
    _, got = draft(v, SCRATCH)
    want = rc.solve_transfer(v)
    assert got["x_map"] == pytest.approx(want["x_map"], rel=1e-9, abs=1e-9)
    assert got["y_map"] == pytest.approx(want["y_map"], rel=1e-9)
    assert got["y_m"] == pytest.approx(want["y_m"], rel=1e-9)


def test_the_point_at_h_prime_maps_to_h() -> None:
    _, got = draft(values(point=(0.0, 0.0)), SCRATCH)
    assert got["x_map"] == pytest.approx(0.0, abs=1e-12)
    assert got["y_map"] == pytest.approx(10.0, rel=1e-12)  # y_H = n·c·tan ν = 10 map cm


def test_a_point_outside_the_nets_is_a_param_error() -> None:
    from drafting.core.errors import ParamError

    with pytest.raises(ParamError, match="outside the nets"):
        values(point=(9.5, 0.0))


def doc_of(v: dict[str, Any]) -> dict[str, Any]:
    return json.loads(json.dumps(protocol_json(TRANSFER, v)))


def test_the_protocol_verifies_with_the_proportion_from_readings() -> None:
    doc = doc_of(values(distortion="aviogon-infrared-laboratory"))
    assert not verify(doc) + given_points_from_params(doc)
    proportion = [e for e in doc["elements"] if e["op"] == "lay_off_angle" and "readings" in e["angle"]]
    assert len(proportion) == 1
    assert proportion[0]["angle"] == {"readings": "alpha*delta_map/delta_image"}


def test_a_wrong_proportion_or_a_later_reading_fails() -> None:
    doc = doc_of(values())
    el = next(e for e in doc["elements"] if e["op"] == "lay_off_angle" and "readings" in e.get("angle", {}))
    bad = copy.deepcopy(doc)
    next(e for e in bad["elements"] if e["id"] == el["id"])["angle"] = {"readings": "alpha"}
    assert any(el["id"] in p for p in verify(bad))
    later = copy.deepcopy(doc)
    for r in later["readings"]:
        if r["name"] == "alpha":
            r["step"] = el["step"] + 1
    assert any(el["id"] in p for p in verify(later))


def test_the_construction_imports_no_analytic_module() -> None:
    tree = ast.parse((ROOT / "constructions/abdel_messih/transfer_point.py").read_text(encoding="utf-8"))
    names = {n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    names |= {
        f"{n.module}.{a.name}" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) for a in n.names
    }
    names |= {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    assert not any(s.endswith(("analytic", "rectify", "solver")) for s in names), names


def test_every_given_of_the_cell_is_an_element_of_a_parameter() -> None:
    doc = doc_of(values(distortion="aviogon-infrared-laboratory", point=(-3.0, -4.5)))
    prov = doc["provenance"]
    assert prov["r"] == {"value": "radii[5]"} and prov["r_in"] == {"value": "radii[4]"}
    assert prov["dr"]["table"] == "aviogon-infrared-laboratory" and prov["dr"]["argument"] == "radii[5]"
    assert prov["x_image"] == {"value": "point[0]"} and prov["y_image"] == {"value": "point[1]"}
    assert {prov["theta_j"]["value"], prov["theta_j1"]["value"]} == {"image_rays[21]", "image_rays[22]"}
    assert not given_points_from_params(doc)


def test_the_cell_is_named_by_its_index_in_the_parameters_as_given() -> None:
    """Radii out of order and rays given as θ′ ± 360°: the cell's data are the parameters'
    elements as given (the verifier recomputes them), and the point lands where it did."""
    base = values(point=(-0.7, 2.3))
    radii = (9.0, 2.0, 5.0, 1.0, 3.0, 8.0, 4.0, 7.0, 6.0)
    rays = tuple(
        t + 360.0 if k % 3 == 0 else t - 360.0 if k % 3 == 1 else t for k, t in enumerate(EVERY_10[::-1])
    )
    shuffled = values(point=(-0.7, 2.3), radii=radii, image_rays=rays)
    doc = doc_of(shuffled)
    assert not verify(doc) + given_points_from_params(doc)
    _, want = draft(base, SCRATCH)
    _, got = draft(shuffled, SCRATCH)
    assert got["x_map"] == pytest.approx(want["x_map"], rel=1e-9, abs=1e-9)
    assert got["y_map"] == pytest.approx(want["y_map"], rel=1e-9)


@settings(max_examples=40, deadline=None)
@given(
    x=st.floats(-10.0, 10.0),
    y=st.floats(-10.0, 20.0),
    nu=st.sampled_from([45.0, 60.0, 75.0]),
    table=st.sampled_from([None, "aviogon-infrared-laboratory"]),
    corrected=st.booleans(),
)
def test_validation_refuses_exactly_what_the_vectorised_transfer_refuses(
    x: float, y: float, nu: float, table: str | None, corrected: bool
) -> None:
    """validate_transfer (apart from the analytic module) and solve_transfer agree on which points
    can be carried over."""
    from constructions.abdel_messih.validate import validate_transfer
    from drafting.core.errors import ParamError

    v = {**TRANSFER.defaults, "point": (x, y), "nu": nu, "distortion": table, "corrected": corrected}
    try:
        validate_transfer(v)
        ok = True
    except ParamError:
        ok = False
    try:
        rc.solve_transfer(v)
        want = True
    except (rc.RectifyError, ParamError):
        want = False
    assert ok == want
    if ok and math.hypot(x, y) > 0.01:  # (a point within rounding of H′ is no cell to draft)
        _, got = draft(v, SCRATCH)
        assert got["y_map"] == pytest.approx(rc.solve_transfer(v)["y_map"], rel=1e-9)
