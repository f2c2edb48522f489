# Two commands do all set-up: `make serve` (the service, example loaded) and `make test`.
VENV ?= .venv
PY := $(VENV)/bin/python
PYTHON ?= python3

.PHONY: serve test bench example web clean

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e ".[service,dev]"
	touch $@

# The 3D view's bundle (three.js) is built here when npm is available; without it the view
# page cannot load and its browser test skips.
app/static/view.js: web/package.json web/package-lock.json web/src/view.js
	@if command -v npm >/dev/null 2>&1; then \
	  cd web && npm ci --no-audit --no-fund --loglevel=error && npm run build --silent; \
	else echo "npm not found: the 3D view is not built"; fi

web: app/static/view.js

serve: $(VENV)/.installed web
	$(VENV)/bin/probepath serve

test: $(VENV)/.installed web
	$(PY) -m ruff check planner app migrations tests bench
	$(PY) -m mypy planner app
	$(PY) -m pytest

bench: $(VENV)/.installed
	$(PY) bench/bench_matrix.py

example: $(VENV)/.installed
	$(VENV)/bin/probepath example -o examples/out

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
