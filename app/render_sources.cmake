# Render-side commands (owned by the render driver): `snell render` and its statistics.
# RegisterCompareCommands comes from app/compare_command.cpp (compare_sources.cmake); until that
# file exists, an empty placeholder keeps the binary linking.
target_sources(snell_app PRIVATE render_command.cpp render_stats.cpp)
if(NOT EXISTS ${CMAKE_CURRENT_LIST_DIR}/compare_command.cpp)
    target_sources(snell_app PRIVATE compare_stub.cpp)
endif()
target_link_libraries(snell_app PUBLIC snell_render)
