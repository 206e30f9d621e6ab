add_library(snell_scene STATIC
    scene.cpp
    transform.cpp
    scene_printer.cpp
)
target_include_directories(snell_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_scene PUBLIC snell_support glm::glm PRIVATE snell_options)
