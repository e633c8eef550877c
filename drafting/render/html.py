"""The HTML backend: a step player, one self-contained file (``STEM.html``) a class opens from
disk in any current browser, like GeoGebra's navigation bar with its construction protocol.

The page holds the plate as inline SVG (:func:`drafting.render.svg.emit` of the render model: step
layers ``g.step[data-step="k"]``, line-class sub-layers ``g.<class>``, label layers
``g.labels``), the construction protocol (:func:`drafting.tools.steps.protocol`) step by step, the
results table, a small script and its CSS. No external reference, no network, no build step.

What it does
------------
- First / previous / next / last, play at :data:`PACE_MS` (1.5 s) a step, a slider; keys ← → Home
  End and Space (Space on a focused checkbox ticks it). Step k shows steps 1…k with step k highlighted as on step plate k (stroke
  :data:`~drafting.render.style.HIGHLIGHT`); later steps are not displayed (``display: none``).
- The pane ``#protocol`` beside the drawing shows the protocol of steps 1…k, the current one
  marked, and the results table with the readings taken so far: a row read in a later step shows
  "…" in every value column, analytic and paper's too, so no answer shows before its step; the
  sheet's own results table fills in the same way (:meth:`drafting.sheet.plate.Table.upto`, as on
  the step plates: one copy per step).
- Toggles for construction, auxiliary, hidden and recall lines and for labels; zoom by wheel and
  pan by drag, with a reset (button ``#reset`` or key 0).
- Printing prints the full plate at scale: every step, no highlight, the SVG ``W mm × H mm`` on
  a page of the sheet's size, whatever the zoom and toggles on screen.

The DOM contract (tests rely on it; see the README)
---------------------------------------------------
- the root element ``<html>`` carries ``data-step-count`` and ``data-current-step`` (the
  current step's number);
- buttons have ids ``first``, ``prev``, ``next``, ``last``, ``play`` (and ``reset``); the
  slider is ``#slider``;
- step groups are ``g.step[data-step="k"]``; steps after the current one are not displayed; the
  current one has class ``current``;
- toggles are ``input[type=checkbox][data-toggle="construction"|"auxiliary"|"hidden"|"recall"|"labels"]``;
- the protocol pane is ``#protocol``; its ``section[data-step="k"] pre`` hold step k's protocol
  text, whose lines joined are ``monge protocol``'s.
"""

from __future__ import annotations

import html
from typing import Any

from drafting.core.record import replace
from drafting.render import model as m
from drafting.render.style import HIGHLIGHT
from drafting.sheet.plate import Plate, Scale, Table
from drafting.tools.steps import protocol

__all__ = ["PACE_MS", "TOGGLES", "backend", "document", "player_html"]

PACE_MS = 1500  #: play: one step every 1.5 s
TOGGLES = ("construction", "auxiliary", "hidden", "recall", "labels")


def _layout(plate: Plate, cache: dict[str, Any] | None) -> Any:
    """The plate's layout (a figure's :class:`~drafting.render.figure.FigureLayout`), shared through
    the build's ``cache`` with the other backends (:mod:`drafting.render.backends`)."""
    cache = {} if cache is None else cache
    if "layout" not in cache:
        if plate.figure is not None:
            from drafting.render.figure import layout_figure

            cache["layout"] = layout_figure(plate)
        else:
            from drafting.render.scene import layout_plate

            cache["layout"] = layout_plate(plate)
    return cache["layout"]


def document(plate: Plate, cache: dict[str, Any] | None = None) -> tuple[m.Doc, Scale]:
    """The render-model document a backend of the whole plate draws and the scale it is drawn
    at: a figure's cropped one (:func:`drafting.render.figure.figure_doc`), or the sheet's."""
    layout = _layout(plate, cache)
    if plate.figure is not None:
        from drafting.render.figure import figure_doc

        return figure_doc(plate, layout), layout.plate.scale
    from drafting.render.scene import scene

    return scene(replace(plate, highlight_step=None), layout), plate.scale


