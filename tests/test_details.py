"""Issue 24: the leader measures, read from the SVG as an outside reader would, and ISO detail
views (the SVG contract, the enlarged line work, room clear of the view, --details none)."""

from __future__ import annotations

import itertools
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pytest
from leader_support import svg_measures

from drafting.render.scene import layout_plate
from drafting.render.svg import render_svg
from drafting.sheet import Sheet, TitleBlock
from drafting.sheet.legibility import leader_measures, plate_leader_measures, segments_cross
from plates.catalogue import PLATES
from plates.cli import main

NS = "{http://www.w3.org/2000/svg}"


def _plate(
    name: str, size: str = "A3", orientation: str = "landscape", details: str = "auto", **values: Any
) -> Any:
    from drafting.core.record import replace

    pdef = PLATES[name]
    c = pdef.construction
    vals = dict(c.defaults) if c else {}
    vals.update(values)
    p = pdef.load()(vals, Sheet(size, orientation), None, TitleBlock("t"))  # type: ignore[arg-type]
    return replace(p, details=details)


def _classes(el: ET.Element) -> list[str]:
    return (el.get("class") or "").split()


def _floats(text: str) -> list[float]:
    return [float(t) for t in re.split(r"[ ,]+", text.strip())]


def test_segments_cross_only_properly() -> None:
    assert segments_cross((0, 0, 10, 10), (0, 10, 10, 0))
    assert not segments_cross((0, 0, 10, 10), (10, 10, 20, 0))  # meeting at an end
    assert not segments_cross((0, 0, 10, 0), (0, 1, 10, 1))


def test_the_measures_see_a_crossing_and_a_leader_through_a_label() -> None:
    """The measures can fail: two crossing leaders and a leader through a label are counted."""
    labels = [
        ("a", (0.0, 0.0, 4.0, 3.0), (10.0, 10.0, 4.0, 3.0)),
        ("b", (10.0, 0.0, 14.0, 3.0), (0.0, 10.0, 10.0, 3.0)),
        ("c", (4.5, 4.0, 7.5, 6.0), None),
    ]
    st = leader_measures(labels, [("step 1", 30.0, 30.0, 3.0, (20.0, 20.0, 33.0, 33.0))])
    assert len(st.crossing_pairs) == 1
    assert ("a", "c") in st.through or ("b", "c") in st.through
    assert ("step 1", "step 1") not in st.through
    assert math.isclose(st.longest, math.hypot(13, 13))
    assert not st.clean


@pytest.mark.parametrize("sheet", [("A3", "landscape"), ("A4", "landscape")])
def test_the_hs_plate_has_a_detail_with_its_svg_contract(sheet: tuple[str, str]) -> None:
    p = _plate("hashish-shebl", *sheet)
    layout = layout_plate(p)
    assert layout.details, "the paper's example is crowded round O″: a detail view is expected"
    root = ET.fromstring(render_svg(p, layout))
    details = [g for g in root.iter(NS + "g") if "detail" in _classes(g)]
    marks = {g.get("data-detail"): g for g in root.iter(NS + "g") if "detail-mark" in _classes(g)}
    assert details
    for g in details:
        letter = g.get("data-detail")
        assert letter and letter.isupper()
        k, one = (int(v) for v in (g.get("data-scale") or "").split(":"))
        assert one == 1 and k in (2, 5, 10, 20, 50)
        _ = _floats(g.get("data-centre") or "")
        sx, sy = _floats(g.get("data-source-centre") or "")
        R = float(g.get("data-radius") or 0)
        frames = [c for c in g.iter(NS + "circle") if "detail-frame" in _classes(c)]
        assert len(frames) == 1 and math.isclose(float(frames[0].get("r") or 0), R, abs_tol=1e-3)
        mark = marks[letter]
        mx, my = _floats(mark.get("data-centre") or "")
        r = float(mark.get("data-radius") or 0)
        assert (mx, my) == (sx, sy) and math.isclose(r * k, R, rel_tol=1e-3, abs_tol=2e-3)
        assert [lab for lab in g.iter(NS + "g") if "label" in _classes(lab)], (
            "the region's labels are in the detail"
        )


def _svg(p: Any) -> str:
    from drafting.render.svg import render_svg as rs

    return rs(p)


def _view_segments(p: Any) -> list[tuple[tuple[float, float], tuple[float, float]]]:
    from drafting.sheet.labels import shape_coords

    out = []
    for s in p.steps:
        for e in s.elements:
            if e.fill is None:
                for pl in shape_coords(e.shape, p.area):
                    out += list(itertools.pairwise(pl))
    return out


def _point_seg(px: float, py: float, a: tuple[float, float], b: tuple[float, float]) -> float:
    dx, dy = b[0] - a[0], b[1] - a[1]
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((px - a[0]) * dx + (py - a[1]) * dy) / L2))
    return math.hypot(a[0] + t * dx - px, a[1] + t * dy - py)


