"""Issue 12, reliability and CLI manners: every failure is one line on stderr naming the
parameter, its value and what is allowed, exit status 2, no traceback, no partial or stray file;
every option means what it says or is refused."""

from __future__ import annotations

import argparse
import csv
import io
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from plates.cli import Progress, build_parser, main

ROOT = Path(__file__).resolve().parents[1]
MONGE = [sys.executable, "-m", "plates"]


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def tree(path: Path) -> dict[str, bytes]:
    """Every file and folder under ``path`` (folders as b"/"), to compare before and after."""
    return {
        str(p.relative_to(path)): (b"/" if p.is_dir() else p.read_bytes()) for p in sorted(path.rglob("*"))
    }


def one_line(err: str) -> str:
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    return lines[0]


# -- user errors: one line naming the parameter, its value and what is allowed ----------------------

#: (argv, pieces of the one stderr line); CSV:NAME and TOML:NAME stand for files made in tmp_path
CASES: list[tuple[list[str], list[str]]] = [
    # magnitudes, validated up front against the ranges that `monge params` shows
    (["solve", "hashish-shebl", "--param", "Z0=1e308"], ["Z0=1e308", "> 0 and ≤ 10000"]),
    (["check", "hashish-shebl", "--param", "Z0=1e308"], ["Z0=1e308", "≤ 10000"]),
    (["solve", "hashish-shebl", "--param", "P=1e12,1,1"], ["P=1e12,1,1", "[-10000, 10000]", "got 1e12"]),
    (["build", "hashish-shebl", "--param", "P=1e12,1,1"], ["P=1e12,1,1", "[-10000, 10000]"]),
    (["solve", "hashish-shebl", "--param", "xy=1e6,1"], ["xy=1e6,1", "[-1000, 1000]"]),
    (["solve", "hashish-shebl-transform", "--param", "theta=1e308"], ["theta=1e308", "≥ -360° and ≤ 360°"]),
    (["solve", "hashish-shebl-transform", "--param", "a=1e308"], ["a=1e308", "≤ 1000"]),
    (["solve", "hashish-shebl-transform", "--param", "c=1e308"], ["c=1e308", "≤ 1000"]),
    (["solve", "abdel-messih", "--param", "exaggerate=1e308"], ["exaggerate=1e308", "> 0 and ≤ 100000"]),
    (["solve", "abdel-messih", "--param", "radii=1e308"], ["radii=1e308", "≤ 1000 cm", "got 1e308"]),
    (["check", "abdel-messih", "--param", "radii=1e308"], ["radii=1e308", "≤ 1000 cm"]),
    (["solve", "abdel-messih", "--param", "radii=1e-9"], ["radii=1e-9", "≥ 0.001 cm"]),
    (["solve", "abdel-messih", "--param", "n=1e308"], ["n=1e308", "≥ 0.001 and ≤ 1000"]),
    (["build", "abdel-messih-map-net", "--param", "n=1e308"], ["n=1e308", "≤ 1000"]),
    (["solve", "abdel-messih", "--param", "c=1e308"], ["c=1e308", "≤ 1000 cm"]),
    (["solve", "abdel-messih", "--param", "h=1e308"], ["h=1e308", "≤ 1e9 cm"]),
    (["solve", "abdel-messih", "--param", "rays=0,1e308"], ["rays=0,1e308", "[-360°, 360°]"]),
    (
        ["solve", "abdel-messih", "--param", "distortion=CSV:huge_distortion"],
        ["distortion=", "huge_distortion.csv", "line 3", "1e308 um", "±100000 um"],
    ),
    (
        ["build", "abdel-messih-map-net", "--param", "distortion=CSV:huge_radius"],
        ["distortion=", "huge_radius.csv", "line 2", "1e308 mm", "10000 mm"],
    ),
    (["solve", "abdel-messih", "--param", "distortion=CSV:underscore"], ["line 2", "'1_0' is not a number"]),
    # number syntax
    (["solve", "hashish-shebl", "--param", "nu=6_0"], ["nu=6_0", "must be a number", "'_'"]),
    (["solve", "hashish-shebl", "--param", "P=1_0,2,3"], ["P=1_0,2,3", "'_'"]),
    (["solve", "hashish-shebl", "--param", "nu=٦٠"], ["nu=٦٠", "must be a number"]),
    (["check", "hashish-shebl", "--pencil", "nan"], ["--pencil nan", "finite number ≥ 0"]),
    (["check", "hashish-shebl", "--pencil", "inf"], ["--pencil inf", "finite number ≥ 0"]),
    (["check", "hashish-shebl", "--pencil", "-1"], ["--pencil -1", "finite number ≥ 0"]),
    (["check", "hashish-shebl", "--pencil", "0_2"], ["--pencil 0_2", "finite number ≥ 0"]),
    # --samples and --seed: bounded, and only with the pencil
    (
        ["check", "hashish-shebl", "--pencil", "0.1", "--samples", "1000000000"],
        ["--samples 1000000000", "1 to 100000"],
    ),
    (["check", "hashish-shebl", "--pencil", "0.1", "--samples", "0"], ["--samples 0", "1 to 100000"]),
    (["check", "hashish-shebl", "--samples", "10"], ["--samples 10", "--pencil"]),
    (["check", "hashish-shebl", "--seed", "3"], ["--seed 3", "--pencil"]),
    (["check", "hashish-shebl", "--pencil", "0", "--samples", "10"], ["--samples 10", "σ > 0"]),
    (
        ["check", "hashish-shebl", "--pencil", "0.1", "--samples", "1_000"],
        ["--samples", "'1_000'", "whole number"],
    ),
    # --params files
    (["solve", "hashish-shebl", "--params", "/dev/zero"], ["--params /dev/zero", "not a regular file"]),
    (["solve", "hashish-shebl", "--params", "TOML:huge"], ["--params", "huge.toml", "1048576"]),
    (["solve", "hashish-shebl", "--params", "TOML:folder"], ["--params", "is a folder"]),
    (["solve", "hashish-shebl", "--params", "TOML:syntax"], ["--params", "line 2, column 7"]),
    (["solve", "hashish-shebl", "--params", "TOML:latin1"], ["--params", "line 2", "not UTF-8"]),
    (["solve", "hashish-shebl", "--params", ""], ["--params ''"]),
    # options that were accepted and ignored
    (["build", "hashish-shebl-fig4", "--scale", "1:2", "--width", "120mm"], ["--scale 1:2", "--width 120mm"]),
    (["build", "hashish-shebl-fig4", "--steps"], ["--steps", "hashish-shebl-fig4", "no step series"]),
    (["build", "abdel-messih-map-net", "--steps"], ["--steps", "abdel-messih-map-net", "no step series"]),
    (["build", "hashish-shebl-fig4", "--zones"], ["--zones", "hashish-shebl-fig4", "--sheet"]),
    (
        ["build", "abdel-messih-image-net", "--param", "distortion=aviogon-infrared-laboratory"],
        ["abdel-messih-image-net", "distortion=aviogon-infrared-laboratory", "abdel-messih-map-net"],
    ),
    (["build", "abdel-messih-image-net", "--param", "exaggerate=20"], ["exaggerate=20", "not the image net"]),
    (["build", "abdel-messih-image-net-overlay", "--param", "exaggerate=20"], ["exaggerate=20"]),
    (["build", "demo", "--jobs", "2"], ["--jobs 2", "--all"]),
    (["build", "--all", "--jobs", "0"], ["--jobs 0", "1 to 64"]),
    # refused with a helpful line
    (["check", "hashish-shebl-transform"], ["analytically only", "monge solve hashish-shebl-transform"]),
    (["solve", "--param", "hashish-shebl"], ["required: NAME", "'hashish-shebl'", "was that NAME?"]),
    (["solve", "--param", "nu=35", "phi=70", "hashish-shebl"], ["unrecognized", "repeat it"]),
    (["build", "--param", "hashish-shebl"], ["name one plate", "was that PLATE?"]),
    (["build", "demo", "--sheet", "b5"], ["sheet 'B5'", "A0, A1, A2, A3, A4"]),
    (["build", "demo", "--orientation", "sideways"], ["--orientation", "'sideways'"]),
    # output folders
    (["build", "demo", "--out", ""], ["--out ''", "give an output folder"]),
    (["build", "demo", "--out", "FILE:plain"], ["--out", "exists and is not a folder"]),
    (["build", "demo", "--out", "FILE:plain/sub"], ["--out", "plain", "is not a folder"]),
    (["build", "demo", "--out", "/dev/null"], ["--out /dev/null", "exists and is not a folder"]),
    (["build", "demo", "--out", "/proc/monge-test-out"], ["/proc/monge-test-out", "cannot be made"]),
]

