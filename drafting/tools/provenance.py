"""Where a given datum comes from: its provenance, as the checkable protocol states it.

Every datum a construction declares (:meth:`~drafting.tools.logbook.Logbook.datum`) says how it follows
from the parameters, so that a program outside the project can recompute it from ``params``:

- ``{"value": REF}``: a parameter (``"P"``, ``"nu"``), a component or list element of one
  (``"xy[0]"``, ``"radii[4]"``) or ``"0"``; the default, for a datum named after its parameter;
- ``{"point": [REF, REF, REF]}``: a point of such values (``["0", "0", "Z0"]``);
- ``{"table": NAME, "argument": REF, "factor": REF | None}``: a tabulated value of the table a
  parameter names (``distortion = "aviogon-infrared-laboratory"``), the table's rows in the
  protocol (``tables``), interpolated at the argument (``"pchip"``: the monotone
  cubic of Fritsch & Carlson, or ``"linear"``), times the factor;
- ``{"frame": "origin" | "Y+" | "Y-"}``: a point of the frame on the Y axis, (0, 0, 0) or
  (0, ±10 · model_per_mm, 0): the ground line's points, set by the scale, not by the data.

Nothing else is a given: a value computed from the parameters (a formula, a square root, the
analytic answer) is a construction to draw.

Also here, for the honesty tests: :func:`moving_free`, under which every point the drafter takes
freely (:meth:`~drafting.tools.instruments.Drafter.free`, a free ``lay_off``) is moved by a fixed
pseudo-random amount, so that a test can show that no reading depends on it.
"""

from __future__ import annotations

import contextvars
import zlib
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any

from drafting.core.geometry import Line, Point

Source = dict[str, Any]


def value(ref: str) -> Source:
    """A parameter, a component or list element of one (``"xy[1]"``), or ``"0"``."""
    return {"value": ref}


def point(x: str, y: str, z: str) -> Source:
    """A point of parameters, their components and zeros: ``point("0", "0", "Z0")``."""
    return {"point": [x, y, z]}


def frame(which: str) -> Source:
    """A point of the frame on the Y axis: ``"origin"``, ``"Y+"`` or ``"Y-"``."""
    if which not in ("origin", "Y+", "Y-"):
        raise ValueError(f"a frame point is origin, Y+ or Y-, not {which!r}")
    return {"frame": which}


def table(name: str, argument: str, factor: str | None = None, interpolation: str = "pchip") -> Source:
    """A value of the table ``name`` (declared with its rows) at ``argument``, times ``factor``."""
    return {"table": name, "argument": argument, "factor": factor, "interpolation": interpolation}


def rows(pairs: Sequence[tuple[float, float]]) -> list[list[float]]:
    """A table's rows as the protocol lists them: ``[[argument, value], …]``."""
    return [[float(a), float(b)] for a, b in pairs]


def check(source: object) -> None:
    """TypeError unless ``source`` has one of the forms above (checked where a datum is
    declared, so that an author learns it there; whether it holds is the verifier's task)."""
    forms = {"value": str, "point": list, "frame": str, "table": str}
    if not isinstance(source, dict) or len(set(source) & set(forms)) != 1:
        raise TypeError(f"a provenance is one of {sorted(forms)} (drafting.tools.provenance), not {source!r}")
    (key,) = set(source) & set(forms)
    if not isinstance(source[key], forms[key]):
        raise TypeError(f"a provenance's {key!r} is a {forms[key].__name__}, not {source[key]!r}")


# ----------------------------------------------------------------------------------------------
# moving the free points (tests)

_MOVES: contextvars.ContextVar[tuple[float, int, set[str]] | None] = contextvars.ContextVar(
    "monge_free_moves", default=None
)


@contextmanager
def moving_free(shift_mm: float, seed: int = 0) -> Iterator[set[str]]:
    """While open, every free point is moved by up to ``shift_mm`` (along its line if it is taken
    on one), by an amount fixed by its id and ``seed``; yields the set of the ids moved."""
    moved: set[str] = set()
    token = _MOVES.set((shift_mm, seed, moved))
    try:
        yield moved
    finally:
        _MOVES.reset(token)


def shifted(eid: str, p: Point, on: Line | None) -> Point:
    """``p`` as :func:`moving_free` moves the free point ``eid`` (unmoved outside it)."""
    state = _MOVES.get()
    if state is None:
        return p
    shift, seed, moved = state
    h = zlib.crc32(f"{seed}:{eid}".encode())
    a = ((h & 0xFFFF) / 0xFFFF - 0.5) * 2.0 * shift
    b = ((h >> 16) / 0xFFFF - 0.5) * 2.0 * shift
    a = a if abs(a) > 0.1 * shift else 0.5 * shift  # a move, never next to none
    moved.add(eid)
    if on is not None:
        ux, uy = on.direction
        return Point(p.x + a * ux, p.y + a * uy, p.view)
    return Point(p.x + a, p.y + b, p.view)
