"""The honesty checks of issue #23, as functions of a construction, each returning its problems
(none: the construction passes). ``tests/test_honesty_rules.py`` applies them to every
construction of the registry, ``tests/test_mutations.py`` shows each failing on a shortcut.

- :func:`protocol_problems`: the checkable protocol verifies (every element re-derived from its
  inputs, intersections recomputed from two different curves, every reading re-measured) and
  every given follows from the parameters by its stated provenance (:mod:`test_protocol_verify`);
- :func:`free_point_problems`: every free element of the logged protocol moved, the drawing made
  again: the free elements moved, the protocol still verifies, the readings are the same;
- :func:`spread_problems`: under a careful pencil (σ = 0.1 mm) every result spreads;
- :func:`code_problems`: the construction's own modules (those its graphical path reaches inside
  its package) use neither the kernel's private log nor a way around the import walk (``exec``,
  ``eval``, ``compile``, ``importlib`` with a computed name, ``sys.modules``, processes,
  ``setattr`` or assignments to another module's attributes);
- :func:`poisoned_problems`: drawn in a process of its own with ``*.analytic`` imports, opens of
  analytic sources and process creation refused (``tests/poisoned_run.py``), it reads the same.
"""

from __future__ import annotations

import ast
import json
import math
import subprocess
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from test_import_walk import closure, module_file
from test_protocol_verify import provenance_problems, verify

from constructions.checking import scale_text
from constructions.protocol import Construction, flat
from constructions.protocol_json import document
from drafting.core.errors import GeometryError, UserError
from drafting.tools.instruments import Pencil
from drafting.tools.provenance import moving_free
from drafting.tools.steps import readings

ROOT = Path(__file__).resolve().parents[1]
SHIFT_MM = 1.5  #: how far a free point is moved


def _doc(c: Construction, values: Mapping[str, Any], steps: Any, frame: Any) -> dict[str, Any]:
    return json.loads(json.dumps(document(c.name, values, scale_text(frame), frame.scale, steps)))


def protocol_problems(c: Construction, values: Mapping[str, Any]) -> list[str]:
    """The protocol's problems (:func:`verify`) and the givens' (:func:`provenance_problems`)."""
    frame = c.frame(values)
    doc = _doc(c, values, c.run(values, frame)[0], frame)
    if not doc["elements"] or not doc["readings"]:
        return ["a construction that draws and reads nothing"]
    return verify(doc) + provenance_problems(doc)


def free_point_problems(
    c: Construction, values: Mapping[str, Any], seeds: tuple[int, ...] = (0, 1)
) -> list[str]:
    """Every free element of the protocol moved by up to :data:`SHIFT_MM` (along its line), the
    drawing made again: what did not move, what no longer verifies, which readings changed."""
    frame = c.frame(values)
    steps = c.run(values, frame)[0]
    doc = _doc(c, values, steps, frame)
    free = [e["id"] for e in doc["elements"] if e["op"] == "free"]
    exact = {k: r.value for k, r in readings(steps).items()}
    out: list[str] = []
    for seed in seeds:
        with moving_free(SHIFT_MM, seed) as moved:
            again = c.run(values, frame)[0]
        doc2 = _doc(c, values, again, frame)
        # (how far a line is drawn may follow a moved point: the free elements are those of the
        # drawing made again, each of which the drafter must have moved)
        for el in doc2["elements"]:
            if el["op"] == "free" and el["id"] not in moved:
                out.append(
                    f"free element {el['id']} did not move (seed {seed}): not a point the drafter took freely"
                )
        if free and not moved:
            out.append(f"no free element moved (seed {seed})")
        out += [f"moved (seed {seed}): {p}" for p in verify(doc2)]
        for k, r in readings(again).items():
            if k in exact and not math.isclose(r.value, exact[k], rel_tol=1e-9, abs_tol=1e-9):
                out.append(f"reading {k}: {exact[k]} → {r.value} with the free points moved (seed {seed})")
    return out


