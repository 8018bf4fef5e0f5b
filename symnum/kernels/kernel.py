"""`compile` and `Kernel`: symbolic once (codegen + cache), numeric many times (broadcast batched calls)."""

import builtins
import linecache

import mpmath
import numpy as np
import sympy
from sympy.printing.codeprinter import PrintMethodNotImplementedError

from symnum.numbers import FLOAT, MPMATH, Float, MPMath

from . import cache as _cache
from .codegen import FUNCTION_NAME, generate_source
from .inputs import InputSpec

BACKENDS = ("numpy", "mpmath")
DEFAULT_DPS = 50
#: Batch elements per block in a large call (see Kernel._call_chunked); a power of two near the L2 size.
CHUNK = 2**15


class Kernel:
    """A compiled, batched evaluator of sympy expressions; build it with :func:`compile`.

    Calling it with one numeric argument per symbol of ``args`` returns one array of shape
    ``batch + shape``, where ``batch`` is the broadcast shape of the arguments. A kernel compiled with
    ``inputs`` is called instead with one batch-first array per input (by position or by name), of shape
    ``batch_i + inputs.shapes[i]``; ``batch`` is then the broadcast shape of the ``batch_i``.

    Attributes
    ----------
    exprs : sympy.Expr, tuple of sympy.Expr or sympy.ImmutableMatrix
        What the kernel evaluates.
    args : tuple of sympy.Symbol
        Its flat parameters, in call order (the generated function's).
    inputs : symnum.kernels.inputs.InputSpec or None
        The shaped inputs it is called with, when compiled with ``inputs``.
    shape : tuple of int
        Shape of one evaluation: ``()``, ``(n,)`` or ``(m, k)``.
    backend : {"numpy", "mpmath"}
    context : symnum.numbers.NumberContext
        Its numbers: ``FLOAT`` (numpy) or an :class:`~symnum.numbers.MPMath` (its precision and conversion).
    source : str
        The generated Python source text (what the disk cache stores).
    key : str
        sha256 content hash of generator version, backend, CSE flag, exprs and args.
    is_complex : bool
        True when the expressions themselves are complex (contain ``I``): numpy output is then complex128.
    dps : int or None
        Decimal digits of the mpmath backend, the context's (None for numpy).

    Examples
    --------
    >>> import numpy as np, sympy
    >>> x, y = sympy.symbols("x y")
    >>> k = compile([x * y, 2], [x, y])
    >>> k(np.array([1.0, 2.0, 3.0]), 10)
    array([[10.,  2.],
           [20.,  2.],
           [30.,  2.]])
    """

    def __init__(self, exprs, args, shape, context, source, key, is_complex):
        self.exprs, self.args, self.shape, self.context = exprs, tuple(args), tuple(shape), context
        self.backend = _backend(context)
        self.source, self.key, self.is_complex = source, key, is_complex
        self.inputs = None
        self._fn = _load_function(source, key)
        self._size = int(np.prod(self.shape, dtype=int))

    @property
    def dps(self):
        return self.context.dps if self.backend == "mpmath" else None

    def __repr__(self):
        names = ", ".join(s.name for s in self.args) if self.inputs is None else repr(self.inputs)
        return f"Kernel(({names}) -> shape {self.shape}, backend={self.backend!r}, key={self.key[:12]}...)"

    def __call__(self, *values, **named):
        """Evaluate on numeric arguments (or shaped inputs) broadcast over their leading batch axes."""
        if self.inputs is not None:
            arrays = self.inputs.arrays(values, named)
            if self.backend == "mpmath":
                return self._call_mpmath(self.inputs.columns(arrays)[0])
            complex_in = self.is_complex or any(np.iscomplexobj(a) for a in arrays)
            dtype = np.dtype(np.complex128 if complex_in else np.float64)
            return self._run_numpy(*self.inputs.columns(arrays, dtype), dtype)
        if named:
            raise TypeError(f"kernel arguments are positional; {', '.join(named)} given by name")
        if len(values) != len(self.args):
            names = ", ".join(s.name for s in self.args)
            raise TypeError(f"kernel({names}) takes {len(self.args)} arguments, {len(values)} given")
        if self.backend == "mpmath":
            return self._call_mpmath([np.asarray(v) for v in values])
        return self._call_numpy([np.asarray(v) for v in values])

    def _call_numpy(self, arrays):
        complex_in = self.is_complex or any(a.dtype.kind == "c" for a in arrays)
        dtype = np.dtype(np.complex128 if complex_in else np.float64)
        arrays = [a if a.dtype == dtype else a.astype(dtype) for a in arrays]
        batch = self._batch_shape(arrays)
        # A 0-d argument as a numpy scalar: the same arithmetic, at a tenth of a 0-d array's cost per op.
        return self._run_numpy([a[()] if a.ndim == 0 else a for a in arrays], batch, dtype)

    def _run_numpy(self, arrays, batch, dtype):
        """The generated code on `arrays` of one `dtype` whose shapes broadcast to `batch`."""
        if _chunkable(arrays, batch):
            return self._call_chunked(arrays, batch, dtype)
        if self.shape == ():
            value = self._fn(*arrays)
            # A fresh ufunc result already has the right shape: return it instead of copying it. An input
            # (kernel `x`) or a view of one (`re(x)`) must be copied, and constants must be broadcast.
            if type(value) is np.ndarray and value.base is None and value.shape == batch:
                if value.dtype == dtype and all(value is not a for a in arrays):
                    return value
            out = np.empty(batch, dtype)
            out[...] = value
            return out
        return self._fn(np.empty(batch + self.shape, dtype), *arrays)

    def _call_chunked(self, arrays, batch, dtype):
        # Same straight-line code, run on blocks of CHUNK elements: the temporaries then stay in cache and
        # are reused by numpy's allocator instead of being fresh page-faulted memory (about 1.5x faster).
        n = int(np.prod(batch))
        flat = [a.reshape(-1) if a.ndim else a for a in arrays]
        out = np.empty((n,) + self.shape, dtype)
        for start in range(0, n, CHUNK):
            block = slice(start, start + CHUNK)
            pieces = [a[block] if a.ndim else a for a in flat]
            if self.shape == ():
                out[block] = self._fn(*pieces)
            else:
                self._fn(out[block], *pieces)
        return out.reshape(batch + self.shape)

    def _call_mpmath(self, arrays):
        batch = self._batch_shape(arrays)
        columns = [np.broadcast_to(a, batch).ravel() for a in arrays]
        out = np.empty(batch + self.shape, dtype=object)
        rows = out.reshape(int(np.prod(batch, dtype=int)), self._size)
        # the context's precision, set once for the call; MPMATH converts at the precision in force
        with mpmath.workdps(self.dps):
            for i in range(rows.shape[0]):
                entries = self._fn(*(_to_mpmath(c[i]) for c in columns))
                for j, v in enumerate(entries):
                    rows[i, j] = v if isinstance(v, (mpmath.mpf, mpmath.mpc)) else MPMATH.convert(v)
        return out

    def _batch_shape(self, arrays):
        try:
            return np.broadcast_shapes(*(a.shape for a in arrays))
        except ValueError:
            shapes = ", ".join(f"{s.name}: {a.shape}" for s, a in zip(self.args, arrays, strict=True))
            raise ValueError(f"argument shapes do not broadcast ({shapes})") from None

    def _with(self, context, inputs):
        """This kernel in `context` (of its backend) and called with shaped `inputs` (the cached one is left
        as it is)."""
        if context == self.context and inputs is self.inputs:
            return self
        clone = object.__new__(Kernel)
        clone.__dict__.update(self.__dict__, context=context, inputs=inputs)
        return clone


