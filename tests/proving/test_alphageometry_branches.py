"""Prover strength the AlphaGeometry corpus needs, on textbook theorems (issue 15, items 2, 4, 5).

Unsigned lengths (squared products: bisector theorem, Ceva, Menelaus), bisectors and incentres without
the sign ambiguity (the figure's component: square classes over ℚ(u)), exact angles (tan 15° by its
minimal polynomial), the spiral similarity, and the ``.thm`` reader's standards for bad files.
"""

import dataclasses

import pytest

from symnum.proving import parse_statement, prove
from symnum.proving.figure_branch import _in_span
from symnum.proving.methods import prove_wu
from symnum.proving.model import coordinate_model, figure_values
from symnum.proving.statement import StatementSyntaxError, format_statement, load_statement

TRIANGLE = {"x_A": 0.0, "y_A": 0.0, "x_B": 1.0, "y_B": 0.0, "x_C": 0.3, "y_C": 0.8}


def _st(text, figure=None):
    st = parse_statement(text)
    st.figure = figure
    return st


def test_bisector_theorem_with_unsigned_lengths():
    """D on BC and on the internal bisector from A: DB/DC = AB/AC (lengths, squared: no sign lost)."""
    st = _st(
        """points A B C
        P = intersection(line(A, C), circle(A, B))
        M = midpoint(B, P)
        D = intersection(line(A, M), line(B, C))
        show equal_ratio(D, B, D, C, A, B, A, C)""",
        {**TRIANGLE, "t_P": 1.0},
    )
    assert prove_wu(st).status == "proved"
    assert prove(st, "groebner", timeout=30).status == "proved"


def test_ceva_and_menelaus_with_lengths():
    ceva = _st(
        """points A B C P
        D = intersection(line(A, P), line(B, C))
        E = intersection(line(B, P), line(C, A))
        F = intersection(line(C, P), line(A, B))
        show equal_products(A, F, B, D, C, E, F, B, D, C, E, A)"""
    )
    menelaus = _st(
        """points A B C
        D = on_line(line(B, C))
        E = on_line(line(C, A))
        F = intersection(line(D, E), line(A, B))
        show equal_products(A, F, B, D, C, E, F, B, D, C, E, A)"""
    )
    for st in (ceva, menelaus):
        assert prove_wu(st).status == "proved"
        assert prove(st, "area", timeout=30).status == "proved"


INCENTRE = """points A B C
P1 = intersection(line(A, C), circle(A, B))
M1 = midpoint(B, P1)
P2 = intersection(line(B, C), circle(B, A))
M2 = midpoint(A, P2)
I = intersection(line(A, M1), line(B, M2))
P3 = intersection(line(C, B), circle(C, A))
M3 = midpoint(A, P3)
show collinear(C, M3, I)"""


def _incentre_figure():
    st = _st(INCENTRE, {**TRIANGLE, "t_P1": 1.0, "t_P2": 1.0, "t_P3": 1.0})  # the roots on the rays
    return st


def test_the_incentre_lies_on_the_third_internal_bisector_on_the_figure_s_component():
    """√(CA²/CB²) = √(AB²/CB²) / √(AB²/AC²): the third bisector's root is rational over the first two
    (their square classes multiply); the figure says which sign — the internal bisector."""
    st = _incentre_figure()
    m = coordinate_model(st)
    assert [b.split(":")[0] for b in m.branches] == ["t_P3"]
    assert prove_wu(st).status == "proved"
    # without the figure the third root is a free choice: internal or external bisector at C
    assert prove_wu(dataclasses.replace(st, figure=None)).status != "proved"


def test_the_external_bisector_is_not_the_figure_s():
    st = _incentre_figure()
    st.figure = {**st.figure, "t_P3": -1.0}  # the other root: the external bisector at C
    assert prove_wu(st).status == "disproved"


def test_fifteen_degrees_twice_is_thirty():
    """tan 15° = 2 − √3 (root of t² − 4t + 1) and tan 30° = 1/√3 (3t² − 1): one square class, 3."""
    text = """points A B
    T1 = quadratic_point(A, B, 1, -4, 1)
    R1 = rotate90(T1, A)
    Q1 = translate(R1, A, B)
    T2 = quadratic_point(A, Q1, 1, -4, 1)
    R2 = rotate90(T2, A)
    Q2 = translate(R2, A, Q1)
    T3 = quadratic_point(A, B, 3, 0, -1)
    R3 = rotate90(T3, A)
    Q3 = translate(R3, A, B)
    show collinear(A, Q2, Q3)"""
    figure = {"x_A": 0.0, "y_A": 0.0, "x_B": 1.0, "y_B": 0.0, "t_T1": 0.2679, "t_T2": 0.2679, "t_T3": 0.577}
    st = _st(text, figure)
    assert prove_wu(st).status == "proved"
    assert len(coordinate_model(st).branches) == 2
    wrong = _st(text, {**figure, "t_T3": -0.577})  # −30°
    assert prove_wu(wrong).status == "disproved"


