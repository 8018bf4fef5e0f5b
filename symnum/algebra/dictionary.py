"""The dictionary geometric property ↔ bracket polynomial (Bondyfalat 2000, Part II §1.2; spec §1.5).

Each function returns the bracket polynomial whose vanishing expresses the property (or a
:class:`BracketRatio` where the lemma is a ratio), with the **corrected** lemmas of the spec's errata
(§12); the printed forms are available with ``printed=True`` where they differ, so that tests can show
the erratum.

Points are names (``"a"``) or step-1 :class:`~symnum.algebra.bracket_gc.GCExpression` (e.g. a meet of
two lines), so constructed points expand into brackets of the given ones.

Affine and Euclidean data:

* 𝓗, the line (plane) at infinity: ``H=None`` uses the virtual points of
  :data:`~symnum.algebra.brackets.INFINITY` (printed ``H(x)``; their coordinates come from the covector
  passed as ``H=`` at evaluation, default the last coordinate); ``H=("i", "j")`` (``("i", "j", "k")`` in
  space) names points spanning it, and 𝓗(x) is the bracket ``[x i j]``.
* 𝓠, the metric: ``Q(x, y)`` atoms whose matrix is given at evaluation (``metric=``, default the
  Euclidean ``diag(1, …, 1, 0)``, no T term — spec §0).
* The circular points of the plane: named points (default ``"I", "J"``) with coordinates
  :func:`circular_points` ``= (1, i, 0), (1, -i, 0)``.

Notation: the thesis writes ∨ for the join and ∧ for the meet; the library writes ``^`` for the join and
``&`` for the meet.

Examples
--------
>>> from symnum.algebra import dictionary as gd
>>> print(gd.concurrent("a", "b", "c", "d", "e", "f"))
[abe][cdf] - [abf][cde]
>>> r = gd.cross_ratio("a", "b", "c", "d", "e")
>>> print(r)
[ade][bce] / ([ace][bde])
"""

import sympy

from symnum._compat import deprecated_alias
from symnum._sympy import as_sympy
from symnum.algebra.bracket_gc import GCExpression, join
from symnum.algebra.bracket_points import INFINITY
from symnum.algebra.bracket_ring import _split, constant, dot

__all__ = [
    "BracketRatio",
    "circular_points",
    "collinear",
    "collinearity_identity",
    "cramer_relation",
    "concurrent",
    "cross_ratio",
    "cross_ratio_on_line",
    "conic",
    "coplanar",
    "coplanar_expansion",
    "concurrent_planes",
    "parallel",
    "midpoint",
    "parallel_planes",
    "parallel_planes_printed",
    "parallel_lines_space",
    "angle",
    "angle_ratio",
    "orthogonal",
    "cocyclic",
    "orthogonal_lines",
    "orthogonal_planes",
]


class BracketRatio:
    """A ratio of two bracket polynomials (Lemmas 10 and 18 are ratios).

    Attributes
    ----------
    numerator, denominator : BracketPolynomial

    Examples
    --------
    >>> from symnum.algebra.brackets import bracket
    >>> r = BracketRatio(bracket("abc"), bracket("abd"))
    >>> print(r.reciprocal())
    [abd] / [abc]
    """

    def __init__(self, numerator, denominator):
        self.numerator, self.denominator = numerator, denominator

    def __repr__(self):
        return f"BracketRatio({self})"

    def __str__(self):
        den = str(self.denominator)
        if len(self.denominator.terms) > 1 or sum(len(b) for b, _ in self.denominator.terms) > 1:
            den = f"({den})"
        num = str(self.numerator)
        return f"({num}) / {den}" if len(self.numerator.terms) > 1 else f"{num} / {den}"

    def _repr_latex_(self):
        num = self.numerator._repr_latex_().strip("$")
        den = self.denominator._repr_latex_().strip("$")
        return rf"$\frac{{{num}}}{{{den}}}$"

    def reciprocal(self):
        return BracketRatio(self.denominator, self.numerator)

    def __mul__(self, other):
        return BracketRatio(self.numerator * other.numerator, self.denominator * other.denominator)

    def evaluate(self, coordinates, metric=None, H=None):
        """Exact value ``numerator / denominator`` at the given coordinates (simplified)."""
        num = self.numerator.evaluate(coordinates, metric=metric, H=H)
        den = self.denominator.evaluate(coordinates, metric=metric, H=H)
        return sympy.simplify(num / den)

    def as_condition(self, value):
        """The polynomial ``numerator - value * denominator`` (the ratio equals ``value``)."""
        return self.numerator - as_sympy(value) * self.denominator


