"""Layer 0 of ``symnum.polys``: polynomials as ``{exponent tuple: coefficient}`` dicts, monomial sets, and the
number context of their coefficients (:mod:`symnum.numbers`: exact rationals, symbolic, float64 or mpmath)
that every algorithm above takes its numbers from.

One algorithm, several number systems (DESIGN.md): the matrix builders place coefficients without doing
arithmetic on them; only the final assembly (:func:`assemble`, converting through the context) and the
linear algebra (``_linalg``, the context of the matrix type) look at the number type.
"""

import functools
from itertools import combinations_with_replacement

import mpmath
import numpy as np
import sympy as sp

from symnum._sympy import as_sympy
from symnum.numbers import FLOAT, MPMATH, SYMBOLIC, context, context_of


def as_gens(gens):
    """Tuple of sympy symbols; strings are not parsed (names must be real Symbols)."""
    gens = tuple(gens)
    if not gens or not all(isinstance(g, sp.Symbol) for g in gens):
        raise TypeError("gens must be a non-empty sequence of sympy Symbols")
    return gens


def _coefficient(c):
    """A coefficient in one of our number systems: sympy Rational, Python float/complex, or mpmath."""
    if isinstance(c, (mpmath.mpf, mpmath.mpc)):
        return c
    if isinstance(c, (int, np.integer)):
        return sp.Integer(int(c))
    if isinstance(c, (float, complex, np.floating, np.complexfloating)):
        return complex(c) if complex(c).imag else float(c)
    c = as_sympy(c)  # a number object (see terms())
    if c.is_Rational:
        return c
    if c.is_number:
        value = complex(c)
        return value if value.imag else value.real
    raise TypeError(f"coefficient {c} is not a number")


def terms(polys, gens, params=None):
    """Each polynomial as a dict ``{exponent tuple: coefficient}`` in the variables `gens`.

    Parameters
    ----------
    polys : sequence of sympy.Expr, sympy.Poly or dict
        Dicts map exponent tuples to numbers and are taken as they are. Text is refused.
    gens : sequence of sympy.Symbol
    params : sequence of sympy.Symbol, optional
        Symbols that coefficients may contain (a parametric family): such coefficients stay sympy
        expressions (kind ``"symbolic"``). Without `params` every coefficient must be a number.

    Examples
    --------
    >>> x, y, a = sp.symbols("x y a")
    >>> terms([x**2 - y / 2], [x, y])
    [{(2, 0): 1, (0, 1): -1/2}]
    >>> terms([a * x**2 - 2 * a * y + 1], [x, y], params=[a])
    [{(2, 0): a, (0, 1): -2*a, (0, 0): 1}]
    """
    gens = as_gens(gens)
    if params is not None:
        return _symbolic_terms(polys, gens, tuple(params))
    out = []
    for f in polys:
        if isinstance(f, str):
            raise TypeError("polynomials must be sympy expressions, Polys or dicts, not text")
        if isinstance(f, dict):
            pairs = f.items()
        else:
            poly = f if isinstance(f, sp.Poly) else sp.Poly(sp.expand(f), *gens)
            if poly.gens != gens:
                poly = sp.Poly(poly.as_expr(), *gens)
            pairs = poly.terms()
        d = {tuple(int(e) for e in m): _coefficient(c) for m, c in pairs}
        out.append({m: c for m, c in d.items() if c != 0})
    return out


def _symbolic_terms(polys, gens, params):
    """:func:`terms` with coefficients that are sympy expressions in `params` (numbers stay numbers)."""
    if not all(isinstance(s, sp.Symbol) for s in params):
        raise TypeError("params must be sympy Symbols")
    allowed = set(params)
    out = []
    for k, f in enumerate(polys):
        if isinstance(f, str):
            raise TypeError("polynomials must be sympy expressions, Polys or dicts, not text")
        if isinstance(f, dict):
            pairs = f.items()
        else:
            expr = f.as_expr() if isinstance(f, sp.Poly) else as_sympy(f)
            pairs = sp.Poly(sp.expand(expr), *gens).terms()
        d = {}
        for m, c in pairs:
            c = as_sympy(c)
            stray = c.free_symbols - allowed
            if stray:
                raise ValueError(
                    f"polynomial {k}: coefficient {c} has symbols {sorted(map(str, stray))} "
                    "that are neither gens nor params"
                )
            d[tuple(int(e) for e in m)] = c if c.free_symbols else _coefficient(c)
        out.append({m: c for m, c in d.items() if c != 0})
    return out


