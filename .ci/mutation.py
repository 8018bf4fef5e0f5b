"""The mutation job (issue 17): mutmut over the modules the reproduction items exercise, against the items
(``symnum reproduce --quick``, one test per item: tests/reproduce/test_items_gate.py), the module's tests,
its property tests and its docstring examples (.ci/mutation_doctests.py).

Run it through ``.ci/run-mutation`` (a fresh clone: mutmut rewrites the files it mutates). Here, in that
clone: for each group, write the ``[mutmut]`` section of setup.cfg, run ``mutmut run``, read its results
(``mutants/**/*.meta``) and write ``mutation-report/<group>.md`` (the counts per file, every mutant not
killed with its diff) and ``mutation-report/summary.md``.

mutmut maps each function to the tests that call it (a first run of the whole selection through its
trampolines) and runs, for each mutant, only those tests, fastest first, stopping at the first failure.

Counting. *killed*: a selected test failed, or timed out / crashed (mutmut's timeout is 15x the tests' own
time); *equivalent*: listed in .ci/mutation-equivalent.toml with the reason, and the mutated line recorded
there is still the mutant's line (else the entry is stale and the mutant counts as survived); *survived*:
every test reaching it passed; *not reached*: no selected test calls the function; *not run*: the run
stopped before it. The raw score is killed / all; the adjusted score killed / (all - equivalent).

Triage of the mutants not killed. An entry of the same file with ``kind = "outside"`` (and its mutated line
and reason) marks a survivor, or a mutant no test reaches, as outside any formula the thesis prints and
without a meaningful observable (plot styling, a default repetition count, the range of a random scene
sampler): the report lists it as "survived (outside a printed formula: reason)" and it STILL counts as not
killed in both scores (only an equivalent mutant leaves the denominator). Every other mutant not killed is
*untriaged*; the report and the summary give their number (the target is 0).

Sampling. ``--sample N`` runs, in each file, a seeded uniform sample of N of its mutants (every mutant
when the file has fewer) and counts only those: the score is then an estimate, reported with its 95 %
Wilson interval. The sample is a function of the mutants' names only (sorted, shuffled with a fixed seed),
so a rerun or a report finds the same sample; it is stored in mutants/sample.json.

    python .ci/mutation.py digital rotations      # groups; none: every group
    python .ci/mutation.py --sample 150 vision    # a seeded sample of 150 mutants per file
    python .ci/mutation.py --rerun digital        # keep mutants/, rerun the mutants not killed or timed out
    python .ci/mutation.py --rerun --sample 150 vision  # keep mutants/, sample them, run the sample
    python .ci/mutation.py --report digital       # only rewrite the report from mutants/
    python .ci/mutation.py --summary              # only mutation-report/summary.md, from the groups' reports
    python .ci/mutation.py --files vision         # only list the files the groups mutate
    python .ci/mutation.py --entries [--fix]      # hold the equivalence entries against today's mutants

Entries. An entry names its mutant by mutmut's number within the function, which moves when a line above
the mutated one changes. ``--entries`` generates the mutants of the current source (mutmut's generator, in
this process, no test run) and sorts every entry of .ci/mutation-equivalent.toml into *current* (its line
is its mutant's), *moved* (the same line is now another mutant of the same function; ``--fix`` renames the
entry), *stale* (no mutant of the function makes that line: triage it again or delete it) and *gone* (no
such function or module); it exits 1 unless every entry is current.
"""

import json
import math
import os
import random
import re
import subprocess
import sys
import time
import types
from difflib import ndiff
from pathlib import Path

import tomllib

