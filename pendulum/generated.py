"""The generated numerical code of the ``n``-bar model: shipped, cached on disk, or generated now.

:func:`pendulum.symbolic.codegen.model_module` writes the code (SymPy) as a
module ``chain<n>.py`` of plain ``def`` s; this module finds a current one
without SymPy when it can and imports it:

1. the module shipped in :mod:`pendulum._generated` (``n = 1 .. 5``);
2. else ``chain<n>-<key>.py`` in :func:`cache_dir`;
3. else it generates the module (SymPy, seconds), writes it to the cache
   directory (atomically) and imports it from there.

A module is imported only when the ``KEY = "..."`` line in its text is the
current :func:`key`; nothing else in the cache directory is ever executed, and
no code is run from a string. An unwritable cache directory only costs speed.
"""
from __future__ import annotations

import ast
import builtins
import functools
import hashlib
import importlib
import importlib.machinery
import importlib.util
import os
import re
import types
from pathlib import Path

import numpy as np

from pendulum.checks import check_integer

#: Generated modules shipped with the package (``python -m pendulum.regenerate``
#: rewrites them), so that a fresh install does not need SymPy to start.
SHIPPED = Path(__file__).parent / "_generated"
SHIPPED_NS = (1, 2, 3, 4, 5)

#: What the generated code is made from (below ``_ROOT``). The key hashes these modules' code.
_ROOT = Path(__file__).parent
_DERIVATION = ("symbolic/mechanism.py", "symbolic/method.py", "symbolic/algebra.py", "symbolic/description.py",
               "symbolic/gibbs_appell.py", "symbolic/codegen.py")

#: The layout of a generated module (the constants this loader reads); part of the key.
_FORMAT = 2

#: The most bars a model may have. The derivation's cost grows steeply with n
#: (:data:`DERIVATION_SECONDS`): 10 bars take a minute or two of SymPy on first
#: use, and the generated code grows as about n^4 terms; past that a first call
#: would keep a kernel busy for minutes with no use for teaching.
MAX_BARS = 10

#: Seconds the first derivation and code generation of an ``n``-bar model takes
#: (measured for n = 6..9 on the course's shared 2-core machine under load, 10 extrapolated),
#: announced before a derivation starts.
DERIVATION_SECONDS = {6: 17.0, 7: 30.0, 8: 50.0, 9: 55.0, 10: 90.0}

#: The globals of the NumPy functions: the names in ``pendulum.symbolic.codegen.GLOBALS``.
_NUMPY_GLOBALS = {"__builtins__": builtins, "cos": np.cos, "sin": np.sin, "tan": np.tan}


def check_bars(n, name="n (number of bars)"):
    """``int(n)`` for a number of bars, ``1 <= n <= MAX_BARS``, or an error naming ``name``."""
    n = check_integer(name, n, low=1)
    if n > MAX_BARS:
        raise ValueError(f"{name} must be at most MAX_BARS = {MAX_BARS}, got {n}: the symbolic derivation "
                         f"grows steeply with n ({MAX_BARS} bars take about "
                         f"{DERIVATION_SECONDS[MAX_BARS]:.0f} s on first use)")
    return n


def cache_dir():
    """Where generated modules are kept: ``$PENDULUM_CACHE`` or ``~/.cache/pendulum``."""
    return Path(os.environ.get("PENDULUM_CACHE", Path.home() / ".cache" / "pendulum"))


# -- the key ---------------------------------------------------------------
# The key is a hash of what the generated code depends on: the derivation's code
# (its syntax tree with docstrings removed), n and _FORMAT. Comments, docstrings,
# blank lines and line ends (a CRLF checkout) leave it unchanged, so they do not
# make the shipped modules stale; any change to the code does. Hashing the
# generated expressions instead would need SymPy to compute the key, which the
# loader must check without. The tree is serialised by _canonical, not ast.dump,
# whose output changes between Python versions (3.13 omits empty fields, 3.12
# added type_params): the shipped key must hold on every supported Python. The
# SymPy version is left out on purpose: code that one version generated is
# correct whichever version runs it.
#
# Parsing the derivation takes about 10 ms, ten times a start from shipped code;
# so each module also records EXACT_KEY, the same hash over the files' bytes.
# When that still matches (the usual case) the module is current without parsing.

