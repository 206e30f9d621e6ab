# `snell render` end to end (the built binary on tiny scenes) and the statistics formats.
add_executable(app_tests
    animation_test.cpp
    render_stats_test.cpp
    cli_animation_test.cpp
    cli_merge_test.cpp
    cli_render_test.cpp
)
target_link_libraries(app_tests PRIVATE snell_app snell_options GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE
    SNELL_BINARY="$<TARGET_FILE:snell>"
    SNELL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(app_tests snell)
gtest_discover_tests(app_tests PROPERTIES TIMEOUT 120)

# `snell converge` end to end (a --quick run) and its SVG plotter.
add_executable(converge_test converge_test.cpp)
target_link_libraries(converge_test PRIVATE snell_app snell_options GTest::gtest_main)
target_compile_definitions(converge_test PRIVATE
    SNELL_BINARY="$<TARGET_FILE:snell>"
    SNELL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(converge_test snell)
gtest_discover_tests(converge_test PROPERTIES TIMEOUT 120)

# `snell farm slurm` on a one-node Slurm the script starts on localhost (root, as on CI): a
# 12-frame, 4-tile animation through sbatch, merged byte-identical to a local render, with a
# task killed and requeued.
add_test(NAME farm.slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_farm_test.sh $<TARGET_FILE:snell>
        ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(farm.slurm PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