GATE = "tests/reproduce/test_items_gate.py"
DOCTESTS = ".ci/mutation_doctests.py"
EQUIVALENT = Path(".ci/mutation-equivalent.toml")
KINDS = ("equivalent", "outside")  # the triage of an entry of EQUIVALENT (default "equivalent")
# The exhaustive study of App. E (10^4 radii x 20 scales, ~10 minutes): its reduced versions are selected.
SWEEP_FULL = "tests/digital/test_digital_sweep.py::test_exhaustive_sweep_every_radius_to_10_000_every_k_to_20"
# The full grid of check 14 (1.5 minutes): its reduced grid runs in the selection.
BOUND_FULL = "tests/digital/test_digital_checks.py::test_check_14_bound_421_full_grid"
# The 10^6-pose P3P runs (a minute each) repeat the 2x10^4-pose test of the same code path at a finer rate.
P3P_MILLION = "tests/vision/test_p3p.py::test_random_poses_million"
# The slow, high-dimensional versions of the rotation tests (n up to 15, minutes each), whose low-dimensional
# versions run in the selection anyway.
ROTATIONS_FULL = [
    "tests/rotations/test_decompose.py::test_exact_rotations_reconstruct_full",
    "tests/rotations/test_issue20_findings.py::test_default_ga_exact_on_uniform_and_clustered_angles_full",
    "tests/rotations/test_invariant_baseline.py::test_adversarial_kinds_high_dimensions",
    "tests/rotations/test_logexp.py::test_exact_log_exp_roundtrip[6",  # exact 6-D: a minute each; 4-D runs
]
# The 100-seed root counts and the template on every instance: their sampled versions run in the selection.
POLYS_FULL = [
    "tests/polys/test_solve.py::test_reference_root_counts_100_seeds",
    "tests/polys/test_template.py::test_template_agrees_with_solve_system_on_every_instance",
    # 2.5 minutes per run (200 systems, certified): every mutant of solve_system would pay it. It failed on
    # main at seed 0 earlier this session (a 'multiple' system; fixed in 24e7447).
    "tests/property/test_solve_system.py::test_certified_roots_are_roots_and_simple_roots_are_found",
    # 20 s each under mutmut's trampolines (0.5 s without); seeds 0, 1, 3, 4 of the same test run
    "tests/polys/test_solve_groebner.py::test_seeded_random_dense_systems_up_to_6_unknowns[2]",
    "tests/polys/test_solve_groebner.py::test_seeded_random_dense_systems_up_to_6_unknowns[5]",
]
# The exact engine's own tests: they reach no mutated function but the systems' definitions (groebner: 90 s
# a run for that), or test msolve.py's own root finding (the hand-off to it is in test_solve_groebner).
POLYS_EXACT_ONLY = ("ring", "groebner", "triangular", "msolve_roots")
ROOT = Path(__file__).resolve().parents[1]
POLYS_FLOAT = (
    "_core",
    "_linalg",
    "resultants",
    "quotient",
    "errors",
    "evaluate",
    "routes",
    "solutions",
    "solve",
    "iterative",
    "template",
    "systems",
)
GROUPS = {
    "digital": {
        "mutate": ["symnum/digital/*.py"],
        "skip": ["symnum/digital/__init__.py"],
        "tests": ["tests/digital", "tests/property/test_digital.py"],
        "deselect": [SWEEP_FULL, BOUND_FULL],
    },
    "rotations": {
        "mutate": ["symnum/rotations/*.py"],
        "skip": ["symnum/rotations/__init__.py"],
        "tests": ["tests/rotations", "tests/property/test_decompose.py", "tests/property/test_validity.py"],
        "deselect": ROTATIONS_FULL,
    },
    "vision": {
        # P3P is the front door p3p.py, its solver modules _p3p_*.py and the régionnement p3p_regions.py
        "mutate": [f"symnum/vision/{m}.py" for m in ("p3p", "p3p_regions", "kruppa", "camera")]
        + [str(p.relative_to(ROOT)) for p in sorted((ROOT / "symnum/vision").glob("_p3p_*.py"))],
        "skip": [],
        "tests": ["tests/vision", "tests/property/test_p3p.py"],
        "deselect": [P3P_MILLION],
    },
    # The float and matrix layer of Part I ch. 1 that the items run (Macaulay/Sylvester/Bezoutian matrices,
    # quotients, eigen- and power-iteration solving, the compiled P3P template); not the exact engine
    # (ring, fraction, groebner, triangular and their solvers gbsolve, certify, modular, msolve), which the
    # Part I and Part II items do not call (only symnum.proving does, for the prover items).
    "polys": {
        "mutate": [f"symnum/polys/{m}.py" for m in POLYS_FLOAT],
        "skip": [],
        # every test of tests/polys but the exact engine's own (see POLYS_EXACT_ONLY): solve.py's Gröbner
        # route and certificate (issue 16) included, and the tests written against this group's survivors
        "tests": [
            f"tests/polys/{p.name}"
            for p in sorted((ROOT / "tests/polys").glob("test_*.py"))
            if p.stem.removeprefix("test_") not in POLYS_EXACT_ONLY
        ]
        + ["tests/property/test_solve_system.py", "tests/property/test_kernels.py"],
        "deselect": POLYS_FULL,
    },
}  # fmt: skip
# mutmut's exit codes (mutmut/stats.py): 1, 3 a test failed; 36, ±24, 152, 255 timeout (SIGXCPU); -9 the
# hard CPU limit's SIGKILL, -11 a crash; 37 a type check (unused here).
# 5 pytest collected no test; 2 interrupted, 34 skipped: run again by --rerun.
# A timeout is counted as killed, but mutmut's limit is also a wall-clock one ((tests' time + 1 s) x 15): on a
# loaded machine a mutant can time out that its tests would pass, so --rerun runs the timed-out ones again.
KILLED = {1, 3, 37}
TIMEOUT = {36, 24, -24, 152, 255, -9, -11}
SURVIVED = {0, 35}
NO_TESTS = {33, 5}
NOT_RUN = {None, 2, 34}
NOT_KILLED = SURVIVED | NO_TESTS | NOT_RUN
SAMPLE = Path("mutants/sample.json")
SAMPLE_SEED = 17


