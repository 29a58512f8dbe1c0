# Thin entry point: set-up (Debian packages), configure, build, run. The real build is CMake.
#   make demo    install what is missing, build (Release, build/), run the main job
#   make test    same set-up, run the whole test suite with ctest
#   make bench   build and run the benchmarks
#   make sanitize  the tests under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), without the
#                  300-run statistical diagnosis suite (it runs in `make test`)
#   make fuzz    the libFuzzer harnesses of the input readers (clang-14, build-fuzz/), FUZZ_SECONDS each
# Options: WERROR=ON (warnings are errors, used by CI), JOBS=N.

BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
WERROR ?= OFF
DEBIAN_PACKAGES := cmake g++ make pkg-config libsundials-dev libsuitesparse-dev libeigen3-dev libgtest-dev \
  libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libfmt-dev libceres-dev gnuplot-nox
FUZZ_PACKAGES := cmake make clang-14 libfuzzer-14-dev nlohmann-json3-dev libfmt-dev libeigen3-dev libsuitesparse-dev
FUZZ_SECONDS ?= 60
CMAKE_FLAGS := -DCMAKE_BUILD_TYPE=Release -DEDRIVE_WERROR=$(WERROR)

.PHONY: deps fuzz-deps configure build demo test bench sanitize fuzz clean

# $(call install_missing,PACKAGES): installs the missing Debian packages as root, else prints the command.
define install_missing
	@missing=""; for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = "0" ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null || exit 1; \
	  else \
	    echo "missing Debian packages; run as root:"; \
	    echo "  apt-get update && apt-get install -y$$missing"; \
	    exit 1; \
	  fi; \
	fi
endef

deps:
	$(call install_missing,$(DEBIAN_PACKAGES))

fuzz-deps:
	$(call install_missing,$(FUZZ_PACKAGES))

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DEDRIVE_BUILD_TESTS=ON -DEDRIVE_BUILD_BENCHMARKS=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

demo: build
	@./$(BUILD)/edrive demo --out-dir out

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

bench: build
	@./$(BUILD)/tests/bench/edrive_bench
	@./$(BUILD)/tests/bench/edrive_bench_map
	@./$(BUILD)/tests/bench/edrive_bench_thermal
	@./$(BUILD)/tests/bench/edrive_bench_cycle

sanitize: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEDRIVE_SANITIZE=ON -DEDRIVE_WERROR=$(WERROR) \
	  -DEDRIVE_BUILD_TESTS=ON -DEDRIVE_BUILD_BENCHMARKS=OFF >/dev/null
	@cmake --build build-asan -j$(JOBS) --target edrive_tests
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build-asan --output-on-failure -j$(JOBS) -E 'DiagnoseHiddenEffects'

# Only the readers are compiled (tests/fuzz/CMakeLists.txt); exits non-zero on any crash, sanitizer report or hang.
fuzz: fuzz-deps
	@CXX=clang++-14 CC=clang-14 cmake -S . -B build-fuzz -DEDRIVE_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug -DEDRIVE_WERROR=$(WERROR) >/dev/null
	@cmake --build build-fuzz -j$(JOBS)
	@FUZZ_SECONDS=$(FUZZ_SECONDS) tests/fuzz/run_fuzz.sh build-fuzz

clean:
	rm -rf $(BUILD) build-asan build-fuzz out
