# export-pov round trip for one scene:
#  1. snell export-pov SCENE -> export.pov; snell reads export.pov back and exports it again:
#     the two exports must be identical (the exported file evaluates to the same scene data),
#     and `snell dump-scene` of both files must agree once source locations are removed.
#  2. POV-Ray renders export.pov without error; for scenes without snell extensions, POV-Ray's
#     picture of the export must match its picture of the original (this checks snell's reading
#     of the language against POV-Ray's, independent of snell's renderer).
cmake_minimum_required(VERSION 3.25)
if(NOT EXISTS "${SCENE}")
    message(FATAL_ERROR "scene file missing: ${SCENE} (listed in tests/povray/scenes.txt)")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
get_filename_component(scene_dir "${SCENE}" DIRECTORY)

function(run_snell)
    execute_process(COMMAND "${SNELL}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
        ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "snell ${ARGN} failed (exit ${rc}):\n${err}")
    endif()
    set(snell_out "${out}" PARENT_SCOPE)
    set(snell_err "${err}" PARENT_SCOPE)
endfunction()

# Drops comment lines (they name the source file and the extensions left out) so that two
# exports can be compared.
function(read_body path var)
    file(READ "${path}" text)
    string(REGEX REPLACE "\n//[^\n]*" "" text "\n${text}")
    set(${var} "${text}" PARENT_SCOPE)
endfunction()

run_snell(export-pov "${SCENE}" -o "${OUT}/export.pov")
set(export_warnings "${snell_err}")
run_snell(export-pov "${OUT}/export.pov" -L "${scene_dir}" -o "${OUT}/export2.pov")
read_body("${OUT}/export.pov" first)
read_body("${OUT}/export2.pov" second)
if(NOT first STREQUAL second)
    message(FATAL_ERROR "re-exporting the export changes it: diff ${OUT}/export.pov "
        "${OUT}/export2.pov")
endif()

file(READ "${OUT}/export.pov" export_text)
set(has_extensions FALSE)
if(export_text MATCHES "// snell extensions in the source:")
    set(has_extensions TRUE)
endif()

# With extensions the export holds POV-Ray's nearest form, so the scene data differs by design.
if(NOT has_extensions)
    run_snell(dump-scene "${SCENE}")
    set(dump_original "${snell_out}")
    run_snell(dump-scene "${OUT}/export.pov" -L "${scene_dir}")
    set(dump_export "${snell_out}")
    # Source locations (`@12:3`, `texture 22:3`, `?` where none) differ by construction.
    # The export writes a texture's placement by the object (Object::objectFromTexture) and
    # its own transform as one matrix inside the texture, so the split between the two differs
    # while their product is the same: the identical re-export above checks that product to
    # 17 digits. Everything else, numbers printed to 6 digits included, must be the same text.
    foreach(var dump_original dump_export)
        string(REGEX REPLACE "@[^ \n]+" "@" ${var} "${${var}}")
        string(REGEX REPLACE "texture [^ \n]+" "texture" ${var} "${${var}}")
        string(REGEX REPLACE "\n[ ]*(placed: )?objectFromTexture [^\n]*" "" ${var} "${${var}}")
    endforeach()
    if(NOT dump_original STREQUAL dump_export)
        file(WRITE "${OUT}/dump_original.txt" "${dump_original}")
        file(WRITE "${OUT}/dump_export.txt" "${dump_export}")
        message(FATAL_ERROR "dump-scene differs between the scene and its export: diff "
            "${OUT}/dump_original.txt ${OUT}/dump_export.txt")
    endif()
endif()

set(pov_flags +FE +W80 +H60 -D -V -GD -GR -GS -A +WT1 "+L${scene_dir}")
execute_process(COMMAND "${POVRAY}" "+I${OUT}/export.pov" "+O${OUT}/povray_export.exr"
    ${pov_flags} WORKING_DIRECTORY "${OUT}" RESULT_VARIABLE rc OUTPUT_VARIABLE log
    ERROR_VARIABLE log)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/povray_export.exr")
    message(FATAL_ERROR "POV-Ray failed on the export ${OUT}/export.pov (exit ${rc}):\n${log}")
endif()
if(has_extensions)
    message(STATUS "scene uses snell extensions; POV-Ray rendered the export\n${export_warnings}")
    return()
endif()
execute_process(COMMAND "${POVRAY}" "+I${SCENE}" "+O${OUT}/povray_original.exr" ${pov_flags}
    WORKING_DIRECTORY "${OUT}" RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "POV-Ray cannot render the original ${SCENE} (exit ${rc}), which uses "
        "no snell extension:\n${log}")
endif()
execute_process(COMMAND "${SNELL}" image-diff "${OUT}/povray_export.exr"
    "${OUT}/povray_original.exr" -o "${OUT}/diff.png" --json
    RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "snell image-diff failed (exit ${rc}):\n${err}")
endif()
string(JSON within1 GET "${json}" within1)
string(JSON psnr GET "${json}" psnr)
set(summary "POV-Ray on export vs original: within 1/255 ${within1}, PSNR ${psnr} dB")
# The same scene through two routes; only rounding in the last bits may differ.
if(within1 LESS 0.999 OR psnr LESS 50)
    message(FATAL_ERROR "${summary}\nPOV-Ray renders the export differently from the original: "
        "${OUT}/diff.png (export ${OUT}/export.pov)")
endif()
message(STATUS "${summary}")
