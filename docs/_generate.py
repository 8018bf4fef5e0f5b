"""Pages of the documentation generated from the code at build time (called by ``conf.py``).

Everything lands in ``docs/generated/`` (git-ignored) and is rewritten on every build:

* ``api/``: one page per subpackage listing every name of its ``__all__`` (autosummary then writes one
  page per name from its numpydoc docstring);
* ``reproduce.md``: every registered reproduction item with its kind, title and the printed values and
  tolerances of its ``expected.toml`` (each check's fields as the file gives them);
* ``errata.md``: the ``ERRATA.md`` of every paper folder;
* ``corpus.md``: the shipped corpora — ours, GCLC's collection, JGEX-AG-231 — proved by the methods
  (cached by the hash of the provers' sources and the corpus files, so a rebuild without changes costs
  nothing);
* ``notebooks/``: copies of ``notebooks/*.ipynb``, executed by MyST-NB.
"""

import dataclasses
import hashlib
import importlib
import json
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SUBPACKAGES = ("kernels", "algebra", "polys", "vision", "proving", "rotations", "digital", "experiments",
               "reproduce", "errors", "numbers")  # fmt: skip


def version():
    import symnum

    return getattr(symnum, "__version__", "0.1.0")


def write_all(out, quick=False):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    api(out / "api")
    reproduce_page(out / "reproduce.md")
    errata_page(out / "errata.md")
    corpus_page(out / "corpus.md", methods=("wu",) if quick else None, quick=quick)
    notebooks(out / "notebooks")


