# Tests of the texture-filtering module (render/texture/). Included from the render tests'
# CMakeLists; paths are relative to this file so any including directory works.
add_executable(texture_tests
    ${CMAKE_CURRENT_LIST_DIR}/texture_checker_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_mapping_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_image_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_evaluator_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_pattern_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_normal_test.cpp
)
target_link_libraries(texture_tests PRIVATE snell_texture snell_options OpenImageIO::OpenImageIO
    GTest::gtest_main)
gtest_discover_tests(texture_tests DISCOVERY_TIMEOUT 60)