def _chunkable(arrays, batch):
    """True for a large batch whose arguments are full-size C-contiguous arrays or 0-d (no copies needed)."""
    if len(batch) == 0 or np.prod(batch) < 2 * CHUNK:
        return False
    return all(a.ndim == 0 or (a.shape == batch and a.flags.c_contiguous) for a in arrays)


def _to_mpmath(value):
    return MPMATH.convert(value.item() if isinstance(value, np.generic) else value)


def _backend(context):
    """The backend name of a kernel's number context: the one place they are mapped."""
    if isinstance(context, MPMath):
        return "mpmath"
    if isinstance(context, Float):
        return "numpy"
    raise ValueError(f"context must be FLOAT or an MPMath context, got {context!r}")


def _context(backend, dps, context):
    """The number context of :func:`compile`'s `backend`, `dps` and `context` arguments (checked)."""
    if context is not None:
        if backend is not None and backend != _backend(context):
            raise ValueError(f"backend={backend!r} contradicts context={context!r}")
        if dps is not None:
            raise ValueError(f"dps with context={context!r}: give the digits in the context, MPMath(dps=...)")
        return context
    backend = "numpy" if backend is None else backend
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if backend == "numpy":
        if dps is not None:
            raise ValueError("dps applies to backend='mpmath' only")
        return FLOAT
    return MPMath(dps=DEFAULT_DPS if dps is None else int(dps))