def module_name(path):
    return str(path)[: -len(".py")].replace("/", ".").removesuffix(".__init__")


def mutated_files(spec):
    files = sorted({p for g in spec["mutate"] for p in Path().glob(g)})
    return [p for p in files if str(p) not in spec["skip"]]


def configure(group):
    """Write the group's [mutmut] section into setup.cfg (the clone's copy)."""
    spec = GROUPS[group]
    # tests/ in also_copy: mutmut copies a file into mutants/ only once, also_copy every run (a --rerun
    # after new tests must run them)
    lines = ["[mutmut]", "source_paths = symnum", "also_copy =", "    papers/", "    .ci/", "    tests/"]
    lines += ["only_mutate ="]
    lines += [f"    {g}" for g in spec["mutate"]]
    if spec["skip"]:  # an empty list would read as the pattern ""
        lines += ["do_not_mutate ="] + [f"    {g}" for g in spec["skip"]]
    # one profile for every run: hypothesis's 200 examples from a fixed seed (--runslow would pick 5000)
    lines += ["pytest_add_cli_args ="]
    lines += [f"    {a}" for a in ("--runslow", "-p", "no:cacheprovider", "-p", "mutation_plugin", "-q",
                                   "--hypothesis-profile=symnum", "--hypothesis-seed=0")]  # fmt: skip
    lines += ["pytest_add_cli_args_test_selection ="] + [f"    {t}" for t in spec["tests"]]
    lines += [f"    --deselect={t}" for t in spec["deselect"]]
    lines += [f"    {DOCTESTS}", f"    {GATE}"]
    cfg = Path("setup.cfg")
    text = re.sub(r"\n\[mutmut\]\n(?:.*\n?)*?(?=\n\[|\Z)", "\n", cfg.read_text())
    cfg.write_text(text.rstrip() + "\n\n" + "\n".join(lines) + "\n")
    os.environ["SYMNUM_MUTATION_DOCTESTS"] = " ".join(module_name(p) for p in mutated_files(spec))
    # mutation_plugin (caches emptied in each mutant's process) is imported from .ci
    path = [str(Path(".ci").resolve()), *filter(None, [os.environ.get("PYTHONPATH")])]
    os.environ["PYTHONPATH"] = os.pathsep.join(path)


def results(spec):
    """{file: {mutant name: exit code}} for the group's files, from mutmut's .meta files (only the sampled
    mutants when the group was sampled)."""
    sample = set(json.loads(SAMPLE.read_text())["names"]) if SAMPLE.exists() else None
    out = {}
    for path in mutated_files(spec):
        meta = Path("mutants") / f"{path}.meta"
        if meta.exists():
            codes = json.loads(meta.read_text())["exit_code_by_key"]
            out[str(path)] = {k: c for k, c in codes.items() if sample is None or k in sample}
    return out


