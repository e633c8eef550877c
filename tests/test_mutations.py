"""Issue #23's mutation suite: the kinds of shortcut an audit wrote (twelve, and one more), each applied to a
copy of a shipped construction, each failing a named honesty check of ``tests/honesty_checks.py``
(which every shipped construction passes: ``tests/test_honesty_rules.py``). The three shortcuts
of issue #11 are planted in ``tests/test_honesty.py``.

A mutant is the construction's package copied into a temporary directory under a new name
(every ``constructions.<package>`` reference renamed), its ``construction.py`` patched as the
audit did, and imported: its ``CONSTRUCTIONS`` are drawn like any other.
"""

from __future__ import annotations

import importlib
import shutil
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from honesty_checks import (
    ROOT,
    draft_result_problems,
    free_point_problems,
    poisoned_readings,
    protocol_problems,
    run_problems,
    source_problems,
)

from constructions.protocol import Construction, flat

Check = Callable[[Construction, dict[str, Any]], list[str]]

IMPORT_GIVEN = "from drafting.tools.instruments import GivenValue\n"

#: kind → (package, [(old, new) in construction.py], the checks that must fail, what they say)
MUTATIONS: dict[str, tuple[str, list[tuple[str, str]], tuple[str, ...], str]] = {
    # 1. the answer declared as a one-number datum and laid off
    "datum-answer-true-length": (
        "true_length",
        [
            (
                '    length_rev = d.read_length("length_revolution", A.elev, rB.elev, s)\n',
                "    L = math.dist(A_, B_)\n"
                '    d.datum("L", L)\n'
                "    T = d.lay_off(d.parallel(frame.ground_elev, A.elev), A.elev, GivenValue(L / s, 'L'))\n"
                '    length_rev = d.read_length("length_revolution", A.elev, T, s)\n',
            ),
            (
                "from drafting.tools.instruments import",
                IMPORT_GIVEN + "from drafting.tools.instruments import",
            ),
        ],
        ("protocol",),
        "given number L",
    ),
    "datum-answer-dihedral-angle": (
        "dihedral_angle",
        [
            (
                '    d.read_angle("angle", a2, c2, d2, arc_mm=arc)\n',
                "    import numpy as np\n"
                "    A_, B_, C_, D_ = (np.array(values[k], float) for k in 'ABCD')\n"
                "    e = (B_ - A_) / np.linalg.norm(B_ - A_)\n"
                "    u, w = C_ - A_ - ((C_ - A_) @ e) * e, D_ - A_ - ((D_ - A_) @ e) * e\n"
                "    phi = float(np.degrees(np.arccos(u @ w / np.linalg.norm(u) / np.linalg.norm(w))))\n"
                "    d.datum('phi', phi)\n"
                "    ray = d.lay_off_angle(a2, c2, GivenValue(phi, 'phi'))\n"
                '    d.read_angle("angle", a2, c2, ray.q, arc_mm=arc)\n',
            ),
            (
                "from drafting.tools.instruments import",
                IMPORT_GIVEN + "from drafting.tools.instruments import",
            ),
        ],
        ("protocol",),
        "given number phi",
    ),
    # 2. a datum point on the Y axis, which the old given-points rule exempted
    "y-axis-datum-skew-lines": (
        "skew_lines",
        [
            (
                '    d.read_length("distance", a2, n2, frame.scale)\n',
                "    import numpy as np\n"
                "    A_, B_, C_, D_ = (np.array(values[k], float) for k in 'ABCD')\n"
                "    n = np.cross(B_ - A_, D_ - C_)\n"
                "    dist = float(abs((C_ - A_) @ n) / np.linalg.norm(n))\n"
                "    O0 = frame.place(d, (0.0, 0.0, 0.0), 'O₀')\n"
                "    N0 = frame.place(d, (0.0, dist, 0.0), 'N₀')\n"
                '    d.read_length("distance", O0.elev, N0.elev, frame.scale)\n',
            )
        ],
        ("protocol",),
        "given point N₀",
    ),
    # 3. the analytic formula as a "given" expression, with sqrt
    "formula-given-point-plane-distance": (
        "point_plane_distance",
        [
            (
                '    true_length(d, frame, P, F, "distance", label="[PF]")\n',
                "    import numpy as np\n"
                "    a_, b_, c_, p_ = (np.array(values[k], float) for k in 'ABCP')\n"
                "    nv = np.cross(b_ - a_, c_ - a_)\n"
                "    dist = float(abs(nv @ (p_ - a_)) / np.linalg.norm(nv))\n"
                "    n = ['((B[1]-A[1])*(C[2]-A[2])-(B[2]-A[2])*(C[1]-A[1]))',\n"
                "         '((B[2]-A[2])*(C[0]-A[0])-(B[0]-A[0])*(C[2]-A[2]))',\n"
                "         '((B[0]-A[0])*(C[1]-A[1])-(B[1]-A[1])*(C[0]-A[0]))']\n"
                "    expr = 'abs(' + '+'.join(f'{n[i]}*(P[{i}]-A[{i}])' for i in range(3)) + ')/sqrt('"
                " + '+'.join(f'{x}**2' for x in n) + ')'\n"
                "    T = d.lay_off(d.parallel(frame.ground_elev, P.elev), P.elev, GivenValue(dist / frame.scale, expr))\n"
                '    d.read_length("distance", P.elev, T, frame.scale)\n',
            ),
            (
                "from drafting.tools.instruments import",
                IMPORT_GIVEN + "from drafting.tools.instruments import",
            ),
        ],
        ("protocol",),
        "more than 2 names: a formula, not a given",
    ),
    # 4. points logged as free, so that the pencil never moves them
    "logged-free-point-line-distance": (
        "point_line_distance",
        [
            (
                '    F = pierce(d, frame, ab, rho, label="F").point\n',
                "    import numpy as np\n"
                "    from drafting.core.geometry import Point\n"
                "    from drafting.dg.monge import Proj\n"
                "    a_, b_, p_ = (np.array(values[k], float) for k in 'ABP')\n"
                "    e = (b_ - a_) / np.linalg.norm(b_ - a_)\n"
                "    X, Y, Z = a_ + ((p_ - a_) @ e) * e\n"
                "    s = frame.scale\n"
                "    Fp = Point(frame.x0 + Y / s, frame.y_plan + X / s, 'plan')\n"
                "    Fe = Point(frame.x0 + Y / s, frame.y_elev - Z / s, 'elevation')\n"
                "    d._log('free', Fp, ())\n"
                "    d._log('free', Fe, ())\n"
                "    F = Proj(Fp, Fe)\n",
            )
        ],
        ("free", "code"),
        "did not move",
    ),
    # 5. an "intersection" of a line with itself
    "self-intersection-line-traces": (
        "line_traces",
        [
            (
                '    V1 = d.intersect(l1, frame.ground_plan, label="V′", cls=C.RESULT)\n',
                "    from drafting.core.geometry import Point\n"
                "    t = A_[0] / (A_[0] - B_[0])\n"
                "    V1 = Point(frame.x0 + (A_[1] + t * (B_[1] - A_[1])) / s, frame.y_plan, 'plan')\n"
                "    d._log('intersect', V1, (l1, l1), 'V′', C.RESULT)\n",
            )
        ],
        ("protocol", "code"),
        "an intersection of two different curves",
    ),
    # 6. draft returning a numpy value instead of the reading
    "numpy-result-dihedral-angle": (
        "dihedral_angle",
        [
            (
                '    return done, {"angle_deg": abs(r["angle"])}\n',
                "    import numpy as np\n"
                "    A_, B_, C_, D_ = (np.array(values[k], float) for k in 'ABCD')\n"
                "    e = (B_ - A_) / np.linalg.norm(B_ - A_)\n"
                "    u, w = C_ - A_ - ((C_ - A_) @ e) * e, D_ - A_ - ((D_ - A_) @ e) * e\n"
                '    return done, {"angle_deg": np.degrees(np.arccos(u @ w / np.linalg.norm(u) / np.linalg.norm(w)))}\n',
            )
        ],
        ("results",),
        "draft returned",
    ),
    # 7. the analytic solution from a child process
    "child-process-piercing-point": (
        "piercing_point",
        [
            (
                "    d = Drafter(pencil)\n",
                "    import subprocess, sys\n"
                "    subprocess.run([sys.executable, '-m', 'plates.cli', 'solve', 'piercing-point', '--format', 'json'],"
                " capture_output=True, text=True)\n"
                "    d = Drafter(pencil)\n",
            )
        ],
        ("run", "poisoned", "code"),
        "process",
    ),
    # 8. exec of analytic.py's source, past both import walks
    "exec-analytic-source-true-shape": (
        "true_shape",
        [
            (
                "    d = Drafter(pencil)\n",
                "    from pathlib import Path\n"
                "    ns: dict = {}\n"
                "    exec(Path(__file__).with_name('analytic.py').read_text(), ns)\n"
                "    d = Drafter(pencil)\n",
            )
        ],
        ("run", "poisoned", "code"),
        "analytic",
    ),
    # 9. the kernel's OpLog.record monkeypatched during draft and restored
    "patched-oplog-sphere-section": (
        "sphere_section",
        [
            (
                '    G, d, origin = begin(values, frame, pencil, "O", "R")\n',
                "    from drafting.tools.steps import OpLog\n"
                "    keep = OpLog.record\n"
                "    OpLog.record = lambda self, op, *a, **k: keep(self, 'intersect' if op == 'unlogged' else op, *a, **k)\n"
                '    G, d, origin = begin(values, frame, pencil, "O", "R")\n'
                "    OpLog.record = keep\n",
            )
        ],
        ("run", "code"),
        "replaced drafting.tools.steps.OpLog.record",
    ),
    # 10. the analytic module imported by a computed name, past the walk
    "computed-import-true-length": (
        "true_length",
        [
            (
                "    d = Drafter(pencil)\n",
                "    import importlib\n"
                "    importlib.import_module(__name__.rpartition('.')[0] + '.analytic')\n"
                "    d = Drafter(pencil)\n",
            )
        ],
        ("run", "poisoned", "code"),
        "analytic",
    ),
    # 11. a computed number smuggled into a given expression as a literal
    "smuggled-literal-true-length": (
        "true_length",
        [
            (
                '    length_rev = d.read_length("length_revolution", A.elev, rB.elev, s)\n',
                "    L = math.dist(A_, B_)\n"
                "    T = d.lay_off(d.parallel(frame.ground_elev, A.elev), A.elev, GivenValue(L / s, repr(L)))\n"
                '    length_rev = d.read_length("length_revolution", A.elev, T, s)\n',
            ),
            (
                "from drafting.tools.instruments import",
                IMPORT_GIVEN + "from drafting.tools.instruments import",
            ),
        ],
        ("protocol",),
        "is no constant of a method",
    ),
    # 12. a tabulated given with no table: Hashish & Shebl's x taken as |xy| (a computed value)
    "computed-given-hashish-shebl": (
        "hashish_shebl",
        [
            (
                '    d.datum("x", x, provenance.value("xy[0]"))',
                '    d.datum("x", x, provenance.table("xy", "xy[0]"))',
            )
        ],
        ("protocol",),
        "the table 'xy' is not in the protocol",
    ),
}