def _sheet_doc(plate: Plate, cache: dict[str, Any] | None) -> m.Doc:
    """The plate's document with its sheet's results tables once per step (``g.upto``)."""
    from drafting.render.scene import scene

    doc, _ = document(plate, cache)
    layout = _layout(plate, cache)
    if not plate.steps or not any(t.row_steps for t in plate.tables):
        return doc
    # the annotations (scale bar, tables, notes) as they stand after each step: no element drawn
    bare = replace(plate, steps=(), step_numbers=())
    layers = [layer for layer in doc.layers if layer.kind != "annotations"]
    last = plate.steps[-1].number
    for s in plate.steps:
        tables = tuple(t.upto(s.number) for t in plate.tables)
        for layer in scene(replace(bare, tables=tables), layout).layers:
            if layer.kind == "annotations":
                cls = "annotations upto" + (" final" if s.number == last else "")
                attrs = (
                    ("id", f"annotations-{s.number}"),
                    ("class", cls),
                    ("data-upto", str(s.number)),
                )
                title = f"Scale bar, tables, notes after step {s.number}"
                layers.append(replace(layer, attrs=attrs, title=title))
    return replace(doc, layers=tuple(layers))


def _svg(doc: m.Doc) -> str:
    from drafting.render.svg import emit

    text = emit(doc)
    start = text.index("<svg ")
    return '<svg id="drawing" ' + text[start + 5 :]


def _marked(text: str) -> str:
    """Text with the lettering markup (``X_P₁``, ``x_{12}``) as HTML ``<sub>``/``<sup>``, escaped."""
    from drafting.sheet import lettering

    if "_" not in text:
        return html.escape(text)
    out: list[str] = []
    level = 0
    for ch, lv in lettering.runs(text):
        if lv != level:
            if level:
                out.append("</sub>" if level < 0 else "</sup>")
            if lv:
                out.append("<sub>" if lv < 0 else "<sup>")
            level = lv
        out.append(html.escape(ch))
    if level:
        out.append("</sub>" if level < 0 else "</sup>")
    return "".join(out)


def _results(tables: tuple[Table, ...]) -> str:
    """The results tables as HTML: a cell read in step k has ``data-read-step="k"`` and its value."""
    out: list[str] = []
    for t in tables:
        out.append('<table class="results">')
        if t.title:
            out.append(f"<caption>{html.escape(t.title)}</caption>")
        steps = t.row_steps or (0,) * len(t.rows)
        for i, (row, step) in enumerate(zip(t.rows, steps, strict=True)):
            tag = "th" if i == 0 and t.header else "td"
            cells = []
            for j, cell in enumerate(row):
                text = _marked(cell)
                if step > 0 and j >= t.read_column and cell:  # every value, hidden until its step
                    value = html.escape(cell)
                    cells.append(f'<{tag} data-read-step="{step}" data-value="{value}">{text}</{tag}>')
                else:
                    cells.append(f"<{tag}>{text}</{tag}>")
            out.append(f"<tr>{''.join(cells)}</tr>")
        out.append("</table>")
    return "\n".join(out)


