"""Issue 24's goals, measured from the SVG a reader gets (tests/leader_support.py, the same
reading as the reviewer's plate-lint) and from the layout's own report for the line work that
crosses a label: no two labels (or a label and a step number) closer than 1 mm, no label crossed
by line work other than its own, no two leaders crossing, no leader through another label or
step number; leaders short: mean ≤ 8 mm, longest ≤ 25 mm.

On the paper's Hashish & Shebl example at A3, A4 landscape and A4 portrait, on every plate of
the catalogue (``monge list``: new chapters and figures included) and on hypothesis-drawn valid
Hashish & Shebl configurations at A3 and A4. Where a plate does not meet the length goal yet, it
is named below with what was measured and why (``xfail``, strict: the test fails the day it
passes, so that the list is kept true), never left out.
"""

from __future__ import annotations

import functools
import random
from collections.abc import Callable
from typing import Any

import pytest
from leader_support import svg_measures

from drafting.render.scene import layout_plate
from drafting.sheet.legibility import LONGEST_LEADER, MEAN_LEADER, LeaderStats, report
from plates import api
from plates.catalogue import PLATES

#: the paper's example on the three sheets of issue 24, then every plate of the catalogue
CASES: list[tuple[str, dict[str, Any]]] = [
    ("hashish-shebl", {}),
    ("hashish-shebl", {"sheet": "A4", "orientation": "landscape"}),
    ("hashish-shebl", {"sheet": "A4", "orientation": "portrait"}),
    *((name, {}) for name in sorted(PLATES) if name != "hashish-shebl"),
]


def _id(case: tuple[str, dict[str, Any]]) -> str:
    name, kw = case
    return "-".join([name, *(str(v) for v in kw.values())]) if kw else name


#: plates whose leaders are not short yet (mean mm, longest mm as measured), and why: a label
#: whose nearest place clear of line work and of the other labels lies far from its point, in a
#: knot of line work that no detail view takes
KNOWN_LONG: dict[str, str] = {
    "hashish-shebl": "mean 8.6, longest 18.5 mm: P₁″ (18.5) and [A] (12) in the elevation's knot",
    "hashish-shebl-A4-landscape": "mean 12.6, longest 28.5 mm: [A], [P₁] in the plan's knot round P₁′",
    "hashish-shebl-A4-portrait": "mean 10.2, longest 21.4 mm: D″ in detail A (2:1), (A), P₁″",
    "abdel-messih-map-net": "mean 12 mm: its one leader, the circle 2's, between the rays of the net",
    "abdel-messih-transfer": "mean 10.9, longest 17 mm: step 2 and Γ's leaders at 1:2",
    "cone-cylinder-intersection": "mean 15.1, longest 33.5 mm: O₁″ among the recall lines, 6a′, 6b′ in the plan's contours",
    "cone-section": "mean 9.4 mm: O″ (16.5) among the cone's generators, D′ (12)",
    "cylinders-intersection": "mean 8.5 mm: E‴ (18.5) in the profile view's lines",
    "development-cone": "mean 8.3 mm: step 3 (12.5) and O′ (10.5) among the plan's twelve generators",
    "prism-pyramid-intersection": "mean 9.4 mm: step 4 (19) and 3′ (15) among the pyramid's edges in the plan",
    "shadow": "mean 17.5, longest 26.5 mm: (5ₛ)′ among the shadow's rays (two leaders only)",
}


def _measure(name: str, kw: dict[str, Any], values: dict[str, Any] | None = None) -> tuple[LeaderStats, Any]:
    """The SVG's measures and the layout's report (``None`` for a figure: its labels are laid
    out by drafting.render.figure and held clear of its line work by tests/test_figures_legibility.py)."""
    hp = api.make(name, **kw, **(values or {}))
    st = svg_measures(hp.svg())
    rep = report(hp.plate, layout_plate(hp.plate)) if hp.plate.figure is None else None
    return st, rep


def _clear(st: LeaderStats, rep: Any) -> None:
    assert st.contacts == 0, "contacts"
    if rep is not None:
        assert not rep.contacts, ("contacts", rep.contacts)
        assert not rep.crossings, ("labels crossed by line work", rep.crossings)
    assert not st.crossing_pairs, ("leaders crossing", st.crossing_pairs)
    assert not st.through, ("leaders through a label or step number", st.through)


@pytest.mark.parametrize("case", CASES, ids=_id)
def test_labels_and_leaders_keep_clear(case: tuple[str, dict[str, Any]]) -> None:
    st, rep = _measure(*case)
    _clear(st, rep)


