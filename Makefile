# cyclimb: the two commands are `make` (build the environment, run the pipeline) and
# `make test`. Everything is installed from environment/ into ./.venv; nothing is
# written to the user's home directory. `make help` lists the other targets.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := all
.DELETE_ON_ERROR:
MAKEFLAGS += --no-builtin-rules

PYTHON ?= python3
JOBS ?= 2
SNAKEMAKE_ARGS ?=
# make test skips the tests marked slow (the second clean pipeline run and its byte-for-byte
# comparison, property-based sweeps, SLURM, JupyterLab, the report in headless Chromium, the
# full report check); one clean run of the reduced pipeline (marked pipeline,
# config/ci.yaml) always runs, started in the background as the session starts so that the
# other tests run beside it (the kernel compiled once before it: tests/workflow/
# kernel_cache.py). make test PYTEST_ARGS='-m "not slow" -n 2 --dist loadfile' runs the
# other tests in two pytest-xdist workers beside that run, each taking whole test files
# (one worker starts the run, every worker waits for it). CI runs everything: make test
# PYTEST_ARGS= (see .ci/run). The markers by cost are listed in pyproject.toml; make test
# PYTEST_ARGS='-m "not slow and not pipeline and not subprocess"' runs only the
# in-process tests.
PYTEST_ARGS ?= -m "not slow"
LAB_ARGS ?=

VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings/overrides.json
REQUIREMENTS := environment/requirements.txt
REQUIREMENTS_IN := environment/requirements.in
REQUIREMENTS_TEST := environment/requirements-test.txt
REQUIREMENTS_SLURM := environment/requirements-slurm.txt
TEST_STAMP := $(VENV)/.installed-test
ENV_YML := environment/environment.yml
BINDER_REQUIREMENTS := binder/requirements.txt
KERNEL := cyclimb
# The installer of .venv: uv (a Rust installer from PyPI; it reads the same requirements
# files and installs the same pins, several times faster than pip: benchmarks/README.md)
# when it is on PATH, else this uv is bootstrapped into .venv with pip; INSTALLER=pip, or a
# failed bootstrap, installs with pip. uv is told to compile the installed modules to
# bytecode, as pip does by default: where PYTHONDONTWRITEBYTECODE is set (as on the
# development and CI machines) nothing else ever writes the .pyc files, and every process
# would compile numpy, pandas, matplotlib, papermill ... from source again (about 4 CPU-s
# per notebook job, 1.4 s per Snakemake start: benchmarks/README.md, "Fresh set-up").
INSTALLER ?= uv
UV_VERSION := 0.13.8

# Rules' shell commands (papermill, jupytext, ...) must find the venv's tools without
# the user activating it; the Jupyter kernel "cyclimb" lives inside the venv.
export PATH := $(abspath $(BIN)):$(PATH)

# requirements.txt was resolved on Python 3.11; refuse another interpreter early.
CHECK_PYTHON = $(PYTHON) -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' || { \
  echo "error: $(PYTHON) is not Python 3.11, which $(REQUIREMENTS) is locked for (make PYTHON=python3.11)" >&2; \
  exit 1; }

# After a kill (SIGKILL, power loss, a closed terminal) Snakemake leaves its lock in
# .snakemake/locks and marks the outputs of the jobs it was running as incomplete. Before
# running it, make removes a lock that no process in this folder holds any more
# (cyclimb.app.unlock: `snakemake --unlock`, or a message naming the processes still
# running and the command that stops them), and --rerun-incomplete runs the interrupted
# jobs again. It first checks the config files (config/config.yaml and each --configfile of
# SNAKEMAKE_ARGS): a missing, empty, broken or non-mapping one stops make with one line.
SNAKEMAKE := $(BIN)/snakemake --rerun-incomplete
UNLOCK_STALE := $(BIN)/python -m cyclimb.app.unlock --snakemake $(BIN)/snakemake $(SNAKEMAKE_ARGS)

.PHONY: all venv test report lab dry-run lint bench lock env-yml unlock clean distclean help

all: $(STAMP) ## build .venv if needed, then run the whole pipeline (snakemake -j JOBS)
	@$(UNLOCK_STALE)
	$(SNAKEMAKE) -j$(JOBS) $(SNAKEMAKE_ARGS)

