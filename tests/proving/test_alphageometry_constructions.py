"""Every construction of defs.txt against its own facts (the block's fourth line).

For each of the 68 constructions a small problem puts its inputs in general position (or in the
position its preconditions ask for), draws the figure from the definitions' numeric sketches and checks:
the facts hold on the figure (1e-9); the translated statement is the figure (1e-9); and each fact that
is a goal of the language is proved by Wu's method from the translated construction — generically or on
the figure's component.
"""

import dataclasses

import pytest

from symnum.proving.alphageometry import sketch as S
from symnum.proving.alphageometry.reader import GOALS, Construction, parse_problem, read_defs
from symnum.proving.alphageometry.translate import FIT_TOL, Untranslatable, translate
from symnum.proving.methods import prove_wu
from symnum.proving.model import coordinate_model

DEFS = read_defs()

#: inputs that the preconditions constrain (the others are free points)
SETUPS = {
    "2l1c": "a b c = triangle a b c; o = on_bline o a b",
    "e5128": "b c = segment b c; a = on_tline a b b c; d = on_circle d c b",
}
#: constructions the model has no translation for (none: the list the tests hold the reader to)
NOT_TRANSLATED = set()


def _problem(name, degrees=30):
    d = DEFS[name]
    number = "y" if name == "s_angle" else None  # the degrees of s_angle
    points = [a for a in d.inputs if a != number]
    setup = SETUPS.get(name) or "; ".join(f"{p} = free {p}" for p in points)
    args = [str(degrees) if a == number else a for a in d.args]
    clause = f"{' '.join(d.outputs)} = {name} {' '.join(args)}"
    text = f"{setup}; {clause}" if setup else clause
    pts = (points + list(d.outputs) * 2)[:2]
    return parse_problem(name, f"{text} ? cong {pts[0]} {pts[1]} {pts[0]} {pts[1]}", DEFS)


def _facts(name, degrees=30):
    """The facts of a definition, its number argument (s_angle's degrees) written in."""
    out = []
    for _, calls in DEFS[name].facts:
        for c in calls:
            out.append(Construction(c.name, tuple(str(degrees) if name == "s_angle" and a == "y" else a
                                                  for a in c.args)))  # fmt: skip
    return out


@pytest.mark.parametrize("name", sorted(DEFS))
def test_the_sketch_draws_the_facts(name):
    p = _problem(name)
    fig = S.draw(p, DEFS, rng=3, goal=False)
    for fact in _facts(name):
        args = [int(a) if a.lstrip("-").isdigit() else fig.points[a] for a in fact.args]
        assert S.residual(fact.name, args) < 1e-9, (name, str(fact))


#: constructions whose facts take Wu tens of seconds (2l1c: four square roots over the tower)
SLOW = {"2l1c"}


@pytest.mark.parametrize(
    "name",
    [pytest.param(n, marks=pytest.mark.slow) if n in SLOW else n for n in sorted(set(DEFS) - NOT_TRANSLATED)],
)
def test_the_statement_is_the_figure_and_proves_the_facts(name):
    p = _problem(name)
    fig = S.draw(p, DEFS, rng=3, goal=False)
    t = translate(p, DEFS, figure=fig)
    assert t.mismatch < FIT_TOL
    for fact in _facts(name):
        if fact.name not in GOALS:  # s_angle, rconst: numeric facts only (checked above)
            continue
        proof = prove_wu(translate(dataclasses.replace(p, goal=fact), DEFS, figure=fig).statement)
        assert proof.status == "proved", (name, str(fact), proof.reason)