def _write(path, text):
    """Write only when the text changed: Sphinx then rebuilds only what is new."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


def public_names(subpackage):
    module = importlib.import_module(f"symnum.{subpackage}")
    return sorted(getattr(module, "__all__", []), key=str.lower)


def api(out):
    pages = []
    for sub in SUBPACKAGES:
        module = importlib.import_module(f"symnum.{sub}")
        summary = (module.__doc__ or "").strip().splitlines()[0]
        title = f"symnum.{sub}"
        lines = [title, "=" * len(title), "", summary, "", f".. currentmodule:: symnum.{sub}", ""]
        lines += [".. autosummary::", "   :toctree: generated", ""]
        lines += [f"   {name}" for name in public_names(sub)]
        _write(out / f"{sub}.rst", "\n".join(lines) + "\n")
        pages.append(sub)
    index = ["API reference", "=============", "",
             "Every public name of every subpackage (its ``__all__``), from its docstring.", "",
             ".. toctree::", "   :maxdepth: 1", ""] + [f"   {p}" for p in pages]  # fmt: skip
    _write(out / "index.rst", "\n".join(index) + "\n")
    _drop_stale_pages(
        out / "generated", {f"symnum.{sub}.{n}" for sub in SUBPACKAGES for n in public_names(sub)}
    )


def _drop_stale_pages(folder, names):
    """Remove autosummary pages of names no longer public (a renamed function's old page is in no toctree,
    which ``sphinx -W`` refuses); the pages of public names and their members are kept."""
    for page in folder.glob("symnum.*.rst") if folder.is_dir() else ():
        stem = page.name[: -len(".rst")]
        if not any(stem == n or stem.startswith(n + ".") for n in names):
            page.unlink()


def _plain(o):
    return dataclasses.asdict(o) if dataclasses.is_dataclass(o) else str(o)


def _cell(value, width=80):
    text = value if isinstance(value, str) else json.dumps(value, ensure_ascii=False, default=_plain)
    text = text.replace("|", "\\|").replace("\n", " ")
    return text if len(text) <= width else text[: width - 1] + "…"


def reproduce_page(path):
    from symnum import reproduce

    reproduce.discover()
    lines = ["# Reproduction items", "",
             "Every table and figure of the theses registered with `symnum reproduce`, with the values the "
             "thesis prints (copied into `papers/<thesis>/expected.toml`, never computed) and how each is "
             "compared. `symnum reproduce ID` recomputes one; `symnum reproduce --all --html DIR` writes the "
             "report with our values beside these.", ""]  # fmt: skip
    by_folder = {}
    for it in reproduce.items():
        by_folder.setdefault(it.thesis, []).append(it)
    for folder, chosen in sorted(by_folder.items()):
        expected = ROOT / "papers" / folder / "expected.toml"
        values = reproduce.load_expected(expected)["items"] if expected.exists() else {}
        lines += [f"## {folder}", ""]
        for it in sorted(chosen, key=lambda i: i.id):
            lines += [f"### `{it.id}`", "", f"*{it.kind}* — {it.title}", ""]
            vals = values.get(it.name)
            if vals is None:
                lines += ["No printed values.", ""]
                continue
            if vals.source:
                lines += [f"Source: {vals.source}", ""]
            fields = [f.name for f in dataclasses.fields(vals.checks[0])] if vals.checks else []
            fields = [f for f in fields if any(getattr(c, f) not in ("", None) for c in vals.checks)]
            lines += ["| " + " | ".join(fields) + " |", "|" + "---|" * len(fields)]
            for c in vals.checks:
                lines.append("| " + " | ".join(_cell(getattr(c, f)) for f in fields) + " |")
            lines.append("")
    _write(path, "\n".join(lines) + "\n")


def errata_page(path):
    lines = ["# Errata", "",
             "Where a thesis (or an outside corpus) misprints, symnum implements the corrected form and "
             "lists it here, with the test that proves it (`papers/<folder>/ERRATA.md`).", ""]  # fmt: skip
    for errata in sorted((ROOT / "papers").glob("*/ERRATA.md")):
        text = errata.read_text().strip()
        # each file's top heading becomes a section (H2) of this page, the levels below it follow
        levels = [len(line) - len(line.lstrip("#")) for line in text.splitlines() if line.startswith("#")]
        shift = 2 - min(levels, default=2)
        text = "\n".join(_shift_heading(line, shift) for line in text.splitlines())
        lines += [f"<!-- {errata.relative_to(ROOT)} -->", text, ""]
    _write(path, "\n".join(lines) + "\n")


def _shift_heading(line, shift):
    if not line.startswith("#"):
        return line
    level = len(line) - len(line.lstrip("#"))
    return "#" * max(2, min(level + shift, 2 + (level > 1))) + line[level:]


def _cached(name, key_parts, compute):
    """`compute()` (a JSON value), cached under docs/_build by the hash of the provers' and the engine's
    sources, the corpus files and `key_parts`: a rebuild without changes costs nothing."""
    h = hashlib.sha256()
    sources = sorted((ROOT / "symnum" / "proving").rglob("*.py")) + sorted(
        (ROOT / "symnum" / "polys").glob("*.py")
    )
    for p in sources:
        h.update(p.read_bytes())
    for part in key_parts:
        h.update(part.read_bytes() if isinstance(part, Path) else str(part).encode())
    cache = ROOT / "docs" / "_build" / ".corpus-cache" / f"{name}-{h.hexdigest()[:16]}.json"
    if cache.exists():
        return json.loads(cache.read_text())
    value = compute()
    cache.parent.mkdir(parents=True, exist_ok=True)
    cache.write_text(json.dumps(value))
    return value


def _summary_table(summary, methods):
    lines = [
        "| method | proved | disproved | unknown | timeout | error | median s | max s |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for m in methods:
        s = summary[m]
        lines.append(
            f"| {m} | {s['proved']} | {s['disproved']} | {s['unknown']} | {s['timeout']} | "
            f"{s.get('error', 0)} | {s['median_seconds']:.3f} | {s['max_seconds']:.2f} |"
        )
    return lines


def _status_cells(row, methods):
    return [f"{row['methods'][m]['status']} ({row['methods'][m]['seconds']:.2f} s)" for m in methods]


def corpus_page(path, timeout=10.0, methods=None, quick=False):
    """The results of every shipped corpus: ours (``symnum/proving/corpus``), GCLC's collection and
    AlphaGeometry's JGEX-AG-231, regenerated with the documentation (cached)."""
    from symnum.proving.runner import METHODS, corpus_paths, method_summary, run_corpus

    methods = tuple(methods or METHODS)  # the statements below are proved by these, in this build
    rows = _cached(
        "corpus", [*sorted(corpus_paths()), *methods, timeout], lambda: run_corpus(methods, timeout)
    )
    lines = [
        "# Theorem corpora",
        "",
        "Every corpus symnum ships, proved by each method with a CPU budget per statement and method, "
        "regenerated with the documentation. A `proved` false statement would be a bug.",
        "",
        "## symnum's corpus",
        "",
        f"The statements of `symnum/proving/corpus/` (`symnum prove --corpus`, {timeout:g} s). `expect` "
        "is the statement's truth.",
        "",
    ]
    summary = {m: method_summary(rows, m) for m in methods}
    lines += _summary_table(summary, methods)
    lines += ["", "| statement | expect | " + " | ".join(methods) + " |", "|---|---|" + "---|" * len(methods)]
    lines += [
        f"| {r['name']} | {str(r['expect']).lower()} | " + " | ".join(_status_cells(r, methods)) + " |"
        for r in rows
    ]
    if not quick:
        lines += gclc_section(timeout, methods) + ag_section(timeout)
    _write(path, "\n".join(lines) + "\n")


