"""The colophon states what built the report: the configuration the pipeline ran with.

Sources only (no HTML or PDF compiler): the report step of ``cyclimb.app.pipeline`` on the
fixture checkout of `test_report`, given an effective configuration and its files as the
report rule passes them; `build` called by hand (config/config.yaml read, and said so);
and the list of tracked files that differ from the commit.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

from cyclimb.app import pipeline
from cyclimb.report import build as report
from cyclimb.report import colophon

from .test_report import make_fixture

#: What Snakemake merged for ``--configfile config/ci.yaml --config ...``: the fixture's
#: config/config.yaml says figures.saddle_pct 100 and sweep.saddle_pct [80, 90].
EFFECTIVE = {"models": ["printed", "consistent"], "figures": {"saddle_pct": 75},
             "sweep": {"saddle_pct": [75, 80]}}
FILES = ["config/config.yaml", "config/ci.yaml", "--config"]


@pytest.fixture(scope="module")
def checkout(tmp_path_factory):
    root = tmp_path_factory.mktemp("checkout")
    make_fixture(root)
    (root / "config/ci.yaml").write_text("figures:\n  saddle_pct: 75\n", encoding="utf-8")
    return root


def _colophon(src: Path) -> dict:
    """The colophon page as the PDF reads it, without its line-break hints (U+200B)."""
    text = (src / "report.json").read_text(encoding="utf-8")
    pages = json.loads(text.replace("\\u200b", "").replace("\u200b", ""))["pages"]
    return next(p for p in pages if p["label"] == "colophon")


def _blocks(page: dict, kind: str) -> list[dict]:
    return [b for b in page["blocks"] if b["kind"] == kind]


def _text(page: dict) -> str:
    return " ".join(s for b in _blocks(page, "para") for s in b["spans"] if isinstance(s, str))


def test_report_step_shows_the_configuration_it_was_given(checkout, tmp_path):
    src = tmp_path / "src"
    job = {"settings": {"root": str(checkout), "src": str(src), "html": False, "pdf": False,
                        "config": EFFECTIVE, "config_files": FILES}}
    rc = pipeline.main(["report", json.dumps(job)])
    assert rc == 0
    page = _colophon(src)
    assert "merged from these sources in this order" in _text(page)
    [sources] = _blocks(page, "list")
    assert sources["items"] == [["config/config.yaml"], ["config/ci.yaml"],
                                ["values given with --config on the command line"]]
    [code] = _blocks(page, "code")
    assert code["text"] == ("figures: {saddle_pct: 75}\nmodels: [printed, consistent]\n"
                            "sweep:\n  saddle_pct: [75, 80]\n")
    assert "100" not in code["text"]  # config/config.yaml's value, not the run's
    md = (src / "colophon.md").read_text(encoding="utf-8")
    assert "figures: {saddle_pct: 75}" in md and "config\\/ci\\.yaml" in md
    # the loaded files are hashed and listed; the pages read the same values
    inputs = (checkout / "results/report/inputs.csv").read_text()
    assert f"config/ci.yaml,{(checkout / 'config/ci.yaml').stat().st_size}," in inputs
    _, ctx = report.collect(checkout, config=EFFECTIVE, config_files=FILES)
    assert ctx.config["figures"]["saddle_pct"] == 75 and ctx.config_given
    assert ctx.config_files == tuple(FILES)
    # the first page says which files built it, in order, and points to the colophon
    pages = json.loads((src / "report.json").read_text(encoding="utf-8").replace(
        "\\u200b", "").replace("\u200b", ""))["pages"]
    front = next(p for p in pages if p["label"] == "index")
    built = [b for b in _blocks(front, "para") if any(
        isinstance(s, str) and s.startswith("Built with") for s in b["spans"])]
    assert built and built[0]["spans"][0] == (
        "Built with config/config.yaml, then config/ci.yaml, then values given with --config "
        "on the command line. ")
    assert built[0]["spans"][1] == {"ref": "colophon", "text": (
        "The colophon shows the configuration, commit and versions.")}


def test_report_step_rejects_a_config_that_is_not_a_mapping(checkout, tmp_path, capsys):
    job = {"settings": {"root": str(checkout), "src": str(tmp_path / "src"), "html": False,
                        "pdf": False, "config": [1, 2]}}
    rc = pipeline.main(["report", json.dumps(job)])
    assert rc == 1 and "settings config is not a mapping" in capsys.readouterr().err


def test_without_a_configuration_the_report_reads_config_yaml_and_says_so(checkout, tmp_path):
    ctx = report.Context(checkout)
    assert not ctx.config_given and ctx.config_files == ("config/config.yaml",)
    assert ctx.config["figures"]["saddle_pct"] == 100
    page = _colophon_of(report.build_sources(checkout, tmp_path / "src"))
    assert "No configuration was passed to this build" in _text(page)
    assert "config/config.yaml as read from the checkout" in _text(page)
    assert "--configfile or --config may have used other values" in _text(page)
    assert not _blocks(page, "list")
    [code] = _blocks(page, "code")
    assert "figures: {saddle_pct: 100}" in code["text"]
    assert "saddle_pct: [80, 90]" in code["text"]
    # no config/config.yaml either: an empty configuration, said so
    empty = report.Context(tmp_path / "empty")
    assert empty.config == {} and empty.config_files == () and not empty.config_given


def _colophon_of(info: dict) -> dict:
    return next(p for p in info["pages"] if p["label"] == "colophon")


def test_config_yaml_is_sorted_and_stable():
    a = colophon.config_yaml({"b": {"y": [1, 2], "x": 0.05}, "a": "", "c": True})
    b = colophon.config_yaml({"c": True, "a": "", "b": {"x": 0.05, "y": [1, 2]}})
    assert a == b == "a: ''\nb:\n  x: 0.05\n  y: [1, 2]\nc: true\n"
    assert colophon.config_yaml({}) == ""


def _git(root: Path, *args: str) -> None:
    env = {**os.environ, "GIT_CONFIG_GLOBAL": os.devnull, "GIT_CONFIG_NOSYSTEM": "1",
           "GIT_AUTHOR_NAME": "t", "GIT_AUTHOR_EMAIL": "t@example.org",
           "GIT_COMMITTER_NAME": "t", "GIT_COMMITTER_EMAIL": "t@example.org"}
    subprocess.run(["git", "-C", str(root), *args], check=True, capture_output=True, env=env)


def test_dirty_files_keep_their_first_character(tmp_path):
    """`git status --porcelain` starts an unstaged change with a space (" M README.md"):
    the first path was printed as "EADME.md" when the output was stripped."""
    for name in ("README.md", "data/a.csv", "b.txt"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("x\n")
    _git(tmp_path, "init", "-q")
    _git(tmp_path, "add", ".")
    _git(tmp_path, "commit", "-q", "-m", "init")
    assert colophon.git_dirty(tmp_path) == []
    (tmp_path / "README.md").write_text("changed\n")  # unstaged: " M README.md"
    (tmp_path / "data/a.csv").write_text("changed\n")
    (tmp_path / "b.txt").write_text("changed\n")
    _git(tmp_path, "add", "b.txt")  # staged: "M  b.txt"
    (tmp_path / "untracked.txt").write_text("new\n")  # not tracked: not listed
    assert colophon.git_dirty(tmp_path) == ["README.md", "b.txt", "data/a.csv"]
    assert colophon.git_dirty(tmp_path, ["data"]) == ["data/a.csv"]