def draw_sample(by_file, size):
    """A seeded uniform sample of `size` mutants per file (a function of the names only)."""
    names = []
    for source in sorted(by_file):
        keys = sorted(by_file[source])
        random.Random(f"{SAMPLE_SEED}:{source}").shuffle(keys)
        names += keys[:size]
    SAMPLE.write_text(json.dumps({"size": size, "seed": SAMPLE_SEED, "names": sorted(names)}, indent=1))
    return names


def generate(group):
    """Let mutmut write the mutants (.meta files) and its test map (mutants/mutmut-stats.json) without
    running a mutant: a filter that matches no mutant makes it stop right after them."""
    Path("mutants").mkdir(exist_ok=True)
    log = Path(f"mutants/mutmut-{group}-generate.log")
    with open(log, "w") as out:
        subprocess.run([str(mutmut_script()), "run", "no-such-mutant"], check=False, stdout=out, stderr=out)
    text = log.read_text(errors="replace")
    # the test map can be written before the clean run fails: then no mutant would run (all "not run")
    if not Path("mutants/mutmut-stats.json").exists() or "Failed to run clean test" in text:
        raise SystemExit(f"mutmut's clean run of the tests failed; the end of {log}:\n{text[-3000:]}")


def mutmut_script():
    return Path(sys.executable).parent / "mutmut"  # the script: `python -m mutmut` re-imports itself


def wilson(k, n, z=1.96):
    """The 95 % Wilson score interval of a proportion k / n."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def diffs(keys):
    """{mutant name: unified diff}: mutmut's own diff, in this process (`mutmut show` per mutant is slow)."""
    from mutmut.mutation.diff_apply import find_mutant, get_diff_for_mutant

    out = {}
    for key in keys:
        try:
            out[key] = get_diff_for_mutant(key, path=find_mutant(key).path).strip()
        except Exception as exc:  # a stale or odd mutant: say so in the report, keep going
            out[key] = f"(no diff: {exc})"
    return out


def mutated_lines(diff):
    return [
        line[1:].strip() for line in diff.splitlines() if line.startswith("+") and not line.startswith("+++")
    ]


def load_equivalent():
    if not EQUIVALENT.exists():
        return {}
    return tomllib.loads(EQUIVALENT.read_text())


def classify(by_file):
    """Per file: counts and the list of (mutant, status, diff, triage) not killed, where triage is the
    reason of a current ``kind = "outside"`` entry or None (untriaged)."""
    equivalent = load_equivalent()
    open_keys = [k for codes in by_file.values() for k, c in codes.items() if c in NOT_KILLED]
    listed = [k for k in equivalent if any(k in codes for codes in by_file.values())]
    diff_of = diffs(sorted(set(open_keys) | set(listed)))
    rows, open_mutants, problems = [], [], []
    counts = ("all", "killed", "timeout", "equivalent", "survived", "outside", "no_tests", "not_run")
    for source, codes in by_file.items():
        n = dict.fromkeys(counts, 0)
        for key, code in codes.items():
            n["all"] += 1
            entry = equivalent.get(key)
            kind = entry.get("kind", "equivalent") if entry else None
            if entry and kind not in KINDS:
                problems.append(f"`{key}`: unknown kind {kind!r} (known: {', '.join(KINDS)})")
                entry = None
            if code in KILLED | TIMEOUT:
                n["killed" if code in KILLED else "timeout"] += 1
                if entry:
                    problems.append(f"`{key}` is listed as {kind} but a test kills it ({code})")
                continue
            current = entry and entry.get("mutated", "").strip() in mutated_lines(diff_of[key])
            if entry and not current and code not in NOT_RUN:
                problems.append(f"`{key}`: the {kind} entry is stale (its mutated line is not the mutant's)")
            if current and kind == "equivalent" and code in SURVIVED:
                n["equivalent"] += 1
                continue
            status = "survived" if code in SURVIVED else "no_tests" if code in NO_TESTS else "not_run"
            n[status] += 1
            # outside a printed formula: triaged, still not killed (only a mutant that ran)
            triage = entry["reason"] if current and kind == "outside" and status != "not_run" else None
            n["outside"] += triage is not None
            open_mutants.append((source, key, status, diff_of.get(key, ""), triage))
        rows.append((source, n))
    return rows, open_mutants, problems


