# Build, serve and test the full-car teaching page. Every target installs what it is missing.
SHELL := /bin/bash
WASM_BINDGEN_VERSION := 0.2.130
CARGO_BIN := $(HOME)/.cargo/bin
export PATH := $(CARGO_BIN):$(CURDIR)/node_modules/.bin:$(PATH)
# Three wasm modules from one crate: the first-view module (parameters, matrices, modes: what the
# opening panels show; size first), the solver (every numeric export; speed first) and the text
# module (symbolic matrices, derivation, errata; size first). The page's first view downloads only
# the first-view module; the solver follows once the frequencies are drawn.
WASM_FIRST := target/wasm32-unknown-unknown/release-first/fullcar.wasm
WASM_SOLVER := target/wasm32-unknown-unknown/release/fullcar.wasm
WASM_TEXT := target/wasm32-unknown-unknown/release-text/fullcar.wasm
PORT ?= 8000
# glibc settings under which freed memory stays with the process (for the benchmark's second reading).
KEEP_MEMORY := MALLOC_TRIM_THRESHOLD_=1000000000 MALLOC_MMAP_THRESHOLD_=1000000000 MALLOC_TOP_PAD_=100000000

PYTHON_VENV := tests/reference/.venv

.PHONY: setup setup-rust setup-node setup-browser setup-python build serve test test-native test-wasm test-node test-browser screenshots dist bench clean

setup: setup-rust setup-node

# wasm-bindgen-cli without its TLS stack (rustls and ring): the wasm suite runs under Node and the
# tools download nothing.
setup-rust:
	@rustup target list --installed | grep -qx wasm32-unknown-unknown || rustup target add wasm32-unknown-unknown
	@if ! wasm-bindgen --version 2>/dev/null | grep -q " $(WASM_BINDGEN_VERSION)$$"; then \
	  echo "installing wasm-bindgen-cli $(WASM_BINDGEN_VERSION) (about 4 minutes)"; \
	  cargo install wasm-bindgen-cli --version $(WASM_BINDGEN_VERSION) --no-default-features --force; \
	fi

setup-node:
	@if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then npm ci --no-audit --no-fund; fi

setup-browser:
	@command -v chromium >/dev/null || { apt-get update && apt-get install -y chromium; }

# NumPy, SciPy and SymPy for the reference scripts and the export tests (the venv is not committed).
setup-python:
	@$(PYTHON_VENV)/bin/python -c "import numpy, scipy, sympy" 2>/dev/null || { \
	  python3 -m venv $(PYTHON_VENV) && $(PYTHON_VENV)/bin/pip install --quiet numpy scipy sympy; }

# The three modules build side by side (each profile has its own folder and lock under target/).
build: setup
	bash tools/run-parallel.sh \
	  "cargo build --profile release-first --target wasm32-unknown-unknown --lib --no-default-features --features first,small-alloc" \
	  "cargo build --release --target wasm32-unknown-unknown --lib --no-default-features --features solver" \
	  "cargo build --profile release-text --target wasm32-unknown-unknown --lib --no-default-features --features text"
	wasm-bindgen --target web --out-dir www/pkg --out-name fullcar_first $(WASM_FIRST)
	wasm-bindgen --target web --out-dir www/pkg $(WASM_SOLVER)
	wasm-bindgen --target web --out-dir www/pkg --out-name fullcar_text $(WASM_TEXT)
	node tools/inline-snippets.mjs www/pkg/fullcar_first.js www/pkg/fullcar.js www/pkg/fullcar_text.js
	bash tools/run-parallel.sh \
	  "node tools/optimize-wasm.mjs www/pkg/fullcar_first_bg.wasm --size" \
	  "node tools/optimize-wasm.mjs www/pkg/fullcar_bg.wasm" \
	  "node tools/optimize-wasm.mjs www/pkg/fullcar_text_bg.wasm --size"
	node tools/copy-vendor.mjs

serve: build
	node tools/serve.mjs --port $(PORT)

# The unit and integration tests, then the examples in the doc comments (each checks its numbers
# against the paper or a closed form).
test-native:
	cargo test --lib --tests
	cargo test --doc

test-wasm: setup-rust
	cargo test --target wasm32-unknown-unknown --test '*'

# Two test files at a time: each is one single-threaded Node process, and this machine has 2 cores.
test-node: build
	node --test --test-concurrency=2 tests/node/

BROWSER_SUITE := node tests/browser/run.mjs

test-browser: build setup-browser setup-python
	$(BROWSER_SUITE)

# The browser suite saving its screenshots of the panels to tests/artifacts/ (for a reader to look at).
screenshots: build setup-browser setup-python
	FULLCAR_SCREENSHOTS=1 $(BROWSER_SUITE)

# The native suite (after Chromium and the Python references, on a fresh machine) runs beside the rest
# of the work up to the browser suite: the wasm-bindgen install (on a fresh machine), the wasm suite,
# the modules' build and the Node suite (two target folders, two locks; the native suite needs none
# of what the other line installs or builds). Then the browser suite on the modules just built (not
# `make test-browser`, whose build would run wasm-bindgen and wasm-opt again).
test: setup-node
	bash tools/run-parallel.sh "$(MAKE) --no-print-directory setup-browser setup-python test-native" \
	  "$(MAKE) --no-print-directory test-wasm && $(MAKE) --no-print-directory test-node"
	$(BROWSER_SUITE)

dist: build
	node tools/dist.mjs
	node tools/scorm.mjs

bench: build
	@mkdir -p tests/bench/out
	@rm -f tests/bench/out/browser.json
	cargo bench --bench native | tee tests/bench/out/native.txt
	BENCH_JSON=tests/bench/out/wasm.json node tests/bench/wasm.mjs
	@if [ ! -x tests/bench/.venv/bin/python ]; then python3 -m venv tests/bench/.venv && tests/bench/.venv/bin/pip install -q numpy scipy || echo "bench: numpy/SciPy could not be installed; skipping the comparison"; fi
	-BENCH_JSON=tests/bench/out/scipy.json tests/bench/.venv/bin/python tests/bench/scipy_bench.py
	@echo "wasm / native: 5 interleaved rounds of the full recompute (natively the same work as the API's"
	@echo "three calls: parameters read, three cars, the mode table, ride measures, result trees);"
	@echo "native twice, with glibc's default"
	@echo "settings and with glibc keeping freed memory (as wasm's linear memory does; by default the native"
	@echo "run pays fresh page faults for every result)"
	@rm -f tests/bench/out/rounds.txt
	@for round in 1 2 3 4 5; do \
	  echo "round $$round" >> tests/bench/out/rounds.txt; \
	  cargo bench -q --bench native -- --full-only >> tests/bench/out/rounds.txt 2>/dev/null; \
	  $(KEEP_MEMORY) cargo bench -q --bench native -- --full-only 2>/dev/null | sed 's/^native/native-kept/' >> tests/bench/out/rounds.txt; \
	  node tests/bench/wasm.mjs --full-only >> tests/bench/out/rounds.txt; \
	done
	@$(MAKE) --no-print-directory setup-browser
	-BENCH_JSON=tests/bench/out/browser.json node tests/bench/browser.mjs
	@node tests/bench/summary.mjs tests/bench/out/wasm.json tests/bench/out/scipy.json tests/bench/out/rounds.txt tests/bench/out/browser.json | tee tests/bench/out/summary.txt

clean:
	rm -rf target www/pkg www/vendor dist node_modules
