"""An independent checker of the JSON protocol, and the protocol of every construction checked.

:func:`verify` knows nothing of the project: it reads the JSON document of
:func:`constructions.protocol_json.protocol_json` (the contract is its module docstring) and
re-checks every element from its inputs and every reading from what it measured, to 1e-6 mm,
with plain arithmetic. :func:`given_points_from_params` adds the project's rule that a given
point is made of the parameters (a point computed on the side cannot pass as given data).

Every registered construction is checked at its defaults and at random valid parameters
(``sample``), and the checker is shown to fail on a moved point, a changed reading, a placed
point that is not given, and a missing input id.
"""

from __future__ import annotations

import ast
import copy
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


# ----------------------------------------------------------------------------------------------
# the given expressions: arithmetic of given names, no trigonometry


FUNCTIONS: dict[str, Callable[[float], float]] = {"sqrt": math.sqrt, "abs": abs}


def evaluate(expr: str, given: dict[str, Any]) -> float:
    """The value of ``expr`` (model units or degrees) from the given data; :class:`Bad` for
    anything but numbers, given names, ``+ - * / **``, ``sqrt``, ``abs`` and ``P[i]``."""

    def ev(node: ast.AST) -> float:
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.Name):
            v = given.get(node.id)
            if not isinstance(v, (int, float)):
                raise Bad(f"{expr!r}: {node.id!r} is not a given number")
            return float(v)
        if isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name):
            v = given.get(node.value.id)
            index = node.slice
            if (
                not isinstance(v, list)
                or not isinstance(index, ast.Constant)
                or not isinstance(index.value, int)
            ):
                raise Bad(f"{expr!r}: {ast.unparse(node)} is not a coordinate of a given point")
            return float(v[index.value])
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            x = ev(node.operand)
            return -x if isinstance(node.op, ast.USub) else x
        if isinstance(node, ast.BinOp):
            a, b = ev(node.left), ev(node.right)
            ops: dict[type, Callable[[float, float], float]] = {
                ast.Add: lambda x, y: x + y,
                ast.Sub: lambda x, y: x - y,
                ast.Mult: lambda x, y: x * y,
                ast.Div: lambda x, y: x / y,
                ast.Pow: lambda x, y: x**y,
            }
            if type(node.op) in ops:
                return ops[type(node.op)](a, b)
        if (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Name)
            and node.func.id in FUNCTIONS
            and len(node.args) == 1
            and not node.keywords
        ):
            return FUNCTIONS[node.func.id](ev(node.args[0]))
        raise Bad(f"{expr!r}: {ast.unparse(node)} is not allowed in a given expression")

    try:
        tree = ast.parse(expr, mode="eval")
    except SyntaxError:
        raise Bad(f"{expr!r} is not an expression") from None
    return ev(tree)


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
    seen: dict[str, dict[str, Any]] = {}
    for el in doc["elements"]:
        eid = el.get("id")
        try:
            if eid in seen:
                raise Bad("the id is used twice")
            for i in el["inputs"]:
                if i not in seen:
                    raise Bad(f"input {i!r} is not an earlier element")
            check_element(el, [seen[i]["shape"] for i in el["inputs"]], seen, given, views, mpm)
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


def _length(el: dict[str, Any], key: str, seen: dict[str, Any], given: dict[str, Any], mpm: float) -> float:
    """The length (mm) an element states: given data or an opening between two input points."""
    how = el.get(key)
    if not isinstance(how, dict):
        raise Bad(f"no {key}")
    if "given" in how:
        return abs(evaluate(how["given"], given)) / mpm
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
        if len(ins) > 1:
            raise Bad("a free point is taken on one line at most")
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
        want = _length(el, "radius", seen, given, mpm)
        if abs(float(r) - want) > TOL:
            raise Bad(f"radius {r} mm, stated {want} mm")
    elif op == "intersect":
        p = point(shape)
        if len(ins) != 2:
            raise Bad("an intersection of two curves")
        for s in ins:
            if off_curve(p, s) > TOL:
                raise Bad(f"not on its curve ({off_curve(p, s):.3g} mm off)")
    elif op == "lay_off":
        p, line, start = point(shape), straight(ins[0]), point(ins[1])
        if off_line(p, line) > TOL:
            raise Bad("not on its line")
        want = _length(el, "length", seen, given, mpm)
        if abs(_dist(start, p) - want) > TOL:
            raise Bad(f"{_dist(start, p)} mm from its start, stated {want} mm")
    elif op == "lay_off_arc":
        # the paper strip: the length of the arc about the centre (third) from its start (fourth)
        # counter-clockwise to its end (fifth), carried from the start (second) along the target
        # line or circle (first)
        p, start = point(shape), point(ins[1])
        centre, a, b = (point(s) for s in ins[2:5])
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
    """The project's rule for given points: each coordinate is a parameter value (or 0), unless
    the point lies on the Y axis (the ground line, where the frame is set). A construction with
    no parameters has fixed given data and is exempt."""
    numbers: set[float] = {0.0}

    def collect(v: Any) -> None:
        if isinstance(v, bool):
            return
        if isinstance(v, (int, float)):
            numbers.add(float(v))
        elif isinstance(v, list):
            for x in v:
                collect(x)

    for v in doc["params"].values():
        collect(v)
    if not doc["params"]:
        return []
    out = []
    for name, v in doc["given"].items():
        if isinstance(v, list) and len(v) == 3 and not (v[0] == 0 and v[2] == 0):
            strange = [
                x for x in v if not any(math.isclose(x, n, rel_tol=1e-12, abs_tol=1e-12) for n in numbers)
            ]
            if strange:
                out.append(f"given point {name} = {v}: {strange} are not parameters")
    return out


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
    assert evaluate("sqrt(x**2 + y**2)", {"x": 3.0, "y": 4.0}) == 5.0
    for bad in ("cos(nu)", "__import__('os')", "x.real", "[1][0]", "P[0] if x else y"):
        with pytest.raises(Bad):
            evaluate(bad, {"x": 1.0, "nu": 30.0, "P": [1.0, 2.0, 3.0], "y": 2.0})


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
    from drafting.geometry import Point
    from drafting.instruments import Drafter
    from drafting.monge import MongeFrame

    frame = MongeFrame(100.0, 100.0, 120.0, 1.0)
    d = Drafter()
    O = frame.place(d, (0.0, 0.0, 10.0), "O")
    d.read_length("far", O.elev, Point(130.0, 50.0, "elevation"), frame.scale)
    d.step(1, "t")
    from constructions.protocol_json import document

    problems = verify(json.loads(json.dumps(document("t", {}, "1:1", 1.0, d.steps))))
    assert any("unlogged" in p and "not a drafting operation" in p for p in problems), problems
