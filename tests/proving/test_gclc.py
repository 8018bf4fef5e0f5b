"""GCLC theorem files (issue 10): every file read, numeric instances hold, false variants never proved."""

import collections
import json
from pathlib import Path

import pytest

from symnum.polys.triangular import TriangularSet
from symnum.proving import coordinate_model, parse_statement, prove
from symnum.proving.corpora import corpus_path
from symnum.proving.gclc import (
    GclcError,
    conjecture_statement,
    model_instance,
    numeric_residual,
    parse_conjecture,
    ratio_number,
    read_collection,
    read_gclc_text,
    swapped_conjecture,
)
from symnum.proving.gclc_report import FILE_TOL, run_gclc
from symnum.proving.methods import evaluate, wu_remainders

PROVER = corpus_path("gclc:samples_prover")
COLLECTION = corpus_path("gclc:GoranPredovicCollection")
#: conjectures false as written in the file (papers/gclc-corpus/ERRATA.md), with the intended one
FALSE_AS_WRITTEN = {("thm_0930_NinePointsCircleExists", 0): ("perpendicular", "E", "G", "E", "M")}
#: a cheap subset for the default swapped-points test (the whole collection runs under --runslow):
#: rational constructions, a bisector (quadratic: the disproof is confirmed on both roots), a circle
QUICK = (
    "thm_0015_Thales",
    "thm_0090_Midpoint",
    "thm_0085_Incenter",
    "thm_0910_IsoscelesTriangleConstruction",
)


def _collection():
    return read_collection(COLLECTION)


@pytest.fixture(scope="module")
def theorems():
    return _collection()


@pytest.fixture(scope="module")
def by_stem(theorems):
    return {Path(t.path).stem: t for t in theorems}


def test_every_file_of_the_collection_is_read(theorems):
    assert len(theorems) == 104
    assert sum(len(t.conjectures) for t in theorems) == 113
    failed = [str(e) for t in theorems for e in t.errors + t.construction_errors]
    assert not failed, failed
    assert all(s is not None for t in theorems for s in t.statements)
    assert any(t.name == "Ceva's theorem" for t in theorems)


def test_unsupported_constructs_are_listed_by_name_and_count(theorems):
    counts = collections.Counter(u.command for t in theorems for u in t.unsupported)
    assert counts == collections.Counter()  # the collection uses only the supported commands


def test_numeric_instance_from_the_file_coordinates(theorems):
    """The conclusion holds at the file's own coordinates to a relative 1e-9 (the reading is right)."""
    assert FILE_TOL == 1e-9
    bad = []
    for th in theorems:
        for k in range(len(th.statements)):
            r = numeric_residual(th, k)
            if (Path(th.path).stem, k) not in FALSE_AS_WRITTEN and not r < FILE_TOL:
                bad.append((th.path, k, r))
    assert not bad, bad


@pytest.mark.parametrize("key", sorted(FALSE_AS_WRITTEN))
def test_conjecture_false_as_written_and_the_intended_one_holds(by_stem, key):
    """ERRATA: Nine Points Circle states GM ⊥ GE; E on the circle of diameter GM means EG ⊥ EM."""
    th = by_stem[key[0]]
    assert numeric_residual(th, key[1]) > 0.1  # false at the file's own coordinates
    st = conjecture_statement(th, FALSE_AS_WRITTEN[key], "intended")
    assert numeric_residual(type(th)(th.path, "x", statements=[st], trees=[FALSE_AS_WRITTEN[key]],
                                     values=th.values, roots=th.roots)) < 1e-12  # fmt: skip
    assert prove(st, "wu", timeout=60).status == "proved"
    assert prove(th.statements[key[1]], "wu", timeout=60).status == "disproved"


def test_truncated_decimal_ratios_are_the_fractions_the_text_states(by_stem):
    """Examples 57, 58 write 1/3 as 0.333333333: read literally the theorems are false by ~1e-9."""
    assert ratio_number("0.333333333") == ratio_number("1") / 3
    assert ratio_number("0.25") == ratio_number("1") / 4 and ratio_number("0.1234567") != 0
    for stem in ("thm_0257_Example57", "thm_0258_Example58"):
        th = by_stem[stem]
        assert [s.call.args[2] for s in th.steps if s.call.name == "ratio"] == [ratio_number("1") / 3] * (
            4 if stem.endswith("57") else 3
        )
        assert numeric_residual(th) < 1e-12


def test_true_statements_are_never_reported_disproved(by_stem):
    """Example 58 (Wu said 'disproved' when 0.333333333 was read literally) is proved (57: the slow run)."""
    assert prove(by_stem["thm_0258_Example58"].statements[0], "wu", timeout=60).status == "proved"


