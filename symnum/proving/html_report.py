"""``symnum prove --corpus/--gclc --html DIR``: a self-contained report of a corpus run.

``index.html`` holds the summary per method and one sortable row per theorem (its status per method,
coloured, each a link to the proof); ``proofs/<theorem>-<method>.html`` one page per proof (reason,
non-degeneracy conditions, trace, certificate) beside the theorem's figure; ``figures/<theorem>.svg``
the figure drawn from the theorem's numeric instance (:mod:`symnum.proving.figure`: a GCLC file's own
coordinates, a random instance in general position for a statement file). Every page is plain HTML with
inlined style and script (:mod:`symnum._html`); nothing is fetched when it is viewed. Files are written
atomically.
"""

import json
from pathlib import Path

from symnum import _html as H
from symnum._io import atomic_write

from .figure import draw
from .runner import method_summary


def _figure(statement, folder, name, values=None, roots=None):
    """Draw one figure; a construction that cannot be drawn is reported, not fatal."""
    if statement is None:
        return None, "no statement"
    path = Path(folder) / "figures" / f"{name}.svg"
    try:
        draw(statement, path, values=values, roots=roots, rng=0)
    except Exception as exc:  # the report must not fail because one picture does
        return None, f"{type(exc).__name__}: {exc}"
    return path, ""


def _summary_table(rows, methods):
    keys = ("proved", "disproved", "unknown", "timeout", "error")
    body = []
    for m in methods:
        s = method_summary(rows, m)
        body.append([m, *(s[k] for k in keys), f"{s['median_seconds']:.3f}", f"{s['max_seconds']:.2f}"])
    return H.table(["method", *keys, "median s", "max s"], body, numeric=tuple(range(1, 8)))


def _proof_page(title, cell, figure, back, extra=""):
    parts = [f"<p>{H.status_cell(cell['status'])} in {cell['seconds']:.3f} s CPU</p>"]
    if cell.get("reason"):
        parts.append(f"<p>{H.esc(cell['reason'])}</p>")
    if figure:
        parts.append(f'<figure><img src="../figures/{H.esc(figure.name)}" alt="figure of {H.esc(title)}">'
                     "<figcaption>The theorem at a numeric instance; the conclusion's objects in red."
                     "</figcaption></figure>")  # fmt: skip
    for key, head in (
        ("ndg", "Non-degeneracy conditions"),
        ("trace", "Trace"),
        ("certificate", "Certificate"),
    ):
        if cell.get(key):
            parts.append(f"<h2>{head}</h2><pre>{H.esc(chr(10).join(cell[key]))}</pre>")
    parts.append(extra)
    parts.append(f'<p><a href="{back}">← all theorems</a></p>')
    return H.page(title, "".join(parts))


def write_corpus(folder, rows, statements, methods, title="Theorem corpus", figures=None):
    """The report of :func:`~symnum.proving.runner.run_corpus` rows (`statements` in the same order).

    `figures` (optional, in the same order): ``(values, roots)`` of each statement's own figure (an
    AlphaGeometry problem's), or None for a random instance. Returns the path of ``index.html``.
    """
    folder = Path(folder)
    table_rows, classes, taken = [], [], set()
    figures = figures if figures is not None else [None] * len(rows)
    for row, st, given in zip(rows, statements, figures, strict=True):
        name = _unique(H.slug(row["name"] or Path(row.get("path") or "statement").stem), taken)
        values, roots = given if given is not None else (None, None)
        fig, why = _figure(st, folder, name, values=values, roots=roots)
        cells = [H.link(f"proofs/{name}-{m}.html", row["methods"][m]["status"]) for m in methods]
        table_rows.append([row["name"], str(row["expect"]).lower(), *cells,
                           H.link(f"figures/{fig.name}", "figure") if fig else why])  # fmt: skip
        wrong = row["expect"] is False and any(row["methods"][m]["status"] == "proved" for m in methods)
        classes.append("failed" if wrong else "")
        for m in methods:
            page = _proof_page(f"{row['name']} — {m}", row["methods"][m], fig, "../index.html")
            atomic_write(folder / "proofs" / f"{name}-{m}.html", page)
    wrong = sum(c == "failed" for c in classes)
    body = (
        f'<p class="summary"><span>{len(rows)} statements</span>'
        f"<span>{wrong} false statements proved</span></p>"
        f"<h2>Per method</h2>{_summary_table(rows, methods)}"
        '<h2>Per statement</h2><p class="meta">Click a header to sort; a status links to the proof.</p>'
        + H.table(["statement", "expect", *methods, "figure"], table_rows, row_classes=classes)
    )
    atomic_write(folder / "report.json", json.dumps({"statements": rows}, indent=1, ensure_ascii=False))
    return atomic_write(folder / "index.html", H.page(title, body))


