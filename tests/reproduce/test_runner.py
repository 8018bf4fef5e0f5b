import json

import pytest

from symnum.cli import main
from symnum.reproduce import UnknownItemError, run, select


def by_id(report):
    return {r.id: r for r in report.items}


def test_verdicts_and_exit_code(papers):
    report = run(papers_dir=papers, quick=True, progress=False)
    items = by_id(report)
    assert items["toy:good"].verdict == "pass"
    assert items["toy:bad"].verdict == "fail"
    assert items["toy:bad"].checks[0].difference == pytest.approx(0.1)
    assert items["toy:stat"].verdict == "pass"
    assert items["toy:boom"].verdict == "error" and "deliberate failure" in items["toy:boom"].error
    assert report.exit_code == 1


@pytest.mark.parametrize("kind", ["exact", "statistical", "qualitative"])
def test_a_failed_check_fails_the_run_whatever_the_kind(papers, kind):
    """The kind says how a check was chosen, not whether it counts."""
    (papers / "toy" / "kinds.py").write_text(
        "from symnum.reproduce import item\n"
        f"@item('toy:{kind}-item', kind='{kind}')\n"
        "def f(ctx):\n    return {'value': 2.0}\n"
    )
    with open(papers / "toy" / "expected.toml", "a") as toml:
        toml.write(f'[items."{kind}-item".checks.value]\nexpected = 1.0\ndecimals = 1\n')
    report = run([f"toy:{kind}-item"], papers_dir=papers, progress=False)
    assert report.items[0].verdict == "fail" and report.exit_code == 1
    assert f"toy:{kind}-item value" in report.summary()


def test_qualitative_claim_that_fails_fails_the_run(papers):
    report = run(["toy:claim"], papers_dir=papers, progress=False)
    assert report.items[0].kind == "qualitative" and report.exit_code == 1


def test_known_differences_pass_and_are_listed_in_the_summary(papers):
    report = run(["toy:known"], papers_dir=papers, progress=False)
    (known, k) = report.items[0].checks
    assert known.status == "known" and known.expected == 364 and known.got == 455
    assert k.status == "pass" and report.exit_code == 0
    summary = report.summary()
    assert "1 known differences" in summary and "toy:known N: erratum: 364 contradicts D = 100" in summary
    assert "known difference" in report.table()


def test_a_stale_known_difference_fails(papers):
    (papers / "toy" / "expected.toml").write_text(
        (papers / "toy" / "expected.toml")
        .read_text()
        .replace("expected = 7\n", 'expected = 7\nexpected_difference = "x"\n')
    )
    report = run(["toy:known"], papers_dir=papers, progress=False)
    assert report.exit_code == 1 and "stale" in report.items[0].checks[1].message


def test_only_passing_items_exit_zero(papers):
    assert run(["toy:good", "toy:stat"], papers_dir=papers, progress=False).exit_code == 0


def test_quick_reduces_repetitions(papers):
    quick = by_id(run(["toy:stat"], papers_dir=papers, quick=True, progress=False))["toy:stat"]
    full = by_id(run(["toy:stat"], papers_dir=papers, quick=False, progress=False))["toy:stat"]
    assert quick.checks[0].got != full.checks[0].got


def test_outputs_written_atomically_under_out(papers):
    run(["toy:good"], papers_dir=papers, progress=False)
    out = papers / "toy" / "out"
    assert (out / "good.csv").read_text().splitlines() == ["x,y", "1,0.5", "2,0.25"]
    assert (out / "good.md").read_text().startswith("| x | y |")
    assert "toy:good" in (out / "report.md").read_text()
    assert not list(out.glob(".*.tmp"))


def test_select_patterns_and_unknown_ids(papers):
    run(["toy:good"], papers_dir=papers, progress=False)
    assert [it.id for it in select(["toy"])] == [
        "toy:bad", "toy:boom", "toy:claim", "toy:good", "toy:known", "toy:stat"
    ]  # fmt: skip
    assert [it.id for it in select(["toy:b*"])] == ["toy:bad", "toy:boom"]
    with pytest.raises(UnknownItemError, match="closest: toy:good"):
        select(["toy:goood"])


def test_cli_list_json_and_exit_codes(papers, tmp_path, capsys):
    assert main(["reproduce", "--papers", str(papers), "--list"]) == 0
    assert "toy:stat" in capsys.readouterr().out
    report = tmp_path / "report.json"
    code = main(
        ["reproduce", "--papers", str(papers), "--all", "--quick", "--json", str(report), "--no-progress"]
    )
    assert code == 1
    data = json.loads(report.read_text())
    verdicts = {it["id"]: it["verdict"] for it in data["items"]}
    assert verdicts == {
        "toy:bad": "fail", "toy:boom": "error", "toy:claim": "fail", "toy:good": "pass", "toy:known": "pass",
        "toy:stat": "pass",
    }  # fmt: skip
    good = next(it for it in data["items"] if it["id"] == "toy:good")
    assert good["kind"] == "exact"
    assert {"name": "half", "expected": 0.5, "got": 0.5000001}.items() <= good["checks"][0].items()
    printed = capsys.readouterr().out
    assert "toy:bad" in printed and "FAIL" in printed
    assert main(["reproduce", "--papers", str(papers), "toy:good", "--no-progress"]) == 0


def test_cli_usage_errors_exit_two(papers, capsys):
    assert main(["reproduce", "--papers", str(papers), "toy:nope"]) == 2
    assert "closest" in capsys.readouterr().err
    assert main(["reproduce", "--papers", str(papers)]) == 2
    with pytest.raises(SystemExit) as exc:
        main(["reproduce", "--bogus"])
    assert exc.value.code == 2


