cmake_minimum_required(VERSION 3.20)
# The layering test (CTest `layering`): cmake -DSRC=<repo>/src -P check_layering.cmake
#
# Dependencies point down only (DESIGN.md). Each module may include the modules listed for it,
# and itself; only perception/ includes OpenCV and only sim/ includes MuJoCo. Fails naming every
# file and include that breaks a rule.

set(allowed_core "")
set(allowed_report "core")
set(allowed_body "core")
set(allowed_perception "core;body")
set(allowed_sim "core;body")
set(allowed_learning "core;body;perception")
set(allowed_experiments "core;body;perception;sim;learning;report")
set(allowed_sweep "core;report;experiments")
set(allowed_viewer "core;body;perception;sim;experiments")
set(allowed_app "core;body;perception;sim;learning;report;experiments;sweep;viewer")
set(modules core report body perception sim learning experiments sweep viewer app)

set(violations "")
foreach(module IN LISTS modules)
  file(GLOB_RECURSE files "${SRC}/${module}/*.h" "${SRC}/${module}/*.cc")
  foreach(file IN LISTS files)
    file(STRINGS "${file}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    file(RELATIVE_PATH rel "${SRC}" "${file}")
    foreach(line IN LISTS includes)
      if(line MATCHES "[<\"](opencv2/|opencv/)" AND NOT module STREQUAL "perception")
        list(APPEND violations "${rel}: OpenCV outside perception/: ${line}")
      endif()
      if(line MATCHES "[<\"]mujoco" AND NOT module STREQUAL "sim")
        list(APPEND violations "${rel}: MuJoCo outside sim/: ${line}")
      endif()
      if(line MATCHES "#[ \t]*include[ \t]*\"([a-z_]+)/")
        set(target "${CMAKE_MATCH_1}")
        if(target IN_LIST modules AND NOT target STREQUAL module
           AND NOT target IN_LIST allowed_${module})
          list(APPEND violations "${rel}: ${module}/ may not include ${target}/: ${line}")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  list(LENGTH violations count)
  string(REPLACE ";" "\n  " text "${violations}")
  message(FATAL_ERROR "${count} include(s) break the layering:\n  ${text}")
endif()
message(STATUS "layering holds")