def _load_function(source, key):
    filename = f"<symnum.kernels {key[:12]}>"
    # Register the text so tracebacks through a kernel show its generated lines.
    linecache.cache[filename] = (len(source), None, source.splitlines(True), filename)
    code = builtins.compile(source, filename, "exec")
    namespace = {}
    exec(code, namespace)  # safe: text we generated, or a disk-cache file whose key and sha256 were checked
    return namespace[FUNCTION_NAME]


def compile(
    exprs,
    args=None,
    *,
    inputs=None,
    backend=None,
    context=None,
    cse=True,
    dps=None,
    cache=True,
    disk_cache=None,
):
    """Turn sympy expressions into a batched numeric :class:`Kernel`: symbolic once, numeric many times.

    Parameters
    ----------
    exprs : sympy.Expr, list or tuple of sympy.Expr, sympy.Matrix, or callable
        What to evaluate; one call returns ``batch``, ``batch + (n,)`` or ``batch + (m, k)`` values.
        Python ints and floats are accepted as constant entries. With ``inputs``, a callable is called
        once with each input's symbols (in order) and returns the expressions.
    args : sympy.Symbol or sequence of sympy.Symbol
        The kernel's flat parameters, in call order; every free symbol of ``exprs`` must be one of them.
    inputs : dict, optional
        Instead of ``args``, shaped inputs: ``name -> symbols`` (a sympy Symbol, a Matrix — a column
        ``n×1`` is a vector of shape ``(n,)`` — an Array, or a (nested) list of symbols) or ``name ->
        shape tuple`` (symbols then made by :func:`symnum.kernels.input_symbols`: ``P_i_j``). The kernel
        is called with one batch-first array per input, checked against its trailing shape.
    backend : {"numpy", "mpmath"}, optional
        ``"numpy"`` (default): straight-line vectorised numpy code, float64 (complex128 when an input or the
        expression is complex). ``"mpmath"``: an object array of mpmath numbers at ``dps`` digits.
    context : symnum.numbers.NumberContext, optional
        Instead of `backend` and `dps`, the numbers as a context: ``FLOAT`` (numpy) or an ``MPMath``
        (``MPMath(dps=30)``; ``MPMATH`` follows ``mpmath.mp.dps`` at each call). Inputs are converted and
        the precision set by it.
    cse : bool
        Eliminate common subexpressions (:func:`sympy.cse`) before printing.
    dps : int, optional
        Decimal digits of the mpmath backend (default 50), set locally with :func:`mpmath.workdps`.
    cache : bool
        Look the kernel up in, and store it into, the content-addressed cache.
    disk_cache : bool or path-like, optional
        Also keep the generated source text on disk: ``True`` under :func:`cache_dir`, a path under that
        path; ``None`` (default) turns it on when ``$SYMNUM_DISK_CACHE=1``.

    Returns
    -------
    Kernel

    Raises
    ------
    TypeError
        If ``exprs`` or ``args`` are not sympy objects (strings are never parsed), or both or neither of
        ``args`` and ``inputs`` are given.
    ValueError
        If ``exprs`` has free symbols missing from ``args``, ``args`` repeats a symbol, an entry contains
        ``zoo`` (sympy's complex infinity, e.g. from ``1/0``), or an option is bad.

    Examples
    --------
    >>> import numpy as np, sympy
    >>> x, y = sympy.symbols("x y")
    >>> k = compile(sympy.sin(x) ** 2 + sympy.cos(x) ** 2 * y, [x, y])
    >>> k(np.zeros((2, 1)), np.arange(3.0)).shape
    (2, 3)
    >>> compile(sympy.Matrix([[x, 0], [0, x]]), x)(np.arange(2.0))
    array([[[0., 0.],
            [0., 0.]],
    <BLANKLINE>
           [[1., 0.],
            [0., 1.]]])
    >>> import mpmath
    >>> value = compile(sympy.pi * x, [x], backend="mpmath", dps=30)(1)
    >>> value.shape, mpmath.nstr(value[()], 30)
    ((), '3.14159265358979323846264338328')
    >>> from symnum.numbers import MPMath
    >>> compile(sympy.pi * x, [x], context=MPMath(dps=30))(1)[()] == value[()]
    True

    Shaped, batch-first inputs: ``P`` a camera (3, 4), ``a`` a homogeneous point (4,).

    >>> project = compile(lambda P, a: list(P * a), inputs={"P": (3, 4), "a": (4,)})
    >>> cameras = np.random.default_rng(1).standard_normal((5, 3, 4))
    >>> bool(np.allclose(project(cameras, [1.0, 2, 3, 1]), cameras @ [1.0, 2, 3, 1]))
    True
    >>> project(cameras, [1.0, 2, 3])
    Traceback (most recent call last):
    ...
    ValueError: input 'a': expected an array of shape batch + (4,), got shape (3,)
    """
    context = _context(backend, dps, context)
    backend = _backend(context)
    if (args is None) == (inputs is None):
        raise TypeError("compile takes either args (flat symbols) or inputs (shaped), exactly one of them")
    if inputs is not None:
        inputs = InputSpec(inputs)
        args = inputs.args
        if callable(exprs) and not isinstance(exprs, sympy.Basic):
            exprs = exprs(*inputs.symbols)
    exprs, entries, shape = _normalize_exprs(exprs)
    args = _normalize_args(args)
    _check_free_symbols(entries, args)
    _check_finite_constants(entries)
    key = _cache.cache_key(backend, cse, sympy.srepr(exprs), sympy.srepr(args))
    if cache and (kernel := _cache.memory_get(key)) is not None:
        return kernel._with(context, inputs)
    directory = _cache.disk_directory(disk_cache) if cache else None
    source = _cache.read_source(directory, key) if directory is not None else None
    if source is None:
        source = _generate(entries, args, shape, backend, cse)
        if directory is not None:
            _cache.write_source(directory, key, source)
    is_complex = any(e.has(sympy.I) for e in entries)
    kernel = Kernel(exprs, args, shape, context, source, key, is_complex)
    if cache:
        _cache.memory_put(key, kernel)
    return kernel._with(context, inputs)


