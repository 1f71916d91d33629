# BrakeByWire: top-level entry points. Each target sets up what it needs the first time.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: all test imports fmus optimize figures bench soak diagrams vehicle reproduce records ssp closed-loops guide docs clean distclean venv system-packages test-packages compliance mutation

all: fmus

# Virtual environment with the pinned packages of pyproject.toml; rebuilt when that file changes.
$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[test,docs]'
	touch $@

venv: $(STAMP)

# The tests use the FMUs `make fmus` writes (the fast closed loop and the optimization run on them).
# TEST_WORKERS pytest processes (pytest-xdist), a test file per process at a time (--dist loadfile):
# a file's fixtures (FMU builds, the reference runs) are made once, in the process that runs it, and
# the tests that check process-wide state (memory, descriptors, temporary files) keep theirs private.
TEST_WORKERS ?= 2
test: $(STAMP) system-packages test-packages fmus
	$(PY) -m pytest -n $(TEST_WORKERS) --dist loadfile

# The architecture's import contracts (pyproject.toml's [tool.importlinter]; also a test of make test).
imports: $(STAMP)
	PYTHONPATH=tests $(VENV)/bin/lint-imports

# PLATFORMS: the embedded back end's binaries (linux64, win64). Given on the command line (or in the
# environment) it is remembered in .platforms for the next make; otherwise the remembered value, else both.
PLATFORMS_FILE := .platforms
ifneq ($(filter command line environment,$(origin PLATFORMS)),)
$(shell echo '$(PLATFORMS)' > $(PLATFORMS_FILE))
else
ALL_PLATFORMS := linux64,win64
PLATFORMS := $(or $(shell cat $(PLATFORMS_FILE) 2>/dev/null),$(ALL_PLATFORMS))
endif

