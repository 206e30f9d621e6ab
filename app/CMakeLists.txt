# The snell binary. Command files are split by concern; the library lets tests link commands.
add_library(snell_app STATIC
    check_command.cpp
    farm_command.cpp
    help_command.cpp
    os_util.cpp
    animation.cpp
    pov_args.cpp
    scene_input.cpp
    ${SNELL_APP_EXTRA_SOURCES}
)
target_include_directories(snell_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(snell_app PRIVATE SNELL_STDLIB_DIR="${SNELL_STDLIB_DIR}"
    SNELL_VERSION="${PROJECT_VERSION}")
target_link_libraries(snell_app PUBLIC snell_interpreter snell_render snell_grammar snell_scene snell_support
    CLI11::CLI11 PRIVATE snell_options)
include(${CMAKE_CURRENT_SOURCE_DIR}/render_sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/compare_sources.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/converge_sources.cmake OPTIONAL)

add_executable(snell main.cpp)
target_link_libraries(snell PRIVATE snell_app snell_options)
set_target_properties(snell PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# `make install` (PREFIX, default /usr/local): the binary in bin/, the stdlib next to it in
# share/snell/stdlib, where the installed binary looks first (app/scene_input.cpp StdlibPath).
install(TARGETS snell RUNTIME DESTINATION bin)
# The lazily loaded OpenImageIO module (EXR, TIFF): ../lib/snell beside the binary.
install(TARGETS snell_oiio LIBRARY DESTINATION lib/snell)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/stdlib/ DESTINATION share/snell/stdlib
    FILES_MATCHING PATTERN "*.inc")