def untriaged(n):
    """Mutants not killed, not equivalent and not triaged as outside a printed formula."""
    return n["survived"] + n["no_tests"] + n["not_run"] - n.get("outside", 0)


def score(n):
    killed = n["killed"] + n["timeout"]
    raw = killed / max(n["all"], 1)
    adjusted = killed / max(n["all"] - n["equivalent"], 1)
    return killed, raw, adjusted


def total(rows):
    out = dict.fromkeys(rows[0][1], 0) if rows else {}
    for _, n in rows:
        for k, v in n.items():
            out[k] += v
    return out


TABLE_HEAD = [
    "| file | mutants | killed (timeout) | equivalent | survived | not reached | not run | of these outside |"
    " untriaged | raw | adjusted | 95 % interval |",
    "|---|---|---|---|---|---|---|---|---|---|---|---|",
]


def table_row(name, n):
    killed, raw, adjusted = score(n)
    low, high = wilson(killed, n["all"] - n["equivalent"])
    interval = f"{low:.0%}–{high:.0%}" if n.get("population", n["all"]) > n["all"] else "exact"
    mutants = f"{n['all']} of {n['population']}" if n.get("population", n["all"]) > n["all"] else n["all"]
    return (f"| {name} | {mutants} | {killed} ({n['timeout']}) | {n['equivalent']} | {n['survived']} | "
            f"{n['no_tests']} | {n['not_run']} | {n.get('outside', 0)} | {untriaged(n)} | {raw:.1%} | "
            f"{adjusted:.1%} | {interval} |")  # fmt: skip


def population(spec):
    """{file: number of mutants} over every mutant of the group's files (sampled or not)."""
    out = {}
    for path in mutated_files(spec):
        meta = Path("mutants") / f"{path}.meta"
        if meta.exists():
            out[str(path)] = len(json.loads(meta.read_text())["exit_code_by_key"])
    return out


def write_report(group, seconds, children, add_to_previous=False):
    """mutation-report/<group>.md and .json. `seconds`: this run's wall time (None: a report rewrite, which
    keeps the recorded time; `add_to_previous`: a rerun, whose time adds to the recorded one)."""
    rows, open_mutants, problems = classify(results(GROUPS[group]))
    sizes = population(GROUPS[group])
    for source, n in rows:
        n["population"] = sizes.get(source, n["all"])
    all_n = total(rows)
    out = Path("mutation-report")
    out.mkdir(exist_ok=True)
    previous = out / f"{group}.json"
    recorded = json.loads(previous.read_text()).get("seconds") if previous.exists() else None
    if seconds is None:
        seconds = recorded
    elif add_to_previous and recorded is not None:
        seconds += recorded
    report = [f"# Mutation testing: {group}", ""]
    if seconds is not None:
        report += [f"{seconds / 60:.1f} min wall ({children} worker(s)), reruns included.", ""]
    if SAMPLE.exists():
        size = json.loads(SAMPLE.read_text())["size"]
        note = (f"A seeded uniform sample of {size} mutants per file (seed {SAMPLE_SEED}): the counts are of "
                "the sampled mutants, the score an estimate (95 % Wilson interval).")  # fmt: skip
        report += [note, ""]
    report += TABLE_HEAD + [table_row(f"`{s}`", n) for s, n in rows] + [table_row("all", all_n), ""]
    report += ["raw = killed / mutants; adjusted = killed / (mutants - equivalent) "
               "(equivalent: .ci/mutation-equivalent.toml, with the reasons). *Outside*: not killed, "
               "triaged as outside any formula the thesis prints (same file, `kind = \"outside\"`); "
               "they count as not killed in both scores. *Untriaged*: not killed and neither.",
               "", f"Untriaged: {untriaged(all_n)}.", ""]  # fmt: skip
    if problems:
        report += ["## Problems in the equivalence list", ""] + [f"- {p}" for p in problems] + [""]
    report += ["## Not killed", ""]
    for _source, key, status, diff, triage in open_mutants:
        label = f"{status} (outside a printed formula: {triage})" if triage else f"{status}, untriaged"
        report += [f"### `{key}`", "", label, "", "```diff", diff, "```", ""]
    (out / f"{group}.md").write_text("\n".join(report) + "\n")
    summary = {"rows": rows, "total": all_n, "seconds": seconds, "problems": problems,
               "open": [k for _, k, _, _, _ in open_mutants],
               "untriaged": [k for _, k, _, _, t in open_mutants if t is None]}  # fmt: skip
    previous.write_text(json.dumps(summary, indent=1))
    return group, all_n, seconds


