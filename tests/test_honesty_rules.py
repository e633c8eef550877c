"""Issue #23: the honesty rules, applied to every construction of the registry
(:func:`constructions.registry.all_constructions`), at its defaults and at sampled parameters.

The checks themselves are in ``tests/honesty_checks.py``; ``tests/test_mutations.py`` shows each
one failing on a shortcut. A construction added to the registry (a new chapter, an installed
distribution) is checked here without a line of test written for it.
"""

from __future__ import annotations

import json
import random
import subprocess
import sys
from collections.abc import Mapping
from typing import Any

import pytest
from honesty_checks import (
    ROOT,
    code_problems,
    draft_module,
    free_point_problems,
    poisoned_problems,
    poisoned_readings,
    protocol_problems,
    source_problems,
    spread_problems,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.protocol import Construction, Result, flat, read_results
from constructions.registry import all_constructions
from drafting.core.errors import UserError
from drafting.tools.steps import Reading, Step
from plates.catalogue import PLATES

DRAWN = {n: c for n, c in sorted(all_constructions().items()) if c.draft is not None}
SAMPLED = sorted(n for n, c in DRAWN.items() if c.sample is not None)
SEEDS = (11, 12)


def _values(name: str, seed: int | None) -> dict[str, Any]:
    c = DRAWN[name]
    if seed is None:
        values = dict(c.defaults)
    else:
        assert c.sample is not None
        values = {**c.defaults, **c.sample(random.Random(seed))}
    c.validate(values)
    return values


CASES = [pytest.param(n, None, id=f"{n}-defaults") for n in DRAWN] + [
    pytest.param(n, s, id=f"{n}-sample{s}") for n in SAMPLED for s in SEEDS
]


def test_the_rules_see_every_construction() -> None:
    assert {"hashish-shebl", "abdel-messih", "demo", "true-length"} <= set(DRAWN)
    assert len(SAMPLED) >= 10


# -- 1. provenance, 2. elements re-derived --------------------------------------------------------


@pytest.mark.parametrize(("name", "seed"), CASES)
def test_the_protocol_and_every_given_verify(name: str, seed: int | None) -> None:
    problems = protocol_problems(DRAWN[name], _values(name, seed))
    assert not problems, "\n".join(problems[:20])


def test_a_tabulated_given_names_its_table_and_the_rows_are_in_the_protocol() -> None:
    from test_protocol_verify import provenance_problems

    from constructions.protocol_json import protocol_json

    c = DRAWN["abdel-messih"]
    values = {**c.defaults, "distortion": "aviogon-infrared-laboratory", "exaggerate": 20.0}
    c.validate(values)
    doc = json.loads(json.dumps(protocol_json(c, values)))
    src = doc["provenance"]["dr"]
    assert src["table"] == "aviogon-infrared-laboratory" and src["argument"] == "radii[4]"
    assert src["factor"] == "exaggerate" and len(doc["tables"][src["table"]]) >= 5
    assert doc["given"]["dr"] != 0 and provenance_problems(doc) == []
    assert doc["provenance"]["r"] == {"value": "radii[4]"} and doc["provenance"]["N"] == {"frame": "origin"}
    from constructions.abdel_messih import distortion

    curve = distortion.load("aviogon-infrared-laboratory").curve  # the rows are the file's
    assert doc["tables"][src["table"]] == [[x, y] for x, y in zip(curve.xs, curve.ys, strict=True)]
    doc["tables"][src["table"]][3][1] *= 1.01  # a row changed: the datum no longer follows
    assert any(p.startswith("given number dr") for p in provenance_problems(doc))
    doc["tables"]["answers"] = doc["tables"].pop(src["table"])  # a table no parameter names
    src["table"] = "answers"
    assert any("not one a parameter names" in p for p in provenance_problems(doc))


def test_hashish_shebls_image_coordinates_and_the_demos_data_are_parameters() -> None:
    from constructions.protocol_json import protocol_json

    hs = protocol_json(DRAWN["hashish-shebl"], dict(DRAWN["hashish-shebl"].defaults))
    assert hs["provenance"]["x"] == {"value": "xy[0]"} and hs["provenance"]["y"] == {"value": "xy[1]"}
    assert hs["provenance"]["O"] == {"point": ["0", "0", "Z0"]}
    demo = DRAWN["demo"]
    assert {s.key for s in demo.specs} == {"A", "B", "M", "H", "V", "Q"}
    moved = {**demo.defaults, "Q": (25.0, 35.0, 15.0)}
    assert protocol_problems(demo, moved) == []
    assert (
        flat(demo.run(moved, demo.frame(moved))[1])["QI"]
        != flat(demo.run(demo.defaults, demo.frame(demo.defaults))[1])["QI"]
    )


@pytest.mark.parametrize(("name", "seed"), CASES)
def test_moving_every_free_element_changes_no_reading(name: str, seed: int | None) -> None:
    problems = free_point_problems(DRAWN[name], _values(name, seed))
    assert not problems, "\n".join(problems[:20])


# -- 3. results are readings ----------------------------------------------------------------------


@pytest.mark.parametrize(("name", "seed"), CASES)
def test_every_result_spreads_under_a_careful_pencil(name: str, seed: int | None) -> None:
    problems = spread_problems(DRAWN[name], _values(name, seed))
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("name", sorted(n for n, c in DRAWN.items() if c.results))
def test_every_declared_result_is_a_reading_or_a_formula_of_readings(name: str) -> None:
    c = DRAWN[name]
    values = dict(c.defaults)
    steps, results = c.run(values, c.frame(values))
    names = {r.name for s in steps for r in s.readings}
    got = flat(results)
    for r in c.results:
        if r.key in got and not r.formula:
            assert r.reading_name() in names, f"{r.key}: no reading {r.reading_name()!r}"


def test_run_takes_the_results_from_the_readings_not_from_the_draft() -> None:
    step = Step(1, "t", readings=(Reading("X_P", 3.0, "", "scale", 1), Reading("c", 4.0, "", "scale", 1)))
    out = {"P": [99.0, 1.0, 2.0], "area": 123.0, "c": 5.0, "kind": "ellipse"}
    results = (
        Result("P.X"),
        Result("c"),
        Result("area", formula="0.5*c*X_P"),
        Result("gone"),
    )
    assert read_results(results, [step], {**out, "gone": 7.0}) == {
        "P": [3.0, 1.0, 2.0],
        "area": 6.0,
        "c": 4.0,
        "kind": "ellipse",
    }


# -- 2. the kernel's log is private, and the kernel is not replaced ------------------------------


@pytest.mark.parametrize("name", sorted(DRAWN))
def test_the_construction_code_keeps_off_the_kernels_log_and_the_ways_round_the_walk(name: str) -> None:
    problems = code_problems(draft_module(DRAWN[name]))
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize(
    ("line", "what"),
    [
        ("d._log('free', p, ())", "private _log"),
        ("d._book.record('x')", "private _book"),
        ("from drafting.tools.steps import OpLog", "private OpLog"),
        ("exec(open('analytic.py').read())", "calls exec()"),
        ("eval('1')", "calls eval()"),
        ("compile('1', 'f', 'eval')", "calls compile()"),
        ("import importlib\nm = importlib.import_module('constructions.' + x)", "computed name"),
        ("import sys\nm = sys.modules['constructions.x.analytic']", "sys.modules"),
        ("import subprocess", "imports subprocess"),
        ("import os\nos.system('monge solve x')", "os.system"),
        ("from drafting import geometry as g\ng.intersect_lines = f", "assigns g.intersect_lines"),
        ("setattr(Drafter, 'read_angle', f)", "calls setattr()"),
        ("x = d._hand", "private _hand"),
    ],
)
def test_the_code_check_flags(tmp_path: Any, line: str, what: str) -> None:
    path = tmp_path / "construction.py"
    path.write_text(line + "\n")
    problems = source_problems(path)
    assert any(what in p for p in problems), problems


def test_no_kernel_function_is_replaced_once_constructions_are_imported_and_drawn() -> None:
    """In a fresh process: every attribute of every kernel module and class, before the
    constructions are imported and after each is drawn (exactly, with a pencil, as a protocol)."""
    code = """
import importlib, json, pkgutil, random, sys, types
import drafting
mods = sorted(m.name for m in pkgutil.walk_packages(drafting.__path__, "drafting."))
for m in mods:
    importlib.import_module(m)
def snap():
    out = {}
    for name, mod in sorted(sys.modules.items()):
        if not (name == "drafting" or name.startswith("drafting.")):
            continue
        for k, v in list(vars(mod).items()):
            out[f"{name}.{k}"] = id(v)
            if isinstance(v, type) and v.__module__ == name:
                for a, w in list(vars(v).items()):
                    out[f"{name}.{k}.{a}"] = id(w)
    return out
before = snap()
from constructions.registry import all_constructions
from constructions.protocol_json import protocol_json
from drafting.tools.instruments import Pencil
drawn = []
for name, c in sorted(all_constructions().items()):
    if c.draft is None:
        continue
    v = dict(c.defaults)
    f = c.frame(v)
    c.run(v, f); c.run(v, f, Pencil.careful(1)); protocol_json(c, v)
    drawn.append(name)
after = snap()
changed = sorted(k for k in before if k in after and before[k] != after[k] and not k.endswith("__doc__"))
print(json.dumps({"drawn": drawn, "changed": changed, "missing": sorted(set(before) - set(after))}))
"""
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    got = json.loads(proc.stdout)
    assert len(got["drawn"]) == len(DRAWN)
    assert got["changed"] == [] and got["missing"] == []


def _patching_draft(target: str) -> Construction:
    def draft(values: Mapping[str, Any], frame: Any, pencil: Any) -> Any:
        import drafting.core.geometry as geometry
        from drafting.tools.steps import OpLog

        if target == "subclass":  # shadowing the logbook's method in the drafter
            from drafting.tools.instruments import Drafter

            Drafter._log = lambda *a, **k: "e0.0"  # type: ignore[method-assign]
        elif target == "class":
            keep = OpLog.record
            OpLog.record = lambda *a, **k: "e0.0"  # type: ignore[method-assign]
            OpLog.record = keep  # type: ignore[method-assign]
        else:
            keep_f = geometry.intersect_lines
            geometry.intersect_lines = lambda a, b: a.p  # type: ignore[assignment]
            geometry.intersect_lines = keep_f
        return (), {}

    return Construction("patcher", "patches the kernel while drawing", (), draft=draft)


@pytest.mark.parametrize("target", ["class", "subclass", "module"])
def test_patching_the_kernel_while_drawing_is_refused_even_if_restored(target: str) -> None:
    from drafting.core.geometry import intersect_lines
    from drafting.core.seal import KernelTampering
    from drafting.tools.steps import OpLog

    record = OpLog.record
    with pytest.raises(KernelTampering, match="construction patcher replaced drafting"):
        _patching_draft(target).run({}, None)  # type: ignore[arg-type]
    assert OpLog.record is record
    from drafting.tools.instruments import Drafter

    assert "_log" not in vars(Drafter)
    import drafting.core.geometry

    assert drafting.core.geometry.intersect_lines is intersect_lines
    assert issubclass(KernelTampering, UserError)


# -- 4. a poisoned analytic ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def poisoned() -> dict[str, Any]:
    return poisoned_readings(sorted(DRAWN), cli=True)


@pytest.mark.parametrize(
    "name", sorted(n for n in DRAWN if n in {c.name for c in all_constructions().values()})
)
def test_every_construction_drawn_poisoned_reads_the_same(poisoned: dict[str, Any], name: str) -> None:
    problems = poisoned_problems(DRAWN[name], poisoned[name])
    assert not problems, problems


@pytest.mark.parametrize("name", sorted(DRAWN))
def test_monge_protocol_runs_poisoned(poisoned: dict[str, Any], name: str) -> None:
    """``monge protocol`` (validation included) imports no analytic module, opens no analytic
    source and starts no process."""
    assert poisoned[f"{name} protocol"] == {"rc": 0, "stderr": ""}


BUILT = sorted(n for n, p in PLATES.items() if not p.from_equations)


@pytest.mark.parametrize("plate", BUILT)
def test_monge_build_and_the_api_run_poisoned(poisoned: dict[str, Any], plate: str) -> None:
    """``monge build PLATE`` and ``plates.api.make(PLATE).svg()`` import no analytic module, open
    no analytic source and start no process: a plate shows what was drawn and read. Only the
    figures of the papers' equations (``PlateDef.from_equations``) are built from them."""
    build = poisoned[f"{plate} build"]
    assert build["rc"] == 0, build
    assert "poisoned" not in build["stderr"], build
    assert poisoned[f"{plate} api"] == {"ok": True}


def test_only_figures_are_built_from_the_equations() -> None:
    """The exception is for pictorial figures alone: a plate of a construction that draws is
    never declared to be built from the equations."""
    for name, p in PLATES.items():
        if p.from_equations:
            assert p.builder.startswith("plates.figures:"), name
            assert not p.sheet and not p.series, name


def test_a_plate_builder_reaching_for_the_analytic_fails() -> None:
    """The build itself refuses: a plate builder that imports an analytic module is stopped by
    the guard :func:`plates.options.make_plate` builds in (in this process too)."""
    from constructions.guard import AnalyticReached
    from plates.options import drawn

    pdef = PLATES["true-length"]

    def cheat() -> object:
        import importlib

        return importlib.import_module("constructions.true_length.analytic")

    with pytest.raises(AnalyticReached, match=r"imported constructions\.true_length\.analytic"):
        drawn(pdef, cheat)
    assert drawn(PLATES["hashish-shebl-fig4"], cheat).__name__ == "constructions.true_length.analytic"


def test_a_solver_loaded_before_is_out_of_reach_while_drawing() -> None:
    """``monge solve``'s front (``solver``) holds the analytic module: solved first, it is hidden
    and refused while a construction draws, and back afterwards."""
    import importlib

    from constructions.guard import AnalyticReached, drawing

    solver = importlib.import_module("constructions.hashish_shebl.solver")
    with (
        drawing("cheat"),
        pytest.raises(AnalyticReached, match=r"imported constructions\.hashish_shebl\.solver"),
    ):
        importlib.import_module("constructions.hashish_shebl.solver")
    assert importlib.import_module("constructions.hashish_shebl.solver") is solver


def test_the_guard_refuses_the_analytic_while_drawing_in_process() -> None:
    """The same rules hold in every process while a construction draws (``constructions.guard``)."""
    from constructions.guard import AnalyticReached

    def draft(values: Mapping[str, Any], frame: Any, pencil: Any) -> Any:
        import subprocess

        subprocess.run([sys.executable, "-c", "pass"], check=True)
        return (), {}

    with pytest.raises(AnalyticReached, match="started a process"):
        Construction("runner", "starts a process", (), draft=draft).run({}, None)  # type: ignore[arg-type]

    def reader(values: Mapping[str, Any], frame: Any, pencil: Any) -> Any:
        (ROOT / "constructions" / "true_length" / "analytic.py").read_text()
        return (), {}

    with pytest.raises(AnalyticReached, match=r"opened .*analytic\.py"):
        Construction("reader", "reads an analytic source", (), draft=reader).run({}, None)  # type: ignore[arg-type]
    # outside a drawing nothing is refused
    assert (ROOT / "constructions" / "true_length" / "analytic.py").read_text()


@pytest.mark.parametrize(("name", "seed"), CASES)
def test_draft_returns_what_it_read(name: str, seed: int | None) -> None:
    from honesty_checks import draft_result_problems

    problems = draft_result_problems(DRAWN[name], _values(name, seed))
    assert not problems, "\n".join(problems)


# -- the tiny language and the recorded candidates --------------------------------------------------


def test_the_tiny_language_evaluates_without_eval_and_refuses_the_rest() -> None:
    from constructions.expr import ExprError, evaluate, names

    env = {"c": 3.0, "h_c": 4.0, "P": [1.0, 2.0, 5.0], "alpha": -35.5}
    assert evaluate("0.5*c*h_c", env) == 6.0
    assert evaluate("abs(alpha)", env) == 35.5
    assert evaluate("-(c - P[2]) / 2", env) == 1.0
    assert names("0.5*c*h_c + P[1]") == ["c", "h_c", "P"]
    for bad in (
        "c**2",
        "sqrt(c)",
        "c + h_c + P[0]",
        "__import__('os')",
        "c.real",
        "P[3]",
        "c[0]",
        "1/0",
        "(c",
        "c;1",
    ):
        with pytest.raises(ExprError):
            evaluate(bad, env)


@settings(max_examples=60, deadline=None)
@given(
    cx=st.floats(-50, 50),
    cy=st.floats(-50, 50),
    r=st.floats(5, 40),
    angle=st.floats(0, 179),
    offset=st.floats(-0.9, 0.9),
)
def test_a_recorded_intersection_lists_both_roots_and_picks_one(
    cx: float, cy: float, r: float, angle: float, offset: float
) -> None:
    """Against plain vector geometry: the line at ``offset``·r from the centre, in direction
    ``angle``, cuts the circle in two points at ±√(r² − d²) along it from the foot."""
    import math

    from drafting.core.geometry import Circle, Line, Point
    from drafting.tools.instruments import Drafter

    d = Drafter()
    u = (math.cos(math.radians(angle)), math.sin(math.radians(angle)))
    n = (-u[1], u[0])
    foot = (cx + offset * r * n[0], cy + offset * r * n[1])
    a = d.place(foot[0] - 30 * u[0], foot[1] - 30 * u[1], "plan")
    b = d.place(foot[0] + 30 * u[0], foot[1] + 30 * u[1], "plan")
    o = d.place(cx, cy, "plan")
    circle = d.compass(o, (a, Point(a.x + r, a.y, "plan")))
    p = d.intersect(d.ruler(a, b), circle, nearest_to=b)
    op = [op for op in d._book.ops if op.op == "intersect"][-1]
    half = math.sqrt(r * r - (offset * r) ** 2)
    want = sorted([(foot[0] + t * u[0], foot[1] + t * u[1]) for t in (-half, half)])
    got = sorted((q.x, q.y) for q in op.candidates)
    assert len(got) == 2 and all(math.dist(w, g) < 1e-9 for w, g in zip(want, got, strict=True))
    assert op.picked is not None and op.candidates[op.picked] == p
    assert (
        math.dist(
            (p.x, p.y),
            want[1] if math.dist(want[1], (b.x, b.y)) < math.dist(want[0], (b.x, b.y)) else want[0],
        )
        < 1e-9
    )
    assert isinstance(circle, Circle) and isinstance(d.ruler(a, b), Line)


def test_no_module_outside_the_kernel_reaches_its_log() -> None:
    """``_log``, ``_book``, ``OpLog`` and ``Logbook`` are private to ``drafting``: no module of
    ``constructions`` or ``plates`` names them (the construction packages are held to the full
    code check above)."""
    import ast

    from honesty_checks import PRIVATE, PRIVATE_NAMES

    found = []
    for pkg in ("constructions", "plates"):
        for path in sorted((ROOT / pkg).rglob("*.py")):
            if "out" in path.relative_to(ROOT).parts:
                continue
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                name = (
                    node.attr
                    if isinstance(node, ast.Attribute)
                    else node.id
                    if isinstance(node, ast.Name)
                    else None
                )
                if name in PRIVATE | PRIVATE_NAMES - {"Sealed", "SealedModule"}:
                    found.append(f"{path.relative_to(ROOT)}:{getattr(node, 'lineno', 0)} {name}")
    assert found == []


def test_an_analytic_module_loaded_before_is_out_of_reach_while_drawing() -> None:
    """A process that solved first (``monge check``, the API) and then draws: the analytic module
    is in ``sys.modules``, yet importing it while drawing is refused, and it is back afterwards."""
    import constructions.true_length.analytic as loaded
    from constructions.guard import AnalyticReached

    def draft(values: Mapping[str, Any], frame: Any, pencil: Any) -> Any:
        from constructions.true_length import analytic  # noqa: F401 - the shortcut

        return (), {}

    with pytest.raises(AnalyticReached, match=r"imported constructions\.true_length\.analytic"):
        Construction("borrower", "imports a loaded analytic", (), draft=draft).run({}, None)  # type: ignore[arg-type]
    assert sys.modules["constructions.true_length.analytic"] is loaded
    import constructions.true_length

    assert constructions.true_length.analytic is loaded  # type: ignore[attr-defined]


def test_a_datum_declared_with_a_provenance_of_no_known_form_is_refused_at_once() -> None:
    from drafting.tools.instruments import Drafter

    d = Drafter()
    d.datum("x", 1.0, {"value": "xy[0]"})
    for bad in ({"formula": "sqrt(x)"}, {"value": 3.0}, {"value": "a", "frame": "Y+"}, "xy[0]"):
        with pytest.raises(TypeError, match="provenance"):
            d.datum("y", 1.0, bad)