def circular_points(names=("I", "J")):
    """Coordinates of the circular points ``I = (1, i, 0)``, ``J = (1, -i, 0)`` (spec §0).

    Examples
    --------
    >>> circular_points()
    {'I': (1, I, 0), 'J': (1, -I, 0)}
    """
    i, j = _split(names)
    return {i: (1, sympy.I, 0), j: (1, -sympy.I, 0)}


# --- helpers: brackets, 𝓗, 𝓠 of names or constructed points ---------------------------------------
def _rank_of(points, default):
    return next((p.rank for p in points if isinstance(p, GCExpression)), default)


def _br(*pts, rank=3):
    """The bracket of points given by name or as step-1 GC expressions (expanded)."""
    rank = _rank_of(pts, rank)
    if all(isinstance(p, str) for p in pts):
        from symnum.algebra.brackets import bracket

        return bracket(*pts, rank=rank)
    return join(*pts, rank=rank).to_brackets()


def _h(x, H, rank):
    """𝓗(x): ``[x ∞1 … ∞(d-1)]`` or ``[x i j …]`` with the named points ``H`` (spec §1.5, affine)."""
    spanning = INFINITY[: rank - 1] if H is None else _split(H)
    if len(spanning) != rank - 1:
        raise ValueError(f"in rank {rank} the hyperplane at infinity is spanned by {rank - 1} points")
    return _br(x, *spanning, rank=rank)


def _q(x, y, rank):
    """𝓠(x, y), expanded bilinearly when x or y is a GC expression."""
    xs = x.terms.items() if isinstance(x, GCExpression) else [((x,), constant(1, rank))]
    ys = y.terms.items() if isinstance(y, GCExpression) else [((y,), constant(1, rank))]
    total = constant(0, rank)
    for (px,), cx in xs:
        for (py,), cy in ys:
            total = total + cx * cy * dot(px, py, rank)
    return total


# --- projective plane ------------------------------------------------------------------------------
def collinear(a, b, c, e=None, f=None):
    """A, B, C collinear (Lemma 8): ``|A,B,C|``, or with auxiliary E, F (``|A,E,F| ≠ 0``)
    ``|A,B,E||A,C,F| − |A,B,F||A,C,E|``.

    Examples
    --------
    >>> print(collinear("a", "b", "c"), "|", collinear("a", "b", "c", "e", "f"))
    [abc] | [abe][acf] - [abf][ace]
    """
    if e is None and f is None:
        return _br(a, b, c)
    return _br(a, b, e) * _br(a, c, f) - _br(a, b, f) * _br(a, c, e)


def collinearity_identity(a, b, c, e, f, printed=False):
    """The identity between the two forms of :func:`collinear` (Bondyfalat 2000, Lemma 8, corrected sign).

    ``|A,B,C||A,E,F| − (|A,B,E||A,C,F| − |A,B,F||A,C,E|)`` ≡ 0 (spec §12); ``printed=True`` gives the
    thesis's right-hand side ``|A,B,F||A,C,E| − |A,B,E||A,C,F|``, not an identity.

    Examples
    --------
    >>> from symnum.algebra.straighten import straighten
    >>> fixed, printed = collinearity_identity(*"abcef"), collinearity_identity(*"abcef", printed=True)
    >>> straighten(fixed) == 0, straighten(printed) == 0
    (True, False)
    """
    rhs = _br(a, b, e) * _br(a, c, f) - _br(a, b, f) * _br(a, c, e)
    return _br(a, b, c) * _br(a, e, f) - (-rhs if printed else rhs)


