"""The package's layers import only downward (CONTRIBUTING): read from the sources' import statements.

checks, parameters, symbolic (a leaf), generated, model, simulation, analysis (no matplotlib, viz or
course), viz, course (which nothing imports). Every ``import`` is found by the syntax tree, so one
inside a function counts as much as one at the top.
"""
import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1] / "pendulum"
# The rank of each layer; a module may import only layers of lower or equal rank.
RANKS = {"checks": 0, "lqr_design": 1, "parameters": 1, "symbolic": 2, "generated": 3, "regenerate": 3, "_generated": 3, "iosystem": 5, "multibody": 5,
         "model": 4, "simulation": 5, "analysis": 6, "lab": 6, "viz": 7, "course": 8}


def _layer(dotted):
    parts = dotted.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "pendulum" else ("pendulum" if dotted == "pendulum" else None)


def _imports(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module


MODULES = sorted(p for p in ROOT.rglob("*.py") if "_generated" not in p.parts and p.name != "__init__.py"
                 or p.parent != ROOT and p.name == "__init__.py")


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(ROOT)))
def test_imports_run_downward(path):
    own = path.relative_to(ROOT).parts[0].removesuffix(".py")
    rank = RANKS[own]
    for name in _imports(path):
        layer = _layer(name)
        if layer == "pendulum":  # the package itself: its __init__ imports model and simulation
            assert rank >= RANKS["simulation"], f"{path.name} imports pendulum (above it)"
        elif layer is not None:
            assert RANKS[layer] <= rank, f"{path.relative_to(ROOT)} imports {name}, a layer above it"
            assert layer != "course" or own == "course", f"{path.relative_to(ROOT)} imports the course tooling"
        if own == "symbolic":  # a leaf: nothing of the package outside it, not even checks
            assert layer in (None, "symbolic"), f"{path.relative_to(ROOT)} imports {name}"
        if own == "analysis":
            assert not name.startswith("matplotlib"), f"{path.name} imports {name}"


# -- no private names across modules ------------------------------------------------------------------
# A name with one leading underscore belongs to the module that defines it. Another module of the package
# may neither import it (``from pendulum.x import _name``) nor reach it as an attribute (``module._name``,
# ``obj._name``) unless it defines that name itself: an attribute is counted as the package's private name
# of another module when some other module defines it (a module-level ``def``/``class``/assignment, a
# method, or ``self._name = ...``). Third-party privates (SymPy's, matplotlib's) are outside this rule.

def _private(name):
    return name.startswith("_") and not name.startswith("__")


def _module_name(path):
    return ".".join(("pendulum",) + path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")


def _defined(tree):
    """The private names a module defines: at module level, in its classes, and as attributes (``self._name =``,
    ``object.__setattr__(self, "_name", ...)``); not its functions' local variables and arguments."""
    out = set()
    scopes = [tree] + [n for n in ast.walk(tree) if isinstance(n, ast.ClassDef)]
    for scope in scopes:
        for node in scope.body:
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                out.add(node.name)
            elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                out |= {n.id for t in targets for n in ast.walk(t) if isinstance(n, ast.Name)}
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            out.add(node.attr)
        elif isinstance(node, ast.Constant) and isinstance(node.value, str) and node.value.isidentifier():
            out.add(node.value)  # object.__setattr__(self, "_name", ...) in a frozen dataclass, __slots__
    return {name for name in out if _private(name)}


def _foreign(tree):
    """Names bound to modules or objects from outside the package (``sm``, ``me``, ``np``): their privates are
    their library's business, not this rule's."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {(a.asname or a.name).split(".")[0] for a in node.names if not a.name.startswith("pendulum")}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and not (node.module or "").startswith("pendulum"):
            out |= {a.asname or a.name for a in node.names}
    return out


def _root(node):
    while isinstance(node, (ast.Attribute, ast.Call, ast.Subscript)):
        node = node.func if isinstance(node, ast.Call) else node.value
    return node.id if isinstance(node, ast.Name) else None


def private_names_used_across_modules(trees=None):
    """``[(module, line, what)]``: every use of another module's private name among ``trees`` (``{path: syntax
    tree}``, default the package's modules but the generated code)."""
    if trees is None:
        trees = {p: ast.parse(p.read_text(encoding="utf-8")) for p in ROOT.rglob("*.py") if "_generated" not in p.parts}
    defined = {p: _defined(tree) for p, tree in trees.items()}
    found = []
    for path, tree in trees.items():
        mine, foreign = defined[path], _foreign(tree)
        others = set().union(*(names for p, names in defined.items() if p != path))
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                module = node.module or ""
                if node.level:  # relative: resolved against this module's package
                    base = _module_name(path).split(".")
                    base = base[:len(base) - node.level + (path.name == "__init__.py")]
                    module = ".".join(base + ([module] if module else []))
                if module.startswith("pendulum"):
                    found += [(path, node.lineno, f"imports {a.name} from {module}")
                              for a in node.names if _private(a.name)]
            elif isinstance(node, ast.Attribute) and _private(node.attr) and node.attr not in mine \
                    and node.attr in others and _root(node.value) not in foreign:
                found.append((path, node.lineno, f"uses {ast.unparse(node)}"))
    return sorted((str(p.relative_to(ROOT)), line, what) for p, line, what in found)


def test_no_module_uses_another_modules_private_names():
    found = private_names_used_across_modules()
    assert not found, "private names used across modules (make them public, or move the code):\n" + \
        "\n".join(f"  {p}:{line}: {what}" for p, line, what in found)


def test_the_private_name_rule_sees_what_it_must():
    # The rule itself on a made-up pair of modules: an import, a module's and an object's private attribute are
    # caught; a module's own privates, a library's (np._x) and dunders are not.
    a = ast.parse("_hidden = 1\nclass C:\n    def __init__(self):\n        self._state = 0\n")
    b = ast.parse("import numpy as np\nfrom pendulum.a import _hidden\nfrom .a import _hidden as h\n"
                  "import pendulum.a as a\n_mine = 2\n"
                  "def f(c):\n    return c._state + a._hidden + c._mine + np._hidden + c.__class__\n")
    found = private_names_used_across_modules({ROOT / "a.py": a, ROOT / "b.py": b})
    assert [(p, line) for p, line, _ in found] == [("b.py", 2), ("b.py", 3), ("b.py", 7), ("b.py", 7)], found
    assert {what for *_, what in found} == {"imports _hidden from pendulum.a", "uses c._state", "uses a._hidden"}