def gclc_section(timeout, methods):
    """GCLC's 104-theorem collection (``symnum prove --gclc gclc:GoranPredovicCollection``)."""
    from symnum.proving.gclc import gclc_paths, read_collection
    from symnum.proving.gclc_report import run_gclc

    name = "gclc:GoranPredovicCollection"

    def compute():
        rep = run_gclc(read_collection(name), methods, timeout)
        return {"summary": rep["summary"], "theorems": rep["theorems"], "unproved": rep["unproved"]}

    rep = _cached("gclc", [*gclc_paths(name), *methods, timeout], compute)
    s = rep["summary"]
    lines = [
        "",
        "## GCLC's prover collection",
        "",
        f"`{name}` (P. Janičić's GCLC, MIT; {s['any']['theorems']} theorems, {timeout:g} s per "
        f"conjecture and method). Proved by some method: **{s['any']['proved']}** of "
        f"{s['any']['theorems']}; GCLC's own counts are in the reproduction item `gclc:corpus`.",
        "",
    ]
    lines += _summary_table(s, methods)
    if rep["unproved"]:
        lines += ["", "Not proved:", ""] + [f"- `{u['name']}`: {u['reason']}" for u in rep["unproved"]]
    return lines


def ag_section(timeout, methods=("wu",)):
    """AlphaGeometry's JGEX-AG-231 (``symnum prove --ag ag:jgex``) by Wu's method (the fastest; every
    method takes ~15 minutes of CPU, too long for a documentation build)."""
    from symnum.proving.alphageometry import load, prepare_all, run_ag
    from symnum.proving.corpora import corpus_path

    def compute():
        problems, defs = load()
        rep = run_ag(prepare_all(problems, defs), methods, timeout)
        return {"summary": rep["summary"], "problems": rep["problems"], "unproved": rep["unproved"]}

    rep = _cached("ag", [corpus_path("ag:jgex"), corpus_path("ag:defs"), *methods, timeout], compute)
    s, p = rep["summary"], rep["problems"]
    lines = [
        "",
        "## AlphaGeometry's JGEX-AG-231",
        "",
        f"`ag:jgex` (Trinh et al., Nature 2024; {p['read']} problems read, {p['translated']} translated, "
        f"the goal holding on the figure for {p['goal_holds_on_figure']}; {timeout:g} s per problem and "
        f"method, Wu's method only here — `python benchmarks/alphageometry.py` runs every "
        f"method). Proved: **{s['any']['proved']}** of {s['any']['problems']} "
        "(AlphaGeometry, published: 228).",
        "",
    ]
    lines += _summary_table(s, methods)
    if rep["unproved"]:
        lines += ["", "Not proved:", ""] + [
            f"- `{u['problem']}`: {u['reason'][:300]}" for u in rep["unproved"]
        ]
    return lines


def notebooks(out):
    out.mkdir(parents=True, exist_ok=True)
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        target = out / nb.name
        if not target.exists() or target.read_bytes() != nb.read_bytes():
            shutil.copyfile(nb, target)
