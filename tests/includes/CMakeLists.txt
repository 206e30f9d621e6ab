# Every file of POV-Ray 3.7's include folder (Debian povray-includes, installed by
# scripts/install-deps) loads by #include, after colors.inc as real scenes include them: one
# ctest case per file. A file may fail only on a named feature snell does not support yet
# ("... is not supported"), never on a directive, a declaration or the syntax.
set(SNELL_POV_INCLUDE_DIR /usr/share/povray-3.7/include CACHE PATH "POV-Ray 3.7's include folder")
set(snell_includes
    arrays.inc chars.inc colors.inc consts.inc debug.inc finish.inc functions.inc glass.inc
    glass_old.inc golds.inc ior.inc logo.inc makegrass.inc math.inc meshmaker.inc metals.inc
    rad_def.inc rand.inc screen.inc shapes.inc shapes2.inc shapes3.inc shapes_old.inc
    shapesq.inc skies.inc stage1.inc stars.inc stdcam.inc stdinc.inc stoneold.inc stones.inc
    stones1.inc stones2.inc strings.inc sunpos.inc textures.inc transforms.inc woodmaps.inc
    woods.inc)
foreach(inc IN LISTS snell_includes)
    add_test(NAME povray.include.${inc}
        COMMAND ${CMAKE_COMMAND} -DSNELL=$<TARGET_FILE:snell> -DINCLUDE=${inc}
            -DDIR=${SNELL_POV_INCLUDE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${inc}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_include.cmake)
endforeach()