# Debian packages, installed only when missing (needs root and apt; CI runs as root on a fresh machine):
# the mingw-w64 cross compiler for the win64 binaries (CVODE is compiled from modelica_compiler/sundials);
# for the tests CMake (they build FMUs from sources/) and, whatever PLATFORMS says, wine and mingw-w64:
# the test suite builds the win64 binaries itself and runs them under wine (it skips, saying why, where
# wine cannot start).
SYSTEM_PACKAGES = $(if $(findstring win64,$(PLATFORMS)),gcc-mingw-w64-x86-64-win32)
TEST_PACKAGES := wine64 gcc-mingw-w64-x86-64-win32 cmake
define install_missing
	@missing=$$(for p in $(1); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
		echo "installing Debian packages: $$missing"; \
		apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	fi
endef

system-packages:
	$(call install_missing,$(SYSTEM_PACKAGES))

test-packages:
	$(call install_missing,$(TEST_PACKAGES))

# FMI 2.0 FMUs (ME + CS) of the actuators, controllers and corners. The embedded back end is the
# default; COMPILER=omc uses OpenModelica (written, but not tested here: omc cannot be installed on
# these machines) and COMPILER=auto OpenModelica when omc is installed. The recipe says which it uses.
# PLATFORMS (above): the embedded back end's binaries (OpenModelica keeps its own platform handling).
COMPILER ?= embedded
fmus: $(STAMP) system-packages
	@echo "make fmus: back end $(COMPILER), platforms $(PLATFORMS)$(if $(filter embedded,$(COMPILER)),$(if $(shell command -v omc),; omc is installed but not used: COMPILER=omc builds with OpenModelica (untested here)))"
	$(PY) -m orchestrator.fmi.build --compiler $(COMPILER) --platforms $(PLATFORMS)

# Figures 6 and 8-13 and results/closed_loop.csv for Table 1's parameter sets.
figures: fmus
	$(PY) -m orchestrator figures --output results

# Both optimizations for the three actuators, Tables 1-3, Figures 8-13 with our sets, the four-objective
# Pareto fronts (pareto_*.csv, pareto_hv_*.csv, hypervolume.png) and results/report.md. QUICK=1: small budgets; WORKERS=N local processes; SCHEDULER=tcp://...
# a Dask cluster; SEED=N. Interrupted runs resume from results/optimization/*.jsonl
# (QUICK=1: results/optimization_quick/*.jsonl). QUICK=0, or QUICK unset, is a full run.
WORKERS ?= 2
optimize: fmus
	$(PY) -m orchestrator optimize --output results --workers $(WORKERS) $(if $(filter-out 0,$(QUICK)),--quick) \
		$(if $(SCHEDULER),--scheduler $(SCHEDULER)) $(if $(SEED),--seed $(SEED))

# Every actuator stopping the one-wheel vehicle from 100 km/h on four roads, ABS off and on, and the
# energy ranking at vehicle level: results/vehicle.csv, vehicle_ranking.csv, vehicle.md, vehicle_<road>.png.
# Interrupted runs resume from results/vehicle/cases.jsonl.
vehicle: fmus
	$(PY) -m orchestrator.studies.vehicle --output results --workers $(WORKERS)

# The audit of the paper's results (issue 24): every energy of Tables 2-3 and every response statement of
# Section 3 beside ours with its cause, the open choices' sensitivity table and the paper-fit calibration:
# results/reproduction.md (and .json); docs/reproduction.md is its committed reference copy.
reproduce: fmus
	$(PY) -m orchestrator.studies.reproduction --output results

# The Modelica library's Icon and Diagram layers as SVG (modelica/BrakeByWire/Resources/Images).
diagrams: $(STAMP)
	$(PY) -m orchestrator.library.diagrams

# Timings of one nonlinear evaluation per path, side by side, into results/bench.json.
bench: fmus
	$(PY) -m orchestrator.bench --json results/bench.json

# SOAK consecutive evaluations in one process, memory sampled as they go, into results/soak.json.
SOAK ?= 10000
soak: fmus
	$(PY) -m orchestrator.bench --soak $(SOAK) --soak-only --json results/soak.json

# The closed loops for users (docs/using-the-fmus.md). records: BrakeByWire.ClosedLoop's design records
# from the Python design (with our optimized sets once make optimize wrote results/table1.csv);
# ssp: results/ssp/<actuator>_<set>_<scenario>.ssp and the sets' .ssv parameter files; guide: the
# guide's FMU tables from the modelDescriptions; closed-loops: every closed-loop FMU against the
# compiled loop and every SSP in libcosim against the all-FMU loop (results/closed_loop_models.csv, ssp_runs.csv).
records: $(STAMP)
	$(PY) -m orchestrator.fmi.records $(if $(wildcard results/table1.csv),--optimized results/table1.csv)

ssp: fmus
	$(PY) -m orchestrator.fmi.ssp --output results/ssp

guide: fmus
	$(PY) -m orchestrator.fmi.guide

# FMUCHECK=/path/to/fmuCheck.linux64 also checks the closed-loop and controller FMUs (0 warnings, 0 errors).
closed-loops: ssp
	$(PY) -m orchestrator.studies.closed_loop_models --output results/closed_loop_models.csv --ssp results/ssp \
		$(if $(FMUCHECK),--fmucheck $(FMUCHECK))

# A Modelica compliance suite (SUITE=<its package directory>, e.g. a checkout of modelica/Modelica-Compliance's
# ModelicaCompliance) through the embedded back end: one class per build, in parallel on the local cores;
# results/compliance.csv (a verdict per test), results/compliance.md (per section). Interrupted runs resume
# from results/compliance.jsonl. Fails when any test crashes the back end.
compliance: $(STAMP)
	@test -n "$(SUITE)" || { echo "make compliance SUITE=<the suite's package directory (holding package.mo)>"; exit 2; }
	nice $(PY) -m modelica_compiler.compliance $(SUITE) --output results

# The documentation site (mkdocs.yml, docs/) into build/site; --strict: a warning fails the build. Its worked
# examples run while it builds (tools/docs_site.py), on the FMUs.
docs: fmus
	$(VENV)/bin/mkdocs build --strict --site-dir build/site

# Mutation testing (mutmut) of the modules that compute the paper's numbers, the score per module, into
# build/mutation/report.md; outside `make test`. MODULES=metrics,pareto,... for some (tools/mutation.py).
mutation: fmus
	$(PY) tools/mutation.py --workers $(WORKERS) $(if $(MODULES),--modules $(MODULES))

clean:
	rm -rf fmus/*.fmu fmus/.build build

distclean: clean
	rm -rf $(VENV) *.egg-info $(PLATFORMS_FILE)