unlock: $(STAMP) ## remove the lock a killed snakemake left (only if none runs in this folder)
	@$(UNLOCK_STALE)

venv: $(STAMP) ## only build .venv (requirements.txt with uv or pip, cyclimb editable, kernel "cyclimb")

# `install ARGS` in a recipe: `uv pip install --compile-bytecode --python .venv/bin/python ARGS` or
# `.venv/bin/python -m pip install ARGS`, as INSTALLER and the bootstrap decide (above).
define USE_INSTALLER
installer=pip; \
if [ "$(INSTALLER)" = uv ]; then \
  command -v uv >/dev/null 2>&1 || $(BIN)/python -m pip install -q uv==$(UV_VERSION) \
    || echo "uv==$(UV_VERSION) could not be installed: installing with pip" >&2; \
  if command -v uv >/dev/null 2>&1; then installer=uv; fi; \
fi; \
if [ $$installer = uv ]; then install() { echo "uv pip install --compile-bytecode --python $(BIN)/python $$*"; \
  uv pip install --compile-bytecode --python $(BIN)/python "$$@"; }; \
else install() { echo "$(BIN)/python -m pip install $$*"; $(BIN)/python -m pip install "$$@"; }; fi;
endef

$(STAMP): $(REQUIREMENTS) pyproject.toml
	@$(CHECK_PYTHON)
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	@$(USE_INSTALLER) \
	install -r $(REQUIREMENTS); \
	install --no-deps -e .
	$(BIN)/python -m ipykernel install --sys-prefix --name $(KERNEL) --display-name "Python (cyclimb)"
	touch $@

# The test and lint tools (pytest, hypothesis, ruff, import-linter, snakefmt, selenium,
# biorbd, and the SLURM executor of requirements-slurm.txt) on top of the lock; redone when
# one of the files or .venv changes, otherwise a no-op.
$(TEST_STAMP): $(REQUIREMENTS_TEST) $(REQUIREMENTS_SLURM) $(REQUIREMENTS) $(STAMP)
	@$(USE_INSTALLER) \
	install -r $(REQUIREMENTS_TEST)
	touch $@

test: $(STAMP) $(TEST_STAMP) ## run the tests not marked slow (PYTEST_ARGS= runs all of them)
	$(BIN)/pytest $(PYTEST_ARGS)

$(LAB_SETTINGS): $(STAMP)
	$(BIN)/jupytext-config --settings-file $@ set-default-viewer python

lab: $(STAMP) $(LAB_SETTINGS) ## JupyterLab on notebooks/ (the .py sources open as notebooks)
	$(BIN)/jupyter lab --ServerApp.root_dir=notebooks \
	  --MappingKernelManager.default_kernel_name=$(KERNEL) \
	  $(if $(filter 0,$(shell id -u)),--allow-root) $(LAB_ARGS)

report: $(STAMP) ## rebuild the HTML and PDF report (only what changed is rebuilt)
	@$(UNLOCK_STALE)
	$(SNAKEMAKE) -j$(JOBS) report $(SNAKEMAKE_ARGS)

dry-run: $(STAMP) ## show what the pipeline would run (snakemake -n)
	@$(BIN)/python -m cyclimb.app.config_check $(SNAKEMAKE_ARGS)
	$(SNAKEMAKE) -n -j$(JOBS) $(SNAKEMAKE_ARGS)

lint: $(STAMP) $(TEST_STAMP) ## ruff, import-linter, snakemake --lint and snakefmt --check (runs all, fails if any fails)
	status=0; \
	$(BIN)/ruff check cyclimb tests || status=1; \
	$(BIN)/lint-imports || status=1; \
	$(BIN)/snakemake --lint || status=1; \
	$(BIN)/snakefmt --check Snakefile workflow/ || status=1; \
	exit $$status

bench: $(STAMP) ## every benchmark, before/after against issue 26's start (benchmarks/run_all.py)
	$(BIN)/python benchmarks/run_all.py

