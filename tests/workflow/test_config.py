"""The configuration: one file, one schema, a semantic check, and every documented override.

The battery calls :func:`cyclimb.app.config_check.load` (what the Snakefile runs) on the
shipped config with one value changed: each bad value must raise one line naming its key;
each good override must pass. A few cases then run the real ``snakemake -n``: the commands
documented in ``config/config.yaml`` and ``data/uncertainty_README.md``, and bad values,
which must stop with exit status 1, one ``error:`` line and no traceback.
"""

import copy
import json
import math
import re
import shlex
import shutil

import pytest
import yaml

from cyclimb.app import config_check as cc

from .conftest import REPO, job_counts, snakemake, snakemake_env

SCHEMA = REPO / "workflow" / "schemas" / "config.schema.yaml"
REGISTRY = REPO / "data" / "figures.csv"
BASE = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
CI = yaml.safe_load((REPO / "config" / "ci.yaml").read_text())


def merged(*overrides):
    """config.yaml with ``overrides`` merged key by key, as Snakemake merges config files."""
    def update(d, u):
        for k, v in u.items():
            d[k] = update(d.get(k, {}), v) if isinstance(v, dict) else v
        return d

    out = copy.deepcopy(BASE)
    for o in overrides:
        update(out, copy.deepcopy(o))
    return out


def load(cfg):
    return cc.load(cfg, SCHEMA, REGISTRY, root=REPO)


def test_shipped_configs_load_unchanged():
    """Each shipped config, merged over config.yaml, passes and comes back value for value
    (nothing retyped, added or dropped), with its own overrides in force."""
    full = yaml.safe_load((REPO / "config/full.yaml").read_text())
    for override in ({}, CI, full):
        cfg = merged(override)
        loaded = load(copy.deepcopy(cfg))
        assert json.dumps(loaded, sort_keys=True) == json.dumps(cfg, sort_keys=True)
    assert load(merged(CI))["sweep"]["cadence_rpm"]["step"] == 5
    assert load(merged(full))["figures"]["formats"] == ["png", "pdf"]
    assert set(CI["figures"]["only"]) <= set(cc.figure_ids(REGISTRY))


def test_shipped_config_has_no_development_mirror():
    assert BASE["external_mirror"] in ("", None)
    assert "external_mirror" not in CI or CI["external_mirror"] in ("", None)


