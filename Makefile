# Advanced Graphics, worked -- every command sets up .venv first (pinned, from requirements.txt).
# `make book` builds the site; `make test` runs every check CI runs. `make help` lists the rest.
SHELL := /bin/bash
.DEFAULT_GOAL := help
.DELETE_ON_ERROR:
# One target at a time, also under `make -j` (site reads what site-build writes; the tests
# parallelise inside pytest instead).
.NOTPARALLEL:

PYTHON ?= python3
SUPPORTED_PYTHON := 3.11
comma := ,
VENV   := .venv
BIN    := $(abspath $(VENV))/bin
PY     := $(BIN)/python
STAMP  := $(VENV)/.installed
# uv installs the pinned environment (README: why): the same pins as pip would, in seconds
# rather than a minute. It comes from PyPI with pip, pinned here; the env tests use it too.
UV     := uv==0.13.15

# Everything below runs the .venv's tools. (No MPLBACKEND here: kernels must keep their inline backend.)
export PATH := $(BIN):$(PATH)
export PYDEVD_DISABLE_FILE_VALIDATION := 1
# Python caches the bytecode of what it imports (__pycache__), also where the shell says not to
# (PYTHONDONTWRITEBYTECODE, set on some machines): else every test process and kernel compiles
# sympy, scipy, matplotlib, ... again from their sources.
export PYTHONDONTWRITEBYTECODE :=

# Kernels that execute the book show a failing cell's error in one line (.ipython/); make lab
# keeps IPython's usual tracebacks.
book execute nbval site-build: export IPYTHONDIR := $(abspath .ipython)

NOTEBOOKS = $(shell find chapters -name '*.ipynb' -not -path '*/.ipynb_checkpoints/*' | sort)
# Two kernels at a time, one notebook per worker (loadfile keeps a notebook's cells together).
# The kernels use Unix sockets (tests/nbval_ipc.py): the start-up race once seen here (a kernel
# died beside another) was two kernels' TCP ports colliding.
NBVAL_FLAGS := -p nbval_ipc --nbval --nbval-sanitize-with tests/nbval_sanitize.cfg -n 2 --dist loadfile
# make lab serves LAB_ROOT and prints (and opens) the address of the book's first notebook,
# LAB_START (test_lab.py checks it is the first in _toc.yml); as root, Jupyter refuses to start
# without --allow-root. LAB_FLAGS adds your own options (e.g. --no-browser --port=8899).
LAB_ROOT := chapters
LAB_START := pipeline.ipynb
LAB_FLAGS ?=
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root)

# Only make nbval needs nbval's plugin (jupyter_client, nbformat): it costs every other pytest
# process 2 to 4 s of start-up. The checks make site, live, env and published run the tests
# with their marker from where those are (*_TESTS below), so that their processes (three for
# each -n 2) do not import every unit test module only to deselect it: 9 s each. A test with
# one of those markers anywhere else is refused (tests/marker_places.py reads these four lines).
NO_NBVAL := -p no:nbval
SITE_TESTS := tests/site
LIVE_TESTS := tests/live
ENV_TESTS := tests/test_binder.py tests/test_colab.py
PUBLISH_TESTS := tests/test_published_build.py

.PHONY: help setup book test lint unit nbval side-by-side built-checks site-build published site live env lab execute bench clean distclean

help:  ## list the commands
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/:.*## /\t/' | expand -t 14

setup: $(STAMP)  ## create .venv and install the pinned environment and the library (editable)

$(STAMP): requirements.txt pyproject.toml
	@py=$$(test -x $(PY) && echo $(PY) || command -v $(PYTHON) || echo $(PYTHON)); \
	$$py -c 'import sys; sys.exit(sys.version_info[:2] != ($(subst .,$(comma) ,$(SUPPORTED_PYTHON))))' 2>/dev/null || { \
	  echo "make setup: $$py is Python $$($$py -c 'import platform; print(platform.python_version())' 2>/dev/null || echo '(not found)'),"; \
	  echo "  but the pins in requirements.txt are for CPython $(SUPPORTED_PYTHON). Run: make distclean setup PYTHON=python$(SUPPORTED_PYTHON)"; exit 1; }
	@test -x $(PY) || $(PYTHON) -m venv $(VENV) || { echo "make setup: '$(PYTHON) -m venv' failed (on Debian: apt-get install python3-venv)"; exit 1; }
	$(PY) -m pip install --quiet --quiet "$(UV)"
	@# (no --compile-bytecode: what is imported is compiled when first imported, a third of
	@# the environment's files; compiling all of them here took longer than that saved)
	$(BIN)/uv pip install --quiet --python $(PY) -r requirements.txt
	$(BIN)/uv pip install --quiet --python $(PY) --no-deps --editable .
	@$(PY) -c "import advgraphics; print('advgraphics', advgraphics.__version__, 'installed in', '$(VENV)')"
	@# the executing kernels' IPython profile, made once here rather than by kernels racing
	@IPYTHONDIR=$(abspath .ipython) $(PY) -c "from IPython.core.profiledir import ProfileDir as P; P.create_profile_dir_by_name('$(abspath .ipython)', 'default')"
	@touch $@

# jupyter-cache re-executes a notebook only when its own code changes; when the library
# changes, every stored execution may be stale, so the cache goes.
LIB_SOURCES = $(shell find lib -name '*.py' -not -path '*/__pycache__/*')
_build/.library-stamp: $(LIB_SOURCES)
	rm -rf _build/.jupyter_cache
	@mkdir -p _build && touch $@

