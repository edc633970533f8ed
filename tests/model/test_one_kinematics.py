"""Only the model computes the linkage: no module outside ``cyclimb/model`` re-derives it.

Positions, velocities and crank power come from the model (``solve(..., keep_state=True)``,
:func:`cyclimb.model.pose`, :mod:`cyclimb.model.power`). Two scans of the package's source
outside ``cyclimb/model`` keep it so:

- no use of a function of :mod:`cyclimb.model.kinematics` or :mod:`cyclimb.model.mass_centres`
  (their data types may be named; ``foot_angle`` is the foot angle of eq. 3.72 a pedal load
  without a measured pedal angle hands to the model, :class:`cyclimb.model.solver.PedalLoad`);
- no function that takes the sine or cosine of the crank angle ``q1`` and uses a segment
  length (``l_c``, ``l_f``, ``l_s``, ``l_t``): that is a linkage position or velocity
  written out again (eq. 3.17 and its derivatives).

The negative controls run the scans on code that re-derives the pedal velocity and calls
the loop equation, so the scans cannot pass vacuously.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "cyclimb"
MODEL_MODULES = ("cyclimb.model.kinematics", "cyclimb.model.mass_centres")
ALLOWED = {"foot_angle"}
LENGTHS = {"l_c", "l_f", "l_s", "l_t"}


def _allowed(name: str) -> bool:
    return name[:1].isupper() or name in ALLOWED


def kinematics_uses(tree: ast.AST) -> list[str]:
    """Functions of the model's kinematics and mass-centre modules the code uses."""
    aliases, found = set(), []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module == "cyclimb.model":
            aliases |= {a.asname or a.name for a in node.names
                        if f"cyclimb.model.{a.name}" in MODEL_MODULES}
        elif isinstance(node, ast.ImportFrom) and node.module in MODEL_MODULES:
            found += [f"{node.module}.{a.name}" for a in node.names if not _allowed(a.name)]
        elif isinstance(node, ast.Import):
            aliases |= {a.asname for a in node.names if a.name in MODEL_MODULES and a.asname}
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in aliases and not _allowed(node.attr)):
            found.append(f"{node.value.id}.{node.attr}")
    return found


def _names(node: ast.AST) -> set[str]:
    out = set()
    for n in ast.walk(node):
        if isinstance(n, ast.Name):
            out.add(n.id)
        elif isinstance(n, ast.Attribute):
            out.add(n.attr)
        elif isinstance(n, ast.arg):
            out.add(n.arg)
        elif isinstance(n, ast.keyword) and n.arg:
            out.add(n.arg)
    return out


def _crank_trig(node: ast.AST) -> bool:
    """A call sin(...) or cos(...) whose argument uses the crank angle q1."""
    if not isinstance(node, ast.Call):
        return False
    f = node.func
    name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
    return name in ("sin", "cos") and any("q1" in _names(a) for a in node.args)


def linkage_formulas(tree: ast.AST) -> list[str]:
    """Functions taking sin/cos of q1 together with a segment length."""
    found = []
    for fn in ast.walk(tree):
        if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            continue
        if any(_crank_trig(n) for n in ast.walk(fn)) and _names(fn) & LENGTHS:
            found.append(f"{getattr(fn, 'name', 'lambda')} (line {fn.lineno})")
    return found


def violations(source: str) -> list[str]:
    tree = ast.parse(source)
    return ([f"uses {u}" for u in kinematics_uses(tree)]
            + [f"re-derives the linkage in {f}" for f in linkage_formulas(tree)])


def _modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if not rel.startswith("cyclimb/model/"):
            yield rel, path


def test_no_module_outside_the_model_computes_the_linkage():
    found = {rel: v for rel, path in _modules() if (v := violations(path.read_text()))}
    assert not found, ("outside cyclimb/model, take positions, velocities and crank power "
                       f"from the model's state, pose or power module: {found}")


def test_a_rederived_pedal_velocity_is_found():
    code = ("import numpy as np\n"
            "def pedal_velocity(q1, q1_d, *, l_c):\n"
            "    v = l_c * q1_d\n"
            "    return np.stack([v * np.cos(q1), -v * np.sin(q1)], axis=-1)\n")
    assert violations(code) == ["re-derives the linkage in pedal_velocity (line 2)"]


def test_a_call_of_the_loop_equation_is_found():
    code = ("from cyclimb.model import kinematics as k\n"
            "from cyclimb.model.kinematics import Linkage, cross\n"
            "def knee(q1, **geo):\n"
            "    return k.linkage(q1, 0.0, 0.0, **geo).K\n")
    assert sorted(violations(code)) == ["uses cyclimb.model.kinematics.cross", "uses k.linkage"]


def test_force_frames_and_drawings_are_not_linkage():
    # a crank-frame force (no length) and a circle drawn with a radius (no crank angle)
    code = ("import numpy as np\n"
            "def crank_frame(c1, c2, q1):\n"
            "    return c1 * np.cos(q1) + c2 * np.sin(q1)\n"
            "def circle(ax, l_c, t):\n"
            "    ax.plot(l_c * np.cos(t), l_c * np.sin(t))\n")
    assert violations(code) == []
