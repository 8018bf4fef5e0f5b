"""The mutation job (issue 17): mutmut over the modules the reproduction items exercise, against the items
(``symnum reproduce --quick``, one test per item: tests/reproduce/test_items_gate.py) and the module's tests.

Run it through ``.ci/run-mutation`` (a fresh clone: mutmut rewrites the files it mutates). Here, in that
clone: for each group, write the ``[mutmut]`` section of setup.cfg, run ``mutmut run``, read its results
(``mutants/**/*.meta``) and write ``mutation-report/<group>.md`` (score per file, every surviving mutant with
its diff) and ``mutation-report/summary.md``. The score is killed / all mutants of the group's files: a
mutant no selected test reaches counts as not killed, a timeout as killed.

    python .ci/mutation.py digital rotations      # groups; none: every group
"""

import json
import re
import subprocess
import sys
import time
from pathlib import Path

GATE = "tests/reproduce/test_items_gate.py::test_item_passes"
PART2 = ["fig-4.5", "fig-4.6", "fig-4.7", "fig-4.8", "fig-5.1", "fig-5.2", "fig-5.3", "fig-5.5", "fig-5.6",
         "fig-5.7", "order"]  # fmt: skip
GROUPS = {
    "digital": {
        "mutate": ["symnum/digital/*"],
        "tests": ["tests/digital/test_digital_checks.py", "tests/digital/test_digital_core.py"],
        "items": [f"richard2011:{i}" for i in PART2],
    },
    "rotations": {
        "mutate": [f"symnum/rotations/{m}.py" for m in ("three_d", "decompose", "isoclinic")],
        "tests": ["tests/rotations/test_spec_checks.py", "tests/rotations/test_three_d.py"],
        "items": [f"richard2011:{i}" for i in ("examples", "fig-1.4", "fig-3.2", "fig-3.3")],
    },
    "vision": {
        "mutate": [f"symnum/vision/{m}.py" for m in ("p3p", "kruppa", "camera")],
        "tests": [f"tests/vision/test_{m}.py" for m in ("p3p", "kruppa", "camera_epipolar")],
        "items": [f"bondyfalat2000:{i}" for i in ("table-2.1", "fig-2.2", "table-2.3", "table-2.4", "fig-2.6",
                                                  "fig-2.7")],
    },
    "polys": {
        "mutate": [f"symnum/polys/{m}.py" for m in ("resultants", "quotient", "solve", "iterative", "_core",
                                                     "_linalg")],
        "tests": [f"tests/polys/test_{m}.py" for m in ("resultants", "iterative", "solve")],
        "items": [f"bondyfalat2000:{i}" for i in ("example-1", "sing", "table-1.1", "table-2.1")],
    },
}  # fmt: skip
KILLED = {1, 3, 36, 24, -24, 152, 255, 37}
SURVIVED = {0, 5, 33, 34, 35}


def configure(group):
    spec = GROUPS[group]
    lines = ["[mutmut]", "source_paths = symnum", "also_copy = papers/", "only_mutate ="]
    lines += [f"    {g}" for g in spec["mutate"]]
    lines += ["pytest_add_cli_args =", "    --runslow", "    -p", "    no:cacheprovider", "    -q"]
    lines += ["pytest_add_cli_args_test_selection ="] + [f"    {t}" for t in spec["tests"]]
    lines += [f"    {GATE}[{i}]" for i in spec["items"]]
    cfg = Path("setup.cfg")
    text = re.sub(r"\n\[mutmut\]\n(?:.*\n?)*?(?=\n\[|\Z)", "\n", cfg.read_text())
    cfg.write_text(text.rstrip() + "\n\n" + "\n".join(lines) + "\n")


def results(spec):
    """{file: {mutant key: exit code}} for the group's files, from mutmut's .meta files."""
    out = {}
    for meta in sorted(Path("mutants").rglob("*.py.meta")):
        source = str(meta.relative_to("mutants"))[: -len(".meta")]
        if any(Path(source).match(g) for g in spec["mutate"]):
            out[source] = json.loads(meta.read_text())["exit_code_by_key"]
    return out


def show(key):
    done = subprocess.run([sys.executable, "-m", "mutmut", "show", key], capture_output=True, text=True)
    return done.stdout.strip()


def run_group(group, children):
    configure(group)
    subprocess.run(["rm", "-rf", "mutants"], check=True)
    start = time.time()
    subprocess.run([sys.executable, "-m", "mutmut", "run", "--max-children", str(children)], check=False)
    seconds = time.time() - start
    by_file = results(GROUPS[group])
    rows, survivors = [], []
    for source, codes in by_file.items():
        killed = sum(c in KILLED for c in codes.values())
        missed = [k for k, c in codes.items() if c in SURVIVED or c is None]
        rows.append((source, len(codes), killed, len(missed)))
        survivors += [(source, k, codes[k]) for k in missed]
    total, killed = sum(r[1] for r in rows), sum(r[2] for r in rows)
    report = [f"# Mutation testing: {group}", "",
              f"{total} mutants, {killed} killed: score {killed / max(total, 1):.1%}; "
              f"{seconds / 60:.1f} min wall ({children} worker(s)).", "",
              "| file | mutants | killed | not killed | score |", "|---|---|---|---|---|"]  # fmt: skip
    report += [f"| `{s}` | {n} | {k} | {m} | {k / max(n, 1):.1%} |" for s, n, k, m in rows]
    report += ["", "## Not killed (exit code: 0 survived, 33 no test reaches it, None not run)", ""]
    for _source, key, code in survivors:
        report += [f"### `{key}` ({code})", "", "```diff", show(key), "```", ""]
    out = Path("mutation-report")
    out.mkdir(exist_ok=True)
    (out / f"{group}.md").write_text("\n".join(report) + "\n")
    return group, total, killed, seconds


def main(argv):
    children = 1
    if argv[:1] == ["--children"]:
        children, argv = int(argv[1]), argv[2:]
    groups = argv or list(GROUPS)
    unknown = sorted(set(groups) - set(GROUPS))
    if unknown:
        raise SystemExit(f"unknown group(s) {unknown}; known: {', '.join(GROUPS)}")
    done = [run_group(g, children) for g in groups]
    lines = ["| group | mutants | killed | score | minutes |", "|---|---|---|---|---|"]
    lines += [f"| {g} | {n} | {k} | {k / max(n, 1):.1%} | {s / 60:.1f} |" for g, n, k, s in done]
    summary = Path("mutation-report") / "summary.md"
    summary.write_text("# Mutation testing\n\n" + "\n".join(lines) + "\n")
    print(summary.read_text())


if __name__ == "__main__":
    main(sys.argv[1:])