@pytest.mark.parametrize("degrees", [15, 30, 45, 60, 75, 90, 120, 135, 150, -15, -60])
def test_s_angle_is_exact(degrees):
    """The angle enters through tan's minimal polynomial (t² − 4t + 1 for 15°), never as a float."""
    p = _problem("s_angle", degrees)
    fig = S.draw(p, DEFS, rng=1, goal=False)
    for fact in _facts("s_angle", degrees):
        args = [int(a) if a.lstrip("-").isdigit() else fig.points[a] for a in fact.args]
        assert S.residual(fact.name, args) < 1e-9
    t = translate(p, DEFS, figure=fig)
    assert t.mismatch < FIT_TOL
    steps = [s.call for s in t.statement.steps]
    numbers = [a for c in steps for a in c.args if not isinstance(a, str) and not hasattr(a, "args")]
    assert all(getattr(n, "is_Rational", False) for n in numbers), numbers


def test_s_angle_of_higher_degree_is_reported():
    p = _problem("s_angle", 20)
    with pytest.raises(Untranslatable, match="tan 20° has degree"):
        translate(p, DEFS, rng=1)


def test_trisect_is_a_cubic_root_the_figure_picks():
    """The trisector is a root of a cubic (three lines θ/3 + kπ/3 mod π); the figure's is the internal one."""
    t = translate(_problem("trisect"), DEFS, rng=3)
    m = coordinate_model(t.statement)
    assert sorted(e.degree for e in m.chain)[-1] == 3 and t.mismatch < FIT_TOL
    assert any("root" in c and "of 3" in c for c in t.choices)


def test_two_loci_meet_at_the_other_point_when_one_is_known():
    """A line through a known point of a circle: the other intersection, rational (one branch)."""
    text = "a b c = triangle a b c; o = circle o a b c; e = free e; d = on_line d a e, on_circle d o a"
    p = parse_problem("t", text + " ? cyclic a b c d", DEFS)
    t = translate(p, DEFS)
    d = next(s for s in t.statement.steps if s.name == "d")
    assert d.call.name == "other_intersection" and d.call.args[2] == "a"
    assert not t.roots


def test_equilateral_triangles_on_the_figure_s_component():
    """Three equilateral triangles share √3: the statement holds for the orientations the figure drew
    (their square roots are one over ℚ(u)), not for every choice — proved on the figure's component."""
    text = "a b c = triangle a b c; d = eq_triangle d a b; e = eq_triangle e a c; f = eq_triangle f c b"
    text += " ? para e d c f"
    t = translate(parse_problem("t", text, DEFS), DEFS)
    assert t.figure.goal_residual < 1e-9 and len(t.roots) == 3
    m = coordinate_model(t.statement)
    assert len(m.branches) == 2 and sum(e.degree == 2 for e in m.chain) == 1
    assert prove_wu(t.statement).status == "proved"
    generic = dataclasses.replace(t.statement, figure=None)
    assert prove_wu(generic).status != "proved"


def test_goal_construction_is_kept():
    c = Construction("perp", ("a", "b", "c", "d"))
    assert str(c) == "perp a b c d"


MORLEY = (
    "a b c = triangle a b c; d e = trisect d e b a c; f g = trisect f g c b a; h i = trisect h i a c b; "
    "j = intersection_ll j b f c i; k = intersection_ll k a e c h; l = intersection_ll l a d b g"
    " ? cong j l j k"
)


def test_a_triangle_whose_angles_are_trisected_is_drawn_from_their_thirds():
    """Morley's parametrisation: no cubic is left; the only square root is √3 (its minimal polynomial)."""
    text = MORLEY
    t = translate(parse_problem("morley", text, DEFS), DEFS)
    assert t.mismatch < FIT_TOL and t.figure.goal_residual < 1e-9
    m = coordinate_model(t.statement)
    assert [e.degree for e in m.chain if e.degree > 1] == [2]
    assert any(s.call.name == "quadratic_point" and s.call.args[2:] == (1, 0, -3) for s in t.statement.steps)


@pytest.mark.slow
def test_morley():
    text = MORLEY
    t = translate(parse_problem("morley", text, DEFS), DEFS)
    assert prove_wu(t.statement).status == "proved"