def write_gclc(folder, report, theorems, methods, title="GCLC theorems"):
    """The report of :func:`~symnum.proving.gclc_report.run_gclc` (`theorems` the files it ran on)."""
    folder = Path(folder)
    by_path = {}
    for row in report["statements"]:
        by_path.setdefault(row["path"], []).append(row)
    table_rows, taken = [], set()
    for th, row in zip(theorems, report["theorems"], strict=True):
        name = _unique(H.slug(Path(row["path"]).stem), taken)
        st = next((s for s in th.statements if s is not None), None)
        fig, why = _figure(st, folder, name, values=_scaled(th.values), roots=th.roots)
        conj = by_path.get(row["path"], [])
        for m in methods:
            cells = [c["methods"][m] for c in conj]
            extra = "".join(
                f"<h2>Conjecture {k + 1}: {H.esc(text)}</h2>{_cell_html(c)}"
                for k, (text, c) in enumerate(zip(row["conjectures"], cells, strict=False))
            )
            page = _proof_page(f"{row['name']} — {m}", row["methods"][m], fig, "../index.html", extra)
            atomic_write(folder / "proofs" / f"{name}-{m}.html", page)
        cells = [H.link(f"proofs/{name}-{m}.html", row["methods"][m]["status"]) for m in methods]
        table_rows.append([Path(row["path"]).stem, row["name"], *cells, " ".join(row["proved_by"]) or "-",
                           H.link(f"figures/{fig.name}", "figure") if fig else why])  # fmt: skip
    s = report["summary"]["any"]
    body = (
        f'<p class="summary"><span>{s["theorems"]} theorems</span><span>{s["proved"]} proved by some method'
        f"</span></p><h2>Per method</h2>{_summary_table(report['theorems'], methods)}"
        '<h2>Per theorem</h2><p class="meta">Click a header to sort; a status links to the proofs.</p>'
        + H.table(["file", "theorem", *methods, "proved by", "figure"], table_rows)
    )
    atomic_write(folder / "report.json", json.dumps(report, indent=1, ensure_ascii=False))
    return atomic_write(folder / "index.html", H.page(title, body))


def _unique(name, taken):
    """`name`, or `name-2`, `name-3` … when an earlier theorem of the report has it."""
    out, k = name, 1
    while out in taken:
        k += 1
        out = f"{name}-{k}"
    taken.add(out)
    return out


def _cell_html(cell):
    parts = [f"<p>{H.status_cell(cell['status'])} {H.esc(cell.get('reason', ''))}</p>"]
    for key in ("certificate", "trace"):
        if cell.get(key):
            parts.append(f"<pre>{H.esc(chr(10).join(cell[key]))}</pre>")
    return "".join(parts)


def _scaled(values):
    """A GCLC file's coordinates at picture size 1 (as :func:`~symnum.proving.gclc.numeric_residual`)."""
    scale = max([1.0] + [abs(v) for n, v in values.items() if n[:2] in ("x_", "y_")])
    return {n: v / scale if n[:2] in ("x_", "y_") else v for n, v in values.items()}


__all__ = ["write_corpus", "write_gclc"]