def _generate(entries, args, shape, backend, cse):
    try:
        return generate_source(entries, args, shape, backend, cse)
    except PrintMethodNotImplementedError as err:
        raise ValueError(f"cannot generate {backend} code for these expressions: {err}") from None


def _normalize_exprs(exprs):
    """(hashable canonical form, flat C-order entries, shape) of the ``exprs`` given to :func:`compile`."""
    if isinstance(exprs, sympy.MatrixBase):
        matrix = sympy.ImmutableMatrix(exprs)
        return matrix, [_entry(e) for e in matrix], matrix.shape
    if isinstance(exprs, (list, tuple)):
        entries = tuple(_entry(e) for e in exprs)
        return entries, list(entries), (len(entries),)
    entry = _entry(exprs)
    return entry, [entry], ()


def _entry(value):
    if isinstance(value, sympy.Expr):
        return value
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return sympy.Integer(value) if isinstance(value, int) else sympy.Float(value)
    raise TypeError(
        f"expected sympy expressions (a sympy Expr, a list/tuple of them or a sympy Matrix), "
        f"got {type(value).__name__}: {value!r:.60}"
    )


def _normalize_args(args):
    args = (args,) if isinstance(args, sympy.Basic) else tuple(args)
    for a in args:
        if not isinstance(a, sympy.Symbol):
            raise TypeError(f"args must be sympy Symbols, got {type(a).__name__}: {a!r:.60}")
    if len(set(args)) != len(args):
        raise ValueError(f"args repeat a symbol: {', '.join(s.name for s in args)}")
    return args


def _check_finite_constants(entries):
    """sympy folds 1/0 into ``zoo`` (complex infinity): it has no float value (numpy's 1/0 is inf, 0/0
    nan) and sympy's printers fail on it with a KeyError (found by tests/property/test_kernels.py)."""
    for i, e in enumerate(entries):
        if e.has(sympy.zoo):
            raise ValueError(
                f"expression {i} contains zoo (complex infinity, what sympy makes of a division by 0): "
                f"{e!s:.60}; it has no float value, write the limit or use sympy.oo / sympy.nan"
            )


def _check_free_symbols(entries, args):
    free = set().union(*(e.free_symbols for e in entries)) - set(args)
    if free:
        missing = ", ".join(sorted(s.name for s in free))
        given = ", ".join(s.name for s in args) or "none"
        raise ValueError(f"expressions have free symbols not in args: {missing} (args: {given})")
