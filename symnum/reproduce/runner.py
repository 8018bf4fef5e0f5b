"""Run reproduction items and compare what they compute with the thesis's printed values."""

import json
import sys
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from symnum._io import atomic_path, atomic_write
from symnum.reproduce import registry
from symnum.reproduce.compare import CheckResult, compare, plain
from symnum.reproduce.expected import load_expected
from symnum.reproduce.guard import no_expected_values


@dataclass
class Context:
    """What an item's compute function receives.

    Attributes
    ----------
    item_id : str
    out_dir : Path
        ``papers/<thesis>/out``: where tables and figures go (through :meth:`write_table`,
        :meth:`save_figure`, which write atomically).
    quick : bool
        Reduced repetitions for statistical items (``--quick``); exact items ignore it.
    seed : int
        Base seed of every random experiment of the item.
    scheduler : str or None
        Address of a Dask scheduler; :meth:`sweep` hands its tasks there when set.
    executor : str
        Default executor of :meth:`sweep` when no scheduler is given.
    progress : bool
    """

    item_id: str
    out_dir: Path
    quick: bool = False
    seed: int = 0
    scheduler: str = None
    executor: str = "local"
    progress: bool = False
    outputs: list = field(default_factory=list)

    @property
    def stem(self):
        return self.item_id.split(":", 1)[1]

    def repeats(self, full, quick):
        """`quick` repetitions under ``--quick``, else `full`."""
        return quick if self.quick else full

    def write_table(self, frame, suffix=""):
        """Write a pandas DataFrame as ``<item>[-suffix].csv`` and ``.md`` under :attr:`out_dir`."""
        stem = self.stem + (f"-{suffix}" if suffix else "")
        csv = atomic_write(self.out_dir / f"{stem}.csv", frame.to_csv(index=False))
        md = atomic_write(self.out_dir / f"{stem}.md", _markdown(frame))
        self.outputs += [str(csv), str(md)]
        return csv, md

    def save_figure(self, fig, suffix=""):
        """Save a matplotlib figure as ``<item>[-suffix].png`` under :attr:`out_dir` and close it."""
        import matplotlib.pyplot as plt

        path = self.out_dir / (self.stem + (f"-{suffix}" if suffix else "") + ".png")
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format="png", dpi=110, bbox_inches="tight")
        plt.close(fig)
        self.outputs.append(str(path))
        return path

    def sweep(self, func, grid, **kwargs):
        """:func:`symnum.experiments.sweep` with this item's seed, progress and executor or scheduler."""
        from symnum.experiments import sweep

        kwargs.setdefault("seed", self.seed)
        kwargs.setdefault("progress", self.progress)
        if self.scheduler:
            kwargs.setdefault("executor", "dask")
            kwargs.setdefault("address", self.scheduler)
        else:
            kwargs.setdefault("executor", self.executor)
        return sweep(func, grid, **kwargs)


@dataclass
class ItemReport:
    """Outcome of one item: verdict ``pass`` (every check passes or differs as documented), ``fail`` (a
    check fails) or ``error`` (the item did not run), its checks and outputs."""

    id: str
    kind: str
    title: str
    verdict: str
    checks: list
    seconds: float
    error: str = ""
    outputs: list = field(default_factory=list)
    source: str = ""  # where the thesis prints it (the item's ``source`` in expected.toml)

    def as_dict(self):
        return {
            "id": self.id,
            "kind": self.kind,
            "title": self.title,
            "verdict": self.verdict,
            "seconds": round(self.seconds, 3),
            "error": self.error,
            "checks": [c.as_dict() for c in self.checks],
            "outputs": self.outputs,
            "source": self.source,
        }