book: setup _build/.library-stamp  ## build the whole site into _build/html
	$(BIN)/jupyter-book build .
	@echo "The book is at file://$(abspath _build/html/index.html)"

# Within make test, site-build renders the stored outputs (_ext/execution.py): nbval has just
# re-executed every notebook and compared each output with them, so a second execution in the
# build would prove nothing more (make book and make site-build alone execute as _config.yml says).
test: export ADVG_NB_EXECUTION := off
test: setup lint unit nbval side-by-side  ## everything CI checks
	@echo "make test: all checks passed"

# The last checks run side by side, each one's output shown whole when it ends
# (tools/side_by_side.sh): the builds are one Sphinx process each, live is a browser waiting on
# JupyterLab, env waits on downloads, so each alone would leave a core idle. site checks the
# pages site-build has built and published starts from the environment it leaves
# (tests/test_published_build.py), so those two run after it, side by side (built-checks),
# while live and env, which read nothing the others write, may still run.
SIDE_BY_SIDE := site-build+built-checks live env
side-by-side: setup
	@MAKE="$(MAKE)" tools/side_by_side.sh $(SIDE_BY_SIDE)

built-checks: setup
	@MAKE="$(MAKE)" tools/side_by_side.sh site published

lint: setup  ## ruff: lint and format check (library, tests, notebooks)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# --dist worksteal: a worker that runs out takes tests queued for the other, so both finish
# together.
unit: setup  ## the library's unit and property tests, and the notebooks' bookkeeping
	$(BIN)/pytest $(NO_NBVAL) -m "not site and not live and not env and not publish" -n 2 --dist worksteal \
	  --ignore=$(SITE_TESTS) --ignore=$(LIVE_TESTS)

nbval: setup  ## re-execute every notebook and compare with its stored outputs
	PYTHONPATH=tests $(BIN)/pytest $(NBVAL_FLAGS) chapters

site-build: setup _build/.library-stamp  ## build the site with every warning an error
	$(BIN)/jupyter-book build -W -n --keep-going .

# The page checks print each chapter as they check it (tests/site/test_site.py); test_pdf.py
# then joins those printouts into the book, so it runs after them.
site: setup  ## open every built page in headless Chromium, print each chapter, join and check the PDF (needs site-build)
	@tools/await_chromium.sh
	ADVG_SITE_REQUIRED=$${CI:-} $(BIN)/pytest $(NO_NBVAL) -m site -rs -n 2 $(SITE_TESTS) \
	  --ignore=$(SITE_TESTS)/test_pdf.py
	ADVG_SITE_REQUIRED=$${CI:-} $(BIN)/pytest $(NO_NBVAL) -m site -rs $(SITE_TESTS)/test_pdf.py

live: setup  ## JupyterLab in headless Chromium: run a notebook, move its slider, fold a solution
	@tools/await_chromium.sh
	$(BIN)/pytest $(NO_NBVAL) -m live -rs $(LIVE_TESTS)

published: setup  ## build the site with repository.url set: launch buttons, no warning
	$(BIN)/pytest $(NO_NBVAL) -m publish -rs $(PUBLISH_TESTS)

env: setup  ## build the Binder environment and simulate the Colab first cell, each in a fresh venv
	$(BIN)/pytest $(NO_NBVAL) -m env -rs -n 2 $(ENV_TESTS)

lab: setup  ## JupyterLab on the chapters, opened at the first page (MyST rendered; works as root)
	@echo "JupyterLab on $(LAB_ROOT)/: open the address it prints below (.../lab/tree/$(LAB_START)?token=...); Ctrl-C stops it."
	$(BIN)/jupyter lab $(ROOT_FLAG) --ServerApp.root_dir=$(LAB_ROOT) --LabApp.default_url=/lab/tree/$(LAB_START) $(LAB_FLAGS)

# Executing twice in a row leaves git status clean: strip_volatile.py drops what changes on every
# run, and cells marked # NBVAL_IGNORE_OUTPUT (timings, measured memory) keep their stored
# outputs while their code is unchanged; REMEASURE=1 stores fresh ones.
execute: setup  ## re-execute every notebook in place (then commit the outputs); REMEASURE=1: new timings too
	@$(PY) tools/add_colab_cell.py $(NOTEBOOKS)
	@$(PY) tools/fold_solutions.py $(NOTEBOOKS)
	@before=$$(mktemp -d) && trap 'rm -rf "$$before"' EXIT && for nb in $(NOTEBOOKS); do \
	  echo "executing $$nb"; cp "$$nb" "$$before/nb.ipynb"; \
	  $(BIN)/jupyter execute --inplace "$$nb" || exit 1; \
	  $(PY) tools/strip_volatile.py $(if $(REMEASURE),,--previous "$$before/nb.ipynb") "$$nb" || exit 1; done

bench: setup  ## the performance benchmarks (speed targets live here, not in tests)
	@shopt -s nullglob; for b in benchmarks/bench_*.py; do echo "== $$b"; $(PY) "$$b" || exit 1; done

clean:  ## remove the built site and caches (keeps .venv)
	rm -rf _build .pytest_cache .hypothesis .ruff_cache benchmarks/_build
	find . -name __pycache__ -not -path './.venv/*' -prune -exec rm -rf {} +

distclean: clean  ## also remove .venv
	rm -rf $(VENV)

# ---- the printed book (issue 16): Chromium prints every chapter of the built site ----
PDF_BOOK := _build/pdf/advanced-graphics-worked.pdf
.PHONY: pdf
pdf: site-build  ## the whole book as one PDF (_build/pdf/), printed by Chromium from the site
	$(PY) _ext/print_book.py _build/html $(PDF_BOOK)

