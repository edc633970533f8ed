"""The start-up cache gives what the checks and the import scan give, and forgets a result
as soon as something it depends on changes: a bad table, config file or value still stops
the run with its one line after the good version passed."""

import shutil
from pathlib import Path

import pytest

from cyclimb import io
from cyclimb.app import code_inputs, config_check, data_tables, startup
from cyclimb.io import external
from cyclimb.io.files import DataTableError

REPO = io.REPO_DIR


def _project(tmp_path) -> Path:
    """A project folder with copies of data/, the config and its schema."""
    root = tmp_path / "project"
    shutil.copytree(REPO / "data", root / "data")
    for f in ("config/config.yaml", "workflow/schemas/config.schema.yaml"):
        (root / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / f, root / f)
    return root


def _refuse(*_a, **_k):
    raise AssertionError("the cached result was not used")


def test_mirror_variable_is_the_io_layers():
    assert startup.MIRROR_ENV == external.MIRROR_ENV


def test_step_inputs_come_from_the_cache_until_the_code_changes(tmp_path, monkeypatch):
    cache = str(tmp_path / "startup.json")
    first = startup.Startup(REPO, cache)
    names = ("cyclimb.app.pipeline", "cyclimb.app.steps.sweeps")
    expected = code_inputs.step_inputs(*names)
    assert first.step_inputs(*names) == expected
    first.save()
    again = startup.Startup(REPO, cache)
    monkeypatch.setattr(code_inputs, "step_inputs", _refuse)
    assert again.step_inputs(*names) == expected  # from the file
    with pytest.raises(AssertionError, match="not used"):
        stale = startup.Startup(REPO, cache)
        stale.code_key = "another version of the code"  # what an edit to a module gives
        stale.step_inputs(*names)


def test_a_table_spoiled_after_it_passed_is_named(tmp_path, monkeypatch):
    root = _project(tmp_path)
    cache = str(tmp_path / "startup.json")
    first = startup.Startup(root, cache)
    first.check_tables()
    first.save()
    monkeypatch.setattr(data_tables, "check_tables", _refuse)
    startup.Startup(root, cache).check_tables()  # nothing changed: nothing checked
    monkeypatch.undo()

    path = root / "data/claims.csv"
    good = path.read_text()
    path.write_text(good.replace("\n", "\n,,,,", 1))  # the first data row gains cells
    checked = []
    real = data_tables.check_tables
    monkeypatch.setattr(data_tables, "check_tables",
                        lambda paths, **kw: checked.extend(paths) or real(paths, **kw))
    with pytest.raises(DataTableError, match="claims.csv") as err:
        startup.Startup(root, cache).check_tables()
    assert "\n" not in str(err.value)
    assert checked == [path]  # only the changed table is read
    path.write_text(good)
    startup.Startup(root, cache).check_tables()


def test_a_changed_sha256_file_rechecks_its_table(tmp_path):
    root = _project(tmp_path)
    cache = str(tmp_path / "startup.json")
    first = startup.Startup(root, cache)
    first.check_tables()
    first.save()
    (root / "data/subject_responses.sha256").write_text("0" * 64 + "  subject_responses.csv\n")
    with pytest.raises(DataTableError, match="sha256"):
        startup.Startup(root, cache).check_tables()


def _load(root, cache, **config):
    values = config_check.read_config_file(root / "config/config.yaml")
    values.update(config)
    s = startup.Startup(root, cache)
    s.load_config(values, "workflow/schemas/config.schema.yaml", "data/figures.csv")
    s.save()
    return values, s


def test_a_configuration_that_passed_is_only_coerced(tmp_path, monkeypatch):
    root = _project(tmp_path)
    cache = str(tmp_path / "startup.json")
    monkeypatch.setenv(startup.MIRROR_ENV, "")
    checked, s = _load(root, cache, n_angles="72")
    assert checked["n_angles"] == 72 and s.mirror == ""
    monkeypatch.setattr(config_check, "load", _refuse)
    again, s = _load(root, cache, n_angles="72")
    assert again == checked and s.mirror == ""
    with pytest.raises(AssertionError, match="not used"):
        _load(root, cache, n_angles="36")  # another value: checked


def test_a_bad_value_after_good_ones_is_refused(tmp_path, monkeypatch):
    root = _project(tmp_path)
    cache = str(tmp_path / "startup.json")
    monkeypatch.setenv(startup.MIRROR_ENV, "")
    _load(root, cache)
    with pytest.raises(config_check.ConfigError, match="saddle_pct"):
        _load(root, cache, figures={"saddle_pct": 55, "accel_m_s2": 0, "friction_coeff": 0})


def test_a_changed_mirror_is_checked_again(tmp_path, monkeypatch):
    root = _project(tmp_path)
    cache = str(tmp_path / "startup.json")
    mirror = tmp_path / "mirror"
    shared = Path(external.resolve_mirror() or REPO.parent / "shared/data/external")
    if not shared.is_dir():
        pytest.skip("no measured-data mirror to copy (set CYCLIMB_EXTERNAL_MIRROR)")
    shutil.copytree(shared, mirror)
    monkeypatch.setenv(startup.MIRROR_ENV, str(mirror))
    _, s = _load(root, cache)
    assert s.mirror == str(mirror.resolve())
    target = next(p for p in sorted(mirror.rglob("*.csv")))
    data = bytearray(target.read_bytes())
    data[10] ^= 1
    target.write_bytes(bytes(data))
    with pytest.raises(config_check.ConfigError, match="does not match"):
        _load(root, cache)


def test_a_config_file_spoiled_after_it_passed_is_named(tmp_path):
    root = _project(tmp_path)
    cache = str(tmp_path / "startup.json")
    s = startup.Startup(root, cache)
    s.check_config_file("config/config.yaml")
    s.save()
    (root / "config/config.yaml").write_text("- a list\n")
    with pytest.raises(config_check.ConfigError, match="config.yaml: holds a list"):
        startup.Startup(root, cache).check_config_file("config/config.yaml")


def test_an_unreadable_cache_is_an_empty_one(tmp_path):
    root = _project(tmp_path)
    cache = tmp_path / "startup.json"
    cache.write_text("{not json")
    s = startup.Startup(root, str(cache))
    s.check_config_file("config/config.yaml")
    s.save()
    assert "config_files" in cache.read_text()