@pytest.mark.parametrize(
    "case",
    [
        pytest.param(c, marks=pytest.mark.xfail(reason=KNOWN_LONG[_id(c)], strict=True))
        if _id(c) in KNOWN_LONG
        else c
        for c in CASES
    ],
    ids=_id,
)
def test_leaders_are_short(case: tuple[str, dict[str, Any]]) -> None:
    st, _ = _measure(*case)
    lengths = sorted(zip(st.lengths, (n for n, _ in st.leaders), strict=True), reverse=True)
    assert st.mean <= MEAN_LEADER + 1e-9, (round(st.mean, 2), lengths[:4])
    assert st.longest <= LONGEST_LEADER + 1e-9, (round(st.longest, 2), lengths[:4])


def test_the_measures_see_a_long_leader_and_a_crossing() -> None:
    """The measures can fail: two crossing leaders of 30 mm are seen as such."""
    from drafting.sheet.legibility import leader_measures

    labels = [
        ("a", (40.0, 0.0, 44.0, 4.0), (0.0, 0.0, 30.0, 30.0)),
        ("b", (80.0, 0.0, 84.0, 4.0), (30.0, 0.0, 0.0, 30.0)),
    ]
    st = leader_measures(labels, [])
    assert st.crossing_pairs and st.longest > LONGEST_LEADER and st.mean > MEAN_LEADER


SHEETS = [("A3", "landscape"), ("A4", "landscape"), ("A4", "portrait")]


@pytest.mark.parametrize(("sheet", "orientation"), SHEETS)
def test_random_hs_configurations_keep_labels_clear(sheet: str, orientation: str) -> None:
    """Hypothesis-drawn valid configurations (the worksheet sampler): no contact, no label
    crossed by line work, no leader through a label or step number, from the SVG."""
    from hypothesis import given, settings
    from hypothesis import strategies as hst

    @given(hst.integers(0, 10**6))
    @settings(max_examples=4, deadline=None)
    def check(seed: int) -> None:
        st, rep = _random(sheet, orientation, seed)
        assert st.contacts == 0 and not rep.contacts and not rep.crossings, (
            seed,
            rep.contacts,
            rep.crossings,
        )
        assert not st.through, (seed, st.through)

    check()


#: drawn configurations (the worksheet sampler's seeds) whose leaders still cross, by sheet: two
#: labels in a knot whose every uncrossed pair of places costs more than the crossing (a leader
#: along a line, or one beyond 25 mm)
KNOWN_CROSSING = {"A3-landscape": {2}, "A4-landscape": {2, 5}, "A4-portrait": {5}}
#: no drawn configuration meets the length goal yet: measured on seeds 0-7, mean 10.5-22.2 mm,
#: longest 20.5-89 mm (the knots round O″ and P₁′ that the two detail views do not all take)
RANDOM_LONG = "no drawn configuration meets it yet: mean 10.5-22.2 mm, longest 20.5-89 mm (seeds 0-7)"
SEEDS = range(6)


@functools.cache
def _random(sheet: str, orientation: str, seed: int) -> tuple[LeaderStats, Any]:
    from constructions.hashish_shebl import HASHISH_SHEBL

    values = HASHISH_SHEBL.sample(random.Random(seed))  # type: ignore[misc]
    assert values["nu"] + values["phi"] > 90
    return _measure("hashish-shebl", {"sheet": sheet, "orientation": orientation}, values)


def _seeded(known: Callable[[str, int], str | None]) -> list[Any]:
    out = []
    for sheet, orientation in SHEETS:
        for seed in SEEDS:
            why = known(f"{sheet}-{orientation}", seed)
            marks = [pytest.mark.xfail(reason=why, strict=True)] if why else []
            out.append(
                pytest.param(sheet, orientation, seed, marks=marks, id=f"{sheet}-{orientation}-{seed}")
            )
    return out


@pytest.mark.parametrize(
    ("sheet", "orientation", "seed"),
    _seeded(
        lambda s, k: "two leaders cross (see KNOWN_CROSSING)" if k in KNOWN_CROSSING.get(s, ()) else None
    ),
)
def test_random_hs_leaders_do_not_cross(sheet: str, orientation: str, seed: int) -> None:
    st, _ = _random(sheet, orientation, seed)
    assert not st.crossing_pairs, st.crossing_pairs


@pytest.mark.parametrize(("sheet", "orientation", "seed"), _seeded(lambda s, k: RANDOM_LONG))
def test_random_hs_leaders_are_short(sheet: str, orientation: str, seed: int) -> None:
    st, _ = _random(sheet, orientation, seed)
    assert st.mean <= MEAN_LEADER + 1e-9 and st.longest <= LONGEST_LEADER + 1e-9, (st.mean, st.longest)
