"""An independent checker of the JSON protocol, and the protocol of every construction checked.

:func:`verify` knows nothing of the project: it reads the JSON document of
:func:`constructions.protocol_json.protocol_json` (the contract is its module docstring) and
re-checks every element from its inputs and every reading from what it measured, to 1e-6 mm,
with plain arithmetic (intersections recomputed from their two curves). :func:`provenance_problems`
(also :func:`given_points_from_params`) recomputes every given datum from ``params`` by its stated
provenance (a parameter, an element of one, 0, a point of such, a tabulated value from the rows
in the protocol, a frame point on the Y axis): a value computed on the side cannot pass as given.

Every registered construction is checked at its defaults and at random valid parameters
(``sample``), and the checker is shown to fail on a moved point, a changed reading, a placed
point that is not given, and a missing input id.
"""

from __future__ import annotations

import ast
import copy
import itertools
import json
import math
import random
from collections.abc import Callable
from typing import Any

import pytest

from constructions.protocol_json import protocol_json
from constructions.registry import builtin

TOL = 1e-6  #: mm
TOL_DIR = TOL / 1000.0  #: radians: 1e-6 mm over a metre of drawing

Doc = dict[str, Any]
XY = tuple[float, float]


# ----------------------------------------------------------------------------------------------
# plain geometry on the JSON shapes


def _xy(v: list[float]) -> XY:
    return (float(v[0]), float(v[1]))


def _sub(a: XY, b: XY) -> XY:
    return (a[0] - b[0], a[1] - b[1])


def _dist(a: XY, b: XY) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def _unit(a: XY, b: XY) -> XY:
    n = _dist(a, b)
    return ((b[0] - a[0]) / n, (b[1] - a[1]) / n)


def _cross(u: XY, v: XY) -> float:
    return u[0] * v[1] - u[1] * v[0]


def _heading(u: XY) -> float:
    """Degrees, counter-clockwise as seen on the y-down sheet."""
    return math.degrees(math.atan2(-u[1], u[0]))


def _angle_diff(a: float, b: float) -> float:
    """|a − b| modulo 360°, in degrees."""
    return abs((a - b + 180.0) % 360.0 - 180.0)


class Bad(Exception):
    """An element or a reading that does not follow from its inputs."""


def point(shape: dict[str, Any]) -> XY:
    if "point" not in shape:
        raise Bad(f"expected a point, got {sorted(shape)}")
    return _xy(shape["point"])


def straight(shape: dict[str, Any]) -> tuple[XY, XY]:
    """The two defining points of a line or a segment."""
    for kind in ("line", "segment"):
        if kind in shape:
            a, b = _xy(shape[kind][0]), _xy(shape[kind][1])
            if _dist(a, b) == 0:
                raise Bad(f"a {kind} through one point twice")
            return a, b
    raise Bad(f"expected a line, got {sorted(shape)}")


def off_line(p: XY, line: tuple[XY, XY]) -> float:
    a, b = line
    return abs(_cross(_unit(a, b), _sub(p, a)))


def off_curve(p: XY, shape: dict[str, Any]) -> float:
    """The distance (mm) of p from a line, segment, circle, arc or ellipse."""
    if "line" in shape or "segment" in shape:
        return off_line(p, straight(shape))
    if "circle" in shape or "arc" in shape:
        c, r = shape.get("circle") or shape["arc"]
        return abs(_dist(p, _xy(c)) - float(r))
    if "ellipse" in shape:
        c, u, v = (_xy(t) for t in shape["ellipse"])
        det = _cross(u, v)
        w = _sub(p, c)
        alpha, beta = _cross(w, v) / det, _cross(u, w) / det
        n = math.hypot(alpha, beta)
        near = (c[0] + (alpha * u[0] + beta * v[0]) / n, c[1] + (alpha * u[1] + beta * v[1]) / n)
        return _dist(p, near)
    raise Bad(f"expected a curve, got {sorted(shape)}")


def _circle(shape: dict[str, Any]) -> tuple[XY, float] | None:
    if "circle" in shape or "arc" in shape:
        c, r = (shape.get("circle") or shape["arc"])[:2]
        return _xy(c), float(r)
    return None