# (id, override, key named in the message, words of the reason)
BAD = [
    ("n_angles_low", {"n_angles": 2}, "n_angles=2", "minimum of 4"),
    ("n_angles_high", {"n_angles": 2_000_000}, "n_angles=2000000", "maximum of 3600"),
    ("n_angles_text", {"n_angles": "many"}, "n_angles='many'", "not of type 'integer'"),
    ("nan_saddle", {"figures": {"saddle_pct": math.nan}}, "figures.saddle_pct=nan",
     "not a finite number"),
    ("constant_power_grid_reversed",
     {"constant_power": {"cadence_rpm": {"start": 140, "stop": 40, "step": 1}}},
     "constant_power.cadence_rpm=", "start 140 must be below stop 40"),
    ("scan_saddle_text", {"claims": {"saddle_scan": {"saddle_pct": ["low"]}}},
     "claims.saddle_scan.saddle_pct[0]='low'", "not of type 'number'"),
    ("formats_without_png", {"figures": {"formats": ["pdf"]}}, "figures.formats=['pdf']",
     "must include png"),
    ("formats_unknown", {"figures": {"formats": ["png", "tiff"]}}, "figures.formats[1]='tiff'",
     "is not one of"),
    ("inf_in_list", {"sweep": {"accel_m_s2": [0, 1, math.inf]}}, "sweep.accel_m_s2[2]=inf",
     "not a finite number"),
    ("nan_nested", {"uncertainty": {"claims": {"knee_crossing_rpm": math.nan}}},
     "uncertainty.claims.knee_crossing_rpm=nan", "not a finite number"),
    ("grid_reversed", {"sweep": {"cadence_rpm": {"start": 130, "stop": 5, "step": 1}}},
     "sweep.cadence_rpm=", "start 130 must be below stop 5"),
    ("grid_empty", {"sweep": {"cadence_rpm": {"start": 64, "stop": 64, "step": 1}}},
     "sweep.cadence_rpm=", "must be below stop"),
    ("grid_one_point", {"sweep": {"cadence_rpm": {"start": 5, "stop": 130, "step": 200}}},
     "sweep.cadence_rpm=", "fewer than two points"),
    ("grid_step_1000", {"sweep": {"cadence_rpm": {"start": 5, "stop": 130, "step": 1000}}},
     "sweep.cadence_rpm.step=1000", "maximum of 300"),
    ("grid_misses_stop", {"sweep": {"cadence_rpm": {"start": 5, "stop": 130, "step": 7}}},
     "sweep.cadence_rpm=", "not a whole number"),
    ("published_power_reversed", {"published": {"power_W": {"start": 600, "stop": 50,
                                                            "step": 25}}},
     "published.power_W=", "start 600 must be below stop 50"),
    ("published_crank_misses_stop", {"published": {"crank_length_mm": {"start": 140,
                                                                       "stop": 200, "step": 7}}},
     "published.crank_length_mm=", "not a whole number"),
    ("published_cadence_nan", {"published": {"cadence_rpm": {"start": math.nan}}},
     "published.cadence_rpm.start=nan", "not a finite number"),
    ("saddle_unreachable", {"sweep": {"saddle_pct": [150, 100]}}, "sweep.saddle_pct[0]=150",
     "printed: 21.78-103.14 %, consistent: 34.95-99.46 %"),
    ("saddle_only_150", {"sweep": {"saddle_pct": [150, 160]}, "figures": {"saddle_pct": 150}},
     "sweep.saddle_pct[0]=150", "no model of config models can close the linkage"),
    ("saddle_below_crank", {"sweep": {"saddle_pct": [10, 100]}}, "sweep.saddle_pct[0]=10",
     "at least 34.95 %"),
    ("saddle_over_200", {"sweep": {"saddle_pct": [250, 100]}}, "sweep.saddle_pct[0]=250",
     "maximum of 200"),
    ("saddle_twice", {"sweep": {"saddle_pct": [75, 75, 100]}}, "sweep.saddle_pct=",
     "lists a value twice"),
    ("figure_saddle_not_swept", {"figures": {"saddle_pct": 83}}, "figures.saddle_pct=83",
     "choose one of sweep.saddle_pct"),
    ("figure_accel_not_swept", {"figures": {"accel_m_s2": 2.5}}, "figures.accel_m_s2=2.5",
     "choose one of sweep.profile_accel_m_s2"),
    ("unknown_figure", {"figures": {"only": ["fig9_99"]}}, "figures.only[0]='fig9_99'",
     "not a figure id of data/figures.csv"),
    ("figure_id_pattern", {"figures": {"only": ["figure1"]}}, "figures.only[0]='figure1'",
     "does not match"),
    ("sobol_83", {"uncertainty": {"conditions": {"sobol_saddle_pct": 83}}},
     "uncertainty.conditions.sobol_saddle_pct=83", "every sampled option reaches"),
    ("sobol_150", {"uncertainty": {"conditions": {"sobol_saddle_pct": 150}}},
     "uncertainty.conditions.sobol_saddle_pct=150", "cannot close the linkage"),
    ("base_not_power_of_2", {"uncertainty": {"sensitivity": {"base_samples": 1000}}},
     "uncertainty.sensitivity.base_samples=1000", "power of 2"),
    ("base_too_big", {"uncertainty": {"sensitivity": {"base_samples": 1 << 17}}},
     "uncertainty.sensitivity.base_samples=131072", "maximum of 65536"),
    ("chunks_20000", {"uncertainty": {"monte_carlo": {"n_chunks": 20000}}},
     "uncertainty.monte_carlo.n_chunks=20000", "maximum of 1000"),
    ("chunks_over_samples", {"uncertainty": {"monte_carlo": {"n_samples": 10, "n_chunks": 20}}},
     "uncertainty.monte_carlo.n_chunks=20", "more chunks than samples"),
    ("fixed_bad_value", {"uncertainty": {"sensitivity": {"fixed": {
        "consistent": {"foot_reference": "diagonal"}}}}},
     "uncertainty.sensitivity.fixed.consistent.foot_reference='diagonal'",
     "choose one of horizontal, vertical"),
    ("fixed_bad_name", {"uncertainty": {"sensitivity": {"fixed": {
        "printed": {"colour": "red"}}}}}, "uncertainty.sensitivity.fixed.printed='colour'",
     "'colour' is not one of"),
    ("claim_range_reversed", {"uncertainty": {"claims": {"recreation_saddle_pct": [75, 72]}}},
     "uncertainty.claims.recreation_saddle_pct=[75, 72]", "must not exceed"),
    ("inputs_missing", {"uncertainty": {"inputs": "no_such_inputs.csv"}},
     "uncertainty.inputs='no_such_inputs.csv'", "no such file"),
    ("mirror_missing", {"external_mirror": "no/such/folder"}, "external_mirror='no/such/folder'",
     "no such folder"),
    ("unknown_key", {"n_angle": 72}, "config (top level)", "unknown key(s) 'n_angle'"),
    ("unknown_uq_key", {"uncertainty": {"samples": 5}}, "config uncertainty:",
     "unknown key(s) 'samples'; allowed: claims, conditions, inputs"),
    ("no_models", {"models": []}, "models=[]", "should be non-empty"),
    ("bad_model", {"models": ["guessed"]}, "models[0]='guessed'", "is not one of"),
    ("n_samples_text", {"uncertainty": {"monte_carlo": {"n_samples": "lots"}}},
     "uncertainty.monte_carlo.n_samples='lots'", "not of type 'integer'"),
    ("million_cadences", {"sweep": {"cadence_rpm": {"start": 5, "stop": 130,
                                                    "step": 0.000125}}},
     "config sweep.cadence_rpm: the sweep computes 1,000,001 cadences x 6 accelerations x 7 "
     "saddle heights x 72 crank angles", "about 1.1 TiB of memory, more than the"),
    ("angles_times_grid", {"n_angles": 3600, "sweep": {"cadence_rpm": {"start": 5,
                                                                       "stop": 130,
                                                                       "step": 0.01}}},
     "config sweep.cadence_rpm: the sweep computes 12,501 cadences", "make sweep.cadence_rpm "
     "smaller"),
    ("too_many_samples", {"uncertainty": {"monte_carlo": {"n_samples": 10**11}}},
     "config uncertainty.monte_carlo.n_samples: the Monte Carlo merge holds "
     "100,000,000,000 samples", "about 90.9 TiB"),
]


