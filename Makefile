# Convenience targets for people who have make; ./run.sh and ./test.sh need nothing but bash.
.PHONY: all deps build run test debug test-debug bench clean
all: build
deps:
	./toolchain/install-deps.sh
build:
	./toolchain/build.sh host
run:
	./run.sh
test:
	./test.sh
debug:
	./toolchain/build.sh host-debug
test-debug: debug
	ctest --preset host-debug
bench: build
	for b in build/host/bin/trot_bench_*; do $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; done
clean:
	rm -rf build