def test_a_details_line_work_is_the_views_enlarged_and_sits_clear_of_it() -> None:
    from drafting.core.geometry import Arc, Circle, Ellipse
    from drafting.sheet.labels import shape_coords

    p = _plate("hashish-shebl")
    layout = layout_plate(p)
    by_id = {e.id: e for s in p.steps for e in s.elements}
    view = _view_segments(p)
    for plan in layout.details:
        d = plan.detail
        k, (cx, cy), (sx, sy) = d.k, d.centre, d.source
        assert plan.lines
        for eid, chains, pts in plan.lines:
            e = by_id[eid]
            if isinstance(e.shape, (Circle, Arc, Ellipse)):
                # the true curve: sampled finely on the view
                fine = []
                if isinstance(e.shape, Ellipse):
                    fine = [(q.x, q.y) for q in (e.shape.at(2 * math.pi * i / 4000) for i in range(4001))]
                else:
                    c0, r0 = e.shape.center, e.shape.radius
                    fine = [
                        (
                            c0.x + r0 * math.cos(2 * math.pi * i / 4000),
                            c0.y - r0 * math.sin(2 * math.pi * i / 4000),
                        )
                        for i in range(4001)
                    ]
                segs = list(itertools.pairwise(fine))
            else:
                segs = [s for pl in shape_coords(e.shape, p.area) for s in itertools.pairwise(pl)]
            for chain in chains:
                for x, y in chain:
                    assert math.hypot(x - cx, y - cy) <= d.radius + 1e-6  # clipped to the circle
                    vx, vy = sx + (x - cx) / k, sy + (y - cy) / k  # back on the view
                    dist = min(_point_seg(vx, vy, a, b) for a, b in segs)
                    assert dist <= 0.05, (eid, dist)
            for x, y in pts:
                e_pt = e.shape
                assert math.hypot(sx + (x - cx) / k - e_pt.x, sy + (y - cy) / k - e_pt.y) < 1e-6
        # no line of the view passes through the detail's circle
        assert all(_point_seg(cx, cy, a, b) > d.radius for a, b in view), (
            "a line of the view runs through the detail"
        )


def test_details_none_keeps_every_label_the_detailed_plate_has() -> None:
    with_d = _plate("hashish-shebl")
    without = _plate("hashish-shebl", details="none")
    lay_d, lay_n = layout_plate(with_d), layout_plate(without)
    assert lay_d.details and not lay_n.details
    ids_d = set(lay_d.labels) | {lab.id for pl in lay_d.details for lab in pl.labels}
    ids_d = {i for i in ids_d if not i.startswith("detail-")}
    assert ids_d == set(lay_n.labels)
    steps_d = {mk.step for mk in (lay_d.step_numbers or ())} | {
        mk.step for pl in lay_d.details for mk in pl.markers
    }
    assert steps_d == {mk.step for mk in without.step_numbers}


def test_the_svg_measures_agree_with_the_layouts() -> None:
    p = _plate("hashish-shebl")
    layout = layout_plate(p)
    a = plate_leader_measures(p, layout)
    b = svg_measures(_svg(p))
    assert len(a.leaders) == len(b.leaders)
    assert math.isclose(a.mean, b.mean, abs_tol=1e-3) and math.isclose(a.longest, b.longest, abs_tol=1e-3)
    assert len(a.crossing_pairs) == len(b.crossing_pairs)


def test_the_hs_plate_on_a3_has_no_leader_crossing_nor_contact() -> None:
    p = _plate("hashish-shebl")
    st = plate_leader_measures(p, layout_plate(p))
    assert st.contacts == 0 and st.crossed == 0
    assert not st.crossing_pairs and not st.through
    assert st.longest <= 25.0, st.longest


def test_build_details_none_and_report(tmp_path: Path) -> None:
    import json

    assert main(["build", "hashish-shebl", "--format", "svg", "--report", "--out", str(tmp_path)]) == 0
    rep = json.loads((tmp_path / "hashish-shebl-report.json").read_text())
    assert rep["details"] and rep["details"][0]["scale"].endswith(":1") and rep["details"][0]["reason"]
    assert "leader_crossings" in rep and "mean_leader_mm" in rep
    out = tmp_path / "none"
    assert main(["build", "hashish-shebl", "--format", "svg", "--details", "none", "--out", str(out)]) == 0
    assert 'class="detail"' not in (out / "hashish-shebl.svg").read_text()
    assert 'class="detail"' in (tmp_path / "hashish-shebl.svg").read_text()


def test_a_scale_below_1_to_1_is_said_on_stderr(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    crowded = ["--param", "nu=67.3", "--param", "phi=49.0", "--param", "P=31.7,36.7,32.1"]
    crowded += ["--param", "Z0=38.8", "--param", "xy=-9.6,-17.4"]
    args = ["build", "hashish-shebl", *crowded, "--sheet", "A4", "--format", "svg", "--out", str(tmp_path)]
    assert main(args) == 0
    assert "drawn at 1:2 on A4 landscape" in capsys.readouterr().err
    assert main(["build", "hashish-shebl", "--sheet", "A4", "--format", "svg", "--out", str(tmp_path)]) == 0
    assert "drawn at" not in capsys.readouterr().err  # the paper's example: 1:1 on A4


@pytest.mark.parametrize("sheet", [("A3", "landscape"), ("A4", "landscape"), ("A4", "portrait")])
def test_random_hs_configurations_keep_labels_and_leaders_clear(sheet: tuple[str, str]) -> None:
    """Hypothesis-drawn valid configurations (the worksheet sampler, ν + φ > 90°): no label
    touches another, none is crossed by line work or a leader, no leader runs through a label or
    a step number (issue 24's hard goals; its leader lengths are in benchmarks/measure_leaders.py)."""
    import random

    from hypothesis import given, settings
    from hypothesis import strategies as st

    from constructions.hashish_shebl import HASHISH_SHEBL

    @given(st.integers(0, 10**6))
    @settings(max_examples=4, deadline=None)
    def check(seed: int) -> None:
        values = HASHISH_SHEBL.sample(random.Random(seed))  # type: ignore[misc]
        assert values["nu"] + values["phi"] > 90
        p = _plate("hashish-shebl", *sheet, **values)
        st_ = plate_leader_measures(p, layout_plate(p))
        assert st_.contacts == 0 and st_.crossed == 0, (seed, st_.contacts, st_.crossed)
        assert not st_.through, (seed, st_.through)

    check()