@pytest.mark.parametrize("override,key,reason", [pytest.param(*c[1:], id=c[0]) for c in BAD])
def test_bad_value_raises_one_line_naming_it(override, key, reason):
    with pytest.raises(cc.ConfigError) as info:
        load(merged(override))
    text = str(info.value)
    assert "\n" not in text
    assert text.startswith("config ") and key in text, text
    assert reason in text, text


def test_grid_without_a_step_is_refused():
    cfg = merged()
    del cfg["sweep"]["cadence_rpm"]["step"]
    with pytest.raises(cc.ConfigError, match=r"^config sweep\.cadence_rpm: 'step' is a "
                                             r"required property"):
        load(cfg)


def test_cadence_grid_is_read_by_name():
    """{step: 1, start: 5, stop: 130} is the 5-130 rpm grid at 1 rpm, not a 1 rpm grid."""
    cfg = load(merged({"sweep": {"cadence_rpm": {"step": 1, "start": 5, "stop": 130}}}))
    grid = cc.config_grid(cfg["sweep"]["cadence_rpm"])
    assert grid[0] == 5 and grid[-1] == 130 and len(grid) == 126
    settings = cc.uncertainty_settings(cfg)
    assert settings["conditions"]["cadence_rpm"] == {"start": 5, "stop": 130, "step": 1}


