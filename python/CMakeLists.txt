# The Python module `sailcone` (pybind11): a thin binding of the façade. The package lands in
# build/<preset>/python/sailcone (PYTHONPATH=build/release/python) and is installed into
# <prefix>/lib/python3.X/site-packages/sailcone.

set(SAILCONE_PYTHON_SOURCES
  src/bifurcation_bindings.cpp
  src/case_bindings.cpp
  src/control_bindings.cpp
  src/convert.cpp
  src/equilibria_bindings.cpp
  src/linear_bindings.cpp
  src/periodic_bindings.cpp
  src/report_bindings.cpp
  src/module.cpp
  src/simulation_bindings.cpp
  src/trade_bindings.cpp
  src/verify_bindings.cpp
)
# NO_EXTRAS: no link-time optimization (its serial-LTRANS warnings) and no stripping.
pybind11_add_module(sailcone_python MODULE NO_EXTRAS ${SAILCONE_PYTHON_SOURCES})
set_target_properties(sailcone_python PROPERTIES
  OUTPUT_NAME _sailcone
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/sailcone)
target_link_libraries(sailcone_python PRIVATE sailcone::sailcone fmt::fmt nlohmann_json::nlohmann_json sailcone_warnings)
# pybind11's own headers trip -Wpedantic/-Wshadow nowhere we control; they are system headers.
target_include_directories(sailcone_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
if(SAILCONE_PCH)
  # Python.h (through pybind11) has to come before any standard header.
  target_precompile_headers(sailcone_python PRIVATE <pybind11/pybind11.h> <pybind11/stl.h> ${SAILCONE_PCH_HEADERS})
endif()

# The stubs (__init__.pyi) and the PEP 561 marker travel with the code.
set(SAILCONE_PYTHON_PURE sailcone/__init__.py sailcone/__init__.pyi sailcone/py.typed sailcone/_tables.py sailcone/_results.py
    sailcone/_plot.py)
set(SAILCONE_PYTHON_COPIES)
foreach(f IN LISTS SAILCONE_PYTHON_PURE)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_CURRENT_BINARY_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND SAILCONE_PYTHON_COPIES ${CMAKE_CURRENT_BINARY_DIR}/${f})
endforeach()
# The interpreter the module is built for, so that importing it from another one says which.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/sailcone/_build.py.in ${CMAKE_CURRENT_BINARY_DIR}/sailcone/_build.py @ONLY)
add_custom_target(sailcone_python_files ALL DEPENDS ${SAILCONE_PYTHON_COPIES})
add_dependencies(sailcone_python sailcone_python_files)

set(SAILCONE_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages/sailcone
    CACHE STRING "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS sailcone_python LIBRARY DESTINATION ${SAILCONE_PYTHON_INSTALL_DIR})
install(FILES ${SAILCONE_PYTHON_PURE} ${CMAKE_CURRENT_BINARY_DIR}/sailcone/_build.py
        DESTINATION ${SAILCONE_PYTHON_INSTALL_DIR})

if(SAILCONE_BUILD_TESTS)
  # pytest on the built package; the examples run headless (Agg) into a temporary directory.
  add_test(NAME Python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 600 COST 50 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SAILCONE_CLI=$<TARGET_FILE:sailcone_cli>;SAILCONE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SAILCONE_BUILD_DIR=${PROJECT_BINARY_DIR};SAILCONE_PYTHON_INSTALL_DIR=${SAILCONE_PYTHON_INSTALL_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  # The stubs: mypy --strict on examples/python against sailcone/__init__.pyi (skipped, with
  # the reason, without mypy: Debian python3-mypy).
  add_test(NAME Python.Mypy
           COMMAND ${CMAKE_COMMAND} -E env MYPYPATH=${CMAKE_CURRENT_BINARY_DIR}
                   sh -c "${Python_EXECUTABLE} -c 'import mypy' 2>/dev/null || { echo 'SKIPPED: mypy (python3-mypy) is not installed'; exit 77; }; exec ${Python_EXECUTABLE} -m mypy --config-file ${CMAKE_CURRENT_SOURCE_DIR}/mypy.ini --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/mypy_cache ${PROJECT_SOURCE_DIR}/examples/python/fig4_and_min_gain.py ${PROJECT_SOURCE_DIR}/examples/python/simulation_pointing.py ${PROJECT_SOURCE_DIR}/examples/python/trade_map.py")
  set_tests_properties(Python.Mypy PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  # The notebooks of examples/notebooks/, run headless by nbclient in the python3 kernel; any
  # error fails the test (skipped, with the reason, without nbclient or ipykernel).
  add_test(NAME Python.Notebooks
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_notebooks.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.Notebooks PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 COST 9 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;PYDEVD_DISABLE_FILE_VALIDATION=1")
endif()
