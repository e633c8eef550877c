"""What the classic constructions' tests check alike: the drafting log, one-line CLI errors."""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from drafting.steps import Step
from plates.cli import main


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
