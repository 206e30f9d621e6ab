# An animation of the corpus run through its own .ini by POV-Ray and by snell (POV-Ray style
# command line, the same switches), frame by frame: each snell frame must match POV-Ray's
# frame of the same number (>= MIN_PSNR) and be at least MIN_MARGIN dB closer to it than to
# POV-Ray's next frame, so a clock off by one frame fails.
# cmake -DSNELL=... -DPOVRAY=... -DINI=/abs/scene.ini -DOUT=... -DFIRST=2 -DLAST=4
#       -DMIN_PSNR=... -DMIN_MARGIN=... -DINCLUDE=/usr/share/povray-3.7/include -P run_animation.cmake
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
get_filename_component(scene_dir "${INI}" DIRECTORY)
math(EXPR after "${LAST} + 1")
# Input_File_Name is relative to the current folder, as for POV-Ray: run both in the scene's.
# POV-Ray renders one frame more (the one after LAST) for the off-by-one check.
set(switches +W80 +H60 -A -D +FN)
execute_process(COMMAND "${POVRAY}" "${INI}" ${switches} +SF${FIRST} +EF${after}
        +O${OUT}/pov.png +L${INCLUDE}
    WORKING_DIRECTORY "${scene_dir}" RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "povray failed (exit ${rc}):\n${log}")
endif()
execute_process(COMMAND "${SNELL}" "${INI}" ${switches} +SF${FIRST} +EF${LAST} +O${OUT}/snell.png
        --texture-filter none --no-progress -q -L ${INCLUDE}
    WORKING_DIRECTORY "${scene_dir}" RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "snell failed (exit ${rc}):\n${log}")
endif()
function(psnr test reference result)
    execute_process(COMMAND "${SNELL}" image-diff "${test}" "${reference}" --json
        RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
    string(REGEX MATCH "\"psnr\": ([^,\n]+)" found "${json}")
    if(NOT rc EQUAL 0 OR NOT found)
        message(FATAL_ERROR "image-diff ${test} ${reference} failed (exit ${rc}):\n${err}${json}")
    endif()
    set(${result} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
# Frame numbers are padded to the digits of the final frame, the same in both.
file(GLOB frames RELATIVE "${OUT}" "${OUT}/snell*.png")
list(LENGTH frames count)
math(EXPR expected "${LAST} - ${FIRST} + 1")
if(NOT count EQUAL expected)
    message(FATAL_ERROR "snell wrote ${count} frames (${frames}), expected ${expected}")
endif()
set(failed "")
foreach(f IN LISTS frames)
    string(REGEX REPLACE "^snell([0-9]+)\\.png$" "\\1" number "${f}")
    string(LENGTH "${number}" digits)
    math(EXPR next "${number} + 1")
    string(LENGTH "${next}" nd)
    while(nd LESS digits)
        set(next "0${next}")
        string(LENGTH "${next}" nd)
    endwhile()
    if(NOT EXISTS "${OUT}/pov${number}.png")
        message(FATAL_ERROR "POV-Ray wrote no pov${number}.png: the frame names differ")
    endif()
    psnr("${OUT}/${f}" "${OUT}/pov${number}.png" same)
    psnr("${OUT}/${f}" "${OUT}/pov${next}.png" other)
    message(STATUS "frame ${number}: ${same} dB against POV-Ray's frame ${number}, "
                   "${other} dB against its frame ${next}")
    if(same LESS MIN_PSNR)
        string(APPEND failed "frame ${number}: ${same} dB < ${MIN_PSNR}\n")
    endif()
    # The margin in whole dB (CMake's math is integer).
    if(NOT other STREQUAL "inf")
        string(REGEX REPLACE "\\..*$" "" same_int "${same}")
        string(REGEX REPLACE "\\..*$" "" other_int "${other}")
        if(same STREQUAL "inf")
            set(same_int 1000)
        endif()
        math(EXPR gap "${same_int} - ${other_int}")
        if(gap LESS MIN_MARGIN)
            string(APPEND failed "frame ${number}: only ${gap} dB closer to its own frame than "
                                 "to frame ${next}\n")
        endif()
    endif()
endforeach()
if(failed)
    message(FATAL_ERROR "${failed}images in ${OUT}")
endif()
