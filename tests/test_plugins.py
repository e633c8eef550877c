"""Extension points that really open: an installed distribution's construction (entry-point
group ``monge.constructions``) is listed, built and checked like a shipped one, and its render
backend (group ``monge.backends``) is a format of ``monge build`` and of ``Plate.save``.

The distribution is a real one on ``sys.path`` (a ``.dist-info`` folder with its
``entry_points.txt``), run in a child process as a user's installation would be."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

PLUGIN = """
from constructions.params import Spec
from constructions.protocol import Construction, Result
from drafting.dg.surfaces import true_length
from drafting.render import BackendInfo
from drafting.tools.instruments import EXACT, Drafter
from drafting.tools.steps import LineClass, readings


def draft(values, frame, pencil=EXACT):
    d = Drafter(pencil)
    frame.draw(d, -60.0, 60.0)
    a = frame.place(d, values["A"], "A")
    b = frame.place(d, values["B"], "B")
    d.ruler(a.plan, b.plan, LineClass.GIVEN)
    d.ruler(a.elev, b.elev, LineClass.GIVEN)
    d.step(1, "Given: the segment AB in plan and elevation.")
    true_length(d, frame, a, b, "AB", label="[AB]")
    d.step(2, "The true length of AB.")
    return d.steps, {"AB": readings(d.steps)["AB"].value}


def solve(values):
    (xa, ya, za), (xb, yb, zb) = values["A"], values["B"]
    return {"AB": ((xa - xb) ** 2 + (ya - yb) ** 2 + (za - zb) ** 2) ** 0.5}


PLUGGED = Construction(
    name="plugged-true-length",
    description="True length of AB, from an installed distribution",
    specs=(
        Spec("A", "vector", (10.0, -40.0, 30.0), "end point A", size=3),
        Spec("B", "vector", (38.0, 28.0, 8.0), "end point B", size=3),
    ),
    draft=draft,
    solve=solve,
    results=(Result("AB", label="|AB|"),),
)


def steps_text(plate, stem, *, dpi, series, cache):
    return {f"{stem}.txt": "\\n".join(f"{s.number}. {s.text}" for s in plate.steps) + "\\n"}


TXT = BackendInfo("txt", "monge_plugged:steps_text", ".txt", False, "the steps as text")
"""


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("site")
    (root / "monge_plugged.py").write_text(PLUGIN, encoding="utf-8")
    info = root / "monge_plugged-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(
        "Metadata-Version: 2.1\nName: monge-plugged\nVersion: 1.0\n", encoding="utf-8"
    )
    (info / "entry_points.txt").write_text(
        "[monge.constructions]\nplugged = monge_plugged:PLUGGED\n\n[monge.backends]\ntxt = monge_plugged:TXT\n",
        encoding="utf-8",
    )
    return root


def monge(site: Path, *argv: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), str(ROOT)])}
    return subprocess.run(
        [sys.executable, "-m", "plates", *argv], cwd=cwd, env=env, capture_output=True, text=True, timeout=120
    )


def test_an_installed_construction_is_listed_built_and_checked(site: Path, tmp_path: Path) -> None:
    listed = monge(site, "list", cwd=tmp_path)
    assert listed.returncode == 0, listed.stderr
    plates_part = listed.stdout.split("plates (monge build PLATE):", 1)[1]
    assert "plugged-true-length" in listed.stdout.split("plates (")[0]  # a construction
    assert "plugged-true-length" in plates_part  # and a plate
    built = monge(
        site, "build", "plugged-true-length", "--format", "svg,txt", "--steps", "--out", "o", cwd=tmp_path
    )
    assert built.returncode == 0, built.stderr
    assert (tmp_path / "o" / "plugged-true-length.svg").is_file()
    assert (tmp_path / "o" / "plugged-true-length-step-2.svg").is_file()
    assert (tmp_path / "o" / "plugged-true-length.txt").read_text(encoding="utf-8").startswith("1. Given")
    checked = monge(site, "check", "plugged-true-length", cwd=tmp_path)
    assert checked.returncode == 0, checked.stderr
    row = next(line for line in checked.stdout.splitlines() if line.startswith("AB"))
    assert abs(float(row.split()[3])) < 1e-9


def test_an_installed_backend_is_a_format_of_the_api(site: Path, tmp_path: Path) -> None:
    code = (
        "from plates import api; p = api.make('demo'); print(p.save('demo.txt'));"
        "from drafting.render import all_backends; print(sorted(all_backends()))"
    )
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(site), str(ROOT)])}
    got = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120
    )
    assert got.returncode == 0, got.stderr
    assert "'txt'" in got.stdout and re.search(
        r"^1\. ", (tmp_path / "demo.txt").read_text(encoding="utf-8"), re.M
    )


def test_an_unknown_format_names_the_installed_ones(site: Path, tmp_path: Path) -> None:
    bad = monge(site, "build", "demo", "--format", "svg,bmp", "--out", "o", cwd=tmp_path)
    assert bad.returncode == 2
    listed = bad.stderr.strip().split("allowed are comma lists of ", 1)[1].removesuffix(", e.g. svg,pdf")
    from drafting.render import BUILTIN

    assert listed.split(", ") == [*BUILTIN, "txt"]  # the built-in formats, then the installed one
    assert not (tmp_path / "o").exists()
