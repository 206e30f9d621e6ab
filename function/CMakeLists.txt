# Functions shared by the interpreter and the renderer: POV-Ray's noise (and, with the function
# VM, the rest of functions.inc). Depends only on support and GLM.
add_library(snell_function STATIC
    noise.cpp
    interval.cpp
    program.cpp
    internal.cpp
)
target_include_directories(snell_function PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_function PUBLIC snell_support glm::glm PRIVATE snell_options)
