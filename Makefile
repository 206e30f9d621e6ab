# Thin wrapper around CMake presets. `make demo` and `make test` are the quick start.
PRESET ?= ci
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)

PREFIX ?= /usr/local

.PHONY: all deps configure build demo test fuzz bench corpus clean install

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

demo: build
	@bash scripts/demo $(BUILD)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Coverage-guided fuzzing with libFuzzer (clang-14); FUZZ_SECONDS per run.
FUZZ_SECONDS ?= 60
fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS) --target fuzz_lang
	@mkdir -p fuzz-corpus fuzz-artifacts
	@# Absolute paths: the harness runs every input in its own scratch folder (its cwd).
	@build/fuzz/tests/fuzz/fuzz_lang -max_total_time=$(FUZZ_SECONDS) -max_len=4096 \
	    -timeout=10 -rss_limit_mb=2048 -artifact_prefix=$(CURDIR)/fuzz-artifacts/ \
	    $(CURDIR)/fuzz-corpus $(CURDIR)/tests/fuzz/corpus

bench: PRESET = release
bench: build
	@bash bench/run-all build/release

# The breadth figure over Debian's povray-examples: how many scenes check and render like POV-Ray.
corpus: PRESET = release
corpus: build
	@python3 bench/corpus.py --snell build/release/snell --json build/release/corpus.json

# The optimised binary in $(PREFIX)/bin and its include files in $(PREFIX)/share/snell/stdlib.
install: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS) --target snell
	@cmake --install build/release --prefix $(PREFIX)

clean:
	rm -rf build
