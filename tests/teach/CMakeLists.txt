# teach_tests: the teaching instruments (issue 12): the lecture's switches, trace-pixel's ray
# trees, the AOVs. Scenes are written in the scene language and rendered by the real driver.
add_executable(teach_tests
    fresnel_switch_test.cpp
    ray_tree_test.cpp
    trace_pixel_cli_test.cpp
    newcomer_cli_test.cpp
)
target_include_directories(teach_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(teach_tests PRIVATE snell_app snell_options GTest::gtest_main)
target_compile_definitions(teach_tests PRIVATE
    SNELL_BINARY="$<TARGET_FILE:snell>"
    SNELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SNELL_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(teach_tests snell)
gtest_discover_tests(teach_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
