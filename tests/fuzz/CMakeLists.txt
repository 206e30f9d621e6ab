# The language fuzz target. With SNELL_FUZZ (clang), a real libFuzzer binary; otherwise a
# deterministic smoke runner of the same harness, registered as a test.
set(SNELL_FUZZ_HARNESS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_lang.cpp)
# Libraries whose code the fuzzer should see coverage of.
set(SNELL_FUZZ_LIBRARIES snell_support snell_grammar snell_scene snell_interpreter)

if(SNELL_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "SNELL_FUZZ needs clang (use the fuzz preset)")
    endif()
    foreach(lib ${SNELL_FUZZ_LIBRARIES} snell_grammar_generated)
        target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
    add_executable(fuzz_lang ${SNELL_FUZZ_HARNESS})
    target_compile_options(fuzz_lang PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(fuzz_lang PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_lang PRIVATE ${SNELL_FUZZ_LIBRARIES} snell_options)
    target_compile_definitions(fuzz_lang PRIVATE SNELL_FUZZ_STDLIB_DIR="${SNELL_STDLIB_DIR}")
else()
    add_executable(fuzz_lang_smoke ${SNELL_FUZZ_HARNESS} standalone_main.cpp)
    target_compile_definitions(fuzz_lang_smoke PRIVATE
        SNELL_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus"
        SNELL_FUZZ_STDLIB_DIR="${SNELL_STDLIB_DIR}")
    target_link_libraries(fuzz_lang_smoke PRIVATE ${SNELL_FUZZ_LIBRARIES} snell_options)
    # 6000 mutated inputs keep the test near 15 s in the ASan debug build; run the binary by hand
    # with a larger count (or the real fuzzer, `make fuzz`) for more.
    add_test(NAME fuzz_smoke COMMAND fuzz_lang_smoke ${CMAKE_CURRENT_SOURCE_DIR}/corpus 6000)
endif()
