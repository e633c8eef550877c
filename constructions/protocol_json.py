"""The checkable protocol: a construction as primitive drafting operations, in JSON.

``monge protocol NAME --format json`` prints :func:`protocol_json`: every element the
construction made, with the ids of the elements it was made from and its result in sheet mm, and
every reading with the elements it measured — so that a program outside the project can re-check
each element from its inputs, and each reading from what it measured. The contract:

Top level
    ``construction``, ``params`` (the parameter values), ``scale`` (``"1:2"``, ``"5:1"``),
    ``model_per_mm`` (model units per sheet mm: the factor of every reading of the scale),
    ``given`` (the given data by name: points as ``[X, Y, Z]``, lengths in model units, angles
    in degrees), ``provenance`` (for every given name, how it follows from ``params``: see
    :mod:`drafting.tools.provenance`; a checker recomputes every given from it), ``tables`` (the rows,
    ``[[argument, value], …]``, of every table a provenance interpolates), ``views`` (for each view: ``origin``, the sheet point of the model origin, and
    ``axes``, a map from ``"X" | "Y" | "Z"`` to the sheet vector in mm of one model unit along
    it), ``elements``, ``readings``.

Each element
    ``id`` (unique, stable: ``e<step>.<k>``), ``step``, ``op``, ``inputs`` (ids of earlier
    elements only), ``label`` or null, ``class`` (the ISO 128 line class), ``view``, ``group``
    (the compound operation it belongs to, in words, or null) and its result ``shape`` in sheet
    mm: ``{"point": [x, y]}``, ``{"line": [[x, y], [x, y]]}`` (two points on it, in its
    direction), ``{"segment": [[x, y], [x, y]]}``, ``{"circle": [[cx, cy], r]}``,
    ``{"arc": [[cx, cy], r, start_deg, end_deg]}`` (counter-clockwise as seen from start to end),
    ``{"ellipse": [[cx, cy], [ux, uy], [vx, vy]]}`` (centre and two conjugate semi-diameters).

The ops, and what makes each legitimate
    - ``place``: a point of the given data; ``given`` names the datum (a point of ``given``), and
      the point is the view's projection of it (``origin + Σ coord·axes[coord]``). Nothing else
      is placed.
    - ``free``: a point chosen freely; ``on`` names what it is free on: the line (its id, also
      its only input) or ``"sheet"``. The readings do not depend on it (a test moves every free
      element and draws again).
    - ``line`` through its two input points; ``parallel`` / ``perpendicular`` to the input line
      (first) through the input point (second); ``segment`` between its two input points.
    - ``circle`` about its first input, ``radius`` either ``{"given": EXPR}`` (an expression of
      given names in model units, in a tiny language: names, ``P[0]`` for a point's coordinate,
      numbers of at most four significant digits, unary minus, ``+ - * /``, ``abs``, at most two
      names — no powers, roots or trigonometry: anything more is a construction to draw) or ``{"between": [id, id]}`` (a compass opening between two drawn points, which
      are inputs too); ``arc`` likewise.
    - ``intersect``: of two different input curves; a checker recomputes it from them: the one
      point of two lines, or of two roots (a line or circle with a circle, a line with an
      ellipse) the ``candidates`` (both, in sheet mm) and the one ``picked`` (its index).
    - ``lay_off``: a point on the input line (first) at the ``length`` from the input point
      (second), ``{"given": EXPR}`` or ``{"between": [id, id]}`` (a divider opening).
    - ``lay_off_arc``: the paper strip of a development (:mod:`drafting.dg.developments`): a point
      on the input line or circle (first) whose distance from the input point (second) along
      it equals the length of the arc about the third input from the fourth counter-clockwise
      (as seen) to the fifth.
    - ``lay_off_angle``: a line through the input point (first) at the ``angle`` from the input
      line (second; from its direction, counter-clockwise as seen), ``{"given": EXPR}``
      (degrees) or ``{"between": [line id, line id]}``.
    - A length or an angle may also be ``{"readings": EXPR}``: the same arithmetic of the names
      of readings taken in that step or before (a protractor's proportion of two angles read,
      laid off again; readings of the scale in model units). Not a given expression: every name
      is such a reading (at least one), any number of them (the limit of two names is the given
      data's); a checker evaluates it from the readings it re-measured.
    - ``ellipse`` from its centre and the ends of two conjugate semi-diameters (inputs, in that
      order).
    - Compound operations (auxiliary views, rabatment, cone ∩ cone by a sphere, line ∩
      cylinder, recall lines) appear as these primitives under a ``group``. An element with any
      other op (``unlogged``: a value the drafter was handed, not one it made) or a length
      ``{"number": x}`` (a bare number) is not legitimate.

Each reading
    ``name``, ``step``, ``instrument`` (``scale`` or ``protractor``), ``measure``
    (``distance`` between two points; ``angle`` between two lines, from the first's direction to
    the second's, counter-clockwise as seen, in (−180°, 180°]; ``coordinate`` of a point along an
    axis line from an origin point), ``of`` (the ids: the two points; the two lines; the point,
    the axis line and the origin point), ``value`` (model units — the measure in sheet mm times
    ``model_per_mm`` — or degrees) and ``unit``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from constructions.protocol import Construction

if TYPE_CHECKING:
    from drafting.core.geometry import Shape
    from drafting.sheet import Scale
    from drafting.tools.steps import Amount, Op, Reading, Step

#: what each op calls its amount
AMOUNT_KEY = {"circle": "radius", "arc": "radius", "lay_off": "length", "lay_off_angle": "angle"}


def protocol_json(
    c: Construction, values: Mapping[str, Any], scale: Scale | str | None = None
) -> dict[str, Any]:
    """The construction drafted exactly for ``values`` as the checkable protocol (see the module
    docstring): at the plate's scale (``None`` or ``"auto"``), or on a scratch frame at ``scale``."""
    from constructions.checking import scale_text
    from drafting.sheet import parse_scale

    if c.draft is None:
        raise TypeError(f"construction {c.name} has no graphical path")
    if isinstance(scale, str):
        scale = parse_scale(scale)
    if scale is None:
        placed = c.place(values)
        frame, steps = placed.frame, placed.steps
    else:
        frame = c.frame(values, scale)
        steps = c.run(values, frame)[0]
    return document(c.name, values, scale_text(frame), frame.scale, steps)


