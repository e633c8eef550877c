"""Greyscale (issue 13): the line classes of the Hashish & Shebl plate stay distinguishable when
printed black and white — by weight and dash, not only by colour — read from the built SVG."""

from __future__ import annotations

import itertools
import re
from pathlib import Path

import pytest

from plates.cli import main

CLASSES = ("given", "construction", "auxiliary", "result", "hidden")


def _styles(tmp_path: Path) -> dict[str, set[tuple[str, str]]]:
    """Each line class's (stroke-width, stroke-dasharray) pairs in the plate's layers."""
    assert main(["build", "hashish-shebl", "--format", "svg", "--out", str(tmp_path)]) == 0
    svg = (tmp_path / "hashish-shebl.svg").read_text(encoding="utf-8")
    out: dict[str, set[tuple[str, str]]] = {}
    for g in re.findall(r'<g id="step-\d+-[a-z]+" class="([a-z]+)"([^>]*)>', svg):
        cls, attrs = g
        w = re.search(r'stroke-width="([^"]*)"', attrs)
        d = re.search(r'stroke-dasharray="([^"]*)"', attrs)
        out.setdefault(cls, set()).add((w.group(1) if w else "", d.group(1) if d else ""))
    return out


def _style_of(cls: str) -> tuple[float, tuple[float, ...]]:
    from drafting.render.style import dash_array, weight
    from drafting.tools.steps import LineClass

    c = LineClass(cls)
    return weight(c, 0.5), dash_array(c, 0.5)


def test_the_svg_draws_each_class_in_its_style_table_weight_and_dash(tmp_path: Path) -> None:
    styles = _styles(tmp_path)
    for cls in ("given", "construction", "auxiliary", "result"):  # the classes Fig. 5 draws
        assert cls in styles, sorted(styles)
        (pair,) = styles[cls]  # one style per class on the whole plate
        w, dash = _style_of(cls)
        assert float(pair[0]) == pytest.approx(w)
        assert pair[1] == " ".join(f"{v:g}" for v in dash)


def test_wide_and_thin_and_dashed_classes_differ_without_colour() -> None:
    """Given lines wide, construction thin (ISO 128 2:1), results extra wide (1.4 × wide),
    auxiliary lines thin dotted, hidden lines thin dashed."""
    assert _style_of("given")[0] == 2 * _style_of("construction")[0]
    assert _style_of("result")[0] == pytest.approx(1.4 * _style_of("given")[0])
    assert _style_of("auxiliary")[0] == _style_of("construction")[0]
    assert _style_of("hidden")[1] and _style_of("auxiliary")[1] and not _style_of("construction")[1]
    assert _style_of("hidden")[1] != _style_of("auxiliary")[1]


def test_every_pair_of_line_classes_differs_in_weight_or_dash() -> None:
    for a, b in itertools.combinations(CLASSES, 2):
        assert _style_of(a) != _style_of(b), (a, b)


def _grey(colour: str) -> float:
    from drafting.render.style import rgb

    r, g, b = rgb(colour)
    return 255 * (0.299 * r + 0.587 * g + 0.114 * b)  # what a black-and-white print makes of it


def test_the_highlighted_step_stands_out_in_greyscale() -> None:
    """A step series draws its newest step in dark red: printed black and white it must still
    differ from the grey line work of the steps before it (it was 56 against 60)."""
    from drafting.render.style import COLOURS, HIGHLIGHT
    from drafting.tools.steps import LineClass

    for cls in (LineClass.CONSTRUCTION, LineClass.RECALL, LineClass.AUXILIARY):
        assert _grey(COLOURS[cls]) - _grey(HIGHLIGHT) >= 40, cls
    assert _grey(COLOURS[LineClass.GIVEN]) < _grey(HIGHLIGHT)  # given lines stay the darkest