def run_group(group, children, rerun=False, sample=None):
    configure(group)
    names = []
    start = time.time()  # generation and the test map (mutmut's "stats" run) included
    if rerun:
        if sample and not SAMPLE.exists():  # sample a full run's mutants (its test map is kept)
            draw_sample(results(GROUPS[group]), sample)
        else:  # the tests may have changed since: a new test map, so that new tests reach the mutants
            Path("mutants/mutmut-stats.json").unlink(missing_ok=True)
        by_file = results(GROUPS[group])
        names = [k for codes in by_file.values() for k, c in codes.items() if c in NOT_KILLED | TIMEOUT]
        if not names:
            return write_report(group, 0.0, children, add_to_previous=True)
    else:
        subprocess.run(["rm", "-rf", "mutants"], check=True)
        if sample:
            generate(group)
            names = draw_sample(results(GROUPS[group]), sample)
    cmd = [str(mutmut_script()), "run", "--max-children", str(children), *names]
    Path("mutants").mkdir(exist_ok=True)
    log = Path(f"mutants/mutmut-{group}.log")
    with open(log, "w") as out:  # its progress line is long: kept out of CI logs
        subprocess.run(cmd, check=False, stdout=out, stderr=subprocess.STDOUT)
    if not Path("mutants/mutmut-stats.json").exists():  # the clean run failed: no mutant ran
        tail = log.read_text(errors="replace")[-3000:]
        raise SystemExit(f"mutmut wrote no test map (its clean run failed?); the end of {log}:\n{tail}")
    return write_report(group, time.time() - start, children, add_to_previous=rerun)


def main(argv):
    children, mode, sample, names, files = 1, "run", None, [], False
    while argv:  # options and groups in any order
        flag, argv = argv[0], argv[1:]
        if not flag.startswith("--"):
            names.append(flag)
        elif flag in ("--children", "--sample"):
            if not argv[:1] or not argv[0].isdigit() or int(argv[0]) < 1:
                raise SystemExit(f"{flag} expects a positive integer, got {argv[:1] or 'nothing'}")
            value, argv = int(argv[0]), argv[1:]
            children, sample = (value, sample) if flag == "--children" else (children, value)
        elif flag in ("--rerun", "--report", "--summary"):
            mode = flag[2:]
        elif flag == "--files":  # for .ci/run-mutation: the files the groups mutate, whatever the mode
            files = True
        elif flag in ("--entries", "--fix"):
            mode = "fix" if flag == "--fix" or mode == "fix" else "entries"
        else:
            raise SystemExit(
                f"unknown option {flag}; known: --children N, --sample N, --rerun, --report, --summary,"
                " --files, --entries [--fix]"
            )
    if mode in ("entries", "fix"):
        return check_entries(fix=mode == "fix")
    groups = [] if mode == "summary" else names or list(GROUPS)
    unknown = sorted(set(groups) - set(GROUPS))
    if unknown:
        raise SystemExit(f"unknown group(s) {unknown}; known: {', '.join(GROUPS)}")
    if files:
        print("\n".join(str(p) for g in groups for p in mutated_files(GROUPS[g])))
        return
    for g in groups:
        if mode == "report":
            write_report(g, None, children)
        else:
            run_group(g, children, rerun=mode == "rerun", sample=sample)
    write_summary()


