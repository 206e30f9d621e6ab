# `snell compare` and `snell export-pov` from the command line, on the paths the parity suite
# does not take: a scene with a snell extension (POV-Ray gets the export, with a warning),
# --declare (POV-Ray gets a #declare wrapper), usage errors, a missing POV-Ray.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

function(expect_exit code)
    execute_process(COMMAND "${SNELL}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
        ERROR_VARIABLE err)
    if(NOT rc EQUAL code)
        message(FATAL_ERROR "snell ${ARGN}: exit ${rc}, expected ${code}\n${out}\n${err}")
    endif()
    set(out "${out}" PARENT_SCOPE)
    set(err "${err}" PARENT_SCOPE)
endfunction()

function(expect_match text regex what)
    if(NOT text MATCHES "${regex}")
        message(FATAL_ERROR "${what}: no match for '${regex}' in:\n${text}")
    endif()
endfunction()

# ray_offset is an extension only when Offset >= 0 is declared.
expect_exit(0 compare "${ACNE}" --declare Offset=0 -w 48 -h 36 --aa off --threads 1
    --povray "${POVRAY}" -o "${OUT}/acne_offset" --json)
expect_match("${out}" "\"exported\": true" "extension scene")
expect_match("${out}" "\"export_warnings\": \\[\"global_settings ray_offset" "export warning")
expect_match("${err}" "snell: warning: global_settings ray_offset" "warning on stderr")
if(NOT EXISTS "${OUT}/acne_offset/scene.pov" OR NOT EXISTS "${OUT}/acne_offset/side_by_side.png")
    message(FATAL_ERROR "compare did not keep the export and the pictures in ${OUT}/acne_offset")
endif()

# Without extensions POV-Ray reads the original, through a #declare wrapper for --declare.
expect_exit(0 compare "${ACNE}" --declare Scale=1.0000001 -w 48 -h 36 --aa off --threads 1
    --povray "${POVRAY}" -o "${OUT}/acne_declare" --json)
expect_match("${out}" "\"exported\": false" "plain scene")
expect_match("${out}" "declares\\.pov" "declare wrapper")
file(READ "${OUT}/acne_declare/declares.pov" wrapper)
expect_match("${wrapper}" "#declare Scale = 1.0000001;" "wrapper keeps every digit")
string(REGEX MATCH "\"within2\": ([^,\n]+)" found "${out}")
if(CMAKE_MATCH_1 LESS 0.99)
    message(FATAL_ERROR "acne.scene through the wrapper: within2 ${CMAKE_MATCH_1}\n${out}")
endif()

# export-pov to stdout and to a file give the same text; the extension warns on stderr.
expect_exit(0 export-pov "${ACNE}" --declare Offset=0)
set(stdout_text "${out}")
expect_match("${err}" "snell: warning: global_settings ray_offset" "export-pov warning")
expect_exit(0 export-pov "${ACNE}" --declare Offset=0 -o "${OUT}/acne.pov")
file(READ "${OUT}/acne.pov" file_text)
if(NOT stdout_text STREQUAL file_text)
    message(FATAL_ERROR "export-pov: stdout and -o differ")
endif()
expect_match("${file_text}" "^// POV-Ray 3.7 scene exported by snell" "export header")
expect_exit(1 export-pov "${OUT}/no_such_scene.pov")

# Usage errors exit 2; a missing POV-Ray is a failed render (1) with a hint.
expect_exit(2 compare "${ACNE}" --aa sometimes -o "${OUT}/bad")
expect_exit(2 compare "${ACNE}" --mask 1,2,3 -o "${OUT}/bad")
expect_exit(1 compare "${ACNE}" --povray "${OUT}/no_povray_here" -o "${OUT}/bad")
expect_match("${err}" "POV-Ray not found" "missing povray")
message(STATUS "compare/export-pov command line: ok")