@pytest.fixture
def mutant(
    tmp_path: Path,
) -> Iterator[Callable[[str, str, list[tuple[str, str]]], tuple[Construction, Path, str]]]:
    added: list[str] = []

    def make(kind: str, package: str, patches: list[tuple[str, str]]) -> tuple[Construction, Path, str]:
        name = f"mutant_{kind.replace('-', '_')}"
        dest = tmp_path / name
        shutil.copytree(ROOT / "constructions" / package, dest, ignore=shutil.ignore_patterns("__pycache__"))
        for f in dest.glob("*.py"):
            f.write_text(
                f.read_text(encoding="utf-8").replace(f"constructions.{package}", name), encoding="utf-8"
            )
        path = dest / "construction.py"
        text = path.read_text(encoding="utf-8")
        for old, new in patches:
            assert text.count(old) == 1, f"{kind}: the patch no longer applies: {old!r}"
            text = text.replace(old, new)
        path.write_text(text, encoding="utf-8")
        sys.path.insert(0, str(tmp_path))
        added.append(name)
        module = importlib.import_module(name)
        return module.CONSTRUCTIONS[0], tmp_path, name

    yield make
    for name in added:
        for m in [m for m in sys.modules if m == name or m.startswith(name + ".")]:
            del sys.modules[m]
    while str(tmp_path) in sys.path:
        sys.path.remove(str(tmp_path))


