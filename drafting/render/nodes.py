"""Render-model nodes that more than one layout builds (the plate's scene, its detail views)."""

from __future__ import annotations

from drafting.render import model as m
from drafting.sheet import lettering
from drafting.sheet.labels import PlacedLabel


def label_node(lab: PlacedLabel, lid: str, colour: str) -> m.Label:
    bbox = lettering.place(lab.text, lab.x, lab.y, lab.height, "c").bbox
    w = lettering.stroke_width(lab.height) if lab.height < 5 else 0.25
    return m.Label(lid, lab.id, lab.text, lab.x, lab.y, lab.height, bbox, lab.leader, w, colour)
