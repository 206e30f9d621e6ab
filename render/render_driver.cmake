# The render driver (film, sampling, threads, image files), part of snell_render. Included from
# render/CMakeLists.txt after snell_render is defined.
find_package(ZLIB REQUIRED)
target_sources(snell_render PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/sampler.cpp
    ${CMAKE_CURRENT_LIST_DIR}/render_driver.cpp
    ${CMAKE_CURRENT_LIST_DIR}/image_io.cpp
)

# Debian 12's OpenImageIO config lists /usr/include/opencv4 among its include directories even
# when OpenCV is not installed, and CMake refuses to generate with a missing imported include
# directory. Keep only the directories that exist.
get_target_property(_snell_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_snell_oiio_includes)
    set(_snell_oiio_kept)
    foreach(_dir IN LISTS _snell_oiio_includes)
        if(EXISTS "${_dir}")
            list(APPEND _snell_oiio_kept "${_dir}")
        endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${_snell_oiio_kept}")
endif()

# OpenImageIO lives in a module loaded on first use (EXR, TIFF, other files to read): Debian's
# library drags in ~260 shared libraries, ~0.2 s of start-up and ~120 MB of memory per run.
# PNG and PPM are written natively. The module sits next to the snell binary.
add_library(snell_oiio MODULE ${CMAKE_CURRENT_LIST_DIR}/image_io_oiio.cpp)
target_link_libraries(snell_oiio PRIVATE OpenImageIO::OpenImageIO snell_options)
set_target_properties(snell_oiio PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    CXX_VISIBILITY_PRESET hidden)
add_dependencies(snell_render snell_oiio)
target_compile_definitions(snell_render PRIVATE
    SNELL_OIIO_MODULE_PATH="$<TARGET_FILE:snell_oiio>")
target_link_libraries(snell_render PRIVATE ZLIB::ZLIB ${CMAKE_DL_LIBS} Threads::Threads)
