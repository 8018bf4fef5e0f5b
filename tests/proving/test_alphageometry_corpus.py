"""JGEX-AG-231: every problem read, drawn and translated; the goal on each figure; false variants;
the command line (``symnum prove --ag``), ``.thm`` conversion and the executors."""

import json
import math

import pytest

from symnum.proving.alphageometry import sketch as S
from symnum.proving.alphageometry.corpus import (
    FALSE_TOL,
    HOLD_TOL,
    degenerate_goal,
    false_variant,
    goal_residual,
    load,
    prepare,
    prepare_all,
    run_ag,
)
from symnum.proving.alphageometry.reader import short_name
from symnum.proving.alphageometry.translate import FIT_TOL
from symnum.proving.methods import prove_wu
from symnum.proving.runner import run_jobs
from symnum.proving.statement import format_statement, parse_statement


@pytest.fixture(scope="module")
def corpus():
    problems, defs = load()
    return prepare_all(problems, defs, branches=False)


def test_every_problem_is_read_and_drawn_and_the_goal_holds_on_its_figure(corpus):
    assert len(corpus) == 231
    for prep in corpus:
        p = prep.problem
        fig = prep.translation.figure if prep.translation else S.draw(p, load()[1])
        assert fig.goal_residual <= HOLD_TOL, p.name
        assert set(fig.points) == set(p.points)


def test_every_problem_is_translated_onto_its_figure(corpus):
    untranslated = {short_name(p.problem): p.unsupported for p in corpus if p.translation is None}
    assert untranslated == {}
    for prep in corpus:
        if prep.translation is not None:
            assert prep.translation.mismatch <= FIT_TOL, prep.name
            assert prep.goal_residual <= HOLD_TOL, prep.name  # the goal on the statement's own instance


def test_every_translated_problem_has_a_false_variant_false_on_the_figure(corpus):
    for prep in corpus:
        if prep.translation is None:
            continue
        goal, st = false_variant(prep)
        assert st.expect is False and goal != prep.problem.goal and not degenerate_goal(goal)
        assert goal_residual(st, goal, prep.translation.names) > FALSE_TOL, prep.name
    # a sample of the variants: no method proves them (the full run is benchmarks/alphageometry.py)
    sample = [p for p in corpus if p.translation is not None][::21]
    rep = run_ag(sample, methods=("wu", "area", "groebner"), timeout=20, variants=True)
    assert rep["variants"]["count"] == len(sample)
    assert all(
        v["statement_residual"] > FALSE_TOL for v in (r["figure"] for r in rep["variants"]["statements"])
    )
    assert rep["variants"]["proved"] == {"wu": 0, "area": 0, "groebner": 0}
    assert rep["problems"]["figure_conflicts"] == 0  # no method said "proved" before the figure's guard
    assert rep["summary"]["wu"]["proved"] == len(sample)


def test_thm_conversion_round_trips(corpus, tmp_path):
    from symnum.proving.alphageometry.cli import thm_files

    sample = [p for p in corpus if p.translation is not None][::29]
    written, skipped = thm_files(sample, tmp_path)
    assert len(written) == len(sample) and not skipped
    for path, prep in zip(written, sample, strict=True):
        back = parse_statement(path.read_text(), path)
        assert format_statement(back) == format_statement(prep.statement)
        assert prove_wu(back).status == "proved", path


def test_the_executors_give_the_same_results(corpus):
    sample = [p.statement for p in corpus if p.translation is not None][:3]
    jobs = [(st, m, 20) for st in sample for m in ("wu", "binomial")]
    local = [p.status for p in run_jobs(jobs)]
    pooled = [p.status for p in run_jobs(jobs, workers=2)]
    assert local == pooled == ["proved", "unknown"] * 3