def cramer_relation(a, b, c, e):
    """The Cramer relation ``|B,C,E| A − |A,C,E| B + |A,B,E| C − |A,B,C| E`` = 0 (proof of Lemma 8).

    Returns a step-1 :class:`GCExpression` (a vector) that vanishes for any four points of the plane.

    Examples
    --------
    >>> cramer_relation(*"abce").is_zero()
    True
    """
    from symnum.algebra.bracket_gc import point

    pa, pb, pc, pe = (point(x) for x in (a, b, c, e))
    return pa * _br(b, c, e) - pb * _br(a, c, e) + pc * _br(a, b, e) - pe * _br(a, b, c)


def concurrent(a, b, c, d, e, f, printed=False):
    """Lines (AB), (CD), (EF) concurrent (Lemma 9): ``|A,B,E||C,D,F| − |A,B,F||C,D,E|``.

    Spec §12: the statement is printed with "+"; the proof (and a check) gives "−". ``printed=True``
    returns the "+" form.

    Examples
    --------
    >>> print(concurrent(*"abcdef", printed=True))
    [abe][cdf] + [abf][cde]
    """
    second = _br(a, b, f) * _br(c, d, e)
    return _br(a, b, e) * _br(c, d, f) + (second if printed else -second)


def cross_ratio(a, b, c, d, e, convention="thesis"):
    """Cross-ratio (A, B; C, D) of four collinear points, E off their line (Lemma 10).

    Parameters
    ----------
    convention : {"thesis", "classical"}
        ``"thesis"``: ``|A,D,E||B,C,E| / (|B,D,E||A,C,E|)``, i.e.
        ``(t_A−t_D)(t_B−t_C)/((t_B−t_D)(t_A−t_C))`` for points ``P_0 + t P_1``; ``"classical"``: its
        reciprocal ``(t_A−t_C)(t_B−t_D)/((t_A−t_D)(t_B−t_C))`` (spec §1.5).
        The harmonic value −1 is the same in both.

    Examples
    --------
    >>> line = {x: (1, t, 1) for x, t in zip("abcd", (2, 5, -3, 7))}
    >>> pts = {**line, "e": (0, 0, 1)}
    >>> cross_ratio(*"abcde").evaluate(pts), cross_ratio(*"abcde", "classical").evaluate(pts)
    (4, 1/4)
    """
    thesis = BracketRatio(_br(a, d, e) * _br(b, c, e), _br(b, d, e) * _br(a, c, e))
    if convention == "thesis":
        return thesis
    if convention == "classical":
        return thesis.reciprocal()
    raise ValueError(f"convention must be 'thesis' or 'classical', got {convention!r}")


def cross_ratio_on_line(p1, p2, p3, p4, c, d, printed=False):
    """(A, B; C, D) for A = (P1P2)∩(CD), B = (P3P4)∩(CD), thesis convention (Lemma 10, second form).

    Spec §12: with the first form as definition the value is ``|P1,P2,D||P3,P4,C| / (|P1,P2,C||P3,P4,D|)``;
    the thesis prints the reciprocal (``printed=True``).

    Examples
    --------
    >>> print(cross_ratio_on_line(*"pqrscd"))
    [crs][dpq] / ([cpq][drs])
    """
    fixed = BracketRatio(_br(p1, p2, d) * _br(p3, p4, c), _br(p1, p2, c) * _br(p3, p4, d))
    return fixed.reciprocal() if printed else fixed


