"""Issue 24's measures read from a plate's SVG, as an outside reader (plate-lint) reads them:
labels by their ``data-bbox``, step numbers by their circle, leaders by ``line.leader`` in
either (:func:`svg_measures`); and the gaps between labels and step numbers (:func:`svg_contacts`)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from typing import Any

from drafting.sheet.legibility import MIN_GAP, LeaderStats, leader_measures

NS = "{http://www.w3.org/2000/svg}"


def _classes(el: ET.Element) -> list[str]:
    return (el.get("class") or "").split()


def _floats(text: str) -> list[float]:
    return [float(t) for t in re.split(r"[ ,]+", text.strip())]


def svg_parts(svg: str) -> tuple[list[Any], list[Any]]:
    """(labels, step numbers) of an SVG: (id, box (x0, y0, x1, y1), leader) and (id, cx, cy, r,
    leader), leaders as (x1, y1, x2, y2) or ``None``."""
    root = ET.fromstring(svg)
    labels: list[Any] = []
    markers: list[Any] = []
    for g in root.iter(NS + "g"):
        cls = _classes(g)
        line = g.find(NS + "line")
        seg = None
        if line is not None and "leader" in _classes(line):
            seg = tuple(float(line.get(k) or 0) for k in ("x1", "y1", "x2", "y2"))
        if "label" in cls and g.get("data-bbox"):
            x, y, w, h = _floats(g.get("data-bbox") or "")
            labels.append((g.get("id") or "", (x, y, x + w, y + h), seg))
        elif "step-number" in cls:
            c = g.find(NS + "circle")
            assert c is not None
            markers.append(
                (
                    g.get("id") or "",
                    float(c.get("cx") or 0),
                    float(c.get("cy") or 0),
                    float(c.get("r") or 0),
                    seg,
                )
            )
    return labels, markers


def svg_measures(svg: str) -> LeaderStats:
    """The leader measures (:func:`drafting.sheet.legibility.leader_measures`) read back from an SVG,
    with its contacts (:func:`svg_contacts`)."""
    labels, markers = svg_parts(svg)
    return leader_measures(labels, markers, len(svg_contacts(labels, markers)))


def _box_gap(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    dx = max(b[0] - a[2], a[0] - b[2], 0.0)
    dy = max(b[1] - a[3], a[1] - b[3], 0.0)
    if dx == 0.0 and dy == 0.0:
        return -min(a[2] - b[0], b[2] - a[0], a[3] - b[1], b[3] - a[1])
    return float((dx * dx + dy * dy) ** 0.5)


def svg_contacts(labels: list[Any], markers: list[Any]) -> list[tuple[str, str, float]]:
    """Pairs of labels, a label and a step number, or two step numbers closer than
    :data:`drafting.sheet.legibility.MIN_GAP` mm (a step number is its circle)."""
    out = []
    for i, (na, ba, _) in enumerate(labels):
        for nb, bb, _ in labels[i + 1 :]:
            if (g := _box_gap(ba, bb)) < MIN_GAP:
                out.append((na, nb, g))
    for nm, cx, cy, r, _ in markers:
        for nl, b, _ in labels:
            dx, dy = max(b[0] - cx, 0.0, cx - b[2]), max(b[1] - cy, 0.0, cy - b[3])
            if (g := (dx * dx + dy * dy) ** 0.5 - r) < MIN_GAP:
                out.append((nm, nl, g))
    for i, (na, ax, ay, ra, _) in enumerate(markers):
        for nb, bx, by, rb, _ in markers[i + 1 :]:
            if (g := ((ax - bx) ** 2 + (ay - by) ** 2) ** 0.5 - ra - rb) < MIN_GAP:
                out.append((na, nb, g))
    return out
