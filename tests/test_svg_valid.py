"""Every catalogue plate's SVG is valid SVG 1.1 (Full profile), element by element and attribute
by attribute, as svgwrite's validator knows it (svgwrite is a test dependency only).

Attributes outside SVG 1.1 that the plates carry on purpose are passed over: ``data-*`` (the
re-measuring contract), ``aria-label`` and ``role`` (accessibility, from SVG 2 / WAI-ARIA) and
the Inkscape namespace (layers).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

svgwrite_validator = pytest.importorskip("svgwrite.validator2", reason="svgwrite (dev extra)")

from plates.cli import main  # noqa: E402

SVG = "{http://www.w3.org/2000/svg}"
PASS = ("data-", "aria-", "role", "{")


def _problems(text: str) -> list[str]:
    v = svgwrite_validator.get_validator("full", debug=True)
    out: list[str] = []
    root = ET.fromstring(text)
    for el in root.iter():
        if not el.tag.startswith(SVG):
            out.append(f"element {el.tag} outside the SVG namespace")
            continue
        name = el.tag[len(SVG) :]
        if not v.is_valid_elementname(name):
            out.append(f"<{name}> is not an SVG 1.1 element")
            continue
        for child in el:
            cname = child.tag[len(SVG) :] if child.tag.startswith(SVG) else child.tag
            if not v.is_valid_children(name, cname):
                out.append(f"<{cname}> may not stand in <{name}>")
        for attr, value in el.attrib.items():
            if attr.startswith(PASS) or (name == "svg" and attr in ("version",)):
                continue
            try:
                v.check_svg_attribute_value(name, attr, value)
            except (TypeError, ValueError, KeyError) as exc:
                out.append(f"<{name} {attr}={value!r}>: {exc}")
    return out


@pytest.fixture(scope="module")
def catalogue(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    out = tmp_path_factory.mktemp("svg")
    assert main(["build", "--all", "--format", "svg", "--out", str(out)]) == 0
    return {p.name: p.read_text(encoding="utf-8") for p in sorted(Path(out).glob("*.svg"))}


def test_every_catalogue_plate_is_valid_svg_1_1(catalogue: dict[str, str]) -> None:
    assert len(catalogue) >= 12
    bad = {name: _problems(text)[:5] for name, text in catalogue.items()}
    assert not {k: v for k, v in bad.items() if v}


def test_the_validation_fails_on_an_invalid_attribute_value(catalogue: dict[str, str]) -> None:
    text = catalogue["hashish-shebl.svg"]
    broken = text.replace('stroke-width="0.25"', 'stroke-width="thin"', 1)
    assert broken != text
    assert any("stroke-width" in p for p in _problems(broken))
    assert any(
        "not an SVG 1.1 element" in p
        for p in _problems(text.replace("<circle ", "<blob ", 1).replace("</circle>", "</blob>"))
    )
