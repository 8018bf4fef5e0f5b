"""``symnum prove --html`` and ``--figure`` (issue 19 item 3): self-contained pages whose links resolve."""

import html.parser
import json
import os
import subprocess
import sys
from pathlib import Path

from symnum.proving import parse_statement
from symnum.proving.html_report import write_corpus
from symnum.proving.runner import run_corpus

TRUE = """theorem: midline
expect: true
points A B C
M = midpoint(A, B)
N = midpoint(A, C)
show parallel(M, N, B, C)"""
FALSE = "theorem: midline-wrong\nexpect: false\npoints A B C\nM = midpoint(A, B)\nshow parallel(M, C, A, B)"
GCLC = """
point A 0 0
point B 4 0
point C 1 3
midpoint M A B
midpoint N A C
% prove { parallel M N B C }
"""


class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs, self.external = [], []

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if key in ("href", "src"):
                (self.external if "://" in value else self.refs).append(value)


def links(path):
    parser = _Links()
    parser.feed(Path(path).read_text())
    return parser


def assert_links_resolve(index):
    seen, todo = set(), [Path(index)]
    while todo:
        page = todo.pop()
        if page in seen:
            continue
        seen.add(page)
        parsed = links(page)
        assert not parsed.external, (page, parsed.external)  # nothing fetched at view time
        for ref in parsed.refs:
            target = (page.parent / ref.split("#")[0]).resolve()
            assert target.exists(), (page, ref)
            if target.suffix == ".html":
                todo.append(target)
    return seen


def test_corpus_report_links_and_statuses(tmp_path):
    statements = [parse_statement(TRUE), parse_statement(FALSE)]
    rows = run_corpus(("wu",), 10, statements)
    index = write_corpus(tmp_path, rows, statements, ("wu",))
    pages = assert_links_resolve(index)
    assert len(pages) == 3  # the index and one proof page per statement
    text = index.read_text()
    assert "0 false statements proved" in text
    proof = (tmp_path / "proofs" / "midline-wu.html").read_text()
    assert "prem" in proof and '<img src="../figures/midline.svg"' in proof
    assert json.loads((tmp_path / "report.json").read_text())["statements"][0]["name"] == "midline"


def test_a_proved_false_statement_is_highlighted(tmp_path):
    statements = [parse_statement(FALSE)]
    rows = run_corpus(("wu",), 10, statements)
    rows[0]["methods"]["wu"]["status"] = "proved"  # what a wrong prover would report
    text = write_corpus(tmp_path, rows, statements, ("wu",)).read_text()
    assert '<tr class="failed">' in text and "1 false statements proved" in text


def _symnum(*args, cwd):
    script = Path(sys.executable).with_name("symnum")
    cmd = [str(script)] if script.exists() else [sys.executable, "-m", "symnum.cli"]
    env = {**os.environ, "MPLBACKEND": "Agg"}
    return subprocess.run([*cmd, *args], capture_output=True, text=True, cwd=cwd, env=env, timeout=600)


def test_cli_gclc_html_and_file_figure(tmp_path):
    (tmp_path / "thms").mkdir()
    (tmp_path / "thms" / "midline.gcl").write_text(GCLC)
    done = _symnum("prove", "--gclc", "thms", "--method", "wu", "--html", "out", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert_links_resolve(tmp_path / "out" / "index.html")
    assert "proved" in (tmp_path / "out" / "proofs" / "midline-wu.html").read_text()
    (tmp_path / "midline.thm").write_text(TRUE)
    done = _symnum("prove", "midline.thm", "--method", "wu", "--figure", "m.svg", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "m.svg").read_text().startswith("<?xml")
    done = _symnum("prove", "midline.thm", "--html", "out2", cwd=tmp_path)
    assert done.returncode == 2 and "--html goes with --corpus, --gclc or --ag" in done.stderr
