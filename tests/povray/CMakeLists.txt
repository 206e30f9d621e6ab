# POV-Ray 3.7 parity suite and the tests of export-pov / the image metrics.
#
# - povray_tools_tests (googletest): image metrics, the POV-Ray writer, and POV-Ray itself
#   rendering exported cameras and matrices where the scene data says they are.
# - povray.parity.NAME: `snell compare` of scenes/NAME.pov against POV-Ray at 160x120, AA off,
#   asserting the share of pixels within 2/255 and the PSNR (scenes.txt lists the scenes and any
#   documented per-scene expectation).
# - povray.export.NAME: export-pov round trip of the same scene (snell re-reads the export and
#   evaluates to the same scene; POV-Ray renders the export like the original).
#
# Tests that need POV-Ray fail, not skip, when it is missing: scripts/install-deps installs it.

find_program(SNELL_POVRAY_EXECUTABLE povray)
if(NOT SNELL_POVRAY_EXECUTABLE)
    message(WARNING "povray not found: the POV-Ray parity tests will fail (run scripts/install-deps)")
    set(SNELL_POVRAY_EXECUTABLE povray)
endif()

# POV-Ray reads and may write ~/.povray; a HOME of our own keeps tests independent of the
# user's configuration and works on clean CI machines. The "cannot open the user
# configuration file" message POV-Ray prints there is harmless (system settings apply).
set(SNELL_POVRAY_TEST_HOME ${CMAKE_CURRENT_BINARY_DIR}/home)
file(MAKE_DIRECTORY ${SNELL_POVRAY_TEST_HOME})
set(SNELL_POVRAY_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

add_executable(povray_tools_tests
    export_test.cpp
    image_metrics_test.cpp
    povray_runner.cpp
)
target_compile_definitions(povray_tools_tests PRIVATE
    SNELL_TEST_POVRAY="${SNELL_POVRAY_EXECUTABLE}"
    SNELL_TEST_OUTPUT_DIR="${SNELL_POVRAY_OUT}")
target_link_libraries(povray_tools_tests PRIVATE snell_pov_export snell_image_metrics
    GTest::gtest_main snell_options)
gtest_discover_tests(povray_tools_tests
    PROPERTIES ENVIRONMENT "HOME=${SNELL_POVRAY_TEST_HOME}" TIMEOUT 300)

# ---------------------------------------------------------------------------- scene suite
# scenes.txt: one scene per line, `NAME [within2=F] [psnr=DB] [mask=X0,Y0,X1,Y1]... | reason`.
# Anything but the defaults needs a reason after '|'; configure stops without one.
set(SNELL_PARITY_WITHIN2 0.99)
set(SNELL_PARITY_PSNR 40)
set(SNELL_PARITY_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/scenes)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/scenes.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/scenes.txt manifest_lines)
set(manifest_names "")
foreach(line IN LISTS manifest_lines)
    string(REGEX REPLACE "#.*$" "" line "${line}")
    string(STRIP "${line}" line)
    if(line STREQUAL "")
        continue()
    endif()
    set(reason "")
    string(FIND "${line}" "|" bar)
    if(bar GREATER -1)
        math(EXPR after "${bar} + 1")
        string(SUBSTRING "${line}" ${after} -1 reason)
        string(SUBSTRING "${line}" 0 ${bar} line)
        string(STRIP "${reason}" reason)
    endif()
    separate_arguments(fields UNIX_COMMAND "${line}")
    list(POP_FRONT fields name)
    set(within2 ${SNELL_PARITY_WITHIN2})
    set(psnr ${SNELL_PARITY_PSNR})
    set(masks "")
    foreach(field IN LISTS fields)
        if(field MATCHES "^within2=([0-9.]+)$")
            set(within2 ${CMAKE_MATCH_1})
        elseif(field MATCHES "^psnr=([0-9.]+)$")
            set(psnr ${CMAKE_MATCH_1})
        elseif(field MATCHES "^mask=([0-9]+,[0-9]+,[0-9]+,[0-9]+)$")
            list(APPEND masks ${CMAKE_MATCH_1})
        else()
            message(FATAL_ERROR "scenes.txt: ${name}: unknown field '${field}'")
        endif()
    endforeach()
    if((NOT within2 EQUAL SNELL_PARITY_WITHIN2 OR NOT psnr EQUAL SNELL_PARITY_PSNR OR masks)
       AND reason STREQUAL "")
        message(FATAL_ERROR "scenes.txt: ${name}: a per-scene expectation needs a reason after '|'")
    endif()
    list(APPEND manifest_names ${name})
    string(REPLACE ";" ":" mask_arg "${masks}")
    add_test(NAME povray.parity.${name}
        COMMAND ${CMAKE_COMMAND}
            -DSNELL=$<TARGET_FILE:snell>
            -DSCENE=${SNELL_PARITY_SCENES}/${name}.pov
            -DOUT=${SNELL_POVRAY_OUT}/parity/${name}
            -DPOVRAY=${SNELL_POVRAY_EXECUTABLE}
            -DMIN_WITHIN2=${within2}
            -DMIN_PSNR=${psnr}
            -DMASKS=${mask_arg}
            "-DREASON=${reason}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_parity.cmake)
    add_test(NAME povray.export.${name}
        COMMAND ${CMAKE_COMMAND}
            -DSNELL=$<TARGET_FILE:snell>
            -DSCENE=${SNELL_PARITY_SCENES}/${name}.pov
            -DOUT=${SNELL_POVRAY_OUT}/export/${name}
            -DPOVRAY=${SNELL_POVRAY_EXECUTABLE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_export_roundtrip.cmake)
    set_tests_properties(povray.parity.${name} povray.export.${name} PROPERTIES
        ENVIRONMENT "HOME=${SNELL_POVRAY_TEST_HOME}" TIMEOUT 300 LABELS povray)
endforeach()

# Every scene in scenes/ must be in the manifest (checked when the tests run, so a scene added
# without an entry fails loudly instead of being silently left out).
add_test(NAME povray.manifest_complete
    COMMAND ${CMAKE_COMMAND} -DSCENES=${SNELL_PARITY_SCENES} "-DNAMES=${manifest_names}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_manifest.cmake)

# Beyond POV-Ray: a thin steep isosurface shell that POV-Ray's default max_gradient misses.
add_test(NAME povray.beyond.iso_thin_shell
    COMMAND ${CMAKE_COMMAND} -DSNELL=$<TARGET_FILE:snell>
        -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/beyond/iso_thin_shell.pov
        -DOUT=${SNELL_POVRAY_OUT}/beyond/iso_thin_shell -DPOVRAY=${SNELL_POVRAY_EXECUTABLE}
        -DRIGHT=MaxGradient=40 -DMIN_PSNR=43 -DMAX_DEFAULT_PSNR=30
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_beyond.cmake)
set_tests_properties(povray.beyond.iso_thin_shell PROPERTIES
    ENVIRONMENT "HOME=${SNELL_POVRAY_TEST_HOME}" TIMEOUT 300 LABELS povray)

# Animations of the corpus through their own .ini (POV-Ray's animation loop, frame numbers,
# clocks): frames 2-4 at 80x60, AA off; they reach 43.6-45.8 dB (ambient), 48-52 (l_o).
set(animation_scenes ambient l_o)
set(animation_floors 34 38)
foreach(anim IN ZIP_LISTS animation_scenes animation_floors)
    add_test(NAME povray.animation.${anim_0}
        COMMAND ${CMAKE_COMMAND} -DSNELL=$<TARGET_FILE:snell> -DPOVRAY=${SNELL_POVRAY_EXECUTABLE}
            -DINI=/usr/share/povray-3.7/scenes/animations/${anim_0}/${anim_0}.ini
            -DOUT=${SNELL_POVRAY_OUT}/animation/${anim_0} -DFIRST=2 -DLAST=4
            -DMIN_PSNR=${anim_1} -DMIN_MARGIN=10 -DINCLUDE=/usr/share/povray-3.7/include
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_animation.cmake)
    set_tests_properties(povray.animation.${anim_0} PROPERTIES
        ENVIRONMENT "HOME=${SNELL_POVRAY_TEST_HOME}" TIMEOUT 300 LABELS povray)
endforeach()

# The command-line paths of compare/export-pov that the scene suite does not take, and the
# export round trip of an example that uses an extension (fresnel schlick).
add_test(NAME povray.compare_cli
    COMMAND ${CMAKE_COMMAND} -DSNELL=$<TARGET_FILE:snell>
        -DACNE=${PROJECT_SOURCE_DIR}/examples/acne.scene
        -DOUT=${SNELL_POVRAY_OUT}/compare_cli -DPOVRAY=${SNELL_POVRAY_EXECUTABLE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compare_cli.cmake)
add_test(NAME povray.export.example_fresnel_schlick
    COMMAND ${CMAKE_COMMAND} -DSNELL=$<TARGET_FILE:snell>
        -DSCENE=${PROJECT_SOURCE_DIR}/examples/fresnel.scene
        -DOUT=${SNELL_POVRAY_OUT}/export/example_fresnel_schlick
        -DPOVRAY=${SNELL_POVRAY_EXECUTABLE}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_export_roundtrip.cmake)
set_tests_properties(povray.compare_cli povray.export.example_fresnel_schlick PROPERTIES
    ENVIRONMENT "HOME=${SNELL_POVRAY_TEST_HOME}" TIMEOUT 300 LABELS povray)