def same_curve(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Whether two curves are one: coincident lines, or circles of one centre and radius."""
    if ("line" in a or "segment" in a) and ("line" in b or "segment" in b):
        p, q = straight(b)
        return off_line(p, straight(a)) <= TOL and off_line(q, straight(a)) <= TOL
    ca, cb = _circle(a), _circle(b)
    if ca and cb:
        return _dist(ca[0], cb[0]) <= TOL and abs(ca[1] - cb[1]) <= TOL
    return a == b


def candidates(a: dict[str, Any], b: dict[str, Any]) -> list[XY]:
    """The intersections of two curves, recomputed with plain arithmetic."""
    lines = [s for s in (a, b) if "line" in s or "segment" in s]
    if len(lines) == 2:
        (p, q), (r, t) = straight(a), straight(b)
        u, v = _sub(q, p), _sub(t, r)
        den = _cross(u, v)
        if den == 0:
            return []
        k = _cross(_sub(r, p), v) / den
        return [(p[0] + k * u[0], p[1] + k * u[1])]
    other = b if lines and lines[0] is a else a
    if lines:
        p, q = straight(lines[0])
        u = _unit(p, q)
        circ = _circle(other)
        if circ:  # |p + t u − c|² = r²
            c, r = circ
            w = _sub(p, c)
            bq = u[0] * w[0] + u[1] * w[1]
            disc = bq * bq - (w[0] ** 2 + w[1] ** 2 - r * r)
            if disc < -1e-9:
                return []
            ts = sorted({-bq - math.sqrt(max(disc, 0.0)), -bq + math.sqrt(max(disc, 0.0))})
            return [(p[0] + t * u[0], p[1] + t * u[1]) for t in ts]
        if "ellipse" in other:  # p + t u = c + α u_e + β v_e, α² + β² = 1
            c, ue, ve = (_xy(t) for t in other["ellipse"])
            det = _cross(ue, ve)
            w = _sub(p, c)
            a0, b0 = _cross(w, ve) / det, _cross(ue, w) / det
            a1, b1 = _cross(u, ve) / det, _cross(ue, u) / det
            qa, qb, qc = a1 * a1 + b1 * b1, 2 * (a0 * a1 + b0 * b1), a0 * a0 + b0 * b0 - 1
            disc = qb * qb - 4 * qa * qc
            if disc < -1e-12:
                return []
            ts = {(-qb - math.sqrt(max(disc, 0.0))) / (2 * qa), (-qb + math.sqrt(max(disc, 0.0))) / (2 * qa)}
            return [(p[0] + t * u[0], p[1] + t * u[1]) for t in sorted(ts)]
        raise Bad(f"no intersection of a line and {sorted(other)}")
    ca, cb = _circle(a), _circle(b)
    if ca and cb:
        (c1, r1), (c2, r2) = ca, cb
        dd = _dist(c1, c2)
        if dd == 0:
            return []
        x = (dd * dd + r1 * r1 - r2 * r2) / (2 * dd)
        hh = r1 * r1 - x * x
        if hh < -1e-9:
            return []
        e = _unit(c1, c2)
        m = (c1[0] + x * e[0], c1[1] + x * e[1])
        hs = sorted({-math.sqrt(max(hh, 0.0)), math.sqrt(max(hh, 0.0))})
        return [(m[0] - h * e[1], m[1] + h * e[0]) for h in hs]
    raise Bad(f"no intersection of {sorted(a)} and {sorted(b)}")


# ----------------------------------------------------------------------------------------------
# the given expressions: a tiny language, no powers, roots or trigonometry

MAX_NAMES = 2  #: names (or ``P[i]``) in one given expression
MAX_DIGITS = 4  #: significant digits of a number in a given expression: a constant of the method


def _digits(x: float) -> int:
    text = repr(float(x)).lower()
    if "e" in text or "inf" in text or "nan" in text:
        return 99
    return len(text.replace("-", "").replace(".", "").strip("0")) or 1


def evaluate(
    expr: str, names: dict[str, Any], *, max_names: int | None = MAX_NAMES, of: str = "given"
) -> float:
    """The value of ``expr`` from ``names`` (the given data, or the parameters); :class:`Bad` for
    anything but names, ``name[i]``, numbers of at most :data:`MAX_DIGITS` significant digits,
    unary minus, ``+ - * /``, ``abs`` and at most ``max_names`` names (:data:`MAX_NAMES`, a
    given expression's limit; ``None``: any number, for a formula of readings, which
    :func:`evaluate_readings` evaluates). ``of`` names what the names stand for, in the messages.
    Evaluated by walking the parse tree, never by ``eval``."""
    used = [0]

    def ev(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and type(node.value) in (int, float):
            if _digits(node.value) > MAX_DIGITS:
                raise Bad(
                    f"{expr!r}: the number {node.value!r} is no constant of a method (a computed value?)"
                )
            return float(node.value)
        if isinstance(node, (ast.Name, ast.Subscript)):
            used[0] += 1
            if max_names is not None and used[0] > max_names:
                raise Bad(f"{expr!r}: more than {max_names} names: a formula, not a given")
        if isinstance(node, ast.Name):
            v = names.get(node.id)
            if not isinstance(v, (int, float)) or isinstance(v, bool):
                raise Bad(f"{expr!r}: {node.id!r} is not a {of} number")
            return float(v)
        if isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name):
            v = names.get(node.value.id)
            index = node.slice
            if (
                not isinstance(v, list)
                or not isinstance(index, ast.Constant)
                or type(index.value) is not int
                or not 0 <= index.value < len(v)
                or not isinstance(v[index.value], (int, float))
            ):
                raise Bad(f"{expr!r}: {ast.unparse(node)} is not a component of a {of} point or list")
            return float(v[index.value])
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            return -ev(node.operand)
        if isinstance(node, ast.BinOp):
            ops: dict[type, Callable[[float, float], float]] = {
                ast.Add: lambda x, y: x + y,
                ast.Sub: lambda x, y: x - y,
                ast.Mult: lambda x, y: x * y,
                ast.Div: lambda x, y: x / y,
            }
            if type(node.op) in ops:
                return ops[type(node.op)](ev(node.left), ev(node.right))
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id == "abs"
            and len(node.args) == 1
            and not node.keywords
        ):
            return abs(ev(node.args[0]))
        raise Bad(f"{expr!r}: {ast.unparse(node)} is not allowed in a {of} expression")

    if not isinstance(expr, str) or len(expr) > 1000:
        raise Bad(f"{expr!r} is not an expression")
    try:
        tree = ast.parse(expr, mode="eval")
    except SyntaxError:
        raise Bad(f"{expr!r} is not an expression") from None
    return ev(tree)


def evaluate_readings(expr: str, readings: dict[str, Any]) -> float:
    """The value of a formula of readings (an amount ``{"readings": EXPR}``): the language of
    :func:`evaluate` with names that are all among ``readings`` (those taken by then), at least
    one of them, and no limit on their number — a formula of what was measured is arithmetic on
    the drawing (the protractor's proportion α·Δ/Δ′), not given data; a given name, a parameter
    or a reading not taken yet is :class:`Bad`, and so is a formula of numbers alone."""
    if not isinstance(expr, str):
        raise Bad(f"{expr!r} is not an expression")
    try:
        tree = ast.parse(expr, mode="eval")
    except SyntaxError:
        raise Bad(f"{expr!r} is not an expression") from None
    called = {id(n.func) for n in ast.walk(tree) if isinstance(n, ast.Call)}  # abs: the grammar's
    used = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and id(n) not in called}
    if not used:
        raise Bad(f"{expr!r}: a formula of readings names at least one reading (a bare number is no amount)")
    for name in sorted(used):
        if name not in readings:
            raise Bad(f"{expr!r}: {name!r} is not a reading taken in this step or before")
    return evaluate(expr, readings, max_names=None, of="reading")


def reference(ref: str, params: dict[str, Any]) -> Any:
    """A provenance reference: ``"0"``, a parameter ``"P"`` or its element ``"xy[1]"``."""
    if ref == "0":
        return 0.0
    if isinstance(ref, str) and ref in params:
        return params[ref]
    try:
        node = ast.parse(ref, mode="eval").body if isinstance(ref, str) else None
    except SyntaxError:
        node = None
    if (
        isinstance(node, ast.Subscript)
        and isinstance(node.value, ast.Name)
        and isinstance(node.slice, ast.Constant)
        and type(node.slice.value) is int
    ):
        v = params.get(node.value.id)
        if isinstance(v, list) and 0 <= node.slice.value < len(v):
            return v[node.slice.value]
    raise Bad(f"{ref!r} is neither 0 nor a parameter nor an element of one")


def pchip_at(rows: list[list[float]], x: float) -> float:
    """The monotone cubic of Fritsch & Carlson through ``rows`` (Fritsch–Butland interior
    slopes, three-point end slopes kept monotone), at ``x`` within the rows."""
    xs, ys = [float(r[0]) for r in rows], [float(r[1]) for r in rows]
    m = len(xs)
    if m < 2 or any(b <= a for a, b in itertools.pairwise(xs)) or not xs[0] <= x <= xs[-1]:
        raise Bad(f"no interpolation at {x} in the rows {rows[:3]}…")
    h = [xs[i + 1] - xs[i] for i in range(m - 1)]
    dl = [(ys[i + 1] - ys[i]) / h[i] for i in range(m - 1)]

    def sgn(v: float) -> int:
        return (v > 0) - (v < 0)

    def end(h0: float, h1: float, d0: float, d1: float) -> float:
        e = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
        if sgn(e) != sgn(d0):
            return 0.0
        return 3 * d0 if sgn(d0) != sgn(d1) and abs(e) > abs(3 * d0) else e

    ds = [dl[0]] * 2 if m == 2 else [0.0] * m
    if m > 2:
        for i in range(1, m - 1):
            if sgn(dl[i - 1]) * sgn(dl[i]) > 0:
                w1, w2 = 2 * h[i] + h[i - 1], h[i] + 2 * h[i - 1]
                ds[i] = (w1 + w2) / (w1 / dl[i - 1] + w2 / dl[i])
        ds[0], ds[-1] = end(h[0], h[1], dl[0], dl[1]), end(h[-1], h[-2], dl[-1], dl[-2])
    i = max(0, min(m - 2, max(k for k in range(m) if xs[k] <= x)))
    t = (x - xs[i]) / h[i]
    return (
        (2 * t**3 - 3 * t**2 + 1) * ys[i]
        + (t**3 - 2 * t**2 + t) * h[i] * ds[i]
        + (-2 * t**3 + 3 * t**2) * ys[i + 1]
        + (t**3 - t**2) * h[i] * ds[i + 1]
    )


def recompute_given(name: str, src: Any, doc: Doc) -> Any:
    """The given datum ``name`` recomputed from ``params`` by its provenance."""
    params = doc["params"]
    if not isinstance(src, dict) or len(set(src) & {"value", "point", "frame", "table"}) != 1:
        raise Bad(f"no provenance, or not one of value, point, frame, table: {src!r}")
    if "value" in src:
        return reference(src["value"], params)
    if "point" in src:
        refs = src["point"]
        if not isinstance(refs, list) or len(refs) != 3:
            raise Bad(f"a point of three references, not {refs!r}")
        return [reference(r, params) for r in refs]
    if "frame" in src:
        ten = 10.0 * float(doc["model_per_mm"])
        at = {"origin": 0.0, "Y+": ten, "Y-": -ten}
        if src["frame"] not in at:
            raise Bad(f"the frame has origin, Y+ and Y-, not {src['frame']!r}")
        return [0.0, at[src["frame"]], 0.0]
    rows = doc.get("tables", {}).get(src["table"])
    if not isinstance(rows, list):
        raise Bad(f"the table {src['table']!r} is not in the protocol")
    if src["table"] not in [v for v in params.values() if isinstance(v, str)]:
        raise Bad(f"the table {src['table']!r} is not one a parameter names (a table made up on the side?)")
    if src.get("interpolation", "pchip") not in ("pchip", "linear"):
        raise Bad(f"no interpolation {src.get('interpolation')!r}")
    x = float(reference(src["argument"], params))
    if src.get("interpolation", "pchip") == "linear":
        v = pchip_at([rows[0], rows[-1]], x) if len(rows) == 2 else _linear(rows, x)
    else:
        v = pchip_at(rows, x)
    factor = src.get("factor")
    return v * float(reference(factor, params)) if factor else v


def _linear(rows: list[list[float]], x: float) -> float:
    for (a, fa), (b, fb) in itertools.pairwise(rows):
        if a <= x <= b:
            return fa + (fb - fa) * (x - a) / (b - a)
    raise Bad(f"{x} outside the table")


def provenance_problems(doc: Doc) -> list[str]:
    """Every given datum that does not follow from ``params`` by its stated provenance."""
    out = []
    prov = doc.get("provenance", {})
    for name, v in doc["given"].items():
        kind = "point" if isinstance(v, list) else "number"
        try:
            want = recompute_given(name, prov.get(name), doc)
            if isinstance(v, list) != isinstance(want, list) or (isinstance(v, list) and len(v) != len(want)):
                raise Bad(f"its provenance gives {want!r}")
            pairs = zip(v, want, strict=True) if isinstance(v, list) else [(v, want)]
            for got, w in pairs:
                if not isinstance(w, (int, float)) or not math.isclose(
                    float(got), float(w), rel_tol=1e-12, abs_tol=1e-12
                ):
                    raise Bad(f"its provenance {prov.get(name)!r} gives {want!r}")
        except (Bad, KeyError, TypeError, ValueError, IndexError, ZeroDivisionError) as exc:
            out.append(f"given {kind} {name} = {v}: {exc}")
    return out


# ----------------------------------------------------------------------------------------------
# the checker


def verify(doc: Doc) -> list[str]:
    """Every problem of the protocol ``doc``, one line each (none: it verifies)."""
    problems: list[str] = []
    for key in ("construction", "params", "scale", "model_per_mm", "given", "views", "elements", "readings"):
        if key not in doc:
            problems.append(f"no {key!r} at the top level")
    if problems:
        return problems
    mpm = float(doc["model_per_mm"])
    given, views = doc["given"], doc["views"]
    taken = [r for r in doc["readings"] if isinstance(r, dict)]
    seen: dict[str, dict[str, Any]] = {}
    for el in doc["elements"]:
        eid = el.get("id")
        try:
            if eid in seen:
                raise Bad("the id is used twice")
            for i in el["inputs"]:
                if i not in seen:
                    raise Bad(f"input {i!r} is not an earlier element")
            check_element(el, [seen[i]["shape"] for i in el["inputs"]], seen, given, views, mpm, taken)
        except (Bad, KeyError, TypeError, ValueError, IndexError, ZeroDivisionError) as exc:
            problems.append(
                f"element {eid} ({el.get('op')}, step {el.get('step')}, {el.get('label')!r}): {exc}"
            )
        seen[eid] = el
    for r in doc["readings"]:
        try:
            check_reading(r, seen, mpm)
        except (Bad, KeyError, TypeError, ValueError, IndexError, ZeroDivisionError) as exc:
            problems.append(f"reading {r.get('name')!r} (step {r.get('step')}): {exc}")
    return problems


def _from_readings(expr: str, el: dict[str, Any], taken: list[dict[str, Any]]) -> float:
    """The value of ``expr`` from the readings taken in the element's step or before."""
    before = {r["name"]: r["value"] for r in taken if r.get("step", math.inf) <= el["step"]}
    return evaluate_readings(expr, before)


def _length(
    el: dict[str, Any],
    key: str,
    seen: dict[str, Any],
    given: dict[str, Any],
    mpm: float,
    taken: list[dict[str, Any]] = [],  # noqa: B006 (read only)
) -> float:
    """The length (mm) an element states: given data, readings taken before, or an opening
    between two input points."""
    how = el.get(key)
    if not isinstance(how, dict):
        raise Bad(f"no {key}")
    if "given" in how:
        return abs(evaluate(how["given"], given)) / mpm
    if "readings" in how:
        return abs(_from_readings(how["readings"], el, taken)) / mpm
    if "between" in how:
        a, b = how["between"]
        if a not in el["inputs"] or b not in el["inputs"]:
            raise Bad(f"the opening {a}–{b} is not among the inputs")
        return _dist(point(seen[a]["shape"]), point(seen[b]["shape"]))
    raise Bad(f"a {key} {how} that is neither given data nor an opening between drawn points")


def check_element(
    el: dict[str, Any],
    ins: list[dict[str, Any]],
    seen: dict[str, Any],
    given: dict[str, Any],
    views: dict[str, Any],
    mpm: float,
    taken: list[dict[str, Any]] = [],  # noqa: B006 (read only)
) -> None:
    op, shape = el["op"], el["shape"]
    if op == "place":
        name = el.get("given")
        datum = given.get(name) if isinstance(name, str) else None
        if not isinstance(datum, list) or len(datum) != 3:
            raise Bad(f"places {name!r}, which is not a given point")
        view = views.get(el["view"])
        if view is None:
            raise Bad(f"the view {el['view']!r} is not declared")
        x, y = _xy(view["origin"])
        for coord, (ax, ay) in view["axes"].items():
            k = "XYZ".index(coord)
            x, y = x + datum[k] * ax, y + datum[k] * ay
        if _dist(point(shape), (x, y)) > TOL:
            raise Bad(f"not the projection of {name} = {datum}: {_dist(point(shape), (x, y)):.3g} mm off")
    elif op == "free":
        p = point(shape)
        on = el.get("on")
        if len(ins) > 1 or on not in ([*el["inputs"], "sheet"] if not ins else el["inputs"]):
            raise Bad(f"a free point names what it is free on (one line, or the sheet), not {on!r}")
        if ins and off_line(p, straight(ins[0])) > TOL:
            raise Bad(f"not on its line ({off_line(p, straight(ins[0])):.3g} mm off)")
    elif op == "line":
        a, b = point(ins[0]), point(ins[1])
        line = straight(shape)
        if len(ins) != 2 or max(off_line(a, line), off_line(b, line)) > TOL:
            raise Bad("does not pass through its two points")
    elif op in ("parallel", "perpendicular"):
        ref, through = straight(ins[0]), point(ins[1])
        line = straight(shape)
        c = _cross(_unit(*ref), _unit(*line))
        dot = _unit(*ref)[0] * _unit(*line)[0] + _unit(*ref)[1] * _unit(*line)[1]
        if (abs(c) if op == "parallel" else abs(dot)) > TOL_DIR:
            raise Bad(f"not {op} to its line")
        if off_line(through, line) > TOL:
            raise Bad("does not pass through its point")
    elif op == "segment":
        a, b = straight(shape)
        pts = [point(s) for s in ins if "point" in s]
        if (
            len(pts) != 2
            or min(_dist(a, pts[0]) + _dist(b, pts[1]), _dist(a, pts[1]) + _dist(b, pts[0])) > TOL
        ):
            raise Bad("does not join its two points")
    elif op in ("circle", "arc"):
        c, r = shape.get("circle") or shape["arc"][:2]
        if _dist(_xy(c), point(ins[0])) > TOL:
            raise Bad("not about its centre")
        want = _length(el, "radius", seen, given, mpm, taken)
        if abs(float(r) - want) > TOL:
            raise Bad(f"radius {r} mm, stated {want} mm")
    elif op == "intersect":
        p = point(shape)
        if len(ins) != 2 or el["inputs"][0] == el["inputs"][1] or same_curve(ins[0], ins[1]):
            raise Bad("an intersection of two different curves")
        for s in ins:
            if off_curve(p, s) > TOL:
                raise Bad(f"not on its curve ({off_curve(p, s):.3g} mm off)")
        roots = candidates(ins[0], ins[1])
        if len(roots) > 1:
            listed = [_xy(c) for c in el.get("candidates") or []]
            if len(listed) != len(roots) or any(min(_dist(r, c) for c in listed) > TOL for r in roots):
                raise Bad(f"the candidates {listed} are not the curves' {len(roots)} intersections")
            k = el.get("picked")
            if not isinstance(k, int) or not 0 <= k < len(listed) or _dist(listed[k], p) > TOL:
                raise Bad("not the candidate it picked")
        elif not roots or _dist(roots[0], p) > TOL:
            raise Bad("not the intersection of its curves")
    elif op == "lay_off":
        p, line, start = point(shape), straight(ins[0]), point(ins[1])
        if off_line(p, line) > TOL:
            raise Bad("not on its line")
        want = _length(el, "length", seen, given, mpm, taken)
        if abs(_dist(start, p) - want) > TOL:
            raise Bad(f"{_dist(start, p)} mm from its start, stated {want} mm")
    elif op == "lay_off_arc":
        # the paper strip: the length of the arc about the centre (third) from its start (fourth)
        # counter-clockwise to its end (fifth), carried from the start (second) along the target
        # line or circle (first)
        p, start = point(shape), point(ins[1])
        centre, a, b = (point(s) for s in ins[2:5])
        if abs(_dist(centre, b) - _dist(centre, a)) > TOL:
            raise Bad("the arc's end is not on the circle about its centre through its start")
        turn = (_heading(_sub(b, centre)) - _heading(_sub(a, centre))) % 360.0
        want = _dist(centre, a) * math.radians(turn)
        target = ins[0]
        if off_curve(p, target) > TOL or off_curve(start, target) > TOL:
            raise Bad("it or its start is not on its target")
        if "circle" in target:
            c, r = _xy(target["circle"][0]), float(target["circle"][1])
            t = (_heading(_sub(p, c)) - _heading(_sub(start, c))) % 360.0
            got = r * math.radians(min(t, 360.0 - t))
            if want > math.pi * r:  # more than half the circle: the long way round
                got = r * math.radians(max(t, 360.0 - t))
        else:
            got = _dist(start, p)
        if abs(got - want) > TOL:
            raise Bad(f"{got} mm from its start along its target, the arc is {want} mm")
    elif op == "lay_off_angle":
        vertex, ref, line = point(ins[0]), straight(ins[1]), straight(shape)
        if off_line(vertex, line) > TOL:
            raise Bad("does not pass through its vertex")
        how = el.get("angle") or {}
        if "given" in how:
            want = evaluate(how["given"], given)
        elif "readings" in how:
            want = _from_readings(how["readings"], el, taken)
        elif "between" in how:
            l1, l2 = (straight(seen[i]["shape"]) for i in how["between"])
            want = _heading(_unit(*l2)) - _heading(_unit(*l1))
        else:
            raise Bad(f"an angle {how} that is neither given data nor taken between drawn lines")
        got = _heading(_unit(*line)) - _heading(_unit(*ref))
        if math.radians(_angle_diff(got, want)) > TOL_DIR:
            raise Bad(f"at {got}° from its line, stated {want}°")
    elif op == "ellipse":
        c, u, v = (_xy(t) for t in shape["ellipse"])
        m, a, b = (point(s) for s in ins)
        if max(_dist(c, m), _dist(_sub(a, m), u), _dist(_sub(b, m), v)) > TOL:
            raise Bad("not the ellipse of its centre and its semi-diameters' ends")
    else:
        raise Bad("not a drafting operation: a value the drafter did not make")


def check_reading(r: dict[str, Any], seen: dict[str, Any], mpm: float) -> None:
    instrument, measure = r["instrument"], r["measure"]
    shapes = []
    for i in r["of"]:
        if i not in seen:
            raise Bad(f"measures {i!r}, which is not an element")
        if seen[i]["step"] > r["step"]:
            raise Bad(f"measures {i!r}, drawn only in step {seen[i]['step']}")
        shapes.append(seen[i]["shape"])
    value = float(r["value"])
    if instrument == "scale" and measure == "distance" and len(shapes) == 2:
        got = _dist(point(shapes[0]), point(shapes[1])) * mpm
    elif instrument == "scale" and measure == "coordinate" and len(shapes) == 3:
        p, (a, b), o = point(shapes[0]), straight(shapes[1]), point(shapes[2])
        u = _unit(a, b)
        got = ((p[0] - o[0]) * u[0] + (p[1] - o[1]) * u[1]) * mpm
    elif instrument == "protractor" and measure == "angle" and len(shapes) == 2:
        u1, u2 = _unit(*straight(shapes[0])), _unit(*straight(shapes[1]))
        got = _heading(u2) - _heading(u1)
        if math.radians(_angle_diff(got, value)) > TOL_DIR:
            raise Bad(f"reads {value}°, the lines make {got}°")
        return
    else:
        raise Bad(f"the {instrument} cannot take a {measure!r} of {len(shapes)} elements")
    if abs(got - value) > TOL * mpm:
        raise Bad(f"reads {value}, the drawing measures {got}")


def given_points_from_params(doc: Doc) -> list[str]:
    """The project's rule for the given data: each follows from the parameters by its stated
    provenance (:func:`provenance_problems`); frame data only at the frame's own points."""
    return provenance_problems(doc)


# ----------------------------------------------------------------------------------------------
# every construction verifies

DRAWN = {name: c for name, c in builtin().items() if c.draft is not None}
SAMPLED = [name for name, c in DRAWN.items() if c.sample is not None]
#: constructions of other modules that do not verify yet, and why: each an expected failure
#: (strict: one that verifies fails the run, so that it is taken off this list)
PENDING: dict[str, str] = {}  # constructions known not to verify yet, with the reason (none now)


def _names(names: list[str]) -> list[Any]:
    return [
        pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=PENDING[n])) if n in PENDING else n
        for n in sorted(names)
    ]


