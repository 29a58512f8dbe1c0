# libFuzzer harnesses of the input readers (EDRIVE_FUZZ=ON; clang only; `make fuzz` builds them in build-fuzz/
# and runs them with tests/fuzz/run_fuzz.sh). Only the reader sources are compiled, into one small library
# instrumented for coverage with ASan + UBSan: no solver, components or models, so the build stays short.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "EDRIVE_FUZZ needs clang with libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

# UB stops the run like a crash (-fno-sanitize-recover), so a UBSan report is a finding, not a log line.
set(EDRIVE_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_library(edrive_fuzz_readers STATIC
  ${PROJECT_SOURCE_DIR}/lib/csv_table.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/json_reader.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/gearbox_spec.cpp
  ${PROJECT_SOURCE_DIR}/models/analysis/operating_point.cpp
  ${PROJECT_SOURCE_DIR}/models/vehicle/drive_cycle.cpp
  ${PROJECT_SOURCE_DIR}/models/thermal/bench_run.cpp)
target_include_directories(edrive_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
# -O1 -g: fast enough to fuzz, readable stack traces; asserts stay on whatever the build type.
target_compile_options(edrive_fuzz_readers PUBLIC -O1 -g -UNDEBUG ${EDRIVE_FUZZ_SANITIZERS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(edrive_fuzz_readers PUBLIC ${EDRIVE_FUZZ_SANITIZERS})
target_link_libraries(edrive_fuzz_readers PUBLIC fmt::fmt nlohmann_json::nlohmann_json PRIVATE edrive_warnings)

add_custom_target(edrive_fuzzers)
foreach(harness fuzz_gearbox_spec fuzz_measured_map fuzz_drive_cycle fuzz_bench_run fuzz_name_value)
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${harness} PRIVATE edrive_fuzz_readers edrive_warnings)
  add_dependencies(edrive_fuzzers ${harness})
endforeach()