_CSS = """
:root { --hl: %(hl)s; }
* { box-sizing: border-box; }
html, body { margin: 0; height: 100%%; }
body { display: flex; flex-direction: column; font: 14px/1.4 system-ui, "DejaVu Sans", sans-serif;
  color: #111; background: #f3f3f3; }
header { display: flex; flex-wrap: wrap; align-items: center; gap: .4rem 1rem; padding: .4rem .8rem;
  background: #fff; border-bottom: 1px solid #ccc; }
header h1 { font-size: 1rem; margin: 0 1rem 0 0; font-weight: 600; }
#controls { display: flex; align-items: center; gap: .3rem; }
#controls button, #reset { font: inherit; padding: .15rem .55rem; border: 1px solid #999; border-radius: 3px;
  background: #fafafa; cursor: pointer; }
#controls button:disabled { opacity: .4; cursor: default; }
#play[aria-pressed="true"] { background: #ffe9ec; border-color: var(--hl); }
#slider { width: 12rem; }
#counter { min-width: 6.5rem; font-variant-numeric: tabular-nums; }
#toggles { display: flex; gap: .8rem; border: 0; margin: 0; padding: 0; }
#toggles legend { float: left; margin-right: .4rem; color: #555; }
main { flex: 1; display: flex; min-height: 0; }
#viewport { flex: 1; min-width: 0; background: #fff; overflow: hidden; cursor: grab; touch-action: none; }
#viewport.dragging { cursor: grabbing; }
#viewport svg { display: block; width: 100%%; height: 100%%; }
#protocol { width: 27rem; overflow-y: auto; padding: .6rem .8rem; background: #fff; border-left: 1px solid #ccc; }
#protocol h2 { font-size: .95rem; margin: .2rem 0 .5rem; }
#protocol section { border-left: 3px solid transparent; padding: .1rem .5rem; margin-bottom: .4rem; }
#protocol section.current { border-left-color: var(--hl); background: #fff3f4; }
#protocol section.later { display: none; }
#protocol h3 { font-size: .9rem; margin: 0; }
#protocol pre { white-space: pre-wrap; margin: .1rem 0 0; font: 12px/1.35 ui-monospace, "DejaVu Sans Mono", monospace; }
table.results { border-collapse: collapse; margin: .6rem 0; font-size: 12px; }
table.results caption { text-align: left; font-weight: 600; }
table.results th, table.results td { border: 1px solid #bbb; padding: .1rem .4rem; text-align: right; }
table.results td.fresh { color: var(--hl); font-weight: 600; }
@media screen {
  svg g.step.later, svg g.upto, svg g.detail-step.later { display: none; }
  svg g.upto.now { display: inline; }
  svg g.step.current > g:not(.labels), svg g.step.current g.labels, svg g.step.current g.label { stroke: var(--hl); }
  svg g.step.current .arrowhead { fill: var(--hl); }
  svg g.detail-step.current, svg g.detail-step.current g.label { stroke: var(--hl); }
  html.hide-construction svg g.construction, html.hide-auxiliary svg g.auxiliary,
  html.hide-hidden svg g.hidden, html.hide-recall svg g.recall,
  html.hide-labels svg g.labels { display: none; }
}
@page { size: %(w)smm %(h)smm; margin: 0; }
@media print {
  html, body { height: auto; background: #fff; }
  body { display: block; }
  header, #protocol { display: none; }
  main, #viewport { display: block; overflow: visible; }
  #viewport svg { width: %(w)smm; height: %(h)smm; }
  svg g.upto { display: none; }
  svg g.upto.final { display: inline; }
}
"""

