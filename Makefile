# BrakeByWire: top-level entry points. Each target sets up what it needs the first time.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: all test imports fmus optimize figures bench soak diagrams vehicle mutation clean distclean venv system-packages test-packages

all: fmus

# Virtual environment with the pinned packages of pyproject.toml; rebuilt when that file changes.
$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[test]'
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

# Debian packages, installed only when missing (CI runs as root on a fresh machine): the mingw-w64
# cross compiler for the win64 binaries (CVODE is compiled from modelica_compiler/sundials);
# for the tests also wine (they run the win64 DLLs) and CMake (they build FMUs from sources/).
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

# FMI 2.0 FMUs (ME + CS) of the actuators. COMPILER=auto uses OpenModelica when omc is installed
# and the embedded back end otherwise; COMPILER=omc or COMPILER=embedded forces one. PLATFORMS:
# the embedded back end's binaries (linux64, win64; OpenModelica keeps its own platform handling).
COMPILER ?= auto
PLATFORMS ?= linux64,win64
fmus: $(STAMP) system-packages
	$(PY) -m orchestrator.fmi.build --compiler $(COMPILER) --platforms $(PLATFORMS)

# Figures 6 and 8-13 and results/closed_loop.csv for Table 1's parameter sets.
figures: $(STAMP)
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

# Mutation testing (mutmut) of the modules that compute the paper's numbers, the score per module, into
# build/mutation/report.md; outside `make test`. MODULES=metrics,pareto,... for some (tools/mutation.py).
mutation: fmus
	$(PY) tools/mutation.py --workers $(WORKERS) $(if $(MODULES),--modules $(MODULES))

clean:
	rm -rf fmus/*.fmu fmus/.build build

distclean: clean
	rm -rf $(VENV) *.egg-info
