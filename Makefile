# One entry point for people and CI. Every target sets up what it needs first (idempotently).
SHELL := /bin/bash
JOBS ?= $(shell nproc)
PRESET ?= release
CTEST_FLAGS ?= --output-on-failure -j $(JOBS)

.PHONY: setup configure build run test check asan tsan fuzz cross bench format format-check clean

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

# Sanitizer builds running every test (but the long benchmark smoke runs), the NAO V6 build, and fuzz smoke runs.
check: asan tsan cross fuzz

asan: setup
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build/asan $(CTEST_FLAGS) -LE long

tsan: setup
	cmake --preset tsan >/dev/null
	cmake --build --preset tsan -j $(JOBS)
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/tests/tsan.supp \
	  ctest --test-dir build/tsan $(CTEST_FLAGS) -LE long

cross: setup
	cmake --preset nao-v6 >/dev/null
	cmake --build --preset nao-v6 -j $(JOBS)

FUZZ_SECONDS ?= 30
fuzz: setup
	cmake --preset fuzz >/dev/null
	cmake --build --preset fuzz -j $(JOBS) --target ConfigFuzz MethodCallFuzz GameControllerFuzz TeamMessageFuzz
	./tests/fuzz/run.sh build/fuzz/bin $(FUZZ_SECONDS)

bench: build
	./build/bin/splkit bench memory --json build/bench_memory.json
	./build/bin/splkit bench controller --json build/bench_controller.json
	./build/bin/splkit bench sim --json build/bench_sim.json
	./build/bin/splkit bench teamcomm --json build/bench_teamcomm.json
	./build/bin/splkit bench allocation --json build/bench_allocation.json
	./build/bin/splkit bench walk --json build/bench_walk.json
	./build/bin/splkit bench vision --json build/bench_vision.json
	./build/$(PRESET)/bin/splkit_microbench --benchmark_min_time=0.2

format:
	git ls-files '*.h' '*.cpp' | xargs clang-format -i

format-check:
	git ls-files '*.h' '*.cpp' | xargs clang-format --dry-run --Werror

clean:
	rm -rf build
