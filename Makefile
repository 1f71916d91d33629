# BrakeByWire: top-level entry points. Each target sets up what it needs the first time.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: all test fmus optimize figures bench clean distclean venv

all: fmus

# Virtual environment with the pinned packages of pyproject.toml; rebuilt when that file changes.
$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -e '.[test]'
	touch $@

venv: $(STAMP)

test: $(STAMP)
	$(PY) -m pytest

fmus: $(STAMP)
	@echo "make fmus: the FMU back end is not there yet (issue 3)." >&2; exit 2

optimize: $(STAMP)
	@echo "make optimize: the optimization drivers are not there yet (issue 5)." >&2; exit 2

clean:
	rm -rf fmus/*.fmu fmus/.build build

distclean: clean
	rm -rf $(VENV) *.egg-info
