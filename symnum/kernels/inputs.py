"""Shaped kernel inputs: each a name and an array of symbols, checked and flattened at the kernel's door.

``compile(exprs, inputs={"P": (3, 4), "u": [u1, u2]})`` makes a kernel called as ``k(P, u)`` (or
``k(P=..., u=...)``) with batch-first arrays of shapes ``batch + (3, 4)`` and ``batch + (2,)``; the
generated code itself still takes one flat argument per symbol (:class:`InputSpec.args`), so the cache
key and the generated text are those of ``compile(exprs, args)`` with the same symbols.
"""

import numpy as np
import sympy

__all__ = ["InputSpec", "input_symbols"]


def input_symbols(name, shape):
    """The symbols :func:`symnum.kernels.compile` makes for an input given as a shape tuple.

    Entry ``(i, j)`` of input ``P`` is the symbol ``P_i_j``. Returned as a :class:`sympy.Symbol` for
    shape ``()``, a column :class:`sympy.Matrix` for ``(n,)``, a :class:`sympy.Matrix` for ``(m, n)``
    and a :class:`sympy.Array` beyond.

    Examples
    --------
    >>> input_symbols("u", (2,)).T
    Matrix([[u_0, u_1]])
    >>> input_symbols("P", (2, 2))
    Matrix([
    [P_0_0, P_0_1],
    [P_1_0, P_1_1]])
    """
    shape = _shape(name, shape)
    if shape == ():
        return sympy.Symbol(name)
    flat = [sympy.Symbol("_".join([name, *map(str, index)])) for index in np.ndindex(*shape)]
    return _symbolic_array(flat, shape)


class InputSpec:
    """The shaped inputs of one kernel, in call order.

    Attributes
    ----------
    names : tuple of str
    shapes : tuple of tuple of int
        The trailing shape of each input (what follows the batch axes).
    symbols : tuple of sympy object
        Each input's symbols as given (or as made by :func:`input_symbols`): what a callable ``exprs``
        receives.
    args : tuple of sympy.Symbol
        All their symbols flattened in C order, input after input: the generated function's parameters.

    Examples
    --------
    >>> x = sympy.Symbol("x")
    >>> spec = InputSpec({"P": (2, 3), "x": x})
    >>> spec.shapes, [s.name for s in spec.args][:2]
    (((2, 3), ()), ['P_0_0', 'P_0_1'])
    """

    def __init__(self, inputs):
        if not isinstance(inputs, dict):
            raise TypeError(f"inputs must be a dict name -> symbols or shape, got {type(inputs).__name__}")
        names, shapes, symbols, args = [], [], [], []
        for name, given in inputs.items():
            if not isinstance(name, str) or not name:
                raise TypeError(f"input names must be non-empty strings, got {name!r}")
            shape, obj, flat = _read_input(name, given)
            names.append(name)
            shapes.append(shape)
            symbols.append(obj)
            args.extend(flat)
        self.names, self.shapes, self.symbols, self.args = (
            tuple(names),
            tuple(shapes),
            tuple(symbols),
            tuple(args),
        )
        self._sizes = tuple(int(np.prod(s, dtype=int)) for s in self.shapes)

    def __repr__(self):
        return ", ".join(f"{n}: {s}" for n, s in zip(self.names, self.shapes, strict=True))

    def arrays(self, values, named):
        """The arrays of one call, in input order, from positional `values` and keyword `named` ones."""
        if not named:
            if len(values) != len(self.names):
                raise TypeError(f"kernel({self!r}) takes {len(self.names)} inputs, {len(values)} given")
            return values
        if len(values) > len(self.names):
            raise TypeError(f"kernel({self!r}) takes {len(self.names)} inputs, {len(values)} given")
        unknown = sorted(set(named) - set(self.names))
        if unknown:
            raise TypeError(f"kernel({self!r}) has no input {', '.join(map(repr, unknown))}")
        given = dict(zip(self.names, values, strict=False))  # fewer positional values than inputs
        twice = sorted(given.keys() & named.keys())
        if twice:
            raise TypeError(f"input {', '.join(map(repr, twice))} given by position and by name")
        given.update(named)
        missing = [n for n in self.names if n not in given]
        if missing:
            raise TypeError(f"kernel({self!r}) is missing input {', '.join(map(repr, missing))}")
        return [given[n] for n in self.names]

    def columns(self, arrays, dtype=None):
        """``(one array per flat argument, batch shape)``: each input checked against its trailing shape,
        then flattened.

        `dtype` (numpy backend) is the common dtype; each input is then one contiguous copy of shape
        ``(size,) + batch``, whose rows the kernel can run block by block (``kernels.CHUNK``), and an
        unbatched input gives numpy scalars (their arithmetic costs a tenth of 0-d arrays': one call on
        one instance stays cheap).
        """
        columns, batches = [], []
        for name, shape, size, value in zip(self.names, self.shapes, self._sizes, arrays, strict=True):
            a = np.asarray(value)
            if a.shape[a.ndim - len(shape) :] != shape or a.ndim < len(shape):
                raise ValueError(
                    f"input {name!r}: expected an array of shape batch + {shape}, got shape {a.shape}"
                )
            batch = a.shape[: a.ndim - len(shape)]
            batches.append(batch)
            flat = a.reshape(batch + (size,))
            if batch:
                flat = flat.transpose((len(batch), *range(len(batch))))  # (size,) + batch
            if dtype is None:  # object arrays (mpmath): 0-d arrays, not bare Python objects
                columns.extend(flat[i, ...] for i in range(size))
                continue
            try:
                columns.extend(np.ascontiguousarray(flat, dtype=dtype))
            except (TypeError, ValueError):
                raise TypeError(f"input {name!r}: expected numbers, got {a.dtype} entries") from None
        return columns, self._batch(batches)

    def _batch(self, batches):
        if all(b == batches[0] for b in batches[1:]):
            return batches[0] if batches else ()
        try:
            return np.broadcast_shapes(*batches)
        except ValueError:
            given = ", ".join(f"{n}: {b}" for n, b in zip(self.names, batches, strict=True))
            raise ValueError(f"the inputs' batch shapes do not broadcast ({given})") from None


