"""Each subpackage's docstring lists its modules: exactly the modules it has.

A module added or removed without updating the ``Modules`` section of its subpackage's
``__init__`` docstring fails here, naming the subpackage and the module.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from cyclimb.io.files import REPO_DIR

PACKAGE = REPO_DIR / "cyclimb"
#: Every subpackage, nested ones too, dotted from ``cyclimb``: ``"app"``, ``"app.steps"``.
SUBPACKAGES = sorted(p.parent.relative_to(PACKAGE).as_posix().replace("/", ".")
                     for p in PACKAGE.rglob("*/__init__.py"))
_ENTRY = re.compile(r"^- :mod:`~?cyclimb\.(?P<pkg>[\w.]+)\.(?P<mod>\w+)`")


def listed_modules(init_source: str) -> list[tuple[str, str]]:
    """(subpackage, module) of each entry of the docstring's ``Modules`` section: lines
    ``- :mod:`~cyclimb.<subpackage>.<module>`: ...`` up to the first blank line."""
    doc = ast.get_docstring(ast.parse(init_source)) or ""
    head = re.search(r"^Modules\n-+\n", doc, re.M)
    if head is None:
        return []
    out = []
    for line in doc[head.end():].splitlines():
        if not line.strip():
            break
        if line.startswith("- "):
            m = _ENTRY.match(line)
            if not m:
                raise ValueError(f"an entry of the Modules section names no module: {line!r}")
            out.append((m["pkg"], m["mod"]))
    return out


def listing_problems(pkg_dir: Path, name: str) -> list[str]:
    """What the ``Modules`` section of ``pkg_dir/__init__.py`` (subpackage ``name``,
    dotted from ``cyclimb``) gets wrong, in words. Its modules are its ``.py`` files and
    its subpackages."""
    entries = listed_modules((pkg_dir / "__init__.py").read_text(encoding="utf-8"))
    if not entries:
        return [f"cyclimb/{name}/__init__.py has no Modules section"]
    listed = [mod for _, mod in entries]
    present = {p.stem for p in pkg_dir.glob("*.py") if p.stem != "__init__"}
    present |= {p.parent.name for p in pkg_dir.glob("*/__init__.py")}
    problems = [f"cyclimb/{name}: the entry for {mod} names cyclimb.{pkg}"
                for pkg, mod in entries if pkg != name]
    problems += [f"cyclimb/{name}: {mod} is listed twice"
                 for mod in sorted({m for m in listed if listed.count(m) > 1})]
    problems += [f"cyclimb/{name}: lists {mod}, which does not exist"
                 for mod in sorted(set(listed) - present)]
    problems += [f"cyclimb/{name}: does not list {mod}" for mod in sorted(present - set(listed))]
    return problems


def test_there_are_subpackages():
    assert {"io", "model", "studies", "evidence", "figures", "report", "app",
            "app.steps"} <= set(SUBPACKAGES)


@pytest.mark.parametrize("name", SUBPACKAGES)
def test_the_docstring_lists_exactly_the_modules(name):
    assert listing_problems(PACKAGE / name.replace(".", "/"), name) == []


def test_a_missing_or_extra_module_is_found(tmp_path):
    """The check can fail: a module left out of the listing, a listed one that is gone."""
    pkg = tmp_path / "x"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(
        '"""Doc.\n\nModules\n-------\n- :mod:`~cyclimb.x.a`: one.\n'
        '- :mod:`cyclimb.x.gone`: two,\n  wrapped.\n\nMore.\n"""\n')
    for mod in ("a", "new"):
        (pkg / f"{mod}.py").write_text("")
    (pkg / "sub").mkdir()
    (pkg / "sub" / "__init__.py").write_text("")
    assert listing_problems(pkg, "x") == ["cyclimb/x: lists gone, which does not exist",
                                          "cyclimb/x: does not list new",
                                          "cyclimb/x: does not list sub"]
    (pkg / "__init__.py").write_text('"""Doc without a listing."""\n')
    assert listing_problems(pkg, "x") == ["cyclimb/x/__init__.py has no Modules section"]
    with pytest.raises(ValueError, match="names no module"):
        listed_modules('"""Doc.\n\nModules\n-------\n- a module in words\n"""')
