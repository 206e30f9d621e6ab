# render_tests: the ray-tracing core's tests (core_*) and the render driver's (driver_*).
add_executable(render_tests
    core_bvh_test.cpp
    core_csg_test.cpp
    core_differential_paths_test.cpp
    core_differentials_test.cpp
    core_features_test.cpp
    core_integrator_test.cpp
    core_memory_test.cpp
    core_shapes_test.cpp
    core_texture_test.cpp
    core_torus_test.cpp
    # render driver
    driver_aa_test.cpp
    driver_aov_test.cpp
    driver_cancel_test.cpp
    driver_determinism_test.cpp
    driver_image_io_test.cpp
    driver_povray_aa_test.cpp
    driver_stratified_test.cpp
)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render_tests PRIVATE snell_render snell_options OpenImageIO::OpenImageIO
    GTest::gtest_main)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)

# The exact oracle for the triangle test (CGAL's exact kernel: one heavy translation unit,
# so an executable of its own that the rest of render_tests does not wait for).
find_package(CGAL REQUIRED)
add_executable(render_oracle_tests core_mesh_oracle_test.cpp)
target_include_directories(render_oracle_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(render_oracle_tests PRIVATE snell_render snell_options CGAL::CGAL
    GTest::gtest_main)
gtest_discover_tests(render_oracle_tests DISCOVERY_TIMEOUT 60)

# Texture-filtering tests (issue 4), a separate executable owned by that module; included once
# every source it lists exists (the module is written concurrently).
set(_texture_tests ${CMAKE_CURRENT_SOURCE_DIR}/texture_tests.cmake)
if(EXISTS ${_texture_tests} AND TARGET snell_texture)
    file(STRINGS ${_texture_tests} _lines REGEX "_test\\.cpp")
    set(_complete TRUE)
    foreach(_line IN LISTS _lines)
        string(REGEX MATCH "[A-Za-z0-9_]+_test\\.cpp" _file "${_line}")
        if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_file})
            set(_complete FALSE)
        endif()
    endforeach()
    if(_complete)
        include(${_texture_tests})
    endif()
endif()
