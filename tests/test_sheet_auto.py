"""``monge build --sheet auto``: the smallest ISO sheet that holds the plate at 1:1 or larger.

The drawings whose size decides the choice are made here: a construction defined in a file (as a
user would, ``monge build ./wide.py``) whose drawing is ``w`` mm wide at 1:1, and a fake plate
whose labelled line leaves the drawing when it is enlarged. Each expected choice is checked
against the sheets themselves: built with ``--sheet S --orientation O``, every sheet before the
one chosen does not hold the drawing, the one chosen does.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path
from typing import Any

import pytest
from classic_support import run_build

from drafting.core.errors import UserError
from drafting.core.geometry import Point, Segment
from drafting.sheet import Scale, Sheet, TitleBlock, parse_scale
from drafting.sheet.plate import Plate
from drafting.tools.steps import Element, LineClass, Step
from plates.cli import main

#: a construction whose drawing is ``w`` mm wide and ``2 h`` deep at 1:1 (elevation over plan on
#: one ground line), on a sheet without a table column: the drawing alone decides the sheet
WIDE = """
from constructions.protocol import Construction, Layout
from drafting.tools.instruments import EXACT, Drafter
from constructions.params import Spec
from drafting.tools.steps import LineClass


def draft(values, frame, pencil=EXACT):
    d = Drafter(pencil)
    w, h = values["w"], values["h"]
    frame.draw(d, -w / 2, w / 2)
    a = frame.place(d, (2 * h / 3, -w / 2 + 10.0, h), "A")
    b = frame.place(d, (h, w / 2 - 10.0, h / 3), "B")
    d.ruler(a.plan, b.plan, LineClass.GIVEN)
    d.ruler(a.elev, b.elev, LineClass.GIVEN)
    d.step(1, "Given: the segment AB in plan and elevation.")
    return d.steps, {}


