# splice — the Makefile wraps CMake and installs missing Debian packages.
#
#   make          release build (build/splice)
#   make test     install what is missing, build, run every test (ctest)
#   make demo     install what is missing, build, convert examples/demo.pts to out/demo.svg
#   make bench    benchmarks (speed targets live here, never in tests)
#   make test-sanitize   the whole suite under AddressSanitizer + UBSan (build-sanitize/)
#   make fuzz     each libFuzzer target for FUZZ_SECONDS (default 60) with clang (build-fuzz/)
#   make golden-update  re-render golden/MANIFEST and rewrite the references that changed
#   make install  build, then install under PREFIX (default /usr/local; DESTDIR= for staging)
#   make clean    remove build/ and out/

BUILD     ?= build
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
PREFIX    ?= /usr/local
DESTDIR   ?=

# Debian 12 packages the build and the tests need.
DEB_PACKAGES := g++ cmake make pkg-config libcairo2-dev librsvg2-dev libcli11-dev doctest-dev \
                libpugixml-dev libfmt-dev fonts-dejavu-core librsvg2-bin libpng-dev libfreetype-dev libpoppler-glib-dev \
                libspng-dev libdeflate-dev chromium firefox-esr python3 texlive-latex-base texlive-pictures poppler-utils

FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= pts path_data svg png xml_prepare include_files depfile

.PHONY: all build test test-sanitize fuzz demo bench clean deps golden-update install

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

test-sanitize: deps
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPLICE_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	    LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	    ctest --output-on-failure -j $(JOBS)

fuzz: deps
	@./scripts/install-deps clang libclang-rt-14-dev
	CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPLICE_FUZZ=ON -DSPLICE_BUILD_TESTS=OFF
	cmake --build build-fuzz -j $(JOBS)
	@for t in $(FUZZ_TARGETS); do \
	    mkdir -p build-fuzz/corpus/$$t build-fuzz/findings/$$t; \
	    echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	    build-fuzz/tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	        -artifact_prefix=build-fuzz/findings/$$t/ build-fuzz/corpus/$$t tests/fuzz/corpus/$$t || exit 1; \
	done

demo: deps
	@$(MAKE) --no-print-directory build
	@mkdir -p out
	$(BUILD)/splice convert examples/demo.pts -o out/demo.svg
	@echo "demo: wrote $(CURDIR)/out/demo.svg (a Catmull-Rom curve through $$(grep -cE '^[-0-9.]' examples/demo.pts) points)"

# Benchmarks are behind SPLICE_BUILD_BENCH (off by default): turn it on in $(BUILD) and build them.
bench: deps
	@./scripts/install-deps hyperfine time python3-numpy
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSPLICE_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	@./bench/run $(BUILD)/splice

golden-update: deps
	@$(MAKE) --no-print-directory build
	$(BUILD)/splice golden update golden/MANIFEST --out $(BUILD)/golden-out -j $(JOBS)

# The prefix is configured too: it is the graphics module's last-resort path
# compiled into the loader (and the man page's FILES); see docs/install.md.
install: $(BUILD)/CMakeCache.txt
	cmake -S . -B $(BUILD) -DCMAKE_INSTALL_PREFIX=$(PREFIX)
	cmake --build $(BUILD) -j $(JOBS)
	DESTDIR=$(DESTDIR) cmake --install $(BUILD)

clean:
	rm -rf $(BUILD) build-sanitize build-fuzz build-werror out