def conic(a, b, c, d, e, f):
    """F on the conic through A, B, C, D, E (Lemma 11, via Pascal):
    ``|A,B,E||A,D,F||C,D,E||C,B,F| − |A,D,E||A,B,F||C,B,E||C,D,F|``.

    Examples
    --------
    >>> pts = {x: (t * t, t, 1) for x, t in zip("abcdef", (0, 1, 2, 3, -1, 5))}   # on y^2 = x
    >>> conic(*"abcdef").evaluate(pts)
    0
    """
    return _br(a, b, e) * _br(a, d, f) * _br(c, d, e) * _br(c, b, f) - _br(a, d, e) * _br(a, b, f) * _br(
        c, b, e
    ) * _br(c, d, f)


# --- projective space ------------------------------------------------------------------------------
def coplanar(a, b, c, d):
    """A, B, C, D coplanar (Lemma 12): ``|A,B,C,D|`` (rank 4).

    Examples
    --------
    >>> print(coplanar(*"abcd"))
    [abcd]
    """
    return _br(a, b, c, d, rank=4)


def coplanar_expansion(a, b, c, d, e, f, g, h):
    """Lemma 12's 4-term expression ``|A,B,C,E||D,F,G,H| − |A,B,C,F||D,E,G,H| + |A,B,C,G||D,E,F,H|
    − |A,B,C,H||D,E,F,G|``.

    Spec §12: it is printed as "= 0 identically" but equals ``|A,B,C,D|·|E,F,G,H|``; it vanishes for
    E, F, G, H in general position iff A, B, C, D are coplanar.

    Examples
    --------
    >>> from symnum.algebra.straighten import straighten
    >>> straighten(coplanar_expansion(*"abcdefgh") - coplanar(*"abcd") * coplanar(*"efgh")) == 0
    True
    """

    def br(*x):
        return _br(*x, rank=4)

    return (
        br(a, b, c, e) * br(d, f, g, h)
        - br(a, b, c, f) * br(d, e, g, h)
        + br(a, b, c, g) * br(d, e, f, h)
        - br(a, b, c, h) * br(d, e, f, g)
    )


def concurrent_planes(a, b, c, d, e, f, g, h, i, j, k, l):  # noqa: E741 (the thesis's letters)
    """Planes ABC, DEF, GHI, JKL have a common point (Lemma 13; nine terms, spec §1.5).

    Examples
    --------
    >>> len(concurrent_planes(*"abcdefghijkl").terms)
    9
    """

    def br(*x):
        return _br(*x, rank=4)

    total = constant(0, 4)
    # Rows: the pair of {A, B, C} bracketed with G, H / G, I / H, I; the third letter goes with D, E, F.
    for sign_pair, (x, y, z) in ((1, (a, b, c)), (-1, (a, c, b)), (1, (b, c, a))):
        triple = br(z, d, e, f)
        total = total + sign_pair * triple * (
            br(x, y, g, h) * br(i, j, k, l)
            - br(x, y, g, i) * br(h, j, k, l)
            + br(x, y, h, i) * br(g, j, k, l)
        )
    return total


# --- affine ---------------------------------------------------------------------------------------
def parallel(a, b, c, d, H=None, form="hyperplane"):
    """(AB) ∥ (CD) in the affine plane (Lemma 14).

    Parameters
    ----------
    H : pair of str, optional
        Points I, J spanning the line at infinity (default: the virtual ∞ points).
    form : {"hyperplane", "points"}
        ``"hyperplane"``: ``|A,B,C|𝓗(D) − |A,B,D|𝓗(C)``; ``"points"``:
        ``|A,B,I||C,D,J| − |A,B,J||C,D,I|`` ((AB), (CD), (IJ) concurrent).

    Examples
    --------
    >>> print(parallel(*"abcd"), "|", parallel(*"abcd", H="IJ", form="points"))
    [abc]H(d) - [abd]H(c) | [Iab][Jcd] - [Icd][Jab]
    >>> pts = {"a": (0, 0, 1), "b": (1, 2, 1), "c": (3, 1, 1), "d": (5, 5, 1)}
    >>> parallel(*"abcd").evaluate(pts), parallel(*"abcd", form="points").evaluate(pts)
    (0, 0)
    """
    if form == "hyperplane":
        return _br(a, b, c) * _h(d, H, 3) - _br(a, b, d) * _h(c, H, 3)
    if form == "points":
        i, j = INFINITY[:2] if H is None else _split(H)
        return _br(a, b, i) * _br(c, d, j) - _br(a, b, j) * _br(c, d, i)
    raise ValueError(f"form must be 'hyperplane' or 'points', got {form!r}")


