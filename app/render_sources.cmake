# Render-side commands (owned by the render driver): `snell render` and its statistics.
# RegisterCompareCommands comes from app/compare_command.cpp (compare_sources.cmake).
target_sources(snell_app PRIVATE aov_output.cpp render_command.cpp render_stats.cpp)
target_link_libraries(snell_app PUBLIC snell_render)