# Re-resolve the lock from requirements.in in a throwaway venv, so nothing installed by
# hand in .venv leaks into it; then regenerate environment.yml from the new lock.
lock: ## rebuild environment/requirements.txt (and environment.yml, binder/requirements.txt) from requirements.in
	@$(CHECK_PYTHON)
	tmp=$$(mktemp -d /tmp/cyclimb-lock.XXXXXX); \
	trap 'rm -rf "$$tmp"' EXIT; \
	$(PYTHON) -m venv "$$tmp/venv"; \
	"$$tmp/venv/bin/python" -m pip install -r $(REQUIREMENTS_IN) -e .; \
	{ echo "# Pinned, resolved environment for cyclimb (Python 3.11). Generated by 'make lock' from"; \
	  echo "# environment/requirements.in with pip freeze; install with pip install -r environment/requirements.txt"; \
	  "$$tmp/venv/bin/python" -m pip freeze --exclude-editable; } > "$$tmp/requirements.txt"; \
	mv "$$tmp/requirements.txt" $(REQUIREMENTS)
	$(MAKE) --no-print-directory env-yml
	@echo "updated $(REQUIREMENTS), $(ENV_YML) and $(BINDER_REQUIREMENTS); review with git diff, then make (rebuilds .venv); $(REQUIREMENTS_TEST) is pinned by hand: make test says if it no longer installs beside the new lock"

# environment.yml and binder/requirements.txt are generated, never edited: every == pin of
# requirements.txt, under pip: in environment.yml plus the package itself (-e .. is relative
# to environment/, where conda runs pip); binder/requirements.txt is the pins alone (Binder's
# repo2docker installs it, then binder/postBuild installs the package and the kernel).
define ENV_YML_SCRIPT
import pathlib
req = pathlib.Path("$(REQUIREMENTS)")
pins = [line.strip() for line in req.read_text().splitlines()
        if line.strip() and not line.lstrip().startswith("#")]
lines = [
    "# Conda environment for cyclimb (conda, mamba). GENERATED, do not edit: run",
    "#   make env-yml",
    "# (make lock also runs it), which copies every == pin of environment/requirements.txt",
    "# below; tests/workflow/test_environment.py checks that the two files agree.",
    "# Use: conda env create -f environment/environment.yml && conda activate cyclimb",
    "#      python -m ipykernel install --sys-prefix --name cyclimb --display-name 'Python (cyclimb)'",
    "#      snakemake -j2",
    "name: cyclimb",
    "channels:",
    "  - conda-forge",
    "dependencies:",
    "  - python=3.11",
    "  - pip",
    "  - pip:",
]
lines += [f"      - {pin}" for pin in pins]
lines += ["      - -e ..", ""]
pathlib.Path("$(ENV_YML)").write_text("\n".join(lines))
print(f"wrote $(ENV_YML): {len(pins)} pins from $(REQUIREMENTS)")
binder = [
    "# Binder (repo2docker) installs this with pip. GENERATED, do not edit: run make env-yml",
    "# (make lock also runs it), which copies every == pin of environment/requirements.txt;",
    "# tests/workflow/test_compendium.py checks that the two files agree. binder/postBuild",
    "# then installs the package and the cyclimb kernel; binder/runtime.txt picks Python 3.11.",
]
pathlib.Path("$(BINDER_REQUIREMENTS)").write_text("\n".join(binder + pins + [""]))
print(f"wrote $(BINDER_REQUIREMENTS): {len(pins)} pins from $(REQUIREMENTS)")
endef
export ENV_YML_SCRIPT

env-yml: ## regenerate environment/environment.yml and binder/requirements.txt from requirements.txt
	$(PYTHON) -c "$$ENV_YML_SCRIPT"

clean: ## remove pipeline outputs (results/, logs/, figures/*/, report/_build, .snakemake/); keeps .venv
	rm -rf results/ logs/ report/_build/ .snakemake/ figures/index.csv
	find figures -mindepth 1 -maxdepth 1 -type d -exec rm -rf {} + 2>/dev/null || true

distclean: clean ## clean, and also remove .venv and the download cache .cache/
	rm -rf $(VENV) .cache/

help: ## list the targets
	@echo "cyclimb: make [target] [JOBS=$(JOBS)] [PYTHON=$(PYTHON)] [SNAKEMAKE_ARGS=...] [PYTEST_ARGS=...]"
	@grep -E '^[a-zA-Z_-]+:.*## ' $(firstword $(MAKEFILE_LIST)) | \
	  awk 'BEGIN {FS = ":.*## "}; {printf "  %-10s %s\n", $$1, $$2}'
