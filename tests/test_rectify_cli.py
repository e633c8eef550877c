"""``monge rectify abdel-messih``: a synthetic oblique photograph of a ground checkerboard
rectified under both methods (pixels against the pattern, placed by the world file), the points
CSV and the plate, the map net's DXF in ground metres, and one-line errors with nothing written."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from constructions.abdel_messih import rectify as rc
from plates.cli import main

SQUARE = 100.0  #: m, the checkerboard's squares
PIXEL_MM = 0.2
SIZE = 800  #: photo pixels a side (16 cm)


def checker(gx_m: np.ndarray, gy_m: np.ndarray) -> np.ndarray:
    return ((np.floor(gx_m / SQUARE) + np.floor(gy_m / SQUARE)) % 2).astype(bool)


@pytest.fixture(scope="module")
def photo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The oblique photo (c = 20 cm, h = 1 km, ν = 45°) of the checkerboard, by eqs. 3–4 per pixel."""
    cam = rc.Camera(20.0, 1e5, 45.0)
    cols, rows = np.meshgrid(np.arange(SIZE), np.arange(SIZE))
    x = (cols + 0.5 - SIZE / 2) * PIXEL_MM / 10.0
    y = (SIZE / 2 - rows - 0.5) * PIXEL_MM / 10.0
    gx, gy = cam.to_ground(x, y)
    white = checker(gx / 100.0, gy / 100.0)
    rgb = np.where(white[..., None], 255, 0).astype(np.uint8).repeat(3, axis=2)
    path = tmp_path_factory.mktemp("photo") / "photo.png"
    Image.fromarray(rgb, "RGB").save(path)
    return path