def _canonical(node):
    """A text of ``node`` that is the same on every Python version that parses it alike."""
    if isinstance(node, list):
        return "[" + ",".join(_canonical(x) for x in node) + "]"
    if not isinstance(node, ast.AST):
        return repr(node)
    fields = ",".join(f"{name}={_canonical(value)}" for name, value in ast.iter_fields(node)
                      if value is not None and value != [])
    return f"{type(node).__name__}({fields})"


@functools.lru_cache(maxsize=16)
def _code_of(source):
    """``source`` (bytes) parsed, without docstrings and other bare strings (they do nothing)."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(body, list):
            node.body = [s for s in body if not (isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant)
                                                 and isinstance(s.value.value, str))]
    return _canonical(tree)


def _hash(n, parts):
    h = hashlib.sha256(f"format={_FORMAT}\0n={n}\0".encode())
    for name, part in zip(_DERIVATION, parts):
        h.update(f"\0{name}\0".encode())
        h.update(part)
    return h.hexdigest()[:20]


def _derivation_bytes():
    return [(_ROOT / name).read_bytes() for name in _DERIVATION]


def key(n):
    """The key of the ``n``-bar model's generated code: a hash of the derivation's code and ``n``."""
    return _hash(n, [_code_of(b).encode() for b in _derivation_bytes()])


def exact_key(n):
    """Like :func:`key`, over the derivation files' exact bytes: cheap, but a comment changes it."""
    return _hash(n, _derivation_bytes())


def _constant(text, name):
    m = re.search(rf'^{name} = "([0-9a-f]+)"$', text, re.MULTILINE)
    return m and m.group(1)


def _is_current(text, n):
    """Whether module ``text`` holds the current code for ``n``: its EXACT_KEY or else its KEY matches."""
    if _constant(text, "EXACT_KEY") == exact_key(n):
        return True
    return _constant(text, "KEY") == key(n)


# -- loading -----------------------------------------------------------------
class _CheckedLoader(importlib.machinery.SourceFileLoader):
    """Imports the bytes that were checked, not whatever is at ``path`` by then; no bytecode cache."""

    def __init__(self, name, path, data):
        super().__init__(name, str(path))
        self._data = data

    def get_data(self, path):
        return self._data

    def path_stats(self, path):
        raise OSError("no bytecode cache for a checked module")


