"""Every construction of the registry with a drawing, an analytic solution and a sampler, held
to the same rules: graphical = analytic at the defaults (at 1:1) and on sampled configurations,
every sampled configuration drawn at 1:1 on its sheet, a checkable protocol log, readings taken
with the instruments, a plate whose step series and labels are there, ``monge check`` and
``monge protocol`` at the defaults, and each named degenerate case one line and exit 2.

What differs between the constructions is data (:data:`CASES`); a new construction (shipped,
installed or one of the course's new chapters) is held to the common rules by being in the
registry. The tests of what is particular to one construction (its analytic solution on
hand-checkable cases, its visibility, its special positions) stay in ``test_classic_NAME.py``.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest
from classic_support import run_cli, unchecked_operations
from hypothesis import given, settings
from hypothesis import strategies as st

from constructions.protocol import Construction, flat
from constructions.registry import all_constructions
from drafting.core.record import field, record
from drafting.sheet import parse_scale
from drafting.tools.steps import readings


@record
class Case:
    """What is known of one construction's plate: labels its SVG holds, how many steps,
    fragments of its protocol text, the instrument of each reading (``{}``: not listed), and
    degenerate parameters with words of their one-line error."""

    labels: frozenset[str] = frozenset()
    steps: int = 0
    protocol: tuple[str, ...] = ()
    instruments: dict[str, str] = field(default_factory=dict)
    degenerate: tuple[tuple[tuple[str, ...], str], ...] = ()


CASES: dict[str, Case] = {
    "cone-section": Case(
        labels=frozenset({"(A)", "(B)", "(C)", "(D)", "(O)", "O′", "O″"}),
        steps=6,
        protocol=("1. Given", "read: a = ", "(with the protractor)"),
        degenerate=(
            (("S=60,0,100", "r=50", "M=50", "H=10,50", "V=0,100"), "apex"),
            (("S=60,0,100", "r=50", "M=50", "H=10,50", "V=0,50"), "below the base"),
            (("S=60,0,100", "r=50", "M=60", "H=10,60", "V=70,30"), "misses the cone"),
            (("V=85,60",), "vertical"),
            (("V=0,0",), "ground line"),
            (("H=0,10",), "ground line"),
            (("S=30,40,85",), "in front of the vertical plane"),
            (("S=45,40,-5",), "above the base plane"),
            (("levels=1",), "2 … 16"),
        ),
    ),
    "cylinders-intersection": Case(
        labels=frozenset({"P₁′", "P₁″", "P₁‴", "P₃″", "E‴"}),
        steps=5,
        protocol=("1. Given", "read: X_P1 = "),
        degenerate=(
            (("O2=90,36",), "do not meet"),
            (("O2=84,36", "planes=50"), "touch in a point"),
            (("O2=46,70",), "between its base and its top"),
            (("Y2=20,80",), "run through the vertical one"),
            (("planes=36,65",), "misses or touches the horizontal cylinder"),
            (("planes=1,2,3,4,5,6,7",), "1 … 6 depths"),
            (("divisions=10",), "multiple of 4"),
            (("O1=20,40",), "in front of the vertical plane"),
        ),
    ),
    "dihedral-angle": Case(
        labels=frozenset({"A₂ = B₂", "C₂", "D₂", "A′", "D″", "H|1", "1|2", "A₁", "B₁", "C₁", "D₁"}),
        steps=4,
        protocol=("1. Given: the faces ABC and ABD", "read: angle = 126.9659° (with the protractor)"),
        instruments={"angle": "protractor"},
        degenerate=(
            (("B=15,-45,10",), "coincides with A"),
            (("C=25,-5,20",), "the face ABC is no triangle"),
            (("D=35,35,30",), "the face ABD is no triangle"),
            (("D=35,-32.5,12.5",), "lies in the plane ABC"),
        ),
    ),
    "line-traces": Case(
        degenerate=(
            (("A=10,20,30", "B=10,20,30"), "coincides with A"),
            (("A=10,20,30", "B=40,60,30"), "parallel to H"),
            (("A=10,20,30", "B=10,60,50"), "parallel to V"),
            (("A=10,20,30", "B=40,20,50"), "profile line"),
        ),
    ),
    "piercing-point": Case(
        protocol=("read: X_I", "projecting plane"),
        degenerate=(
            (("C=100,100,105",), "collinear"),
            (("A=10,50,10", "B=40,50,30", "C=20,50,60"), "profile plane"),
            (("E=55,25,20",), "coincides with D"),
            (("D=10,40,10", "E=40,40,50"), "profile line"),
            (("E=100,70,65",), "parallel to the plane ABC"),
        ),
    ),
    "plane-intersection": Case(
        protocol=("read: X_M", "read: Z_N"),
        degenerate=(
            (("C=100,100,105",), "collinear"),
            (("D=10,10,25", "E=55,55,70", "F=20,105,30"), "parallel"),
            (("D=50,15,50", "E=5,15,10"), "profile line"),
            (("D=50,15,90", "E=5,60,90", "F=45,100,95"), "do not cross"),
        ),
    ),
    "point-line-distance": Case(
        labels=frozenset({"F′", "F″", "P′", "P″", "1′", "2″"}),
        steps=4,
        protocol=(
            "1. Given: the line AB",
            "read: distance = 59.4828 (with the scale)",  # the analytic |PF| of the defaults
            "4. PF, the perpendicular",
        ),
        degenerate=(
            (("A=10,20,30", "B=10,20,30"), "coincides with A"),
            (("A=10,20,30", "B=10,20,60"), "AB is vertical"),
            (("A=10,20,30", "B=40,20,30"), "perpendicular to the vertical plane"),
            (("A=10,20,30", "B=40,20,60"), "profile line"),
            (("A=10,20,30", "B=30,40,50", "P=20,30,40"), "lies on the line AB"),
        ),
    ),
    "point-plane-distance": Case(
        labels=frozenset({"F′", "F″", "P′", "P″", "1′", "2″"}),
        steps=5,
        protocol=("1. Given: the plane", "read: distance = 39.1115 (with the scale)", "5. PF drawn"),
        degenerate=(
            (("A=0,0,0", "B=10,10,10", "C=20,20,20"), "lie on one line"),
            (("P=55,-55,30",), "lies in the plane ABC"),
            (("A=10,0,20", "B=30,20,20", "C=5,40,20"), "is horizontal"),
            (("A=10,0,20", "B=10,20,5", "C=10,40,30"), "is frontal"),
            (("A=10,0,20", "B=30,0,5", "C=5,0,30"), "profile plane"),
        ),
    ),
    "shadow": Case(
        labels=frozenset({"Aₛ″", "Bₛ′", "5ₛ″", "6ₛ′", "7ₛ′", "8ₛ′", "K"}),
        steps=6,
        protocol=(
            "1. Given: the segment AB",
            "read: Y_A_s = 25.0000 (with the scale)",
            "shadow of AB broken at the ground line in K",
        ),
    ),
    "skew-lines": Case(
        labels=frozenset({"M′", "M″", "N′", "N″", "N₂", "A₂ = B₂", "H|1", "1|2", "M₁", "N₁"}),
        steps=6,
        protocol=(
            "1. Given: the skew lines AB and CD",
            "read: distance = 22.4333 (with the scale)",
            "fold line H|1",
        ),
        degenerate=(
            (("B=20,-50,30",), "coincides with A"),
            (("D=55,-35,35",), "coincides with C"),
            (("C=30,-50,30", "D=35,40,50"), "are parallel"),
            (("C=22.5,-5,40", "D=40,0,0"), "intersect"),
        ),
    ),
    "sphere-section": Case(
        labels=frozenset({"(K)", "(A)", "(B)", "(C)", "(D)", "K′", "K″"}),
        steps=6,
        protocol=("1. Given", "read: radius = "),
        instruments={"radius": "scale"},
        degenerate=(
            (("M=200", "H=10,200", "V=0,200"), "misses the sphere"),
            (("O=30,40,45",), "in front of the vertical plane"),
            (("O=45,40,30",), "above the horizontal plane"),
            (("V=76,52",), "vertical"),
            (("H=0,70",), "ground line"),
            (("levels=40",), "2 … 16"),
        ),
    ),
    "true-length": Case(
        labels=frozenset({"A′", "A″", "B′", "B″", "(B)′", "(B)″", "A₁", "B₁", "[AB]", "[A₁B₁]", "V/1"}),
        steps=5,
        protocol=("1. The segment AB", "read: alpha_deg", "with the protractor"),
        instruments={
            "length_revolution": "scale",
            "length_aux": "scale",
            "alpha_deg": "protractor",
            "beta_deg": "protractor",
        },
        degenerate=(
            (("A=10,20,30", "B=10,20,30"), "coincides with A"),
            (("A=10,20,30", "B=50,20,30"), "perpendicular to V"),
            (("B=1,2",), "3 comma-separated numbers"),
        ),
    ),
    "true-shape": Case(
        protocol=("read: h_c", "read: A_deg"),
        instruments={
            "a": "scale",
            "b": "scale",
            "c": "scale",
            "A_deg": "protractor",
            "B_deg": "protractor",
            "C_deg": "protractor",
            "h_c": "scale",
        },
        degenerate=(
            (("C=95,120,95",), "collinear"),
            (("A=10,50,10", "B=40,50,30", "C=20,50,60"), "profile plane"),
            (("C=1,2",), "3 comma-separated numbers"),
        ),
    ),
}

#: the papers' constructions draw on their own plates and frames (their own tests)
PAPERS = {"hashish-shebl", "hashish-shebl-transform", "abdel-messih", "abdel-messih-transfer", "demo"}


def _drawn_and_solved() -> list[str]:
    return sorted(
        name
        for name, c in all_constructions().items()
        if c.draft is not None and c.solve is not None and c.sample is not None and name not in PAPERS
    )


NAMES = _drawn_and_solved()


def construction(name: str) -> Construction:
    return all_constructions()[name]


def agree(c: Construction, values: dict[str, object]) -> None:
    """The readings on the plate's frame against the analytic solution, to 1e-9."""
    __tracebackhide__ = True
    placed = c.place(values)
    got = flat(placed.result)  # type: ignore[arg-type]
    want = flat(c.solve(values))  # type: ignore[misc]
    # the results this configuration has (a cone's section has axes or a parameter, not both)
    keys = [r.key for r in c.results if r.key in want] or list(want)
    assert keys and set(keys) <= set(got), f"{c.name}: results {sorted(set(keys) - set(got))} not read"
    for k in keys:
        assert got[k] == pytest.approx(want[k], abs=1e-9), f"{c.name}: {k}"