WIDE = Construction(
    name="wide",
    description="A segment AB whose drawing is w mm wide at 1:1",
    specs=(
        Spec("w", "float", 100.0, "width of the drawing at 1:1 (mm)"),
        Spec("h", "float", 30.0, "height of the elevation, depth of the plan at 1:1 (mm)"),
    ),
    draft=draft,
    layout=Layout(sheet="A3", table_w=0.0, tall=False),
)
"""


build = run_build  # monge build: (exit code, stdout, stderr)


@pytest.fixture
def wide(tmp_path: Path) -> str:
    path = tmp_path / "wide.py"
    path.write_text(WIDE, encoding="utf-8")
    return str(path)


def svg_sheet(path: Path) -> tuple[str, str, str, str]:
    """The built SVG's sheet, orientation, scale and the title block's Size field."""
    text = path.read_text(encoding="utf-8")
    root = re.search(r"<svg [^>]*>", text)
    assert root is not None
    attrs = dict(re.findall(r'(data-[a-z-]+)="([^"]*)"', root.group(0)))
    size = re.search(r'id="tb-size" class="tb-field" aria-label="Size: ([^"]*)"', text)
    assert size is not None, "the title block has no Size field"
    return attrs["data-sheet"], attrs["data-orientation"], attrs["data-scale"], size.group(1)


def holds(
    capsys: pytest.CaptureFixture[str], out: Path, argv: list[str], size: str, orientation: str
) -> bool:
    """Whether the plate built with ``--sheet size --orientation orientation`` (the ordinary
    build, without auto) comes out at 1:1 or larger (``--scale`` given: at all)."""
    code, _, err = build(capsys, *argv, "--sheet", size, "--orientation", orientation, "--out", str(out))
    if code != 0:
        assert "does not fit" in err, err
        return False
    name = Path(argv[0]).stem if argv[0].endswith(".py") else argv[0]
    scale = parse_scale(svg_sheet(out / f"{name}.svg")[2])
    assert scale is not None
    return scale.model_per_mm <= 1.0 + 1e-9 or "--scale" in argv


def check_choice(
    capsys: pytest.CaptureFixture[str],
    tmp_path: Path,
    argv: list[str],
    expect: tuple[str, str] | None,
    order: list[tuple[str, str]],
) -> str:
    """Build ``argv`` with ``--sheet auto``: it chose ``expect`` (``None``: whatever sheet it
    chose), the Size field says so, and by the ordinary builds every sheet of ``order`` before
    it does not hold the plate, it does. Returns the scale it came out at."""
    code, _, err = build(capsys, *argv, "--sheet", "auto", "--format", "svg", "--out", str(tmp_path / "auto"))
    assert code == 0, err
    name = Path(argv[0]).stem if argv[0].endswith(".py") else argv[0]
    sheet, orientation, scale, size_field = svg_sheet(tmp_path / "auto" / f"{name}.svg")
    expect = expect or (sheet, orientation)
    assert (sheet, orientation) == expect
    assert size_field == sheet
    assert err.strip() == err.strip().splitlines()[0]  # one line on stderr: what it chose
    assert err.startswith(f"monge: --sheet auto: {name} on {sheet} {orientation} at {scale}")
    plain = tmp_path / "plain"
    for size, o in order[: order.index(expect)]:
        assert not holds(capsys, plain, [*argv, "--format", "svg"], size, o), (size, o)
    assert holds(capsys, plain, [*argv, "--format", "svg"], *expect)
    return scale


ORDER_LANDSCAPE = [(s, o) for s in ("A4", "A3", "A2", "A1", "A0") for o in ("landscape", "portrait")]
ORDER_PORTRAIT = [(s, o) for s in ("A4", "A3", "A2", "A1", "A0") for o in ("portrait", "landscape")]


# -- the order of the sheets -------------------------------------------------------------------


def test_sheets_tried_smallest_first_the_plates_orientation_first() -> None:
    from plates.sheet_choice import auto_sheets

    def names(sheets: tuple[Sheet, ...]) -> list[tuple[str, str]]:
        return [(s.size, s.orientation) for s in sheets]

    assert names(auto_sheets("landscape")) == ORDER_LANDSCAPE
    assert names(auto_sheets("portrait")) == ORDER_PORTRAIT
    assert names(auto_sheets("landscape", only="portrait")) == [
        (s, "portrait") for s in ("A4", "A3", "A2", "A1", "A0")
    ]
    assert all(s.zones for s in auto_sheets("landscape", zones=True))


# -- the drawing decides ---------------------------------------------------------------------


@pytest.mark.parametrize(
    ("w", "expect"),
    [
        (100.0, ("A4", "landscape")),  # a small drawing: A4
        (300.0, ("A3", "landscape")),  # wider than A4 itself: A3, not A4
        (700.0, ("A1", "landscape")),  # wider than A2's drawing area
    ],
)
def test_the_smallest_sheet_that_holds_the_drawing_at_1_1(
    w: float, expect: tuple[str, str], wide: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scale = check_choice(capsys, tmp_path, [wide, "--param", f"w={w:g}"], expect, ORDER_LANDSCAPE)
    assert parse_scale(scale).model_per_mm <= 1.0  # type: ignore[union-attr]


def test_a_small_drawing_comes_out_enlarged_on_a4(
    wide: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """1:1 or larger: A4 is kept when the drawing is enlarged there (ISO 5455 2:1, 5:1)."""
    argv = [wide, "--param", "w=40", "--param", "h=10"]
    scale = check_choice(capsys, tmp_path, argv, ("A4", "landscape"), ORDER_LANDSCAPE)
    assert scale in ("2:1", "5:1")


def test_a_small_classic_plate_gets_a4_the_default_the_first_that_holds_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A short segment AB of true-length fits A4 beside its results table; the default one
    takes the first sheet that holds it (A3 today), which the ordinary builds confirm."""
    small = ["true-length", "--param", "A=2,4,3", "--param", "B=11,18,12"]
    assert check_choice(capsys, tmp_path / "small", small, ("A4", "landscape"), ORDER_LANDSCAPE)
    assert check_choice(capsys, tmp_path / "default", ["true-length"], None, ORDER_LANDSCAPE) == "1:1"