def document(
    name: str, values: Mapping[str, Any], scale: str, frame_scale: float, steps: tuple[Step, ...]
) -> dict[str, Any]:
    """The protocol of drafted ``steps`` (see the module docstring); ``frame_scale`` stands for
    ``model_per_mm`` when the steps declared none."""
    given: dict[str, Any] = {}
    provenance: dict[str, Any] = {}
    tables: dict[str, Any] = {}
    views: dict[str, Any] = {}
    model_per_mm: float | None = None
    for s in steps:
        for key, v in s.given:
            given.setdefault(key, list(v) if isinstance(v, tuple) else v)
        for key, src in s.provenance:
            provenance.setdefault(key, _plain(src))
        for key, rows in s.tables:
            tables.setdefault(key, _plain(rows))
        for view in s.views:
            views.setdefault(
                view.name, {"origin": list(view.origin), "axes": {k: list(vec) for k, vec in view.axes}}
            )
        if model_per_mm is None and s.model_per_mm is not None:
            model_per_mm = s.model_per_mm
    return {
        "construction": name,
        "params": {k: _plain(v) for k, v in values.items()},
        "scale": scale,
        "model_per_mm": model_per_mm if model_per_mm is not None else frame_scale,
        "given": given,
        "provenance": provenance,
        "tables": tables,
        "views": views,
        "elements": [element(op) for s in steps for op in s.log],
        "readings": [reading(r) for s in steps for r in s.readings],
    }


def element(op: Op) -> dict[str, Any]:
    out: dict[str, Any] = {
        "id": op.id,
        "step": op.step,
        "op": op.op,
        "inputs": list(op.inputs),
        "label": op.label,
        "class": op.cls.value,
        "view": op.shape.view,
        "group": op.group,
        "shape": shape(op.shape),
    }
    if op.op == "place":
        out["given"] = op.given
    if op.op == "free":
        out["on"] = op.inputs[0] if op.inputs else "sheet"
    if op.candidates:
        out["candidates"] = [[p.x, p.y] for p in op.candidates]
        out["picked"] = op.picked
    if op.amount is not None:
        out[AMOUNT_KEY.get(op.op, "amount")] = amount(op.amount)
    return out


def amount(a: Amount) -> dict[str, Any]:
    if a.given is not None:
        return {"given": a.given}
    if a.between is not None:
        return {"between": list(a.between)}
    if a.readings is not None:
        return {"readings": a.readings}
    return {"number": a.number}


def reading(r: Reading) -> dict[str, Any]:
    return {
        "name": r.name,
        "step": r.step,
        "instrument": r.instrument,
        "measure": r.measure,
        "of": list(r.of),
        "value": r.value,
        "unit": r.unit,
    }


def shape(s: Shape) -> dict[str, Any]:
    """A shape in the protocol's form (sheet mm)."""
    from drafting.core.geometry import Arc, Circle, Ellipse, Line, Point, Polyline, Ray, Segment

    if isinstance(s, Point):
        return {"point": [s.x, s.y]}
    if isinstance(s, Line):
        return {"line": [[s.p.x, s.p.y], [s.q.x, s.q.y]]}
    if isinstance(s, Segment):
        return {"segment": [[s.p.x, s.p.y], [s.q.x, s.q.y]]}
    if isinstance(s, Circle):
        return {"circle": [[s.center.x, s.center.y], s.radius]}
    if isinstance(s, Arc):
        return {"arc": [[s.center.x, s.center.y], s.radius, s.start_deg, s.start_deg + s.sweep_deg]}
    if isinstance(s, Ellipse):
        return {"ellipse": [[s.center.x, s.center.y], list(s.u), list(s.v)]}
    if isinstance(s, Ray):
        return {"line": [[s.origin.x, s.origin.y], [s.through.x, s.through.y]]}
    if isinstance(s, Polyline):
        return {"polyline": [[p.x, p.y] for p in s.points]}
    raise TypeError(f"no protocol form for {type(s).__name__}")


def _plain(v: Any) -> Any:
    if isinstance(v, (tuple, list)):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    return v