def number_context(polys_terms):
    """The number context of the coefficients of term dicts (:func:`symnum.numbers.context_of`): ``EXACT``
    when every coefficient is rational, ``SYMBOLIC`` when one is an expression in parameters, ``MPMATH``
    when one is an mpmath number, else ``FLOAT``.

    Examples
    --------
    >>> number_context([{(1,): sp.Rational(1, 2)}]), number_context([{(1,): 0.5, (0,): 1}])
    (EXACT, FLOAT)
    """
    return context_of(c for t in polys_terms for c in t.values())


def degree(t):
    """Total degree of a term dict (−1 for the zero polynomial)."""
    return max((sum(m) for m in t), default=-1)


def monomials(n, nu, exact_degree=False):
    """Exponent tuples of the monomials of total degree ≤ `nu` (or = `nu`) in `n` variables, graded then
    lexicographic order (degree first; within a degree, tuples in increasing lexicographic order).

    Examples
    --------
    >>> monomials(2, 2)
    [(0, 0), (0, 1), (1, 0), (0, 2), (1, 1), (2, 0)]
    """
    return list(_monomials(n, nu, exact_degree))


@functools.lru_cache(maxsize=256)
def _monomials(n, nu, exact_degree):
    # cached: the null-space route asks for the same sets at every degree it tries
    if nu < 0:
        return ()
    degrees = [nu] if exact_degree else range(nu + 1)
    out = []
    for d in degrees:
        block = []
        for combo in combinations_with_replacement(range(n), d):
            e = [0] * n
            for i in combo:
                e[i] += 1
            block.append(tuple(e))
        out += sorted(block)
    return tuple(out)


def monomial_expr(e, gens):
    """The sympy monomial x^e."""
    return sp.Mul(*[g**k for g, k in zip(gens, e, strict=True)])


def add_exp(a, b):
    return tuple(i + j for i, j in zip(a, b, strict=True))


def to_sympy(c):
    """Coefficient `c` as a sympy number (Rational stays exact, floats become Floats, mpmath keeps digits)."""
    if isinstance(c, sp.Basic):
        return c
    if isinstance(c, mpmath.mpc):
        return sp.Float(c.real, mpmath.mp.dps) + sp.I * sp.Float(c.imag, mpmath.mp.dps)
    if isinstance(c, mpmath.mpf):
        return sp.Float(c, mpmath.mp.dps)
    if isinstance(c, complex):
        return sp.Float(c.real) + sp.I * sp.Float(c.imag)
    return sp.Float(c)


def assemble(triplets, shape, fmt):
    """Matrix from ``(row, col, value)`` triplets (duplicates add up).

    `fmt` is ``"sympy"`` (exact sympy Matrix), ``"dense"`` (numpy), ``"sparse"`` (scipy CSR) or ``"mpmath"``.
    """
    if fmt == "sympy":
        entries = {}
        for i, j, v in triplets:
            entries[i, j] = entries.get((i, j), 0) + v
        return sp.Matrix(sp.SparseMatrix(shape[0], shape[1], entries))
    if fmt == "mpmath":
        out = MPMATH.zeros(*shape)
        for i, j, v in triplets:
            out[i, j] += MPMATH.convert(v)
        return out
    values = [FLOAT.convert(v) for _, _, v in triplets]
    dtype = complex if any(isinstance(v, complex) for v in values) else float
    rows = np.fromiter((t[0] for t in triplets), dtype=np.int64, count=len(triplets))
    cols = np.fromiter((t[1] for t in triplets), dtype=np.int64, count=len(triplets))
    return _float_matrix(rows, cols, np.array(values, dtype=dtype), shape, fmt)


def _float_matrix(rows, cols, data, shape, fmt):
    """Dense (numpy) or sparse (scipy CSR) matrix from coordinate arrays; duplicates add up."""
    if fmt == "sparse":
        import scipy.sparse as sps

        return sps.csr_matrix((data, (rows, cols)), shape=shape)
    if fmt == "dense":
        out = np.zeros(shape, dtype=data.dtype)
        np.add.at(out, (rows, cols), data)
        return out
    raise ValueError(f"format must be 'sympy', 'dense', 'sparse' or 'mpmath', got {fmt!r}")


