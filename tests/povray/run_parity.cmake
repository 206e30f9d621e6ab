# One POV-Ray parity test: `snell compare` at 160x120 with anti-aliasing off, then the
# thresholds. Run by ctest as `cmake -DSNELL=... -DSCENE=... -DOUT=... -P run_parity.cmake`.
# On failure the images (snell, povray, diff, side_by_side) stay in OUT and their paths print.
cmake_minimum_required(VERSION 3.25)
if(NOT EXISTS "${SCENE}")
    message(FATAL_ERROR "scene file missing: ${SCENE} (listed in tests/povray/scenes.txt)")
endif()
set(mask_args "")
if(MASKS)
    string(REPLACE ":" ";" mask_list "${MASKS}")
    foreach(m IN LISTS mask_list)
        list(APPEND mask_args --mask ${m})
    endforeach()
endif()
file(REMOVE_RECURSE "${OUT}")
execute_process(
    COMMAND "${SNELL}" compare "${SCENE}" -w 160 -h 120 --aa off --threads 2
        --povray "${POVRAY}" -o "${OUT}" --json ${mask_args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "snell compare failed (exit ${rc}):\n${err}\n${json}")
endif()
if(err)
    message(STATUS "snell compare printed:\n${err}")
endif()
# The numbers as snell printed them (%.6g); string(JSON) would re-print them with 17 digits.
foreach(key psnr within1 within2 rmse ssim max_diff_8bit masked_pixels snell_seconds
        povray_seconds)
    string(REGEX MATCH "\"${key}\": ([^,\n]+)" found "${json}")
    if(NOT found)
        message(FATAL_ERROR "unexpected output of snell compare (no '${key}'):\n${json}")
    endif()
    set(${key} "${CMAKE_MATCH_1}")
endforeach()
set(summary "PSNR ${psnr} dB (min ${MIN_PSNR}), within 2/255 ${within2} (min ${MIN_WITHIN2}), \
within 1/255 ${within1}, max diff ${max_diff_8bit}/255, SSIM ${ssim}, masked ${masked_pixels} px; \
snell ${snell_seconds} s, povray ${povray_seconds} s")
if(REASON)
    set(summary "${summary}\nper-scene expectation: ${REASON}")
endif()
if(within2 LESS MIN_WITHIN2 OR psnr LESS MIN_PSNR)
    message(FATAL_ERROR "parity below threshold for ${SCENE}\n${summary}\n"
        "difference image: ${OUT}/diff.png\nside by side:     ${OUT}/side_by_side.png")
endif()
message(STATUS "${summary}")
