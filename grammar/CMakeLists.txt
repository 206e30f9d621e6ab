# The grammar stage: re2c lexer + recursive-descent parser -> tokens and AST. The generated
# lexer lives only in the build tree and compiles in its own object library with relaxed
# warnings.
set(SNELL_GRAMMAR_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${SNELL_GRAMMAR_GENERATED})

add_custom_command(
    OUTPUT ${SNELL_GRAMMAR_GENERATED}/pov_lexer.cpp
    COMMAND ${RE2C_EXECUTABLE} -W --no-generation-date --no-version
            -o ${SNELL_GRAMMAR_GENERATED}/pov_lexer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lexer.re
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lexer.re
    COMMENT "re2c: generating the scene lexer"
    VERBATIM)

add_library(snell_grammar_generated OBJECT
    ${SNELL_GRAMMAR_GENERATED}/pov_lexer.cpp
)
target_include_directories(snell_grammar_generated PRIVATE ${PROJECT_SOURCE_DIR}
    ${SNELL_GRAMMAR_GENERATED})
target_link_libraries(snell_grammar_generated PRIVATE snell_generated_options)
set_target_properties(snell_grammar_generated PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(snell_grammar STATIC
    keywords.cpp
    token.cpp
    parser.cpp
    parse_structure.cpp
    ast_printer.cpp
    $<TARGET_OBJECTS:snell_grammar_generated>
)
add_dependencies(snell_grammar snell_grammar_generated)
target_include_directories(snell_grammar PUBLIC ${PROJECT_SOURCE_DIR}
    PRIVATE ${SNELL_GRAMMAR_GENERATED})
target_link_libraries(snell_grammar PUBLIC snell_support PRIVATE snell_options)