def multiples(t, cols, rows, fmt):
    """The matrix whose column j = (i, α) holds the coefficients of x^α f_i on the monomials `rows`.

    `t` are term dicts; every x^α m, m a term of f_i, must be in `rows`. Exact and mpmath matrices go
    through :func:`assemble`; float ones are built with array arithmetic (coefficients converted once per
    term, not once per entry: the 8568 × 8568 matrix of Table 1.1's s22445 is built in a tenth of a second).

    Examples
    --------
    >>> rows = monomials(1, 2)
    >>> multiples([{(1,): 1, (0,): -2}], [(0, (0,)), (0, (1,))], rows, "dense").tolist()
    [[-2.0, 0.0], [1.0, -2.0], [0.0, 1.0]]
    """
    if fmt in ("sympy", "mpmath"):
        index = {m: k for k, m in enumerate(rows)}
        triplets = [(index[add_exp(m, a)], j, c) for j, (i, a) in enumerate(cols) for m, c in t[i].items()]
        return assemble(triplets, (len(rows), len(cols)), fmt)
    n = len(rows[0]) if rows else 0
    radix = max((max(r) for r in rows), default=0) + 1
    weights = radix ** np.arange(n, dtype=np.int64)
    keys = np.array(rows, dtype=np.int64).reshape(-1, n) @ weights  # monomial → one integer
    sorter = np.argsort(keys)
    r_parts, c_parts, v_parts = [], [], []
    for i, p in enumerate(t):
        js = np.array([j for j, (ii, _) in enumerate(cols) if ii == i], dtype=np.int64)
        if not len(js) or not p:
            continue
        alphas = np.array([cols[j][1] for j in js], dtype=np.int64).reshape(-1, n)
        exps = np.array(list(p), dtype=np.int64).reshape(-1, n)
        values = np.array([FLOAT.convert(c) for c in p.values()])
        wanted = ((alphas[:, None, :] + exps[None, :, :]) @ weights).ravel()
        pos = sorter[np.searchsorted(keys, wanted, sorter=sorter)]
        if not np.array_equal(keys[pos], wanted):
            raise ValueError("a product x^α f_i has a monomial outside the rows")
        r_parts.append(pos)
        c_parts.append(np.repeat(js, len(exps)))
        v_parts.append(np.tile(values, len(js)))
    dtype = complex if any(np.iscomplexobj(v) for v in v_parts) else float
    rr = np.concatenate(r_parts) if r_parts else np.zeros(0, np.int64)
    cc = np.concatenate(c_parts) if c_parts else np.zeros(0, np.int64)
    vv = np.concatenate(v_parts).astype(dtype) if v_parts else np.zeros(0, dtype)
    return _float_matrix(rr, cc, vv, (len(rows), len(cols)), fmt)


def default_format(kind, size):
    """The format ``"auto"`` picks for coefficients of `kind` (a context or its name): exact matrices stay
    exact while small, large float ones go sparse."""
    ctx = context(kind)
    if ctx is SYMBOLIC or (ctx.exact and size <= 400):
        return "sympy"
    if ctx is MPMATH:
        return "mpmath"
    return "sparse" if size > 400 else "dense"


def random_linear_form(gens, rng, kind="float"):
    """u_0 + Σ u_i x_i with random coefficients: small nonzero integers (an exact `kind`: a context or its
    name) or normal floats.

    A random f_0 separates the roots: two roots share an eigenvalue f_0(ζ) only on a hyperplane of
    coefficients (Bondyfalat 2000, §1.1, remark after Alg. 1).
    """
    rng = np.random.default_rng(rng)
    n = len(gens) + 1
    if context(kind).exact:
        values = rng.integers(1, 30, size=n) * rng.choice([-1, 1], size=n)
        coeffs = [sp.Integer(int(v)) for v in values]
    else:
        coeffs = [sp.Float(float(v)) for v in rng.standard_normal(n)]
    return coeffs[0] + sum(c * g for c, g in zip(coeffs[1:], gens, strict=True))
