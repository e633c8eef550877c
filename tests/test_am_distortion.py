"""Radial distortion tables: parsing, units, errors, and the monotone cubic interpolant."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.abdel_messih import distortion
from drafting.core.errors import ParamError

SHARED = Path(__file__).resolve().parents[1] / "constructions" / "abdel_messih" / "data"


def test_shipped_tables_by_name_and_path() -> None:
    for name, file in distortion.SHIPPED.items():
        by_name = distortion.load(name)
        by_path = distortion.load(str(SHARED / file))
        assert by_name.r == by_path.r and by_name.dr == by_path.dr
        assert by_name.source == name


def test_units_converted_to_cm() -> None:
    usgs = distortion.load("usgs-osl3221-wild-rc30-uag")
    # 20.21 mm, −1 µm; the field_angle_deg column is ignored
    assert abs(usgs.r[0] - 2.021) <= 1e-12 and abs(usgs.dr[0] - (-1e-4)) <= 1e-15
    assert abs(usgs.r_max - 12.882) <= 1e-12 and abs(usgs.dr[-1] - 3e-4) <= 1e-15
    lab = distortion.load("aviogon-infrared-laboratory")
    assert lab.r[-1] == 15.0 and abs(lab.dr[-1] - 0.047) <= 1e-15


@pytest.mark.parametrize(
    ("header", "scale_r", "scale_dr"),
    [
        ("radial_distance_mm,radial_distortion_um", 0.1, 1e-4),
        ("radial_distance_cm,radial_distortion_mm", 1.0, 0.1),
        ("radial_distance_um,radial_distortion_cm", 1e-4, 1.0),
        ("Radial distance (mm),Radial distortion (µm)", 0.1, 1e-4),
        ("note,radial_distortion_um,radial_distance_mm", None, None),
    ],
)
def test_units_by_header_suffix(header: str, scale_r: float | None, scale_dr: float | None) -> None:
    if scale_r is None:  # columns in another order, with an extra one
        t = distortion.parse(f"{header}\nx,-2,10\ny,5,20\n", "t")
        assert t.r == (1.0, 2.0) and t.dr == (-2e-4, 5e-4)
        return
    assert scale_dr is not None
    t = distortion.parse(f"# comment\n{header}\n10,-2\n20,5\n", "t")
    assert t.r == (10 * scale_r, 20 * scale_r)
    assert t.dr == (-2 * scale_dr, 5 * scale_dr)


def test_anchor_at_zero_and_knots() -> None:
    t = distortion.load("aviogon-infrared-laboratory")
    assert t(0.0) == 0.0
    for r, dr in zip(t.r, t.dr, strict=True):
        assert abs(t(r) - dr) <= 1e-15
    # between 0 and the first row the curve stays within [−100 µm, 0]
    for i in range(1, 100):
        v = t(0.02 * i)
        assert -0.01 - 1e-15 <= v <= 1e-15


def test_interpolant_is_continuously_differentiable() -> None:
    t = distortion.load("usgs-osl3221-wild-rc30-uag")
    for r in t.r[:-1]:
        eps = 1e-7
        left = (t(r) - t(r - eps)) / eps
        right = (t(r + eps) - t(r)) / eps
        assert abs(left - right) <= 1e-5 * max(1e-4, abs(left))


def test_out_of_range_radius_names_radius_and_range() -> None:
    t = distortion.load("usgs-osl3221-wild-rc30-uag")
    with pytest.raises(ParamError) as info:
        t(13.5)
    msg = str(info.value)
    assert info.value.key == "radii" and "13.5" in msg and "0 to 12.882 cm" in msg
    with pytest.raises(ParamError):
        t(-1.0)


def _write(tmp_path: Path, text: str) -> str:
    p = tmp_path / "table.csv"
    p.write_text(text, encoding="utf-8")
    return str(p)


@pytest.mark.parametrize(
    ("text", "pieces"),
    [
        ("radial_distance_mm,radial_distortion_um\n20,-1\n40,abc\n", ["line 3", "'abc' is not a number"]),
        (
            "radial_distance_mm,radial_distortion_um\n20,-1\n40,-2,7\n",
            ["line 3", "3 columns", "header has 2"],
        ),
        ("radial_distance_mm,radial_distortion_um\n20\n", ["line 2", "1 columns"]),
        ("r,dr\n20,-1\n40,-2\n", ["line 1", "does not name the columns with units", "radial_distance_mm"]),
        ("radial_distance_in,radial_distortion_um\n20,-1\n40,-2\n", ["does not name the columns"]),
        ("20,-1\n40,-2\n", ["line 1", "does not name the columns"]),
        (
            "radial_distance_mm,radial_distortion_um\n20,-1\n10,-2\n",
            ["not increasing", "10 mm follows 20 mm"],
        ),
        ("radial_distance_mm,radial_distortion_um\n20,-1\n20,-2\n", ["not increasing"]),
        ("radial_distance_mm,radial_distortion_um\n20,-1\n", ["1 data row", "at least 2"]),
        ("radial_distance_mm,radial_distortion_um\n", ["0 data rows", "at least 2"]),
        ("# only a comment\n\n", ["is empty"]),
        ("radial_distance_mm,radial_distortion_um\n20,-1\n40,inf\n", ["line 3", "finite"]),
        ("radial_distance_mm,radial_distortion_um\n-20,-1\n40,-2\n", ["negative"]),
    ],
)
def test_malformed_tables(tmp_path: Path, text: str, pieces: list[str]) -> None:
    path = _write(tmp_path, text)
    with pytest.raises(ParamError) as info:
        distortion.load(path)
    msg = str(info.value)
    assert info.value.key == "distortion" and path in msg and "\n" not in msg
    for piece in pieces:
        assert piece in msg


def test_missing_file_and_directory(tmp_path: Path) -> None:
    with pytest.raises(ParamError, match="no such file"):
        distortion.load(str(tmp_path / "absent.csv"))
    with pytest.raises(ParamError, match="directory"):
        distortion.load(str(tmp_path))
    bad = tmp_path / "latin1.csv"
    bad.write_bytes(b"radial_distance_mm,radial_distortion_um\n20,\xb5\n")
    with pytest.raises(ParamError, match="UTF-8"):
        distortion.load(str(bad))


def test_row_at_zero_is_kept() -> None:
    t = distortion.parse("radial_distance_mm,radial_distortion_um\n0,0\n10,2\n20,3\n", "t")
    assert t.curve.xs == (0.0, 1.0, 2.0)


# --- the PCHIP interpolant ----------------------------------------------------------------------------


@st.composite
def data(draw: st.DrawFn) -> tuple[list[float], list[float]]:
    n = draw(st.integers(2, 12))
    steps = draw(st.lists(st.floats(0.01, 10.0), min_size=n - 1, max_size=n - 1))
    x0 = draw(st.floats(-10.0, 10.0))
    xs = [x0]
    for s in steps:
        xs.append(xs[-1] + s)
    ys = draw(st.lists(st.floats(-100.0, 100.0), min_size=n, max_size=n))
    return xs, ys


@settings(max_examples=300, deadline=None)
@given(data())
def test_pchip_never_overshoots(d: tuple[list[float], list[float]]) -> None:
    xs, ys = d
    f = distortion.pchip(xs, ys)
    for i in range(len(xs) - 1):
        lo, hi = min(ys[i], ys[i + 1]), max(ys[i], ys[i + 1])
        tol = 1e-9 * max(1.0, abs(lo), abs(hi))
        assert abs(f(xs[i]) - ys[i]) <= tol
        for j in range(1, 20):
            x = xs[i] + (xs[i + 1] - xs[i]) * j / 20
            v = f(x)
            assert lo - tol <= v <= hi + tol
    assert abs(f(xs[-1]) - ys[-1]) <= 1e-9 * max(1.0, abs(ys[-1]))


@settings(max_examples=100, deadline=None)
@given(data())
def test_pchip_is_monotone_on_monotone_data(d: tuple[list[float], list[float]]) -> None:
    xs, ys = d
    ys = sorted(ys)
    f = distortion.pchip(xs, ys)
    grid = [min(xs[0] + (xs[-1] - xs[0]) * k / 400, xs[-1]) for k in range(401)]
    vals = [f(x) for x in grid]
    assert all(b >= a - 1e-9 for a, b in itertools.pairwise(vals))


def test_pchip_reproduces_a_line_and_rejects_bad_input() -> None:
    f = distortion.pchip([0, 1, 3, 4], [1, 3, 7, 9])
    for x in (0.0, 0.5, 2.0, 3.7, 4.0):
        assert math.isclose(f(x), 1 + 2 * x, rel_tol=1e-12)
    with pytest.raises(ValueError):
        f(4.5)
    with pytest.raises(ValueError):
        distortion.pchip([0, 0], [1, 2])
    with pytest.raises(ValueError):
        distortion.pchip([0], [1])
