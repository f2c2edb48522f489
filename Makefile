# Two commands do all set-up: `make serve` (the service, example loaded) and `make test`.
# Both install from requirements.lock (every package at the version CI tested); `make lock`
# refreshes it.
VENV ?= .venv
PY := $(VENV)/bin/python
PYTHON ?= python3
LOCK := requirements.lock

.PHONY: serve test bench example web lock clean

# The environment is made anew whenever the lock, pyproject.toml or this Makefile changes
# (venv --clear), so
# nothing an older lock installed stays behind. pip, setuptools and uv come from the lock too;
# uv installs the rest (the same packages pip would, from the same lock, in seconds rather than
# minutes), and the editable build uses the locked setuptools (no build isolation: an isolated
# build would take the newest setuptools of the day). Modules are compiled to bytecode as they
# are first imported, not at install: where PYTHONDONTWRITEBYTECODE is set (this project's
# machines) the targets below unset it, or every interpreter would compile numpy, scipy,
# trimesh and the service's stack anew (9 s against 3.5 s to import the planner and the
# service); compiling the whole venv at install (uv's --compile-bytecode) took 20 s on both
# cores, mostly for modules nothing imports.
$(VENV)/.installed: pyproject.toml $(LOCK) Makefile
	$(PYTHON) -m venv --clear $(VENV)
	$(PY) -m pip install -q -c $(LOCK) pip setuptools uv
	$(VENV)/bin/uv pip install -q --python $(PY) -c $(LOCK) --no-build-isolation \
	  -e ".[service,dev]"
	touch $@

# The newest versions within pyproject.toml's ranges, for Python 3.11 and later on any platform
# (uv's universal resolution; pip installs the result as constraints). uv runs from a venv of
# its own, so a lock that no longer installs can still be refreshed. pip and setuptools are
# the installer and the build backend ([build-system] in pyproject.toml).
lock:
	rm -rf $(VENV)-lock && $(PYTHON) -m venv $(VENV)-lock
	$(VENV)-lock/bin/python -m pip install -q uv
	printf '%s\n' pip 'setuptools>=68' | $(VENV)-lock/bin/uv pip compile --quiet --upgrade \
	  --universal --python-version 3.11 --extra service --extra cad --extra dev \
	  --custom-compile-command "make lock" -o $(LOCK) pyproject.toml -
	rm -rf $(VENV)-lock

# The 3D view's bundle (three.js) is built here when npm is available; without it the view
# page cannot load and its browser test skips.
app/static/view.js: web/package.json web/package-lock.json web/src/view.js
	@if command -v npm >/dev/null 2>&1; then \
	  cd web && npm ci --no-audit --no-fund --loglevel=error && npm run build --silent; \
	else echo "npm not found: the 3D view is not built"; fi

web: app/static/view.js

serve: $(VENV)/.installed web
	PYTHONDONTWRITEBYTECODE= $(VENV)/bin/probepath serve

# mypy (about 20 s on one core) runs beside the kernels' compilation and the suite; its report
# is printed after the suite's, and either failing fails the target.
# - PYTHONDONTWRITEBYTECODE (set on this project's machines) is unset: with it, every process
#   the suite starts (workers, fork servers, CLI runs, servers, Celery workers) compiled its
#   imports from source, and pytest rewrote the asserts of every plugin module it loads
#   (hypothesis's, schemathesis's: 420 modules, 7 s a worker) and kept none.
# - `python -m planner.kernels` compiles the numba kernels once into their cache (30 s on one
#   core, 17 s in its two processes): on a new clone each of the suite's processes otherwise
#   compiled them itself.
# - Three pytest-xdist workers on two cores: on a clean clone's CI run the suite took 5 min 13 s
#   and 5 min 23 s on three, 5 min 55 s on two (2026-12-22; with every cache warm, 338 s and
#   345 s: the third fills the first minutes, when modules are compiled and servers start).
#   `--dist loadgroup`: the tests that share a module-scoped fixture run on one worker, the
#   rest are handed out one or two at a time, slow ones first (tests/conftest.py).
test: $(VENV)/.installed web
	$(PY) -m ruff check planner app migrations tests bench
	@$(PY) -m mypy planner app > $(VENV)/mypy.log 2>&1 & mypy=$$!; \
	  export PYTHONDONTWRITEBYTECODE=; $(PY) -m planner.kernels && \
	  $(PY) -m pytest -n 3 --dist loadgroup; tests=$$?; \
	  wait $$mypy; typed=$$?; echo "mypy planner app:"; cat $(VENV)/mypy.log; \
	  [ $$tests -eq 0 ] && [ $$typed -eq 0 ]

bench: $(VENV)/.installed
	PYTHONDONTWRITEBYTECODE= $(PY) bench/bench_matrix.py

example: $(VENV)/.installed
	PYTHONDONTWRITEBYTECODE= $(VENV)/bin/probepath example -o examples/out

clean:
	rm -rf $(VENV) $(VENV)-lock .pytest_cache .mypy_cache .ruff_cache
