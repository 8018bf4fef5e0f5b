"""The main job on the real papers/ folder: every registered item runs, no check fails whatever the item's
kind, and every documented difference is listed in the summary.

Run through the installed `symnum` entry point, as the README's main-job command does.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

from symnum.reproduce import load_expected

PAPERS = Path(__file__).resolve().parents[1] / "papers"


def symnum_command():
    """The `symnum` script of the running interpreter's environment (the one pip installed)."""
    script = Path(sys.executable).with_name("symnum")
    return [str(script)] if script.exists() else [sys.executable, "-m", "symnum.cli"]


def test_every_expected_file_is_valid():
    files = sorted(PAPERS.glob("*/expected.toml"))
    assert {f.parent.name for f in files} == {"bondyfalat2000", "richard2011", "gclc-corpus", "alphageometry"}
    for path in files:
        assert load_expected(path)["thesis"] == path.parent.name


def test_symnum_reproduce_all_quick(tmp_path):
    report = tmp_path / "report.json"
    cmd = [*symnum_command(), "reproduce", "--all", "--quick", "--json", str(report)]
    # one BLAS thread per process: the items' matrices are small, and on a shared machine threads contend
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env)
    assert done.returncode == 0, done.stdout + done.stderr
    items = json.loads(report.read_text())["items"]
    assert items, "no item is registered"
    assert all(it["verdict"] == "pass" for it in items), done.stdout
    known = [(it["id"], c["name"]) for it in items for c in it["checks"] if c["status"] == "known"]
    assert known, "the theses' known differences are documented, not hidden"
    summary = done.stdout[done.stdout.index("known differences (expected_difference") :]
    assert all(f"{i} {name}: " in summary for i, name in known)
    assert "richard2011:fig-1.4" in done.stdout
    assert (PAPERS / "richard2011" / "out" / "fig-1.4.png").stat().st_size > 0


def test_unknown_id_suggests_closest():
    done = subprocess.run(
        [*symnum_command(), "reproduce", "richard2011:fig-14"], capture_output=True, text=True
    )
    assert done.returncode == 2
    assert "richard2011:fig-1.4" in done.stderr
