"""plates.api: the one way in. The same plates, files and one-line errors as the command line."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from drafting.core.errors import UserError
from plates import api
from plates.cli import main


def cli(*argv: str) -> int:
    return main(list(argv))


def test_make_reads_what_check_reads() -> None:
    """``results`` are the graphical results: what ``monge check`` puts in its graphical column."""
    from constructions.protocol import flat

    for name in ("hashish-shebl", "true-length", "cone-section"):
        plate = api.make(name)
        report = plate.check()
        graphical = flat(report.graphical)
        assert graphical and set(graphical) <= set(plate.results)
        for key, value in graphical.items():
            assert plate.results[key] == pytest.approx(value, abs=1e-12), (name, key)
        analytic = flat(report.analytic)
        assert all(abs(graphical[k] - analytic[k]) < 1e-9 for k in analytic if k in graphical)


def test_parameters_as_python_values_and_as_strings_are_one_plate(tmp_path: Path) -> None:
    """``P=(30, -20, 15)`` in Python is ``--param P=30,-20,15`` on the command line: one SVG."""
    p = api.make("hashish-shebl", nu=55, phi=50, P=(30, -20, 15), Z0=60, xy=(6, 9))
    assert (
        cli(
            "build",
            "hashish-shebl",
            "--format",
            "svg",
            "--out",
            str(tmp_path),
            *("--param", "nu=55", "--param", "phi=50", "--param", "P=30,-20,15"),
            *("--param", "Z0=60", "--param", "xy=6,9"),
        )
        == 0
    )
    assert p.svg() == (tmp_path / "hashish-shebl.svg").read_text(encoding="utf-8")
    assert p._repr_svg_() == p.svg()  # Jupyter shows the plate itself


@pytest.mark.parametrize("suffix", [".svg", ".pdf", ".png", ".dxf", ".html"])
def test_save_writes_the_format_its_suffix_names(suffix: str, tmp_path: Path) -> None:
    p = api.make("demo", title="Week 3")
    target = p.save(tmp_path / f"sheet{suffix}")
    assert target == tmp_path / f"sheet{suffix}"
    fmt = suffix[1:]
    assert cli("build", "demo", "--title", "Week 3", "--format", fmt, "--out", str(tmp_path / "cli")) == 0
    assert target.read_bytes() == (tmp_path / "cli" / f"demo{suffix}").read_bytes()


def test_save_refuses_a_suffix_that_names_no_format(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"suffix \.jpg names no format"):
        api.make("demo").save(tmp_path / "demo.jpg")
    assert not any(tmp_path.iterdir())


def test_build_writes_what_monge_build_writes(tmp_path: Path) -> None:
    paths = api.build(["demo", "true-length"], tmp_path / "api", formats="svg,pdf", jobs=2)
    assert cli("build", "demo", "--format", "svg,pdf", "--out", str(tmp_path / "cli")) == 0
    assert cli("build", "true-length", "--format", "svg,pdf", "--out", str(tmp_path / "cli")) == 0
    assert [p.name for p in paths] == ["demo.pdf", "demo.svg", "true-length.pdf", "true-length.svg"]
    for p in paths:
        assert p.read_bytes() == (tmp_path / "cli" / p.name).read_bytes()


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: api.make("no-such-plate"), "unknown plate 'no-such-plate'"),
        (lambda: api.make("hashish-shebl", nu=20), "share no real generator"),
        (lambda: api.make("hashish-shebl", nu="steep"), "parameter nu"),
        (lambda: api.make("hashish-shebl", colour=3), "unknown parameter 'colour'"),
        (lambda: api.make("demo", sheet="A7"), "--sheet 'A7'"),
        (lambda: api.make("demo", scale="1:0"), "scale"),
        (lambda: api.build([], "out"), "name at least one plate"),
        (lambda: api.build("demo", "out", formats="svg,bmp"), "--format"),
        (lambda: api.make("demo").check(pencil=math.inf), "finite number"),
    ],
)
def test_bad_values_raise_value_errors_with_the_command_lines_message(call: object, message: str) -> None:
    with pytest.raises(ValueError, match=message) as caught:
        call()  # type: ignore[operator]
    assert isinstance(caught.value, UserError)
    assert "\n" not in str(caught.value)


def test_a_failed_build_writes_nothing(tmp_path: Path) -> None:
    with pytest.raises(ValueError):
        api.build(["demo", "hashish-shebl"], tmp_path, formats="svg", nu=20)
    assert not any(tmp_path.iterdir())


def test_sheet_auto_says_what_it_chose() -> None:
    p = api.make("true-length", sheet="auto")
    assert p.plate.sheet.size in {"A4", "A3"} and p.note.startswith(p.plate.sheet.size)


def test_figure_width_in_mm() -> None:
    fig = api.make("hashish-shebl-fig4", width=120)
    assert fig.plate.figure is not None
    assert 'width="120mm"' in fig.svg()
    assert fig.results == api.make("hashish-shebl").results  # the same construction, drawn


def test_a_construction_file_is_a_plate(tmp_path: Path) -> None:
    import re

    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")
    example = re.search(r"```python\n(.*?)```", readme.split("## Your own construction", 1)[1], re.S)
    assert example is not None
    mine = tmp_path / "mine.py"
    mine.write_text(example.group(1), encoding="utf-8")
    p = api.make(str(mine), A=(0, 0, 0), B=(30, 40, 0))
    assert p.results["AB"] == pytest.approx(50.0, abs=1e-9)
    assert p.check().table().startswith("my-true-length at ")
