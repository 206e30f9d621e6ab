# Golden tests: every tests/lang/*.scene runs through the snell binary and its output is
# compared with x.out (stdout) and/or x.err (stderr). The case list is read from the folder at
# test time, so adding a case needs no CMake edit. SNELL_UPDATE_GOLDEN=1 rewrites the files.
add_executable(lang_golden_tests golden_test.cpp)
target_link_libraries(lang_golden_tests PRIVATE GTest::gtest_main snell_options)
target_compile_definitions(lang_golden_tests PRIVATE
    SNELL_BINARY="$<TARGET_FILE:snell>"
    SNELL_LANG_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(lang_golden_tests snell)
gtest_discover_tests(lang_golden_tests DISCOVERY_TIMEOUT 30)
