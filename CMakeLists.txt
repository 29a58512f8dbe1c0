cmake_minimum_required(VERSION 3.25)
project(edrive VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EDRIVE_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(EDRIVE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(EDRIVE_BUILD_TESTS "Build the unit tests" ON)
option(EDRIVE_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(EDRIVE_FUZZ "Build only the libFuzzer harnesses (clang, own build directory: make fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

add_library(edrive_warnings INTERFACE)
target_compile_options(edrive_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(EDRIVE_WERROR)
  target_compile_options(edrive_warnings INTERFACE -Werror)
endif()
if(EDRIVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz build needs the input readers only (tests/fuzz/CMakeLists.txt), none of the libraries below.
if(EDRIVE_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(SUNDIALS 6.4 REQUIRED)
find_package(SuiteSparseKLU REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Ceres REQUIRED)

# lib/: the DAE framework.
add_library(edrive_lib STATIC
  lib/parameter_set.cpp lib/sparse_pattern.cpp lib/component.cpp lib/system.cpp lib/model.cpp
  lib/result.cpp lib/registry.cpp lib/effect_catalogue.cpp lib/csv_table.cpp lib/warning_log.cpp lib/warning_listener.cpp)
target_include_directories(edrive_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(edrive_lib PUBLIC fmt::fmt Eigen3::Eigen PRIVATE SuiteSparse::KLU edrive_warnings)

# solver/: IDA(S) + KLU transient with events, steady state.
add_library(edrive_solver STATIC solver/transient_solver.cpp solver/ida_session.cpp solver/ida_callbacks.cpp solver/ida_failure_report.cpp solver/sensitivity_residual_cache.cpp solver/absolute_tolerances.cpp solver/chatter_guard.cpp solver/serial_vector_ops.cpp solver/steady_state_solver.cpp solver/klu_factorization.cpp solver/step_quadrature.cpp)
target_link_libraries(edrive_solver PUBLIC edrive_lib
  PRIVATE SUNDIALS::idas_shared SUNDIALS::sunlinsolklu_shared SUNDIALS::sunmatrixsparse_shared
          SUNDIALS::nvecserial_shared SuiteSparse::KLU edrive_warnings)

# components/: physics, one domain per folder. Linked whole-archive so every component's registry entry
# (a static initialiser in its .cpp) is kept.
file(GLOB EDRIVE_COMPONENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/components/*/*.cpp)
add_library(edrive_components STATIC ${EDRIVE_COMPONENT_SOURCES})
target_link_libraries(edrive_components PUBLIC edrive_lib PRIVATE edrive_warnings)

# models/: assembled models and the command-line tool.
file(GLOB_RECURSE EDRIVE_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp)
list(FILTER EDRIVE_MODEL_SOURCES EXCLUDE REGEX ".*/models/cli/.*")
add_library(edrive_models STATIC ${EDRIVE_MODEL_SOURCES})
target_link_libraries(edrive_models PUBLIC "$<LINK_LIBRARY:WHOLE_ARCHIVE,edrive_components>" edrive_solver nlohmann_json::nlohmann_json
  PRIVATE Ceres::ceres edrive_warnings)

add_library(edrive::edrive ALIAS edrive_models)

file(GLOB EDRIVE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/cli/*.cpp)
add_executable(edrive ${EDRIVE_CLI_SOURCES})
target_link_libraries(edrive PRIVATE edrive_models CLI11::CLI11 edrive_warnings)
target_compile_definitions(edrive PRIVATE EDRIVE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

if(EDRIVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(EDRIVE_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