def test_strings_from_nested_config_become_numbers():
    """`--config 'uncertainty={...}'` gives strings; the schema's types are restored."""
    cfg = load(merged({"uncertainty": {"monte_carlo": {"n_samples": "100000", "n_chunks": "8"},
                                       "sensitivity": {"conf_level": "0.9"}}}))
    mc = cfg["uncertainty"]["monte_carlo"]
    assert mc["n_samples"] == 100000 and isinstance(mc["n_samples"], int)
    assert mc["n_chunks"] == 8 and cfg["uncertainty"]["sensitivity"]["conf_level"] == 0.9
    assert cfg["uncertainty"]["inputs"] == "uncertainty_inputs.csv"  # strings stay strings


def test_empty_mirror_means_download(monkeypatch, tmp_path):
    """"" and null mean download mode: without $CYCLIMB_EXTERNAL_MIRROR no mirror resolves,
    and fetching a measured file requests its pinned public address into the cache (served
    here from the local copy) and checks its sha256."""
    import io as stdio

    from cyclimb.io import external

    shared = snakemake_env().get(external.MIRROR_ENV)
    if not shared:
        pytest.skip("no external-data mirror to serve the download (set CYCLIMB_EXTERNAL_MIRROR)")
    monkeypatch.delenv(external.MIRROR_ENV, raising=False)
    src = next(s for s in external.sources() if s.url)
    body = (REPO / shared / src.relative_path).read_bytes()
    requested = []

    def urlopen(url, timeout):
        requested.append(url)
        return stdio.BytesIO(body)

    monkeypatch.setattr(external.urllib.request, "urlopen", urlopen)
    for value in ("", None):
        cfg = load(merged({"external_mirror": value}))
        mirror = external.resolve_mirror(cfg["external_mirror"], root=REPO)
        assert mirror is None
        cache = tmp_path / repr(value)
        path = external.fetch(src.id, mirror=mirror, cache_dir=cache)
        assert requested[-1] == src.url and src.url.startswith("https://")
        assert path == cache / "external" / src.relative_path
        assert external.sha256(path) == src.sha256
    assert len(requested) == 2


def test_uncertainty_grids_come_from_the_sweep():
    cfg = load(merged(CI))
    uq = cc.uncertainty_settings(cfg)
    assert uq["n_angles"] == cfg["n_angles"]
    assert uq["conditions"]["cadence_rpm"] == CI["sweep"]["cadence_rpm"]
    assert uq["conditions"]["saddle_pct"] == CI["sweep"]["saddle_pct"]
    assert uq["conditions"]["accel_m_s2"] == CI["sweep"]["accel_m_s2"]
    assert uq["conditions"]["saddle_accel_m_s2"] == cfg["figures"]["accel_m_s2"]
    json.dumps(uq)  # what the rules pass on the command line


def test_sobol_default_height_reaches_every_option():
    """75 % is inside the range the check reports for every option and corner."""
    with pytest.raises(cc.ConfigError, match=r"every sampled option reaches (\d+\.\d+)-"):
        load(merged({"uncertainty": {"conditions": {"sobol_saddle_pct": 80}}}))
    load(merged({"uncertainty": {"conditions": {"sobol_saddle_pct": 75}}}))


def test_schema_and_cli_share_the_angle_bounds():
    from cyclimb.model.params import N_ANGLES_RANGE

    schema = yaml.safe_load(SCHEMA.read_text())
    n = schema["properties"]["n_angles"]
    assert (n["minimum"], n["maximum"]) == N_ANGLES_RANGE
    mc = schema["properties"]["uncertainty"]["properties"]["monte_carlo"]["properties"]
    assert mc["n_chunks"]["maximum"] == cc.MAX_CHUNKS
    sa = schema["properties"]["uncertainty"]["properties"]["sensitivity"]["properties"]
    assert sa["base_samples"]["maximum"] == cc.MAX_BASE_SAMPLES