def _doc(name: str, values: dict[str, Any] | None = None) -> Doc:
    c = DRAWN[name]
    values = dict(c.defaults if values is None else values)
    c.validate(values)
    return json.loads(json.dumps(protocol_json(c, values)))  # through JSON, as a checker gets it


@pytest.fixture(scope="module")
def hs() -> Doc:
    return _doc("hashish-shebl")


def test_there_are_constructions_to_verify() -> None:
    assert {"hashish-shebl", "abdel-messih"} <= set(DRAWN)


@pytest.mark.parametrize("name", _names(list(DRAWN)))
def test_the_protocol_verifies_at_the_defaults(name: str) -> None:
    doc = _doc(name)
    assert doc["elements"] and doc["readings"], "a construction that draws and reads nothing"
    problems = verify(doc) + given_points_from_params(doc)
    assert not problems, f"{name}: {len(problems)} problems:\n" + "\n".join(problems[:20])


@pytest.mark.parametrize("name", _names(SAMPLED))
@pytest.mark.parametrize("seed", range(4))
def test_the_protocol_verifies_at_random_valid_parameters(name: str, seed: int) -> None:
    c = DRAWN[name]
    assert c.sample is not None
    values = c.sample(random.Random(seed))
    doc = _doc(name, {**c.defaults, **values})
    problems = verify(doc) + given_points_from_params(doc)
    assert not problems, f"{name} {values}:\n" + "\n".join(problems[:20])