def midpoint(a, b, c, e, H=None):
    """C is the midpoint of [AB] (Lemma 15): ``𝓗(A)|B,C,E| + 𝓗(B)|A,C,E|`` vanishes for every E.

    Proof erratum (spec §12): the harmonic division is (A, B; C, U) = −1 with U = (AB)∩(IJ), not
    (A, B; C, D). With ``H = ("i", "j")`` this is ``|A,I,J||B,C,E| + |B,I,J||A,C,E|``.

    Examples
    --------
    >>> pts = {"a": (0, 0, 1), "b": (4, 2, 1), "c": (4, 2, 2), "e": (3, -1, 1)}   # c = (2, 1)
    >>> midpoint(*"abce").evaluate(pts)
    0
    """
    return _h(a, H, 3) * _br(b, c, e) + _h(b, H, 3) * _br(a, c, e)


def parallel_planes(a, b, c, d, e, f, H=None):
    """Planes ABC ∥ DEF (Lemma 16, corrected, spec §12): both of
    ``𝓗(B)|A,D,E,F| − 𝓗(A)|B,D,E,F|`` and ``𝓗(C)|A,D,E,F| − 𝓗(A)|C,D,E,F|`` vanish
    (the directions 𝓗(B)A − 𝓗(A)B, 𝓗(C)A − 𝓗(A)C of ABC lie in DEF).

    Returns
    -------
    tuple of two BracketPolynomial

    Examples
    --------
    >>> pts = {"a": (0, 0, 0, 1), "b": (1, 0, 0, 1), "c": (0, 1, 0, 1),
    ...        "d": (0, 0, 2, 1), "e": (3, 1, 2, 1), "f": (1, 5, 2, 1)}   # z = 0 and z = 2
    >>> [p.evaluate(pts) for p in parallel_planes(*"abcdef")]
    [0, 0]
    """

    def br(*x):
        return _br(*x, rank=4)

    first = _h(b, H, 4) * br(a, d, e, f) - _h(a, H, 4) * br(b, d, e, f)
    second = _h(c, H, 4) * br(a, d, e, f) - _h(a, H, 4) * br(c, d, e, f)
    return first, second


def parallel_planes_printed(a, b, c, d, e, f, H=None):
    """Lemma 16 as printed (spec §12: identically 0 when I, J, K span the plane at infinity, since then
    ``|X,I,J,K| = 𝓗(X)``): ``|A,I,J,K|(𝓗(B)|C,D,E,F| − 𝓗(C)|B,D,E,F|) + …``.

    Examples
    --------
    >>> parallel_planes_printed(*"abcdef") == 0
    True
    """

    def br(*x):
        return _br(*x, rank=4)

    def hh(x):
        return _h(x, H, 4)

    return (
        hh(a) * (hh(b) * br(c, d, e, f) - hh(c) * br(b, d, e, f))
        + hh(b) * (hh(c) * br(a, d, e, f) - hh(a) * br(c, d, e, f))
        + hh(c) * (hh(a) * br(b, d, e, f) - hh(b) * br(a, d, e, f))
    )