def test_the_registry_holds_the_classics() -> None:
    assert set(CASES) <= set(NAMES), sorted(set(CASES) - set(NAMES))


@pytest.mark.parametrize("name", NAMES)
def test_graphical_equals_analytic_at_the_defaults_at_1_to_1(name: str) -> None:
    c = construction(name)
    assert c.place(c.defaults).scale.text == "1:1"
    agree(c, c.defaults)


#: the constructions whose drawing is dearest (their sampled runs took 10-60 s at 60 examples):
#: fewer examples, the same rule
FEWER_EXAMPLES = {"development-cylinder": 20, "development-cone": 25, "cone-cylinder-intersection": 25}


@pytest.mark.parametrize("name", NAMES)
def test_graphical_equals_analytic_on_sampled_configurations(name: str) -> None:
    c = construction(name)

    @settings(max_examples=FEWER_EXAMPLES.get(name, 60), deadline=None)
    @given(seed=st.integers(0, 2**32 - 1))
    def check(seed: int) -> None:
        values = c.sample(random.Random(seed))  # type: ignore[misc]
        c.validate(values)
        agree(c, values)

    check()


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("seed", range(4))
def test_sampled_configurations_draw_at_1_to_1(name: str, seed: int) -> None:
    c = construction(name)
    values = c.sample(random.Random(seed))  # type: ignore[misc]
    assert c.place(values, scale=parse_scale("1:1")).scale.model_per_mm == 1.0  # else a UserError


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("seed", [None, 0, 1, 2])
def test_the_protocol_log_is_checkable(name: str, seed: int | None) -> None:
    """Every element is made by an instrument from logged inputs: none handed over
    (``unlogged``), no length or angle a bare number; at the defaults and at sampled values."""
    c = construction(name)
    values = c.defaults if seed is None else c.sample(random.Random(seed))  # type: ignore[misc]
    steps, _ = c.run(values, c.frame(values))
    assert not unchecked_operations(steps)


