cmake_minimum_required(VERSION 3.25)
project(sailcone VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Equilibria, stability and bifurcations of spinning solar sails in circular orbits")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SAILCONE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SAILCONE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SAILCONE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SAILCONE_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(SAILCONE_PYTHON "Build the Python module when Python 3 and pybind11 are found (not with the sanitizers)" ON)
option(SAILCONE_MPI "Split trade studies across MPI ranks (OpenMPI): mpirun -n K sailcone trade FILE" OFF)
# Parsing nlohmann/json, Eigen and fmt took ~4 s of each translation unit's ~10 s; a precompiled
# header per target parses them once. OFF builds each file with exactly its own includes.
option(SAILCONE_PCH "Precompile the heavy third-party headers (build time only)" ON)
# A unity build compiles the sources in batches, so each heavy template (nlohmann/json, Eigen,
# odeint) is instantiated once per batch, not once per file: it halves the build.
option(SAILCONE_UNITY "Build in unity batches (build time only)" ON)
if(SAILCONE_UNITY AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)
endif()
set(SAILCONE_PCH_HEADERS <string> <vector> <optional> <functional> <filesystem>
    <Eigen/Core> <Eigen/Geometry> <fmt/format.h> <nlohmann/json.hpp>)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS iostreams filesystem)
find_package(NLopt 2.7 REQUIRED)
find_package(Threads REQUIRED)
# OpenSSL's libcrypto (Debian libssl-dev): the manifests' SHA-256.
find_package(OpenSSL 1.1 REQUIRED COMPONENTS Crypto)
# oneTBB (Debian libtbb-dev): the one parallel loop (internal/parallel_for, trade/trade_runner).
find_package(TBB REQUIRED)
# libmatio (Debian libmatio-dev) writes linear.mat; it ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(matio REQUIRED IMPORTED_TARGET matio)
# xxHash (Debian libxxhash-dev): the config hash and the record seals; a pkg-config file too.
pkg_check_modules(xxhash REQUIRED IMPORTED_TARGET libxxhash)