# ---------------------------------------------------------------------- real snakemake -n
DOCUMENTED = [REPO / "config" / "config.yaml", REPO / "data" / "uncertainty_README.md"]


def _documented_config_commands():
    """The `--config 'uncertainty=...'` examples written in the config and the README."""
    text = "\n".join(p.read_text() for p in DOCUMENTED)
    return re.findall(r"--config '(uncertainty=\{.*?\})'", text)


def test_each_documenting_file_has_an_override():
    for path in DOCUMENTED:
        assert "--config 'uncertainty={" in path.read_text(), path
    assert len(_documented_config_commands()) >= len(DOCUMENTED)


@pytest.mark.parametrize("override", _documented_config_commands())
def test_documented_config_override_plans(workdir, override):
    proc = snakemake("-n", "--config", override, cwd=workdir)
    n = json.loads(override.split("=", 1)[1])["monte_carlo"]["n_chunks"]
    assert job_counts(proc.stdout)["uq_chunk"] == n * len(BASE["uncertainty"]["models"])


def test_readme_big_run_configfile_plans(workdir, tmp_path):
    """data/uncertainty_README.md: a big.yaml with a new monte_carlo block, on its own and
    with the SLURM profile and chunk groups."""
    readme = (REPO / "data" / "uncertainty_README.md").read_text()
    block = re.search(r"`(uncertainty: \{monte_carlo: \{.*?\}\})`", readme).group(1)
    assert "--configfile big.yaml" in readme
    big = workdir / "big.yaml"
    big.write_text(block + "\n")
    mc = yaml.safe_load(block)["uncertainty"]["monte_carlo"]
    proc = snakemake("-n", "--configfile", "big.yaml", cwd=workdir)
    assert job_counts(proc.stdout)["uq_chunk"] == mc["n_chunks"] * len(
        BASE["uncertainty"]["models"])
    slurm = re.search(r"\n    (snakemake .*?--profile profiles/slurm.*?)\n\n", readme, re.S)
    words = slurm.group(1).replace("\\\n", " ").split()
    assert words[0] == "snakemake" and "--group-components" in words
    proc = snakemake(*words[1:], "-n", cwd=workdir)
    assert job_counts(proc.stdout)["uq_chunk"] == mc["n_chunks"] * len(
        BASE["uncertainty"]["models"])
    big.unlink()


def test_empty_mirror_on_the_command_line_plans(workdir, tmp_path):
    """Download mode: `--config external_mirror=` passes one empty word to the steps that
    fetch the measured data (no mirror in the environment either)."""
    env = snakemake_env()
    shared = env.pop("CYCLIMB_EXTERNAL_MIRROR", None)
    if not shared:
        pytest.skip("no external-data mirror to copy (set CYCLIMB_EXTERNAL_MIRROR)")
    proc = snakemake("-n", "-p", "--config", "external_mirror=", "--forcerun", "measured_loads",
                     "published_study", "results/validation/consistent/measured_status.csv",
                     "results/validation/consistent/published_model_values.csv", cwd=workdir,
                     env=env)
    assert _jobs(proc.stdout, "measured")[0]["settings"]["mirror"] == ""
    assert _jobs(proc.stdout, "published")[0]["settings"]["mirror"] == ""
    some = tmp_path / "some_mirror"
    shutil.copytree(shared, some)
    env["CYCLIMB_EXTERNAL_MIRROR"] = str(some)  # the variable names the mirror
    proc = snakemake("-n", "-p", "--forcerun", "measured_loads",
                     "results/validation/consistent/measured_status.csv", cwd=workdir, env=env)
    assert _jobs(proc.stdout, "measured")[0]["settings"]["mirror"] == str(some)


