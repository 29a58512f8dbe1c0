# Benchmarks of the core (Google Benchmark): the torsional-chain scaling run and the hand-coded IDAS + KLU
# baseline it is compared against. Built when EDRIVE_BUILD_BENCHMARKS is on; run with `make bench`.
find_package(benchmark REQUIRED)

add_executable(edrive_bench bench_chain.cpp hand_coded_chain.cpp)
target_link_libraries(edrive_bench PRIVATE edrive_models benchmark::benchmark
  SUNDIALS::idas_shared SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared SUNDIALS::nvecserial_shared
  edrive_warnings)

add_executable(edrive_bench_map bench_map.cpp)
target_link_libraries(edrive_bench_map PRIVATE edrive_models benchmark::benchmark edrive_warnings)
target_compile_definitions(edrive_bench_map PRIVATE EDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(edrive_bench_thermal bench_thermal.cpp)
target_link_libraries(edrive_bench_thermal PRIVATE edrive_models benchmark::benchmark edrive_warnings)
target_compile_definitions(edrive_bench_thermal PRIVATE EDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(edrive_bench_cycle bench_cycle.cpp)
target_link_libraries(edrive_bench_cycle PRIVATE edrive_models benchmark::benchmark edrive_warnings)
target_compile_definitions(edrive_bench_cycle PRIVATE EDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `make bench` (or `cmake --build <dir> --target bench`): build and run all benchmarks.
add_custom_target(bench COMMAND edrive_bench COMMAND edrive_bench_map COMMAND edrive_bench_thermal COMMAND edrive_bench_cycle
  DEPENDS edrive_bench edrive_bench_map edrive_bench_thermal edrive_bench_cycle USES_TERMINAL
  COMMENT "Running the edrive benchmarks")
