# splice — the Makefile wraps CMake and installs missing Debian packages.
#
#   make          release build (build/splice)
#   make test     install what is missing, build, run every test (ctest)
#   make demo     install what is missing, build, convert examples/demo.pts to out/demo.svg
#   make bench    benchmarks (speed targets live here, never in tests)
#   make golden-update  re-render golden/MANIFEST and rewrite the references that changed
#   make clean    remove build/ and out/

BUILD     ?= build
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

# Debian 12 packages the build and the tests need.
DEB_PACKAGES := g++ cmake make pkg-config libcairo2-dev librsvg2-dev libcli11-dev doctest-dev \
                libpugixml-dev fonts-dejavu-core librsvg2-bin libpng-dev libfreetype-dev libpoppler-glib-dev

.PHONY: all build test demo bench clean deps golden-update

all: build

deps:
	@./scripts/install-deps $(DEB_PACKAGES)

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: deps
	@$(MAKE) --no-print-directory build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: deps
	@$(MAKE) --no-print-directory build
	@mkdir -p out
	$(BUILD)/splice convert examples/demo.pts -o out/demo.svg
	@echo "demo: wrote $(CURDIR)/out/demo.svg (a Catmull-Rom curve through $$(grep -cE '^[-0-9.]' examples/demo.pts) points)"

bench: build
	@./bench/run $(BUILD)/splice

golden-update: deps
	@$(MAKE) --no-print-directory build
	$(BUILD)/splice golden update golden/MANIFEST --out $(BUILD)/golden-out -j $(JOBS)

clean:
	rm -rf $(BUILD) out
