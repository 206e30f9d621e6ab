add_executable(interp_tests
    interp_test_util.cpp
    expression_test.cpp
    builtin_test.cpp
    arrays_test.cpp
    directive_test.cpp
    macro_test.cpp
    include_test.cpp
    budget_test.cpp
    camera_test.cpp
    object_test.cpp
    material_test.cpp
    diagnostic_test.cpp
    printer_test.cpp
)
target_compile_definitions(interp_tests PRIVATE SNELL_STDLIB_DIR="${SNELL_STDLIB_DIR}"
    SNELL_BENCH_DIR="${PROJECT_SOURCE_DIR}/bench")
target_link_libraries(interp_tests PRIVATE snell_interpreter snell_grammar snell_scene snell_support
    snell_options GTest::gtest_main)
gtest_discover_tests(interp_tests)