def function_bodies(path):
    """{mutant name: its function's lines} and the original's, for every mutant mutmut makes of `path`."""
    import mutmut.configuration
    from mutmut.mutation.file_mutation import mutate_file_contents

    # 3.8's generator reads only this setting: no [mutmut] section needed, the checkout is not touched
    mutmut.configuration._config = types.SimpleNamespace(do_not_mutate_patterns=[])
    made = mutate_file_contents(str(path), path.read_text())
    lines = made.code.splitlines()
    return {name: lines[span.start : span.end] for name, span in made.line_span_by_function_name.items()}


def lines_changed(bodies, name):
    """The lines the mutant `name` (a generated function's name) has instead of its original's."""
    base = name.rpartition("__mutmut_")[0]  # x_f, or xǁClassǁf for a method
    original, real = base + "__mutmut_orig", base.split("ǁ")[-1] if "ǁ" in base else base[2:]
    # both under the function's own name, as mutmut's diff shows them
    old, new = ([line.replace(n, real) for line in bodies[n]] for n in (original, name))
    return [line[2:].strip() for line in ndiff(old, new) if line.startswith("+ ")]


def sort_entries(entries):
    """{entry: (state, new name or None)} for the entries of EQUIVALENT (see the module's docstring)."""
    by_module = {}
    for key in entries:
        by_module.setdefault(key.rpartition(".x")[0], []).append(key)
    out = {}
    for module, keys in sorted(by_module.items()):
        path = ROOT.joinpath(*module.split(".")).with_suffix(".py")
        bodies = function_bodies(path) if path.exists() else {}
        for key in keys:
            name = key.rpartition(".")[2]
            line = entries[key].get("mutated", "").strip()
            twins = [n for n in bodies if n.rpartition("__mutmut_")[0] == name.rpartition("__mutmut_")[0]]
            if name in bodies and line in lines_changed(bodies, name):
                out[key] = ("current", None)
            elif not twins:
                out[key] = ("gone", None)
            else:
                found = [n for n in twins if not n.endswith("_orig") and line in lines_changed(bodies, n)]
                out[key] = ("moved", f"{module}.{found[0]}") if len(found) == 1 else ("stale", None)
    return out


def check_entries(fix=False):
    """Print the entries not current; with `fix`, rename the moved ones in EQUIVALENT. Exit status 1 unless
    every entry is (or, fixed, has become) current."""
    states = sort_entries(load_equivalent())
    for key, (state, new) in sorted(states.items()):
        if state != "current":
            print(f"{state:8} {key}" + (f" -> {new}" if new else ""))
    rename = {key: new for key, (state, new) in states.items() if state == "moved"}
    if fix and rename:
        names = [rename.get(key, key) for key in states]
        if len(set(names)) < len(names):
            raise SystemExit("two entries would get the same name: fix them by hand")
        # one substitution for all: a renamed entry never meets a second rename
        text = re.sub(
            r'^\["([^"]+)"\]', lambda m: f'["{rename.get(m[1], m[1])}"]', EQUIVALENT.read_text(), flags=re.M
        )
        EQUIVALENT.write_text(text)
    counts = {s: sum(v[0] == s for v in states.values()) for s in ("current", "moved", "stale", "gone")}
    print(", ".join(f"{n} {s}" for s, n in counts.items()))
    left = counts["stale"] + counts["gone"] + (0 if fix else counts["moved"])
    raise SystemExit(1 if left else 0)


def write_summary():
    """mutation-report/summary.md from every group's report present (groups may run separately): a row per
    file and per group."""
    lines = ["# Mutation testing", ""]
    for g in GROUPS:
        path = Path("mutation-report") / f"{g}.json"
        if not path.exists():
            continue
        data = json.loads(path.read_text())
        minutes = "?" if data["seconds"] is None else f"{data['seconds'] / 60:.0f}"
        lines += [f"## {g} ({minutes} min)", ""] + TABLE_HEAD
        lines += [table_row(f"`{source}`", n) for source, n in data["rows"]]
        lines += [table_row(f"{g}: all", data["total"]), ""]
        lines += [f"Untriaged in {g}: {untriaged(data['total'])}.", ""]
    summary = Path("mutation-report") / "summary.md"
    summary.write_text("\n".join(lines) + "\n")
    print(summary.read_text())


if __name__ == "__main__":
    main(sys.argv[1:])
