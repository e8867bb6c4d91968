# limner — the two commands a fresh Debian 12 machine needs: `make demo`, `make test`.
BUILD ?= build
JOBS ?= $(shell nproc)
SETUP_STAMP := $(BUILD)/.deps-installed

.PHONY: all setup configure build demo test bench gallery gallery-anim clean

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

bench: build
	@for b in $(BUILD)/limner_bench_*; do echo "== $$b"; $$b || exit 1; done

gallery: build
	bash scripts/render-gallery.sh $(BUILD)/limner out/gallery

# The animated examples as MP4 (H.264 through ffmpeg), with a frame strip of each.
gallery-anim: build
	bash scripts/render-animation-gallery.sh $(BUILD)/limner out/gallery/animation

clean:
	rm -rf $(BUILD) out
