# CTest: install the built project into a temporary prefix, then configure, build and run a
# downstream project that does find_package(sailcone) and links sailcone::sailcone.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P package_test.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
foreach(f include/sailcone/sailcone.hpp bin/sailcone share/sailcone/plots/style.gp)
  if(NOT EXISTS "${WORK_DIR}/prefix/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB pc "${WORK_DIR}/prefix/lib*/pkgconfig/sailcone.pc" "${WORK_DIR}/prefix/lib/*/pkgconfig/sailcone.pc")
if(NOT pc)
  message(FATAL_ERROR "sailcone.pc not installed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/package/downstream" -B "${WORK_DIR}/build"
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "downstream configure failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "downstream build failed:\n${out}\n${err}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/downstream" RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(rc)
  message(FATAL_ERROR "downstream run failed: ${rc}")
endif()
message(STATUS "${out}")
# Sec. VI: at -1.036 six equilibria; III.A.2+ at beta = 0.524 (the target of Fig. 7), unstable,
# and III.A.1- at beta = 2.06044, the only stable one.
foreach(expected "method closed_form, 6 equilibria" "III.A.2 +1 beta 0.524000 phi 3.141593 unstable"
                 "III.A.1 -1 beta 2.060")
  string(FIND "${out}" "${expected}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "downstream output lacks '${expected}':\n${out}")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