def test_numeric_method_confirms_counterexamples_on_the_chain(by_stem):
    """Viviani, Example 5.1: the compiled explicit formulas disagree with the chain (a kernel printing
    bug for x**-3); the numeric method checks the chain on every branch before claiming a counterexample."""
    for stem in ("thm_0300_Example5_1", "thm_0701_Viviani"):
        p = prove(by_stem[stem].statements[0], "numeric", timeout=60)
        assert p.status == "unknown", p
    assert prove(by_stem["thm_0930_NinePointsCircleExists"].statements[0], "numeric").status == "disproved"


def test_a_statement_true_on_one_choice_of_roots_is_not_disproved():
    """Wu and Gröbner see prem ≠ 0 on the unsplit component; the branch check keeps them from 'disproved'."""
    st = parse_statement(
        "expect: true\npoints O A P\nX = intersection(line(O, P), circle(O, A))\n"
        "Y = intersection(line(O, P), circle(O, A))\nshow equal_point(X, Y)\n"
    )
    for method in ("wu", "groebner"):
        p = prove(st, method, timeout=60)
        assert p.status == "unknown" and "holds for the roots" in p.reason, p


def test_quadratic_constructions_keep_their_coefficients(by_stem):
    """The equilateral triangle of file 0910: tan²(∠BAC) = 3 exactly (a, b, c share one denominator)."""
    th = by_stem["thm_0910_IsoscelesTriangleConstruction"]
    assert numeric_residual(th) < 1e-12
    assert prove(th.statements[0], "wu", timeout=60).status == "proved"


def test_other_samples_are_read_and_unsupported_commands_reported():
    ths = read_collection(PROVER)
    assert len(ths) == 115
    errors = sorted(f"{Path(e.path).name}:{e.line}" for t in ths for e in t.errors + t.construction_errors)
    # a picture with parallel lines (GCLC's deduction-control demo), a typo A_l for A_1 in an alternative
    # conjecture, free scalars { a } of an algebraic identity: each named with its file and line
    assert errors == ["DeductionControl.gcl:22", "thm_midpoint.gcl:23", "thm_simple_algebraic.gcl:5"], errors
    text = "point A 0 0\npoint B 1 0\nweird X A B\n% prove { collinear A B X }\n"
    th = read_gclc_text(text, "t.gcl")
    assert [(u.line, u.command) for u in th.unsupported] == [(3, "weird")]
    assert "unsupported command 'weird' (line 3)" in str(th.errors[0]) and "t.gcl:4" in str(th.errors[0])


def test_skip_and_prime_convention():
    text = (
        "point O 0 0\npoint A 4 0\n% skip\npoint B 0 4\noncircle B' O A\nmidpoint M A B\n"
        "% prove { perpendicular O M A B }\n%% prove { collinear O A B }\n"
    )
    th = read_gclc_text(text, "s.gcl")
    assert len(th.conjectures) == 1
    st = th.statements[0]
    assert [s.name for s in st.steps] == ["O", "A", "B", "M"] and st.steps[2].call.name == "on_circle"
    assert abs(th.values["t_B"] - 1.0) < 1e-12  # the picture point B is at 90°: tan(45°)
    assert numeric_residual(th, 0) < 1e-12 and prove(st, "wu").status == "proved"


def test_intersec2_follows_gclc_root_order():
    """GCLC's get_intersec2: line and circle, the larger y first (larger x for a horizontal line)."""
    text = (
        "point O 0 0\npoint A 5 0\npoint P 1 1\ncircle k O A\nline l O P\nintersec2 X Y l k\n"
        "point Q 0 3\nline h Q P\nintersec2 U V h k\n% prove { collinear O P X }\n"
    )
    th = read_gclc_text(text, "r.gcl")
    st = th.statements[0]
    names = {s.name: s.call.name for s in th.steps}
    assert names["X"] == "intersection" and names["Y"] == "other_intersection"
    # X has the larger y on the line y = x: the model's + root along the direction P − O
    assert th.roots == {"t_X": 0, "t_U": 1}  # U (larger y) is the - root along Q -> P (y decreasing)
    assert numeric_residual(th) < 1e-12 and prove(st, "wu").status == "proved"


def test_conjecture_parser_is_our_own():
    tree = parse_conjecture("{ equal { mult { 4 } { segment D M } } { segment A B } }")
    assert tree[0] == "equal" and tree[1][0] == "mult" and tree[2] == ("segment", "A", "B")
    with pytest.raises(GclcError, match="unknown operator"):
        parse_conjecture("{ equal { __import__ A } 1 }")


def test_angle_conjectures_as_tangents(by_stem):
    """Item 3: oriented angles mod π as tangents; the bisector's two roots (internal, external) both hold."""
    th = by_stem["thm_0085_Incenter"]
    st = th.statements[0]
    assert st.conclusions[0].name == "equal_angle"
    p = prove(st, "wu", timeout=60)
    assert p.status == "proved", p


