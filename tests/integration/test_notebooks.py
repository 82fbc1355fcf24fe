"""The jupytext notebooks run top to bottom (executed with nbmake's engine, nbclient) and show
their figures inline, as they do in Jupyter."""

import re
from pathlib import Path

import jupytext
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).parents[2] / "notebooks").glob("*.py"))
MAKES_A_FIGURE = re.compile(r"^(?!\s).*(plt\.subplots\(|_figure\()", re.MULTILINE)
"""a figure made at the top level of a cell (not inside a branch or a loop)"""


def test_every_notebook_is_collected():
    assert {p.stem for p in NOTEBOOKS} >= {"manoeuvres", "pt91_obstacle", "sedan_model",
                                           "tmeasy_tyre", "validation"}


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_executes_and_shows_its_figures(path, tmp_path):
    nb = jupytext.read(path)
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(tmp_path)}}).execute()
    code = [c for c in nb.cells if c.cell_type == "code"]
    errors = [o for c in code for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors
    without_figure = [c.source.splitlines()[0] for c in code if MAKES_A_FIGURE.search(c.source)
                      and not any("image/png" in o.get("data", {}) for o in c.outputs)]
    assert without_figure == []  # each of these cells shows its figure inline
    assert sorted(p.name for p in tmp_path.iterdir() if p.name != "validation_report") == []
