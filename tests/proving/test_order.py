"""Bondyfalat 2000, III §2.2, Algorithm 5: check 28 of spec §11.2 (Examples 9, 10, 11 traces)."""

import pytest

from symnum.proving.order import Description, build_in_order, constructive_order, reducing_set

EXAMPLE_9 = """point P1 P2; line l1 l2 l3 l4; on P1 l1; on P1 l2; on P2 l3; on P2 l4
parallel l1 l3; parallel l2 l4; perpendicular l3 l4"""
EXAMPLE_10 = """point P1 P2 P3 P4; line l1 l2 l3 l4; plane H
on P1 H; on P2 H; on P3 H; on P4 H; on P1 l1; on P2 l1; on P2 l2; on P3 l2; on P3 l3; on P4 l3
on P4 l4; on P1 l4; parallel l1 l3; parallel l2 l4; perpendicular l3 l4"""
EXAMPLE_11 = """point P1 P2 P3; line l1 l2; plane H1 H2 H3 H4
on P2 H1; on P3 H1; on P1 H2; on P2 H2; on P3 H2; on P1 H4; on P2 H4; on P1 H3
on P1 l1; on P2 l1; on P2 l2; on P3 l2
perpendicular l1 l2; perpendicular H1 H2; perpendicular H2 H3; perpendicular H4 H3"""


def _tuples(text):
    """The printed trace tuples '(P2,3,1,3) (l1,2,2,2)' as a list of (name, dof, dim, #inactive)."""
    out = []
    for item in text.replace(")", "").split("("):
        if item.strip():
            name, *nums = item.strip().split(",")
            out.append((name, *map(int, nums)))
    return out


TRACE_10 = [  # spec §5.2, Example 10: (chosen object, state afterwards)
    ("P1", "(P2,3,1,3) (P3,3,1,3) (P4,3,1,3) (l1,2,2,2) (l2,4,2,3) (l3,4,2,4) (l4,2,2,3) (H,2,3,3)"),
    ("l4", "(P2,3,1,3) (P3,3,1,3) (P4,1,1,2) (l1,2,2,2) (l2,2,2,2) (l3,3,2,3) (H,2,3,3)"),
    ("P4", "(P2,3,1,3) (P3,3,1,3) (l1,2,2,2) (l2,2,2,2) (l3,1,2,2) (H,1,3,2)"),
    ("l3", "(P2,3,1,3) (P3,1,1,2) (l1,0,2,1) (l2,2,2,2) (H,1,3,2)"),
    ("l1", "(P2,1,1,2) (P3,1,1,2) (l2,2,2,2) (H,1,3,2)"),
    ("P2", "(P3,1,1,2) (l2,0,2,1) (H,0,3,1)"),
    ("l2", "(P3,0,1,1) (H,0,3,1)"),
    ("P3", "(H,0,3,0)"),
    ("H", ""),
]

TRACE_11 = [  # spec §5.2, Example 11, steps 1-7 with the braces (remaining candidates)
    ("P2", None, "(P1,3,1,4) (P3,3,1,3) (l1,2,2,2) (l2,2,2,2) (H1,2,3,2) (H2,2,3,4) (H3,3,3,3) (H4,2,3,2)"),
    ("l1", "l2 H1 H2 H4", "(P1,1,1,3) (P3,3,1,3) (l2,1,2,1) (H1,2,3,2) (H2,2,3,4) (H3,3,3,3) (H4,2,3,2)"),
    ("P1", "l2", "(P3,3,1,3) (l2,1,2,1) (H1,2,3,2) (H2,1,3,3) (H3,2,3,2) (H4,1,3,1)"),
    ("l2", "H2 H4", "(P3,1,1,2) (H1,2,3,2) (H2,1,3,3) (H3,2,3,2) (H4,1,3,1)"),
    ("P3", "H2 H4", "(H1,1,3,1) (H2,0,3,2) (H3,2,3,2) (H4,1,3,1)"),
    ("H2", "", "(H1,0,3,0) (H3,1,3,1) (H4,1,3,1)"),
    ("H1", "", "(H3,1,3,1) (H4,1,3,1)"),
]


@pytest.mark.parametrize("seed", [0, 1])
def test_28_example_10_trace(seed):
    d = Description.parse(EXAMPLE_10)
    r = constructive_order(d, rng=seed)
    assert r.initial == _tuples(
        "(P1,3,1,3) (P2,3,1,3) (P3,3,1,3) (P4,3,1,3) (l1,4,2,3) (l2,4,2,3) (l3,4,2,4) (l4,4,2,4) (H,3,3,4)"
    )
    assert [(s.chosen, s.state) for s in r.trace] == [(n, _tuples(t)) for n, t in TRACE_10]
    assert r.success and r.free_parameters == 8  # [REC] dimension of the rectangles of 3-space


def test_28_example_11_trace_degenerate_h4_then_backtrack():
    d = Description.parse(EXAMPLE_11)
    r = constructive_order(d, rng=0)
    for step, (name, braces, state) in zip(r.trace, TRACE_11, strict=False):
        assert (step.chosen, step.state, step.event) == (name, _tuples(state), "build")
        if braces is not None:  # the thesis prints no braces at step 1 (spec §5.2 trace)
            assert set(step.candidates) == set(braces.split())
    h3, h4, h3_again = r.trace[7:]
    assert (h3.chosen, h3.event, h3.reason) == ("H3", "degenerate", "H4 = H2")
    assert (h4.chosen, h4.event, h3_again.chosen) == ("H4", "build", "H3")
    assert r.order[-2:] == ["H4", "H3"] and r.success


def test_28_example_9_l4_before_l2_and_forced_order_fails():
    d = Description.parse(EXAMPLE_9)
    r = constructive_order(d, rng=0)
    assert r.success and r.order.index("l4") < r.order.index("l2")
    assert build_in_order(d, ["P1", "l1", "l3", "P2", "l2"])[1] == ("impossible", "l4 has no position")
    assert build_in_order(d, ["P1", "l1", "l3", "P2", "l4", "l2"])[1] is None


def test_reducing_set_is_triangular_and_counts_free_parameters():
    d = Description.parse(EXAMPLE_10)
    r = constructive_order(d, rng=0)
    rs = reducing_set(r)
    assert [x["name"] for x in rs] == r.order
    assert sum(len(x["free"]) for x in rs) == r.free_parameters
    seen = set()
    for x in rs:  # each rule uses only the object's own free coordinates and earlier objects
        for e in x["rules"].values():
            owners = {str(s).split("[")[0] for s in e.free_symbols}
            assert owners <= seen | {x["name"]}
        seen.add(x["name"])


def test_approximate_model_picks_the_nearby_instance():
    import numpy as np

    d = Description.parse("point P Q; line l; on P l; on Q l")
    p, q = np.array([0.1, 0, 0]), np.array([1.0, 2, 3])  # l: Plücker (direction, moment), slightly off
    approx = {"P": np.r_[p, 1], "Q": np.r_[q, 1], "l": np.r_[q - p, np.cross(p, q - p) + 0.01]}
    r = constructive_order(d, approximate=approx)  # §2.2.2: free parameters taken from the model
    assert r.order == ["P", "l", "Q"] and r.dofs == {"P": 3, "l": 2, "Q": 1}
    got = r.instance["Q"][:3] / r.instance["Q"][3]
    assert np.allclose(got, q, atol=0.05) and np.allclose(r.instance["P"][:3] / r.instance["P"][3], p)


def test_parser_refuses_unknown_statements():
    with pytest.raises(ValueError, match="cannot read"):
        Description.parse("point A; on A B")
