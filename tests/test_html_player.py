"""The HTML step player (:mod:`drafting.render.html`).

Always: the page is parsed (stdlib ``html.parser``) for its DOM contract (root data attributes,
button ids, toggles, ``#protocol``, ``g.step`` groups), its self-containment (no ``src``, ``href``,
``url()``, ``@import``, network call or address outside the SVG namespace declarations), its
protocol text (``monge protocol``'s, step by step), its results table per step and its print CSS.

In a real browser (playwright driving Debian's Chromium at :data:`CHROMIUM`; skipped, saying so,
when either is missing): every step of ``hashish-shebl`` by keys and buttons, which step groups
are displayed, the highlight, the protocol pane and the results cells; play at its pace (on
playwright's fake clock); each toggle; zoom, pan and reset; printing (all steps, the SVG at
420 mm × 297 mm, a PDF page of A3); and a screenshot of each step k against cairosvg's PNG of
step plate k: after both are resized to :data:`SIZE`, at most :data:`SCREEN_TOLERANCE` of the
inked pixels (:data:`RED_TOLERANCE` of the highlighted, red ones) may lie farther than one pixel
from ink in the other image, while against step plate k − 1 more than that must.
"""

from __future__ import annotations

import io
import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cache
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from drafting.render import html as player
from drafting.render.style import HIGHLIGHT, rgb
from drafting.sheet import Sheet, TitleBlock
from drafting.sheet.plate import Plate
from drafting.tools.steps import LineClass, protocol
from plates.catalogue import PLATES
from plates.cli import main

CHROMIUM = Path("/usr/bin/chromium")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
HS = "hashish-shebl"
SIZE = (840, 594)  #: both images resized to this (A3's aspect) before counting
SCREEN_TOLERANCE = 0.003  #: measured 0.01 % to 0.03 % (the title block's "sheet k/n" differs)
RED_TOLERANCE = 0.02  #: measured 0 % to 0.4 %
HL = "rgb({}, {}, {})".format(*(round(255 * c) for c in rgb(HIGHLIGHT)))


@cache
def plate(name: str) -> Plate:
    pdef = PLATES[name]
    c = pdef.construction
    values: dict[str, Any] = dict(c.defaults) if c is not None else {}
    sheet = Sheet(pdef.sheet, pdef.orientation) if pdef.sheet else None  # type: ignore[arg-type]
    return pdef.load()(values, sheet, None, TitleBlock(pdef.title, pdef.name, pdef.source))


@cache
def page_html(name: str) -> str:
    files = player.backend(plate(name), name, dpi=150, series=False)
    assert list(files) == [f"{name}.html"]
    text = files[f"{name}.html"]
    assert isinstance(text, str)
    return text


# --- the parsed page ----------------------------------------------------------------------------

_VOID = {"meta", "input", "br", "img", "link", "hr", "source", "wbr"}


@dataclass
class El:
    tag: str
    attrs: dict[str, str]
    parent: El | None
    children: list[El] = field(default_factory=list)
    text: list[str] = field(default_factory=list)

    @property
    def classes(self) -> list[str]:
        return self.attrs.get("class", "").split()

    def iter(self) -> Iterator[El]:
        yield self
        for c in self.children:
            yield from c.iter()

    def all_text(self) -> str:
        return "".join(self.text) + "".join(c.all_text() for c in self.children)


