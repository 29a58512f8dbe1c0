# libFuzzer harnesses of the input readers (EDRIVE_FUZZ=ON; clang only; `make fuzz` builds them in build-fuzz/
# and runs them with tests/fuzz/run_fuzz.sh). Only the sources the harnesses call are compiled, instrumented for
# coverage with ASan + UBSan: the readers in one small library, and for the model harness the builder with the
# components it places and lib/ (not solver/, the other components, models, CLI or tests), so the build stays short.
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
  ${PROJECT_SOURCE_DIR}/models/gearbox/spelling.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/gearbox_spec.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/gearbox_spec_reader.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/gear_pair_spec.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/gearbox_consistency.cpp
  ${PROJECT_SOURCE_DIR}/components/losses/helical_gear_geometry.cpp
  ${PROJECT_SOURCE_DIR}/models/analysis/operating_point.cpp
  ${PROJECT_SOURCE_DIR}/models/vehicle/drive_cycle.cpp
  ${PROJECT_SOURCE_DIR}/models/thermal/bench_run.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/json_text_scanner.cpp
  ${PROJECT_SOURCE_DIR}/models/gearbox/json_text_patch.cpp
  ${PROJECT_SOURCE_DIR}/models/diagnose/applied_effects.cpp)
target_include_directories(edrive_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR})
# -O1 -g: fast enough to fuzz, readable stack traces; asserts stay on whatever the build type.
target_compile_options(edrive_fuzz_readers PUBLIC -O1 -g -UNDEBUG ${EDRIVE_FUZZ_SANITIZERS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(edrive_fuzz_readers PUBLIC ${EDRIVE_FUZZ_SANITIZERS})
target_link_libraries(edrive_fuzz_readers PUBLIC fmt::fmt nlohmann_json::nlohmann_json PRIVATE edrive_warnings)

# fuzz_gearbox_model also builds the model from an accepted data file: the builder, the components it places and
# lib/ on top of the readers (see the harness for why not the whole bench).
find_package(SuiteSparseKLU REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
set(EDRIVE_FUZZ_MODEL_SOURCES
  lib/component.cpp lib/model.cpp lib/parameter_set.cpp lib/registry.cpp lib/effect_catalogue.cpp lib/sparse_pattern.cpp
  lib/system.cpp lib/warning_log.cpp lib/warning_listener.cpp
  components/losses/bearing_schaeffler.cpp components/losses/churning_changenet.cpp components/losses/churning_iso_tr14179.cpp
  components/losses/gear_pair.cpp components/losses/seal_iso_tr14179.cpp
  components/losses/shaft_statics.cpp components/losses/spin_loss_effects.cpp components/losses/sump_geometry.cpp components/lubricant/lubricant.cpp
  components/rotary/inertia.cpp components/signal/constant.cpp
  models/gearbox/gearbox_builder.cpp)
list(TRANSFORM EDRIVE_FUZZ_MODEL_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
add_library(edrive_fuzz_model STATIC ${EDRIVE_FUZZ_MODEL_SOURCES})
target_compile_options(edrive_fuzz_model PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(edrive_fuzz_model PUBLIC edrive_fuzz_readers Eigen3::Eigen PRIVATE SuiteSparse::KLU edrive_warnings)

add_custom_target(edrive_fuzzers)
function(edrive_fuzzer harness library)
  add_executable(${harness} ${harness}.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${harness} PRIVATE ${library} edrive_warnings)
  add_dependencies(edrive_fuzzers ${harness})
endfunction()
foreach(harness fuzz_gearbox_spec fuzz_measured_map fuzz_drive_cycle fuzz_bench_run fuzz_name_value fuzz_applied_effects)
  edrive_fuzzer(${harness} edrive_fuzz_readers)
endforeach()
edrive_fuzzer(fuzz_gearbox_model edrive_fuzz_model)
