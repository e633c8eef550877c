"""The README's "Your own construction" example, copied into a file as a user would, builds,
checks and lists its parameters."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from plates.cli import main

README = Path(__file__).resolve().parents[1] / "README.md"


def _example() -> str:
    text = README.read_text(encoding="utf-8")
    section = text.split("## Your own construction", 1)[1]
    m = re.search(r"```python\n(.*?)```", section, re.S)
    assert m, "the README's example block is missing"
    return m.group(1)


def test_readme_example_builds_checks_and_lists(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "my_construction.py"
    path.write_text(_example(), encoding="utf-8")
    out = tmp_path / "out"
    assert main(["build", str(path), "--format", "svg", "--steps", "--out", str(out)]) == 0
    svg = (out / "my-true-length.svg").read_text(encoding="utf-8")
    assert 'data-label="[AB]"' in svg and 'data-label="A′"' in svg
    assert (out / "my-true-length-step-2.svg").exists()
    capsys.readouterr()
    assert main(["check", str(path)]) == 0
    table = capsys.readouterr().out
    row = next(line for line in table.splitlines() if line.startswith("AB"))
    analytic, graphical, diff = row.split()[1:4]
    assert float(graphical) == pytest.approx(float(analytic), abs=1e-9)
    assert float(analytic) == pytest.approx(76.759364, abs=1e-6)
    assert abs(float(diff)) < 1e-9
    assert main(["params", str(path)]) == 0
    assert "end point A" in capsys.readouterr().out


def test_a_file_without_a_construction_is_one_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "empty.py"
    path.write_text("x = 1\n", encoding="utf-8")
    assert main(["build", str(path), "--format", "svg", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "expected one Construction" in err[0]


def test_a_construction_file_written_for_the_old_module_names_still_works(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The kernel's modules moved into subpackages; a file importing them by their old names
    (``drafting.instruments``, ``drafting.params``, ``drafting.steps``, ``drafting.surfaces``)
    builds and checks the same."""
    old = (
        _example()
        .replace("from constructions.params import Spec", "from drafting.params import Spec")
        .replace("from drafting.dg.surfaces import", "from drafting.surfaces import")
        .replace("from drafting.tools.instruments import", "from drafting.instruments import")
        .replace("from drafting.tools.steps import", "from drafting.steps import")
    )
    assert "drafting.tools" not in old and "drafting.params" in old
    path = tmp_path / "old_names.py"
    path.write_text(old, encoding="utf-8")
    assert main(["check", str(path)]) == 0
    assert "AB" in capsys.readouterr().out
    import drafting.instruments
    import drafting.params
    import drafting.tools.instruments
    from constructions.params import Spec

    assert drafting.instruments.Drafter is drafting.tools.instruments.Drafter
    assert drafting.params.Spec is Spec
