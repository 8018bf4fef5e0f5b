"""The edges of the exact engine: SymPy trees converted to ring elements (sub-trees shared) and FLINT
polynomials printed or converted back to SymPy; never inside a loop."""

import flint
import sympy

from .errors import NotPolynomialError, UnknownVariableError


class MemoConverter:
    """SymPy tree → element, each distinct sub-tree converted once (a CSE-like memo); subclasses say how
    one node converts (``_convert``, which calls :meth:`convert` on the children)."""

    def __init__(self):
        self.memo = {}

    def convert(self, e):
        hit = self.memo.get(e)
        if hit is None:
            hit = self.memo[e] = self._convert(e)
        return hit


class _Converter(MemoConverter):
    """SymPy tree → element of a :class:`~symnum.polys.ring.PolyRing`."""

    def __init__(self, ring):
        super().__init__()
        self.ring = ring
        self.gens = dict(zip(ring.symbols, ring.gens, strict=True))
        self.gens.update(zip(ring.param_symbols, ring.params, strict=True))

    def _convert(self, e):
        R = self.ring
        if e.is_Symbol:
            if e in self.gens:
                return self.gens[e]
            raise UnknownVariableError(
                f"{e} is not a variable of {R!r}"
                + (f" nor a parameter ({', '.join(R.param_names)})" if R.param_names else "")
            )
        if e.is_Rational:
            return R.constant(e)
        if e.is_Add:
            out = R.zero
            for a in e.args:
                out = out + self.convert(a)
            return out
        if e.is_Mul:
            out = R.one
            for a in e.args:
                out = out * self.convert(a)
            return out
        if e.is_Pow and e.exp.is_Integer:
            base = self.convert(e.base)
            if e.exp >= 0:
                return base ** int(e.exp)
            return R.one / base ** int(-e.exp)  # allowed only for units: constants or in QQ(u)
        if e.is_Float:
            raise NotPolynomialError(f"float {e} in an exact ring: give it as a Rational")
        raise NotPolynomialError(f"{e} is not a polynomial over {R.domain}")


def _sympy_number(c):
    if isinstance(c, flint.fmpq):
        return sympy.Rational(int(c.p), int(c.q))
    return sympy.Integer(int(c))


def _mono(syms, m):
    return sympy.Mul(*[s**e for s, e in zip(syms, m, strict=False) if e])


def _format(f, names):
    """SymPy-like text of a FLINT polynomial: ``3*x**2*y - 1/2``, terms in the ring's order."""
    if f.is_zero():
        return "0"
    out = []
    for m, c in f.terms():
        mono = "*".join(n if e == 1 else f"{n}**{e}" for n, e in zip(names, m, strict=False) if e)
        c = str(c)
        neg = c.startswith("-")
        c = c.lstrip("-")
        if not mono:
            text = c
        elif c == "1":
            text = mono
        else:
            text = f"{c}*{mono}"
        out.append(("- " if neg else "+ ") + text)
    first = out[0]
    return (first[2:] if first.startswith("+") else "-" + first[2:]) + "".join(" " + t for t in out[1:])
