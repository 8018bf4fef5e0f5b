import numpy as np
import pytest

from symnum.reproduce import Check, ExpectedFileError, Repetitions, compare, load_expected


def write(tmp_path, text):
    path = tmp_path / "expected.toml"
    path.write_text(text)
    return path


HEAD = 'thesis = "t"\n[items.a.checks.x]\n'


def test_valid_file_round_trip(tmp_path):
    path = write(tmp_path, HEAD + 'expected = [1, 2.5]\nrtol = 1e-3\nderivation = "the spec says 1e-3"\n')
    values = load_expected(path)
    assert values["thesis"] == "t"
    (check,) = values["items"]["a"].checks
    assert (check.name, check.expected, check.compare, check.rtol) == ("x", [1, 2.5], "close", 1e-3)
    assert check.origin == "the spec says 1e-3"


def test_printed_precision_sets_the_tolerance(tmp_path):
    check = load_expected(write(tmp_path, HEAD + "expected = 1345.7805\ndecimals = 4\n"))["items"][
        "a"
    ].checks[0]
    assert check.tolerance == 5e-5 and "4th decimal" in check.origin
    assert compare(check, 1345.78054).passed and not compare(check, 1345.78056).passed
    sig = Check("x", [2.0570e-7, -6.8108e-3], significant=5)
    assert compare(sig, [2.05704e-7, -6.81084e-3]).passed
    assert not compare(sig, [2.0571e-7, -6.8108e-3]).passed  # 1e-11 off: twice the half unit of 2.0570e-7


@pytest.mark.parametrize(
    "text, key, what",
    [
        (HEAD + 'expected = 1\ntolerance = "abc"\n', "tolerance", "non-negative"),
        (HEAD + "expected = 1\ntolerance = -1\n", "tolerance", "non-negative"),
        (HEAD + "expected = 1\n", "items.a.checks.x", "needs 'decimals'"),
        (HEAD + "expected = 1\ntolerance = 0.1\n", "items.a.checks.x", "needs 'derivation'"),
        (HEAD + 'expected = 1\ncompare = "order"\nfactor = 2\n', "items.a.checks.x", "needs 'derivation'"),
        (HEAD + 'expected = 1\ncompare = "order"\nderivation = "d"\n', "items.a.checks.x", "needs 'factor'"),
        (HEAD + "expected = 1\ndecimals = 2\ntolerance = 0.1\n", "items.a.checks.x", "both set a tolerance"),
        (HEAD + "expected = 1\ndecimals = 2\nsignificant = 2\n", "items.a.checks.x", "not both"),
        (HEAD + 'expected = 1\ncompare = "band"\n', "items.a.checks.x", "band = "),
        (
            HEAD + 'expected = 1\ndecimals = 1\nband = "mean"\n',
            "items.a.checks.x",
            "belong to compare = 'band'",
        ),
        (HEAD + "expected = 1\ndecimals = 1\ncorrected = 2\n", "corrected", "needs 'expected_difference'"),
        (HEAD + 'expected = 1\ndecimals = 1\nbaseline = "y"\n', "baseline", "another check"),
        (HEAD + "tolerance = 1\n", "expected", "missing"),
        (HEAD + 'expected = 1\ncompare = "near"\ntolerance = 1\n', "compare", "not one"),
        (HEAD + "expected = {a = 1}\n", "expected", "a number"),
        (HEAD + "expected = 1\ndecimals = 1\ncolour = 1\n", "colour", "unknown"),
        ('thesis = "t"\n[items.a]\nsource = "p. 3"\n', "checks", "non-empty"),
        ("[items.a.checks.x]\nexpected = 1\ndecimals = 1\n", "thesis", "thesis name"),
        ('thesis = "t"\n[items.a.checks.x\nexpected = 1\n', "line 2", "invalid TOML"),
    ],
)
def test_malformed_file_names_file_key_and_problem(tmp_path, text, key, what):
    path = write(tmp_path, text)
    with pytest.raises(ExpectedFileError) as err:
        load_expected(path)
    message = str(err.value)
    assert str(path) in message
    assert key in message
    assert what in message


def test_close_compare_uses_absolute_and_relative_tolerance():
    assert compare(Check("x", 100.0, tolerance=0.0, rtol=1e-3), 100.09).passed
    assert not compare(Check("x", 100.0, tolerance=0.0, rtol=1e-3), 100.2).passed
    result = compare(Check("x", [1.0, 2.0], tolerance=1e-3), [1.0, 2.01])
    assert not result.passed and result.difference == pytest.approx(0.01)


def test_shape_mismatch_and_nan_fail_with_message():
    result = compare(Check("x", [1.0, 2.0], tolerance=1.0), [1.0, 2.0, 3.0])
    assert not result.passed and "shape" in result.message
    result = compare(Check("x", [1.0, 2.0], tolerance=1.0), [1.0, np.nan])
    assert not result.passed and "not finite" in result.message


