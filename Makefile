# vfo: the README's commands. Every set-up step for a fresh Debian 12 machine lives here.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
# vfo spy: lcm-spy's windows (a JRE with AWT), its charts (jchart2d and the two jars its manifest names);
# Xvfb for the test that opens a chart (tests/python/test_spy.py, make spy-screenshot).
SPY_PACKAGES := openjdk-17-jre libjchart2d-java libjide-oss-java libxmlgraphics-commons-java xvfb
APT_PACKAGES := build-essential cmake pkg-config libeigen3-dev libgtest-dev libgmock-dev \
                libglib2.0-dev libsodium-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev iproute2 python3-venv clang ccache \
                openjdk-17-jdk-headless libopencv-dev libapriltag-dev $(SPY_PACKAGES)
# make screenshot only: a virtual X server and Mesa's software Vulkan (lavapipe) for the Rerun viewer.
SCREENSHOT_PACKAGES := xvfb xauth mesa-vulkan-drivers
CPP_BUILD := build/cpp
SAN_BUILD := build/sanitize
FUZZ_BUILD := build/fuzz
# ccache: the wheel (make install) compiles the library and programs make cpp has compiled, with the
# same flags; their objects come from this cache (kept inside the checkout) instead of a second compile.
# (Each only when not already set in the environment or on the command line.)
export CCACHE_DIR ?= $(CURDIR)/build/ccache
export CMAKE_CXX_COMPILER_LAUNCHER ?= ccache
export CMAKE_C_COMPILER_LAUNCHER ?= ccache
# One compiler name for both builds (ccache tells /usr/bin/c++ and /usr/bin/g++ apart; CMake and
# scikit-build-core would pick one each): g++/gcc unless CXX/CC come from the environment or the
# command line. make fuzz-build names clang itself.
ifeq ($(origin CXX),default)
export CXX := g++
endif
ifeq ($(origin CC),default)
export CC := gcc
endif
# pytest's workers: most of the suite waits on real-time runs (LCM, 64 Hz), two at once halve its wall time.
PYTEST_WORKERS ?= 2
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps venv install cpp cpp-test py-test test demo bench clean sanitize fuzz fuzz-build fuzz-smoke soak screenshot \
        spy-screenshot

all: install cpp

