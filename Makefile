# robocell — the verbs a newcomer needs.
#   make demo   set everything up from scratch and run the main job on the bundled example
#   make test   set up the same way and run every test (Rust, Python, lints)
#   make bench  benchmarks: Rust criterion kernels + Python side-by-side with peers
#   make check  the quick loop: cargo fmt --check, clippy, ruff (no build of the extension)
#   make lint   check + the stub and schema checks (needs the extension)
#   make fuzz   the fuzz targets and property tests with new random inputs (make test's are fixed)
#
# One cargo profile, `develop` (Cargo.toml: release without fat LTO, parallel codegen,
# debug assertions and overflow checks), is shared by the extension that `make develop`
# installs, by `cargo test` and by clippy, so the workspace is compiled once for the
# extension and the tests and clippy reuses their build scripts and proc-macros.
# `make bench` builds with the fully optimised `release`/`bench` profiles.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(PY) -m pip
CARGO  ?= cargo
PROFILE := develop
export PATH := $(CURDIR)/$(VENV)/bin:$(PATH)

.PHONY: demo test test-rust test-python check lint bench bench-rust bench-python develop develop-release setup schema clean \
	rust-libs run-rust-tests run-python-tests run-checks run-lints fuzz

$(VENV)/.ready: requirements-dev.txt
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -r requirements-dev.txt
	touch $@

# The test peers (requirements-peers.txt: Pinocchio, the vendor URDF collections,
# spatialmath, Playwright …) are only needed by pytest: `make demo` never installs them,
# and `make test` installs them right after the dev requirements, while the Rust
# libraries still compile (never while maturin's own pip writes the venv).
$(VENV)/.peers: $(VENV)/.ready requirements-peers.txt
	$(PIP) install --quiet -r requirements-peers.txt
	touch $@

setup: $(VENV)/.ready

# The workspace's Rust libraries, which the extension links: they need no Python, so under
# `make -j` (demo, test) they compile while pip sets up the venv. The workspace-hack crate
# (crates/robocell-hack, kept by cargo hakari) gives every shared dependency one feature set,
# so these, the extension and `cargo test` reuse one another's artifacts.
RUST_LIBS := -p robocell-doc -p robocell-core -p robocell-motion -p robocell-parallel \
	-p robocell-petri -p robocell-schedule
rust-libs:
	$(CARGO) build --profile $(PROFILE) $(RUST_LIBS)

# Build the native extension (the shared `develop` profile) and install the package into .venv.
develop: setup rust-libs $(TEST_PEERS)
	$(VENV)/bin/maturin develop --profile $(PROFILE) --quiet

# The fully optimised extension (fat LTO), for the Python benchmarks.
develop-release: setup
	$(VENV)/bin/maturin develop --release --quiet

# The main job: plan, verify and time the textbook's two-machine cell; write its report.
demo:
	$(MAKE) --no-print-directory -j2 develop
	$(VENV)/bin/robocell cell run examples/cells/two_machine_cell.yaml --out out/demo --force

# One `make -j3`: pip (the dev requirements, then the test peers) and the Rust libraries
# first, side by side; then the extension; then the Rust tests, the Python tests and the
# lints side by side: cargo test and clippy take turns on the build directory while
# pytest's workers fill the cores their link steps and the suite's slow tail leave idle
# (--output-sync keeps each job's output together). The Rust tests wait for the extension
# so that they do not hold cargo's build-directory lock while it would build.
test:
	$(MAKE) --no-print-directory -j3 --output-sync=target run-rust-tests run-python-tests run-lints \
		AFTER_BUILD=develop TEST_PEERS=$(VENV)/.peers

# robocell-bench holds the criterion benchmarks only: the tests never compile criterion.
CARGO_TEST := $(CARGO) test --workspace --exclude robocell-py --exclude robocell-bench --profile $(PROFILE)
test-rust:
	$(CARGO_TEST)
run-rust-tests: $(AFTER_BUILD)
	$(CARGO_TEST)

# One pytest worker per core (pytest-xdist): the suite is mostly independent cells,
# nets and subprocesses.
test-python: develop
	$(MAKE) --no-print-directory run-python-tests
run-python-tests: $(AFTER_BUILD) $(VENV)/.peers
	$(PY) -m pytest -n auto

check: setup
	$(MAKE) --no-print-directory run-checks
run-checks: $(AFTER_BUILD)
	$(CARGO) fmt --all -- --check
	# library code: no unwrap/expect/panic (nothing may panic across the Python boundary)
	$(CARGO) clippy --workspace --lib --bins --profile $(PROFILE) --quiet -- -D warnings
	# tests and benches may unwrap: a failed setup is a failed test
	$(CARGO) clippy --workspace --tests --benches --profile $(PROFILE) --quiet -- -D warnings \
		-A clippy::unwrap_used -A clippy::expect_used -A clippy::panic
	$(VENV)/bin/ruff check python tests bench examples tools
	$(VENV)/bin/ruff format --check python tests bench examples tools

lint: setup
	$(MAKE) --no-print-directory run-lints
run-lints: $(AFTER_BUILD) run-checks
	$(PY) -m mypy.stubtest robocell._native --allowlist stubtest-allowlist.txt
	# the typed API: the package type-checks (pyproject [tool.mypy], pydantic plugin)
	$(PY) -m mypy
	$(PY) -m robocell.schema_gen --check

# Explore: the fuzz targets from new random seeds and the property tests with new examples
# (make test draws the same ones every run). FUZZ_ROUNDS seeds, each printed.
FUZZ_ROUNDS ?= 20
fuzz: develop
	@for i in $$(seq $(FUZZ_ROUNDS)); do seed=$$(od -An -N4 -tu4 /dev/urandom | tr -d ' '); \
		echo "PROPTEST_RNG_SEED=$$seed"; \
		PROPTEST_RNG_SEED=$$seed $(CARGO_TEST) -q -- _or_refused || exit 1; done
	HYPOTHESIS_PROFILE=explore $(PY) -m pytest -n auto -p no:cacheprovider \
		tests/test_readers_fuzz.py tests/test_api_contract.py tests/test_cell_properties.py

schema: develop
	$(PY) -m robocell.schema_gen

bench: bench-rust bench-python

bench-rust:
	$(CARGO) bench -p robocell-bench

bench-python: develop-release
	$(PIP) install --quiet -r requirements-bench.txt
	$(PY) bench/run_all.py

clean:
	rm -rf target $(VENV)