@dataclass
class Report:
    """All item reports of one run, and what the run was (``meta``: seed, quick, executor, start time,
    seconds, library versions)."""

    items: list
    meta: dict = field(default_factory=dict)

    @property
    def exit_code(self):
        """0 when no check fails and no item errors, else 1 — whatever the kind of the item.

        The kind says how a check was chosen (exact digits, a statistical band, a qualitative claim), not
        whether it counts. A documented difference (``expected_difference``) does not fail the run.
        """
        return 1 if any(r.verdict != "pass" for r in self.items) else 0

    def known_differences(self):
        """``[(item id, check name, reason)]``: every check that differs from the thesis as documented."""
        return [
            (r.id, c.name, c.expected_difference) for r in self.items for c in r.checks if c.status == "known"
        ]

    def as_dict(self):
        return {"items": [r.as_dict() for r in self.items], "meta": self.meta}

    def counts(self):
        """``{"items": {verdict: n}, "checks": {status: n}}`` — what the summary and the HTML report show."""
        checks = [c for r in self.items for c in r.checks]
        return {
            "items": {v: sum(r.verdict == v for r in self.items) for v in ("pass", "fail", "error")},
            "checks": {s: sum(c.status == s for c in checks) for s in ("pass", "known", "fail")},
        }

    def write_json(self, path):
        return atomic_write(path, json.dumps(self.as_dict(), indent=2, default=str) + "\n")

    def table(self):
        """The comparison report: one row per check (expected, ours, difference, tolerance and where it comes
        from, verdict), then the summary."""
        rows = [("item", "kind", "check", "expected", "ours", "difference", "tolerance", "origin", "verdict")]
        for r in self.items:
            if not r.checks:
                last = (r.error.strip().splitlines() or ["?"])[-1]
                rows.append((r.id, r.kind, "-", "-", "-", "-", "-", "-", f"{r.verdict}: {last}"))
            for c in r.checks:
                word = {"pass": "pass", "known": "known difference", "fail": "FAIL"}[c.status]
                verdict = word + (f" ({c.message})" if c.message else "")
                diff = "-" if c.difference is None else _short(c.difference)
                origin = _short(c.origin or "-", 40)
                row = (
                    r.id,
                    r.kind,
                    c.name,
                    _short(c.expected),
                    _short(c.got),
                    diff,
                    c.tolerance,
                    origin,
                    verdict,
                )
                rows.append(row)
        return _columns(rows) + "\n" + self.summary()

    def summary(self):
        """Counts of items and checks, then every failed check and every documented difference with its
        reason (the erratum or why the thesis's number cannot be matched)."""
        counts, status = self.counts()["items"], self.counts()["checks"]
        lines = [
            f"{len(self.items)} items: {counts['pass']} pass, {counts['fail']} fail, "
            f"{counts['error']} error; "
            f"{sum(status.values())} checks: {status['pass']} pass, {status['known']} known differences, "
            f"{status['fail']} fail"
        ]
        failed = [(r.id, c) for r in self.items for c in r.checks if c.status == "fail"]
        if failed:
            lines.append("failed checks:")
            lines += [f"  {i} {c.name}: {c.message or 'outside ' + c.tolerance}" for i, c in failed]
        errors = [r for r in self.items if r.verdict == "error"]
        if errors:
            lines.append("items in error:")
            lines += [f"  {r.id}: {(r.error.strip().splitlines() or ['?'])[-1]}" for r in errors]
        known = self.known_differences()
        if known:
            lines.append("known differences (expected_difference, see ERRATA.md):")
            lines += [f"  {i} {name}: {reason}" for i, name, reason in known]
        return "\n".join(lines)


def run_item(item, values, ctx):
    """Compute `item` in `ctx` and compare with its printed `values` (an ItemValues or None)."""
    start = time.perf_counter()
    if values is None:
        error = f"no printed values for {item.id} in papers/{item.thesis}/expected.toml"
        return ItemReport(item.id, item.kind, item.title, "error", [], 0.0, error)
    try:
        # The comparison is the harness's alone: no compute function may read a printed value.
        with no_expected_values(item.id):
            ours = item.compute(ctx)
        if not isinstance(ours, dict):
            raise TypeError(f"compute function of {item.id} returned {type(ours).__name__}, not a dict")
    except Exception:
        seconds = time.perf_counter() - start
        return ItemReport(
            item.id,
            item.kind,
            item.title,
            "error",
            [],
            seconds,
            traceback.format_exc(),
            ctx.outputs,
            values.source,
        )
    checks = [_check(c, ours) for c in values.checks]
    verdict = "pass" if all(c.passed for c in checks) else "fail"
    seconds = time.perf_counter() - start
    return ItemReport(
        item.id, item.kind, item.title, verdict, checks, seconds, "", ctx.outputs, values.source
    )


def _check(check, ours):
    if check.name not in ours:
        return CheckResult(check.name, check.expected, None, None, "-", False, "not computed by the item")
    return compare(check, ours[check.name])