def test_the_protocol_is_json_with_the_contracts_keys(hs: Doc) -> None:
    assert hs["construction"] == "hashish-shebl" and hs["scale"] and hs["model_per_mm"] > 0
    assert set(hs["views"]) == {"plan", "elevation"}
    assert set(hs["views"]["plan"]["axes"]) == {"X", "Y"} and set(hs["views"]["elevation"]["axes"]) == {
        "Y",
        "Z",
    }
    assert {"O", "P", "nu", "phi", "Z0", "x", "y"} <= set(hs["given"]) and hs["given"]["P"] == [
        40.0,
        30.0,
        42.5,
    ]
    el = hs["elements"][0]
    assert set(el) >= {"id", "step", "op", "inputs", "label", "class", "view", "group", "shape"}
    ids = [e["id"] for e in hs["elements"]]
    assert len(ids) == len(set(ids))
    assert {e["op"] for e in hs["elements"]} >= {
        "place",
        "free",
        "line",
        "parallel",
        "perpendicular",
        "circle",
    }
    assert {r["name"] for r in hs["readings"]} >= {"c", "x1", "y1", "theta", "X_P1", "Y_P1", "Z_P1"}
    r = {r["name"]: r for r in hs["readings"]}
    assert (r["theta"]["instrument"], r["theta"]["measure"], len(r["theta"]["of"])) == (
        "protractor",
        "angle",
        2,
    )
    assert any(e["group"] and "rabatment" in e["group"] for e in hs["elements"])
    # stable: the same document twice
    assert _doc("hashish-shebl") == hs