# Debian packages, installed only when missing (apt-get update first only if needed).
deps:
	@missing=$$(for p in $(APT_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:" $$missing; \
	  $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing \
	    || { $(SUDO) apt-get update -q && $(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing; }; \
	fi

$(VENV)/.stamp: pyproject.toml | deps
	python3 -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q "scikit-build-core>=0.10" "pybind11>=2.12" "lcm==1.5.3" numpy matplotlib pytest cmake ninja "rerun-sdk==0.41.0"
	touch $@

venv: $(VENV)/.stamp

# The Python package (extension vfo_py._core, vfo_lcm, the vfo programs) into the venv.
install: venv
	$(PIP) install -q --no-build-isolation ".[test,pandas]"

# The C++ library, programs and GoogleTest suite, configured against the venv's lcm wheel.
cpp: venv
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake -S . -B $(CPP_BUILD) -G Ninja -DVFO_BUILD_TESTS=ON \
	  -DPython_EXECUTABLE=$(CURDIR)/$(PY) -DCMAKE_BUILD_TYPE=Release
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake --build $(CPP_BUILD) -j2

cpp-test: cpp
	cd $(CPP_BUILD) && PATH=$(CURDIR)/$(VENV)/bin:$$PATH ctest --output-on-failure -j2

py-test: install
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH $(PY) -m pytest -q -n $(PYTEST_WORKERS)

# make sanitize is not part of it (its build alone takes ~6.5 CPU-minutes, 8–10 min wall on 2 cores,
# more than this suite's budget); CI (.ci/run) runs it after make test.
test: cpp-test py-test fuzz-smoke

# The GoogleTest suite (closed-loop simulations included) under ASan + UBSan in its own build
# directory; any finding fails (VFO_SANITIZE=ON: -fno-sanitize-recover=all).
sanitize: venv
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake -S . -B $(SAN_BUILD) -G Ninja -DVFO_BUILD_TESTS=ON -DVFO_SANITIZE=ON \
	  -DPython_EXECUTABLE=$(CURDIR)/$(PY) -DCMAKE_BUILD_TYPE=RelWithDebInfo
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake --build $(SAN_BUILD) -j2
	cd $(SAN_BUILD) && PATH=$(CURDIR)/$(VENV)/bin:$$PATH \
	  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j2

# libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined) in their own build directory.
# `make fuzz` runs each for FUZZ_RUNS executions (or FUZZ_SECONDS); `make fuzz-smoke` ~20 s each.
# New inputs go to build/fuzz/corpus/<target> (the committed seeds in fuzz/corpus/<target> stay
# as they are); crashes to build/fuzz/artifacts/.
FUZZ_TARGETS := station config
FUZZ_RUNS ?= 1000000
FUZZ_SECONDS ?= 1800
FUZZ_SMOKE_SECONDS ?= 20
fuzz-build: venv
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja -DVFO_BUILD_FUZZERS=ON \
	  -DVFO_BUILD_APPS=OFF -DPython_EXECUTABLE=$(CURDIR)/$(PY) -DCMAKE_BUILD_TYPE=RelWithDebInfo
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake --build $(FUZZ_BUILD) -j2 --target $(addprefix fuzz_,$(FUZZ_TARGETS))

define run_fuzzer
	mkdir -p $(FUZZ_BUILD)/corpus/$(1) $(FUZZ_BUILD)/artifacts
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(FUZZ_BUILD)/fuzz/fuzz_$(1) $(FUZZ_BUILD)/corpus/$(1) fuzz/corpus/$(1) fuzz/regressions/$(1) \
	  -artifact_prefix=$(FUZZ_BUILD)/artifacts/$(1)- -print_final_stats=1 -max_len=4096 $(2) 2>&1 \
	  | tee $(FUZZ_BUILD)/$(1).log | grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|stat::number_of_executed_units|stat::average_exec_per_sec|ERROR|SUMMARY"; \
	  test $${PIPESTATUS[0]} -eq 0
endef

fuzz: fuzz-build
	$(call run_fuzzer,station,-runs=$(FUZZ_RUNS) -max_total_time=$(FUZZ_SECONDS))
	$(call run_fuzzer,config,-runs=$(FUZZ_RUNS) -max_total_time=$(FUZZ_SECONDS))

fuzz-smoke: fuzz-build
	$(call run_fuzzer,station,-max_total_time=$(FUZZ_SMOKE_SECONDS))
	$(call run_fuzzer,config,-max_total_time=$(FUZZ_SMOKE_SECONDS))

# Soak: lock-step robot at full speed against the station for SOAK_SECONDS of wall
# time in a private network namespace; frames, NaN count, RSS start/end and error RMS per window.
SOAK_SECONDS ?= 3600
SOAK_WINDOW ?= 300
soak: install
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH $(PY) tools/soak.py --seconds $(SOAK_SECONDS) --window $(SOAK_WINDOW) \
	  --out results/soak.json

demo: install
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH $(PY) -m vfo_py.demo

# results/rerun_view.png: the Rerun viewer (headless X, software rendering) showing the recording
# `vfo run configs/paper.toml --rerun` writes. Not part of `make test`.
screenshot: install
	$(MAKE) deps APT_PACKAGES="$(SCREENSHOT_PACKAGES)"
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH vfo run configs/paper.toml --no-plots --out results/screenshot_run --force \
	  --rerun results/rerun_view.rrd
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH unshare $(if $(SUDO),-r) -n -p -f \
	  tools/rerun_screenshot.sh results/rerun_view.rrd $(CURDIR)/results/rerun_view.png
	@echo "written results/rerun_view.png"

# docs/lcm_spy_chart.png: lcm-spy (vfo spy's command line) on a virtual X server watching a
# vfo-station run in a private network namespace, with the chart of ‖e*‖ it opens (tools/spy_screenshot.py).
spy-screenshot: install
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH $(PY) tools/spy_screenshot.py results/spy_screenshot --seconds 10 \
	  --png docs/lcm_spy_chart.png

# Benchmarks (not tests: nothing fails on speed); writes bench/results.json and bench/RESULTS.md.
# The plant and experiment speed-ups are measured against the same benchmarks of an older commit
# (BENCH_BASE, the reference of the speed targets), built beside from this repository's history (git archive:
# nothing is downloaded) into build/bench-base; BENCH_BEFORE=path/to/vfo_bench uses another
# build instead, BENCH_BEFORE=none leaves those rows out (e.g. a shallow clone).
BENCH_BASE ?= 9739f1e
BENCH_BEFORE ?= build/bench-base/build/bench/vfo_bench
bench: install
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake -S . -B $(CPP_BUILD) -G Ninja -DVFO_BUILD_TESTS=ON -DVFO_BUILD_BENCHMARKS=ON \
	  -DPython_EXECUTABLE=$(CURDIR)/$(PY) -DCMAKE_BUILD_TYPE=Release
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake --build $(CPP_BUILD) -j2 --target vfo_bench vfo-station vfo-robot-sim vfo_lcm_peer vfo_lcm_echo \
	  vfo_skid_oracle_study
	if [ "$(BENCH_BEFORE)" = build/bench-base/build/bench/vfo_bench ] && [ ! -x $(BENCH_BEFORE) ]; then \
	  rm -rf build/bench-base && mkdir -p build/bench-base/src && \
	  git archive $(BENCH_BASE) | tar -x -C build/bench-base/src && \
	  PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake -S build/bench-base/src -B build/bench-base/build -G Ninja \
	    -DVFO_BUILD_TESTS=OFF -DVFO_BUILD_BENCHMARKS=ON -DPython_EXECUTABLE=$(CURDIR)/$(PY) -DCMAKE_BUILD_TYPE=Release && \
	  PATH=$(CURDIR)/$(VENV)/bin:$$PATH cmake --build build/bench-base/build -j2 --target vfo_bench; fi
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH $(PY) bench/run_all.py --cpp-bench $(CPP_BUILD)/bench/vfo_bench \
	  $(if $(filter-out none,$(BENCH_BEFORE)),--before-bench $(BENCH_BEFORE))

clean:
	rm -rf build $(VENV) results
