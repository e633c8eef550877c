"""``monge build``: file names, step series, atomic writes, forced scales, the overlay's PNG."""

from __future__ import annotations

import io
import re
from pathlib import Path

import pytest
from classic_support import run_build

from drafting.core.errors import UserError
from plates.cli import main

build = run_build  # monge build: (exit code, stdout, stderr)


def test_series_files_and_protocol(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = build(capsys, "hashish-shebl", "--steps", "--format", "svg,pdf", "--out", str(tmp_path))
    assert code == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert "hashish-shebl.svg" in names and "hashish-shebl.pdf" in names
    assert [f"hashish-shebl-step-{k}.svg" for k in range(1, 10)] == sorted(
        (n for n in names if re.fullmatch(r"hashish-shebl-step-\d\.svg", n)), key=lambda n: int(n[-5])
    )
    assert "hashish-shebl-steps.pdf" in names and "hashish-shebl-protocol.txt" in names
    protocol = (tmp_path / "hashish-shebl-protocol.txt").read_text(encoding="utf-8")
    assert protocol.startswith("1. The point O") and "9. The axes x and y" in protocol
    # one text, one rule: `monge protocol` prints what the step series writes
    assert main(["protocol", "hashish-shebl"]) == 0
    assert capsys.readouterr().out == protocol
    # plate k shows steps 1..k: its layers are those of the first k steps
    step3 = (tmp_path / "hashish-shebl-step-3.svg").read_text(encoding="utf-8")
    assert 'data-steps="1,2,3"' in step3
    from pypdf import PdfReader

    assert len(PdfReader(tmp_path / "hashish-shebl-steps.pdf").pages) == 9
    assert sorted(out.split()) == sorted(str(p) for p in tmp_path.iterdir())


def test_failed_build_leaves_earlier_outputs_untouched(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert build(capsys, "hashish-shebl", "--format", "svg", "--out", str(tmp_path))[0] == 0
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    code, _, err = build(
        capsys, "hashish-shebl", "--format", "svg", "--out", str(tmp_path), "--param", "nu=20"
    )
    assert code == 2 and "share no real generator" in err
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_forced_scale_that_does_not_fit_names_the_one_that_does(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = build(capsys, "hashish-shebl", "--scale", "5:1", "--out", str(tmp_path))
    assert code == 2
    assert re.search(r"does not fit the sheet at 5:1: .*use --scale 1:1 or smaller", err), err
    assert not list(tmp_path.iterdir())


def test_paper_ratio_is_accepted(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, _ = build(
        capsys, "hashish-shebl", "--scale", "1:3.852", "--format", "svg", "--out", str(tmp_path)
    )
    assert code == 0
    svg = (tmp_path / "hashish-shebl.svg").read_text(encoding="utf-8")
    assert 'data-scale="1:3.852"' in svg


def test_overlay_png_is_transparent(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from PIL import Image

    assert (
        build(
            capsys, "abdel-messih-image-net-overlay", "--format", "png", "--dpi", "20", "--out", str(tmp_path)
        )[0]
        == 0
    )
    assert (
        build(capsys, "abdel-messih-image-net", "--format", "png", "--dpi", "20", "--out", str(tmp_path))[0]
        == 0
    )
    film = Image.open(io.BytesIO((tmp_path / "abdel-messih-image-net-overlay.png").read_bytes()))
    paper = Image.open(io.BytesIO((tmp_path / "abdel-messih-image-net.png").read_bytes())).convert("RGBA")
    assert film.mode == "RGBA" and film.getpixel((2, 2))[3] == 0
    assert paper.getpixel((2, 2)) == (255, 255, 255, 255)


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--format", "svg,jpeg"], "--format 'svg,jpeg'"),
        (["--dpi", "0"], "--dpi 0"),
        (["--sheet", "A5"], "sheet 'A5'"),
        ([], "name one plate, or --all"),
    ],
)
def test_bad_build_options(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    plate = [] if not argv else ["demo"]
    code, _, err = build(capsys, *plate, *argv, "--out", str(tmp_path))
    assert code == 2 and message in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_all_reports_progress_per_plate(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from plates.catalogue import PLATES

    code, _, err = build(capsys, "--all", "--jobs", "2", "--format", "svg", "--out", str(tmp_path))
    assert code == 0
    lines = err.strip().splitlines()
    assert len(lines) == len(PLATES)
    assert all(re.match(r"\[\d+/\d+\] \S+ \(\d+\.\d\d s\)", line) for line in lines)
    assert {line.split()[1] for line in lines} == set(PLATES)  # seconds per plate, each once
    assert {p.stem for p in tmp_path.glob("*.svg")} == set(PLATES)


def test_jobs_build_the_same_bytes() -> None:
    """``--jobs N``: each plate built in a worker process from its name, the same files as in one
    process (a few quick plates, one with a step series)."""
    from plates.build import Common, build_all, plate_def
    from plates.cli import build_parser, build_spec

    names = ["demo", "hashish-shebl-fig2", "abdel-messih-fig1"]
    defs = [plate_def(n) for n in names]
    common = Common(None, ("svg",), 150, Path("out"), None)
    one = build_spec(build_parser().parse_args(["build", "--all", "--steps"]))
    two = build_spec(build_parser().parse_args(["build", "--all", "--steps", "--jobs", "2"]))
    sequential = build_all(defs, one, common)
    parallel = build_all(defs, two, common)
    assert list(parallel) == list(sequential)  # catalogue order
    assert parallel == sequential
    assert Path("out/demo-protocol.txt") in parallel


def test_jobs_report_a_plate_error_as_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    from plates.build import Common, build_all, plate_def
    from plates.cli import build_parser, build_spec

    defs = [plate_def("hashish-shebl-fig3"), plate_def("hashish-shebl")]
    args = build_spec(build_parser().parse_args(["build", "--all", "--jobs", "2", "--param", "nu=20"]))
    with pytest.raises(UserError, match="share no real generator"):
        build_all(defs, args, Common(None, ("svg",), 150, Path("out"), None))


def test_zones_flag_draws_grid_reference_zones(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert build(capsys, "demo", "--format", "svg", "--out", str(tmp_path))[0] == 0
    plain = (tmp_path / "demo.svg").read_text(encoding="utf-8")
    assert build(capsys, "demo", "--zones", "--format", "svg", "--out", str(tmp_path))[0] == 0
    zoned = (tmp_path / "demo.svg").read_text(encoding="utf-8")
    assert 'id="zones"' in zoned and 'id="zones"' not in plain


def test_series_table_shows_only_what_has_been_read() -> None:
    from constructions.hashish_shebl import solver
    from drafting.sheet import Sheet, TitleBlock
    from plates.hashish_shebl import build as build_hs

    plate = build_hs(dict(solver.DEFAULTS), Sheet("A3", "landscape"), None, TitleBlock("t"))
    rows = {r[0]: r for r in plate.tables[0].rows}
    seventh = {r[0]: r for r in plate.prefix(7).tables[0].rows}
    assert seventh["c"][1] == "…" and seventh["θ"][1] == "…"
    assert seventh["X_P₁"][1] == rows["X_P₁"][1] != "…"
    assert seventh["c"][2] == "…" != rows["c"][2]  # nor the analytic value: no answer before its step
    assert plate.prefix(9).tables == plate.tables
