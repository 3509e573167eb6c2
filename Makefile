# The two commands of the README, over the CMake presets. Each installs what is missing first.
#   make run    builds and opens the viewer on the bundled human (headless picture without a display)
#   make test   builds and runs every test
# Also: make build, make bench, make asan (tests under AddressSanitizer/UBSan), make clean.

SINEW := build/release/apps/sinew/sinew

.PHONY: run test build deps bench asan clean

deps:
	@bash scripts/install-deps.sh >&2

build: deps
	@cmake --preset release >&2
	@cmake --build --preset release >&2

run: build
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(SINEW) view; \
	else \
	  echo "make run: no display for the viewer (DISPLAY is not set); drawing sinew.png headless instead" >&2; \
	  $(SINEW) info models/human.xml && $(SINEW) render -o sinew.png && echo "wrote sinew.png: the bundled human waving"; \
	fi

test: build
	ctest --preset release -j2

bench: build
	build/release/bench/sinew_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	build/release/bench/sinew_bench_render --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	build/release/bench/sinew_bench_batch --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	bash bench/mujoco/run.sh

asan: deps
	@cmake --preset debug >/dev/null
	@cmake --build --preset debug
	ctest --preset debug -j2

clean:
	rm -rf build
