"""The 3D vector helpers of :mod:`drafting.core.vec3` against numpy, over hypothesis-generated vectors.

Sums, differences and scalar multiples are compared exactly (one IEEE operation per component,
as numpy does it); products, lengths and directions to a tolerance relative to the operands'
size; the interpolation is exact at its ends; the zero vector has no direction.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from drafting.core import vec3 as v
from drafting.core.errors import GeometryError

SETTINGS = settings(max_examples=200, deadline=None)
TOL = 1e-12  # relative

coord = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
vectors = st.tuples(coord, coord, coord)
scalars = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


def arr(p: tuple[float, float, float]) -> np.ndarray:
    return np.array(p, dtype=float)


def close(got: tuple[float, ...], want: np.ndarray, scale: float) -> bool:
    return bool(np.all(np.abs(np.array(got) - want) <= TOL * max(scale, 1.0) * 8))


@SETTINGS
@given(vectors, vectors, scalars)
def test_add_sub_mul_are_numpy_exactly(
    p: tuple[float, float, float], q: tuple[float, float, float], k: float
) -> None:
    assert v.add(p, q) == tuple((arr(p) + arr(q)).tolist())
    assert v.sub(p, q) == tuple((arr(p) - arr(q)).tolist())
    assert v.mul(k, p) == tuple((k * arr(p)).tolist())


@SETTINGS
@given(vectors, vectors)
def test_dot_cross_norm_against_numpy(p: tuple[float, float, float], q: tuple[float, float, float]) -> None:
    size = float(np.linalg.norm(p) * np.linalg.norm(q))
    assert abs(v.dot(p, q) - float(np.dot(arr(p), arr(q)))) <= 8 * TOL * max(size, 1.0)
    c = v.cross(p, q)
    assert close(c, np.cross(arr(p), arr(q)), size)
    # p × q is perpendicular to both, and |p × q|² + (p·q)² = |p|²|q|² (Lagrange)
    assert abs(v.dot(c, p)) <= 1e-9 * max(size * float(np.linalg.norm(p)), 1.0)
    assert abs(v.dot(c, q)) <= 1e-9 * max(size * float(np.linalg.norm(q)), 1.0)
    assert math.isclose(v.dot(c, c) + v.dot(p, q) ** 2, size * size, rel_tol=1e-9, abs_tol=1e-9)
    assert math.isclose(v.norm(p), float(np.linalg.norm(arr(p))), rel_tol=TOL, abs_tol=1e-300)


@SETTINGS
@given(vectors)
def test_unit_is_the_direction(p: tuple[float, float, float]) -> None:
    n = float(np.linalg.norm(arr(p)))
    assume(n > 1e-6)
    u = v.unit(p)
    assert close(u, arr(p) / n, 1.0)
    assert math.isclose(v.norm(u), 1.0, rel_tol=1e-14)


def test_the_zero_vector_has_no_direction() -> None:
    with pytest.raises(GeometryError, match="non-zero vector"):
        v.unit((0.0, 0.0, 0.0))
    with pytest.raises(GeometryError):
        v.perpendicular((0, 0, 0))


@SETTINGS
@given(vectors, vectors, st.floats(0.0, 1.0))
def test_lerp_against_numpy_and_exact_at_its_ends(
    p: tuple[float, float, float], q: tuple[float, float, float], t: float
) -> None:
    size = float(np.linalg.norm(p) + np.linalg.norm(q))
    assert close(v.lerp(p, q, t), arr(p) + t * (arr(q) - arr(p)), size)
    assert v.lerp(p, q, 0.0) == v.add(p, (0.0, 0.0, 0.0))
    assert v.lerp(p, q, 1.0) == v.vec3(q)


@SETTINGS
@given(vectors)
def test_perpendicular_is_a_unit_normal_horizontal_when_possible(n: tuple[float, float, float]) -> None:
    assume(float(np.linalg.norm(n)) > 1e-6)
    e = v.perpendicular(n)
    assert math.isclose(v.norm(e), 1.0, rel_tol=1e-12)
    assert abs(v.dot(e, v.unit(n))) <= 1e-12
    if math.hypot(n[0], n[1]) > 1e-6 * v.norm(n):
        assert e[2] == 0.0  # Ẑ × n̂ is horizontal
    assert v.perpendicular(n) == e  # deterministic


def test_vec3_makes_a_tuple_of_floats() -> None:
    p = v.vec3(np.array([1, 2, 3]))
    assert p == (1.0, 2.0, 3.0)
    assert all(type(c) is float for c in p)
    assert v.vec3([4, 5, 6, 7]) == (4.0, 5.0, 6.0)
