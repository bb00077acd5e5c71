"""The package's architecture: layers import only downwards, and nothing imports in a cycle.

The allowed order is written once, here (README "Architecture" shows it).  Every
``import``/``from … import`` of panto_mj, at module level or inside a function,
counts.  Modules at the package root (``errors``, ``_legacy``) sit below every
layer; ``panto_mj/__init__.py`` and ``__main__`` above them all.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "panto_mj"

# lowest first; a module may import its own layer and any layer before it
LAYERS = ["errors", "_legacy", "parallel", "model", "solve", "io", "twin", "identify", "discover", "viz", "cli"]
TOP = {"panto_mj", "panto_mj.__main__"}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PKG.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _imports(path: Path, mod: str) -> set[str]:
    """The panto_mj modules that ``path`` imports (resolved absolute names)."""
    tree = ast.parse(path.read_text(), str(path))
    pkg = mod if path.name == "__init__.py" else mod.rpartition(".")[0]
    out = set()
    for n in ast.walk(tree):
        if isinstance(n, ast.Import):
            out |= {a.name for a in n.names if a.name.split(".")[0] == "panto_mj"}
        elif isinstance(n, ast.ImportFrom):
            if n.level:
                base = pkg.split(".")[: len(pkg.split(".")) - (n.level - 1)]
                target = ".".join(base + ([n.module] if n.module else []))
            else:
                target = n.module or ""
            if target.split(".")[0] != "panto_mj":
                continue
            out.add(target)
            for a in n.names:          # ``from . import x`` imports the module x
                sub = f"{target}.{a.name}"
                if (PKG.parent / (sub.replace(".", "/") + ".py")).exists() or \
                        (PKG.parent / sub.replace(".", "/") / "__init__.py").exists():
                    out.add(sub)
    return out


def _graph() -> dict[str, set[str]]:
    return {_module_name(p): _imports(p, _module_name(p)) for p in sorted(PKG.rglob("*.py"))}


def _parents(mod: str) -> list[str]:
    parts = mod.split(".")
    return [".".join(parts[:k]) for k in range(1, len(parts))]


def _layer(mod: str) -> int | None:
    if mod in TOP:
        return None
    return LAYERS.index(mod.split(".")[1])


def test_every_module_belongs_to_a_known_layer():
    unknown = [m for m in _graph() if m not in TOP and m.split(".")[1] not in LAYERS]
    assert not unknown, f"modules outside the layers {LAYERS}: {unknown} (add them to a layer folder)"


def test_no_upward_imports():
    bad = []
    for mod, deps in _graph().items():
        lm = _layer(mod)
        if lm is None:
            continue
        for d in deps:
            if d in TOP:
                if d == "panto_mj":
                    continue            # ``from .. import x`` resolves to the package itself
                bad.append(f"{mod} -> {d}")
            elif _layer(d) > lm:
                bad.append(f"{mod} ({LAYERS[lm]}) -> {d} ({LAYERS[_layer(d)]})")
    assert not bad, "imports from a higher layer:\n" + "\n".join(sorted(bad))


def test_no_import_cycles():
    """A module importing one that (directly or not) imports it back is a cycle; an import of the
    module's own package (``from . import x`` resolves to it) is not counted."""
    g = _graph()
    edges = {m: {d for d in deps if d in g and d != m and d not in _parents(m)} for m, deps in g.items()}
    state, stack, cycles = {}, [], []

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(edges[u]):
            if state.get(v) == 1:
                cycles.append(stack[stack.index(v):] + [v])
            elif v not in state:
                visit(v)
        stack.pop()
        state[u] = 2

    for m in sorted(g):
        if m not in state:
            visit(m)
    assert not cycles, "import cycles:\n" + "\n".join(" -> ".join(c) for c in cycles)


@pytest.mark.parametrize("old,new", [("panto_mj.mjcf", "panto_mj.twin"), ("panto_mj.fit", "panto_mj.identify.fit"),
                                     ("panto_mj.diagnose", "panto_mj.discover.diagnose"),
                                     ("panto_mj.effects.grip_compliance", "panto_mj.model.effects.grip_compliance"),
                                     ("panto_mj.commands.fit", "panto_mj.cli.fit")])
def test_old_module_paths_import_the_new_modules(old, new):
    import importlib
    assert importlib.import_module(old) is importlib.import_module(new)


def test_old_names_still_resolve():
    from panto_mj.mjcf import generate, model_to_spec, read_twin  # noqa: F401
    from panto_mj.model import Model, Stiffness, build_model  # noqa: F401
    from panto_mj.render import render_history  # noqa: F401
    from panto_mj.recording import read_recording  # noqa: F401
    from panto_mj.cli import main, UserError  # noqa: F401


def test_the_walker_resolves_relative_and_local_imports(tmp_path):
    """An upward import written inside a function of a model-layer file is seen, resolved, and ranked higher."""
    fake = tmp_path / "x.py"
    fake.write_text("def f():\n    from ..twin.spec import model_to_spec\n    from . import lattice\n")
    deps = _imports(fake, "panto_mj.model.x")
    assert deps == {"panto_mj.twin.spec", "panto_mj.model", "panto_mj.model.lattice"}
    assert _layer("panto_mj.twin.spec") > _layer("panto_mj.model.x")


def test_no_file_over_500_lines():
    long = {str(p.relative_to(PKG)): n for p in PKG.rglob("*.py")
            if (n := len(p.read_text().splitlines())) > 500}
    assert not long, f"files over 500 lines (split them, one concept per module): {long}"