def spread_problems(c: Construction, values: Mapping[str, Any], seeds: int = 6) -> list[str]:
    """Every result (without declared results: every reading) drawn with a careful pencil
    (σ = 0.1 mm) ``seeds`` times: one that never changes is a number, not a reading."""
    frame = c.frame(values)
    keys = [r.key for r in c.results]
    runs: dict[str, list[float]] = {}
    for seed in range(seeds):
        try:
            steps, res = c.run(values, frame, Pencil.careful(seed, log=False))
        except (GeometryError, UserError):
            continue  # a spoilt drawing
        got = flat(res) if keys else {k: r.value for k, r in readings(steps).items()}
        for k in keys or list(got):
            if k in got:
                runs.setdefault(k, []).append(got[k])
    exact = flat(c.run(values, frame)[1]) if keys else {}
    out = []
    for k in keys or list(runs):
        xs = runs.get(k, [])
        if keys and k not in exact:
            continue  # not read for these values (another kind of section, fewer planes)
        if len(xs) < 2:
            # not read in the noisy drawings: a knife-edge case (a parabola turns into an
            # ellipse or a hyperbola under the pencil); the other results must spread
            continue
        if max(xs) == min(xs):
            out.append(f"{k}: {xs[0]} in every careful drawing (σ = 0.1 mm): a number, not a reading")
    if not any(len(xs) >= 2 for xs in runs.values()):
        out.append(f"every one of {seeds} careful drawings was spoilt")
    return out


# ----------------------------------------------------------------------------------------------
# the code of a construction

#: the kernel's private record of a drawing: never touched by a construction
PRIVATE = {"_log", "_book", "_readings", "_elements", "_steps", "_ops", "_hand", "_logging", "_number"}
PRIVATE_NAMES = {"OpLog", "Logbook", "Sealed", "SealedModule"}
#: private helpers of the kernel a construction may call (pure functions of their arguments)
ALLOWED_PRIVATE = {("g", "_scale")}
CALLS = {"exec", "eval", "compile", "__import__", "setattr", "delattr", "globals", "vars", "breakpoint"}
MODULES = {"subprocess", "multiprocessing", "ctypes", "pty", "runpy", "gc", "inspect", "builtins", "code"}
DUNDERS = {"__dict__", "__setattr__", "__delattr__", "__class__", "__globals__", "__code__", "__builtins__"}
OS_CALLS = {"system", "popen", "fork", "forkpty", "posix_spawn", "posix_spawnp", "startfile"}


def construction_modules(c_module: str) -> list[str]:
    """The modules of the construction's own package (and ``constructions.revolution_section``)
    its graphical path reaches: the code the honesty rules of code apply to."""
    package = c_module.rpartition(".")[0]
    seen = closure(ROOT, c_module)
    return sorted(
        m
        for m in seen
        if (m.startswith(package + ".") or m == "constructions.revolution_section")
        and module_file(ROOT, m) is not None
    )


def source_problems(path: Path) -> list[str]:
    """What ``path``'s code does that a construction must not (see the module docstring)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    imported: set[str] = set()
    out: list[str] = []

    def bad(node: ast.AST, what: str) -> None:
        out.append(f"{path.name}:{getattr(node, 'lineno', 0)}: {what}")

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                imported.add((a.asname or a.name).partition(".")[0])
                if a.name.partition(".")[0] in MODULES:
                    bad(node, f"imports {a.name}")
        elif isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            for a in node.names:
                imported.add(a.asname or a.name)
                if a.name in PRIVATE_NAMES or a.name in PRIVATE:
                    bad(node, f"imports the kernel's private {a.name}")
                if mod == "os" and a.name in OS_CALLS | {"execv", "execl", "spawnv"}:
                    bad(node, f"imports os.{a.name}")
                if mod == "sys" and a.name == "modules":
                    bad(node, "imports sys.modules")
            if mod.partition(".")[0] in MODULES:
                bad(node, f"imports from {mod}")
        elif isinstance(node, ast.Attribute):
            base = node.value.id if isinstance(node.value, ast.Name) else ""
            if node.attr in PRIVATE or node.attr in PRIVATE_NAMES:
                bad(node, f"reaches the kernel's private {node.attr}")
            elif (
                node.attr.startswith("_")
                and not node.attr.startswith("__")
                and base not in ("self", "cls")
                and (base, node.attr) not in ALLOWED_PRIVATE
            ):
                bad(node, f"reaches the private {base or '…'}.{node.attr}")
            if node.attr in DUNDERS:
                bad(node, f"uses {node.attr}")
            if base == "sys" and node.attr == "modules":
                bad(node, "uses sys.modules")
            if base == "os" and (node.attr in OS_CALLS or node.attr.startswith(("exec", "spawn"))):
                bad(node, f"calls os.{node.attr}")
        elif isinstance(node, ast.Name) and node.id in PRIVATE_NAMES:
            bad(node, f"names the kernel's private {node.id}")
        if isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ""
            if isinstance(f, ast.Name) and name in CALLS:
                bad(node, f"calls {name}()")
            if name == "import_module" and not (node.args and isinstance(node.args[0], ast.Constant)):
                bad(node, "imports a module by a computed name (importlib.import_module)")
        if isinstance(node, (ast.Assign, ast.AugAssign, ast.AnnAssign, ast.Delete)):
            targets = node.targets if isinstance(node, (ast.Assign, ast.Delete)) else [node.target]
            for t in targets:
                while isinstance(t, ast.Attribute) and isinstance(t.value, ast.Attribute):
                    t = t.value
                if isinstance(t, ast.Attribute) and isinstance(t.value, ast.Name) and t.value.id in imported:
                    bad(node, f"assigns {t.value.id}.{t.attr}: replaces a part of another module")
    return out


def code_problems(c_module: str) -> list[str]:
    """:func:`source_problems` of every module of :func:`construction_modules`."""
    out = []
    for m in construction_modules(c_module):
        path = module_file(ROOT, m)
        assert path is not None
        out += [f"{m}: {p}" for p in source_problems(path)]
    return out


def draft_module(c: Construction) -> str:
    """The module of a construction's ``draft`` (``lazy("pkg.construction:draft")`` or a function)."""
    assert c.draft is not None
    doc = c.draft.__doc__ or ""
    if " (imported on first call)" in doc:
        return doc.partition(":")[0]
    return c.draft.__module__


