"""Errors that blame the right party: a user's construction file that fails is a user error
(exit 2, naming the file, the line and the exception), never "a bug in Monge"."""

from __future__ import annotations

from pathlib import Path

import pytest

from plates.cli import main

TEMPLATE = (Path(__file__).parent / "user_construction_template.txt").read_text(encoding="utf-8")


def _file(tmp_path: Path, mode: str, name: str | None = None) -> str:
    p = tmp_path / f"{mode}.py"
    p.write_text(
        TEMPLATE.replace("MODE_HERE", mode).replace("NAME_HERE", name or f"my-{mode}"), encoding="utf-8"
    )
    return str(p)


@pytest.mark.parametrize(
    ("mode", "says"),
    [
        ("raise", r"line \d+, in draft: draft \(the drawing\) of my-raise failed: ValueError: oops in draft"),
        ("missing", r"line \d+, in draft: .*KeyError: 'C'"),
        ("types", r"returned results of type str; it must return a dict"),
        ("exit", r"line \d+, in draft: .*called sys.exit\(3\)"),
        ("nan", r"returned AB = nan, not a finite number; nothing is drawn"),
    ],
)
def test_a_failing_construction_file_is_a_user_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], mode: str, says: str
) -> None:
    path = _file(tmp_path, mode)
    out = tmp_path / "out"
    assert main(["build", path, "--out", str(out), "--format", "svg"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and path in err
    assert "bug in Monge" not in err and "Traceback" not in err
    import re

    assert re.search(says, err), err
    assert not out.exists() or not list(out.iterdir())  # nothing written


def test_sys_exit_while_loading_is_a_user_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    p = tmp_path / "bye.py"
    p.write_text("import sys\nsys.exit(4)\n", encoding="utf-8")
    assert main(["solve", str(p)]) == 2
    assert "line 2, in <module>: called sys.exit(4) while loading" in capsys.readouterr().err


def test_a_file_shadowing_a_shipped_construction_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["solve", _file(tmp_path, "ok", "true-length")]) == 2
    assert "the name of a shipped construction" in capsys.readouterr().err


def test_check_says_disagree_and_exits_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", _file(tmp_path, "disagree")]) == 1
    out, err = capsys.readouterr()
    assert "DISAGREE AB:" in out and "DISAGREE" in err
    assert "draft reads extra, which solve does not return" in out
    assert "solve returns only_solve, which draft does not read" in out
    assert main(["check", _file(tmp_path, "ok")]) == 0
    assert "DISAGREE" not in capsys.readouterr().out


def test_a_plate_refuses_non_finite_readings() -> None:
    """Not only a file's construction: any plate refuses inf/nan before it is drawn."""
    import math

    from constructions.registry import builtin
    from drafting.core.errors import UserError
    from drafting.core.record import replace
    from drafting.sheet import Sheet, TitleBlock
    from plates import generic

    c = builtin()["true-length"]
    draft = c.draft
    assert draft is not None

    def broken(values, frame, pencil):  # type: ignore[no-untyped-def]
        steps, results = draft(values, frame, pencil)
        return steps, {**results, "true_length": math.inf}

    bad = replace(c, draft=broken)
    with pytest.raises(UserError, match="true_length = inf, not a finite number"):
        generic.build(bad, dict(c.defaults), Sheet("A3", "landscape"), None, TitleBlock("t"))
