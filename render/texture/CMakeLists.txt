# The texture-filtering module (issue 4): analytic checker filtering, POV-Ray image_map
# projections, image maps through OpenImageIO's TextureSystem. OpenImageIO stays out of the
# public headers and out of the snell binary: its side of the image textures is a module,
# loaded with dlopen only when a scene has an image_map (Debian's libOpenImageIO costs every
# run ~0.2 s and ~120 MB otherwise). Paths are relative to this file, so it works both as a
# subdirectory and include()d.
add_library(snell_texture STATIC
    ${CMAKE_CURRENT_LIST_DIR}/checker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_mapping.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_texture.cpp
    ${CMAKE_CURRENT_LIST_DIR}/normal.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pattern.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_context.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_evaluator.cpp
)
target_include_directories(snell_texture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_texture
    PUBLIC snell_scene snell_support glm::glm
    PRIVATE snell_function ${CMAKE_DL_LIBS} snell_options)

# The module sits next to the snell binary; the build-tree path is compiled in for tests.
add_library(snell_texture_oiio MODULE ${CMAKE_CURRENT_LIST_DIR}/image_texture_oiio.cpp)
target_include_directories(snell_texture_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_texture_oiio PRIVATE OpenImageIO::OpenImageIO glm::glm snell_options)
set_target_properties(snell_texture_oiio PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    CXX_VISIBILITY_PRESET hidden)
add_dependencies(snell_texture snell_texture_oiio)
target_compile_definitions(snell_texture PRIVATE
    SNELL_TEXTURE_MODULE_PATH="$<TARGET_FILE:snell_texture_oiio>")