_JS = """
(function () {
  "use strict";
  var root = document.documentElement;
  var svg = document.getElementById("drawing");
  var pace = Number(root.getAttribute("data-pace-ms"));
  var groups = Array.prototype.slice.call(svg.querySelectorAll("g.step"));
  var numbers = groups.map(function (g) { return Number(g.getAttribute("data-step")); });
  var n = numbers.length;
  var uptos = svg.querySelectorAll("g.upto");
  var sections = document.querySelectorAll("#protocol section[data-step]");
  var cells = document.querySelectorAll("#protocol [data-read-step]");
  var slider = document.getElementById("slider");
  var counter = document.getElementById("counter");
  var play = document.getElementById("play");
  var buttons = {};
  ["first", "prev", "next", "last"].forEach(function (id) { buttons[id] = document.getElementById(id); });
  var pos = n;  // 1-based position of the current step in the construction
  var timer = null;

  function show(i) {
    if (n === 0) { return; }
    pos = Math.max(1, Math.min(n, i));
    var cur = numbers[pos - 1];
    groups.forEach(function (g, j) {
      g.classList.toggle("later", j >= pos);
      g.classList.toggle("current", j === pos - 1);
    });
    Array.prototype.forEach.call(svg.querySelectorAll("g.detail-step"), function (g) {
      var k = numbers.indexOf(Number(g.getAttribute("data-step"))) + 1;
      g.classList.toggle("later", k > pos);
      g.classList.toggle("current", k === pos);
    });
    Array.prototype.forEach.call(uptos, function (g) {
      g.classList.toggle("now", Number(g.getAttribute("data-upto")) === cur);
    });
    Array.prototype.forEach.call(sections, function (s) {
      var k = numbers.indexOf(Number(s.getAttribute("data-step"))) + 1;
      s.classList.toggle("later", k > pos);
      s.classList.toggle("current", k === pos);
      if (k === pos && s.scrollIntoView) { s.scrollIntoView({block: "nearest"}); }
    });
    Array.prototype.forEach.call(cells, function (c) {
      var k = numbers.indexOf(Number(c.getAttribute("data-read-step"))) + 1;
      c.textContent = k > 0 && k <= pos ? c.getAttribute("data-value") : "\\u2026";
      c.classList.toggle("fresh", k === pos);
    });
    slider.value = String(pos);
    counter.textContent = "Step " + cur + " (" + pos + " of " + n + ")";
    root.setAttribute("data-current-step", String(cur));
    buttons.first.disabled = buttons.prev.disabled = pos === 1;
    buttons.next.disabled = buttons.last.disabled = pos === n;
    if (history.replaceState) {
      try { history.replaceState(null, "", "#step=" + cur); } catch (e) { /* a sandboxed page */ }
    }
  }

  function stop() {
    if (timer !== null) { clearInterval(timer); timer = null; }
    play.setAttribute("aria-pressed", "false");
    play.textContent = "\\u25B6 Play";
  }
  function toggle() {
    if (timer !== null) { stop(); return; }
    if (pos === n) { show(1); }
    play.setAttribute("aria-pressed", "true");
    play.textContent = "\\u275A\\u275A Pause";
    timer = setInterval(function () { if (pos >= n) { stop(); } else { show(pos + 1); } }, pace);
  }
  function go(i) { stop(); show(i); }

  buttons.first.addEventListener("click", function () { go(1); });
  buttons.prev.addEventListener("click", function () { go(pos - 1); });
  buttons.next.addEventListener("click", function () { go(pos + 1); });
  buttons.last.addEventListener("click", function () { go(n); });
  play.addEventListener("click", toggle);
  slider.addEventListener("input", function () { go(Number(slider.value)); });

  document.addEventListener("keydown", function (e) {
    if (e.altKey || e.ctrlKey || e.metaKey) { return; }
    if (e.target === slider && e.key !== " ") { return; }  // the slider moves itself
    if (e.key === " " && e.target && e.target.type === "checkbox") { return; }  // Space ticks it
    var act = {ArrowLeft: function () { go(pos - 1); }, ArrowRight: function () { go(pos + 1); },
      Home: function () { go(1); }, End: function () { go(n); }, " ": toggle, "0": reset}[e.key];
    if (act) { e.preventDefault(); act(); }
  });
  document.addEventListener("keyup", function (e) {
    // a focused button must not click on Space too; a focused checkbox toggles on Space's keyup
    if (e.key === " " && !(e.target && e.target.type === "checkbox")) { e.preventDefault(); }
  });

  Array.prototype.forEach.call(document.querySelectorAll("input[data-toggle]"), function (box) {
    function apply() { root.classList.toggle("hide-" + box.getAttribute("data-toggle"), !box.checked); }
    box.addEventListener("change", apply);
    apply();
  });

  // zoom and pan: the viewBox, in sheet mm
  var home = svg.getAttribute("viewBox").split(/\\s+/).map(Number);
  var vb = home.slice();
  function setBox(b) { vb = b; svg.setAttribute("viewBox", b.map(function (v) { return +v.toFixed(3); }).join(" ")); }
  function unitsPerPx() { return Math.max(vb[2] / svg.clientWidth, vb[3] / svg.clientHeight); }
  function at(e) {
    var r = svg.getBoundingClientRect(), u = unitsPerPx();
    var cx = vb[0] + vb[2] / 2, cy = vb[1] + vb[3] / 2;
    return [cx + (e.clientX - r.left - r.width / 2) * u, cy + (e.clientY - r.top - r.height / 2) * u];
  }
  function reset() { setBox(home.slice()); }
  var view = document.getElementById("viewport");
  view.addEventListener("wheel", function (e) {
    e.preventDefault();
    var f = Math.exp(Math.max(-0.5, Math.min(0.5, e.deltaY * 0.0015)));
    var w = Math.max(home[2] / 50, Math.min(home[2] * 4, vb[2] * f));
    f = w / vb[2];
    var p = at(e);
    setBox([p[0] - (p[0] - vb[0]) * f, p[1] - (p[1] - vb[1]) * f, vb[2] * f, vb[3] * f]);
  }, {passive: false});
  var drag = null;
  view.addEventListener("pointerdown", function (e) {
    if (e.button !== 0) { return; }
    drag = {x: e.clientX, y: e.clientY, box: vb.slice(), u: unitsPerPx()};
    view.setPointerCapture(e.pointerId);
    view.classList.add("dragging");
  });
  view.addEventListener("pointermove", function (e) {
    if (!drag) { return; }
    setBox([drag.box[0] - (e.clientX - drag.x) * drag.u, drag.box[1] - (e.clientY - drag.y) * drag.u,
      drag.box[2], drag.box[3]]);
  });
  function endDrag() { drag = null; view.classList.remove("dragging"); }
  view.addEventListener("pointerup", endDrag);
  view.addEventListener("pointercancel", endDrag);
  document.getElementById("reset").addEventListener("click", reset);

  // printing: the full plate at scale, whatever the zoom
  var saved = null;
  window.addEventListener("beforeprint", function () { saved = vb.slice(); reset(); });
  window.addEventListener("afterprint", function () { if (saved) { setBox(saved); saved = null; } });

  var m = /^#step=(\\d+)$/.exec(location.hash);
  var start = m ? numbers.indexOf(Number(m[1])) + 1 : 0;
  show(start > 0 ? start : 1);
})();
"""


