"""``symnum reproduce ... --html DIR``: the reproduction report a reader can open offline and send on.

``index.html`` is the summary — pass/fail/error counts of items and pass/known/fail counts of checks,
the run's seed, mode, start time, duration and library versions — with one sortable row per item;
``items/<id>.html`` holds, per item, where the thesis prints it, one row per check (the printed value,
ours, their difference, the tolerance and its origin, the verdict coloured, a failed check's row
highlighted, a documented difference with its reason) and the figures the item regenerated, copied
beside the page. Everything is plain HTML with inlined style (:mod:`symnum._html`); files are written
atomically.

Examples
--------
>>> import tempfile
>>> from symnum.reproduce import run
>>> report = run(["richard2011:fig-1.4"], progress=False)
>>> index = write_html(report, tempfile.mkdtemp())
>>> 'data-count="1"' in index.read_text()
True
"""

import json
import shutil
from pathlib import Path

from symnum import _html as H
from symnum._io import atomic_write

from .compare import plain

FIGURES = (".png", ".svg")


def _value(v, width=120):
    text = v if isinstance(v, str) else json.dumps(plain(v), ensure_ascii=False, default=str)
    return text if len(text) <= width else text[: width - 1] + "…"


def _count(kind, name, n):
    return f'<span id="{kind}-{name}" data-count="{n}">{n} {H.esc(name)}</span>'


def _summary(report):
    c = report.counts()
    items = " ".join(_count("items", k, n) for k, n in c["items"].items())
    checks = " ".join(_count("checks", k, n) for k, n in c["checks"].items())
    return (f'<p class="summary"><b>{len(report.items)} items</b>: {items}</p>'
            f'<p class="summary"><b>{sum(c["checks"].values())} checks</b>: {checks}</p>')  # fmt: skip


def _meta(report):
    m = report.meta or {}
    if not m:
        return ""
    versions = ", ".join(f"{k} {v}" for k, v in m.get("versions", {}).items())
    mode = "quick" if m.get("quick") else "full"
    return (f'<p class="meta">Run {H.esc(m.get("started", ""))}, {mode} mode, seed {m.get("seed")}, executor '
            f'{H.esc(m.get("executor", ""))}, {m.get("seconds", 0)} s. {H.esc(versions)}.</p>')  # fmt: skip


def _item_page(r, figures):
    parts = [f"<p>{H.status_cell(r.verdict)} <b>{H.esc(r.kind)}</b> item, {r.seconds:.2f} s</p>",
             f"<p>{H.esc(r.title)}</p>"]  # fmt: skip
    if r.source:
        parts.append(f'<p class="meta">In the thesis: {H.esc(r.source)}</p>')
    if r.error:
        parts.append(f"<h2>Error</h2><pre>{H.esc(r.error)}</pre>")
    if r.checks:
        rows, classes = [], []
        for c in r.checks:
            verdict = {"pass": "pass", "known": "expected_difference", "fail": "fail"}[c.status]
            note = c.message or ""
            if c.status == "known":
                note = f"known difference: {c.expected_difference}" + (f"; {note}" if note else "")
            origin = c.origin + (f" ({c.repetitions} repetitions)" if c.repetitions else "")
            diff = "-" if c.difference is None else _value(c.difference)
            rows.append([c.name, _value(c.expected), _value(c.got), diff, c.tolerance, origin,
                         H.status_cell(verdict), note])  # fmt: skip
            classes.append("failed" if c.status == "fail" else "")
        parts.append("<h2>Printed values beside ours</h2>")
        parts.append(H.table(["check", "printed", "ours", "difference", "tolerance", "tolerance's origin",
                              "verdict", "note"], rows, row_classes=classes))  # fmt: skip
    if figures:
        parts.append("<h2>Regenerated figures</h2>")
        for f in figures:
            parts.append(f'<figure><img src="../figures/{H.esc(f.name)}" alt="{H.esc(r.id)} {H.esc(f.stem)}">'
                         f"<figcaption>Ours, regenerated; the thesis's: {H.esc(r.source or r.title)}."
                         "</figcaption></figure>")  # fmt: skip
    parts.append('<p><a href="../index.html">← all items</a></p>')
    return H.page(r.id, "".join(parts))


def _copy_figures(r, folder):
    out = []
    for path in map(Path, r.outputs):
        if path.suffix.lower() in FIGURES and path.exists():
            target = folder / "figures" / f"{H.slug(r.id)}-{path.name}"
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, target)
            out.append(target)
    return out


def write_html(report, folder):
    """Write the report of a :class:`~symnum.reproduce.runner.Report` under `folder`; returns index.html."""
    folder = Path(folder)
    rows, classes = [], []
    for r in report.items:
        name = H.slug(r.id)
        atomic_write(folder / "items" / f"{name}.html", _item_page(r, _copy_figures(r, folder)))
        status = {s: sum(c.status == s for c in r.checks) for s in ("pass", "known", "fail")}
        rows.append([H.link(f"items/{name}.html", r.id), r.kind, r.title, H.status_cell(r.verdict),
                     status["pass"], status["known"], status["fail"], f"{r.seconds:.2f}"])  # fmt: skip
        classes.append("failed" if r.verdict != "pass" else "")
    body = (_summary(report) + _meta(report) + "<h2>Items</h2>"
            '<p class="meta">Click a header to sort; an id links to its checks and figures.</p>'
            + H.table(["item", "kind", "title", "verdict", "pass", "known", "fail", "seconds"], rows,
                      row_classes=classes, numeric=(4, 5, 6, 7)))  # fmt: skip
    report.write_json(folder / "report.json")
    return atomic_write(folder / "index.html", H.page("symnum reproduce", body))


__all__ = ["write_html"]
