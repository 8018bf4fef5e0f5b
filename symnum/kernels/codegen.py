"""Code generation: sympy expressions → the Python source text of one straight-line kernel function.

The source is the thing that gets cached (in memory and on disk), so it is written here by a small printer
rather than produced by :func:`sympy.lambdify`, whose output is a function, not text.
"""

import keyword

import sympy
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import precedence
from sympy.printing.pycode import MpmathPrinter

#: Bump when the generated text changes for the same input: it is part of every cache key.
CODEGEN_VERSION = "2"  # 2: parenthesised small powers (y/x**3 was printed y/x**2*x)

#: Name of the function every generated source defines.
FUNCTION_NAME = "kernel"

_RESERVED = {"numpy", "mpmath", "math", "scipy", "out", FUNCTION_NAME}


class _SmallPowers:
    """Printer mix-in: print ``x**3`` and ``x**4`` as products.

    ``numpy.power`` has fast paths only for the exponents -1, 0, 0.5, 1 and 2; a product is several times
    faster for 3 and 4 and adds at most an ulp or two of rounding.
    """

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.args
        if exp.is_Integer and 3 <= abs(int(exp)) <= 4:
            b = self.parenthesize(base, precedence(expr))
            # Parenthesised: the Mul printer writes y/x**3 as "y/" + this, so a bare x**2*x would be wrong.
            prod = f"({b}**2*{b})" if abs(int(exp)) == 3 else f"({b}**2)**2"
            return prod if exp > 0 else f"1/({prod})"
        return super()._print_Pow(expr, rational=rational)


class _NumpyKernelPrinter(_SmallPowers, NumPyPrinter):
    pass


class _MpmathKernelPrinter(MpmathPrinter):
    pass


_PRINTERS = {"numpy": _NumpyKernelPrinter, "mpmath": _MpmathKernelPrinter}


def argument_names(args):
    """Python parameter names for the symbols ``args``.

    A symbol keeps its own name when that is a plain identifier (readable source); otherwise, or when it
    could clash with a module name or a CSE temporary (those start with ``_``), it becomes ``_a<i>``.

    Examples
    --------
    >>> import sympy
    >>> argument_names(sympy.symbols("x lambda y_1 numpy"))
    ['x', '_a1', 'y_1', '_a3']
    """
    names = []
    for i, s in enumerate(args):
        name = s.name
        plain = name.isidentifier() and not keyword.iskeyword(name) and not name.startswith("_")
        names.append(name if plain and name not in _RESERVED and name not in names else f"_a{i}")
    return names


def generate_source(entries, args, shape, backend="numpy", cse=True):
    """Write the source text of a kernel evaluating the flat list ``entries`` of sympy expressions.

    Parameters
    ----------
    entries : list of sympy.Expr
        The output entries in C order.
    args : sequence of sympy.Symbol
        The kernel's parameters, in order.
    shape : tuple of int
        Output shape of one evaluation; ``()`` means a single scalar entry.
    backend : {"numpy", "mpmath"}
        ``"numpy"``: array arguments, entries are written into ``out[..., i, j]`` (or, for a scalar, the
        value is returned). ``"mpmath"``: scalar arguments, the entries are returned as a tuple.
    cse : bool
        Factor common subexpressions out with :func:`sympy.cse` into temporaries ``_t0, _t1, ...``.

    Returns
    -------
    str
        Self-contained module text (its own imports) defining ``kernel``.

    Examples
    --------
    >>> import sympy
    >>> x, y = sympy.symbols("x y")
    >>> print(generate_source([sympy.sin(x) * y + sympy.sin(x)], [x, y], ()))
    import numpy
    <BLANKLINE>
    def kernel(x, y):
        _t0 = numpy.sin(x)
        return _t0*y + _t0
    <BLANKLINE>
    """
    printer = _PRINTERS[backend]()
    names = argument_names(args)
    renamed = {s: sympy.Symbol(n) for s, n in zip(args, names, strict=True) if s.name != n}
    if renamed:
        entries = [e.xreplace(renamed) for e in entries]
    if cse:
        temps, entries = sympy.cse(entries, symbols=sympy.numbered_symbols("_t"), order="none")
    else:
        temps = []
    body = [f"    {t} = {printer.doprint(v)}" for t, v in temps]
    body += _output_lines(printer, entries, shape, backend)
    params = ", ".join(names) if backend == "mpmath" or shape == () else ", ".join(["out", *names])
    imports = [f"import {m}" for m in sorted(printer.module_imports)] or ["import numpy"]
    return "\n".join([*imports, "", f"def {FUNCTION_NAME}({params}):", *body, ""])


def _output_lines(printer, entries, shape, backend):
    code = [printer.doprint(e) for e in entries]
    if backend == "mpmath":
        return [f"    return ({''.join(c + ', ' for c in code)})"]
    if shape == ():
        return [f"    return {code[0]}"]
    # Assigning into a preallocated out[..., i, j] broadcasts constants and avoids stacking a nested list.
    lines = []
    for flat, c in enumerate(code):
        index = ", ".join(str(i) for i in _unravel(flat, shape))
        lines.append(f"    out[..., {index}] = {c}")
    return [*lines, "    return out"]


def _unravel(flat, shape):
    index = []
    for n in reversed(shape):
        flat, i = divmod(flat, n)
        index.append(i)
    return reversed(index)