def run(
    patterns=None,
    *,
    papers_dir=None,
    quick=False,
    seed=0,
    scheduler=None,
    executor="local",
    progress=None,
    out_dir=None,
):
    """Run the items matching `patterns` (all registered items when None) and return a :class:`Report`.

    Parameters
    ----------
    patterns : list of str, optional
        Item ids, thesis names or globs (see :func:`symnum.reproduce.registry.select`).
    papers_dir : path, optional
        The ``papers/`` folder (default: :func:`symnum.reproduce.registry.default_papers_dir`).
    quick : bool
        Reduced repetitions for statistical items.
    seed : int
    scheduler : str, optional
        Dask scheduler address for the items' sweeps.
    executor : {"local", "process", "dask"}
    progress : bool, optional
        Progress bar on stderr; default: when stderr is a terminal.
    out_dir : path, optional
        Where outputs go, one folder per thesis (default: ``papers/<thesis>/out``).
    """
    root = Path(papers_dir) if papers_dir is not None else registry.default_papers_dir()
    registry.discover(root)
    chosen = registry.items() if patterns is None else registry.select(patterns)
    progress = sys.stderr.isatty() if progress is None else progress
    started, clock = time.strftime("%Y-%m-%dT%H:%M:%S%z"), time.perf_counter()
    expected = {}
    reports = [_broken_report(path, error) for path, error in registry.broken_scripts().items()]
    for item in _progress(chosen, progress):
        if item.thesis not in expected:
            expected[item.thesis] = load_expected(root / item.thesis / "expected.toml")
        ctx = Context(item.id, _out(root, out_dir, item.thesis), quick, seed, scheduler, executor, progress)
        reports.append(run_item(item, expected[item.thesis]["items"].get(item.name), ctx))
    _write_thesis_reports(root, reports, out_dir)
    meta = {"seed": seed, "quick": quick, "executor": "dask" if scheduler else executor, "started": started,
            "seconds": round(time.perf_counter() - clock, 1), "versions": versions()}  # fmt: skip
    return Report(reports, meta)


def versions():
    """Versions of Python and of the libraries the results depend on (for reports)."""
    import platform
    from importlib import metadata

    out = {"python": platform.python_version()}
    for name in ("symnum", "numpy", "scipy", "sympy", "mpmath", "python-flint"):
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def _out(root, out_dir, folder):
    return root / folder / "out" if out_dir is None else Path(out_dir) / folder


def _broken_report(path, error):
    """A script that could not be loaded is reported as an item in error (its items cannot run)."""
    path = Path(path)
    script_id = f"{path.parent.name}:{path.name}"
    return ItemReport(script_id, "script", f"item script {path}", "error", [], 0.0, error)


def _progress(chosen, on):
    """The items, through a tqdm bar on stderr showing the current item's id and the elapsed time."""
    if not on:
        yield from chosen
        return
    from tqdm.auto import tqdm

    with tqdm(chosen, desc="reproduce", unit="item", file=sys.stderr) as bar:
        for item in bar:
            bar.set_description_str(item.id)
            yield item


def _write_thesis_reports(root, reports, out_dir=None):
    """Write ``papers/<thesis>/out/report.md``: the printed values beside ours, for each thesis run."""
    for thesis in sorted({r.id.split(":")[0] for r in reports}):
        mine = Report([r for r in reports if r.id.startswith(thesis + ":")])
        report = f"# {thesis}\n\n```\n{mine.table()}\n```\n"
        atomic_write(_out(root, out_dir, registry.folder(thesis)) / "report.md", report)


def _short(value, width=36):
    text = json.dumps(plain(value)) if not isinstance(value, str) else value
    return text if len(text) <= width else text[: width - 3] + "..."


def _columns(rows):
    widths = [max(len(str(r[i])) for r in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(str(v).ljust(w) for v, w in zip(row, widths, strict=True)).rstrip() for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _markdown(frame):
    header = "| " + " | ".join(map(str, frame.columns)) + " |"
    rule = "|" + "---|" * len(frame.columns)
    body = ["| " + " | ".join(map(str, row)) + " |" for row in frame.itertuples(index=False)]
    return "\n".join([header, rule, *body]) + "\n"
