# Every scene in examples/ and every include file in stdlib/ checks cleanly (no errors, no
# warnings) and every example renders at a small size with finite pixels.
add_executable(examples_tests examples_test.cpp)
target_link_libraries(examples_tests PRIVATE GTest::gtest_main snell_options)
target_compile_definitions(examples_tests PRIVATE
    SNELL_BINARY="$<TARGET_FILE:snell>"
    SNELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(examples_tests snell)
gtest_discover_tests(examples_tests DISCOVERY_TIMEOUT 30)