BAD_CSV = {
    "huge_distortion": "radial_distance_mm,radial_distortion_um\n20,1\n40,1e308\n",
    "huge_radius": "radial_distance_mm,radial_distortion_um\n1e308,1\n40,2\n",
    "underscore": "radial_distance_mm,radial_distortion_um\n20,1_0\n40,2\n",
}


def _materialise(argv: list[str], tmp: Path) -> list[str]:
    out = []
    for a in argv:
        if "CSV:" in a:
            key, name = a.split("=", 1)[0], a.split("CSV:", 1)[1]
            (tmp / f"{name}.csv").write_text(BAD_CSV[name], encoding="utf-8")
            a = f"{key}={tmp / f'{name}.csv'}"
        elif a.startswith("TOML:"):
            name = a[5:]
            path = tmp / f"{name}.toml"
            if name == "huge":
                path.write_bytes(b"# " + b"x" * (1 << 20) + b"\nnu = 60\n")
            elif name == "folder":
                path.mkdir()
            elif name == "syntax":
                path.write_text("nu = 60\nphi = = 40\n", encoding="utf-8")
            elif name == "latin1":
                path.write_bytes("nu = 60\n# Gro\u00dfe\n".encode("latin-1"))
            a = str(path)
        elif a.startswith("FILE:"):
            (tmp / "plain").write_text("not a folder\n", encoding="utf-8")
            a = str(tmp / a[5:])
        out.append(a)
    return out


