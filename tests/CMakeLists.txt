find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB EDRIVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(edrive_tests ${EDRIVE_TEST_SOURCES})
# The serial vector kernel test calls the library's own N_V*_Serial kernels.
target_link_libraries(edrive_tests PRIVATE edrive_models GTest::gtest GTest::gtest_main SUNDIALS::nvecserial_shared edrive_warnings)
target_compile_definitions(edrive_tests PRIVATE EDRIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(edrive_tests DISCOVERY_TIMEOUT 60)
# Command-line tests run the real tool.
add_dependencies(edrive_tests edrive)
target_compile_definitions(edrive_tests PRIVATE EDRIVE_CLI="$<TARGET_FILE:edrive>")