def test_every_given_length_is_an_expression_of_given_names(hs: Doc) -> None:
    exprs = [
        e[k]["given"]
        for e in hs["elements"]
        for k in ("radius", "length", "angle")
        if "given" in e.get(k, {})
    ]
    assert set(exprs) >= {"0.75*Z0", "abs(x)", "abs(y)", "nu", "-nu", "phi", "-phi"}
    assert evaluate("abs(x - y) / 2", {"x": 3.0, "y": 4.0}) == 0.5
    assert evaluate("-0.75*P[2]", {"P": [1.0, 2.0, 4.0]}) == -3.0
    for bad in (
        "cos(nu)",
        "__import__('os')",
        "x.real",
        "[1][0]",
        "P[0] if x else y",
        "sqrt(x*x + y*y)",  # a root: drawn (a right triangle), not given
        "x**2",
        "x + y + nu",  # three names: a formula
        "x * 24.975754",  # a computed number smuggled in
        "P[3]",
        "+x",
    ):
        with pytest.raises(Bad):
            evaluate(bad, {"x": 1.0, "nu": 30.0, "P": [1.0, 2.0, 3.0], "y": 2.0})


def test_a_formula_of_readings_is_checked_as_one_not_as_a_given_expression() -> None:
    """An amount ``{"readings": EXPR}`` is arithmetic of readings taken by then, any number of
    them; a given expression keeps its limit of two names, and neither kind passes as the other."""
    read = {"alpha": -3.0, "delta_map": -8.0, "delta_image": -10.0, "beta": 2.0}
    assert evaluate_readings("alpha*delta_map/delta_image", read) == pytest.approx(-2.4)
    assert evaluate_readings("abs(alpha) + beta * delta_map / delta_image", read) == pytest.approx(4.6)
    with pytest.raises(Bad, match="more than 2 names"):
        evaluate("alpha*delta_map/delta_image", read)  # as given data: a formula
    for bad, why in (
        ("alpha*nu/delta_image", "'nu' is not a reading"),  # a given name, or a parameter
        ("alpha*gamma", "'gamma' is not a reading"),  # a reading not taken by then
        ("12.5", "at least one reading"),  # a bare number
        ("2*abs(3)", "at least one reading"),
        ("alpha * 24.975754", "no constant of a method"),  # a computed number smuggled in
        ("sqrt(alpha*beta)", "not allowed"),
        ("alpha**2", "not allowed"),
    ):
        with pytest.raises(Bad, match=why):
            evaluate_readings(bad, read)


