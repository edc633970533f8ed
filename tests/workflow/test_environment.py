"""The pinned environment files agree with each other.

environment/requirements.in lists the top-level dependencies, environment/requirements.txt
is the full ``pip freeze`` lock built from it (``make lock``), and
environment/environment.yml is generated from the lock for conda users (``make env-yml``).
These tests catch a lock edited by hand, or a yml left behind after ``make lock``.
"""

import importlib.metadata
import re
import subprocess
import tomllib
from pathlib import Path

import pytest
import yaml
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

ROOT = Path(__file__).resolve().parents[2]
ENVIRONMENT = ROOT / "environment"
REQUIREMENTS_IN = ENVIRONMENT / "requirements.in"
REQUIREMENTS_TXT = ENVIRONMENT / "requirements.txt"
REQUIREMENTS_TEST = ENVIRONMENT / "requirements-test.txt"
REQUIREMENTS_SLURM = ENVIRONMENT / "requirements-slurm.txt"
ENVIRONMENT_YML = ENVIRONMENT / "environment.yml"

# name==version, as pip freeze writes it: no extras, markers, URLs or hashes.
PIN = re.compile(r"^(?P<name>[A-Za-z0-9][A-Za-z0-9._-]*)==(?P<version>[^\s=;@#]+)$")


def _lines(path):
    """Non-blank lines of a requirements file, with whole-line and inline comments dropped."""
    lines = (re.sub(r"(^|\s)#.*$", "", raw).strip() for raw in path.read_text().splitlines())
    return [line for line in lines if line]


def _pins(lines, source):
    """Map PEP 503 normalised name -> version; fails on an unpinned or duplicated line."""
    pins = {}
    for line in lines:
        match = PIN.match(line)
        assert match, f"{source}: {line!r} is not pinned as name==version"
        name = canonicalize_name(match["name"])
        assert name not in pins, f"{source}: {match['name']} is pinned twice"
        pins[name] = match["version"]
    return pins


@pytest.fixture(scope="module")
def lock():
    return _pins(_lines(REQUIREMENTS_TXT), REQUIREMENTS_TXT.name)


@pytest.fixture(scope="module")
def environment_yml():
    return yaml.safe_load(ENVIRONMENT_YML.read_text())


def _yml_pip_section(environment_yml):
    sections = [d["pip"] for d in environment_yml["dependencies"] if isinstance(d, dict)]
    assert len(sections) == 1, "environment.yml needs exactly one pip: section"
    return [str(item).strip() for item in sections[0]]


def test_every_lock_line_is_pinned(lock):
    # _pins asserts each line; an empty lock would also pass that, so check size too.
    assert len(lock) > 0
    for version in lock.values():
        Version(version)  # raises InvalidVersion on a malformed pin


def test_lock_pins_every_top_level_requirement(lock):
    for line in _lines(REQUIREMENTS_IN):
        req = Requirement(line)
        name = canonicalize_name(req.name)
        assert name in lock, f"{req.name} (requirements.in) is not pinned in requirements.txt"
        assert req.specifier.contains(lock[name], prereleases=True), (
            f"requirements.txt pins {req.name}=={lock[name]}, outside {req.specifier} "
            "from requirements.in: run make lock"
        )


def test_lock_pins_the_package_dependencies(lock):
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    for dep in project.get("dependencies", []):
        req = Requirement(dep)
        assert canonicalize_name(req.name) in lock, (
            f"pyproject.toml depends on {req.name}, which requirements.txt does not pin"
        )


def test_environment_yml_pins_the_same_packages_as_the_lock(lock, environment_yml):
    pip_items = _yml_pip_section(environment_yml)
    editable = [item for item in pip_items if item.startswith("-e")]
    assert editable == ["-e .."], "environment.yml should install the package with -e .."
    yml_pins = _pins([i for i in pip_items if not i.startswith("-")], ENVIRONMENT_YML.name)
    missing = sorted(set(lock) - set(yml_pins))
    extra = sorted(set(yml_pins) - set(lock))
    differ = sorted(n for n in set(lock) & set(yml_pins) if lock[n] != yml_pins[n])
    assert not (missing or extra or differ), (
        f"environment.yml is out of date (make env-yml): missing {missing}, "
        f"extra {extra}, different versions {differ}"
    )


