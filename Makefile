# The two commands of the README, over the CMake presets. Each installs what is missing first.
#   make run    builds the sinew tool and opens the viewer on the bundled human (headless picture
#               without a display); installs only what building and the viewer need
#   make test   builds everything and runs every test; installs the test tools too
# Also: make build, make bench, make asan (tests under AddressSanitizer/UBSan), make deb (the
# .deb, in build/release/deb), make clean.
# Both share build/release: `make run` on a fresh tree configures it without the tests and
# benchmarks (so it needs none of their packages) and leaves an existing configuration as it is;
# `make test` turns them on. Objects built by one serve the other.

SINEW := build/release/apps/sinew/sinew
ALL := -DSINEW_BUILD_TESTS=ON -DSINEW_BUILD_BENCH=ON

.PHONY: run test build deps deps-run bench asan deb clean

deps-run:
	@bash scripts/install-deps.sh run >&2

deps:
	@bash scripts/install-deps.sh test >&2

build: deps
	@cmake --preset release $(ALL) >&2
	@cmake --build --preset release >&2

run: deps-run
	@if [ -f build/release/CMakeCache.txt ]; then cmake --preset release >&2; \
	 else cmake --preset release -DSINEW_BUILD_TESTS=OFF -DSINEW_BUILD_BENCH=OFF >&2; fi
	@cmake --build --preset release --target sinew >&2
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
	build/release/bench/sinew_bench_physics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	bash bench/mujoco/run.sh

asan: deps
	@cmake --preset debug >/dev/null
	@cmake --build --preset debug
	ctest --preset debug -j2

deb: build
	rm -rf build/release/deb
	cpack --preset deb

clean:
	rm -rf build