# ----------------------------------------------------------------------------------------------
# the checker fails where it must


def _first(doc: Doc, pred: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
    return next(e for e in doc["elements"] if pred(e))


def test_a_moved_point_fails(hs: Doc) -> None:
    doc = copy.deepcopy(hs)
    el = _first(doc, lambda e: e["op"] == "intersect" and e["label"] == "P₁″")
    el["shape"]["point"][0] += 1e-4  # a tenth of a micrometre more than the checker allows... ×100
    problems = verify(doc)
    assert any(f"element {el['id']} (intersect" in p and "not on its curve" in p for p in problems), problems


def test_a_point_moved_by_less_than_the_tolerance_passes(hs: Doc) -> None:
    doc = copy.deepcopy(hs)
    el = _first(doc, lambda e: e["op"] == "intersect" and e["label"] == "P₁″")
    el["shape"]["point"][0] += 1e-8
    # what was drawn from it is still within 1e-6 mm of it
    assert not [p for p in verify(doc) if el["id"] in p.split(":")[0]]


def test_a_changed_reading_fails(hs: Doc) -> None:
    for name in ("c", "theta", "X_P1"):
        doc = copy.deepcopy(hs)
        r = next(r for r in doc["readings"] if r["name"] == name)
        r["value"] += 1e-3
        assert any(p.startswith(f"reading {name!r}") for p in verify(doc)), name


def test_a_placed_point_that_is_not_given_fails(hs: Doc) -> None:
    doc = copy.deepcopy(hs)
    el = _first(doc, lambda e: e["op"] == "intersect" and e["label"] == "P₁′")
    el["op"], el["inputs"], el["given"] = "place", [], "P₁"
    assert any("places 'P₁', which is not a given point" in p for p in verify(doc))
    # named after a given point it is not the projection of
    el["given"] = "P"
    assert any("not the projection of P" in p for p in verify(doc))
    # or given data added for it: the project's rule catches a given point not made of the parameters
    doc["given"]["P₁"] = el["shape"]["point"] + [0.5]
    assert any("given point P₁" in p for p in given_points_from_params(doc))


def test_a_missing_input_id_fails(hs: Doc) -> None:
    doc = copy.deepcopy(hs)
    el = _first(doc, lambda e: e["op"] == "perpendicular" and e["inputs"])
    el["inputs"][0] = "e99.1"
    assert any("input 'e99.1' is not an earlier element" in p for p in verify(doc))
    doc = copy.deepcopy(hs)
    doc["elements"] = [e for e in doc["elements"] if e["id"] != el["inputs"][1]]
    assert any("is not an earlier element" in p for p in verify(doc))
    doc = copy.deepcopy(hs)
    r = next(r for r in doc["readings"] if r["name"] == "c")
    r["of"] = r["of"][:1]
    assert any(p.startswith("reading 'c'") for p in verify(doc))


def test_an_input_from_later_and_a_bare_number_fail(hs: Doc) -> None:
    doc = copy.deepcopy(hs)
    last = doc["elements"][-1]["id"]
    el = _first(doc, lambda e: e["op"] == "line")
    el["inputs"][0] = last
    assert any("is not an earlier element" in p for p in verify(doc))
    doc = copy.deepcopy(hs)
    el = _first(doc, lambda e: e["op"] == "circle" and "given" in e["radius"])
    el["radius"] = {"number": el["shape"]["circle"][1]}
    assert any("neither given data nor an opening" in p for p in verify(doc))
    doc = copy.deepcopy(hs)
    el["radius"] = {"given": "0.7*Z0"}
    doc["elements"] = [el if e["id"] == el["id"] else e for e in doc["elements"]]
    assert any("radius" in p and el["id"] in p for p in verify(doc))


def test_a_value_the_drafter_did_not_make_fails() -> None:
    """A raw point handed to an instrument is logged as ``unlogged``: it cannot pass."""
    from drafting.core.geometry import Point
    from drafting.dg.monge import MongeFrame
    from drafting.tools.instruments import Drafter

    frame = MongeFrame(100.0, 100.0, 120.0, 1.0)
    d = Drafter()
    O = frame.place(d, (0.0, 0.0, 10.0), "O")
    d.read_length("far", O.elev, Point(130.0, 50.0, "elevation"), frame.scale)
    d.step(1, "t")
    from constructions.protocol_json import document

    problems = verify(json.loads(json.dumps(document("t", {}, "1:1", 1.0, d.steps))))
    assert any("unlogged" in p and "not a drafting operation" in p for p in problems), problems
