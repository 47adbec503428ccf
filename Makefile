# One entry point for people and CI. Every target sets up what it needs first (idempotently).
SHELL := /bin/bash
JOBS ?= $(shell nproc)
PRESET ?= release
CTEST_FLAGS ?= --output-on-failure -j $(JOBS)

.PHONY: setup configure build run test check asan tsan fuzz cross bench lint format format-check clean
.PHONY: bundle-v6 bundle-test

setup:
	./toolchain/setup.sh

configure: setup
	cmake --preset $(PRESET) >/dev/null

build: configure
	cmake --build --preset $(PRESET) -j $(JOBS)
	ln -sfn $(PRESET)/bin build/bin

run: build
	./build/bin/splkit sim --scenario lineup --out build/run

test: build
	ctest --test-dir build/$(PRESET) $(CTEST_FLAGS)

# The static checks, sanitizer builds running every test (but the long benchmark smoke runs), the NAO V6
# build, and fuzz smoke runs. The fuzz targets are built in the ASan build (clang, with libFuzzer's
# coverage instrumentation), so `fuzz` after `asan` only runs them.
check: lint asan tsan cross bundle-test fuzz

# Formatting, the layers' include rules, and no function over 80 lines outside tests (clang-tidy over the
# release configuration's compile commands; nothing needs to be built for it).
lint: configure format-check
	./toolchain/check-layers.sh
	./toolchain/check-function-size.sh build/$(PRESET) $(JOBS)

# The bad-input suite runs every case in the release build; under ASan+UBSan every BAD_INPUT_SAMPLE-th
# (each run of the instrumented program is several times slower), so every class is still covered.
BAD_INPUT_SAMPLE ?= 3
# Of the multi-process LoLA tests (label lola, 94 s under ASan), ASan runs the game, which drives every
# part of both processes; the rest run in the release build.
ASAN_LOLA_TESTS ?= LolaGame\.TwoAgainstTwo
asan: setup
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build/asan $(CTEST_FLAGS) -LE 'long|bad_input|lola'
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build/asan $(CTEST_FLAGS) -L lola -R '$(ASAN_LOLA_TESTS)'
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  SPLKIT_BAD_INPUT_SAMPLE=$(BAD_INPUT_SAMPLE) ctest --test-dir build/asan $(CTEST_FLAGS) -L bad_input

# TSan finds races between threads: tests labelled single_threaded start no second thread (tests/README.md
# says how that was established) and are left out here; they run in the release and ASan builds.
# The test binaries of motion, perception, behaviour and teamcomm hold single_threaded suites only, so TSan
# does not build them; CTest's placeholders for binaries not built (NAME_NOT_BUILT) are left out. A new
# binary with a test that starts a thread must join TSAN_TARGETS. The bad-input suite (label bad_input) runs
# the program as a child process and starts no thread itself: TSan neither builds nor runs it. Nor the
# multi-process LoLA tests (label lola, 198 s under TSan): the robot program's threads and LolaBody's I/O
# thread are under TSan in splkit_nao_tests.
TSAN_TARGETS := splkit splkit-robot splkit_framework_tests splkit_modules_tests splkit_sim_tests splkit_app_tests \
  splkit_integration_tests splkit_nao_tests
tsan: setup
	cmake --preset tsan >/dev/null
	cmake --build --preset tsan -j $(JOBS) --target $(TSAN_TARGETS)
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/tests/tsan.supp \
	  ctest --test-dir build/tsan $(CTEST_FLAGS) -LE 'long|single_threaded|bad_input|lola' -E '_NOT_BUILT$$'

# What the robot runs, for the NAO V6's Atom: the simulator, the program and the tests are left out
# (SPLKIT_BUILD_SIM off), so this also shows that nothing on the robot's side needs them.
cross: setup
	cmake --preset nao-v6 >/dev/null
	cmake --build --preset nao-v6 -j $(JOBS)

# The NAO V6 bundle (docs/robot-bundle.md): the nao-v6 build's robot program with every library it loads
# (the C library and its loader too), its configuration and the systemd user unit, in one archive that
# runs from any folder. toolchain/deploy.sh ROBOT installs it.
bundle-v6: setup
	cmake --preset nao-v6 >/dev/null
	cmake --build --preset nao-v6 -j $(JOBS) --target splkit-robot
	./toolchain/bundle.sh build/nao-v6 dist/splkit-nao-v6.tar.gz

# The bundle from an empty folder with an empty environment, against the simulator's LoLA server; the
# checks of that test themselves; and the deployment script's dry run.
bundle-test: bundle-v6
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS) --target splkit
	./tests/bundle/test-deploy-dry-run.sh
	./tests/bundle/test-bundle-refuses.sh dist/splkit-nao-v6.tar.gz
	./tests/bundle/test-bundle.sh dist/splkit-nao-v6.tar.gz build/release/bin/splkit

FUZZ_SECONDS ?= 30
FUZZ_TARGETS := ConfigFuzz MethodCallFuzz GameControllerFuzz TeamMessageFuzz VisionFuzz LolaFuzz
fuzz: setup
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS) --target $(FUZZ_TARGETS)
	./tests/fuzz/run.sh build/asan/bin $(FUZZ_SECONDS) $(JOBS)

bench: build
	./build/bin/splkit bench memory --json build/bench_memory.json
	./build/bin/splkit bench controller --json build/bench_controller.json
	./build/bin/splkit bench sim --json build/bench_sim.json
	./build/bin/splkit bench teamcomm --json build/bench_teamcomm.json
	./build/bin/splkit bench allocation --json build/bench_allocation.json
	./build/bin/splkit bench walk --json build/bench_walk.json
	./build/bin/splkit bench kick --json build/bench_kick.json
	./build/bin/splkit bench vision --json build/bench_vision.json
	./build/bin/splkit bench lola --json build/bench_lola.json
	./build/bin/splkit bench localisation --json build/bench_localisation.json
	./build/$(PRESET)/bin/splkit_microbench --benchmark_min_time=0.2

format:
	git ls-files '*.h' '*.cpp' | xargs clang-format -i

format-check:
	git ls-files '*.h' '*.cpp' | xargs clang-format --dry-run --Werror

clean:
	rm -rf build
