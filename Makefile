# robocell — the verbs a newcomer needs.
#   make demo   set everything up from scratch and run the main job on the bundled example
#   make test   set up the same way and run every test (Rust, Python, lints)
#   make bench  benchmarks: Rust criterion kernels + Python side-by-side with peers
#   make lint   formatting and static checks only

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(PY) -m pip
CARGO  ?= cargo
export PATH := $(CURDIR)/$(VENV)/bin:$(PATH)

.PHONY: demo test test-rust test-python lint bench bench-rust bench-python develop setup schema clean

$(VENV)/.ready: requirements-dev.txt
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -r requirements-dev.txt
	touch $@

setup: $(VENV)/.ready

# Build the native extension (release) and install the package into .venv.
develop: setup
	$(VENV)/bin/maturin develop --profile develop --quiet

# The main job: plan, verify and time the textbook's two-machine cell; write its report.
demo: develop
	$(VENV)/bin/robocell cell run examples/cells/two_machine_cell.yaml --out out/demo --force

test: develop test-rust test-python lint

test-rust:
	$(CARGO) test --workspace --exclude robocell-py

test-python: develop
	$(PY) -m pytest

lint: setup
	$(CARGO) fmt --all -- --check
	# library code: no unwrap/expect/panic (nothing may panic across the Python boundary)
	$(CARGO) clippy --workspace --lib --bins --quiet -- -D warnings
	# tests and benches may unwrap: a failed setup is a failed test
	$(CARGO) clippy --workspace --tests --benches --quiet -- -D warnings \
		-A clippy::unwrap_used -A clippy::expect_used -A clippy::panic
	$(VENV)/bin/ruff check python tests bench examples
	$(PY) -m mypy.stubtest robocell._native --allowlist stubtest-allowlist.txt
	$(PY) -m robocell.schema_gen --check

schema: develop
	$(PY) -m robocell.schema_gen

bench: bench-rust bench-python

bench-rust:
	$(CARGO) bench --workspace --exclude robocell-py

bench-python: develop
	$(PIP) install --quiet -r requirements-bench.txt
	$(PY) bench/run_all.py

clean:
	rm -rf target $(VENV)
