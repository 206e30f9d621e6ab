# Compiler options shared by every snell target: warnings, sanitizers.
add_library(snell_options INTERFACE)
target_compile_options(snell_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
    -Wno-unused-parameter -Wno-missing-field-initializers)
if(SNELL_WERROR)
    target_compile_options(snell_options INTERFACE -Werror)
endif()
if(SNELL_SANITIZE)
    target_compile_options(snell_options INTERFACE -fsanitize=address,undefined
        -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(snell_options INTERFACE -fsanitize=address,undefined)
endif()

# Relaxed options for generated code (bison, re2c).
add_library(snell_generated_options INTERFACE)
target_compile_options(snell_generated_options INTERFACE -w)
if(SNELL_SANITIZE)
    target_compile_options(snell_generated_options INTERFACE -fsanitize=address,undefined
        -fno-omit-frame-pointer)
endif()