def parallel_lines_space(a, b, c, d, x="x", H=None):
    """Lines AB ∥ CD in space (Lemma 17, read as a 3-extensor equation, spec §12):
    ``𝓗(A) B∨C∨D − 𝓗(B) A∨C∨D = 0``, i.e. ``𝓗(A)|B,C,D,X| − 𝓗(B)|A,C,D,X|`` vanishes for every X
    (it implies ``|A,B,C,D| = 0``). Thesis notation: ∨ is the join (``^`` in this library).

    Examples
    --------
    >>> print(parallel_lines_space(*"abcd"))
    -[acdx]H(b) + H(a)[bcdx]
    """

    def br(*y):
        return _br(*y, rank=4)

    return _h(a, H, 4) * br(b, c, d, x) - _h(b, H, 4) * br(a, c, d, x)


# --- Euclidean plane ------------------------------------------------------------------------------
def angle_ratio(a, b, c, d, circular=("I", "J")):
    """Laguerre: ``(Π_1, Π_2; I, J) = |A,B,J||C,D,I| / (|A,B,I||C,D,J|) = e^{2iα}`` (Lemma 18), α the
    oriented angle from (AB) to (CD), I = (1, i, 0), J = (1, −i, 0).

    Examples
    --------
    >>> pts = {"a": (0, 0, 1), "b": (1, 0, 1), "c": (0, 0, 1), "d": (0, 1, 1), **circular_points()}
    >>> angle_ratio(*"abcd").evaluate(pts)   # α = π/2
    -1
    """
    i, j = _split(circular)
    return BracketRatio(_br(a, b, j) * _br(c, d, i), _br(a, b, i) * _br(c, d, j))


def angle(a, b, c, d, alpha, circular=("I", "J"), printed=False):
    """The angle from (AB) to (CD) is α (Lemma 18, corrected, spec §12):
    ``|A,B,J||C,D,I| − e^{2iα}|A,B,I||C,D,J|``.

    ``printed=True`` gives the thesis's ``|A,B,I||C,D,J| − e^{2iα}|A,B,J||C,D,I|`` (which holds for −α).

    Examples
    --------
    >>> import sympy
    >>> print(angle(*"abcd", sympy.pi / 4))
    -(I)[Iab][Jcd] + [Icd][Jab]
    """
    i, j = _split(circular)
    rotation = sympy.exp(2 * sympy.I * as_sympy(alpha))
    if printed:
        return _br(a, b, i) * _br(c, d, j) - rotation * _br(a, b, j) * _br(c, d, i)
    return _br(a, b, j) * _br(c, d, i) - rotation * _br(a, b, i) * _br(c, d, j)


def orthogonal(a, b, c, d, circular=("I", "J")):
    """(AB) ⊥ (CD) in the plane (Lemma 18 with α = π/2): ``|A,B,I||C,D,J| + |A,B,J||C,D,I|``.

    Examples
    --------
    >>> pts = {"a": (0, 0, 1), "b": (2, 1, 1), "c": (5, 5, 1), "d": (4, 7, 1), **circular_points()}
    >>> orthogonal(*"abcd").evaluate(pts)
    0
    """
    i, j = _split(circular)
    return _br(a, b, i) * _br(c, d, j) + _br(a, b, j) * _br(c, d, i)


def cocyclic(a, b, c, d, circular=("I", "J")):
    """A, B, C, D on a circle (Lemma 19 = Lemma 11 with E = I, F = J):
    ``|A,B,I||A,D,J||C,D,I||C,B,J| − |A,D,I||A,B,J||C,B,I||C,D,J|``.

    Examples
    --------
    >>> pts = {"a": (5, 0, 1), "b": (3, 4, 1), "c": (-4, 3, 1), "d": (0, -5, 1), **circular_points()}
    >>> cocyclic(*"abcd").evaluate(pts)
    0
    """
    i, j = _split(circular)
    return conic(a, b, c, d, i, j)