def test_environment_yml_uses_python_311(environment_yml):
    conda_deps = [d for d in environment_yml["dependencies"] if isinstance(d, str)]
    assert "python=3.11" in conda_deps
    assert "pip" in conda_deps
    # The lock was resolved on 3.11 (requirements.txt header); pyproject must allow it.
    requires = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["requires-python"]
    assert Requirement(f"python{requires}").specifier.contains("3.11")


@pytest.mark.parametrize("path,package", [(REQUIREMENTS_TEST, "biorbd"),
                                          (REQUIREMENTS_SLURM, "snakemake-executor-plugin-slurm")])
def test_extra_requirements_are_pinned_and_held_to_the_lock(lock, path, package):
    # requirements-test.txt (make test) and requirements-slurm.txt (profiles/slurm): every
    # package pinned, none pinned again over the lock, and the lock's versions held by
    # "-c requirements.txt".
    lines = _lines(path)
    assert "-c requirements.txt" in lines, f"{path.name} must be constrained by the lock"
    pins = _pins([line for line in lines if not line.startswith("-")], path.name)
    assert package in pins
    assert not set(pins) & set(lock), "a test requirement is pinned in requirements.txt too"
    for name, version in pins.items():
        try:
            installed = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            continue  # not installed here: its test skips and says so
        assert installed == version, f"{name} {installed} is installed, {version} pinned"
        # what it pulls in is pinned too, by the lock or by this file
        for dep in importlib.metadata.requires(name) or []:
            req = Requirement(dep)
            if req.marker is not None and not req.marker.evaluate({"extra": ""}):
                continue
            assert canonicalize_name(req.name) in set(lock) | set(pins), (
                f"{name} needs {req.name}, which neither requirements file pins")


def test_make_test_installs_the_slurm_executor_and_the_lock_does_not():
    assert "-r requirements-slurm.txt" in _lines(REQUIREMENTS_TEST)
    assert not any(line.startswith("snakemake-executor-plugin-slurm")
                   for line in _lines(REQUIREMENTS_TXT) + _lines(REQUIREMENTS_IN))


TEST_TOOLS = ("pytest", "hypothesis", "ruff", "snakefmt", "selenium", "import-linter")


def test_the_pipeline_lock_leaves_the_test_tools_to_make_test(lock):
    # `make` installs requirements.txt only; `make test` and `make lint` add the tools.
    test_pins = _pins([line for line in _lines(REQUIREMENTS_TEST) if not line.startswith("-")],
                      REQUIREMENTS_TEST.name)
    for tool in TEST_TOOLS:
        assert tool not in lock, f"{tool} is a test tool: pin it in requirements-test.txt"
        assert tool in test_pins, f"requirements-test.txt does not pin {tool}"
        assert not any(canonicalize_name(Requirement(line).name) == tool
                       for line in _lines(REQUIREMENTS_IN))


@pytest.mark.parametrize("installer,expected", [
    ("uv", "uv pip install --compile-bytecode --python .venv/bin/python"),
    ("pip", ".venv/bin/python -m pip install"),
])
def test_make_installs_with_uv_and_falls_back_to_pip(installer, expected):
    # make -n prints the recipes without running them; -B as if .venv were out of date.
    out = subprocess.run(["make", "-n", "-B", "venv", f"INSTALLER={installer}"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout
    assert f"installer=pip; if [ \"{installer}\" = uv ]" in out
    uv = re.search(r"uv==(\S+)", out)
    assert uv and Version(uv[1])  # a pinned uv is bootstrapped when none is on PATH
    assert expected in out and "-r environment/requirements.txt" in out
    assert "install --no-deps -e ." in out