@pytest.mark.parametrize("how", ["env", "config"])
@pytest.mark.parametrize("case", ["no_folder", "wrong_sha256", "missing_file"])
def test_a_bad_mirror_stops_snakemake_with_one_line(workdir, tmp_path, how, case):
    env = snakemake_env()
    shared = env.pop("CYCLIMB_EXTERNAL_MIRROR", None)
    if not shared:
        pytest.skip("no external-data mirror to copy (set CYCLIMB_EXTERNAL_MIRROR)")
    mirror = tmp_path / "mirror"
    if case != "no_folder":
        shutil.copytree(shared, mirror)
        target = mirror / "kautz1991" / "Kautz1991a.csv"
        if case == "missing_file":
            target.unlink()
        else:
            data = bytearray(target.read_bytes())
            data[10] ^= 1
            target.write_bytes(bytes(data))
    args = ["-n"]
    if how == "env":
        env["CYCLIMB_EXTERNAL_MIRROR"] = str(mirror)
    else:
        args += ["--config", f"external_mirror={mirror}"]
    proc = snakemake(*args, cwd=workdir, env=env, check=False)
    assert proc.returncode == 1
    assert "Traceback" not in proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    words = {"no_folder": "no such folder", "wrong_sha256": "does not match",
             "missing_file": "has no kautz1991/Kautz1991a.csv"}[case]
    assert len(lines) == 1 and words in lines[0] and str(mirror) in lines[0], proc.stderr
    assert ("$CYCLIMB_EXTERNAL_MIRROR" if how == "env" else "external_mirror") in lines[0]


@pytest.mark.parametrize("override,message", [
    ('sweep={"saddle_pct": [150, 100]}', "config sweep.saddle_pct[0]=150"),
    ('figures={"only": ["fig9_99"]}', "config figures.only[0]='fig9_99'"),
    ('uncertainty={"monte_carlo": {"n_chunks": 20000}}', "n_chunks=20000"),
    ('sweep={"cadence_rpm": {"start": 5, "stop": 130, "step": 0.000125}}',
     "config sweep.cadence_rpm: the sweep computes 1,000,001 cadences"),
])
def test_bad_value_stops_snakemake_with_one_line(workdir, override, message):
    before = sorted(p.relative_to(workdir) for p in workdir.rglob("*") if p.is_file())
    proc = snakemake("-n", "--config", override, cwd=workdir, check=False)
    assert proc.returncode == 1
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and message in lines[0], proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    after = sorted(p.relative_to(workdir) for p in workdir.rglob("*") if p.is_file()
                   and ".snakemake" not in p.parts)
    assert [p for p in after if p not in before] == []


def _jobs(stdout: str, step: str) -> list[dict]:
    """The JSON jobs of the printed shell commands (snakemake -p) that run ``step``."""
    jobs = []
    for line in stdout.splitlines():
        if f"cyclimb.app.pipeline {step} " in line:
            words = shlex.split(line.split(":", 1)[1].split(" > ")[0])
            jobs.append(json.loads(words[words.index(step) + 1]))
    assert jobs, f"no {step} job planned"
    return jobs


def test_report_rule_passes_the_effective_config_and_its_files(workdir):
    """The colophon's configuration is the one Snakemake merged: the Snakefile's
    config.yaml, then each --configfile, then --config (Snakemake 9 lists the
    --configfile files first in workflow.configfiles; the rule puts them in merge order)."""
    proc = snakemake("-n", "-p", "report/_build/report.pdf", "--configfile", "config/ci.yaml",
                     "--config", "n_angles=36", cwd=workdir)
    [job] = _jobs(proc.stdout, "report")
    config = job["settings"]["config"]
    assert job["settings"]["config_files"] == ["config/config.yaml", "config/ci.yaml", "--config"]
    assert config["n_angles"] == 36
    assert config["figures"]["only"] == CI["figures"]["only"]  # from ci.yaml
    assert config["sweep"]["cadence_rpm"] == CI["sweep"]["cadence_rpm"] != BASE["sweep"][
        "cadence_rpm"]
    # ci.yaml sets two uncertainty keys; the rest is config.yaml's, merged key by key
    assert config["uncertainty"]["monte_carlo"]["n_samples"] == 2000 != BASE["uncertainty"][
        "monte_carlo"]["n_samples"]
    assert config["uncertainty"]["monte_carlo"]["seed"] == BASE["uncertainty"]["monte_carlo"][
        "seed"]
    assert config["uncertainty"]["claims"] == BASE["uncertainty"]["claims"]
    [job] = _jobs(snakemake("-n", "-p", "report/_build/report.pdf", cwd=workdir).stdout,
                  "report")
    assert job["settings"]["config_files"] == ["config/config.yaml"]
    assert job["settings"]["config"]["sweep"] == BASE["sweep"]


