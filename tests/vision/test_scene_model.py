"""The MAPLE-like scene description (Bondyfalat 2000, III §4.2.2): parser, errors, conversion (check 31)."""

from pathlib import Path

import pytest

from symnum.proving import constructive_order
from symnum.vision import scene_model as sm

ARCADES = Path(__file__).resolve().parents[2] / "papers" / "bondyfalat2000" / "data" / "arcades.mpl"


def test_31_arcades_counts():
    m = sm.read_model(ARCADES)
    c = m.counts()
    assert (c["points"], c["planes"], c["lines"], c["objects"]) == (23, 8, 17, 48)
    assert (c["statements"], c["distinct"]) == (114, 108)
    # spec §7.3 [VER by parsing]: 11 line-plane, 49 point-plane (43 distinct), 37 point-line, 3 + 6 + 4 + 4
    assert c["on line-plane"] == 11 and c["on plane-point"] == 49 and c["on line-point"] == 37
    assert (c["parallel plane-plane"], c["parallel line-line"]) == (3, 6)
    assert (c["perpendicular plane-plane"], c["perpendicular line-line"]) == (4, 4)
    assert m.of_kind("plane") == ["H1", "H2", "H3", "H4", "H5", "H6", "H10", "H11"]
    repeated = [s for s in m.statements if sum(t.key == s.key for t in m.statements) > 1]
    assert sorted({s.a for s in repeated}) == ["p11", "p12", "p16", "p17", "p19"]
    assert m.statements[0].key == ("on", "l1", "H2") and (m.statements[0].line, m.statements[0].column) == (
        7,
        1,
    )


def test_31_arcades_order_and_free_parameters():
    m = sm.read_model(ARCADES)
    r = constructive_order(m.description(), rng=0)
    assert r.success and sorted(r.order) == sorted(m.objects) and r.free_parameters == 30
    # objects that carry free parameters, and how many (spec §7.3, from the printed free-variable list)
    free = {n: d for n, d in r.dofs.items() if d}
    assert free == {
        "p6": 3, "l1": 2, "p18": 2, "p1": 2, "p5": 2, "p4": 1, "l2": 1, "p3": 1, "p10": 1, "p11": 1,
        "p2": 1, "p7": 1, "p12": 1, "p14": 1, "l6": 1, "p8": 1, "p13": 1, "p16": 1, "H10": 1, "p20": 1,
        "p23": 1, "p21": 1, "p17": 1, "p19": 1,
    }  # fmt: skip
    thesis = (
        "p6 l1 p4 l2 p3 H2 H1 H11 H3 p10 H5 l4 l15 p11 p2 p7 p12 p14 l6 l3 p8 H4 l5 p9 H6 l8 p13 l7 l9 p16 "
        "l10 p15 H10 l12 p20 l11 p23 l14 l16 p21 l13 p22 p17 p18 l17 p19 p1 p5"
    ).split()
    # same order up to ties among 0-dof objects (H1/H11/H3, l4/H5, l5/p9/H4): 40 of 48 positions agree
    assert sum(a == b for a, b in zip(r.order, thesis, strict=True)) == 40
    assert r.order[:5] == thesis[:5] and r.order[-8:] == thesis[-8:]


def test_grammar_seq_map_op_lambda_and_plain_lists():
    m = sm.parse_model(
        "# comment\nseq(line(l.i), i=1..2), map(x->plane(x), [H, K]), point(A):\n"
        "map(OnObject, [l1, l2], H); op(map(ParallelConstraint, [H], K)), PerpendicularConstraint(l1, K);"
        "seq(OnObject(A, l.j), j=1..2):"
    )
    assert m.objects == {"l1": "line", "l2": "line", "H": "plane", "K": "plane", "A": "point"}
    assert [str(s) for s in m.statements] == [
        "on l1 H", "on l2 H", "parallel H K", "perpendicular l1 K", "on A l1", "on A l2"
    ]  # fmt: skip
    assert [s.key for s in sm.parse_model(sm.format_model(m)).statements] == [s.key for s in m.statements]


@pytest.mark.parametrize(
    "text, message",
    [
        ("point(p1):\nOnObject(p1, H2):", r"<text>:2:14: H2 is not a declared object"),
        (
            "point(p1), point(p2):\nOnObject(p1, p2):",
            r"<text>:2:1: OnObject cannot relate a point \(p1\) and a point",
        ),
        (
            "point(p1), plane(H):\nParallelConstraint(p1, H):",
            r"2:1: ParallelConstraint cannot relate a point",
        ),
        ("point(p1), point(p1):", r"1:18: p1 is declared twice"),
        ("point(p1) plane(H):", r"1:11: expected ',' or a statement end"),
        ("point(p1:", r"1:9: expected '\)', found ':'"),
        ("Foo(p1):", r"1:1: unknown function 'Foo'"),
        ("point(p1), p1:", r"1:12: p1 is neither a declaration nor a constraint"),
        ("seq(point(p.i), i=1):", r"1:18: seq's second argument must be 'name = a..b'"),
        ("point(p1) $", r"1:11: unexpected character '\$'"),
        ("OnObject(p1):", r"1:1: OnObject takes two object names, got 1"),
    ],
)
def test_errors_give_line_and_column(text, message):
    with pytest.raises(sm.SceneModelError, match=message):
        sm.parse_model(text)


def test_python_code_is_rejected_never_run(tmp_path):
    marker = tmp_path / "ran"
    path = tmp_path / "evil.mpl"
    path.write_text(f"__import__('pathlib').Path({str(marker)!r}).write_text('x'):\n")
    with pytest.raises(sm.SceneModelError, match=r"evil.mpl:1:12: unexpected character"):
        sm.read_model(path)
    path.write_text("import os\nos.system(1)\n")
    with pytest.raises(sm.SceneModelError, match=r"evil.mpl:1:8: expected ',' or a statement end"):
        sm.read_model(path)
    assert not marker.exists()


def test_conversion_to_the_description_of_algorithm_5():
    m = sm.read_model(ARCADES)
    d = m.description()
    assert list(d.objects) == list(m.objects) and len(d.constraints) == 108
    assert len(m.description(distinct=False).constraints) == 114