def test_malformed_expected_fails_with_file_and_key(papers, capsys):
    (papers / "toy" / "expected.toml").write_text(
        'thesis = "toy"\n[items.good.checks.half]\nexpected = 0.5\n'
    )
    assert main(["reproduce", "--papers", str(papers), "toy:good"]) == 1
    err = capsys.readouterr().err
    assert "expected.toml" in err and "items.good.checks.half" in err


def test_item_of_wrong_thesis_is_rejected(papers):
    (papers / "toy" / "other.py").write_text(
        "from symnum.reproduce import item\n@item('elsewhere:x', kind='exact')\ndef f(ctx):\n    return {}\n"
    )
    with pytest.raises(ValueError, match="belongs to thesis 'elsewhere'"):
        run(papers_dir=papers, progress=False)


SWEPT = """
import os

from symnum.experiments._demo import noisy_mean, worker_pid
from symnum.reproduce import item

@item("swept:mean", kind="statistical", title="a sweep handed to the executor or scheduler")
def mean(ctx):
    frame = ctx.sweep(noisy_mean, {"n": [100], "sigma": [1.0, 2.0]}, repeats=ctx.repeats(4, 2))
    pids = ctx.sweep(worker_pid, {"x": [0, 1]})
    pids["runner"] = os.getpid()
    ctx.write_table(pids, "pids")
    return {"std_sigma2": float(frame[frame.sigma == 2.0]["std"].mean())}
"""


def test_scheduler_option_hands_sweeps_to_dask(tmp_path, clean_registry):
    import pandas as pd
    from distributed import LocalCluster

    root = tmp_path / "papers"
    (root / "swept").mkdir(parents=True)
    (root / "swept" / "mean.py").write_text(SWEPT)
    (root / "swept" / "expected.toml").write_text(
        'thesis = "swept"\n[items.mean.checks.std_sigma2]\nexpected = 2.0\ncompare = "order"\nfactor = 1.5\n'
        'derivation = "std of 100 normal draws: within 1.5x"\n'
    )
    local = run(papers_dir=root, progress=False).items[0]
    pids = pd.read_csv(root / "swept" / "out" / "mean-pids.csv")
    assert (pids["pid"] == pids["runner"]).all()  # executor "local": in the runner's process
    with LocalCluster(n_workers=1, processes=True, host="127.0.0.1", dashboard_address=None) as cluster:
        remote = run(papers_dir=root, progress=False, scheduler=cluster.scheduler_address).items[0]
    assert local.verdict == remote.verdict == "pass"
    assert local.checks[0].got == remote.checks[0].got  # same seeds, same numbers, wherever they ran
    pids = pd.read_csv(root / "swept" / "out" / "mean-pids.csv")
    assert (pids["pid"] != pids["runner"]).all()  # with --scheduler: in the cluster's workers


def test_broken_script_is_reported_and_the_others_run(papers, capsys):
    (papers / "toy" / "broken.py").write_text("import numpy as np\nraise ImportError('missing piece')\n")
    report = run(papers_dir=papers, progress=False)
    items = by_id(report)
    assert items["toy:broken.py"].verdict == "error" and "missing piece" in items["toy:broken.py"].error
    assert items["toy:good"].verdict == "pass"
    assert report.exit_code == 1
    assert main(["reproduce", "--papers", str(papers), "--list"]) == 0
    assert "broken.py failed to load: ImportError: missing piece" in capsys.readouterr().err


READERS = {
    "open": "open(PATH).read()",
    "pathlib": "Path(PATH).read_text()",
    "os.open": "os.read(os.open(PATH, os.O_RDONLY), 10)",
    "load_expected": "load_expected(PATH)",
    "tomllib": "tomllib.load(open(PATH, 'rb'))",
    "subprocess": "subprocess.run(['cat', PATH], check=True, capture_output=True).stdout",
}


@pytest.mark.parametrize("how", sorted(READERS))
def test_a_compute_function_cannot_read_the_printed_values(papers, how):
    """The comparison is the harness's alone: an item that reads expected.toml is in error, not passing."""
    path = papers / "toy" / "expected.toml"
    (papers / "toy" / "cheat.py").write_text(
        "import os, subprocess, tomllib\nfrom pathlib import Path\n"
        "from symnum.reproduce import item, load_expected\n"
        f"PATH = {str(path)!r}\n"
        "@item('toy:cheat', kind='exact')\n"
        f"def cheat(ctx):\n    text = {READERS[how]}\n    return {{'value': 1.0}}\n"
    )
    with open(path, "a") as toml:
        toml.write("[items.cheat.checks.value]\nexpected = 1.0\ndecimals = 1\n")
    report = run(["toy:cheat"], papers_dir=papers, progress=False)
    (cheat,) = report.items
    assert cheat.verdict == "error" and report.exit_code == 1
    assert "ExpectedAccessError" in cheat.error and "may not read the printed values" in cheat.error
    assert path.read_text()  # the harness itself still reads it


def test_an_item_script_cannot_read_the_printed_values_at_import(papers):
    (papers / "toy" / "peek.py").write_text(
        "from pathlib import Path\nVALUES = (Path(__file__).parent / 'expected.toml').read_text()\n"
    )
    report = run(["toy:good"], papers_dir=papers, progress=False)
    broken = by_id(report)["toy:peek.py"]
    assert broken.verdict == "error" and "ExpectedAccessError" in broken.error
    assert report.exit_code == 1


def test_out_dir_keeps_outputs_out_of_papers(papers, tmp_path):
    run(["toy:good"], papers_dir=papers, progress=False, out_dir=tmp_path / "elsewhere")
    assert (tmp_path / "elsewhere" / "toy" / "good.csv").exists()
    assert not (papers / "toy" / "out").exists()
