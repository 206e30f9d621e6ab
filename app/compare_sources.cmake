# `snell export-pov` and `snell compare`, plus two small libraries the tests and
# `snell converge` use: the POV-Ray writer (scene + support only) and the image metrics.
add_library(snell_pov_export STATIC ${CMAKE_CURRENT_LIST_DIR}/pov_export.cpp)
target_include_directories(snell_pov_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_pov_export PUBLIC snell_scene snell_support PRIVATE snell_options)

# render::Image and the sRGB curve of render/image_io.h (the one WriteImage encodes with).
add_library(snell_image_metrics STATIC ${CMAKE_CURRENT_LIST_DIR}/image_metrics.cpp)
target_include_directories(snell_image_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_image_metrics PUBLIC snell_render glm::glm PRIVATE snell_options)

target_sources(snell_app PRIVATE ${CMAKE_CURRENT_LIST_DIR}/compare_command.cpp)
target_link_libraries(snell_app PRIVATE snell_pov_export snell_image_metrics)