add_library(sailcone_warnings INTERFACE)
target_compile_options(sailcone_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SAILCONE_SANITIZE)
  # Every UBSan check but two, whose faults the build still reports: a null dereference is
  # ASan's SEGV report, and a misaligned Eigen fixed-size type faults in its aligned SSE loads
  # (x86-64 tolerates other misaligned accesses). Instrumenting every member access of the Eigen
  # expressions for them cost 23 % of the CI's sanitizer build and 36 % of its test time.
  target_compile_options(sailcone_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize=null,alignment
                         -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(sailcone_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(SAILCONE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SAILCONE_BUILD_FUZZERS needs clang (use the fuzz preset)")
  endif()
  # Everything instrumented for coverage; the targets add the libFuzzer main.
  target_compile_options(sailcone_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer)
  target_link_options(sailcone_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Files embedded in the binary: one source of truth for the default case and the plot style.
function(sailcone_embed out_var source namespace function)
  set(EMBED_SOURCE "${source}")
  set(EMBED_NAMESPACE "${namespace}")
  set(EMBED_FUNCTION "${function}")
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/${source}" EMBED_CONTENT)
  string(MAKE_C_IDENTIFIER "${source}" id)
  set(generated "${CMAKE_CURRENT_BINARY_DIR}/embedded/${id}.cpp")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cpp.in" "${generated}" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
  set(${out_var} "${generated}" PARENT_SCOPE)
endfunction()
sailcone_embed(embedded_default analysis/paper-example.json sailcone::config embedded_default_config)
sailcone_embed(embedded_style plots/style.gp sailcone::plot embedded_plot_style)
sailcone_embed(template_case templates/case.json sailcone::config template_case_text)
sailcone_embed(template_coefficients templates/coefficients.json sailcone::config template_coefficients_text)
sailcone_embed(template_simulation templates/simulation.json sailcone::config template_simulation_text)
sailcone_embed(template_monte_carlo templates/monte-carlo.json sailcone::config template_monte_carlo_text)
sailcone_embed(template_trade templates/trade.json sailcone::config template_trade_text)
sailcone_embed(template_periodic templates/periodic.json sailcone::config template_periodic_text)
sailcone_embed(template_season templates/season.json sailcone::config template_season_text)
sailcone_embed(embedded_solar_profile data/solar_activity/predicted_monthly.csv sailcone::atmosphere embedded_predicted_solar_activity)

# The library: every analysis, reader, writer and plot. No CLI11 here.
add_library(sailcone
  src/api/bifurcation_curves.cpp
  src/api/bifurcation_sweep.cpp
  src/api/cases.cpp
  src/api/equilibrium_table.cpp
  src/api/method.cpp
  src/api/min_gain_analysis.cpp
  src/api/simulation_run.cpp
  src/api/periodic_analysis.cpp
  src/api/quasi_periodic_response.cpp
  src/api/torus_continuation.cpp
  src/api/season_analysis.cpp
  src/season/season_sweep.cpp
  src/api/bifurcation_curve.cpp
  src/api/continuation.cpp
  src/api/equilibrium_diagram.cpp
  src/api/min_damping.cpp
  src/api/spin_analysis.cpp
  src/jobs/trade_study.cpp
  src/api/verification_run.cpp
  src/api/linear_analysis.cpp
  src/jobs/design_report.cpp
  src/config/case_config.cpp
  src/config/config_fields.cpp
  src/config/equilibrium_id.cpp
  src/config/json_reader.cpp
  src/config/simulation_config.cpp
  src/config/simulation_document.cpp
  src/config/solar_activity_file.cpp
  src/config/trade_config.cpp
  src/config/uncertainty_config.cpp
  src/config/templates.cpp
  src/control/controlled_margins.cpp
  src/control/min_gain.cpp
  src/control/potential_control.cpp
  src/control/robust_gain.cpp
  src/equilibria/bifurcation.cpp
  src/equilibria/closed_form.cpp
  src/equilibria/equilibrium.cpp
  src/equilibria/stability.cpp
  src/atmosphere/atmosphere.cpp
  src/astro/orbit.cpp
  src/astro/sidereal_time.cpp
  src/model/cone_clock.cpp
  src/atmosphere/nrlmsise00.cpp
  src/atmosphere/nrlmsise00_coefficients.cpp
  src/atmosphere/solar_activity.cpp
  src/atmosphere/orbit_density.cpp
  src/astro/calendar.cpp
  src/astro/eclipse.cpp
  src/astro/orbit_precession.cpp
  src/astro/mission_orbit.cpp
  src/model/orbit_motion.cpp
  src/model/time_breaks.cpp
  src/astro/solar_ephemeris.cpp
  src/model/case.cpp
  src/model/coefficients.cpp
  src/model/derived.cpp
  src/model/design.cpp
  src/model/orbit_effect.cpp
  src/model/potential.cpp
  src/model/reduced_dynamics.cpp
  src/model/solar_force.cpp
  src/model/sun.cpp
  src/model/torques.cpp
  src/linear/margins.cpp
  src/linear/modal_table.cpp
  src/linear/root_locus.cpp
  src/linear/state_space.cpp
  src/numeric/equilibrium_branches.cpp
  src/numeric/lyapunov_coefficient.cpp
  src/numeric/neimark_sacker_coefficient.cpp
  src/numeric/period_doubling_coefficient.cpp
  src/numeric/lyapunov_exponent.cpp
  src/numeric/nlopt_optimizer.cpp
  src/numeric/regula_falsi.cpp
  src/numeric/sphere_roots.cpp
  src/numeric/stability.cpp
  src/numeric/verification.cpp
  src/periodic/branch_continuation.cpp
  src/periodic/equilibrium_chart.cpp
  src/periodic/forced_system.cpp
  src/periodic/hopf_criticality.cpp
  src/periodic/hopf_curve.cpp
  src/periodic/neimark_sacker_curve.cpp
  src/periodic/cycle_fold_curve.cpp
  src/periodic/periodic_orbit.cpp
  src/periodic/period_doubling_branch.cpp
  src/periodic/period_doubling_curve.cpp
  src/periodic/invariant_torus.cpp
  src/periodic/kink_grazing.cpp
  src/periodic/perturbation_continuation.cpp
  src/periodic/rhs_budget.cpp
  src/internal/atomic_file.cpp
  src/output/control_json.cpp
  src/internal/directory_lock.cpp
  src/output/json_output.cpp
  src/output/manifest.cpp
  src/internal/record_seal.cpp
  src/internal/sha256.cpp
  src/output/simulation_output.cpp
  src/output/text_report.cpp
  src/internal/trade_journal.cpp
  src/output/trade_output.cpp
  src/output/trade_points_csv.cpp
  src/output/html_report.cpp
  src/output/periodic_output.cpp
  src/output/quasi_periodic_output.cpp
  src/output/torus_continuation_output.cpp
  src/output/season_output.cpp
  src/output/bifurcation_table.cpp
  src/output/bifurcation_curve_output.cpp
  src/output/continuation_output.cpp
  src/output/equilibrium_diagram_output.cpp
  src/output/min_damping_output.cpp
  src/output/linear_output.cpp
  src/output/mat_file.cpp
  src/plot/bifurcation_plot.cpp
  src/plot/gnuplot.cpp
  src/plot/contours.cpp
  src/plot/monte_carlo_plot.cpp
  src/plot/sphere_plot.cpp
  src/plot/min_gain_plot.cpp
  src/plot/simulation_plot.cpp
  src/plot/trade_maps.cpp
  src/plot/periodic_plot.cpp
  src/plot/quasi_periodic_plot.cpp
  src/plot/torus_continuation_plot.cpp
  src/plot/season_plot.cpp
  src/plot/bifurcation_curve_plot.cpp
  src/plot/equilibrium_diagram_plot.cpp
  src/plot/min_damping_plot.cpp
  src/plot/linear_plot.cpp
  src/sim/attitude_dynamics.cpp
  src/sim/metrics.cpp
  src/sim/monte_carlo.cpp
  src/sim/sample_statistics.cpp
  src/sim/simulator.cpp
  src/trade/design_optimization.cpp
  src/trade/design_point.cpp
  src/trade/design_space.cpp
  src/trade/season_point.cpp
  src/trade/mpi_transport.cpp
  src/trade/torque_profile.cpp
  src/trade/trade_summary.cpp
  src/trade/trade_runner.cpp
  src/internal/hash.cpp
  src/internal/eigen_solvers.cpp
  src/internal/multilinear_forms.cpp
  src/internal/parallel_for.cpp
  src/internal/utf8.cpp
  src/version.cpp
  ${embedded_default}
  ${embedded_style}
  ${template_case}
  ${template_coefficients}
  ${template_simulation}
  ${template_monte_carlo}
  ${template_trade}
  ${template_periodic}
  ${template_season}
  ${embedded_solar_profile}
)
add_library(sailcone::sailcone ALIAS sailcone)
target_include_directories(sailcone PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(sailcone PRIVATE SAILCONE_VERSION="${PROJECT_VERSION}")
# The design report links the installed documentation.
target_compile_definitions(sailcone PRIVATE SAILCONE_DOC_DIR="${CMAKE_INSTALL_FULL_DOCDIR}")
target_link_libraries(sailcone
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json NLopt::nlopt Threads::Threads
  PRIVATE fmt::fmt Boost::iostreams Boost::filesystem PkgConfig::matio OpenSSL::Crypto TBB::tbb PkgConfig::xxhash
          $<BUILD_INTERFACE:sailcone_warnings>)
set_target_properties(sailcone PROPERTIES EXPORT_NAME sailcone)
if(SAILCONE_PCH)
  target_precompile_headers(sailcone PRIVATE ${SAILCONE_PCH_HEADERS})
endif()
if(SAILCONE_SANITIZE)
  # The right-hand sides every integration calls: under the sanitizers' -O1, Eigen's fixed-size
  # expressions in them stay out-of-line calls, and the periodic engine's tests ran 15-25 times
  # slower than in Release (against 2-4 times elsewhere). -O2 inlines them; every line is still
  # instrumented. Such files leave the unity batches and compile alone.
  set_source_files_properties(
    src/model/orbit_motion.cpp src/model/potential.cpp src/model/reduced_dynamics.cpp
    src/model/solar_force.cpp src/model/sun.cpp src/model/torques.cpp src/model/time_breaks.cpp
    src/periodic/forced_system.cpp src/sim/attitude_dynamics.cpp src/control/potential_control.cpp
    PROPERTIES COMPILE_OPTIONS -O2)
endif()

if(SAILCONE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(sailcone PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sailcone PRIVATE SAILCONE_WITH_MPI)
endif()

# The command line: flags to options, results to files; exit statuses live here only.
add_library(sailcone_command_line STATIC
  src/cli/app.cpp
  src/cli/bifurcation_command.cpp
  src/cli/equilibria_command.cpp
  src/cli/min_gain_command.cpp
  src/cli/params_command.cpp
  src/cli/parse.cpp
  src/cli/simulate_command.cpp
  src/cli/trade_command.cpp
  src/cli/periodic_command.cpp
  src/cli/periodic_set.cpp
  src/cli/season_command.cpp
  src/cli/continue_command.cpp
  src/cli/min_damping_command.cpp
  src/cli/linearize_command.cpp
  src/cli/root_locus_command.cpp
  src/cli/option_types.cpp
  src/cli/init_command.cpp
  src/cli/report_command.cpp
  src/cli/output_set.cpp
  src/cli/verify_command.cpp
)
target_link_libraries(sailcone_command_line
  PUBLIC sailcone::sailcone
  PRIVATE fmt::fmt CLI11::CLI11 sailcone_warnings)
if(SAILCONE_PCH)
  target_precompile_headers(sailcone_command_line PRIVATE ${SAILCONE_PCH_HEADERS} <CLI/CLI.hpp>)
endif()

add_executable(sailcone_cli app/main.cpp)
set_target_properties(sailcone_cli PROPERTIES OUTPUT_NAME sailcone)
target_link_libraries(sailcone_cli PRIVATE sailcone_command_line sailcone_warnings)

# The Python module (python/): Debian's interpreter and pybind11-dev. The system interpreter is
# preferred over one first on PATH (a pyenv shim, say) because the Debian packages pybind11,
# numpy and pytest are installed for it.
if(SAILCONE_PYTHON AND NOT SAILCONE_SANITIZE AND NOT SAILCONE_BUILD_FUZZERS)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    # The static core goes into a shared module.
    set_target_properties(sailcone PROPERTIES POSITION_INDEPENDENT_CODE ON)
    # PIC alone would let every call inside the library be interposed, which stops GCC from
    # inlining across functions (the closed forms ran 1.8x slower); nothing interposes them.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" OR CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      target_compile_options(sailcone PRIVATE -fno-semantic-interposition)
    endif()
    set(SAILCONE_WITH_PYTHON ON)
    message(STATUS "sailcone: Python module for ${Python_EXECUTABLE} (${Python_VERSION})")
  else()
    message(STATUS "sailcone: no Python module (Python 3 development files or pybind11 not found)")
  endif()
endif()

# Installed: the library with its headers and an exported package (find_package(sailcone)),
# the executable with its plot style, and a pkg-config file.
install(TARGETS sailcone EXPORT sailcone_targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS sailcone_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The façade and the types it returns; the plumbing (internal/), the MPI transport of the trade
# runner and the command line (cli/) are the library's own and are not installed.
install(DIRECTORY include/sailcone DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "cli" EXCLUDE PATTERN "internal" EXCLUDE
        PATTERN "mpi_transport.hpp" EXCLUDE)
install(FILES plots/style.gp DESTINATION ${CMAKE_INSTALL_DATADIR}/sailcone/plots)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT sailcone_targets NAMESPACE sailcone:: FILE sailcone-targets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sailcone)
configure_package_config_file(cmake/sailcone-config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/sailcone-config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sailcone)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sailcone-config-version.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sailcone-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/sailcone-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sailcone)
set(SAILCONE_PC_REQUIRES "eigen3 nlohmann_json nlopt fmt matio libcrypto tbb libxxhash")
set(SAILCONE_PC_LIBS_PRIVATE "-lboost_iostreams -lboost_filesystem -pthread")
if(SAILCONE_MPI)
  string(APPEND SAILCONE_PC_REQUIRES " ompi-cxx")
endif()
configure_file(cmake/sailcone.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sailcone.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sailcone.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# API reference: cmake --build --preset release --target docs (Doxygen, public headers).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME sailcone)
  set(DOXYGEN_PROJECT_NUMBER ${PROJECT_VERSION})
  set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/docs/api)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_WARN_AS_ERROR YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_FULL_PATH_NAMES YES)
  set(DOXYGEN_STRIP_FROM_PATH ${CMAKE_CURRENT_SOURCE_DIR}/include)
  set(DOXYGEN_EXCLUDE_PATTERNS */cli/*)
  doxygen_add_docs(docs ${CMAKE_CURRENT_SOURCE_DIR}/include COMMENT "API reference (Doxygen) in build/*/docs/api")
endif()

if(SAILCONE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SAILCONE_WITH_PYTHON)
  add_subdirectory(python)
endif()
if(SAILCONE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SAILCONE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
