add_executable(grammar_tests
    grammar_test_util.cpp
    lexer_test.cpp
    parser_test.cpp
    directive_test.cpp
    error_test.cpp
    limits_test.cpp
    printer_test.cpp
    corpus_test.cpp
)
target_link_libraries(grammar_tests PRIVATE snell_grammar snell_options GTest::gtest_main)
target_compile_definitions(grammar_tests PRIVATE SNELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(grammar_tests)