def _cli(capsys, *args):
    from symnum.cli import main

    code = main(["prove", *args])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_command_line(tmp_path, capsys):
    out = tmp_path / "ag.json"
    name = "complete_016_7_Book_00EE_06_E051-32"
    code, stdout, err = _cli(capsys, "--ag", "ag:jgex", "--only", name, "--method", "wu", "--method", "area",
                             "--json", str(out), "--quiet")  # fmt: skip
    assert code == 0, err
    assert (
        "proved by some algebraic method: 1/1" in stdout
        and "unsupported constructions and goals: none" in stdout
    )
    rep = json.loads(out.read_text())
    row = rep["statements"][0]
    assert row["problem"] == name and row["methods"]["wu"]["status"] == "proved"
    assert row["branch"]["kind"] == "figure's component" and row["figure"]["goal_residual"] < 1e-9
    code, stdout, _ = _cli(capsys, "--ag", "ag:jgex", "--only", name, "--to-thm", str(tmp_path / "thm"))
    assert code == 0 and (tmp_path / "thm" / f"{name}.thm").exists()
    for bad, words in (
        (["--ag", "ag:jgex", "--only", "nope"], "no problem named nope"),
        (["--corpus", "--only", "x"], "--only goes with --ag"),
        (["--ag", "ag:nope"], "unknown corpus"),
        (["--ag", "ag:jgex", "--workers", "0"], "--workers must be at least 1"),
    ):
        code, _, err = _cli(capsys, *bad)
        assert code == 2 and words in err, err


def test_an_unreadable_problem_file_is_reported(tmp_path, capsys):
    bad = tmp_path / "bad.txt"
    bad.write_text("p\na b = segment a b; c = nothing c ? coll a b c\n")
    code, _, err = _cli(capsys, "--ag", str(bad))
    assert code == 2 and "bad.txt:2: unknown construction 'nothing'" in err


def test_a_problem_not_translated_is_listed_with_its_construction(monkeypatch):
    import importlib

    T = importlib.import_module("symnum.proving.alphageometry.translate")

    def refuse(e, m, outs):
        raise T.Untranslatable("trisect: refused for this test")

    monkeypatch.setitem(T.EMITTERS, "trisect", refuse)
    problems, defs = load(only=["morley"])
    rep = run_ag([prepare(problems[0], defs)], methods=("wu",), timeout=5)
    assert rep["unsupported"] == {"trisect": 1}
    assert rep["unproved"][0]["reason"].startswith("not translated: trisect")
    assert rep["statements"][0]["methods"]["wu"]["status"] == "error"


@pytest.mark.slow
def test_wu_on_the_whole_corpus(corpus):
    """The benchmark's claim in a test: Wu proves at least 200 problems (benchmarks/alphageometry.py)."""
    rep = run_ag(corpus, methods=("wu",), timeout=60)
    assert rep["summary"]["wu"]["proved"] >= 200
    assert rep["problems"]["figure_conflicts"] == 0


def test_corpus_and_gclc_runs_take_workers():
    from symnum.proving.gclc import read_gclc_text
    from symnum.proving.gclc_report import run_gclc
    from symnum.proving.runner import load_corpus, run_corpus

    statements = load_corpus()[:4]
    local = run_corpus(("wu", "area"), 10, statements)
    pooled = run_corpus(("wu", "area"), 10, statements, workers=2)
    status = [[r["methods"][m]["status"] for m in ("wu", "area")] for r in local]
    assert status == [[r["methods"][m]["status"] for m in ("wu", "area")] for r in pooled]
    text = "point A 0 0\npoint B 4 0\npoint C 1 3\nmidpoint M A B\nmidpoint N A C\n"
    th = read_gclc_text(text + "% prove { parallel M N B C }\n% prove { collinear A M B }\n", path="two.gcl")
    rep = run_gclc([th, th], ("wu",), 10, workers=2)
    assert [t["methods"]["wu"]["status"] for t in rep["theorems"]] == ["proved", "proved"]
    assert len(rep["statements"]) == 4


@pytest.mark.slow
def test_a_dask_cluster_gives_the_same_results(corpus):
    distributed = pytest.importorskip("distributed")
    sample = [p.statement for p in corpus if p.translation is not None][:2]
    jobs = [(st, m, 20) for st in sample for m in ("wu", "area")]
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:  # fmt: skip
        remote = [p.status for p in run_jobs(jobs, address=cluster.scheduler_address)]
    assert remote == [p.status for p in run_jobs(jobs)]


def test_vacuous_goals_are_not_variants():
    from symnum.proving.alphageometry.reader import Construction

    assert degenerate_goal(Construction("perp", ("a", "a", "b", "c")))
    assert degenerate_goal(Construction("coll", ("a", "b", "a")))
    assert degenerate_goal(Construction("simtri", ("a", "b", "a", "c", "d", "e")))
    assert not degenerate_goal(Construction("eqangle", ("a", "b", "a", "c", "d", "e", "d", "f")))
    assert math.isnan(S.residual("perp", [0j, 0j, 1j, 2j]))
