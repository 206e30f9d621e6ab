# The render driver (film, sampling, threads, image files), part of snell_render. Included from
# render/CMakeLists.txt after snell_render is defined.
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
target_link_libraries(snell_render PRIVATE OpenImageIO::OpenImageIO Threads::Threads)