def _import_file(path, n):
    """The module at ``path`` if its text is current code for ``n``, else ``None``."""
    try:
        data = Path(path).read_bytes()
        text = data.decode("utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    if not _is_current(text, n):
        return None
    name = f"pendulum._generated.cached_chain{n}"
    loader = _CheckedLoader(name, path, data)
    module = importlib.util.module_from_spec(importlib.util.spec_from_file_location(name, path, loader=loader))
    loader.exec_module(module)
    return module


def _shipped(n):
    """The shipped module for ``n`` if there is one and it is current, else ``None``."""
    path = SHIPPED / f"chain{n}.py"
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    if not _is_current(text, n):
        return None
    if SHIPPED == Path(__file__).parent / "_generated":
        module = importlib.import_module(f"pendulum._generated.chain{n}")  # with its bytecode cache
        if getattr(module, "KEY", None) == _constant(text, "KEY"):  # not an older one imported before
            return module
    return _import_file(path, n)


def _write(path, text):
    """Write ``text`` to ``path`` atomically (a reader sees all of it or nothing)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        tmp.write_text(text, encoding="utf-8", newline="\n")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def module_text(n):
    """Generate the text of the module ``chain<n>.py`` now (SymPy; seconds)."""
    from pendulum.symbolic.codegen import model_module

    return model_module(n, {"KEY": key(n), "EXACT_KEY": exact_key(n)})


def write_shipped(ns=SHIPPED_NS, directory=None):
    """Regenerate the modules shipped in ``pendulum/_generated`` (or write them to ``directory``).

    Run ``python -m pendulum.regenerate`` after changing the derivation's
    code; ``tests/test_generated.py`` fails while the shipped modules are stale.
    Returns the paths written.
    """
    directory = Path(SHIPPED if directory is None else directory)
    paths = []
    for n in ns:
        path = directory / f"chain{n}.py"
        _write(path, module_text(n))
        paths.append(path)
    return paths


class _Progress:
    """A progress bar on stderr while a long derivation runs: the seconds gone against the expected.

    Redrawn every two seconds from a daemon thread (the derivation is one SymPy
    call that reports nothing), so a wait of a minute reads as work, not a hang.
    """

    def __init__(self, n, expected, stream=None):
        import sys

        self.n, self.expected, self.stream = n, expected, sys.stderr if stream is None else stream

    def _draw(self, elapsed, end="\r"):
        done = min(1.0, elapsed / self.expected)
        bar = "#" * int(20 * done) + "-" * (20 - int(20 * done))
        print(f"pendulum: deriving the {self.n}-bar model [{bar}] {elapsed:4.0f} s of about "
              f"{self.expected:.0f} s", end=end, file=self.stream, flush=True)

    def __enter__(self):
        import threading
        import time

        self._start, self._stop = time.perf_counter(), threading.Event()
        print(f"pendulum: the {self.n}-bar model is derived with SymPy on first use, about {self.expected:.0f} s "
              f"(then cached in {cache_dir()})", file=self.stream, flush=True)

        def run():
            while not self._stop.wait(2.0):
                self._draw(time.perf_counter() - self._start)

        self._thread = threading.Thread(target=run, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc):
        import time

        self._stop.set()
        self._thread.join()
        self._draw(time.perf_counter() - self._start, end="\n")
        return False


def _generate(n, use_cache):
    """Generate the module for ``n``, write it (cache directory, else a temporary one) and import it."""
    import contextlib

    expected = DERIVATION_SECONDS.get(n)
    with _Progress(n, expected) if expected is not None else contextlib.nullcontext():
        text = module_text(n)
    return _write_and_import(n, text, use_cache)


def _write_and_import(n, text, use_cache):
    """Write generated ``text`` to the cache directory (else a temporary one) and import it from there."""
    import tempfile

    path = cache_dir() / f"chain{n}-{key(n)}.py" if use_cache else None
    if path is not None:
        try:
            _write(path, text)
        except OSError:
            path = None
    tmp = None
    if path is None:
        tmp = tempfile.TemporaryDirectory(prefix="pendulum-")  # kept while the code is: tracebacks show its lines
        path = Path(tmp.name) / f"chain{n}.py"
        _write(path, text)
    module = _import_file(path, n)
    if module is None:
        raise RuntimeError(f"generated {path} but could not read it back as current code")
    return module, tmp


def _numpy_functions(functions):
    """The same functions with NumPy's ``sin``, ``cos`` as their globals: they work on arrays."""
    return {name: types.FunctionType(f.__code__, _NUMPY_GLOBALS, f.__name__, f.__defaults__)
            for name, f in functions.items()}


class GeneratedCode:
    """The generated functions of the ``n``-bar model.

    Attributes
    ----------
    n : int
    math : mapping
        Function name -> function on Python floats (fastest for one state).
    numpy : mapping
        Function name -> the same function on NumPy arrays (a batch of states).
    names : tuple of str
        The function names (``accelerations``, ``mass_matrix``, ``forcing``,
        ``energy``, ``power``, ``positions``, ``jacobians``).
    point_names : tuple of str
        The points ``positions`` returns, in order.
    key : str
        The key the code was checked against (:func:`key`).
    path : pathlib.Path
        The module file the code came from.
    """

    def __init__(self, n, module, tmp=None):
        self.n = n
        self.names = tuple(module.NAMES)
        self.point_names = tuple(module.POINTS)
        self.key = module.KEY
        self.path = Path(module.__file__)
        self.math = {name: getattr(module, name) for name in self.names}
        self.numpy = _numpy_functions(self.math)
        self._tmp = tmp

    def __repr__(self):
        return f"<GeneratedCode n={self.n} key={self.key} from {self.path}>"


def load(n, use_cache=True):
    """The generated code of the ``n``-bar model: shipped, else cached on disk, else generated (SymPy).

    With ``use_cache=False`` the code is generated now and neither the shipped
    modules nor the cache directory are read or written.

    Returns
    -------
    GeneratedCode
    """
    n = check_bars(n)
    module = tmp = None
    if use_cache:
        module = _shipped(n) if n in SHIPPED_NS else None
        if module is None:
            module = _import_file(cache_dir() / f"chain{n}-{key(n)}.py", n)
    if module is None:
        module, tmp = _generate(n, use_cache)
    return GeneratedCode(n, module, tmp)
