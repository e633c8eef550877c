"""The ``monge`` command line: the contract of issue 2, and every user error as exit 2 + one line."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from plates.cli import main

ROOT = Path(__file__).resolve().parents[1]


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    try:
        code = main(list(argv))
    except SystemExit as exc:  # argparse usage errors
        code = int(exc.code or 0)
    out, err = capsys.readouterr()
    return code, out, err


# -- the contract -----------------------------------------------------------------------------


def test_list_names_constructions_and_plates(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "list")
    assert code == 0
    for name in ("hashish-shebl", "hashish-shebl-transform", "abdel-messih"):
        assert any(line.split()[0] == name for line in out.splitlines() if line.startswith("  "))


def test_solve_hashish_shebl_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solve", "hashish-shebl", "--format", "json")
    assert code == 0
    data = json.loads(out)
    for key in ("c", "P1", "x1", "y1", "theta_deg", "A", "B", "r", "paper", "nu", "phi", "P", "Z0", "xy"):
        assert key in data
    assert data["c"] == pytest.approx(24.97575, abs=5e-6)
    assert data["paper"] is not None


def test_paper_values_only_for_the_default_example(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solve", "hashish-shebl", "--param", "nu=62", "--format", "json")
    assert code == 0
    assert json.loads(out)["paper"] is None


def test_params_file_and_override(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "p.toml"
    f.write_text('nu = 62\nP = [40, 30, 42.5]\nxy = "8.1,-16.4"\n', encoding="utf-8")
    _, out1, _ = run(capsys, "solve", "hashish-shebl", "--params", str(f), "--format", "json")
    _, out2, _ = run(
        capsys, "solve", "hashish-shebl", "--params", str(f), "--param", "nu=60", "--format", "json"
    )
    assert json.loads(out1)["nu"] == 62
    assert json.loads(out2)["nu"] == 60
    assert json.loads(out2)["c"] == pytest.approx(24.97575, abs=5e-6)


def test_solve_abdel_messih_json(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solve", "abdel-messih", "--param", "radii=2,6,10", "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert data["map_scale"] == "1:10000"
    by_r = {e["r_image"]: e for e in data["ellipses"]}
    assert by_r[6.0]["yA2"] == pytest.approx(18.57143, abs=5e-6)


def test_solve_table_is_default(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "solve", "hashish-shebl")
    assert code == 0 and "24.97" in out


def test_check_json_keys(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "check", "hashish-shebl", "--format", "json")
    assert code == 0
    data = json.loads(out)
    assert set(data) == {"analytic", "graphical", "paper", "pencil"}
    for k in ("c", "P1", "x1", "y1", "theta_deg"):
        assert k in data["graphical"]
    assert data["pencil"] is None
    assert data["graphical"]["c"] == pytest.approx(data["analytic"]["c"], rel=1e-9)


def test_protocol_lists_nine_steps(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "protocol", "hashish-shebl")
    assert code == 0
    numbered = [
        line for line in out.splitlines() if line[:2].rstrip(".").isdigit() and line[1:3] in (". ", "")
    ]
    assert [int(line.split(".")[0]) for line in numbered] == list(range(1, 10))


@pytest.mark.parametrize("entry", [["monge"], [sys.executable, "-m", "plates"]])
def test_entry_points(entry: list[str]) -> None:
    exe = entry
    if entry == ["monge"]:
        exe = [str(Path(sys.executable).with_name("monge"))]
    proc = subprocess.run(
        [*exe, "solve", "hashish-shebl", "--format", "json"], capture_output=True, text=True, check=False
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["x1"] == pytest.approx(13.22631, abs=5e-6)


def test_solve_does_not_import_renderers() -> None:
    code = (
        "import sys; from plates.cli import main; main(['solve', 'hashish-shebl']);"
        "bad = [m for m in ('svgwrite', 'cairosvg', 'shapely') if m in sys.modules]; print(bad)"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert proc.stdout.strip().splitlines()[-1] == "[]"


# -- user errors: exit 2, one line naming the parameter, no traceback ----------------------------

BAD_CSV = {
    "missing": None,
    "malformed": "radial_distance_mm,radial_distortion_um\n20,abc\n40,2\n",
    "nonmonotonic": "radial_distance_mm,radial_distortion_um\n20,1\n10,2\n40,3\n",
    "nounits": "distance,distortion\n20,1\n40,2\n",
}

CASES = [
    (["solve", "nope"], "unknown construction 'nope'"),
    (["frobnicate"], "invalid choice: 'frobnicate'"),
    (["solve", "hashish-shebl", "--param", "foo=1"], "unknown parameter 'foo'"),
    (["solve", "hashish-shebl", "--param", "nu"], "expected KEY=VALUE"),
    (["solve", "hashish-shebl", "--param", "nu=abc"], "nu=abc: must be a number"),
    (["solve", "hashish-shebl", "--param", "P=1,2"], "P=1,2: must have 3"),
    (["solve", "hashish-shebl", "--param", "P=1,,2"], "P=1,,2"),
    (["solve", "hashish-shebl", "--param", "nu=nan"], "not NaN or inf"),
    (["solve", "hashish-shebl", "--param", "Z0=inf"], "not NaN or inf"),
    (["solve", "hashish-shebl", "--param", "nu=0"], "nu=0: must lie in (0°, 90°)"),
    (["solve", "hashish-shebl", "--param", "nu=90"], "nu=90: must lie in (0°, 90°)"),
    (["solve", "hashish-shebl", "--param", "phi=0"], "phi=0: must lie in (0°, 90°]"),
    (["solve", "hashish-shebl", "--param", "phi=95"], "phi=95: must lie in (0°, 90°]"),
    (["solve", "hashish-shebl", "--param", "nu=30"], "share no real generator: ν + φ = 70° < 90°"),
    (["solve", "hashish-shebl", "--param", "Z0=0"], "Z0=0: must be > 0"),
    (["solve", "hashish-shebl", "--param", "Z0=-3"], "Z0=-3: must be > 0"),
    (["solve", "hashish-shebl", "--param", "P=-40,-30,60"], "behind the camera"),
    (["solve", "hashish-shebl", "--param", "P=4.0395038206014205,7.66044443118978,40"], "on the camera axis"),
    (["solve", "hashish-shebl", "--param", "xy=0,0"], "xy=0,0"),
    (["check", "hashish-shebl", "--param", "nu=30"], "share no real generator"),
    (["check", "hashish-shebl", "--pencil", "-1"], "--pencil"),
    (["check", "hashish-shebl", "--samples", "0"], "--samples"),
    (["build", "hashish-shebl", "--param", "nu=30"], "share no real generator"),
    # ν + φ = 90°: ρ edge-on in the elevation; the analytic solution exists, the drawing cannot go on
    (["build", "hashish-shebl", "--param", "nu=20", "--param", "phi=70"], "ρ is seen edge-on"),
    (["build", "hashish-shebl", "--param", "nu=45", "--param", "phi=45"], "choose ν + φ > 90°"),
    (
        ["check", "hashish-shebl", "--param", "nu=30", "--param", "phi=60"],
        "ν + φ = 90°: the camera axis lies",
    ),
    (["build", "nope"], "unknown plate 'nope'"),
    (["build", "hashish-shebl", "--scale", "1:x"], "scale '1:x'"),
    (["build", "hashish-shebl", "--sheet", "B5"], "sheet 'B5'"),
    (["solve", "abdel-messih", "--param", "c=0"], "c=0: must be > 0 (allowed: ≥ 0.01 cm and ≤ 1000 cm)"),
    (["solve", "abdel-messih", "--param", "h=-1"], "h=-1: must be > 0"),
    (["solve", "abdel-messih", "--param", "n=0"], "n=0: must be > 0"),
    (["solve", "abdel-messih", "--param", "nu=90"], "nu=90"),
    (["solve", "abdel-messih", "--param", "radii=1,-2"], "radii=1,-2"),
    (["solve", "abdel-messih", "--param", "exaggerate=0"], "exaggerate=0: must be > 0"),
    (["solve", "abdel-messih", "--param", "exaggerate=-2"], "exaggerate=-2"),
    (["solve", "abdel-messih", "--param", "distortion=CSV:missing"], "no such file"),
    (["solve", "abdel-messih", "--param", "distortion=CSV:malformed"], "distortion="),
    (["solve", "abdel-messih", "--param", "distortion=CSV:nonmonotonic"], "distortion="),
    (["solve", "abdel-messih", "--param", "distortion=CSV:nounits"], "distortion="),
    (
        ["solve", "abdel-messih", "--param", "distortion=aviogon-infrared-laboratory", "--param", "radii=20"],
        "radii",
    ),
    (["solve", "hashish-shebl", "--params", "TOML:syntax"], "line 2"),
    (["solve", "hashish-shebl", "--params", "TOML:type"], "nu="),
    (["solve", "hashish-shebl", "--params", "TOML:missing"], "no such file"),
]

TOML = {"syntax": "nu = 60\nphi = = 40\n", "type": "nu = [1, 2]\n", "missing": None}


def _materialise(argv: list[str], tmp_path: Path) -> list[str]:
    out = []
    for a in argv:
        if "CSV:" in a:
            key, name = a.split("=", 1)[0], a.split("CSV:", 1)[1]
            path = tmp_path / f"{name}.csv"
            if BAD_CSV[name] is not None:
                path.write_text(BAD_CSV[name], encoding="utf-8")
            a = f"{key}={path}"
        elif a.startswith("TOML:"):
            name = a[5:]
            path = tmp_path / f"{name}.toml"
            if TOML[name] is not None:
                path.write_text(TOML[name], encoding="utf-8")
            a = str(path)
        out.append(a)
    return out


@pytest.mark.parametrize(("argv", "message"), CASES, ids=[" ".join(c[0])[:60] for c in CASES])
def test_user_error(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, *_materialise(argv, tmp_path))
    assert code == 2
    assert "Traceback" not in err + out
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert message in lines[0]


def test_user_error_in_a_subprocess_has_no_traceback() -> None:
    env = dict(os.environ)
    proc = subprocess.run(
        [sys.executable, "-m", "plates", "solve", "hashish-shebl", "--param", "nu=30"],
        capture_output=True,
        text=True,
        check=False,
        env=env,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.count("\n") == 1
