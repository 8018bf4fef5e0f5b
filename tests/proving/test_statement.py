"""Statement format: parsing, errors naming line and column, degenerate constructions."""

import pytest

from symnum.proving import DegenerateConstruction, StatementSyntaxError, parse_statement, prove
from symnum.proving.runner import corpus_paths, load_corpus


def test_corpus_size_and_truth_labels():
    corpus = load_corpus()
    names = [s.name for s in corpus]
    assert len(names) == len(set(names))
    assert sum(s.expect for s in corpus) >= 70
    assert sum(not s.expect for s in corpus) >= 10
    thesis = {
        "parallelogram",
        "parallelogram-coordinates",
        "two-squares",
        "butterfly",
        "pappus",
        "medians",
        "segments-on-circle",
        "median-discovery",
        "rectangle-discovery",
    }
    assert thesis <= set(names)
    assert all(p.suffix == ".thm" for p in corpus_paths())


@pytest.mark.parametrize(
    "text, line, column, words",
    [
        ("expect: true\npoints A B\nM = midpoint(A, B\nshow collinear(A, B, M)", 3, 18, "expected ','"),
        ("expect: true\npoints A B\nM = middle(A, B)\nshow collinear(A, B, M)", 3, 5, "unknown construction"),
        ("expect: true\npoints A B\nM = midpoint(A, Q)\nshow collinear(A, B, M)", 3, 1, "undefined object"),
        ("expect: true\npoints A B\nM = midpoint(A, B)\nshow collinear(A, B)", 4, 6, "takes 3 arguments"),
        ("expect: true\npoints A B $\n", 2, 12, "unexpected character"),
        ("expect: yes\npoints A\n", 1, 9, "must be 'true' or 'false'"),
        ("expect: true\npoints A B\nshow collinear(A, B)\nfigure: x_B", 4, 9, "name=number pairs"),
        ("expect: true\nparam u\nvar x\nhyp h: x^2 - y\nconcl c: x", 4, 14, "undeclared name"),
        ("expect: true\nparam u\nvar x\nhyp h: x / u\nconcl c: x", 4, 10, "division by a non-zero number"),
        ("expect: true\npoints A B\nA = midpoint(A, B)\nshow collinear(A, B, A)", 3, 1, "defined twice"),
        (
            "expect: true\npoints A B\nM = midpoint(A, line(A, B))\nshow collinear(A, B, M)",
            3,
            5,
            "expected a point",
        ),
    ],
)
def test_syntax_errors_name_line_and_column(text, line, column, words):
    with pytest.raises(StatementSyntaxError) as info:
        parse_statement(text, path="bad.thm")
    err = info.value
    assert (err.line, err.column) == (line, column), str(err)
    assert words in str(err) and str(err).startswith(f"bad.thm:{line}:{column}:")


def test_polynomials_are_built_without_eval():
    st = parse_statement("expect: true\nparam u\nvar x\nhyp h: 3/2*x^2 - (u + 1)**2\nconcl c: x - 0.5*u")
    import sympy

    u, x = sympy.symbols("u x")
    assert st.hypotheses[0][1] - (sympy.Rational(3, 2) * x**2 - (u + 1) ** 2) == 0
    assert sympy.expand(st.polynomial_conclusions[0][1] - (x - u / 2)) == 0
    with pytest.raises(StatementSyntaxError):
        parse_statement("expect: true\nparam u\nvar x\nhyp h: __import__(u)\nconcl c: x")


def test_degenerate_construction_is_reported():
    st = parse_statement(
        "expect: true\npoints A B C\nP = intersection(line(A, B), line(B, A))\nshow collinear(A, B, P)"
    )
    from symnum.proving import coordinate_model

    with pytest.raises(DegenerateConstruction, match="∦"):
        coordinate_model(st)
    for method in ("wu", "groebner", "numeric", "area"):
        p = prove(st, method, timeout=10)
        assert p.status == "unknown" and "degenerate" in p.reason, (method, p.reason)


def test_unsupported_statements_give_unknown_with_reason():
    st = parse_statement(
        "expect: true\npoints A B C\nH = orthocentre(A, B, C)\nshow perpendicular(A, H, B, C)"
    )
    p = prove(st, "binomial")
    assert p.status == "unknown" and "orthocentre" in p.reason
    alg = parse_statement("expect: true\nparam u\nvar x\nhyp h: x - u\nconcl c: x^2 - u^2")
    assert prove(alg, "numeric").status == "unknown"
    assert prove(alg, "wu").status == "proved"