# ------------------------------------------------------------------------ config files
CONFIG_FILES = {
    "missing": (None, "no such file"),
    "empty": ("", "is empty"),
    "comment_only": ("# nothing\n", "is empty"),
    "list": ("- a\n- b\n", "holds a list, not a mapping"),
    "scalar": ("42\n", "holds a single value (42), not a mapping"),
    "broken": ("sweep: [1,\n", "not valid YAML at line 2"),
    "tab": ("sweep:\n\t- 1\n", "not valid YAML at line 2"),
}


def _config_file(tmp_path, case):
    path = tmp_path / "my config.yaml"
    content = CONFIG_FILES[case][0]
    if content is not None:
        path.write_text(content)
    return path


@pytest.mark.parametrize("case", sorted(CONFIG_FILES))
def test_unusable_config_file_is_one_line_naming_it(tmp_path, case, capsys):
    path = _config_file(tmp_path, case)
    with pytest.raises(cc.ConfigError, match=re.escape(f"config file {path}: ")
                       + re.escape(CONFIG_FILES[case][1])):
        cc.read_config_file(path)
    assert cc.main(["-j2", "--configfile", str(path), "--forcerun", "report"]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"error: config file {path}: ") and err.count("\n") == 1


def test_make_unlock_step_refuses_a_bad_configfile_first(tmp_path, capsys, monkeypatch):
    from cyclimb.app import unlock

    monkeypatch.chdir(REPO)
    code = unlock.main(["--snakemake", "snakemake", "--configfile", "no/such.yaml"])
    assert code == 1
    assert capsys.readouterr().err == "make: error: config file no/such.yaml: no such file\n"


def test_configfile_arguments_in_every_spelling():
    argv = ["-j2", "--configfile", "a.yaml", "b.yaml", "-n", "--configfiles=c.yaml",
            "--config", "x=1", "--configfile", "d.yaml"]
    assert cc.configfile_args(argv) == ["a.yaml", "b.yaml", "c.yaml", "d.yaml"]
    assert cc.check_config_files(["--configfile", str(REPO / "config" / "ci.yaml")]) is None


@pytest.mark.parametrize("case", ["empty", "list", "broken"])
def test_unusable_default_config_stops_snakemake_with_one_line(workdir, tmp_path, case):
    cfg = workdir / "config" / "config.yaml"
    original = cfg.read_bytes()
    try:
        cfg.write_text(CONFIG_FILES[case][0])
        proc = snakemake("-n", cwd=workdir, check=False)
    finally:
        cfg.write_bytes(original)
    assert proc.returncode == 1
    assert "Traceback" not in proc.stdout + proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert lines == [f"error: config file config/config.yaml: {lines[0].split(': ', 2)[2]}"]
    assert CONFIG_FILES[case][1] in lines[0]


def test_default_studies_fit_and_the_limit_is_named():
    cfg = merged()
    sizes = cc.study_sizes(cfg)
    assert [k for k, _, _ in sizes] == ["sweep.cadence_rpm", "constant_power.cadence_rpm",
                                        "uncertainty.monte_carlo.n_samples"]
    assert max(b for _, _, b in sizes) < 200 * 2**20  # the default run: under 200 MiB each
    with pytest.raises(cc.ConfigError, match=r"more than the 1\.0 MiB a job may use here"):
        cc._check_sizes(cfg, limit=2**20)