def player_html(plate: Plate, cache: dict[str, Any] | None = None) -> str:
    """The step player of ``plate`` as one HTML document (see the module docstring); ``cache``
    shares the layout with the other backends of a build."""
    doc = document(plate, cache)[0] if plate.figure is not None else _sheet_doc(plate, cache)
    steps = plate.steps
    n = len(steps)
    last = steps[-1].number if steps else 0
    e = html.escape
    tb = plate.title_block
    title = tb.title or plate.name or "Monge plate"
    css = _CSS % {"hl": HIGHLIGHT, "w": f"{doc.width:g}", "h": f"{doc.height:g}"}
    sections = []
    for s in steps:
        current = ' class="current"' if s.number == last else ""
        sections.append(
            f'<section data-step="{s.number}"{current}>'
            f"<h3>Step {s.number}</h3><pre>{e(protocol([s]))}</pre></section>"
        )
    toggles = "".join(
        f'<label><input type="checkbox" data-toggle="{t}" checked> {t}</label>' for t in TOGGLES
    )
    parts = [
        "<!DOCTYPE html>",
        f'<html lang="en" data-step-count="{n}" data-current-step="{last}" data-pace-ms="{PACE_MS}">',
        "<head>",
        '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f'<meta name="generator" content="{e(_generator())}">',
        f"<title>{e(title)}</title>",
        f"<style>{css}</style>",
        "</head>",
        "<body>",
        "<header>",
        f'<h1 dir="auto">{e(title)}</h1>',  # a right-to-left title reads right to left
        '<nav id="controls" aria-label="Steps">',
        '<button id="first" type="button" title="First step (Home)">&#x21E4;</button>',
        '<button id="prev" type="button" title="Previous step (&#x2190;)">&#x25C0;</button>',
        f'<button id="play" type="button" aria-pressed="false" title="Play, {PACE_MS / 1000:g} s a step (Space)">'
        "&#x25B6; Play</button>",
        '<button id="next" type="button" title="Next step (&#x2192;)">&#x25B6;</button>',
        '<button id="last" type="button" title="Last step (End)">&#x21E5;</button>',
        f'<input id="slider" type="range" min="1" max="{max(n, 1)}" step="1" value="{max(n, 1)}" aria-label="Step">',
        f'<output id="counter" for="slider">Step {last} ({n} of {n})</output>',
        "</nav>",
        f'<fieldset id="toggles"><legend>Show</legend>{toggles}</fieldset>',
        '<button id="reset" type="button" title="Reset zoom and pan (0)">Reset view</button>',
        "</header>",
        "<main>",
        f'<div id="viewport">{_svg(doc)}</div>',
        '<aside id="protocol" aria-label="Construction protocol">',
        f"<h2>Protocol · {e(tb.source or tb.construction or '')}</h2>",
        *sections,
        _results(plate.tables),
        "</aside>",
        "</main>",
        f"<script>{_JS}</script>",
        "</body>",
        "</html>",
        "",
    ]
    return "\n".join(parts)


def _generator() -> str:
    from drafting import __version__

    return f"Monge {__version__}"


def backend(
    plate: Plate,
    stem: str,
    *,
    dpi: float = 150,
    series: bool = False,
    cache: dict[str, Any] | None = None,
) -> dict[str, bytes | str]:
    """``STEM.html``: the step player (it holds every step: ``series`` changes nothing)."""
    _ = dpi, series
    return {f"{stem}.html": player_html(plate, cache)}
