# Two commands do all set-up: `make test` (this suite) and, once the service lands, `make serve`.
VENV ?= .venv
PY := $(VENV)/bin/python
PYTHON ?= python3

.PHONY: test lint bench example clean

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e ".[dev]"
	touch $@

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
