# `snell converge`: error against run time of snell's (and POV-Ray's) quality settings, with
# its SVG plotter. Needs the image metrics and the POV-Ray writer from compare_sources.cmake.
target_sources(snell_app PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/converge_command.cpp
    ${CMAKE_CURRENT_LIST_DIR}/svg_plot.cpp)
target_link_libraries(snell_app PRIVATE snell_image_metrics snell_pov_export)
