"""examples/tour.ipynb runs in a real Jupyter kernel (nbclient + ipykernel): it builds a plate,
shows it inline (its ``image/svg+xml`` output is the plate's SVG), changes a parameter, runs the
Monte Carlo and saves a PDF."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TOUR = ROOT / "examples" / "tour.ipynb"

nbformat = pytest.importorskip("nbformat", reason="nbformat is a dev dependency (pip install -e '.[dev]')")
nbclient = pytest.importorskip("nbclient", reason="nbclient is a dev dependency (pip install -e '.[dev]')")
pytest.importorskip("ipykernel", reason="ipykernel is a dev dependency (pip install -e '.[dev]')")


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # jupyter_client's own, not Monge's
@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_the_tour_runs_in_a_kernel(tmp_path: Path) -> None:
    work = tmp_path / "tour.ipynb"
    shutil.copy(TOUR, work)
    nb = nbformat.read(work, as_version=4)
    client = nbclient.NotebookClient(
        nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    )
    client.execute()
    outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
    assert not [o for o in outputs if o.output_type == "error"]
    shown = [o for o in outputs if o.output_type == "execute_result" and "image/svg+xml" in o.data]
    from plates import api

    assert shown and shown[0].data["image/svg+xml"] == api.make("hashish-shebl").svg()
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "σ" in text or "pencil" in text.lower()
    assert (tmp_path / "hashish-shebl.pdf").read_bytes().startswith(b"%PDF")
