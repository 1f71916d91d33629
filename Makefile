# BrakeByWire: top-level entry points. Each target sets up what it needs the first time.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: all test fmus optimize figures bench soak clean distclean venv system-packages

all: fmus

# Virtual environment with the pinned packages of pyproject.toml; rebuilt when that file changes.
$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[test]'
	touch $@

venv: $(STAMP)

# The tests use the FMUs `make fmus` writes (the fast closed loop and the optimization run on them).
test: $(STAMP) system-packages fmus
	$(PY) -m pytest

# Debian packages the FMU build links: SUNDIALS CVODE (static archives) for the Co-Simulation
# integrator. Installed only when missing; CI runs as root on a fresh machine.
SYSTEM_PACKAGES := libsundials-dev

system-packages:
	@missing=$$(for p in $(SYSTEM_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
		echo "installing Debian packages: $$missing"; \
		apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y $$missing; \
	fi

# FMI 2.0 FMUs (ME + CS) of the actuators. COMPILER=auto uses OpenModelica when omc is installed
# and the embedded back end otherwise; COMPILER=omc or COMPILER=embedded forces one.
COMPILER ?= auto
fmus: $(STAMP) system-packages
	$(PY) -m orchestrator.fmubuild --compiler $(COMPILER)

# Figures 6 and 8-13 and results/closed_loop.csv for Table 1's parameter sets.
figures: $(STAMP)
	$(PY) -m orchestrator figures --output results

# Both optimizations for the three actuators, Tables 1-3, Figures 8-13 with our sets, the Pareto
# fronts and results/report.md. QUICK=1: small budgets; WORKERS=N local processes; SCHEDULER=tcp://...
# a Dask cluster; SEED=N. Interrupted runs resume from results/optimization/*.jsonl.
WORKERS ?= 2
optimize: fmus
	$(PY) -m orchestrator optimize --output results --workers $(WORKERS) $(if $(QUICK),--quick) \
		$(if $(SCHEDULER),--scheduler $(SCHEDULER)) $(if $(SEED),--seed $(SEED))

# Timings of one nonlinear evaluation per path, side by side, into results/bench.json.
bench: fmus
	$(PY) -m orchestrator.bench --json results/bench.json

# SOAK consecutive evaluations in one process, memory sampled as they go, into results/soak.json.
SOAK ?= 10000
soak: fmus
	$(PY) -m orchestrator.bench --soak $(SOAK) --soak-only --json results/soak.json

clean:
	rm -rf fmus/*.fmu fmus/.build build

distclean: clean
	rm -rf $(VENV) *.egg-info
