add_library(snell_support STATIC
    source.cpp
    diagnostics.cpp
    spelling.cpp
)
target_include_directories(snell_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_support PRIVATE snell_options)