@pytest.mark.parametrize(("argv", "pieces"), CASES, ids=[" ".join(c[0])[:70] for c in CASES])
def test_one_line_naming_what_is_wrong(
    argv: list[str],
    pieces: list[str],
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    args = _materialise(argv, tmp_path)
    if args[0] == "build" and "--out" not in args:
        args += ["--out", str(tmp_path / "out")]
    before = tree(tmp_path)
    code, out, err = run(capsys, *args)
    assert code == 2
    line = one_line(err)
    for piece in pieces:
        assert piece in line, line
    assert out == ""
    assert tree(tmp_path) == before  # no partial, stray or temporary file, no folder made


def test_usage_errors_are_one_line_too(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "check", "hashish-shebl", "--samples", "x")
    assert code == 2 and one_line(err).startswith("monge check: argument --samples")


# -- a construction that cannot be drawn names the parameters given -------------------------------

MINE = """
from constructions.protocol import Construction
from drafting.core.errors import Parallel
from constructions.params import Spec


def draft(values, frame, pencil):
    if values["k"] == 13:
        raise ValueError("a bug")
    if values["k"] == 0:
        return 1 / values["k"]
    raise Parallel(f"lines a and b are parallel (k = {values['k']:g})")


MINE = Construction("mine", "a construction that cannot be drawn", (Spec("k", "float", 1.0, "k"),), draft=draft)
"""


@pytest.mark.parametrize("command", ["check", "protocol", "build"])
def test_geometry_error_names_the_parameters_given(
    command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    mine = tmp_path / "mine.py"
    mine.write_text(MINE, encoding="utf-8")
    extra = ["--out", str(tmp_path / "out")] if command == "build" else []
    what = "plate mine" if command == "build" else "the construction"
    code, _, err = run(capsys, command, str(mine), "--param", "k=2.5", *extra)
    assert code == 2
    assert one_line(err) == (
        f"monge: {what} cannot be drawn with these parameters (k=2.5): lines a and b are parallel (k = 2.5)"
    )
    code, _, err = run(capsys, command, str(mine), *extra)
    assert code == 2 and "cannot be drawn with its default parameters: lines a and b" in one_line(err)
    code, _, err = run(capsys, command, str(mine), "--param", "k=0", *extra)  # a division by zero
    assert code == 2 and "(k=0): ZeroDivisionError: float division by zero" in one_line(err)
    if command != "protocol":  # a forced scale is named too
        code, _, err = run(capsys, command, str(mine), "--scale", "1:2", *extra)
        assert code == 2 and "with its default parameters at --scale 1:2: lines a" in one_line(err)
    assert not (tmp_path / "out").exists()


def test_a_bug_in_a_construction_file_is_the_files(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A user's file that raises is a user error naming the file and line (issue 28.4), not a bug."""
    mine = tmp_path / "mine.py"
    mine.write_text(MINE, encoding="utf-8")
    code, _, err = run(capsys, "check", str(mine), "--param", "k=13")
    assert code == 2
    line = one_line(err)
    assert (
        f"{mine}, line 9, in draft" in line and "ValueError: a bug" in line and "internal error" not in line
    )


def test_a_bug_is_one_line_with_its_own_status(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from plates import cli

    def broken(args: object) -> int:
        raise ValueError("a bug")

    monkeypatch.setitem(cli.COMMANDS, "list", broken)
    code, _, err = run(capsys, "list")
    assert code == 70
    line = one_line(err)
    assert "internal error" in line and "ValueError: a bug" in line and "MONGE_DEBUG=1" in line


def test_kernel_geometry_error_of_a_real_construction(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    given = ["--param", "P=-1e4,1e4,1e4", "--param", "Z0=1e4"]
    code, _, err = run(capsys, "build", "hashish-shebl", *given, "--out", str(tmp_path / "out"))
    assert code == 2
    assert one_line(err).startswith(
        "monge: plate hashish-shebl cannot be drawn with these parameters (P=-10000,10000,10000, Z0=10000): "
    )
    assert not (tmp_path / "out").exists()


# -- what works: accepted forms ---------------------------------------------------------------------


def test_toml_with_a_byte_order_mark(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "bom.toml"
    f.write_bytes("\ufeffnu = 62\n".encode())
    code, out, err = run(capsys, "solve", "hashish-shebl", "--params", str(f), "--format", "json")
    assert code == 0 and err == "" and json.loads(out)["nu"] == 62


def test_param_before_name(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solve", "--param", "nu=62", "hashish-shebl", "--format", "json")
    assert code == 0 and json.loads(out)["nu"] == 62


def test_keywords_are_case_insensitive(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    lower, upper = tmp_path / "lower", tmp_path / "upper"
    argv = ["build", "demo", "--sheet", "a4", "--orientation", "portrait", "--format", "svg"]
    assert run(capsys, *argv, "--out", str(lower))[0] == 0
    argv = [
        "build",
        "demo",
        "--sheet",
        "A4",
        "--orientation",
        "PORTRAIT",
        "--format",
        "SVG",
        "--scale",
        "AUTO",
    ]
    assert run(capsys, *argv, "--out", str(upper))[0] == 0
    assert (lower / "demo.svg").read_bytes() == (upper / "demo.svg").read_bytes()
    assert 'width="210mm"' in (upper / "demo.svg").read_text(encoding="utf-8")
    code, out, _ = run(capsys, "solve", "hashish-shebl", "--format", "JSON")
    assert code == 0 and json.loads(out)["nu"] == 60


def test_zones_on_a_figure_with_a_sheet(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(
        capsys,
        "build",
        "hashish-shebl-fig4",
        "--zones",
        "--sheet",
        "A4",
        "--format",
        "svg",
        "--out",
        str(tmp_path),
    )
    assert code == 0 and err == ""
    assert 'id="zones"' in (tmp_path / "hashish-shebl-fig4.svg").read_text(encoding="utf-8")


@pytest.mark.parametrize(("scale", "noted"), [("1:3.852", True), ("1:5", False)])
def test_a_scale_outside_iso_5455_is_noted(
    scale: str, noted: bool, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, "build", "demo", "--scale", scale, "--format", "svg", "--out", str(tmp_path))
    assert code == 0 and out.split() == [str(tmp_path / "demo.svg")]
    if noted:
        line = one_line(err)
        assert "1:3.852 is not an ISO 5455 scale" in line and "lettering and line weights" in line
    else:
        assert err == ""


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    from drafting import __version__

    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"monge {__version__}"


def _parsers(parser: argparse.ArgumentParser) -> list[argparse.ArgumentParser]:
    found = [parser]
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                found += _parsers(sub)
    return found


def test_every_argument_has_help() -> None:
    missing = [
        f"{p.prog} {a.dest}"
        for p in _parsers(build_parser())
        for a in p._actions
        if not isinstance(a, argparse._HelpAction) and not (a.help and a.help.strip())
    ]
    assert missing == []


def test_params_shows_the_ranges(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "params", "hashish-shebl")
    rows = {line.split()[0]: line for line in out.splitlines()[1:]}
    assert code == 0
    assert "(0, 10000]" in rows["Z0"] and "each |v| ≤ 10000" in rows["P"] and "each |v| ≤ 1000" in rows["xy"]
    code, out, _ = run(capsys, "params", "abdel-messih")
    rows = {line.split()[0]: line for line in out.splitlines()[1:]}
    assert "[0.01 cm, 1000 cm]" in rows["c"] and "[0.001, 1000]" in rows["n"]
    assert "(0, 100000]" in rows["exaggerate"] and "each in [0.001 cm, 1000 cm]" in rows["radii"]
    assert "0,10,20,…,350 (36 values)" in rows["rays"]


# -- csv -------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("command", "name"),
    [("solve", "hashish-shebl"), ("solve", "abdel-messih"), ("check", "hashish-shebl"), ("check", "demo")],
)
def test_csv_is_the_json_flattened(command: str, name: str, capsys: pytest.CaptureFixture[str]) -> None:
    extra = ["--param", "radii=2,6"] if name == "abdel-messih" else []
    code, out, _ = run(capsys, command, name, *extra, "--format", "csv")
    assert code == 0
    rows = list(csv.reader(io.StringIO(out)))
    assert rows[0] == ["key", "value"]
    table = dict(rows[1:])
    assert len(table) == len(rows) - 1  # keys are unique
    _, js, _ = run(capsys, command, name, *extra, "--format", "json")
    data = json.loads(js)
    if name == "hashish-shebl" and command == "solve":
        assert float(table["c"]) == data["c"] and float(table["P1.Y"]) == data["P1"][1]
        assert table["paper.graphical.theta"] == data["paper"]["graphical"]["theta"]
    elif name == "abdel-messih":
        assert float(table["ellipses.1.yA2"]) == data["ellipses"][1]["yA2"]
        assert table["map_scale"] == "1:10000"
    elif name == "hashish-shebl":
        assert float(table["graphical.c"]) == data["graphical"]["c"]
        assert table["pencil"] == ""  # None: an empty cell
    else:
        assert float(table["graphical.AB"]) == data["graphical"]["AB"]


# -- one protocol text -------------------------------------------------------------------------------


@pytest.mark.parametrize(("name", "plate"), [("demo", "demo"), ("abdel-messih", "abdel-messih-axes")])
def test_protocol_command_and_protocol_file_are_one_text(
    name: str, plate: str, capsys: pytest.CaptureFixture[str]
) -> None:
    """What ``build PLATE --steps`` writes to PLATE-protocol.txt (hashish-shebl: test_build)."""
    from plates.build import Common, _options, _values, make_plate
    from plates.catalogue import PLATES
    from plates.cli import build_spec
    from plates.files import protocol_text

    code, out, _ = run(capsys, "protocol", name)
    assert code == 0
    pdef = PLATES[plate]
    args = build_spec(build_parser().parse_args(["build", plate, "--steps"]))
    common = Common(None, ("svg",), 150, Path("."), None)
    p = make_plate(pdef, _values(pdef, args)[0], _options(pdef, args, common))
    assert out == protocol_text(p.steps)


def test_demo_protocol_file_is_the_command_output(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "protocol", "demo")
    assert code == 0
    assert run(capsys, "build", "demo", "--steps", "--format", "svg", "--out", str(tmp_path))[0] == 0
    assert (tmp_path / "demo-protocol.txt").read_text(encoding="utf-8") == out


# -- progress ----------------------------------------------------------------------------------------


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_on_a_terminal_after_the_delay_and_cleared() -> None:
    stream = _Tty()
    with Progress("monge check x", stream, after=0.05):
        time.sleep(0.3)
    text = stream.getvalue()
    assert text.startswith("\rmonge check x … 0 s") and text.endswith("\r\x1b[K")


def test_no_progress_when_quick_or_not_a_terminal() -> None:
    quick, log = _Tty(), io.StringIO()
    with Progress("x", quick, after=5.0):
        pass
    with Progress("x", log, after=0.0):
        time.sleep(0.05)
    assert quick.getvalue() == "" and log.getvalue() == ""


# -- output the shell sees ---------------------------------------------------------------------------


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full")
def test_full_disk_on_stdout() -> None:
    with open("/dev/full", "w") as full:
        proc = subprocess.run(
            [*MONGE, "solve", "hashish-shebl"],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            check=False,
            cwd=ROOT,
        )
    assert proc.returncode == 2
    assert one_line(proc.stderr) == "monge: cannot write to standard output: No space left on device"


def test_closed_pipe_is_quiet() -> None:
    proc = subprocess.Popen([*MONGE, "list"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.read(10)
    proc.stdout.close()
    with proc.stderr:
        err = proc.stderr.read().decode()
    proc.wait()
    assert err == "" and proc.returncode == 0


def test_read_only_parent(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    target = locked / "out"
    if os.geteuid() == 0:  # root may write anywhere: answer as the kernel answers anyone else
        import plates.build

        real = os.access
        monkeypatch.setattr(plates.files.os, "access", lambda p, mode: Path(p) != locked and real(p, mode))
    try:
        code, _, err = run(capsys, "build", "demo", "--format", "svg", "--out", str(target))
        assert code == 2
        line = one_line(err)
        assert str(locked) in line and "not writable" in line
        assert not target.exists()
    finally:
        locked.chmod(0o755)


def test_a_failed_write_removes_the_folders_it_made(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import errno

    import plates.output

    def full(files: object) -> None:
        raise OSError(errno.ENOSPC, "No space left on device", str(tmp_path / "a" / "b" / "demo.svg"))

    monkeypatch.setattr(plates.output, "write_all", full)
    code, _, err = run(capsys, "build", "demo", "--format", "svg", "--out", str(tmp_path / "a" / "b"))
    assert code == 2
    assert (
        one_line(err) == f"monge: cannot write {tmp_path / 'a' / 'b' / 'demo.svg'}: No space left on device"
    )
    assert list(tmp_path.iterdir()) == []


# -- the CLI end of the other errors: lettering, image size, output files ------------------------------


def test_characters_the_lettering_lacks(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(
        capsys, "build", "demo", "--title", "日本 🙂", "--format", "svg", "--out", str(tmp_path / "o")
    )
    assert code == 2 and out == ""
    line = one_line(err)
    assert "U+65E5" in line and "U+1F642" in line
    assert not (tmp_path / "o").exists()


def test_cyrillic_title_is_drawn(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(
        capsys, "build", "demo", "--title", "Чертёж", "--format", "svg", "--out", str(tmp_path)
    )
    assert code == 0 and err == ""


def test_an_overlong_title_is_quick(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    t = time.perf_counter()
    code, _, err = run(
        capsys, "build", "demo", "--title", "x" * 10_000, "--format", "svg", "--out", str(tmp_path)
    )
    assert time.perf_counter() - t < 30
    assert code == 0 or (code == 2 and one_line(err))


def test_a_png_too_large_for_its_sheet(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import drafting.core.errors

    if not hasattr(drafting.core.errors, "ImageSizeError"):  # the PNG size check is another change
        pytest.skip("drafting.render.png has no size check yet")
    out = tmp_path / "o"
    code, _, err = run(
        capsys, "build", "abdel-messih-map-net", "--format", "png", "--dpi", "1000", "--out", str(out)
    )
    assert code == 2
    line = one_line(err)
    assert "1000" in line and "A1" in line
    assert not out.exists()


def test_out_is_a_file_in_the_way_of_a_plate(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``--out`` a folder in which a plate's name is taken by a folder: nothing is written."""
    (tmp_path / "demo.svg").mkdir()
    before = tree(tmp_path)
    code, _, err = run(capsys, "build", "demo", "--format", "svg,pdf", "--out", str(tmp_path))
    assert code == 2
    assert "demo.svg" in one_line(err)
    assert tree(tmp_path) == before


def test_map_net_notes_and_title_block_name_one_scale(tmp_path: Path) -> None:
    """At ν = 89° the map net is drawn smaller than n·c/h: the notes name the scale it is drawn at."""
    import re

    from plates.cli import main

    assert (
        main(["build", "abdel-messih-map-net", "--param", "nu=89", "--format", "svg", "--out", str(tmp_path)])
        == 0
    )
    svg = (tmp_path / "abdel-messih-map-net.svg").read_text(encoding="utf-8")
    scale = re.search(r'data-scale="([^"]+)"', svg).group(1)  # type: ignore[union-attr]
    note = re.search(r'aria-label="(Map scale [^"]+)"', svg).group(1)  # type: ignore[union-attr]
    assert note.startswith(f"Map scale {scale}:") and "n·c/h = 1:10000" in note


# -- the parser of one command ---------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv",
    [
        ["build", "hashish-shebl", "--format", "svg", "--sheet", "a4"],
        ["build", "--all", "--jobs", "2", "--param", "nu=30"],
        ["check", "demo", "--pencil", "0.1", "--samples", "20", "--format", "json"],
        ["solve", "abdel-messih", "--param", "radii=2,6"],
        ["protocol", "demo", "--format", "json"],
        ["params", "demo"],
        ["list"],
        ["worksheet", "hashish-shebl", "--variants", "3", "--seed", "7"],
        ["grade", "a.csv", "b.csv", "--format", "csv"],
    ],
)
def test_one_commands_parser_reads_as_the_whole(argv: list[str]) -> None:
    """A run builds its command's parser alone (start-up): the arguments read the same."""
    from plates.cli import _command_in

    assert _command_in(argv) == argv[0]
    assert vars(build_parser(argv[0]).parse_args(argv)) == vars(build_parser().parse_args(argv))


def test_which_parser_a_run_builds() -> None:
    from plates.cli import COMMANDS, _command_in

    assert _command_in(["--version"]) is None
    assert _command_in(["-h", "build"]) is None  # the help of monge: every command listed
    assert _command_in(["--help"]) is None
    assert _command_in(["bogus", "build"]) is None  # an unknown command: the whole parser says so
    assert _command_in(["build", "--help"]) == "build"
    one = build_parser("solve")
    (sub,) = [a for a in one._actions if isinstance(a, argparse._SubParsersAction)]
    assert list(sub.choices) == ["solve"]
    (sub,) = [a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction)]
    assert sorted(sub.choices) == sorted(COMMANDS)


@pytest.mark.parametrize("argv", [["-h", "build"], ["--help"]])
def test_help_lists_every_command(argv: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    from plates.cli import COMMANDS

    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 0
    out = capsys.readouterr().out
    assert all(f"    {name}" in out for name in COMMANDS)


def test_building_a_parser_asks_nothing_of_the_terminal(monkeypatch: pytest.MonkeyPatch) -> None:
    """argparse makes a formatter for every argument added; only help and usage texts ask the
    terminal for its width."""
    import shutil

    asked: list[int] = []
    real = shutil.get_terminal_size

    def size(*a: object, **k: object) -> os.terminal_size:
        asked.append(1)
        return real()

    monkeypatch.setattr(shutil, "get_terminal_size", size)
    p = build_parser()
    assert asked == []
    p.format_help()
    assert asked
