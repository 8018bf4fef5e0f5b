"""The HTML reproduction report and the documentation's landing page in a real browser (issue 19 item 5).

Headless Chromium through Playwright, with the Chromium executable of the system's package manager
(Debian's ``chromium``; ``playwright install`` cannot download here): no console error, every image
loaded (natural width > 0), every internal link resolves, and the verdict counts on the report equal
the JSON report's. A screenshot of each page is saved under ``$SYMNUM_ARTIFACTS`` (default: the test's
temporary folder).

These tests run in the default suite when a browser, Playwright and Sphinx are installed, and always in
``.ci/run``, which installs them and sets ``SYMNUM_REQUIRE_BROWSER=1``: there a missing browser fails.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = os.environ.get("SYMNUM_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
REQUIRED = os.environ.get("SYMNUM_REQUIRE_BROWSER") == "1"
#: the flags a headless Chromium needs on a machine with no network and no display
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]  # fmt: skip
ITEMS = ["richard2011:fig-1.4", "richard2011:fig-4.5"]


def _missing():
    try:
        import playwright  # noqa: F401
        import sphinx  # noqa: F401
    except ImportError as exc:
        return f"{exc.name} is not installed (pip install -e '.[docs,browser]')"
    if CHROMIUM is None:
        return "no Chromium executable (apt-get install chromium, or set SYMNUM_CHROMIUM)"
    return None


@pytest.fixture(scope="module")
def browser():
    why = _missing()
    if why:
        if REQUIRED:
            pytest.fail(f"SYMNUM_REQUIRE_BROWSER=1 but {why}")
        pytest.skip(why)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory):
    folder = Path(os.environ.get("SYMNUM_ARTIFACTS") or tmp_path_factory.mktemp("artifacts"))
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def _symnum():
    script = Path(sys.executable).with_name("symnum")
    return [str(script)] if script.exists() else [sys.executable, "-m", "symnum.cli"]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    env = {**os.environ, "MPLBACKEND": "Agg", "OPENBLAS_NUM_THREADS": "1"}
    cmd = [
        *_symnum(),
        "reproduce",
        *ITEMS,
        "--html",
        str(out / "html"),
        "--json",
        str(out / "r.json"),
        "--quiet",
    ]
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=900)
    assert done.returncode == 0, done.stdout + done.stderr
    return out / "html" / "index.html", json.loads((out / "r.json").read_text())


@pytest.fixture(scope="module")
def docs(tmp_path_factory):
    try:
        import myst_nb  # noqa: F401
        import sphinx  # noqa: F401
    except ImportError as exc:
        if REQUIRED:
            pytest.fail(f"SYMNUM_REQUIRE_BROWSER=1 but {exc.name} is not installed")
        pytest.skip(f"{exc.name} is not installed (pip install -e '.[docs]')")
    out = tmp_path_factory.mktemp("docs")
    env = {**os.environ, "SYMNUM_DOCS_QUICK": "1", "MPLBACKEND": "Agg", "OPENBLAS_NUM_THREADS": "1"}
    cmd = [sys.executable, "-m", "sphinx", "-W", "-b", "html", "-q", str(ROOT / "docs"), str(out)]
    done = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=1800)
    assert done.returncode == 0, done.stdout + done.stderr
    return out / "index.html"


def visit(browser, path, artifacts, name):
    """Open `path`; return the page's console errors, its images' natural widths and its link targets."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    errors = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(Path(path).resolve().as_uri())
    page.wait_for_load_state("load")
    images = page.evaluate("Array.from(document.images).map(i => [i.getAttribute('src'), i.naturalWidth])")
    links = page.evaluate("Array.from(document.querySelectorAll('a[href]')).map(a => a.href)")
    counts = dict(
        page.evaluate(
            "Array.from(document.querySelectorAll('[data-count]')).map(e => [e.id, +e.dataset.count])"
        )
    )
    page.screenshot(path=str(artifacts / f"{name}.png"), full_page=True)
    page.close()
    return errors, images, links, counts


def internal_targets(links):
    """Local files the links point at (fragments dropped; web links are not followed)."""
    out = []
    for href in links:
        url = urlparse(href)
        if url.scheme == "file":
            out.append(Path(unquote(url.path)))
    return out


def test_reproduction_report_in_a_browser(browser, report, artifacts):
    index, data = report
    errors, images, links, counts = visit(browser, index, artifacts, "reproduce-index")
    assert errors == []
    verdicts = [it["verdict"] for it in data["items"]]
    for verdict in ("pass", "fail", "error"):
        assert counts[f"items-{verdict}"] == verdicts.count(verdict)
    statuses = [c["status"] for it in data["items"] for c in it["checks"]]
    for status in ("pass", "known", "fail"):
        assert counts[f"checks-{status}"] == statuses.count(status)
    pages = internal_targets(links)
    assert len(pages) == len(ITEMS) and all(p.exists() for p in pages)
    for k, item_page in enumerate(pages):
        errors, images, links, _ = visit(browser, item_page, artifacts, f"reproduce-item-{k}")
        assert errors == []
        assert images and all(width > 0 for _, width in images), images
        assert all(p.exists() for p in internal_targets(links))


def test_docs_landing_page_in_a_browser(browser, docs, artifacts):
    errors, images, links, _ = visit(browser, docs, artifacts, "docs-index")
    assert errors == []
    assert all(width > 0 for _, width in images), images
    targets = internal_targets(links)
    assert len(targets) >= 5  # the guide, notebooks, API, reproduction, errata, corpus
    missing = [str(t) for t in targets if not t.exists()]
    assert not missing


def test_every_public_name_has_an_api_page(docs):
    import importlib

    api = docs.parent / "generated" / "api" / "generated"
    for sub in ("kernels", "algebra", "polys", "vision", "proving", "rotations", "digital", "experiments",
                "reproduce"):  # fmt: skip
        module = importlib.import_module(f"symnum.{sub}")
        missing = [n for n in module.__all__ if not (api / f"symnum.{sub}.{n}.html").exists()]
        assert not missing, (sub, missing)