def read_map(out: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rgba = np.asarray(Image.open(out / "map.png"))
    a, d, b, e, c, f = (float(v) for v in (out / "map.pgw").read_text().split())
    assert d == b == 0.0 and e == -a
    rows, cols = np.mgrid[0 : rgba.shape[0], 0 : rgba.shape[1]]
    return rgba, c + cols * a, f + rows * e


@pytest.mark.parametrize("method", ["exact", "net"])
def test_a_checkerboard_photo_rectifies_to_the_ground_pattern(
    photo: Path, tmp_path: Path, method: str
) -> None:
    out = tmp_path / method
    argv = ["rectify", "abdel-messih", "--image", str(photo), "--pixel-mm", str(PIXEL_MM), "--gsd", "5"]
    assert main([*argv, "--method", method, "--out", str(out)]) == 0
    rgba, gx, gy = read_map(out)
    opaque = rgba[..., 3] == 255
    assert opaque.sum() > 10_000
    edge = np.minimum(
        np.abs(gx - SQUARE * np.round(gx / SQUARE)), np.abs(gy - SQUARE * np.round(gy / SQUARE))
    )
    away = opaque & (edge > 10.0)  # two map pixels and more from a square's edge
    want = checker(gx, gy)
    got = rgba[..., 0] > 127
    share = float(np.mean(got[away] == want[away]))
    assert share >= 0.97, share
    # the footprint: transparent where no photo pixel is (beyond the photo's far corners)
    assert not opaque.all()


def test_the_world_file_places_the_principal_point(photo: Path, tmp_path: Path) -> None:
    """H (y = h tan ν = 1000 m) is where the photo's centre lands in the map."""
    argv = ["rectify", "abdel-messih", "--image", str(photo), "--pixel-mm", str(PIXEL_MM), "--gsd", "5"]
    assert main([*argv, "--out", str(tmp_path)]) == 0
    rgba, gx, gy = read_map(tmp_path)
    i = np.unravel_index(np.argmin(np.hypot(gx - 0.0, gy - 1000.0)), gx.shape)
    assert rgba[i][3] == 255
    assert math.hypot(gx[i], gy[i] - 1000.0) <= 5.0


def test_points_csv_and_plate(tmp_path: Path) -> None:
    pts = tmp_path / "p.csv"
    pts.write_text("id,x_cm,y_cm\nA,1,2\nB,-3.5,6\nC,5,-4\n", encoding="utf-8")
    out = tmp_path / "out"
    assert (
        main(["rectify", "abdel-messih", "--points", str(pts), "--out", str(out), "--format", "svg,dxf"]) == 0
    )
    lines = (out / "rectified.csv").read_text().splitlines()
    assert lines[0].split(",")[:7] == [
        "id",
        "x_image_mm",
        "y_image_mm",
        "x_m",
        "y_m",
        "x_exact_m",
        "y_exact_m",
    ]
    a = dict(zip(lines[0].split(","), lines[1].split(","), strict=True))
    cam = rc.Camera(20.0, 1e5, 45.0)
    ex, ey = cam.to_ground(np.array([1.0]), np.array([2.0]))
    assert float(a["x_exact_m"]) == pytest.approx(ex[0] / 100, abs=1e-6)
    assert float(a["y_exact_m"]) == pytest.approx(ey[0] / 100, abs=1e-6)
    assert math.hypot(float(a["x_m"]) - ex[0] / 100, float(a["y_m"]) - ey[0] / 100) < 5.0
    svg = (out / "rectified.svg").read_text()
    assert "<svg" in svg and "841mm" in svg
    assert (out / "rectified.dxf").exists()


def test_the_map_nets_dxf_is_in_ground_metres_with_n_at_the_origin(tmp_path: Path) -> None:
    import ezdxf

    from constructions.params import resolve
    from drafting.render.dxf import dxf_document
    from drafting.sheet import Sheet, TitleBlock
    from plates import abdel_messih as pam
    from plates.catalogue import PLATES

    pdef = PLATES["abdel-messih-map-net"]
    plate = pam.build_map_net(resolve(pam.SPECS, {}), Sheet("A1", "landscape"), None, TitleBlock("t"))
    doc = dxf_document(plate)
    assert doc.header["$INSUNITS"] == 6  # metres
    pts = {}
    for e in doc.modelspace().query("POINT"):
        xd = e.get_xdata("MONGE") if e.has_xdata("MONGE") else None
        if xd:
            pts[xd[1].value] = (e.dxf.location.x, e.dxf.location.y)
    assert pts["N"] == pytest.approx((0.0, 0.0), abs=1e-6)
    assert pts["H"] == pytest.approx((0.0, 1000.0), abs=1e-3)  # y_H = h tan ν = 1 km
    _ = pdef, ezdxf


# --- bad input: one line, exit 2, nothing written ---------------------------------------------------


def run_err(argv: list[str], out: Path, capsys: pytest.CaptureFixture[str]) -> str:
    assert main([*argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert not out.exists() or not any(out.iterdir()), "a failed run wrote files"
    return err


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("id,x_mm,y_mm\nA,95,0\n", "outside the nets"),
        ("id,x_mm,y_mm\nA,0,200\n", "horizon"),
        ("id,x,y\nA,1,2\n", "lacks the columns"),
        ("id,x_mm,y_mm\nA,one,2\n", "not a finite number"),
        ("id,x_mm,y_mm\nA,1,2\nA,3,4\n", "used twice"),
        ("", "is empty"),
    ],
)
def test_bad_points(tmp_path: Path, capsys: pytest.CaptureFixture[str], text: str, message: str) -> None:
    pts = tmp_path / "p.csv"
    pts.write_text(text, encoding="utf-8")
    err = run_err(["rectify", "abdel-messih", "--points", str(pts)], tmp_path / "out", capsys)
    assert message in err


def test_bad_photos(tmp_path: Path, photo: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    assert "pixel size" in run_err(["rectify", "abdel-messih", "--image", str(photo)], out, capsys)
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not a png at all")
    err = run_err(["rectify", "abdel-messih", "--image", str(junk), "--dpi", "1200"], out, capsys)
    assert "not an image" in err
    err = run_err(
        ["rectify", "abdel-messih", "--image", str(tmp_path / "none.png"), "--dpi", "1200"], out, capsys
    )
    assert "no such file" in err


def test_a_failed_run_leaves_earlier_outputs_untouched(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    good = tmp_path / "good.csv"
    good.write_text("id,x_mm,y_mm\nA,10,20\n", encoding="utf-8")
    assert main(["rectify", "abdel-messih", "--points", str(good), "--out", str(out), "--format", "svg"]) == 0
    before = (out / "rectified.csv").read_bytes()
    bad = tmp_path / "bad.csv"
    bad.write_text("id,x_mm,y_mm\nA,10,20\nB,95,0\n", encoding="utf-8")
    assert main(["rectify", "abdel-messih", "--points", str(bad), "--out", str(out)]) == 2
    assert (out / "rectified.csv").read_bytes() == before
    capsys.readouterr()


def test_the_same_input_gives_the_same_bytes(photo: Path, tmp_path: Path) -> None:
    pts = tmp_path / "p.csv"
    pts.write_text("id,x_mm,y_mm\nA,10,20\nB,-35,60\n", encoding="utf-8")
    outs = []
    for k in (1, 2):
        out = tmp_path / f"o{k}"
        assert (
            main(["rectify", "abdel-messih", "--points", str(pts), "--out", str(out), "--format", "svg"]) == 0
        )
        assert (
            main(["rectify", "abdel-messih", "--image", str(photo), "--dpi", "127", "--out", str(out)]) == 0
        )
        outs.append({p.name: p.read_bytes() for p in sorted(out.iterdir())})
    assert set(outs[0]) == {"rectified.csv", "rectified.svg", "map.png", "map.pgw"}
    assert outs[0] == outs[1]


def test_the_principal_point_offset_moves_h_prime_in_the_photo() -> None:
    """H′ 2 mm right of and 1 mm below the photo's centre: its pixel, and the round trip."""
    from plates.rectify_raster import Photo

    photo = Photo(np.zeros((100, 200, 4), np.uint8), 0.1, (2.0, -1.0))
    col, row = photo.to_pixels(np.array([0.0]), np.array([0.0]))
    assert (col[0], row[0]) == pytest.approx((100 - 0.5 + 20.0, 50 - 0.5 + 10.0))
    x, y = photo.to_image(col, row)
    assert (x[0], y[0]) == pytest.approx((0.0, 0.0), abs=1e-12)


def test_a_photo_with_its_principal_point_off_centre_rectifies(tmp_path: Path) -> None:
    cam = rc.Camera(20.0, 1e5, 45.0)
    n, p, off = 400, 0.4, (3.0, -2.0)  # mm: H′ right of and below the photo's centre
    cols, rows = np.meshgrid(np.arange(n), np.arange(n))
    x = ((cols + 0.5 - n / 2) * p - off[0]) / 10.0
    y = ((n / 2 - rows - 0.5) * p - off[1]) / 10.0
    gx, gy = cam.to_ground(x, y)
    rgb = np.where(checker(gx / 100.0, gy / 100.0)[..., None], 255, 0).astype(np.uint8).repeat(3, axis=2)
    Image.fromarray(rgb, "RGB").save(tmp_path / "pp.png")
    out = tmp_path / "out"
    argv = ["rectify", "abdel-messih", "--image", str(tmp_path / "pp.png"), "--pixel-mm", str(p)]
    assert main([*argv, "--principal-point", "3,-2", "--gsd", "5", "--out", str(out)]) == 0
    rgba, mx, my = read_map(out)
    edge = np.minimum(
        np.abs(mx - SQUARE * np.round(mx / SQUARE)), np.abs(my - SQUARE * np.round(my / SQUARE))
    )
    away = (rgba[..., 3] == 255) & (edge > 10.0)
    assert float(np.mean((rgba[..., 0] > 127)[away] == checker(mx, my)[away])) >= 0.97


def test_the_study_prints_writes_and_shows_the_convergence(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["rectify", "abdel-messih", "--study", "--out", str(tmp_path)]) == 0
    text = capsys.readouterr().out
    assert "aviogon-infrared-laboratory" in text and "usgs-osl3221-wild-rc30-uag" in text
    assert {p.name for p in tmp_path.iterdir()} == {"study.csv", "study.svg", "study.png"}
    lines = (tmp_path / "study.csv").read_text().splitlines()
    head = lines[0].split(",")
    rows = [dict(zip(head, ln.split(","), strict=True)) for ln in lines[1:]]
    lab = [r for r in rows if r["table"] == "aviogon-infrared-laboratory"]
    rms = [float(r["rms_corrected_m"]) for r in lab]
    assert all(a / b >= 2.5 for a, b in itertools.pairwise(rms[2:]))  # doublings from the default nets on
    floor = float(lab[0]["rms_floor_m"])
    assert float(lab[-1]["rms_uncorrected_m"]) == pytest.approx(floor, rel=0.05)  # stalls at the distortion
    assert float(lab[-1]["rms_corrected_m"]) < 0.05 * floor


@pytest.mark.parametrize("fmt", ["JPEG", "TIFF"])
def test_jpeg_and_tiff_photos_are_read(photo: Path, tmp_path: Path, fmt: str) -> None:
    other = tmp_path / f"photo.{fmt.lower()}"
    Image.open(photo).save(other, format=fmt)
    out = tmp_path / "out"
    argv = ["rectify", "abdel-messih", "--image", str(other), "--pixel-mm", str(PIXEL_MM), "--gsd", "10"]
    assert main([*argv, "--out", str(out)]) == 0
    rgba, gx, gy = read_map(out)
    edge = np.minimum(
        np.abs(gx - SQUARE * np.round(gx / SQUARE)), np.abs(gy - SQUARE * np.round(gy / SQUARE))
    )
    away = (rgba[..., 3] == 255) & (edge > 20.0)
    assert float(np.mean((rgba[..., 0] > 127)[away] == checker(gx, gy)[away])) >= 0.97


def test_a_chosen_gsd_coarsens_to_fit_and_a_given_one_is_refused() -> None:
    from drafting.core.errors import UserError
    from plates import rectify_raster as rr

    photo = rr.Photo(np.zeros((10, 10, 4), np.uint8), 0.1)

    def ground(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # 10 km a side, in cm
        return (x - x.min()) / np.ptp(x) * 1e6, (y - y.min()) / np.ptp(y) * 1e6

    grid = rr.footprint_grid(photo, ground, 0.1, fit=True)
    assert grid.gsd == 2.0 and grid.cols * grid.rows <= rr.MAX_PIXELS
    with pytest.raises(UserError, match=r"--gsd 0\.1 m: the map would be"):
        rr.footprint_grid(photo, ground, 0.1)
