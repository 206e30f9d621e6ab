# Render-side commands (owned by the render driver): `snell render` and its statistics.
# RegisterCompareCommands comes from app/compare_command.cpp (compare_sources.cmake).
target_sources(snell_app PRIVATE aov_output.cpp merge_command.cpp piece_file.cpp render_command.cpp
    render_stats.cpp)
target_link_libraries(snell_app PUBLIC snell_render)
# Teaching instruments (issue 12): trace-pixel's ray trees, captions and legends in pictures.
find_package(nlohmann_json 3 REQUIRED)
find_package(Freetype REQUIRED)
target_sources(snell_app PRIVATE image_text.cpp ray_tree_output.cpp trace_pixel_command.cpp)
target_link_libraries(snell_app PRIVATE nlohmann_json::nlohmann_json Freetype::Freetype)