def test_the_image_net_needs_a3_portrait(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The 23 × 23 cm frame of the image net at 1:1 is wider than A4: its catalogue sheet, A3
    portrait (the plate's orientation first)."""
    scale = check_choice(capsys, tmp_path, ["abdel-messih-image-net"], ("A3", "portrait"), ORDER_PORTRAIT)
    assert scale == "1:1"


def test_the_map_net_at_its_full_scale(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The map net's 1:1 is its map cm at 10 mm, the terrain scale 1 : h/(n·c) (1:10000 for the
    defaults, on A1 as the README says); A2 draws it at 1:20000 only."""
    from plates.catalogue import plate
    from plates.sheet_choice import full_scale

    pdef = plate("abdel-messih-map-net")
    assert pdef.construction is not None
    assert full_scale(pdef, pdef.construction.defaults).text == "1:10000"
    code, _, err = build(
        capsys, "abdel-messih-map-net", "--sheet", "auto", "--format", "svg", "--out", str(tmp_path)
    )
    assert code == 0, err
    assert svg_sheet(tmp_path / "abdel-messih-map-net.svg")[:3] == ("A1", "landscape", "1:10000")
    assert "A2 landscape 1:20000" in err


# -- --scale, --orientation --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("w", "scale", "expect"),
    [
        (300.0, "1:2", ("A4", "landscape")),  # 150 mm wide at 1:2: A4
        (100.0, "2:1", ("A3", "landscape")),  # 200 × ~140 mm at 2:1: A3
        (100.0, "1:1", ("A4", "landscape")),
    ],
)
def test_with_a_scale_the_smallest_sheet_at_that_scale(
    w: float,
    scale: str,
    expect: tuple[str, str],
    wide: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = [wide, "--param", f"w={w:g}", "--scale", scale]
    assert check_choice(capsys, tmp_path, argv, expect, ORDER_LANDSCAPE) == scale


def test_with_an_orientation_only_that_one(
    wide: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = [wide, "--param", "w=300", "--orientation", "portrait"]
    check_choice(capsys, tmp_path, argv, ("A2", "portrait"), [(s, "portrait") for s in ("A4", "A3", "A2")])


# -- when no sheet holds it --------------------------------------------------------------------


def test_no_sheet_holds_it_at_1_1_a_user_error_naming_the_fix(
    wide: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out_dir = tmp_path / "out"
    code, out, err = build(capsys, wide, "--param", "w=2000", "--sheet", "auto", "--out", str(out_dir))
    assert code == 2 and out == ""
    assert len(err.splitlines()) == 1
    assert err.startswith("monge: --sheet auto: no ISO sheet up to A0 holds wide at 1:1 or larger;")
    # the best it found and how to draw it: the smallest sheet at that scale
    m = re.search(r"the best is (A0 \w+) (1:\d+): give --sheet auto --scale (1:\d+) ", err)
    assert m is not None, err
    assert m.group(2) == m.group(3) == "1:2"
    assert not out_dir.exists()  # nothing written
    code, _, err = build(
        capsys,
        wide,
        "--param",
        "w=2000",
        "--sheet",
        "auto",
        "--scale",
        "1:2",
        "--format",
        "svg",
        "--out",
        str(tmp_path),
    )
    assert code == 0, err
    assert svg_sheet(tmp_path / "wide.svg")[2] == "1:2"


def test_no_sheet_holds_it_at_the_scale_given(
    wide: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = build(
        capsys, wide, "--param", "w=300", "--sheet", "auto", "--scale", "5:1", "--out", str(tmp_path)
    )
    assert code == 2
    assert len(err.splitlines()) == 1
    assert err.startswith("monge: --sheet auto --scale 5:1: no ISO sheet up to A0 holds wide at 5:1; on A0 ")
    assert "use --scale 2:1 or smaller" in err  # the kernel's fit message, in the CLI's words


def test_figures_have_no_sheet(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = build(capsys, "hashish-shebl-fig1", "--sheet", "auto", "--out", str(tmp_path))
    assert code == 2
    assert err == (
        "monge: --sheet auto: hashish-shebl-fig1 is a figure, built without a sheet; leave --sheet out "
        "(--width 120mm sizes it) or name a sheet, e.g. --sheet A4\n"
    )


def test_a_bad_sheet_names_auto(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = build(capsys, "demo", "--sheet", "A5", "--out", str(tmp_path))
    assert code == 2
    assert err == (
        "monge: --sheet 'A5': allowed sizes are A0, A1, A2, A3, A4, or auto (the smallest that holds "
        "the plate at 1:1)\n"
    )


def test_help_documents_auto(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["build", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert (
        "--sheet SHEET ISO sheet A4–A0, or auto: the smallest that holds the plate at 1:1 or larger" in text
    )


# -- the series, the report, --all -------------------------------------------------------------


def test_one_sheet_for_the_step_series(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = build(
        capsys, "demo", "--sheet", "auto", "--steps", "--format", "svg", "--out", str(tmp_path)
    )
    assert code == 0, err
    full = svg_sheet(tmp_path / "demo.svg")
    steps = sorted(tmp_path.glob("demo-step-*.svg"))
    assert len(steps) >= 3
    assert {svg_sheet(p) for p in steps} == {full}
    assert (tmp_path / "demo-protocol.txt").is_file()
    # the same files as the plain build on the sheet it chose
    plain = tmp_path / "plain"
    argv = [
        "demo",
        "--sheet",
        full[0],
        "--orientation",
        full[1],
        "--steps",
        "--format",
        "svg",
        "--out",
        str(plain),
    ]
    assert build(capsys, *argv)[0] == 0
    for p in [tmp_path / "demo.svg", *steps]:
        assert p.read_bytes() == (plain / p.name).read_bytes(), p.name


def test_the_report_names_the_sheet_chosen_and_the_sheets_tried(
    wide: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = [wide, "--param", "w=300", "--format", "svg", "--report"]
    assert build(capsys, *argv, "--sheet", "auto", "--out", str(tmp_path))[0] == 0
    data = json.loads((tmp_path / "wide-report.json").read_text(encoding="utf-8"))
    sheet = data["sheet"]
    assert (sheet["size"], sheet["orientation"], sheet["wanted"]) == ("A3", "landscape", "at least 1:1")
    tried = sheet["tried"]
    assert [t["sheet"] for t in tried] == ["A4 landscape", "A4 portrait", "A3 landscape"]
    assert [t["holds"] for t in tried] == [False, False, True]
    assert tried[-1]["scale"] == data["scale"] == "1:1"
    assert all(parse_scale(t["scale"]).model_per_mm > 1 for t in tried[:-1])  # type: ignore[union-attr]
    # without --sheet auto the report is what it was: no sheet key
    assert build(capsys, *argv, "--sheet", "A3", "--out", str(tmp_path / "plain"))[0] == 0
    assert "sheet" not in json.loads((tmp_path / "plain" / "wide-report.json").read_text(encoding="utf-8"))


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_all_each_plate_its_sheet_figures_without(jobs: str, capsys: pytest.CaptureFixture[str]) -> None:
    """With ``--all`` (in one process or two) each plate gets the sheet it gets alone, the
    progress line names it, and a figure is built without a sheet."""
    from plates.build import Common, build_all, build_one, plate_def
    from plates.cli import build_parser, build_spec

    names = ("demo", "hashish-shebl-fig2", "true-length")
    defs = [plate_def(n) for n in names]
    common = Common(None, ("svg",), 150, Path("out"), None)
    args = build_spec(build_parser().parse_args(["build", "--all", "--sheet", "auto", "--jobs", jobs]))
    files = build_all(defs, args, common)
    err = capsys.readouterr().err
    for name in ("demo", "true-length"):
        alone, note = build_one(
            plate_def(name), build_spec(build_parser().parse_args(["build", name, "--sheet", "auto"])), common
        )
        assert files[Path(f"out/{name}.svg")] == alone[Path(f"out/{name}.svg")]
        sheet = re.search(r'data-sheet="(A\d)" data-orientation="(\w+)"', str(alone[Path(f"out/{name}.svg")]))
        assert sheet is not None and note.startswith(f"{sheet.group(1)} {sheet.group(2)} at ")
        assert f"] {name} (" in err and f"s): on {note}\n" in err, err
    assert "data-sheet" not in str(files[Path("out/hashish-shebl-fig2.svg")])
    assert re.search(r"\] hashish-shebl-fig2 \(\d+\.\d\d s\)\n", err), err


def test_all_says_the_figures_are_built_without_a_sheet(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Through the command, on a catalogue of two figures: one note for the figures."""
    from plates import build as build_module
    from plates.catalogue import Catalogue

    two = {n: build_module.PLATES[n] for n in ("hashish-shebl-fig2", "abdel-messih-fig1")}
    catalogue = Catalogue(two, generic={})
    monkeypatch.setattr(build_module, "PLATES", catalogue)
    code, _, err = build(capsys, "--all", "--sheet", "auto", "--format", "svg", "--out", str(tmp_path))
    assert code == 0, err
    assert err.splitlines()[0] == (
        "monge: note: --sheet auto: the 2 figures (hashish-shebl-fig2 …) have no sheet and are built "
        "without one (--sheet A4 puts them on a sheet)"
    )


# -- the choice, in memory: a labelled line outside the drawing ----------------------------------

#: where the fake plate's labelled line "far" starts: this many model mm right of the drawing
#: area's left edge (at 2:1, 400 mm: beyond A3's area, 380 mm wide; at 1:1 on it)
FAKE_LINE = 200.0


def fake_build(values: dict[str, Any], sheet: Sheet, scale: Scale | None, title: TitleBlock) -> Plate:
    """A plate whose auto scale is 1:2 on A4 and 2:1 on the larger sheets, with a labelled
    line "far" :data:`FAKE_LINE` model mm right of the area's edge and a labelled point "N"."""
    from drafting.sheet import drawing_area

    area = drawing_area(sheet)
    if scale is None:
        scale = Scale(2.0, "1:2") if sheet.size == "A4" else Scale(0.5, "2:1")
    x0 = area.x + scale.to_sheet(FAKE_LINE)
    line = Segment(Point(x0, area.y + 20.0), Point(x0 + scale.to_sheet(40.0), area.y + 20.0))
    far = Element(line, LineClass.GIVEN, 1, "1-0", "far")
    near = Element(Point(area.x + 20.0, area.y + 20.0), LineClass.GIVEN, 1, "1-1", "N")
    return Plate(
        sheet=sheet, title_block=title, scale=scale, steps=(Step(1, "fake", (far, near)),), name="fake"
    )


def fake_def() -> Any:
    from plates.catalogue import PlateDef

    return PlateDef("fake", "a fake plate", None, f"{__name__}:fake_build", sheet="A3")


def options(scale: Scale | None = None) -> Any:
    from plates.options import Options

    return Options(Sheet("A3"), scale, ("svg",), 150, Path("out"), False, auto=True)


def test_an_enlarged_plate_with_a_line_outside_is_tried_at_1_1_first() -> None:
    """On A3 the fake plate comes out at 2:1 with "far" off the drawing: the scale is lowered
    to 1:1 on A3 before the next sheet is tried (and A4, at 1:2, is too small)."""
    from plates.sheet_choice import choose_sheet

    assert sys.modules[__name__].fake_build is fake_build  # the builder the PlateDef names
    choice = choose_sheet(fake_def(), {}, options(), None)
    assert (choice.sheet.size, choice.sheet.orientation, choice.plate.scale.text) == (
        "A3",
        "landscape",
        "1:1",
    )
    assert [t.short() for t in choice.tried] == [
        "A4 landscape 1:2",
        "A4 portrait 1:2",
        "A3 landscape 2:1 with far outside",
        "A3 landscape 1:1",
    ]
    assert (
        choice.note()
        == "A3 landscape at 1:1 (A4 landscape 1:2, A4 portrait 1:2, A3 landscape 2:1 with far outside)"
    )


def test_at_a_forced_scale_a_line_outside_moves_on_to_a_larger_sheet() -> None:
    from plates.sheet_choice import choose_sheet

    choice = choose_sheet(fake_def(), {}, options(scale=Scale(0.5, "2:1")), None)
    assert [t.short() for t in choice.tried][-2:] == ["A3 portrait 2:1 with far outside", "A2 landscape 2:1"]
    assert choice.sheet.size == "A2"


def test_a_line_dropped_at_the_drawings_edge_is_outside() -> None:
    """A ``fit_points`` layout drops a labelled line wholly outside the drawing: a label drafted
    on the trial frame that the plate lacks is outside (no legibility report needed)."""
    from plates.sheet_choice import _outside

    p = fake_build({}, Sheet("A3"), Scale(1.0, "1:1"), TitleBlock(title="t", construction="fake"))
    assert _outside(p, None) == ()
    assert _outside(p, frozenset({"far", "N"})) == ()
    assert _outside(p, frozenset({"far", "N", "h_ρ"})) == ("h_ρ",)


def test_the_papers_plate_drafted_once_for_its_labels() -> None:
    """Hashish & Shebl's layout cuts its lines at the drawing's edge: its labels are drafted
    once on the trial frame, and the paper's example, drawn whole, has none outside. The other
    plates keep every element: nothing drafted for them."""
    from plates.catalogue import plate
    from plates.options import Options, make_plate
    from plates.sheet_choice import _drafted, _outside

    hs = plate("hashish-shebl")
    assert hs.construction is not None
    values = hs.construction.defaults
    drafted, probe = _drafted(hs, values)
    assert drafted is not None and {"h_ρ", "v_ρ", "P₁″", "(B)"} <= drafted
    assert probe is not None
    p = make_plate(hs, values, Options(Sheet("A3"), None, ("svg",), 150, Path("o"), False))
    assert _outside(p, drafted) == ()
    assert _outside(p, drafted | {"a line not drawn"}) == ("a line not drawn",)
    generic = plate("true-length")
    assert generic.construction is not None
    assert _drafted(generic, generic.construction.defaults) == (None, None)


#: Hashish & Shebl configurations: the paper's, a tall one (O high), the issue's two
HS_CASES = [
    [],
    ["Z0=80"],
    ["nu=35", "phi=70"],
    ["nu=50", "phi=45", "P=-25,40,10", "Z0=30", "xy=12,4"],
]


@pytest.mark.parametrize("given", HS_CASES, ids=lambda g: ",".join(g) or "paper")
def test_the_probe_of_the_papers_plate_is_its_build(given: list[str]) -> None:
    """The sheets are tried on the plate's layout alone (no notes, no step numbers): on every
    sheet it gives the scale and the labelled lines outside of the plate built there, or the
    same refusal (auto and a forced 2:1)."""
    from constructions.params import parse_assignments, resolve
    from plates.catalogue import plate
    from plates.options import Options, make_plate
    from plates.sheet_choice import _drafted, _outside, auto_sheets

    pdef = plate("hashish-shebl")
    assert pdef.construction is not None
    values = resolve(pdef.construction.specs, parse_assignments(given), None, construction=pdef.name)
    drafted, probe = _drafted(pdef, values)
    assert probe is not None
    for scale in (None, Scale(0.5, "2:1")):
        for sheet in auto_sheets("landscape"):
            opts = Options(sheet, scale, ("svg",), 150, Path("o"), False)
            try:
                p = make_plate(pdef, values, opts)
            except UserError as exc:
                with pytest.raises(UserError) as probed:
                    probe(sheet, scale)
                assert str(probed.value) == str(exc)
                continue
            came, outside = probe(sheet, scale)
            assert (came.text, outside) == (p.scale.text, _outside(p, drafted)), (sheet, scale)


def test_the_papers_plate_is_built_on_the_sheet_chosen_only(monkeypatch: pytest.MonkeyPatch) -> None:
    """A tall configuration that needs A3: the sheets before it are probed, the plate is built
    once, and it is the plate the ordinary build makes on that sheet."""
    from constructions.params import parse_assignments, resolve
    from plates import options as build_module
    from plates import sheet_choice
    from plates.catalogue import plate

    pdef = plate("hashish-shebl")
    assert pdef.construction is not None
    values = resolve(pdef.construction.specs, parse_assignments(["Z0=80"]), None, construction=pdef.name)
    built: list[Sheet] = []
    make_plate = build_module.make_plate

    def counting(pdef: Any, values: Any, opts: Any) -> Plate:
        built.append(opts.sheet)
        return make_plate(pdef, values, opts)

    monkeypatch.setattr(sheet_choice, "make_plate", counting)
    choice = sheet_choice.choose_sheet(pdef, values, options(), None)
    assert len(choice.tried) > 1 and not any(t.holds for t in choice.tried[:-1])
    assert built == [choice.sheet]
    opts = build_module.Options(choice.sheet, None, ("svg",), 150, Path("o"), False)
    assert choice.plate == make_plate(pdef, values, opts)


def test_outside_is_the_legibility_reports() -> None:
    """The sheets tried are not laid out: their ``outside`` is the legibility report's of the
    plate laid out with its labels (here: the fake's "far" off A3 at 2:1, none at 1:1; the
    paper's plate)."""
    from drafting.render.scene import layout_plate
    from drafting.sheet.legibility import report
    from plates.catalogue import plate
    from plates.options import Options, make_plate
    from plates.sheet_choice import _outside

    block = TitleBlock(title="t", construction="fake")
    off = fake_build({}, Sheet("A3"), None, block)
    on = fake_build({}, Sheet("A3"), Scale(1.0, "1:1"), block)
    assert _outside(off, None) == report(off, layout_plate(off)).outside == ("far",)
    assert _outside(on, None) == report(on, layout_plate(on)).outside == ()
    pdef = plate("hashish-shebl")
    assert pdef.construction is not None
    hs = make_plate(
        pdef, pdef.construction.defaults, Options(Sheet("A4"), None, ("svg",), 150, Path("o"), False)
    )
    assert _outside(hs, None) == report(hs, layout_plate(hs)).outside


def test_a_plate_that_fits_no_sheet_is_a_user_error() -> None:
    from plates.sheet_choice import choose_sheet

    message = (
        "--sheet auto --scale 10:1: no ISO sheet up to A0 in portrait holds fake at 10:1; on A0 portrait: "
        "far outside the drawing; give a smaller --scale or leave --scale out"
    )
    with pytest.raises(UserError, match=re.escape(message)):  # 2000 mm: beyond A0
        choose_sheet(fake_def(), {}, options(scale=Scale(0.1, "10:1")), "portrait")


def test_the_catalogues_auto_hooks_name_functions() -> None:
    """The ``--sheet auto`` hooks are declared in the catalogue (not recognised by builder
    name): each names a function, and the two plates that need one have it."""
    from plates.catalogue import PLATES, hook

    hooks = {(p.name, spec) for p in PLATES.values() for spec in (p.full_scale, p.probe) if spec}
    assert {name for name, _ in hooks} == {"hashish-shebl", "abdel-messih-map-net"}
    assert all(callable(hook(spec)) for _, spec in hooks)