# --- Euclidean space ------------------------------------------------------------------------------
def orthogonal_lines(a, b, c, d, H=None, rank=4):
    """A∨B ⊥ C∨D (Lemma 20): ``𝓗(B)𝓗(D)𝓠(A,C) − 𝓗(B)𝓗(C)𝓠(A,D) − 𝓗(A)𝓗(D)𝓠(B,C) + 𝓗(A)𝓗(C)𝓠(B,D)``
    = 𝓠 of the two directions. Add :func:`coplanar` when the lines must also meet. Thesis notation: ∨ is
    the join (``^`` in this library).

    Examples
    --------
    >>> pts = {"a": (0, 0, 0, 1), "b": (1, 2, 0, 1), "c": (3, 3, 3, 1), "d": (10, 4, 16, 2)}
    >>> orthogonal_lines(*"abcd").evaluate(pts)
    0
    """
    ha, hb, hc, hd = (_h(x, H, rank) for x in (a, b, c, d))
    return (
        hb * hd * _q(a, c, rank)
        - hb * hc * _q(a, d, rank)
        - ha * hd * _q(b, c, rank)
        + ha * hc * _q(b, d, rank)
    )


def _q2(x, y, rank):
    """𝓠̃(x1∨x2, y1∨y2) = det[[𝓠(x1,y1), 𝓠(x1,y2)], [𝓠(x2,y1), 𝓠(x2,y2)]]: the metric on ⋀²."""
    (x1, x2), (y1, y2) = x, y
    return _q(x1, y1, rank) * _q(x2, y2, rank) - _q(x1, y2, rank) * _q(x2, y1, rank)


#: The sign pattern ε_XY of :func:`orthogonal_planes` (Lemma 21; rows X = A, B, C; columns Y = D, E, F).
ORTHOGONAL_PLANES_SIGNS = ((1, -1, 1), (-1, 1, -1), (1, -1, 1))
#: The pattern as the thesis prints it (Lemma 21, spec §12).
ORTHOGONAL_PLANES_SIGNS_PRINTED = ((1, -1, 1), (-1, 1, -1), (1, 1, -1))


def orthogonal_planes(a, b, c, d, e, f, H=None, printed=False):
    """Planes A∨B∨C ⊥ D∨E∨F (Lemma 21): ``Σ ε_XY 𝓗(X)𝓗(Y) 𝓠̃(X̂, Ŷ)``, X̂ the two other points.

    Spec §12: the correct pattern is ε_XY = (−1)^{i+j} (the line at infinity of ABC is
    ``𝓗(A) B∨C − 𝓗(B) A∨C + 𝓗(C) A∨B``); the thesis prints the C row as (+, +, −) (``printed=True``).
    Thesis notation: ∨ is the join (``^`` in this library), 𝓠̃ the metric induced on ⋀².

    Examples
    --------
    >>> pts = {"a": (1, 0, 0, 1), "b": (0, 1, 0, 1), "c": (0, 2, 10, 2),     # x + y = 1
    ...        "d": (2, 0, 0, 1), "e": (0, 0, 2, 1), "f": (1, -1, 0, 1)}     # x - y + z = 2
    >>> orthogonal_planes(*"abcdef").evaluate(pts), orthogonal_planes(*"abcdef", printed=True).evaluate(pts)
    (0, -8)
    """
    signs = ORTHOGONAL_PLANES_SIGNS_PRINTED if printed else ORTHOGONAL_PLANES_SIGNS
    xs, ys = (a, b, c), (d, e, f)
    total = constant(0, 4)
    for i, x in enumerate(xs):
        x_hat = tuple(p for k, p in enumerate(xs) if k != i)
        for j, y in enumerate(ys):
            y_hat = tuple(p for k, p in enumerate(ys) if k != j)
            total = total + signs[i][j] * _h(x, H, 4) * _h(y, H, 4) * _q2(x_hat, y_hat, 4)
    return total


# The thesis-numbered name (issue 18, item 5), importable where it was documented, with a DeprecationWarning.
lemma8_identity = deprecated_alias(collinearity_identity, "lemma8_identity")
