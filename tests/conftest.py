"""Shared fixtures: the Table 4.1 rider and bicycle, and a linkage builder; the cost
markers of the tests that run snakemake in a project copy."""

import os
from pathlib import Path

import numpy as np
import pytest

from cyclimb.model import anthropometry
from cyclimb.model.params import thesis_bike, thesis_rider


@pytest.fixture(scope="session")
def bike():
    return thesis_bike()


@pytest.fixture(scope="session")
def seg():
    r = thesis_rider()
    return anthropometry.segments(r.H, r.M_R)


@pytest.fixture(scope="session")
def geo(bike, seg):
    """Geometry at 75 % saddle height (vertical definition), reachable under the
    consistent model's defaults."""
    return dict(l_c=bike.l_c, l_f=seg.l_f, l_s=seg.l_s, l_t=seg.l_t, l_x=bike.l_x,
                l_y=0.75 * seg.L)


@pytest.fixture(scope="session")
def mass(seg):
    return dict(m_f=seg.m_f, m_s=seg.m_s, m_t=seg.m_t, I_fcg=seg.I_fcg, I_scg=seg.I_scg,
                I_tcg=seg.I_tcg)


@pytest.fixture(scope="session")
def angles():
    return np.arange(72) * 2 * np.pi / 72


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """numpy scalars of ``record_property`` as Python numbers, the same values: a
    pytest-xdist worker sends each report to the main process, which cannot take numpy
    types."""
    outcome = yield
    report = outcome.get_result()
    report.user_properties = [(name, value.item() if isinstance(value, np.generic) else value)
                              for name, value in report.user_properties]


def pytest_terminal_summary(terminalreporter):
    """Print every passed test's ``record_property("summary", ...)`` line (numbers that a
    test measures for the ledgers, e.g. the biorbd agreement), with or without ``-s``."""
    lines = [(r.nodeid, value) for r in terminalreporter.stats.get("passed", [])
             if r.when == "call" for name, value in r.user_properties if name == "summary"]
    if lines:
        terminalreporter.section("recorded summaries")
        for nodeid, value in lines:
            terminalreporter.write_line(f"{nodeid}: {value}")


#: Fixtures that hand a test a copy of the project to run snakemake in
#: (tests/workflow/conftest.py, test_battery.py, test_data_inputs.py, test_pipeline.py).
SNAKEMAKE_FIXTURES = frozenset({"workdir", "project", "built", "built_again"})

#: The clean runs of the reduced pipeline, each a session fixture of that name in
#: tests/workflow/test_pipeline.py: (folder, snakemake arguments).
PIPELINE_TESTS = Path(__file__).parent / "workflow" / "test_pipeline.py"
CLEAN_RUNS = {
    "built": ("pipeline_a", ("all", "-j2", "--configfile", "config/ci.yaml")),
    "built_again": ("pipeline_b", ("all", "-j2", "--configfile", "config/ci.yaml")),
}


#: Session fixtures (below) that hand other test files the folder of a clean run, by the
#: run's name: tests that read what the reduced pipeline drew and built.
RUN_READERS = {"reduced_build": "built"}


class CleanRuns:
    """The session's clean pipeline runs by fixture name, shared by pytest-xdist's workers
    (tests/workflow/conftest.py: CleanRun); :meth:`wait` starts a run that was not
    started with the session, then waits for it."""

    def __init__(self, tmp_path_factory):
        from tests.workflow.conftest import session_folder

        self._folder, self._runs = session_folder(tmp_path_factory), {}

    def warm_kernel(self) -> None:
        """Compile the kernel once into the working tree's numba cache, which each run's
        copy takes (in a fresh clone every job would otherwise compile it again), before
        the first run starts; the other workers wait for it rather than compile it too."""
        from tests.workflow.conftest import REPO, claim, snakemake_env, wait_for
        from tests.workflow.kernel_cache import start_warming

        done = self._folder / "kernel-warm.done"
        if claim(self._folder / "kernel-warm.claimed"):
            try:
                start_warming(REPO, snakemake_env()).wait()
            finally:
                done.touch()
        wait_for(done, "the kernel's numba cache", timeout=600.0)

    def start(self, name: str) -> None:
        from tests.workflow.conftest import CleanRun

        if name not in self._runs:
            folder, args = CLEAN_RUNS[name]
            self._runs[name] = CleanRun(self._folder / folder, *args)

    def wait(self, name: str) -> Path:
        self.start(name)
        return self._runs[name].wait()

    def stop(self, *, finish: bool = False) -> None:
        for run in self._runs.values():
            run.stop(finish=finish)


@pytest.fixture(scope="session", autouse=True)
def clean_runs(request, tmp_path_factory):
    """Start, as the session starts, each clean pipeline run that a selected test needs, in
    the background: the runs take minutes and mostly wait on job start-ups, so the other
    tests run beside them instead of after them. The fixtures of test_pipeline.py wait for
    their run (its exit status, and its log on failure, are checked there). Under
    pytest-xdist (``-n 2``) one worker starts each run and, when its own tests are done,
    lets the run finish for the others."""
    needed = {name for item in request.session.items
              if Path(item.path).resolve() == PIPELINE_TESTS.resolve()
              for name in getattr(item, "fixturenames", ()) if name in CLEAN_RUNS}
    needed |= {RUN_READERS[name] for item in request.session.items
               for name in getattr(item, "fixturenames", ()) if name in RUN_READERS}
    runs = CleanRuns(tmp_path_factory)
    session = request.session
    try:
        if needed:
            runs.warm_kernel()
        for name in sorted(needed):
            runs.start(name)
        yield runs
    finally:
        shared = bool(os.environ.get("PYTEST_XDIST_WORKER"))
        runs.stop(finish=shared and not (session.shouldfail or session.shouldstop))


@pytest.fixture(scope="session")
def reduced_build(clean_runs) -> Path:
    """The folder of the session's clean run of the reduced pipeline (config/ci.yaml: every
    rule, notebook and the report; the run of ``built`` in tests/workflow/test_pipeline.py),
    for tests that check what the pipeline drew and built. Read it, never write to it."""
    return clean_runs.wait("built")


def pytest_collection_modifyitems(items):
    """Mark ``subprocess`` every test that takes a snakemake project fixture: each starts
    snakemake (a dry run at least, seconds of planning) in a child process. Mark
    ``pipeline`` every test that reads a clean run (`RUN_READERS`), and run those last, so
    that the other tests run while the run is still going."""
    readers = []
    for item in items:
        names = set(getattr(item, "fixturenames", ()))
        if SNAKEMAKE_FIXTURES & names:
            item.add_marker(pytest.mark.subprocess)
        if RUN_READERS.keys() & names:
            item.add_marker(pytest.mark.pipeline)
            readers.append(item)
    last = set(map(id, readers))
    items[:] = [item for item in items if id(item) not in last] + readers
