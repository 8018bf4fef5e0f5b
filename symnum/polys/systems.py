"""Benchmark polynomial systems: katsura, cyclic, eco, noon, reimer, P3P (Bondyfalat 2000, (2.1)) and
look-alikes of the Table 1.1 families (s44 … s22445, sq4 … sq6) and the `sing` example (§1.3.3).

Each function returns ``(polys, gens)``: sympy expressions and their variables.
"""

import numpy as np
import sympy as sp


def _vars(name, n, start=1):
    return list(sp.symbols(f"{name}{start}:{start + n}"))


def katsura(n):
    """Katsura-n: n + 1 unknowns x_0..x_n, 2^n roots (no root at infinity).

    Examples
    --------
    >>> polys, gens = katsura(2)
    >>> len(polys), gens
    (3, [x0, x1, x2])
    """
    x = _vars("x", n + 1, 0)

    def v(i):
        i = abs(i)
        return x[i] if i <= n else 0

    polys = [sp.expand(sum(v(k_) * v(m - k_) for k_ in range(-n, n + 1)) - v(m)) for m in range(n)]
    polys.append(sp.expand(sum(v(k_) for k_ in range(-n, n + 1)) - 1))
    return polys, x


def cyclic(n):
    """Cyclic-n: Σ_i Π_{j<k} x_{i+j} = 0 (k = 1..n−1), Π x_i = 1. Cyclic-5 has 70 roots, cyclic-4 a curve.

    Examples
    --------
    >>> polys, gens = cyclic(3)
    >>> polys[-1]
    x1*x2*x3 - 1
    """
    x = _vars("x", n)
    polys = [
        sp.expand(sum(sp.Mul(*[x[(i + j) % n] for j in range(k)]) for i in range(n))) for k in range(1, n)
    ]
    return polys + [sp.Mul(*x) - 1], x


def eco(n):
    """Eco-n (economics model, Morgan): 2^(n−2) roots; eco-6 has 16.

    (x_k + Σ_{i=1}^{n−k−1} x_i x_{i+k}) x_n − k = 0 for k = 1..n−1, and Σ_{i<n} x_i + 1 = 0.
    """
    x = _vars("x", n)
    polys = []
    for k in range(1, n):
        inner = x[k - 1] + sum(x[i - 1] * x[i + k - 1] for i in range(1, n - k))
        polys.append(sp.expand(inner * x[n - 1] - k))
    return polys + [sum(x[: n - 1]) + 1], x


def noon(n):
    """Noon-n (neural network model): x_i Σ_{j≠i} x_j² − 1.1 x_i + 1 = 0; noon-3 has 21 roots, noon-4 73."""
    x = _vars("x", n)
    c = sp.Rational(11, 10)
    polys = [sp.expand(x[i] * sum(x[j] ** 2 for j in range(n) if j != i) - c * x[i] + 1) for i in range(n)]
    return polys, x


def reimer(n):
    """Reimer-n (PoSSo test suite): Σ_j (−1)^(j+1) 2 x_j^k − 1 = 0 for k = 2..n+1; reimer-3 has 12 roots,
    reimer-4 36, reimer-5 144.

    Examples
    --------
    >>> polys, gens = reimer(2)
    >>> polys[0]
    2*x1**2 - 2*x2**2 - 1
    """
    x = _vars("x", n)
    return [sp.expand(sum((-1) ** j * 2 * x[j] ** k for j in range(n)) - 1) for k in range(2, n + 2)], x


P3P_PARAMS = sp.symbols("p q r a b c")


def p3p(values=None):
    """System (2.1) of Bondyfalat 2000, §2.1 (P3P): unknowns x_1 = PA, x_2 = PB, x_3 = PC.

    f1 = x1² + x2² − 2p x1x2 − c², f2 = x1² + x3² − 2q x1x3 − b², f3 = x2² + x3² − 2r x2x3 − a², with
    p = cos γ, q = cos β, r = cos α. `values` = (p, q, r, a, b, c) substitutes numbers; None keeps the
    parameter symbols :data:`P3P_PARAMS`.

    Examples
    --------
    >>> polys, gens = p3p()
    >>> polys[0]
    -c**2 - 2*p*x1*x2 + x1**2 + x2**2
    """
    p, q, r, a, b, c = P3P_PARAMS
    x1, x2, x3 = x = _vars("x", 3)
    polys = [
        x1**2 + x2**2 - 2 * p * x1 * x2 - c**2,
        x1**2 + x3**2 - 2 * q * x1 * x3 - b**2,
        x2**2 + x3**2 - 2 * r * x2 * x3 - a**2,
    ]
    if values is not None:
        polys = [f.subs(dict(zip(P3P_PARAMS, values, strict=True))) for f in polys]
    return polys, x