def _read_input(name, given):
    """(trailing shape, symbols object, flat symbols) of one input of the ``inputs`` dict."""
    if isinstance(given, tuple) and all(isinstance(n, (int, np.integer)) for n in given):
        obj = input_symbols(name, given)
        return _read_input(name, obj)[0], obj, _flat(obj)
    if isinstance(given, sympy.Symbol):
        return (), given, (given,)
    if isinstance(given, sympy.MatrixBase):
        # sympy has no 1-D matrix: a column (sympy.Matrix([a, b, c])) is read as a vector of shape (n,).
        shape = (given.rows,) if given.cols == 1 else given.shape
        return shape, given, _symbols(name, list(given))
    if isinstance(given, sympy.NDimArray):
        return tuple(given.shape), given, _symbols(name, _flat(given))
    if isinstance(given, (list, tuple, np.ndarray)):
        array = np.asarray(given, dtype=object)
        flat = _symbols(name, list(array.reshape(-1)))
        return array.shape, _symbolic_array(flat, array.shape), flat
    raise TypeError(
        f"input {name!r}: expected a sympy Symbol, Matrix or Array of symbols, a list of symbols or a shape "
        f"tuple, got {type(given).__name__}: {given!r:.60}"
    )


def _shape(name, shape):
    if not all(isinstance(n, (int, np.integer)) and n > 0 for n in shape):
        raise ValueError(f"input {name!r}: a shape is a tuple of positive ints, got {shape!r}")
    return tuple(int(n) for n in shape)


def _symbolic_array(flat, shape):
    if shape == ():
        return flat[0]
    if len(shape) == 1:
        return sympy.Matrix(flat)
    if len(shape) == 2:
        return sympy.Matrix(*shape, flat)
    return sympy.Array(flat, shape)


def _flat(obj):
    if isinstance(obj, sympy.Symbol):
        return (obj,)
    if isinstance(obj, sympy.NDimArray):
        return tuple(sympy.flatten(obj.tolist())) if obj.rank() else (obj[()],)
    return tuple(obj)


def _symbols(name, flat):
    for s in flat:
        if not isinstance(s, sympy.Symbol):
            raise TypeError(
                f"input {name!r}: entries must be sympy Symbols, got {type(s).__name__}: {s!r:.60}"
            )
    return tuple(flat)
