# The ray-tracing core (shapes, CSG, BVH, Whitted integrator) behind render::Tracer; the render
# driver adds its film/sampler/output sources to this library below.
add_library(snell_render STATIC
    affine.cpp
    atmosphere.cpp
    aov.cpp
    bvh.cpp
    camera.cpp
    clip.cpp
    csg.cpp
    differentials.cpp
    geometry_query.cpp
    height_map.cpp
    integrator.cpp
    light.cpp
    material.cpp
    polynomial.cpp
    ray_tree.cpp
    scene_build.cpp
    shading.cpp
    shape.cpp
    tracer.cpp
    shapes/box.cpp
    shapes/cone.cpp
    shapes/cylinder.cpp
    shapes/disc.cpp
    shapes/bicubic_patch.cpp
    shapes/font.cpp
    shapes/height_field.cpp
    shapes/lathe.cpp
    shapes/mesh.cpp
    shapes/plane.cpp
    shapes/prism.cpp
    shapes/sphere.cpp
    shapes/sphere_sweep.cpp
    shapes/torus.cpp
    shapes/isosurface.cpp
    shapes/poly.cpp
    shapes/blob.cpp
)
target_include_directories(snell_render PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Freetype REQUIRED)  # text { ttf } (Debian libfreetype-dev)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)  # height_field PNGs (Debian libspng-dev)
target_link_libraries(snell_render
    PUBLIC snell_scene snell_function snell_support snell_texture glm::glm Threads::Threads
    PRIVATE snell_options Freetype::Freetype PkgConfig::SPNG)

# The render driver's sources (film, sampler, image output) are listed by their owner.
include(${CMAKE_CURRENT_SOURCE_DIR}/render_driver.cmake OPTIONAL)
# Texture filtering (issue 4), a library of its own.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/texture/CMakeLists.txt)
    add_subdirectory(texture)
endif()