def test_order_compares_signs_magnitude_does_not():
    assert compare(Check("x", 1e-3, compare="order", factor=10), 5e-3).passed
    assert not compare(Check("x", 1e-3, compare="order", factor=10), 5e-2).passed
    flipped = compare(Check("x", [1e-3, -2.0], compare="order", factor=10), [1e-3, 2.0])
    assert not flipped.passed and "sign" in flipped.message
    assert compare(Check("x", [1e-3, -2.0], compare="magnitude", factor=10), [1e-3, 2.0]).passed


def test_bounds():
    assert compare(Check("x", 2.0, compare="at_most"), 1.5).passed
    assert not compare(Check("x", 2.0, compare="at_least"), 1.5).passed
    assert compare(Check("x", 2.0, compare="at_least", tolerance=0.5), 1.5).passed


def test_band_of_the_mean_and_for_one_realisation():
    reps = Repetitions(np.random.default_rng(0).normal(10.0, 1.0, size=40))
    mean = Check("x", 10.0, compare="band", band="mean")
    single = Check("x", 11.5, compare="band", band="single")
    assert compare(mean, reps).passed and compare(single, reps).passed
    assert not compare(Check("x", 11.5, compare="band", band="mean"), reps).passed  # the mean is well known
    assert not compare(Check("x", 14.0, compare="band", band="single"), reps).passed  # 4 sigma
    result = compare(mean, reps)
    assert result.repetitions == 40 and "40 reps" in result.tolerance
    # a band check needs repetitions, and repetitions need a band check
    assert "needs Repetitions" in compare(mean, 10.0).message
    assert not compare(Check("x", 10.0, decimals=1), reps).passed


def test_band_level_holds_for_the_whole_check():
    """14 numbers at 95 % each leave a printed 2.2-sigma value outside by chance; Bonferroni does not."""
    reps = Repetitions.from_summary(np.zeros(14), np.ones(14), 1000)
    edge = np.zeros(14)
    edge[3] = 2.2 * np.sqrt(1 + 1 / 1000)
    assert compare(Check("x", edge.tolist(), compare="band", band="single"), reps).passed
    edge[3] = 3.6
    assert not compare(Check("x", edge.tolist(), compare="band", band="single"), reps).passed


def test_log_scale_band():
    reps = Repetitions(np.exp(np.random.default_rng(1).normal(0.0, 1.0, size=30)))
    assert compare(Check("x", 3.0, compare="band", band="single", scale="log"), reps).passed
    assert not compare(Check("x", 3.0, compare="band", band="single"), Repetitions([1.0, 1.01, 0.99])).passed


def test_expected_difference_is_known_stale_or_failing():
    known = Check("N", 364, compare="equal", expected_difference="erratum 10", corrected=455)
    assert compare(known, 455).status == "known" and compare(known, 455).passed
    stale = compare(known, 364)
    assert stale.status == "fail" and "stale" in stale.message
    wrong = compare(known, 456)
    assert wrong.status == "fail" and "corrected value 455" in wrong.message
    free = Check("k", 7, compare="equal", expected_difference="instance unknown")
    assert compare(free, 30).status == "known" and compare(free, 7).status == "fail"


def test_baseline_compares_the_printed_change(tmp_path):
    text = (
        'thesis = "t"\n[items.a.checks.zero]\nexpected = [1.0, 2.0]\ndecimals = 1\n'
        '[items.a.checks.noisy]\nexpected = [1.5, 2.0]\ncompare = "band"\nband = "single"\ndecimals = 1\n'
        'baseline = "zero"\n'
    )
    zero, noisy = load_expected(write(tmp_path, text))["items"]["a"].checks
    changes = Repetitions([[0.4, 0.0], [0.6, 0.01], [0.5, -0.01], [0.45, 0.0]])
    result = compare(noisy, changes)
    assert result.passed and "change from zero" in result.message
    assert not compare(noisy, Repetitions([[1.4, 0.0], [1.6, 0.01], [1.5, -0.01]])).passed


def test_equal_compare_is_exact_for_rationals_and_strings():
    import sympy

    assert compare(Check("x", 3, compare="equal"), sympy.Integer(3)).passed
    assert not compare(Check("x", 3, compare="equal"), sympy.Rational(7, 2)).passed
    assert compare(Check("x", "ok", compare="equal"), "ok").passed
    assert compare(Check("x", True, compare="equal"), True).passed
    assert not compare(Check("x", True, compare="equal"), False).passed


def test_the_shipped_files_give_every_tolerance_an_origin():
    from pathlib import Path

    for path in sorted((Path(__file__).resolve().parents[2] / "papers").glob("*/expected.toml")):
        for values in load_expected(path)["items"].values():
            for check in values.checks:
                assert check.origin, f"{path} {values.name}.{check.name}: no origin"
                assert check.compare != "order" or check.derivation
                if check.compare == "magnitude":
                    assert "sign" in check.derivation, (
                        f"{values.name}.{check.name}: why is the sign not meaningful?"
                    )
