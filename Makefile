# Thin wrapper over CMake. `make run` and `make test` install missing packages first.
BUILD      ?= build/release
ASAN_BUILD ?= build/asan
TSAN_BUILD ?= build/tsan
GEN        := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")
JOBS       ?= $(shell nproc)

.PHONY: all deps build run test test-asan test-tsan bench clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD)/build.ninja $(BUILD)/Makefile:
	cmake -S . -B $(BUILD) $(GEN) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

run: build
	$(BUILD)/evoquarium $(ARGS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The window tests are left out under the sanitizers (EVQ_GUI=OFF): Mesa and Xlib are not
# instrumented and report allocations of their own as leaks. The sandbox's panel logic
# (tests/app) still runs.
test-asan: deps
	cmake -S . -B $(ASAN_BUILD) $(GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEVQ_SANITIZE=ON -DEVQ_BENCH=OFF -DEVQ_GUI=OFF
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

# Tests launched under mpirun are left out: Open MPI's TCP transport (mca_btl_tcp) takes its
# own locks in an order ThreadSanitizer reports as a potential deadlock, inside Open MPI. The
# threads of engine/dist (EvalThreads, Doorbell) are tested here without mpirun.
test-tsan: deps
	cmake -S . -B $(TSAN_BUILD) $(GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEVQ_TSAN=ON -DEVQ_BENCH=OFF -DEVQ_GUI=OFF
	cmake --build $(TSAN_BUILD) -j $(JOBS)
	cd $(TSAN_BUILD) && TSAN_OPTIONS=halt_on_error=1 ctest --output-on-failure -j $(JOBS) -R 'Thread|Parallel|Background|Determin|SpeedMeter|TrainingRun|Rescore|EvalThreads|Doorbell|Curriculum' -E 'Mpirun'

bench: build
	@for b in $(BUILD)/*_bench; do echo "== $$b"; $$b; done

clean:
	rm -rf build
