"""The outside corpora ship with the package (issue 19 item 1): named, found without ../shared."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from symnum.proving.corpora import (
    CorpusNotFoundError,
    corpus_names,
    corpus_path,
    family_dir,
    is_corpus_name,
)
from symnum.proving.gclc import gclc_paths

PACKAGE = Path(__file__).resolve().parents[2] / "symnum" / "proving" / "corpora"


@pytest.fixture
def no_override(monkeypatch):
    monkeypatch.delenv("SYMNUM_GCLC", raising=False)
    monkeypatch.delenv("SYMNUM_AG", raising=False)


def test_packaged_copies_are_inside_the_package(no_override):
    for family in ("gclc", "ag"):
        folder = family_dir(family).resolve()
        assert PACKAGE.resolve() in folder.parents, folder
        assert (folder / "README.md").is_file()
        assert any(folder.glob("LICENSE*"))


def test_named_corpora_hold_what_their_projects_published(no_override):
    assert len(gclc_paths("gclc:GoranPredovicCollection")) == 104
    assert len(gclc_paths("gclc:samples_prover")) == 104 + 3 + 8
    jgex = corpus_path("ag:jgex").read_text().splitlines()
    assert len(jgex) == 2 * 231
    assert all(" ? " in line for line in jgex[1::2])
    defs = corpus_path("ag:defs").read_text()
    assert "\nfoot x a b c\n" in defs


def test_readmes_state_origin_commit_and_licence(no_override):
    gclc = (family_dir("gclc") / "README.md").read_text()
    assert "8f73a5d7" in gclc and "MIT" in gclc
    ag = (family_dir("ag") / "README.md").read_text()
    assert "6777cb586cbb46beed28db12dc72c69770b68337" in ag and "CC-BY" in ag


def test_unknown_name_lists_the_known_ones():
    with pytest.raises(CorpusNotFoundError, match="gclc:GoranPredovicCollection"):
        corpus_path("gclc:NoSuchCollection")
    with pytest.raises(CorpusNotFoundError, match="unknown corpus family"):
        family_dir("geogebra")
    assert not is_corpus_name("C:/theorems") and not is_corpus_name("some/dir")
    assert all(is_corpus_name(n) for n in corpus_names())


def test_environment_variable_points_elsewhere(tmp_path, monkeypatch):
    (tmp_path / "GoranPredovicCollection").mkdir()
    monkeypatch.setenv("SYMNUM_GCLC", str(tmp_path))
    assert corpus_path("gclc:GoranPredovicCollection") == tmp_path / "GoranPredovicCollection"
    monkeypatch.setenv("SYMNUM_AG", str(tmp_path / "missing"))
    with pytest.raises(CorpusNotFoundError, match=r"\$SYMNUM_AG"):
        corpus_path("ag:jgex")


def _symnum(*args, cwd):
    env = {k: v for k, v in os.environ.items() if k not in ("SYMNUM_GCLC", "SYMNUM_AG")}
    script = Path(sys.executable).with_name("symnum")
    cmd = [str(script)] if script.exists() else [sys.executable, "-m", "symnum.cli"]
    return subprocess.run([*cmd, *args], capture_output=True, text=True, cwd=cwd, env=env, timeout=600)


def test_prove_a_shipped_corpus_by_name_from_outside_the_clone(tmp_path):
    done = _symnum("prove", "--gclc", "gclc:other_samples", "--method", "wu", cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "thm_Pappus" in done.stdout and "proved" in done.stdout


def test_prove_unknown_corpus_is_a_usage_error(tmp_path):
    done = _symnum("prove", "--gclc", "gclc:nope", cwd=tmp_path)
    assert done.returncode == 2
    assert "unknown corpus 'gclc:nope'" in done.stderr


@pytest.mark.slow
def test_prove_the_whole_collection_by_name_from_outside_the_clone(tmp_path):
    done = _symnum("prove", "--gclc", "gclc:GoranPredovicCollection", "--method", "wu", cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr
    rows = [line for line in done.stdout.splitlines() if line.startswith("thm_")]
    assert len(rows) == 104 and rows[0].startswith("thm_0010_Ceva")
