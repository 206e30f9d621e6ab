# One test executable per stage plus golden and comparison suites; each folder owns its list.
include(GoogleTest)
foreach(dir support function grammar interp scene render lang examples povray includes fuzz app teach)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
        add_subdirectory(${dir})
    endif()
endforeach()
