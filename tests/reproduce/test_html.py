"""``symnum reproduce --html`` (issue 19 item 3): counts, a failed check highlighted, links, no network."""

import html.parser
import json
import re

from symnum.cli import main
from symnum.reproduce import run, write_html


class _Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs = []

    def handle_starttag(self, tag, attrs):
        self.refs += [v for k, v in attrs if k in ("href", "src")]


def refs(path):
    parser = _Refs()
    parser.feed(path.read_text())
    return parser.refs


def count(text, kind, name):
    return int(re.search(rf'id="{kind}-{name}" data-count="(\d+)"', text).group(1))


def test_counts_on_the_page_are_the_reports(papers, tmp_path):
    report = run(papers_dir=papers, quick=True, progress=False)
    index = write_html(report, tmp_path / "html")
    text = index.read_text()
    c = report.counts()
    for kind in ("items", "checks"):
        for name, n in c[kind].items():
            assert count(text, kind, name) == n
    assert c["items"]["fail"] >= 2 and c["items"]["error"] == 1  # the toy papers have both
    saved = json.loads((tmp_path / "html" / "report.json").read_text())
    assert sum(it["verdict"] == "fail" for it in saved["items"]) == c["items"]["fail"]
    assert saved["meta"]["seed"] == 0 and saved["meta"]["quick"] is True


def test_a_failed_check_is_shown_failed_with_its_row_highlighted(papers, tmp_path):
    report = run(["toy:bad", "toy:good"], papers_dir=papers, progress=False)
    write_html(report, tmp_path / "html")
    page = (tmp_path / "html" / "items" / "toy-bad.html").read_text()
    assert 'class="status bad">fail' in page
    row = re.search(r'<tr class="failed">(.*?)</tr>', page).group(1)
    assert "<td>value</td>" in row and "1.1" in row  # the check, ours
    good = (tmp_path / "html" / "items" / "toy-good.html").read_text()
    assert 'class="failed"' not in good


def test_known_difference_shows_its_reason(papers, tmp_path):
    write_html(run(["toy:known"], papers_dir=papers, progress=False), tmp_path / "html")
    page = (tmp_path / "html" / "items" / "toy-known.html").read_text()
    assert "known difference: erratum: 364 contradicts D = 100" in page
    assert 'class="status warn">expected_difference' in page


def test_links_resolve_and_nothing_is_fetched(papers, tmp_path):
    write_html(run(papers_dir=papers, quick=True, progress=False), tmp_path / "html")
    pages = list((tmp_path / "html").rglob("*.html"))
    assert len(pages) == 1 + 6  # the index and one page per toy item
    for page in pages:
        for ref in refs(page):
            assert "://" not in ref, (page, ref)
            assert (page.parent / ref).resolve().exists(), (page, ref)


def test_cli_html_option(papers, tmp_path, capsys):
    code = main(["reproduce", "toy:good", "--papers", str(papers), "--html", str(tmp_path / "h"), "--quiet"])
    assert code == 0
    assert (tmp_path / "h" / "index.html").exists() and "report:" in capsys.readouterr().out
