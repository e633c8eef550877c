"""Detail views in the render model: each detail an ordinary group of model elements, so that
every backend draws it as it draws the rest.

The detail (``Layer`` kind ``"detail"``; in SVG ``<g class="detail" data-detail="A"
data-scale="5:1" data-centre="x,y" data-source-centre="x,y" data-radius="R">``) holds one
sub-layer per step and line class (``class="<line class> detail-step"``, ``data-step``: the
step series and the HTML player show a step's part only from that step on), its frame circle
(``class="detail-frame"``, thin continuous), its caption ``A (5:1)`` and its labels and step
numbers as elsewhere. The mark on the view is ``<g class="detail-mark" data-detail="A"
data-centre="x,y" data-radius="r">``: a thin continuous circle and the detail's letter.
"""

from __future__ import annotations

from drafting.render import model as m
from drafting.render.style import (
    CLASS_ORDER,
    COLOURS,
    HIGHLIGHT,
    LABEL_COLOUR,
    MARKER_RADIUS,
    dash_array,
    weight,
)
from drafting.sheet import Lettering, lettering
from drafting.sheet.detail_plan import DetailPlan
from drafting.sheet.details import CAPTION_GAP, CAPTION_H
from drafting.sheet.plate import Plate
from drafting.tools.steps import LineClass


def _f3(v: float) -> str:
    s = f"{v:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def detail_layer(plan: DetailPlan, plate: Plate, layout: object) -> m.Layer:
    """One detail view as a model layer (see the module docstring)."""
    from drafting.render.nodes import label_node

    d = plan.detail
    lw = plate.line_width
    thin = lw / 2
    letter = d.letter
    present = {s.number: s for s in plate.steps}
    cls_of = {e.id: (e.cls, e.step) for s in plate.steps for e in s.elements}
    groups: dict[tuple[int, LineClass], list[object]] = {}
    for eid, chains, pts in plan.lines:
        got = cls_of.get(eid)
        if got is None:
            continue
        cls, step = got
        items = groups.setdefault((step, cls), [])
        for k, chain in enumerate(chains):
            items.append(
                m.Poly(
                    f"detail-{letter}-{eid}-{k + 1}", (), tuple((round(x, 3), round(y, 3)) for x, y in chain)
                )
            )
        for k, (x, y) in enumerate(pts):
            items.append(m.Mark(f"detail-{letter}-{eid}-p{k + 1}", (), x, y, cls is LineClass.RESULT, thin))
    order = {c: i for i, c in enumerate(CLASS_ORDER)}
    layers: list[object] = []
    for (step, cls), items in sorted(groups.items(), key=lambda kv: (kv[0][0], order.get(kv[0][1], 99))):
        hl = plate.highlight_step == step
        colour = HIGHLIGHT if hl else COLOURS[cls]
        layers.append(
            m.Layer(
                "class",
                (
                    ("id", f"detail-{letter}-step-{step}-{cls.value}"),
                    ("class", f"{cls.value} detail-step"),
                    ("data-step", str(step)),
                ),
                tuple(items),
                m.Style(colour, weight(cls, lw), dash_array(cls, lw)),
                None,
                cls.value,
            )
        )
    (cx, cy), R = d.centre, d.radius
    frame = m.Circle(f"detail-{letter}-frame", (("class", "detail-frame"),), (cx, cy), R)
    caption = f"{letter} ({d.scale_text})"
    w = lettering.advance(caption, CAPTION_H)
    cap = Lettering(caption, cx - w / 2, cy - R - CAPTION_GAP, CAPTION_H)
    layers.append(
        m.Layer(
            "frame",
            (("id", f"detail-{letter}-frame-layer"), ("class", "detail-frame-layer")),
            (frame, cap),
            m.Style(LABEL_COLOUR, thin),
        )
    )
    by_step: dict[int, list[object]] = {}
    for lab in plan.labels:
        got = cls_of.get(lab.id)
        if got is not None and got[1] in present:
            step = got[1]
            colour = HIGHLIGHT if plate.highlight_step == step else LABEL_COLOUR
            by_step.setdefault(step, []).append(label_node(lab, f"detail-{letter}-label-{lab.id}", colour))
    for k, mk in enumerate(plan.markers):
        if mk.step in present:
            by_step.setdefault(mk.step, []).append(
                m.Marker(
                    f"detail-{letter}-step-number-{mk.step}-{k + 1}",
                    mk.step,
                    mk.x,
                    mk.y,
                    MARKER_RADIUS,
                    thin,
                    mk.leader,
                )
            )
    for step in sorted(by_step):
        colour = HIGHLIGHT if plate.highlight_step == step else LABEL_COLOUR
        layers.append(
            m.Layer(
                "labels",
                (
                    ("id", f"detail-{letter}-step-{step}-labels"),
                    ("class", "labels detail-step"),
                    ("data-step", str(step)),
                ),
                tuple(by_step[step]),
                m.Style(colour),
                None,
            )
        )
    attrs = (
        ("id", f"detail-{letter}"),
        ("class", "detail"),
        ("data-detail", letter),
        ("data-scale", d.scale_text),
        ("data-centre", f"{_f3(cx)},{_f3(cy)}"),
        ("data-source-centre", f"{_f3(d.source[0])},{_f3(d.source[1])}"),
        ("data-radius", _f3(R)),
        ("data-reason", d.reason),
    )
    return m.Layer("detail", attrs, tuple(layers), tail="\n", title=f"Detail {caption}")


def mark_layer(plan: DetailPlan, plate: Plate, layout: object) -> m.Layer:
    """The detail's mark on the view: a thin continuous circle round the region, its letter."""
    from drafting.render.nodes import label_node

    d = plan.detail
    thin = plate.line_width / 2
    items: list[object] = [m.Circle(f"detail-mark-{d.letter}-circle", (), d.source, d.r)]
    lab = next((x for x in getattr(layout, "marks", ()) if x.id == f"detail-{d.letter}"), None)
    if lab is not None:
        items.append(label_node(lab, f"detail-mark-{d.letter}-letter", LABEL_COLOUR))
    attrs = (
        ("id", f"detail-mark-{d.letter}"),
        ("class", "detail-mark"),
        ("data-detail", d.letter),
        ("data-centre", f"{_f3(d.source[0])},{_f3(d.source[1])}"),
        ("data-radius", _f3(d.r)),
    )
    return m.Layer("detail-mark", attrs, tuple(items), m.Style(LABEL_COLOUR, thin), tail="\n")
