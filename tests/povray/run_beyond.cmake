# A beyond-POV-Ray test: snell's default against POV-Ray at a setting where POV-Ray is right
# (>= MIN_PSNR), and POV-Ray's own default against the same snell picture, reported and
# required to be worse (below MAX_DEFAULT_PSNR: the failure snell does not have).
# cmake -DSNELL=... -DSCENE=... -DOUT=... -DPOVRAY=... -DRIGHT=NAME=VALUE -DMIN_PSNR=...
#       -DMAX_DEFAULT_PSNR=... -P run_beyond.cmake
cmake_minimum_required(VERSION 3.25)
function(compare out result)
    execute_process(
        COMMAND "${SNELL}" compare "${SCENE}" -w 160 -h 120 --aa off --threads 2
            --povray "${POVRAY}" -o "${out}" --json ${ARGN}
        RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "snell compare failed (exit ${rc}):\n${err}\n${json}")
    endif()
    string(REGEX MATCH "\"psnr\": ([^,\n]+)" found "${json}")
    if(NOT found)
        message(FATAL_ERROR "unexpected output of snell compare:\n${json}")
    endif()
    set(${result} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
file(REMOVE_RECURSE "${OUT}")
compare("${OUT}/reference" right --declare "${RIGHT}")
compare("${OUT}/default" default)
set(summary "snell default vs POV-Ray at ${RIGHT}: ${right} dB (min ${MIN_PSNR}); \
snell default vs POV-Ray default: ${default} dB (POV-Ray's default must be below ${MAX_DEFAULT_PSNR})")
if(right LESS MIN_PSNR OR NOT default LESS MAX_DEFAULT_PSNR)
    message(FATAL_ERROR "${summary}\nimages: ${OUT}/reference, ${OUT}/default")
endif()
message(STATUS "${summary}")
