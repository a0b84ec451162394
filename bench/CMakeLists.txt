# C++ latency benchmarks. Built with the project's flags: a Release
# build is -O3 -DNDEBUG for x86-64 baseline (no -march), as users get it; pass
# e.g. -DCMAKE_CXX_FLAGS=-march=x86-64-v3 to measure a tuned build.
add_executable(shipbs_latency latency.cpp)
target_link_libraries(shipbs_latency PRIVATE shipbs::core)
target_compile_options(shipbs_latency PRIVATE -Wall -Wextra -Wpedantic)

# Whole-run throughput of the raw C++ loop (the baseline of bench/bench_batch.py).
add_executable(shipbs_throughput throughput.cpp)
target_link_libraries(shipbs_throughput PRIVATE shipbs::core)
target_compile_options(shipbs_throughput PRIVATE -Wall -Wextra -Wpedantic)

# The autopilot against the plant paced by clock_nanosleep at 1 kHz / 100 Hz, with mlockall and
# SCHED_FIFO where permitted (docs/onboard.md; bench/rt_study.sh runs it beside cyclictest).
add_executable(shipbs_rt rt.cpp)
target_link_libraries(shipbs_rt PRIVATE shipbs::core)
target_compile_options(shipbs_rt PRIVATE -Wall -Wextra -Wpedantic)

# The registered thrust allocators on the same demands: tau error, effort, ns per allocation
# (docs/actuators.md, "Choosing an allocator").
add_executable(shipbs_allocators allocators.cpp)
target_link_libraries(shipbs_allocators PRIVATE shipbs::core)
target_compile_options(shipbs_allocators PRIVATE -Wall -Wextra -Wpedantic)
