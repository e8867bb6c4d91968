# limner — the two commands a fresh Debian 12 machine needs: `make demo`, `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
SETUP_STAMP := $(BUILD)/.deps-installed

.PHONY: all setup configure build demo test bench gallery gallery-anim clean \
        configure-sanitize build-sanitize test-sanitize fuzz fuzz-ci

all: build

$(SETUP_STAMP): scripts/install-deps.sh
	bash scripts/install-deps.sh
	mkdir -p $(BUILD) && touch $@

setup: $(SETUP_STAMP)

configure: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	mkdir -p out
	./$(BUILD)/limner render -o out/demo.png
	@echo "demo render written to $(CURDIR)/out/demo.png"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The checking build (docs/reliability.md): clang with AddressSanitizer and
# UndefinedBehaviorSanitizer, in its own folder, serving both the test suite
# and the libFuzzer targets of fuzz/. The browser test is left out: Chromium
# is not built with the sanitizers and its run checks nothing of ours that the
# server tests do not.
SANITIZE_BUILD ?= build-sanitize
FUZZ_SECONDS ?= 60
SANITIZER_ENV := ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/sanitizers/lsan.supp:print_suppressions=0

configure-sanitize: setup
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -DLIMNER_FUZZ=ON

build-sanitize: configure-sanitize
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)

test-sanitize: build-sanitize
	cd $(SANITIZE_BUILD) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS) --timeout 300 -E 'ServeEndToEnd'

# Each fuzzer for FUZZ_SECONDS from the seed corpus (fuzz/make_seed_corpus.py),
# printing its executions per second and total executions.
fuzz: build-sanitize
	$(SANITIZER_ENV) bash fuzz/run-fuzzers.sh $(SANITIZE_BUILD) $(FUZZ_SECONDS)

# CI's fuzz step: each fuzzer for the executions fuzz/ci-budget.txt gives it,
# seed 1, from the seed corpus alone: the same inputs on every machine, so a
# failure replays anywhere (at most 180 s per target).
fuzz-ci: build-sanitize
	$(SANITIZER_ENV) FUZZ_BUDGET=$(CURDIR)/fuzz/ci-budget.txt bash fuzz/run-fuzzers.sh $(SANITIZE_BUILD) 180

bench: build
	@for b in $(BUILD)/limner_bench_*; do echo "== $$b"; $$b || exit 1; done
	@echo "== bench/python_module_bench.py"; PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/python_module_bench.py --limner $(BUILD)/limner
	@echo "== bench/schema_bench.py"; /usr/bin/python3 bench/schema_bench.py $(BUILD)/python
	@if command -v blender >/dev/null; then echo "== bench/blender_export_bench.py"; PYTHONPATH=$(BUILD)/python blender -b --factory-startup -noaudio --python-exit-code 1 --python bench/blender_export_bench.py 2>/dev/null | grep -A3 '^blender add-on'; fi

gallery: build
	bash scripts/render-gallery.sh $(BUILD)/limner out/gallery

# The animated examples as MP4 (H.264 through ffmpeg), with a frame strip of each.
gallery-anim: build
	bash scripts/render-animation-gallery.sh $(BUILD)/limner out/gallery/animation

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) out
