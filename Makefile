# Two commands do all set-up: `make serve` (the service, example loaded) and `make test`.
VENV ?= .venv
PY := $(VENV)/bin/python
PYTHON ?= python3

.PHONY: serve test bench example clean

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e ".[dev]"
	touch $@

serve: $(VENV)/.installed
	$(VENV)/bin/probepath serve

test: $(VENV)/.installed
	$(PY) -m ruff check planner app migrations tests bench
	$(PY) -m mypy planner app
	$(PY) -m pytest

bench: $(VENV)/.installed
	$(PY) bench/bench_matrix.py

example: $(VENV)/.installed
	$(VENV)/bin/probepath example -o examples/out

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