@pytest.mark.parametrize("name", NAMES)
def test_the_results_are_readings_with_the_instruments(name: str) -> None:
    c = construction(name)
    steps, _ = c.run(c.defaults, c.frame(c.defaults))
    taken = {r.name: r.instrument for r in readings(steps).values()}
    assert taken and set(taken.values()) <= {"scale", "protractor"}
    want = CASES[name].instruments if name in CASES else {}
    assert {k: taken[k] for k in want} == want


@pytest.mark.parametrize("name", NAMES)
def test_check_and_protocol_at_the_defaults(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run_cli(capsys, "check", name)
    assert code == 0, err
    assert out.startswith(f"{name} at 1:1")
    c = construction(name)
    want = flat(c.solve(c.defaults))  # type: ignore[misc]
    for k in [r.key for r in c.results if r.key in want]:
        assert k in out
    code, out, err = run_cli(capsys, "protocol", name)
    assert code == 0, err
    assert out.startswith("1. ")
    for words in CASES[name].protocol if name in CASES else ():
        assert words in out, words


@pytest.mark.parametrize("name", NAMES)
def test_the_plate_and_its_step_series(name: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    import xml.etree.ElementTree as ET

    code, _, err = run_cli(capsys, "build", name, "--format", "svg", "--steps", "--out", str(tmp_path))
    assert code == 0, err
    root = ET.parse(tmp_path / f"{name}.svg").getroot()
    labels = {el.get("data-label") for el in root.iter() if el.get("data-label")}
    case = CASES.get(name, Case())
    assert case.labels <= labels, sorted(case.labels - labels)
    n = len(
        construction(name).run(
            construction(name).defaults, construction(name).frame({**construction(name).defaults})
        )[0]
    )
    assert len(list(tmp_path.glob(f"{name}-step-*.svg"))) == n
    assert not case.steps or n == case.steps


DEGENERATE = [(name, params, words) for name, case in CASES.items() for params, words in case.degenerate]


@pytest.mark.parametrize(("name", "params", "words"), DEGENERATE, ids=[f"{n}-{w}" for n, _, w in DEGENERATE])
def test_degenerate_cases_exit_2_with_one_line(
    name: str, params: tuple[str, ...], words: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run_cli(capsys, "solve", name, *[x for p in params for x in ("--param", p)])
    assert code == 2 and out == ""
    assert words in err and err.count("\n") == 1, err
