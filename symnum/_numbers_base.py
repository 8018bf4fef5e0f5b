"""The base of symnum's number contexts (:mod:`symnum.numbers`): what an algorithm asks of its numbers.

Its own module so that both families of contexts — SymPy, float64 and mpmath (:mod:`symnum.numbers`) and the
FLINT rings' domains (:mod:`symnum.numbers_flint`) — subclass it without importing each other.
"""


class NumberContext:
    """What an algorithm asks of its numbers; the subclasses are the number systems.

    Attributes
    ----------
    name : str
        ``"exact"``, ``"symbolic"``, ``"float"`` or ``"mpmath"`` (the ``kind=`` spelling); a FLINT ring's
        domain by its name (``"ZZ"``, ``"QQ"``, ``"GF(7)"``, ``"QQ(u, v)"``).
    exact : bool
        True when arithmetic is exact (a zero is a zero, no tolerance).
    tol : number
        Below this magnitude a numeric value counts as zero (module doc: where the defaults come from).

    Methods
    -------
    convert(x)
        `x` as a number of the context (expressions with free symbols are kept as they are).
    is_zero(x, scale=1, anywhere=False)
        Zero test: ``|x| <= tol · scale`` (a zero `scale` counts as 1) for numbers, everywhere on an array
        (somewhere with ``anywhere=True``); exactly for exact contexts.
    negative(x), sign(x), size(x)
        Sign (``sign``: −1, 0 or 1, decided exactly by exact contexts, elementwise on float arrays), and a
        value to order real numbers by.
    sqrt(x), cos(x), sin(x), acos(x), atan2(y, x), pi
        The elementary functions (elementwise on float arrays).
    tidy(x)
        `x` simplified (exact contexts) or as it is.
    zeros(rows, cols), solve(a, b), eig(a)
        A zero matrix of the context's type, ``a⁻¹ b`` by LU, and the eigenvalues of a symmetric matrix
        as ``[(value, multiplicity), …]``, largest first.
    """

    name = None
    exact = False
    tol = 0

    def __repr__(self):
        return self.name.upper()

    def negative(self, x):
        """True when the real number `x` is negative."""
        return self.size(x) < 0

    def sign(self, x):
        """−1, 0 or 1: the sign of the real number `x` (float contexts: ``numpy.sign``, elementwise)."""
        size = self.size(x)
        return int(size > 0) - int(size < 0)

    def tidy(self, x):
        """`x` in its simplest form (exact contexts simplify; numeric ones return `x`)."""
        return x
