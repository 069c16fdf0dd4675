# The two set-up commands of the README: `make demo` and `make test`. Both install
# missing Debian packages first (scripts/install-deps.sh holds the one list).
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
DEMO_OUT ?= demo

.PHONY: all deps configure build test demo bench clean format model model-learned

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD_DIR)/CMakeCache.txt

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

demo: build
	./scripts/demo.sh $(BUILD_DIR) $(DEMO_OUT)

# The shipped H3 model (models/h3_d40_T1.pt): training data and training, about
# 16 seconds on two cores.
model: build
	./scripts/make_model.sh $(BUILD_DIR)

# The learned planner's model (models/cost_to_go.json): cost-to-go datasets,
# two DAgger rounds, training, a development check after each round
# (scripts/make_learned_model.sh; about 15 minutes on two cores).
model-learned: build
	./scripts/make_learned_model.sh $(BUILD_DIR)

bench: build
	$(BUILD_DIR)/bench/scout_bench --benchmark_min_time=0.2
	$(BUILD_DIR)/bench/scout_bench_planner
	$(BUILD_DIR)/bench/scout_bench_rollout
	./bench/large_maps.sh $(BUILD_DIR)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD_DIR)
