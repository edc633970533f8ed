"""The pipeline configuration after its JSON schema: what a schema cannot check.

Before Snakemake reads a config file, :func:`check_config_files` (the ``Snakefile`` for
``config/config.yaml``; ``make``, through :mod:`cyclimb.app.unlock`, for each
``--configfile``) refuses a missing, empty, broken or non-mapping file with one line naming
it. The ``Snakefile`` then calls :func:`load`: :func:`cyclimb.app.config_schema.coerce`
(strings of a nested ``--config`` read as the schema's types), a check that every number is
finite (NaN passes ``minimum``/``maximum``), :func:`cyclimb.app.config_schema.validate` against
``workflow/schemas/config.schema.yaml``, then :func:`check`: what passes every bound and
still goes wrong. A cadence grid whose start is not below its stop, whose step does not end
on the stop or leaves fewer than two points; saddle heights below the crank circle or
outside every configured model's reachable range (Table 4.1 rider, the models' default
options); figure conditions the sweep does not compute; figure ids not in
``data/figures.csv``; an explorer page model that is not configured; a report diagram
height the consistent model cannot close; a Sobol reference height that some sampled option
cannot close; sample counts that are not powers of 2; more chunk jobs than
:data:`MAX_CHUNKS`. Every mapping is read by key, never by position. The first problem
raises :class:`ConfigError` with one line naming the key, its value and what is allowed.

:func:`uncertainty_settings` gives the settings the uncertainty rules pass on, with the
grids the thesis shares between the sweeps and the uncertainty study (cadence grid,
accelerations, saddle heights, crank angles, the families' acceleration) taken from
``sweep``, ``n_angles`` and ``figures`` instead of being written twice.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path

from cyclimb.app.config_schema import ConfigError, coerce, fail, show, validate

__all__ = ["MAX_BASE_SAMPLES", "MAX_CHUNKS", "ConfigError", "check", "check_config_files",
           "coerce", "config_grid", "configfile_args", "figure_ids", "load", "read_config_file",
           "uncertainty_settings", "validate"]

MAX_CHUNKS = 1000
"""Most Monte Carlo chunk jobs per model. Snakemake plans every job at start-up: a dry run
with 1000 chunks for each of the two models (2036 jobs) costs about 8 s of CPU, against
about 4 s for the default 4 chunks (44 jobs), where 20,000 chunks would plan 40,007 jobs.
10^6 samples in 1000 chunks are 1000 samples per job."""

MAX_BASE_SAMPLES = 1 << 16
"""Largest Saltelli base sample (2^16: 1,376,256 model runs, 983 s and 1.5 GiB in
benchmarks/README.md); the schema states the same maximum."""


# --------------------------------------------------------------------------- 1. files
def read_config_file(path: str | Path) -> dict:
    """The mapping a config file holds; a file Snakemake cannot use raises one line.

    Raises
    ------
    ConfigError
        ``config file <path>: ...`` naming what is wrong: missing, a folder, unreadable,
        not valid YAML (with its line), empty, or not a mapping of keys (a list, a scalar).
    """
    import yaml

    path = Path(path)
    head = f"config file {path}"
    if not path.exists():
        raise ConfigError(f"{head}: no such file")
    if not path.is_file():
        raise ConfigError(f"{head}: not a file")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise ConfigError(f"{head}: cannot be read ({' '.join(str(err).split())})") from None
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(err, "problem", None) or type(err).__name__
        raise ConfigError(f"{head}: not valid YAML{where} ({problem})") from None
    if value is None or value == {}:
        raise ConfigError(f"{head}: is empty; it must hold keys such as those of "
                          f"config/config.yaml")
    if not isinstance(value, Mapping):
        kind = "a list" if isinstance(value, list) else f"a single value ({value!r:.40})"
        raise ConfigError(f"{head}: holds {kind}, not a mapping of keys such as those of "
                          f"config/config.yaml")
    return dict(value)


def configfile_args(argv: Sequence[str]) -> list[str]:
    """The files of ``--configfile`` / ``--configfiles`` in Snakemake arguments."""
    files, taking = [], False
    for arg in argv:
        name, eq, value = arg.partition("=")
        if name in ("--configfile", "--configfiles"):
            taking = not eq
            if eq:
                files.append(value)
        elif taking and not arg.startswith("-"):
            files.append(arg)
        else:
            taking = False
    return files


def check_config_files(argv: Sequence[str] = (),
                       default: str | Path | None = "config/config.yaml") -> None:
    """:func:`read_config_file` of ``default`` (unless None) and of every ``--configfile``
    in ``argv``."""
    for path in [*([default] if default is not None else []), *configfile_args(argv)]:
        read_config_file(path)


def main(argv=None) -> int:
    """``python -m cyclimb.app.config_check [SNAKEMAKE ARGS...]``: check the config files
    (``config/config.yaml`` and each ``--configfile``) before Snakemake reads them; one line
    and exit status 1 for the first one it cannot use."""
    import sys

    try:
        check_config_files(list(sys.argv[1:] if argv is None else argv))
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    return 0


# --------------------------------------------------------------------------- 2. check
def _finite(value, key: str) -> None:
    """Every number in ``value`` is finite (YAML's .nan and .inf pass a schema's bounds)."""
    if isinstance(value, bool):
        return
    if isinstance(value, float) and not math.isfinite(value):
        fail(key, value, "not a finite number")
    if isinstance(value, Mapping):
        for k, v in value.items():
            _finite(v, f"{key}.{k}" if key else str(k))
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            _finite(v, f"{key}[{i}]")


def config_grid(grid: Mapping, key: str = "sweep.cadence_rpm"):
    """Values of a config grid given by name (``start``, ``stop``, ``step``).

    :func:`cyclimb.studies.sweeps.grid` with the keys read by name, so the order of
    the keys in the YAML does not matter; its errors become :class:`ConfigError` naming
    ``key``.
    """
    from cyclimb.studies.sweeps import grid as grid_of

    missing = [k for k in ("start", "stop", "step") if k not in grid]
    if missing:
        fail(key, dict(grid), f"needs the keys start, stop, step (missing {', '.join(missing)})")
    try:
        return grid_of(start=grid["start"], stop=grid["stop"], step=grid["step"])
    except ValueError as err:
        fail(key, dict(grid), str(err))


def _reach_text(ranges: Mapping) -> str:
    return ", ".join(f"{m}: {r}" for m, r in ranges.items())


class _Reach:
    """Whether the linkage closes at a saddle height, for the Table 4.1 rider or another.

    :meth:`closes` evaluates the closure condition at one height (cheap: the check runs at
    every Snakemake start); :meth:`range` scans all heights, only for an error message.
    """

    def __init__(self, n_angles: int):
        import numpy as np

        from cyclimb.model import geometry, reach
        from cyclimb.model.params import thesis_bike, thesis_rider, with_values

        self.geometry, self.reach = geometry, reach
        self.rider, self.bike, self.with_values = thesis_rider(), thesis_bike(), with_values
        self.n_angles = n_angles
        self.q1 = np.arange(n_angles) * (2.0 * np.pi / n_angles)

    def range(self, model, opts, rider=None, bike=None):
        """:func:`cyclimb.model.usable_saddle`: the range ``cyclimb reach`` states."""
        from cyclimb.model import usable_saddle

        return usable_saddle(model, opts, rider or self.rider, bike or self.bike,
                             n_angles=self.n_angles)

    def closes(self, model, opts, pct, rider=None, bike=None) -> bool:
        rider, bike = rider or self.rider, bike or self.bike
        seg = self.geometry(rider, bike, opts)
        try:
            l_y = self.reach.hip_height(pct, L=seg.L, l_x=bike.l_x, l_c=bike.l_c,
                                        saddle_definition=opts.saddle_definition)
        except self.reach.SaddleHeightUnreachable:
            return False
        ok = self.reach.closes(model, self.q1, l_c=bike.l_c, l_f=seg.l_f, l_s=seg.l_s,
                               l_t=seg.l_t, l_x=bike.l_x, l_y=l_y, opts=opts)
        return bool(ok.all())

    def lowest(self, opts, rider=None, bike=None) -> float:
        rider, bike = rider or self.rider, bike or self.bike
        seg = self.geometry(rider, bike, opts)
        return float(self.reach.crank_circle_saddle_pct(
            L=seg.L, l_c=bike.l_c, l_x=bike.l_x, saddle_definition=opts.saddle_definition))


def _check_saddle_heights(config, reach) -> None:
    from cyclimb.model.params import Options

    defaults = {m: Options().resolve(m) for m in config["models"]}
    lowest = max(reach.lowest(o) for o in defaults.values())
    heights = [(f"sweep.saddle_pct[{i}]", float(v))
               for i, v in enumerate(config["sweep"]["saddle_pct"])]
    heights.append(("figures.saddle_pct", float(config["figures"]["saddle_pct"])))
    for key, pct in heights:
        if pct < lowest:
            ranges = {m: reach.range(m, o) for m, o in defaults.items()}
            fail(key, pct, f"below the crank circle: the saddle must be higher above the "
                            f"crank axis than the crank is long (l_y > l_c), at least "
                            f"{lowest:.2f} % for the Table 4.1 rider (reachable: "
                            f"{_reach_text(ranges)})")
        if not any(reach.closes(m, o, pct) for m, o in defaults.items()):
            ranges = {m: reach.range(m, o) for m, o in defaults.items()}
            fail(key, pct, f"no model of config models can close the linkage there "
                            f"(reachable: {_reach_text(ranges)})")


def _check_choices(config) -> None:
    """Values that must name one of the configured models."""
    page = config["explore"]["page_model"]
    if page not in config["models"]:
        fail("explore.page_model", page, f"choose one of models {show(config['models'])}")


def _check_diagram(config, reach) -> None:
    """The report's linkage diagram is drawn under the consistent model's default reading."""
    from cyclimb.model.params import Options

    pct = float(config["report"]["diagram_saddle_pct"])
    opts = Options().resolve("consistent")
    if pct < reach.lowest(opts) or not reach.closes("consistent", opts, pct):
        fail("report.diagram_saddle_pct", pct, f"the consistent model (the diagram's) cannot "
             f"close the linkage there (reachable: {reach.range('consistent', opts)})")


def _check_figures(config, figure_ids) -> None:
    fig, sweep = config["figures"], config["sweep"]
    if float(fig["saddle_pct"]) not in [float(v) for v in sweep["saddle_pct"]]:
        fail("figures.saddle_pct", fig["saddle_pct"],
              f"the figures are drawn from the sweep: choose one of sweep.saddle_pct "
              f"{show(sweep['saddle_pct'])}")
    for other in ("profile_accel_m_s2", "accel_m_s2"):
        if float(fig["accel_m_s2"]) not in [float(v) for v in sweep[other]]:
            fail("figures.accel_m_s2", fig["accel_m_s2"],
                  f"the figures are drawn from the sweep: choose one of sweep.{other} "
                  f"{show(sweep[other])}")
    if "formats" in fig and "png" not in fig["formats"]:
        fail("figures.formats", fig["formats"], "must include png: the report shows the PNG "
             "files (add pdf or svg for vector copies)")
    known = set(figure_ids)
    for i, fid in enumerate(fig.get("only") or []):
        if known and fid not in known:
            fail(f"figures.only[{i}]", fid, "not a figure id of data/figures.csv")


def _uq_inputs(name) -> tuple[dict, dict]:
    """``({name: (low, high)}, {name: choices})`` of the uniform and discrete inputs in
    ``data/<name>`` (the uncertainty input table)."""
    import csv

    from cyclimb import io

    path = io.data_dir() / name
    if not path.is_file():
        fail("uncertainty.inputs", name, f"no such file {path}")
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    spans, choices = {}, {}
    for row in rows:
        if row.get("distribution") == "uniform":
            low, high = (float(p) for p in row["parameters"].split("|"))
            spans[row["name"]] = (low, high)
        elif row.get("distribution") == "discrete":
            choices[row["name"]] = tuple(row["parameters"].split("|"))
    return spans, choices


def _sampled_options(model, choices, fixed) -> list:
    """Resolved options of ``model`` over the sampled choices of the options that move the
    reachable range (saddle reading, foot reference, printed quadratic constant)."""
    from cyclimb.model.params import option_grid

    names = ("saddle_definition", "foot_reference", "quadratic_constant")
    return option_grid(model, names, {**choices, **{n: (v,) for n, v in fixed.items()}})


def _check_sobol_height(config, reach) -> None:
    """Every option combination the Sobol analysis samples must close at its height.

    Checked at the Table 4.1 rider and at the four corners of the sampled rider height H and
    hip offset l_x (``uncertainty.inputs``), the inputs that move the reachable range; the
    sensitivity step refuses any remaining sample that cannot close.
    """
    import itertools

    uq = config["uncertainty"]
    pct = float(uq["conditions"]["sobol_saddle_pct"])
    spans, choices = _uq_inputs(uq["inputs"])
    H, l_x = reach.rider.H, reach.bike.l_x
    corners = [(H, l_x), *itertools.product(spans.get("H", (H,)), spans.get("l_x", (l_x,)))]
    key = "uncertainty.conditions.sobol_saddle_pct"
    for model in uq["models"]:
        fixed = (uq["sensitivity"].get("fixed") or {}).get(model) or {}
        combos = _sampled_options(model, choices, fixed)
        cases = [(o, reach.with_values(reach.rider, H=h), reach.with_values(reach.bike, l_x=x))
                 for o, (h, x) in itertools.product(combos, corners)]
        failing = [(o, r, b) for o, r, b in cases
                   if pct < reach.lowest(o, r, b) or not reach.closes(model, o, pct, r, b)]
        if not failing:
            continue
        lo, hi = -math.inf, math.inf
        for o, r, b in cases:  # the heights every case reaches, for the message
            rng = reach.range(model, o, r, b)
            if not rng.intervals:
                lo, hi = math.inf, -math.inf
                break
            lo = max(lo, rng.intervals[0][0], reach.lowest(o, r, b))
            hi = min(hi, rng.intervals[-1][1])
        o, r, b = failing[0]
        common = f"{lo:.2f}-{hi:.2f} %" if lo <= hi else "none"
        fail(key, pct, f"model {model} with saddle_definition={o.saddle_definition}, "
                        f"foot_reference={o.foot_reference} cannot close the linkage there "
                        f"at H={r.H:g} m, l_x={b.l_x:g} m (reachable "
                        f"{reach.range(model, o, r, b)}); every sampled option reaches "
                        f"{common}")


def _check_uncertainty(config) -> None:
    from cyclimb.model.params import OPTION_CHOICES

    uq = config["uncertainty"]
    mc, sa = uq["monte_carlo"], uq["sensitivity"]
    if mc["n_chunks"] > MAX_CHUNKS:
        fail("uncertainty.monte_carlo.n_chunks", mc["n_chunks"],
              f"at most {MAX_CHUNKS} chunk jobs per model")
    if mc["n_chunks"] > mc["n_samples"]:
        fail("uncertainty.monte_carlo.n_chunks", mc["n_chunks"],
              f"more chunks than samples ({mc['n_samples']}) leaves chunks empty")
    n = sa["base_samples"]
    if n < 2 or n & (n - 1):
        fail("uncertainty.sensitivity.base_samples", n,
              "the Saltelli design needs a power of 2 (e.g. 1024)")
    if n > MAX_BASE_SAMPLES:
        fail("uncertainty.sensitivity.base_samples", n, f"at most {MAX_BASE_SAMPLES}")
    for model, values in (sa.get("fixed") or {}).items():
        for name, value in (values or {}).items():
            if value not in OPTION_CHOICES[name]:
                fail(f"uncertainty.sensitivity.fixed.{model}.{name}", value,
                      f"choose one of {', '.join(OPTION_CHOICES[name])}")
    for name in ("recreation_saddle_pct", "competition_saddle_pct"):
        lo, hi = uq["claims"][name]
        if lo > hi:
            fail(f"uncertainty.claims.{name}", [lo, hi], "the first height must not exceed "
                                                          "the second")


BYTES_PER_CONDITION_ANGLE = 400
"""Peak memory of a sweep job per condition (cadence x acceleration x saddle height) and
crank angle [bytes]: 315 measured on the development machine (a 1,260-cadence sweep of 6
accelerations, 7 heights and 72 angles peaked 1,031 MiB above a 126-cadence one, i.e. per
3.43 M added condition-angles; the tidy per-angle table holds about 40 float columns),
rounded up."""

BYTES_PER_SAMPLE = 1000
"""Memory of one Monte Carlo sample in the merge job [bytes]: its record is 472 bytes (59
fields), held twice while the chunks are concatenated, rounded up."""


def memory_limit() -> int:
    """Bytes one job may use: half the machine's physical memory (``snakemake -j2`` runs two
    jobs at once; the rest is for the system)."""
    import os

    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // 2
    except (ValueError, OSError, AttributeError):
        return 8 << 30


def _size(n_bytes: float) -> str:
    for unit, scale in (("TiB", 1 << 40), ("GiB", 1 << 30), ("MiB", 1 << 20)):
        if n_bytes >= scale:
            return f"{n_bytes / scale:.1f} {unit}"
    return f"{n_bytes / 1024:.1f} KiB"


def study_sizes(config: Mapping) -> list[tuple[str, str, float]]:
    """Each study's estimated peak memory: ``(key, what, bytes)``, ``key`` the config key
    with the largest factor (the one to reduce).

    The sweep (and each reading of the reading sweeps, one at a time): cadences (the grid
    and ``profile_rpm``) x accelerations x saddle heights x crank angles x
    :data:`BYTES_PER_CONDITION_ANGLE`; the constant-power study likewise over its grid,
    heights and power factors; the Monte Carlo merge: samples x :data:`BYTES_PER_SAMPLE`.
    """
    sweep, angles = config["sweep"], int(config["n_angles"])
    grid = config_grid(sweep["cadence_rpm"])
    n_rpm = len(set(float(v) for v in grid) | {float(v) for v in sweep["profile_rpm"]})
    factors = {"sweep.cadence_rpm": n_rpm, "sweep.accel_m_s2": len(sweep["accel_m_s2"]),
               "sweep.saddle_pct": len(sweep["saddle_pct"]), "n_angles": angles}
    out = [_product("sweep", factors, "cadences", "accelerations", "saddle heights",
                    "crank angles")]
    cp = config.get("constant_power")
    if cp:
        factors = {"constant_power.cadence_rpm":
                   len(config_grid(cp["cadence_rpm"], "constant_power.cadence_rpm")),
                   "constant_power.saddle_pct": len(cp.get("saddle_pct", [])) or 1,
                   "constant_power.power_factors": len(cp.get("power_factors", [])) or 1,
                   "n_angles": angles}
        out.append(_product("constant-power study", factors, "cadences", "saddle heights",
                            "power factors", "crank angles"))
    n = int(config["uncertainty"]["monte_carlo"]["n_samples"])
    out.append(("uncertainty.monte_carlo.n_samples",
                f"the Monte Carlo merge holds {n:,} samples", float(n) * BYTES_PER_SAMPLE))
    return out


def _product(study, factors, *words):
    count = math.prod(factors.values())
    key = max(factors, key=factors.get)
    what = " x ".join(f"{v:,} {w}" for v, w in zip(factors.values(), words, strict=True))
    return key, f"the {study} computes {what} = {count:,} condition-angles", \
        float(count) * BYTES_PER_CONDITION_ANGLE


def _check_sizes(config, limit: int | None = None) -> None:
    """Refuse a study whose estimated memory (:func:`study_sizes`) exceeds the limit."""
    limit = memory_limit() if limit is None else limit
    for key, what, n_bytes in study_sizes(config):
        if n_bytes > limit:
            raise ConfigError(
                f"config {key}: {what}, about {_size(n_bytes)} of memory, more than the "
                f"{_size(limit)} a job may use here (half of this machine's memory); make "
                f"{key} smaller (nothing was run; existing results are unchanged)")


def _check_mirror(config, root: Path) -> None:
    """The measured-data mirror, however given (config ``external_mirror``, else
    ``$CYCLIMB_EXTERNAL_MIRROR``), is a folder holding every file with its sha256."""
    import os

    from cyclimb.io import external

    value = config.get("external_mirror")
    if value and not (root / value).is_dir():
        fail("external_mirror", value, f"no such folder {root / value}; use \"\" to "
                                        f"download the files")
    env = os.environ.get(external.MIRROR_ENV, "").strip()
    if not value and not env:
        return  # download (offline: the validation says it was skipped)
    given = "config external_mirror" if value else f"${external.MIRROR_ENV}"
    mirror = external.resolve_mirror(value, root=root)
    try:
        external.check_mirror(mirror, given_as=given)
    except external.MirrorError as err:
        raise ConfigError(str(err)) from None


def check(config: Mapping, *, figure_ids: Sequence[str] = (), root: str | Path = ".") -> None:
    """Raise :class:`ConfigError` (one line) at the first value the pipeline cannot use.

    Parameters
    ----------
    config : mapping
        The configuration after schema validation.
    figure_ids : sequence of str
        Ids of ``data/figures.csv`` (``figures.only`` must name some of them).
    root : path
        The project folder (``external_mirror`` is relative to it).
    """
    _finite(dict(config), "")
    for key in ("profile_rpm", "profile_accel_m_s2", "accel_m_s2", "saddle_pct",
                "friction_coeff"):
        values = [float(v) for v in config["sweep"][key]]
        if len(set(values)) != len(values):
            fail(f"sweep.{key}", config["sweep"][key], "lists a value twice")
    config_grid(config["sweep"]["cadence_rpm"])
    if "constant_power" in config:
        config_grid(config["constant_power"]["cadence_rpm"], "constant_power.cadence_rpm")
    for name in ("cadence_rpm", "power_W", "unstated_power_W", "crank_length_mm"):
        if name in config.get("published", {}):
            config_grid(config["published"][name], f"published.{name}")
    _check_figures(config, figure_ids)
    _check_choices(config)
    _check_uncertainty(config)
    _check_sizes(config)
    _check_mirror(config, Path(root))
    reach = _Reach(int(config["n_angles"]))
    _check_saddle_heights(config, reach)
    _check_diagram(config, reach)
    _check_sobol_height(config, reach)


def figure_ids(registry_csv: str | Path) -> list[str]:
    """The ``figure`` column of the registry ``data/figures.csv`` (read without pandas)."""
    import csv

    try:
        with open(registry_csv, newline="") as fh:
            return [row["figure"] for row in csv.DictReader(fh)]
    except (OSError, KeyError, csv.Error) as err:
        raise ConfigError(f"{registry_csv}: cannot read the figure registry "
                          f"({type(err).__name__}: {err})") from None


def load(config: dict, schema_path: str | Path, registry_csv: str | Path, *,
         root: str | Path = ".") -> dict:
    """Coerce, validate and check ``config`` in place (the ``Snakefile`` calls this).

    Raises
    ------
    ConfigError
        One line naming the first bad key and value.
    """
    import yaml

    with open(schema_path) as fh:
        schema = yaml.safe_load(fh)
    fixed = coerce(config, schema)
    config.clear()
    config.update(fixed)
    _finite(config, "")  # first: NaN passes the schema's bounds, inf fails them obscurely
    validate(config, schema)
    ids = figure_ids(registry_csv)
    try:
        check(config, figure_ids=ids, root=root)
    except ConfigError:
        raise
    except (ValueError, OSError) as err:  # a data table the check reads (Table 4.1, ...)
        raise ConfigError(" ".join(str(err).split())) from None
    return config


# --------------------------------------------------------------------------- 3. derive
def uncertainty_settings(config: Mapping) -> dict:
    """The settings of the uncertainty steps: ``config['uncertainty']`` plus shared grids.

    Returns a new dict with ``n_angles`` and, under ``conditions``, ``cadence_rpm``
    (``sweep.cadence_rpm``), ``accel_m_s2`` (``sweep.accel_m_s2``), ``saddle_pct``
    (``sweep.saddle_pct``), ``saddle_accel_m_s2`` and ``cadence_accel_m_s2``
    (``figures.accel_m_s2``: Figs 4.36 and 4.41-4.64 state no acceleration, the figures'
    default is used for both), as :func:`cyclimb.studies.uncertainty.conditions_from_config`
    reads them.
    """
    uq = config["uncertainty"]
    grid = config["sweep"]["cadence_rpm"]
    conditions = dict(uq["conditions"])
    conditions.update(
        cadence_rpm={k: grid[k] for k in ("start", "stop", "step")},
        accel_m_s2=list(config["sweep"]["accel_m_s2"]),
        saddle_pct=list(config["sweep"]["saddle_pct"]),
        saddle_accel_m_s2=config["figures"]["accel_m_s2"],
        cadence_accel_m_s2=config["figures"]["accel_m_s2"],
    )
    return {**uq, "n_angles": config["n_angles"], "conditions": conditions}


if __name__ == "__main__":
    raise SystemExit(main())