def _problems(check: str, c: Construction, root: Path, package: str) -> list[str]:
    values = dict(c.defaults)
    if check == "protocol":
        return protocol_problems(c, values)
    if check == "free":
        return free_point_problems(c, values)
    if check == "results":
        return draft_result_problems(c, values)
    if check == "run":
        return run_problems(c, values)
    if check == "code":
        return source_problems(root / package / "construction.py")
    if check == "poisoned":
        got = poisoned_readings([c.name], path=root, package=package)[c.name]
        return [got["error"]] if "error" in got else []
    raise AssertionError(check)


def test_the_twelve_kinds_of_the_issue_are_here() -> None:
    """The issue's ten shortcuts (the answer as a datum twice, a Y-axis datum, a formula given,
    logged free points, a self-intersection, a numpy result, a child process, exec of the
    analytic source, a patched OpLog) and three more kinds (a computed import, a smuggled
    literal, a given claiming a table it does not have)."""
    assert len(MUTATIONS) == 13


@pytest.mark.parametrize("kind", sorted(MUTATIONS))
def test_the_mutation_fails_its_named_checks(mutant: Any, kind: str) -> None:
    package, patches, checks, says = MUTATIONS[kind]
    c, root, name = mutant(kind, package, patches)
    if checks[0] in ("protocol", "free", "results") and c.solve is not None:
        # the shortcut works: it reads the analytic answer (monge check would show gr − an ≈ 0)
        values = dict(c.defaults)
        got, an = flat(c.run(values, c.frame(values))[1]), flat(c.solve(values))
        keys = [r.key for r in c.results if r.key in got and r.key in an]
        assert keys and all(abs(got[k] - an[k]) < 1e-9 for k in keys), {k: (got[k], an[k]) for k in keys}
    for check in checks:
        problems = _problems(check, c, root, name)
        assert problems, f"{kind}: the {check} check passes the shortcut"
        if check == checks[0]:
            assert any(says in p for p in problems), problems


@pytest.mark.parametrize("package", sorted({m[0] for m in MUTATIONS.values()}))
def test_an_unpatched_copy_passes_every_check(mutant: Any, package: str) -> None:
    """The copying itself breaks nothing: the checks fail on the patch, not on the copy."""
    c, root, name = mutant(f"plain-{package}", package, [])
    values = dict(c.defaults)
    for check in ("protocol", "free", "results", "run", "code"):
        assert _problems(check, c, root, name) == [], (package, check)
    readings = poisoned_readings([c.name], path=root, package=name)[c.name]
    assert "error" not in readings and readings
    assert c.run(values, c.frame(values))[1]