def test_similar_keeps_the_angle():
    st = _st(
        """points A B C D E
        Q = similar(A, B, C, D, E)
        show equal_angle(A, B, A, Q, C, D, C, E)
        show equal_ratio(A, Q, A, B, C, E, C, D)"""
    )
    assert prove_wu(st).status == "proved"
    assert prove(st, "area", timeout=30).status == "proved"


def test_square_classes_combine_over_gf2():
    fac = {"x": ("x", 1), "y": ("y", 3), "#3": (3, 1)}
    gens = [{"x": ("x", 1), "z": ("z", 1)}, {"z": ("z", 1), "#3": (3, 1)}, {"y": ("y", 1)}]
    assert _in_span(fac, gens) == [0, 1, 2]
    assert _in_span({"w": ("w", 1)}, gens) is None
    assert _in_span({"x": ("x", 2)}, gens) == []  # a square: rational over Q(u)


def test_figure_values_move_the_free_points_to_the_model_frame():
    st = _st("points A B C\nM = midpoint(A, C)\nshow collinear(A, C, M)",
             {"x_A": 1.0, "y_A": 1.0, "x_B": 1.0, "y_B": 2.0, "x_C": 2.0, "y_C": 1.0})  # fmt: skip
    v = figure_values(st)
    assert (v["x_A"], v["y_A"], v["x_B"], v["y_B"]) == (0.0, 0.0, 1.0, 0.0)
    assert abs(v["x_C"] - 0.0) < 1e-12 and abs(v["y_C"] + 1.0) < 1e-12
    assert abs(v["y_M"] + 0.5) < 1e-12


# ---------------------------------------------------------------------------------------------------
# the .thm reader (item 5)


def test_expect_is_optional():
    st = parse_statement("points A B C\nM = midpoint(A, B)\nshow collinear(A, B, M)")
    assert st.expect is None and prove(st, "wu").status == "proved"


def test_a_parameter_shared_by_two_constructions():
    st = parse_statement(
        """param k
        points A B C
        M = ratio(A, B, k)
        N = ratio(A, C, k)
        show parallel(M, N, B, C)"""
    )
    for method in ("wu", "groebner", "area"):
        assert prove(st, method, timeout=30).status == "proved", method
    with pytest.raises(StatementSyntaxError, match="'k' is declared a parameter"):
        parse_statement("param k\npoints A B\nk = midpoint(A, B)\nshow collinear(A, B, k)")


@pytest.mark.parametrize(
    "text",
    [
        "points A B C\nM = midpoint(A, A)\nshow collinear(A, B, M)",
        "points A B C\nP = on_line(line(B, B))\nshow collinear(A, B, P)",
    ],  # fmt: skip
)
def test_a_construction_degenerate_for_every_instance_is_reported_by_every_method(text):
    st = parse_statement(text)
    for method in ("wu", "groebner", "area", "binomial", "numeric"):
        p = prove(st, method, timeout=10)
        assert p.status == "unknown" and "degenerate construction" in p.reason, (method, p.reason)


def test_binary_and_non_utf8_files_are_named(tmp_path):
    binary = tmp_path / "pic.thm"
    binary.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00")
    with pytest.raises(StatementSyntaxError, match=r"pic.thm:0:0: not a statement file: binary"):
        load_statement(binary)
    latin = tmp_path / "latin.thm"
    latin.write_bytes(b"theorem: x\npoints A B\n# caf\xe9\nM = midpoint(A, B)\n")
    with pytest.raises(StatementSyntaxError, match=r"latin.thm:3:6: not UTF-8"):
        load_statement(latin)
    with pytest.raises(StatementSyntaxError, match="cannot read"):
        load_statement(tmp_path / "missing.thm")


def test_figure_header_and_writer_round_trip(tmp_path):
    st = _incentre_figure()
    st.name, st.expect = "incentre", True
    text = format_statement(st)
    assert "figure: x_A=0.0" in text
    path = tmp_path / "incentre.thm"
    path.write_text(text)
    back = load_statement(path)

    def text_of(s):
        return [(x.name, str(x.call)) for x in s.steps], [str(c) for c in s.conclusions]

    assert text_of(back) == text_of(st) and back.figure == st.figure
    assert prove_wu(back).status == "proved"
