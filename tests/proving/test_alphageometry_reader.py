"""The AlphaGeometry reader: defs.txt and problem files, argument completion, errors naming file and line."""

import pytest

from symnum.proving.alphageometry.reader import (
    GOALS,
    AGSyntaxError,
    parse_defs,
    parse_problem,
    parse_problems,
    read_defs,
    read_problems,
    short_name,
)
from symnum.proving.corpora import corpus_path


@pytest.fixture(scope="module")
def defs():
    return read_defs()


def test_every_definition_is_read_with_its_parts(defs):
    assert len(defs) == 68
    foot = defs["foot"]
    assert foot.args == ("x", "a", "b", "c") and foot.outputs == ("x",) and foot.inputs == ("a", "b", "c")
    assert [str(c) for c in foot.preconditions] == ["ncoll a b c"]
    assert [(pts, [str(c) for c in cs]) for pts, cs in foot.facts] == [
        (("x",), ["perp x a b c", "coll x b c"])
    ]
    # the numeric argument of s_angle is an input, the constructed point the output
    s = defs["s_angle"]
    assert s.outputs == ("x",) and s.inputs == ("a", "b", "y")
    # constructions named with a leading digit, several outputs, free shapes without inputs
    assert defs["2l1c"].outputs == ("x", "y", "z", "i") and defs["3peq"].outputs == ("x", "y", "z")
    assert defs["pentagon"].inputs == () and len(defs["pentagon"].outputs) == 5
    assert defs["rectangle"].rely == {"c": ("a", "b", "c"), "d": ("a", "b", "c")}


def test_the_231_problems_are_read(defs):
    problems = read_problems("ag:jgex", defs)
    assert len(problems) == 231
    assert len({p.name for p in problems}) == 231
    assert all(p.goal.name in GOALS for p in problems)
    text = corpus_path("ag:jgex").read_text().splitlines()
    assert [p.text for p in problems] == [line.strip() for line in text[1::2]]
    assert problems[0].line == 2 and short_name(problems[0]) == "complete_004_6_GDD_FULL_81-109_101"


def test_omitted_outputs_are_completed(defs):
    p = parse_problem("t", "a b = segment a b; a1 = on_line b a, on_circle a1 a b ? cong a a1 a b", defs)
    assert [str(c) for c in p.clauses[1].constructions] == ["on_line a1 b a", "on_circle a1 a b"]
    p = parse_problem("t", "a b c = triangle; d e = square a b d e ? perp a b b d", defs)
    assert str(p.clauses[0].constructions[0]) == "triangle a b c"
    assert str(p.clauses[1].constructions[0]) == "square a b d e"


def test_fixed_points_and_numbers(defs):
    p = parse_problem("t", "a@1.5_-2 b@0_1e-3 = segment a b; c = s_angle b a c -15 ? coll a b c", defs)
    assert p.clauses[0].fixed == {"a": (1.5, -2.0), "b": (0.0, 0.001)}
    assert p.clauses[1].constructions[0].args == ("b", "a", "c", "-15")


@pytest.mark.parametrize(
    "text, words",
    [
        ("a b = segment a b; c = middle c a b ? coll a b c", "unknown construction 'middle'"),
        ("a b = segment a b; c = midpoint c a ? coll a b c", "read as midpoint c c a; the definition is"),
        ("a b = segment a b; c = midpoint a ? coll a b c", "midpoint takes 3 arguments"),
        ("a b = segment a b; c = midpoint c a z ? coll a b c", "'z' is not defined before"),
        ("a b = segment a b; c = midpoint c a b", "no goal"),
        ("a b = segment a b; c = midpoint c a b ? colinear a b c", "unknown goal 'colinear'"),
        ("a b = segment a b; c = midpoint c a b ? perp a b c", "perp takes 4 points"),
        ("a b = segment a b; c = midpoint c a b ? coll a b q", "'q' is not a point of the problem"),
        ("a b = segment a b; a = midpoint a a b ? coll a b a", "defined twice"),
        ("a@1_x b = segment a b ? cong a b a b", "bad fixed point"),
        ("a b = segment a b; midpoint c a b ? coll a b c", "a clause is 'points = constructions'"),
    ],
)
def test_errors_name_the_file_and_line(defs, text, words):
    with pytest.raises(AGSyntaxError) as info:
        parse_problems(f"first\n{text}\n", defs, path="bad.txt")
    assert str(info.value).startswith("bad.txt:2:") and words in str(info.value), str(info.value)


def test_problem_files_come_in_pairs(defs):
    with pytest.raises(AGSyntaxError, match="bad.txt:3: lines come in pairs"):
        parse_problems("p1\na b = segment a b ? cong a b a b\np2\n", defs, path="bad.txt")
    with pytest.raises(AGSyntaxError, match="appears twice"):
        parse_problems("p\na b = segment a b ? cong a b a b\np\na b = segment a b ? cong a b a b", defs, "x")


def test_bad_definition_blocks_are_reported():
    good = (
        "foot x a b c\nx : a b c\na b c = ncoll a b c\nx : perp x a b c, coll x b c\ntline a b c, line b c\n"
    )
    assert list(parse_defs(good)) == ["foot"]
    with pytest.raises(AGSyntaxError, match="defs.txt:5: foot: the sketch uses"):
        parse_defs(good.replace("line b c\n", "line b q\n"), "defs.txt")
    with pytest.raises(AGSyntaxError, match="defs.txt:6: a definition block has 5 lines"):
        parse_defs(good + "extra\n", "defs.txt")


def test_binary_and_non_utf8_files(tmp_path, defs):
    binary = tmp_path / "x.txt"
    binary.write_bytes(b"p\x00\x01")
    with pytest.raises(AGSyntaxError, match="x.txt:0: not a text file"):
        read_problems(binary, defs)
    latin = tmp_path / "y.txt"
    latin.write_bytes(b"p\na b = segment a b ? cong a b a b\np\xe9\n")
    with pytest.raises(AGSyntaxError, match="y.txt:3: not UTF-8"):
        read_problems(latin, defs)


def test_the_shipped_definitions_are_the_default(defs):
    from symnum.proving.alphageometry import draw, prepare, translate

    text = "a b c = triangle a b c; m = midpoint m a b; o = circle o a b c ? perp o m a b"
    p = parse_problem("demo", text)
    assert p == parse_problem("demo", text, defs)
    assert draw(p, rng=3).points == draw(p, defs, rng=3).points
    with_defs, default = translate(p, defs, rng=3), translate(p, rng=3)
    assert [(s.name, str(s.call)) for s in default.statement.steps] == [
        (s.name, str(s.call)) for s in with_defs.statement.steps
    ]
    assert default.values == with_defs.values
    assert prepare(p).goal_residual == prepare(p, defs).goal_residual
