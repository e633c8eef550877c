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
