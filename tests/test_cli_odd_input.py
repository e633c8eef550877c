"""Odd input: U+2212 minus, a parameter given twice, an empty --target, a bad SOURCE_DATE_EPOCH,
a closed stdout, progress lines off a terminal, one ν + φ bound, "did you mean"."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from plates.cli import main

ROOT = Path(__file__).resolve().parents[1]


def _run(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    rc = main(args)
    out, err = capsys.readouterr()
    return rc, out, err


def test_unicode_minus_is_a_minus(capsys: pytest.CaptureFixture[str]) -> None:
    rc, out, _ = _run(["solve", "true-length", "--param", "A=10,\u221240,30", "--format", "json"], capsys)
    rc2, out2, _ = _run(["solve", "true-length", "--param", "A=10,-40,30", "--format", "json"], capsys)
    assert rc == rc2 == 0 and out == out2


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (
            ["solve", "hashish-shebl", "--param", "nu=30", "--param", "nu=40"],
            "nu is given twice (nu=30 and nu=40)",
        ),
        (["check", "hashish-shebl", "--target", ""], "no targets in ''"),
        (["build", "hashish-shebbl"], "did you mean 'hashish-shebl'"),
        (["solve", "skew-line"], "did you mean 'skew-lines'"),
        (["biuld", "demo"], "did you mean 'build'"),
        (
            ["check", "hashish-shebl", "--param", "nu=45", "--param", "phi=45"],
            "choose ν + φ > 90° (at ν + φ = 90° it solves",
        ),
        (
            ["solve", "hashish-shebl", "--param", "nu=30", "--param", "phi=40"],
            "choose ν + φ > 90° (at ν + φ = 90° it solves",
        ),
    ],
)
def test_odd_input_is_one_line_and_exit_2(
    capsys: pytest.CaptureFixture[str], args: list[str], says: str
) -> None:
    rc, _, err = _run(args, capsys)
    assert rc == 2 and says in err and len(err.strip().splitlines()) == 1, err


@pytest.mark.parametrize("value", ["abc", "-5", "1e9", "99999999999999", "1.5"])
def test_a_bad_source_date_epoch_is_refused_in_one_line(
    value: str, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("SOURCE_DATE_EPOCH", value)
    rc, _, err = _run(["build", "demo", "--format", "pdf", "--out", str(tmp_path)], capsys)
    assert rc == 2 and "SOURCE_DATE_EPOCH" in err and len(err.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())


def test_a_good_source_date_epoch_builds(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    assert main(["build", "demo", "--format", "pdf", "--out", str(tmp_path)]) == 0


def test_list_with_stdout_closed_is_quiet() -> None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    r = subprocess.run(
        f"{sys.executable} -m plates list >&-", shell=True, capture_output=True, text=True, env=env, cwd=ROOT
    )
    assert r.returncode == 0 and r.stderr == ""


def test_progress_off_a_terminal_is_plain_lines() -> None:
    """A long Monte Carlo writes a progress line to a log (no carriage returns)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT), "HYPOTHESIS_PROFILE": "ci"}
    code = (
        "import time, constructions.montecarlo as mc\n"
        "p = mc.StderrProgress('pencil Monte Carlo', after_s=0.0, every_s=0.0)\n"
        "[p(i, 3) for i in (1, 2, 3)]\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT)
    assert "\r" not in r.stderr and r.stderr.count("pencil Monte Carlo:") == 3
