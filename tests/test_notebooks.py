"""The notebooks of notebooks/ are lessons: their structure is checked, then each runs top to bottom.

A lesson opens with its learning goals, states the thesis's idea with an equation and the section it
comes from, and ends with exercises whose solutions sit in collapsed code cells (JupyterLab hides a cell
whose metadata has ``jupyter.source_hidden``; the ``solution`` tag marks it for these tests, the
``hide-input`` tag collapses it on the documentation site). Every solution ends by asserting its answer
against an independent value, so running the notebook (nbclient, a fresh python3 kernel) checks them.
"""

import ast
import os
import re
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.ipynb"))
IDS = [p.stem for p in NOTEBOOKS]
EXERCISE = re.compile(r"^#{2,4} Exercise \d+\b", re.M)
THESIS = re.compile(r"(Bondyfalat|Richard) \(?(2000|2011)\)?")


def _read(path):
    return nbformat.read(path, as_version=4)


def _python(cell):
    """The cell's source as Python: IPython magics and shell escapes are dropped before parsing."""
    lines = [line for line in cell.source.splitlines() if not line.lstrip().startswith(("%", "!"))]
    return ast.parse("\n".join(lines))


def _ends_with_assert(statements):
    """The last statement is an assert, or a loop/with/if block whose own last statement is one."""
    last = statements[-1]
    if isinstance(last, ast.Assert):
        return True
    if isinstance(last, (ast.For, ast.While, ast.With, ast.If)):
        return _ends_with_assert(last.body)
    return False


def _solutions(notebook):
    return [c for c in notebook.cells if c.cell_type == "code" and "solution" in c.metadata.get("tags", [])]


def test_notebooks_exist():
    assert len(NOTEBOOKS) >= 9, "notebooks/ should hold the nine lessons"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_is_stored_without_outputs(path):
    notebook = _read(path)
    nbformat.validate(notebook)
    dirty = [
        i for i, c in enumerate(notebook.cells) if c.cell_type == "code" and (c.outputs or c.execution_count)
    ]
    assert not dirty, f"{path.name}: cells {dirty} carry outputs; store the notebook without them"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_opens_with_learning_goals(path):
    notebook = _read(path)
    head = [c for c in notebook.cells[:3] if c.cell_type == "markdown"]
    text = "\n".join(c.source for c in head)
    assert text.startswith("# "), f"{path.name}: the first cell should hold the lesson's title"
    assert "Learning goals" in text, f"{path.name}: no 'Learning goals' in the opening cells"
    goals = text.split("Learning goals", 1)[1]
    bullets = re.findall(r"^\s*(?:[-*]|\d+\.) \S", goals, re.M)
    assert len(bullets) >= 2, f"{path.name}: the learning goals should list at least two items"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_states_the_thesis_idea(path):
    markdown = "\n".join(c.source for c in _read(path).cells if c.cell_type == "markdown")
    assert THESIS.search(markdown), f"{path.name}: name the thesis (Bondyfalat 2000 / Richard 2011)"
    assert re.search(r"§|ch\. \d|Part I", markdown), f"{path.name}: name the thesis section"
    assert re.search(r"\$[^$\n]+\$", markdown), f"{path.name}: state the idea with an equation ($...$)"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_exercises_have_hidden_asserting_solutions(path):
    notebook = _read(path)
    exercises, solved = 0, []
    for cell in notebook.cells:
        if cell.cell_type == "markdown" and EXERCISE.search(cell.source):
            exercises += len(EXERCISE.findall(cell.source))
            solved.append(False)
        elif cell.cell_type == "code" and "solution" in cell.metadata.get("tags", []):
            assert solved, f"{path.name}: a solution cell before any exercise"
            solved[-1] = True
    assert exercises >= 2, f"{path.name}: {exercises} exercise(s); a lesson needs at least two"
    assert all(solved), f"{path.name}: every exercise needs a solution cell after it"
    for cell in _solutions(notebook):
        assert cell.metadata.get("jupyter", {}).get("source_hidden") is True, (
            f"{path.name}: solution cell {cell.id} is not collapsed (metadata jupyter.source_hidden)"
        )
        body = _python(cell).body
        assert any(isinstance(n, ast.Assert) for n in ast.walk(ast.Module(body=body, type_ignores=[]))), (
            f"{path.name}: solution cell {cell.id} asserts nothing"
        )
        assert _ends_with_assert(body), f"{path.name}: solution cell {cell.id} should end on an assert"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=IDS)
def test_notebook_runs(path, tmp_path, monkeypatch):
    # The kernel inherits the environment: make sure plots go inline even where CI sets MPLBACKEND=Agg.
    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    # One BLAS thread unless the caller says otherwise: the lessons' matrices are small, and a threaded
    # OpenBLAS on a loaded machine spins (the Kruppa lesson's QR ran 50x slower on 2 threads, 2 busy cores).
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        if name not in os.environ:
            monkeypatch.setenv(name, "1")
    notebook = _read(path)
    client = NotebookClient(
        notebook, timeout=300, kernel_name="python3", resources={"metadata": {"path": tmp_path}}
    )
    client.execute()  # raises CellExecutionError on the first failing cell (a failing assert included)
    errors = [
        o
        for c in notebook.cells
        if c.cell_type == "code"
        for o in c.get("outputs", [])
        if o.output_type == "error"
    ]
    assert not errors
    images = [o for c in notebook.cells for o in c.get("outputs", []) if "image/png" in o.get("data", {})]
    assert images, f"{path.name} shows no plot"
    ran = [c for c in _solutions(notebook) if c.execution_count]
    assert len(ran) == len(_solutions(notebook)), f"{path.name}: not every solution cell was executed"