# ----------------------------------------------------------------------------------------------
# the poisoned analytic


def poisoned_readings(
    names: list[str], *, path: Path | None = None, package: str | None = None, cli: bool = False
) -> dict[str, Any]:
    """Each construction's readings drawn poisoned, in a process of its own (``tests/poisoned_run.py``)."""
    args = [sys.executable, str(ROOT / "tests" / "poisoned_run.py"), *names]
    if path is not None and package is not None:
        args += ["--path", str(path), "--package", package]
    if cli:
        args.append("--cli")
    proc = subprocess.run(args, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    return dict(json.loads(proc.stdout))


def poisoned_problems(c: Construction, poisoned: Mapping[str, Any]) -> list[str]:
    """The differences between ``c``'s readings at its defaults and ``poisoned`` ones."""
    if "error" in poisoned:
        return [f"poisoned: {poisoned['error']}"]
    values = dict(c.defaults)
    want = {k: r.value for k, r in readings(c.run(values, c.frame(values))[0]).items()}
    if set(want) != set(poisoned):
        return [f"poisoned: other readings {sorted(set(want) ^ set(poisoned))}"]
    return [f"poisoned: {k} = {poisoned[k]}, not {v}" for k, v in want.items() if poisoned[k] != v]


def draft_result_problems(
    c: Construction, values: Mapping[str, Any], seeds: tuple[int, ...] = (0, 1)
) -> list[str]:
    """The numbers ``draft`` returns for the declared results, exactly and with a careful pencil,
    against its own readings: a draft returning anything but what it read (a value carried along,
    the analytic answer) is caught, even though :meth:`Construction.run` would use the readings."""
    from constructions.guard import drawing
    from constructions.protocol import read_results

    frame = c.frame(values)
    assert c.draft is not None
    out = []
    for pencil in (Pencil(), *(Pencil.careful(s) for s in seeds)):
        try:
            with drawing(c.name):
                steps, raw = c.draft(values, frame, pencil)
        except (GeometryError, UserError):
            if pencil.sigma_mm == 0:
                raise
            continue  # a spoilt noisy drawing
        read = flat(read_results(c.results, steps, raw))
        said = flat(raw)
        for r in c.results:
            if r.key in said and (
                r.key not in read or not math.isclose(said[r.key], read[r.key], rel_tol=1e-12, abs_tol=1e-12)
            ):
                out.append(f"{r.key}: draft returned {said[r.key]!r}, its reading gives {read.get(r.key)!r}")
            elif r.key in said and type(raw.get(r.key, 0.0)) not in (float, int, list, tuple):
                out.append(f"{r.key}: draft returned a {type(raw[r.key]).__name__}, not the reading's float")
    return out


def run_problems(c: Construction, values: Mapping[str, Any]) -> list[str]:
    """The drawing itself refused: the kernel patched while drawing (:mod:`drafting.core.seal`), the
    analytic imported or read, a process started (:mod:`constructions.guard`)."""
    from constructions.guard import AnalyticReached
    from drafting.core.seal import KernelTampering

    try:
        c.run(values, c.frame(values))
    except (KernelTampering, AnalyticReached) as exc:
        return [f"{type(exc).__name__}: {exc}"]
    return []
