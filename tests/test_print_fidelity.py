"""Print fidelity as readers see it: plate and worksheet PDFs ask to be printed at 100 %, and the
scale bars measure what the README says they do."""

from __future__ import annotations

import io
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from drafting.render.pdf import docs_to_pdf, render_pdf
from drafting.sheet import Sheet, TitleBlock
from plates.catalogue import PLATES

pypdf = pytest.importorskip("pypdf", reason="pypdf (dev extra) reads the PDF back")
README = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")


def _plate(name: str):  # type: ignore[no-untyped-def]
    pdef = PLATES[name]
    c = pdef.construction
    values = dict(c.defaults) if c is not None else {}
    sheet = Sheet(pdef.sheet, pdef.orientation) if pdef.sheet else None  # type: ignore[arg-type]
    return pdef.load()(values, sheet, None, TitleBlock(pdef.title, pdef.name, pdef.source))


def _print_scaling(data: bytes) -> object:
    root = pypdf.PdfReader(io.BytesIO(data)).trailer["/Root"]
    return root["/ViewerPreferences"].get("/PrintScaling")


@pytest.mark.parametrize("name", ["hashish-shebl", "demo", "true-length"])
def test_plate_pdfs_ask_for_100_percent(name: str, tmp_path: Path) -> None:
    data = render_pdf(_plate(name))
    assert _print_scaling(data) == "/None"
    if shutil.which("qpdf"):
        (tmp_path / "p.pdf").write_bytes(data)
        assert (
            subprocess.run(["qpdf", "--check", str(tmp_path / "p.pdf")], capture_output=True).returncode == 0
        )


def test_worksheet_pdfs_ask_for_100_percent() -> None:
    from drafting.render.scene import scene

    assert _print_scaling(docs_to_pdf([scene(_plate("demo"))])) == "/None"


def test_the_hs_scale_bar_is_what_the_readme_says() -> None:
    p = _plate("hashish-shebl")
    assert p.scale_bar is not None
    mm = p.scale.to_sheet(p.scale_bar.model_length)
    assert re.search(rf"{mm:g} mm\s+on the Hashish & Shebl plate", README), mm
    others = [_plate(n) for n in ("demo", "true-length", "skew-lines")]
    assert all(o.scale_bar is not None and o.scale.to_sheet(o.scale_bar.model_length) == 100 for o in others)
