# The set-up commands of the README: `make demo`, `make test`, `make check`, and
# the hardening tiers `make sanitize`, `make sanitize-thread`, `make fuzz`. All
# install missing Debian packages first (scripts/install-deps.sh holds the one
# list). Tests carry one CTest label each: unit, e2e or reproduce.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
DEMO_OUT ?= demo

.PHONY: all deps configure build test check demo bench clean format model model-learned \
        fuzz fuzz-build sanitize sanitize-thread check-notorch

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD_DIR)/CMakeCache.txt

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Everything: unit, e2e and reproduce tiers.
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The unit tier only (under a minute once built): just the unit test executables.
check: configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target unit_tests
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -L unit

# The demo needs the tool only, not the tests and benchmarks.
demo: configure
	cmake --build $(BUILD_DIR) -j $(JOBS) --target scout
	./scripts/demo.sh $(BUILD_DIR) $(DEMO_OUT)

# Without libtorch (SCOUT_WITH_TORCH=OFF): the core, io, viz, experiment, the
# torch-free learning code and the tool must build, and the unit tier pass.
NOTORCH_BUILD_DIR ?= build-notorch
$(NOTORCH_BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(NOTORCH_BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DSCOUT_WITH_TORCH=OFF \
	  -DSCOUT_BUILD_BENCHMARKS=OFF -DSCOUT_BUILD_PYTHON=OFF

check-notorch: deps $(NOTORCH_BUILD_DIR)/CMakeCache.txt
	cmake --build $(NOTORCH_BUILD_DIR) -j $(JOBS) --target scout unit_tests
	cd $(NOTORCH_BUILD_DIR) && ctest --output-on-failure -j $(JOBS) -L unit

# AddressSanitizer + UndefinedBehaviorSanitizer on the unit tier: any report
# stops the test (halt_on_error) and fails it. libtorch is not instrumented, so
# this tier builds without it (the torch code is the one part it leaves out).
ASAN_BUILD_DIR ?= build-asan
# GCC 12 warns falsely (maybe-uninitialized, inside libstdc++'s std::regex) at
# -O1 with the sanitizers, and the build treats warnings as errors.
SAN_FLAGS = -O1 -g -fno-omit-frame-pointer -Wno-maybe-uninitialized
$(ASAN_BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(ASAN_BUILD_DIR) -DCMAKE_BUILD_TYPE=None -DSCOUT_WITH_TORCH=OFF \
	  -DCMAKE_CXX_FLAGS="$(SAN_FLAGS) -fsanitize=address,undefined -fno-sanitize-recover=all" \
	  -DSCOUT_BUILD_BENCHMARKS=OFF -DSCOUT_BUILD_EXAMPLES=OFF -DSCOUT_BUILD_PYTHON=OFF

sanitize: deps $(ASAN_BUILD_DIR)/CMakeCache.txt
	cmake --build $(ASAN_BUILD_DIR) -j $(JOBS) --target unit_tests
	cd $(ASAN_BUILD_DIR) && \
	  ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -L unit

# ThreadSanitizer on the threaded code: the runner, the oracle, the dataset
# builders, the worker pools and the rollout evaluator (their unit tests).
TSAN_BUILD_DIR ?= build-tsan
TSAN_TESTS ?= RunnerTest|Oracle|Dataset|CostToGoDataset|WorkerPool|PersistentWorkers|Rollout|Clairvoyant
$(TSAN_BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(TSAN_BUILD_DIR) -DCMAKE_BUILD_TYPE=None -DSCOUT_WITH_TORCH=OFF \
	  -DCMAKE_CXX_FLAGS="$(SAN_FLAGS) -fsanitize=thread" \
	  -DSCOUT_BUILD_BENCHMARKS=OFF -DSCOUT_BUILD_EXAMPLES=OFF -DSCOUT_BUILD_PYTHON=OFF

sanitize-thread: deps $(TSAN_BUILD_DIR)/CMakeCache.txt
	cmake --build $(TSAN_BUILD_DIR) -j $(JOBS) --target scout_experiment_tests scout_learn_core_tests \
	  scout_core_tests scout_rollout_tests
	cd $(TSAN_BUILD_DIR) && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --output-on-failure -j $(JOBS) -L unit -R '$(TSAN_TESTS)'

# The shipped H3 model (models/h3_d40_T1.pt): training data and training, about
# 16 seconds on two cores.
model: build
	./scripts/make_model.sh $(BUILD_DIR)

# The learned planner's model (models/cost_to_go.json): cost-to-go datasets,
# two DAgger rounds, training, a development check after each round
# (scripts/make_learned_model.sh; 211 s on two cores, configs/README.md).
model-learned: build
	./scripts/make_learned_model.sh $(BUILD_DIR)

# libFuzzer targets (fuzz/README.md): clang, ASan and UBSan, without libtorch, in
# their own build folder; every target runs FUZZ_SECONDS on its corpus (a copy,
# so fuzz/corpus/ keeps only the checked-in seeds). Any crash, hang (over
# FUZZ_TIMEOUT s per input) or out-of-memory (over FUZZ_RSS_MB) fails.
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TIMEOUT ?= 2
FUZZ_RSS_MB ?= 2048
FUZZ_TARGETS ?= pgm png ros_yaml movingai_map houseexpo scen config npy model_card cost_to_go_model results_db
FUZZ_FLAGS = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all \
             -fno-omit-frame-pointer -O1 -gline-tables-only

$(FUZZ_BUILD_DIR)/CMakeCache.txt:
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD_DIR) -DCMAKE_BUILD_TYPE=None \
	  -DCMAKE_CXX_FLAGS="$(FUZZ_FLAGS)" -DSCOUT_BUILD_FUZZERS=ON -DSCOUT_WITH_TORCH=OFF \
	  -DSCOUT_BUILD_TESTS=OFF -DSCOUT_BUILD_BENCHMARKS=OFF -DSCOUT_BUILD_EXAMPLES=OFF \
	  -DSCOUT_BUILD_CLI=OFF -DSCOUT_BUILD_PYTHON=OFF

fuzz-build: deps $(FUZZ_BUILD_DIR)/CMakeCache.txt
	cmake --build $(FUZZ_BUILD_DIR) -j $(JOBS) --target fuzzers

fuzz: fuzz-build
	./scripts/fuzz.sh $(FUZZ_BUILD_DIR) $(FUZZ_SECONDS) $(FUZZ_TIMEOUT) $(FUZZ_RSS_MB) $(FUZZ_TARGETS)

bench: build
	$(BUILD_DIR)/bench/scout_bench --benchmark_min_time=0.2
	$(BUILD_DIR)/bench/scout_bench_planner
	$(BUILD_DIR)/bench/scout_bench_rollout
	./bench/large_maps.sh $(BUILD_DIR)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD_DIR) $(ASAN_BUILD_DIR) $(TSAN_BUILD_DIR) $(NOTORCH_BUILD_DIR) $(FUZZ_BUILD_DIR)