def _swapped_never_proved(theorems, methods, timeout):
    wrong, checked = [], 0
    for th in theorems:
        for k in range(len(th.statements)):
            found = swapped_conjecture(th, k)
            assert found is not None, (th.path, k)
            tree, st, residual = found
            assert residual > 1e-6 and st.expect is False
            checked += 1
            for method in methods:
                p = prove(st, method, timeout=timeout)
                if p.status == "proved":
                    wrong.append((th.path, k, tree, method))
    return wrong, checked


def test_swapped_points_conjecture_is_never_proved_quick(by_stem):
    wrong, checked = _swapped_never_proved([by_stem[s] for s in QUICK], ("wu", "area"), 10)
    assert checked == len(QUICK) and not wrong, wrong


@pytest.mark.slow
def test_swapped_points_conjecture_is_never_proved_whole_collection(theorems):
    wrong, checked = _swapped_never_proved(theorems, ("wu", "groebner", "area", "binomial"), 10)
    assert checked == 113 and not wrong, wrong


def _wu_remainder_claims(theorem, k):
    """Issue 14's check on conjecture `k`: Wu's final remainders are exactly 0; for the swapped-points
    false variant each conclusion's remainder by the triangular set is a non-zero polynomial exactly
    where the conclusion fails at the file's instance (50 digits), and it does not vanish there."""
    w = wu_remainders(theorem.statements[k])
    assert all(r.is_zero() for rs in w.remainders for r in rs), (theorem.path, k)
    _, st, _ = swapped_conjecture(theorem, k)
    m = coordinate_model(st)
    at = model_instance(theorem, st, m)
    assert all(abs(v) <= 1e-40 * s for v, s in (evaluate(e.poly, at) for e in m.chain))  # on the chain
    chain = TriangularSet([e.poly for e in m.chain], m.ring)
    false = 0
    for c in m.conclusions:
        r = chain.remainder(c, strip=True)
        value, size = evaluate(c, at)
        if abs(value) > 1e-30 * size:  # the conclusion fails here: prem ≠ 0, and ≠ 0 here too
            rv, rs = evaluate(r, at)
            assert not r.is_zero() and abs(rv) > 1e-30 * rs, (theorem.path, k, str(c))
            false += 1
        else:  # I^a·c = Σ q_i A_i + r (initials' factors stripped): r vanishes where c does
            rv, rs = evaluate(r, at)
            assert abs(rv) <= 1e-30 * max(rs, 1), (theorem.path, k, str(c))
    assert false, (theorem.path, k, "the swapped conjecture holds at the file's instance")


@pytest.mark.parametrize("stem", QUICK)
def test_wu_remainders_zero_for_theorems_nonzero_at_the_instance_for_false_variants(by_stem, stem):
    th = by_stem[stem]
    for k in range(len(th.statements)):
        _wu_remainder_claims(th, k)


@pytest.mark.slow
def test_wu_remainders_zero_for_theorems_nonzero_at_the_instance_for_false_variants_all(theorems):
    checked = 0
    for th in theorems:
        for k in range(len(th.statements)):
            if (Path(th.path).stem, k) in FALSE_AS_WRITTEN:
                continue  # false as written: Wu's remainder is not 0 (test above)
            _wu_remainder_claims(th, k)
            checked += 1
    assert checked == 112


def test_gclc_report_rows_and_reasons(by_stem):
    report = run_gclc([by_stem["thm_0015_Thales"], by_stem["thm_0930_NinePointsCircleExists"]], ("wu",), 30)
    rows = {Path(t["path"]).stem: t for t in report["theorems"]}
    assert rows["thm_0015_Thales"]["methods"]["wu"]["status"] == "proved"
    assert rows["thm_0930_NinePointsCircleExists"]["proved_by"] == []
    assert "false at the file's own coordinates" in report["unproved"][0]["reason"]
    assert report["summary"]["wu"]["proved"] == 1 and report["summary"]["any"] == {"proved": 1, "theorems": 2}
    json.dumps(report)  # the --json output


def test_cli_gclc_json(tmp_path):
    from symnum.cli import main

    (tmp_path / "midline.gcl").write_text(
        "point A 0 0\npoint B 4 0\npoint C 1 3\nmidpoint M A B\nmidpoint N A C\n"
        "% prove { parallel M N B C }\n"
    )
    out = tmp_path / "out.json"
    assert (
        main(["prove", "--gclc", str(tmp_path), "--method", "wu", "--method", "area", "--json", str(out)])
        == 0
    )
    data = json.loads(out.read_text())
    assert set(data) == {"statements", "theorems", "summary", "unproved"}
    assert data["statements"][0]["methods"]["wu"]["status"] == "proved"
    assert data["theorems"][0]["proved_by"] == ["wu", "area"]
    assert main(["prove", "--gclc", str(tmp_path / "missing")]) == 2
