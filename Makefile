# heartvalve: valve generation -> FSI -> metrics -> report.
# On a fresh machine the two commands are:   make demo   and   make test
# (both install missing Debian packages, configure and build first).

BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_BUILD_TYPE ?= Release
CTEST_ARGS ?=

.PHONY: all deps configure build test test-all demo bench clean help

all: build

help:
	@echo "make demo    - install deps, build, run the default case end to end"
	@echo "make test    - install deps, build, run the tests (all labels except 'slow')"
	@echo "make test-all- the tests including the 'slow' ones"
	@echo "make bench   - build and run the benchmarks (results in $(BUILD)/bench/)"
	@echo "make deps | build | clean"

deps:
	@bash tools/install-deps.sh

$(BUILD)/CMakeCache.txt: CMakeLists.txt
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(CMAKE_BUILD_TYPE)

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(CMAKE_BUILD_TYPE)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) -LE slow --output-on-failure -j $(JOBS) $(CTEST_ARGS)

test-all: build
	ctest --test-dir $(BUILD) --output-on-failure $(CTEST_ARGS)

bench: build
	@bash tools/run-benchmarks.sh $(BUILD)

clean:
	rm -rf $(BUILD)

# The pipeline (valves, fsi, metrics, report, sweep) and the demo live in mk/*.mk.
-include mk/*.mk

# Until the pipeline fragment defines pipeline-demo, `make demo` runs what exists and says so.
demo: build
	@if $(MAKE) -n pipeline-demo >/dev/null 2>&1; then \
	  $(MAKE) --no-print-directory pipeline-demo; \
	else \
	  bash tools/demo-partial.sh $(BUILD); \
	fi