class Tree(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.root = El("#document", {}, None)
        self.cur = self.root
        self.attr_values: list[tuple[str, str]] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = {k: v or "" for k, v in attrs}
        self.attr_values += list(a.items())
        el = El(tag, a, self.cur)
        self.cur.children.append(el)
        if tag not in _VOID:
            self.cur = el

    def handle_startendtag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.handle_starttag(tag, attrs)
        if tag not in _VOID:
            assert self.cur.parent is not None
            self.cur = self.cur.parent

    def handle_endtag(self, tag: str) -> None:
        el: El | None = self.cur
        while el is not None and el.tag != tag:
            el = el.parent
        assert el is not None and el.parent is not None, f"</{tag}> closes nothing"
        self.cur = el.parent

    def handle_data(self, data: str) -> None:
        self.cur.text.append(data)


@cache
def tree(name: str) -> El:
    t = Tree()
    t.feed(page_html(name))
    t.close()
    return t.root


def by_id(root: El, id_: str) -> El:
    found = [e for e in root.iter() if e.attrs.get("id") == id_]
    assert len(found) == 1, (id_, len(found))
    return found[0]


def test_backend_signature_and_determinism() -> None:
    a = player.backend(plate(HS), "x", dpi=150, series=True)
    assert list(a) == ["x.html"]
    assert a == player.backend(plate(HS), "x", dpi=72, series=False)
    assert a["x.html"] == page_html(HS)
    # through the format table, sharing the layout with the other backends of the build
    from drafting.render import build_outputs

    built = build_outputs(plate(HS), "x", ["svg", "html"], series=True)
    assert built["x.html"] == a["x.html"]


def test_dom_contract() -> None:
    root = tree(HS)
    html = next(e for e in root.iter() if e.tag == "html")
    n = len(plate(HS).steps)
    assert n == 9
    assert html.attrs["data-step-count"] == "9"
    assert html.attrs["data-current-step"] == "9"  # without a script: the full plate
    assert html.attrs["data-pace-ms"] == "1500"
    for b in ("first", "prev", "next", "last", "play", "reset"):
        assert by_id(root, b).tag == "button"
    assert "1.5 s" in by_id(root, "play").attrs["title"]
    slider = by_id(root, "slider")
    assert (slider.attrs["type"], slider.attrs["min"], slider.attrs["max"]) == ("range", "1", "9")
    toggles = [e for e in root.iter() if e.tag == "input" and "data-toggle" in e.attrs]
    assert [t.attrs["data-toggle"] for t in toggles] == [
        "construction",
        "auxiliary",
        "hidden",
        "recall",
        "labels",
    ]
    assert all(t.attrs["type"] == "checkbox" and "checked" in t.attrs for t in toggles)
    assert by_id(root, "protocol").tag == "aside"
    svg = by_id(root, "drawing")
    assert svg.tag == "svg"
    steps = [e for e in svg.iter() if e.tag == "g" and "step" in e.classes]
    assert [e.attrs["data-step"] for e in steps] == [str(k) for k in range(1, 10)]
    classes = {c.value for c in LineClass}
    for g in steps:
        subs = [c for c in g.children if c.tag == "g"]
        assert subs
        for c in subs:
            assert c.attrs["class"] in classes | {"labels"}
            assert "stroke" in c.attrs  # the plate's colours, overridden by CSS for the current step
    assert any(c.attrs.get("class") == "labels" for g in steps for c in g.children)


def test_protocol_text_is_monge_protocol(capsys: pytest.CaptureFixture[str]) -> None:
    root = tree(HS)
    sections = [e for e in by_id(root, "protocol").iter() if e.tag == "section"]
    assert [s.attrs["data-step"] for s in sections] == [str(k) for k in range(1, 10)]
    texts = [next(c for c in s.iter() if c.tag == "pre").all_text() for s in sections]
    assert "\n".join(texts) == protocol(plate(HS).steps)
    assert main(["protocol", HS]) == 0
    assert capsys.readouterr().out == "\n".join(texts) + "\n"


def test_self_contained() -> None:
    text = page_html(HS)
    t = Tree()
    t.feed(text)
    for name, value in t.attr_values:
        assert name not in ("src", "href", "xlink:href", "srcset", "action", "poster", "data"), (name, value)
        if name.startswith("xmlns"):
            continue
        assert not re.search(r"(https?|ftp|wss?):", value, re.I), (name, value)
    body = re.sub(r'xmlns(:\w+)?="[^"]*"', "", text)
    for bad in (
        "http:",
        "https:",
        "//cdn",
        "@import",
        "url(",
        "fetch(",
        "XMLHttpRequest",
        "WebSocket",
        "import(",
    ):
        assert bad not in body, bad


def test_print_css_at_scale() -> None:
    text = page_html(HS)
    svg = by_id(tree(HS), "drawing")
    assert (svg.attrs["width"], svg.attrs["height"]) == ("420mm", "297mm")
    assert "@page { size: 420mm 297mm; margin: 0; }" in text
    assert "@media print" in text and "#viewport svg { width: 420mm; height: 297mm; }" in text


def test_results_table_fills_in_per_step() -> None:
    svg = by_id(tree(HS), "drawing")
    c = "24.976"  # c, graphical, read in step 8
    states = {int(g.attrs["data-upto"]): g for g in svg.iter() if "upto" in g.classes}
    assert sorted(states) == list(range(1, 10))
    assert "final" in states[9].classes
    for k, g in states.items():
        letters = [e.attrs.get("aria-label") for e in g.iter()]
        assert (letters.count(c) == 1) is (k >= 8), k  # the graphical value, once read
        assert (letters.count(c) == 0) is (k < 8), k  # neither before: no answer shown early
    cells = [e for e in by_id(tree(HS), "protocol").iter() if "data-read-step" in e.attrs]
    assert {(e.attrs["data-read-step"], e.attrs["data-value"]) for e in cells} >= {("8", c), ("9", "20.03°")}


@pytest.mark.parametrize("name", sorted(PLATES))
def test_every_catalogue_plate_builds(name: str) -> None:
    root = tree(name)
    p = plate(name)
    html = next(e for e in root.iter() if e.tag == "html")
    assert html.attrs["data-step-count"] == str(len(p.steps))
    steps = [e for e in by_id(root, "drawing").iter() if e.tag == "g" and "step" in e.classes]
    assert [g.attrs["data-step"] for g in steps] == [str(s.number) for s in p.steps]
    sections = [e for e in by_id(root, "protocol").iter() if e.tag == "section"]
    assert len(sections) == len(p.steps)


# --- in a browser ------------------------------------------------------------------------------


@dataclass
class Browser:
    """A Chromium context and the folder holding the pages it opens."""

    ctx: Any
    out: Path


@pytest.fixture(scope="module")
def browser(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Browser]:
    if not CHROMIUM.exists():
        pytest.skip(f"chromium not found at {CHROMIUM}: apt-get install chromium")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        pytest.skip("playwright not installed: pip install -e '.[dev]' (or pip install playwright)")
    out = tmp_path_factory.mktemp("player")
    for name in (HS, "hashish-shebl-fig4"):
        (out / f"{name}.html").write_text(page_html(name), encoding="utf-8")
    with sync_playwright() as pw:
        ctx = pw.chromium.launch_persistent_context(
            str(out / "profile"),
            executable_path=str(CHROMIUM),
            args=ARGS,
            headless=True,
            viewport={"width": 1600, "height": 1000},
        )
        yield Browser(ctx, out)
        ctx.close()


@pytest.fixture
def page(browser: Browser) -> Iterator[Any]:
    pg = browser.ctx.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.clock.install()  # play runs on a fake clock: run_for() moves it
    pg.goto((browser.out / f"{HS}.html").as_uri())
    yield pg
    pg.close()
    assert errors == []


STATE = """() => {
  const shown = (e) => getComputedStyle(e).display !== "none";
  const steps = [...document.querySelectorAll("#drawing g.step")];
  const cur = document.querySelector("#drawing g.step.current");
  const pane = [...document.querySelectorAll("#protocol section[data-step]")].filter(shown);
  const cell = (k, v) => document.querySelector(`#protocol [data-read-step="${k}"][data-value="${v}"]`);
  return {
    current: document.documentElement.dataset.currentStep,
    shown: steps.filter(shown).map((g) => g.dataset.step),
    highlighted: cur ? cur.dataset.step : null,
    stroke: cur ? getComputedStyle(cur.querySelector(":scope > g")).stroke : null,
    first: getComputedStyle(steps[0].querySelector(":scope > g")).stroke,
    protocol: pane.map((s) => s.querySelector("pre").textContent),
    paneCurrent: [...document.querySelectorAll("#protocol section.current")].map((s) => s.dataset.step),
    c: cell(8, "24.976").textContent,
    theta: cell(9, "20.03°").textContent,
    slider: document.getElementById("slider").value,
  };
}"""


def state(page: Any) -> dict[str, Any]:
    s = page.evaluate(STATE)
    assert isinstance(s, dict)
    return s


def test_every_step_by_keys(page: Any) -> None:
    steps = plate(HS).steps
    page.keyboard.press("Home")
    for k in range(1, len(steps) + 1):
        if k > 1:
            page.keyboard.press("ArrowRight")
        s = state(page)
        assert s["current"] == str(k)
        assert s["shown"] == [str(j) for j in range(1, k + 1)], k  # later steps are not displayed
        assert s["highlighted"] == str(k) and s["stroke"] == HL
        if k > 1:
            assert s["first"] != HL  # earlier steps keep their class colours
        assert "\n".join(s["protocol"]) == protocol(steps[:k])
        assert s["paneCurrent"] == [str(k)]
        assert s["c"] == ("24.976" if k >= 8 else "…")
        assert s["theta"] == ("20.03°" if k >= 9 else "…")
        assert s["slider"] == str(k)
    page.keyboard.press("ArrowRight")  # past the last step: stays
    assert state(page)["current"] == "9"
    page.keyboard.press("ArrowLeft")
    assert state(page)["current"] == "8"
    page.keyboard.press("End")
    assert state(page)["shown"] == [str(j) for j in range(1, 10)]


def test_buttons_slider_and_play(page: Any) -> None:
    page.click("#last")
    page.click("#first")
    assert state(page)["current"] == "1"
    assert page.is_disabled("#prev") and page.is_disabled("#first")
    page.click("#next")
    page.click("#next")
    assert state(page)["current"] == "3"
    page.click("#last")
    assert state(page)["current"] == "9" and page.is_disabled("#next")
    page.click("#prev")
    assert state(page)["current"] == "8"
    page.fill("#slider", "4")
    assert state(page)["shown"] == ["1", "2", "3", "4"]
    # play: a step every 1.5 s, from where it stands; Space pauses
    page.click("#play")
    assert page.get_attribute("#play", "aria-pressed") == "true"
    page.clock.run_for(1500)
    assert state(page)["current"] == "5"
    page.clock.run_for(3000)
    assert state(page)["current"] == "7"
    page.keyboard.press("Space")
    assert page.get_attribute("#play", "aria-pressed") == "false"
    page.clock.run_for(6000)
    assert state(page)["current"] == "7"
    page.keyboard.press("Space")  # on again, to the end, where it stops
    page.clock.run_for(1500 * 4)
    assert state(page)["current"] == "9"
    assert page.get_attribute("#play", "aria-pressed") == "false"
    page.click("#play")  # at the end, play starts over
    assert state(page)["current"] == "1"


TOGGLED = """(what) => {
  const sel = what === "labels" ? "#drawing g.labels" : `#drawing g.step > g.${what}`;
  const gs = [...document.querySelectorAll(sel)];
  const others = [...document.querySelectorAll("#drawing g.step > g.given")];
  return {
    n: gs.length,
    hidden: gs.filter((g) => getComputedStyle(g).display === "none").length,
    othersShown: others.every((g) => getComputedStyle(g).display !== "none"),
  };
}"""


def test_toggles(page: Any, browser: Browser) -> None:
    page.keyboard.press("End")
    for what in player.TOGGLES:
        box = f'input[data-toggle="{what}"]'
        before = page.evaluate(TOGGLED, what)
        assert before["hidden"] == 0
        page.uncheck(box)
        after = page.evaluate(TOGGLED, what)
        assert after["hidden"] == after["n"] and after["othersShown"], what
        if what != "hidden":  # Fig. 5 has no hidden line: Fig. 4 below has
            assert after["n"] > 0, what
        page.check(box)
        assert page.evaluate(TOGGLED, what)["hidden"] == 0
    fig = browser.ctx.new_page()
    fig.goto((browser.out / "hashish-shebl-fig4.html").as_uri())
    fig.keyboard.press("End")
    fig.uncheck('input[data-toggle="hidden"]')
    hidden = fig.evaluate(TOGGLED, "hidden")
    assert hidden["n"] > 0 and hidden["hidden"] == hidden["n"]
    fig.close()


def test_space_ticks_a_focused_checkbox(page: Any) -> None:
    """Space on a focused toggle ticks it (and does not start the player)."""
    page.keyboard.press("End")
    box = 'input[data-toggle="construction"]'
    page.focus(box)
    page.keyboard.press("Space")
    assert not page.is_checked(box)
    assert page.get_attribute("#play", "aria-pressed") == "false"
    assert page.evaluate(TOGGLED, "construction")["hidden"] > 0
    page.keyboard.press("Space")
    assert page.is_checked(box)
    page.focus("#slider")


def test_no_answer_shows_before_its_step(page: Any) -> None:
    """The pane's results table shows no value of a row (read, or the paper's) before the step
    that reads it."""
    values = """() => [...document.querySelectorAll("#protocol table.results tr")].map(
        (tr) => [...tr.children].map((td) => td.textContent))"""
    page.keyboard.press("Home")
    rows = page.evaluate(values)
    c_row = next(r for r in rows if r and r[0] == "c")
    assert all(cell == "…" for cell in c_row[1:] if cell), c_row
    assert "24.976" not in " ".join(" ".join(r) for r in rows)
    page.keyboard.press("End")
    c_row = next(r for r in page.evaluate(values) if r and r[0] == "c")
    assert c_row == ["c", "24.976", "24.975", "24.90"], c_row  # read; the paper's an. and gr.


def _viewbox(page: Any) -> list[float]:
    return [float(v) for v in page.get_attribute("#drawing", "viewBox").split()]


def test_zoom_pan_reset(page: Any) -> None:
    home = _viewbox(page)
    assert home == [0, 0, 420, 297]
    box = page.locator("#viewport").bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(cx, cy)
    page.mouse.wheel(0, -300)
    page.wait_for_function("document.getElementById('drawing').getAttribute('viewBox') !== '0 0 420 297'")
    zoomed = _viewbox(page)
    assert zoomed[2] < home[2] * 0.9 and zoomed[3] / zoomed[2] == pytest.approx(297 / 420, rel=1e-3)
    page.mouse.down()
    page.mouse.move(cx + 100, cy + 40, steps=4)
    page.mouse.up()
    panned = _viewbox(page)
    assert panned[0] < zoomed[0] and panned[1] < zoomed[1] and panned[2] == zoomed[2]
    page.click("#reset")
    assert _viewbox(page) == home


def test_print_full_plate_at_scale(page: Any) -> None:
    from pypdf import PdfReader

    page.keyboard.press("Home")
    page.keyboard.press("ArrowRight")
    page.uncheck('input[data-toggle="construction"]')
    page.mouse.move(500, 500)
    page.mouse.wheel(0, -300)
    page.emulate_media(media="print")
    s = state(page)
    assert s["shown"] == [str(k) for k in range(1, 10)]  # every step, whatever the player shows
    assert s["stroke"] != HL  # no highlight
    shown = page.evaluate(
        "[...document.querySelectorAll('#drawing g.construction')].every(g => getComputedStyle(g).display !== 'none')"
    )
    assert shown
    rect = page.evaluate(
        "(() => { const r = document.getElementById('drawing').getBoundingClientRect(); return [r.width, r.height]; })()"
    )
    assert rect == pytest.approx([420 / 25.4 * 96, 297 / 25.4 * 96], abs=0.5)  # CSS px at 96 a inch
    assert not page.is_visible("header") and not page.is_visible("#protocol")
    pdf = PdfReader(io.BytesIO(page.pdf(prefer_css_page_size=True, print_background=True)))
    assert len(pdf.pages) == 1
    mb = pdf.pages[0].mediabox
    assert (float(mb.width), float(mb.height)) == pytest.approx((420 / 25.4 * 72, 297 / 25.4 * 72), abs=1.0)
    page.emulate_media(media="screen")
    assert state(page)["shown"] == ["1", "2"]


# --- screenshots against the step plates ----------------------------------------------------------


def _ink(png: bytes) -> tuple[np.ndarray, np.ndarray]:  # (levels, highlight mask)
    """Ink and highlight masks of a PNG resized to :data:`SIZE`: any pixel darker than light grey
    (a thin line's anti-aliased edge included, however the renderer spreads it), and the reddish
    ones (the highlight, pink where anti-aliased)."""
    from PIL import Image

    im = Image.open(io.BytesIO(png)).convert("RGB").resize(SIZE, Image.Resampling.LANCZOS)
    a = np.asarray(im).astype(int)
    r, g, b = a[..., 0], a[..., 1], a[..., 2]
    grey = 0.299 * r + 0.587 * g + 0.114 * b
    # 2 ink, 1 a trace of ink (a thin grey line's faint pixels, which one renderer may draw
    # darker than the other), 0 none
    levels = (grey < 200).astype(np.int8) + (grey < 240).astype(np.int8)
    return levels, (r - g > 40) & (r - b > 24)


def _dilate(a: np.ndarray) -> np.ndarray:
    out = a.copy()
    out[1:, :] |= a[:-1, :]
    out[:-1, :] |= a[1:, :]
    out[:, 1:] |= out[:, :-1].copy()
    out[:, :-1] |= out[:, 1:].copy()
    return out


def changed_share(a: np.ndarray, b: np.ndarray) -> float:
    """The share of inked pixels (in either image) with no trace of ink within one pixel in the
    other (boolean masks: ink and trace are the same)."""
    la, lb = (m.astype(np.int8) * 2 if m.dtype == bool else m for m in (a, b))
    ink_a, ink_b = la == 2, lb == 2
    changed = (ink_a & ~_dilate(lb >= 1)) | (ink_b & ~_dilate(la >= 1))
    return float(changed.sum()) / max(1, int((ink_a | ink_b).sum()))


def _screenshot(page: Any) -> bytes:
    """The drawing as shown: the SVG's box less the letterbox of its ``meet`` viewBox."""
    r = page.evaluate(
        "(() => { const r = document.getElementById('drawing').getBoundingClientRect();"
        " return [r.x, r.y, r.width, r.height]; })()"
    )
    x, y, w, h = r
    s = min(w / 420, h / 297)
    cw, ch = 420 * s, 297 * s
    clip = {"x": x + (w - cw) / 2, "y": y + (h - ch) / 2, "width": cw, "height": ch}
    out = page.screenshot(clip=clip)
    assert isinstance(out, bytes)
    return out


def test_screenshots_match_the_step_plates(page: Any) -> None:
    from drafting.render.png import svg_to_png
    from drafting.render.scene import layout_plate
    from drafting.render.svg import render_svg

    p = plate(HS)
    layout = layout_plate(p)
    plates = [_ink(svg_to_png(render_svg(p.prefix(k), layout, merge_strokes=True), 60)) for k in range(1, 10)]
    page.keyboard.press("Home")
    for k in range(1, 10):
        if k > 1:
            page.keyboard.press("ArrowRight")
        ink, red = _ink(_screenshot(page))
        share = changed_share(ink, plates[k - 1][0])
        share_red = changed_share(red, plates[k - 1][1])
        assert red.sum() > 200, k  # the current step is drawn in the highlight colour
        assert share < SCREEN_TOLERANCE, f"step {k}: {share:.2%} of the inked pixels differ"
        assert share_red < RED_TOLERANCE, f"step {k}: {share_red:.2%} of the highlighted pixels differ"
        if k > 1:  # the comparison tells the steps apart (measured: 1.0 % to 6.8 %, 80 % to 99 %)
            assert changed_share(ink, plates[k - 2][0]) > SCREEN_TOLERANCE, k
            assert changed_share(red, plates[k - 2][1]) > 0.5, k
