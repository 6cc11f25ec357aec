"""Issue 2, must-show 8, and issue 7, must-show 5: every notebook in notebooks/ runs in fast
mode (ROTORCRAFT_FAST=1) within a time limit per cell, headless, and all of them together in
under 2 minutes."""

from __future__ import annotations

import time
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parents[2] / "notebooks").glob("*.ipynb"))
CELL_TIMEOUT_S = 120  # per cell
TOTAL_LIMIT_S = 120.0  # all notebooks together, fast mode, kernel start-up included

# Wall time of each notebook's execution in this session (name -> s), filled by the
# parametrized test and checked by test_notebooks_together_under_limit, which pytest runs after
# them (tests run in file order).
TIMES: dict[str, float] = {}


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_runs_in_fast_mode(path, tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORCRAFT_FAST", "1")
    monkeypatch.setenv("MPLBACKEND", "Agg")
    # Notebooks that use a study module of the repository (notebooks/lv_inflow.ipynb) find it here.
    monkeypatch.setenv("ROTORCRAFT_REPO", str(Path(__file__).resolve().parents[2]))
    nb = nbformat.read(path, as_version=4)
    # Committed without outputs (keeps diffs reviewable).
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), path.name
    client = NotebookClient(nb, timeout=CELL_TIMEOUT_S, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}})
    start = time.perf_counter()
    try:
        client.execute()
    finally:  # a failed notebook's time counts too (the total is still reported)
        TIMES[path.name] = time.perf_counter() - start
        print(f"{path.name}: {TIMES[path.name]:.1f} s")


def test_notebooks_together_under_limit(capsys):
    """Must-show: the notebooks run in the test command in under 2 minutes together."""
    missing = [p.name for p in NOTEBOOKS if p.name not in TIMES]
    if missing:
        pytest.skip(f"not every notebook ran in this session (missing: {', '.join(missing)}); "
                    "run the whole file for the total")
    total = sum(TIMES.values())
    report = "\n".join([f"  {name:<40} {t:6.1f} s" for name, t in TIMES.items()]
                       + [f"  {'total':<40} {total:6.1f} s (limit {TOTAL_LIMIT_S:.0f} s)"])
    with capsys.disabled():
        print(f"\nnotebook times, fast mode:\n{report}")
    assert total < TOTAL_LIMIT_S, f"notebooks took {total:.1f} s together:\n{report}"
