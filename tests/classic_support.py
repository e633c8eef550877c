"""What the classic constructions' tests check alike: the drafting log, one-line CLI errors."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pytest

from constructions.protocol import Construction, flat
from drafting.tools.steps import Step
from plates.cli import main


def run_cli(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    """``monge ARGV``: its exit code, stdout and stderr."""
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def params(**kw: str) -> list[str]:
    """``--param k=v`` for each keyword."""
    return [x for k, v in kw.items() for x in ("--param", f"{k}={v}")]


def run_build(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    """``monge build ARGV``: its exit code (a ``SystemExit`` too, as ``--help`` raises), stdout and stderr."""
    try:
        code = main(["build", *argv])
    except SystemExit as exc:
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


def unchecked_operations(steps: Sequence[Step]) -> list[str]:
    """The ids of logged operations an outside checker could not re-verify: an element handed to
    the drafter (``unlogged``) or a length or angle that is a bare number. The log must exist."""
    ops = [op for s in steps for op in s.log]
    assert ops, "the drafting logged nothing"
    return [
        op.id for op in ops if op.op == "unlogged" or (op.amount is not None and op.amount.number is not None)
    ]


def assert_one_line_error(
    capsys: pytest.CaptureFixture[str], name: str, params: Sequence[str], words: str
) -> None:
    """``monge solve NAME --param …`` exits 2 with one stderr line that contains ``words``."""
    code = main(["solve", name, *(a for p in params for a in ("--param", p))])
    err = capsys.readouterr().err
    assert code == 2
    assert words in err and err.count("\n") == 1


def assert_results_match(
    c: Construction, solve: Callable[..., Any], values: Mapping[str, Any], tol: float
) -> None:
    """Every result of ``c`` read on the plate's frame (exact drafting) equals the analytic one."""
    got, want = flat(c.run(values, c.frame(values))[1]), flat(solve(values))
    for r in c.results:
        assert got[r.key] == pytest.approx(want[r.key], abs=tol), r.key


def built_point_labels(tmp_path: Path, capsys: pytest.CaptureFixture[str], name: str) -> set[str | None]:
    """``monge build NAME --format svg --steps``; the labels of the labelled points of its plate."""
    assert main(["build", name, "--format", "svg", "--steps", "--out", str(tmp_path)]) == 0
    capsys.readouterr()
    root = ET.parse(tmp_path / f"{name}.svg").getroot()
    return {el.get("data-label") for el in root.iter() if el.get("data-x") is not None}
