# The texture-filtering module (issue 4): analytic checker filtering, POV-Ray image_map
# projections, image maps through OpenImageIO's TextureSystem. OpenImageIO stays private:
# none of the public headers include it. Paths are relative to this file, so it works both
# as a subdirectory and include()d.
add_library(snell_texture STATIC
    ${CMAKE_CURRENT_LIST_DIR}/checker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_mapping.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_texture.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_context.cpp
    ${CMAKE_CURRENT_LIST_DIR}/texture_evaluator.cpp
)
target_include_directories(snell_texture PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_texture
    PUBLIC snell_scene snell_support glm::glm
    PRIVATE OpenImageIO::OpenImageIO snell_options)
