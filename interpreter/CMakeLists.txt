# The interpreter stage: evaluates the AST into scene::Scene.
add_library(snell_interpreter STATIC
    interpreter.cpp
    evaluator.cpp
    engine.cpp
    directives.cpp
    stream.cpp
    file_io.cpp
    arrays.cpp
    value.cpp
    symbols.cpp
    builtins.cpp
    registry.cpp
    builder.cpp
    build_transforms.cpp
    build_objects.cpp
    build_materials.cpp
    build_patterns.cpp
    build_scene.cpp
    build_atmosphere.cpp
    function_compiler.cpp
    build_implicit.cpp
    build_surfaces.cpp
)
target_include_directories(snell_interpreter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(snell_interpreter PUBLIC snell_grammar snell_scene snell_function snell_support
    PRIVATE snell_options fmt::fmt Threads::Threads)