def sparse_system(degrees, rng=None, terms=(3, 5)):
    """Few-monomial system of the Table 1.1 `sXYZ…` families (spec §2.7 [R]).

    f_i = x_i^{d_i} + 3–5 random monomials of lower degree with random integer coefficients: the top form is
    x_i^{d_i}, so there is no root at infinity and D is unit-triangular in a degree ordering.
    """
    rng = np.random.default_rng(rng)
    n = len(degrees)
    x = _vars("x", n)
    polys = []
    for i, d in enumerate(degrees):
        f = x[i] ** d
        chosen = set()
        while len(chosen) < rng.integers(terms[0], terms[1] + 1):
            e = tuple(int(k) for k in rng.multinomial(int(rng.integers(0, d)), [1 / n] * n))
            chosen.add(e)
        for e in sorted(chosen):
            coeff = int(rng.integers(1, 10)) * int(rng.choice([-1, 1]))
            f += coeff * sp.Mul(*[g**k for g, k in zip(x, e, strict=True)])
        polys.append(sp.expand(f))
    return polys, x


def quadrics(n, rng=None, terms=3):
    """`sq` family of Table 1.1: n quadrics in n unknowns without a root at infinity (spec §2.7 [R]).

    f_i = x_i² + c x_j x_k (a random cross term) + `terms` random monomials of degree ≤ 1.
    """
    rng = np.random.default_rng(rng)
    x = _vars("x", n)
    polys = []
    for i in range(n):
        j, k = (int(v) for v in rng.choice(n, 2, replace=False))
        f = x[i] ** 2 + sp.Rational(int(rng.integers(-3, 4)), 4) * x[j] * x[k]
        for m in rng.choice(n + 1, terms, replace=False):
            mono = 1 if m == n else x[int(m)]
            f += int(rng.integers(1, 10)) * int(rng.choice([-1, 1])) * mono
        polys.append(sp.expand(f))
    return polys, x


def sing_curve():
    """The plane curve p(x, y) of the `sing` example (Bondyfalat 2000, §1.3.3, from [CGT97]).

    Closed form (spec §2.7 [C]): p = D_8(x − y) − D_7(2x − y) with the Dickson polynomials
    D_8(u) = u⁸ − 8u⁶ + 20u⁴ − 16u² + 2 and D_7(w) = w⁷ − 7w⁵ + 14w³ − 7w.

    Examples
    --------
    >>> p, (x, y) = sing_curve()
    >>> len(sp.Poly(p, x, y).terms()), sp.Poly(p, x, y).total_degree()
    (45, 8)
    """
    x, y = sp.symbols("x y")
    u, w = x - y, 2 * x - y
    d8 = u**8 - 8 * u**6 + 20 * u**4 - 16 * u**2 + 2
    d7 = w**7 - 7 * w**5 + 14 * w**3 - 7 * w
    return sp.expand(d8 - d7), [x, y]


def sing():
    """The over-determined system (p, ∂_x p, ∂_x p + ∂_y p) of §1.3.3: 21 real singular points.

    ∂_x p + ∂_y p has degree 6 (the top forms of p_x and p_y cancel), which is why it is used.
    """
    p, (x, y) = sing_curve()
    px, py = sp.diff(p, x), sp.diff(p, y)
    return [p, px, sp.expand(px + py)], [x, y]


def sing_points():
    """The 21 singular points in closed form (spec §2.7 [C]): (2cos(jπ/7) − 2cos(kπ/8), 2cos(jπ/7) −
    4cos(kπ/8)),
    k = 1..7, j = 1..6, k ≡ j (mod 2); sorted by x."""
    pts = [
        (
            2 * np.cos(j * np.pi / 7) - 2 * np.cos(k * np.pi / 8),
            2 * np.cos(j * np.pi / 7) - 4 * np.cos(k * np.pi / 8),
        )
        for k in range(1, 8)
        for j in range(1, 7)
        if (k - j) % 2 == 0
    ]
    return np.array(sorted(pts))


#: Table 1.1 rows (Bondyfalat 2000, §1.3.3): family → degrees (s…) or number of quadrics (sq…).
TABLE_1_1 = {
    "s44": (4, 4),
    "s442": (4, 4, 2),
    "s4422": (4, 4, 2, 2),
    "s455": (4, 5, 5),
    "s2445": (2, 4, 4, 5),
    "s22445": (2, 2, 4, 4, 5),
    "sq4": 4,
    "sq5": 5,
    "sq6": 6,
}


def table_system(name, rng=None):
    """A random instance of a Table 1.1 family: ``"s44"`` … ``"s22445"``, ``"sq4"`` … ``"sq6"`` or
    ``"sing"``."""
    if name == "sing":
        return sing()
    if name not in TABLE_1_1:
        raise KeyError(f"unknown Table 1.1 family {name!r}; known: {', '.join([*TABLE_1_1, 'sing'])}")
    spec = TABLE_1_1[name]
    return quadrics(spec, rng) if name.startswith("sq") else sparse_system(spec, rng)
