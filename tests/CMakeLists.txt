find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(sailcone_tests
  api/bifurcation_curves_test.cpp
  api/bifurcation_sweep_test.cpp
  api/equilibrium_table_test.cpp
  api/min_gain_analysis_test.cpp
  api/spin_analysis_test.cpp
  api/season_analysis_test.cpp
  season/season_sweep_test.cpp
  api/verification_run_test.cpp
  cli/parse_test.cpp
  cli/option_types_test.cpp
  cli/translate_fields_test.cpp
  internal/hash_test.cpp
  internal/eigen_solvers_test.cpp
  internal/hybrid_integration_test.cpp
  internal/multilinear_forms_test.cpp
  internal/parallel_for_test.cpp
  internal/utf8_test.cpp
  exceptions_test.cpp
  architecture_test.cpp
  support/paper_reference.cpp
  model/coefficients_test.cpp
  model/derived_test.cpp
  model/design_test.cpp
  control/potential_control_test.cpp
  model/torques_test.cpp
  model/potential_test.cpp
  model/sun_test.cpp
  model/reduced_dynamics_test.cpp
  equilibria/equilibrium_test.cpp
  equilibria/closed_form_test.cpp
  equilibria/stability_test.cpp
  equilibria/bifurcation_test.cpp
  numeric/sphere_roots_test.cpp
  numeric/stability_test.cpp
  numeric/verification_test.cpp
  numeric/nlopt_optimizer_test.cpp
  numeric/regula_falsi_test.cpp
  numeric/lyapunov_coefficient_test.cpp
  numeric/neimark_sacker_coefficient_test.cpp
  numeric/period_doubling_coefficient_test.cpp
  numeric/lyapunov_exponent_test.cpp
  control/controlled_margins_test.cpp
  control/min_gain_test.cpp
  control/robust_gain_test.cpp
  sim/simulator_test.cpp
  sim/attitude_dynamics_test.cpp
  sim/metrics_test.cpp
  sim/monte_carlo_test.cpp
  sim/sample_statistics_test.cpp
  periodic/forced_system_test.cpp
  periodic/periodic_orbit_test.cpp
  periodic/perturbation_continuation_test.cpp
  periodic/rhs_budget_test.cpp
  periodic/branch_continuation_test.cpp
  periodic/neimark_sacker_curve_test.cpp
  periodic/cycle_fold_curve_test.cpp
  periodic/period_doubling_branch_test.cpp
  periodic/period_doubling_curve_test.cpp
  periodic/invariant_torus_test.cpp
  periodic/kink_grazing_test.cpp
  api/periodic_analysis_test.cpp
  api/quasi_periodic_response_test.cpp
  api/torus_continuation_test.cpp
  api/bifurcation_curve_test.cpp
  api/continuation_test.cpp
  api/equilibrium_diagram_test.cpp
  api/min_damping_test.cpp
  api/linear_analysis_test.cpp
  linear/margins_test.cpp
  linear/modal_table_test.cpp
  linear/root_locus_test.cpp
  linear/state_space_test.cpp
  output/mat_file_test.cpp
  output/bifurcation_table_test.cpp
  output/min_damping_output_test.cpp
  output/periodic_output_test.cpp
  output/torus_continuation_output_test.cpp
  model/solar_force_test.cpp
  atmosphere/atmosphere_test.cpp
  atmosphere/nrlmsise00_test.cpp
  atmosphere/solar_activity_test.cpp
  atmosphere/orbit_density_test.cpp
  astro/calendar_test.cpp
  model/cone_clock_test.cpp
  astro/eclipse_test.cpp
  astro/orbit_precession_test.cpp
  astro/mission_orbit_test.cpp
  model/orbit_motion_test.cpp
  model/time_breaks_test.cpp
  astro/solar_ephemeris_test.cpp
  model/orbit_effect_test.cpp
  config/case_config_test.cpp
  config/mission_orbit_config_test.cpp
  config/equilibrium_id_test.cpp
  config/config_fields_test.cpp
  config/json_reader_test.cpp
  config/simulation_document_test.cpp
  config/solar_activity_file_test.cpp
  internal/atomic_file_test.cpp
  internal/directory_lock_test.cpp
  internal/sha256_test.cpp
  output/manifest_test.cpp
  config/uncertainty_config_test.cpp
  config/physical_uncertainty_test.cpp
  config/templates_test.cpp
  output/json_output_test.cpp
  plot/bifurcation_plot_test.cpp
  plot/gnuplot_test.cpp
  plot/contours_test.cpp
  plot/monte_carlo_plot_test.cpp
  plot/sphere_plot_test.cpp
  plot/min_damping_plot_test.cpp
  plot/min_gain_plot_test.cpp
  plot/season_plot_test.cpp
  plot/linear_plot_test.cpp
  plot/simulation_plot_test.cpp
  plot/quasi_periodic_plot_test.cpp
  plot/torus_continuation_plot_test.cpp
  plot/trade_maps_test.cpp
  output/control_json_test.cpp
  output/simulation_output_test.cpp
  output/text_report_test.cpp
  output/trade_output_test.cpp
  output/trade_points_csv_test.cpp
  output/html_report_test.cpp
  jobs/design_report_test.cpp
  config/simulation_config_test.cpp
  cli/app_test.cpp
  cli/exit_status_test.cpp
  cli/bad_input_test.cpp
  cli/outputs_test.cpp
  cli/report_cli_test.cpp
  cli/season_cli_test.cpp
  cli/linear_cli_test.cpp
  cli/output_set_test.cpp
  cli/periodic_set_test.cpp
  equilibria/edge_cases_test.cpp
  trade/design_space_test.cpp
  trade/design_point_test.cpp
  trade/design_optimization_test.cpp
  trade/torque_profile_test.cpp
  trade/trade_runner_test.cpp
  config/trade_config_test.cpp
  internal/trade_journal_test.cpp
  cli/trade_cli_test.cpp
)
target_include_directories(sailcone_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(fmt REQUIRED)
target_link_libraries(sailcone_tests PRIVATE sailcone_command_line fmt::fmt GTest::gtest GTest::gtest_main
                      PkgConfig::matio sailcone_warnings)
# GCC 12 at -O3 warns -Warray-bounds / -Wstringop-overflow inside std::string's operator+ on a
# literal (false positives, GCC bugs 105329 and 105651, fixed in 13); the unity build inlines
# enough to show them in the tests.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sailcone_tests PRIVATE -Wno-array-bounds -Wno-stringop-overflow)
endif()
# The tests are glue around the library: at -O1 they compile in a little over half the time of
# -O3 (one batch of sixteen test files: 24 s against 42 s), and the heaviest gtest cases, whose
# time is spent in the library (which keeps the build type's -O3), run 12-15 % longer. Not -O0:
# the static library then takes the tests' unoptimized copies of the Eigen templates they share,
# and one test ran 13 times longer. The sanitizer build is -O1 already.
target_compile_options(sailcone_tests PRIVATE $<$<CONFIG:Release>:-O1>)
if(SAILCONE_PCH)
  target_precompile_headers(sailcone_tests PRIVATE ${SAILCONE_PCH_HEADERS} <gtest/gtest.h>)
endif()
target_compile_definitions(sailcone_tests PRIVATE
  SAILCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAILCONE_CLI_PATH="$<TARGET_FILE:sailcone_cli>")
# The tests run the command line (SAILCONE_CLI_PATH), so linking them waits for it. A file
# dependency of the link step, not add_dependencies: that made every test object wait for the
# whole library and the CLI, and left a core idle for half a minute of each build.
set_property(TARGET sailcone_tests APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:sailcone_cli>)
if(SAILCONE_MPI)
  target_compile_definitions(sailcone_tests PRIVATE SAILCONE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
if(SAILCONE_SANITIZE)
  target_compile_definitions(sailcone_tests PRIVATE SAILCONE_SANITIZED_TESTS)
endif()
gtest_discover_tests(sailcone_tests DISCOVERY_TIMEOUT 60)

# The MPI transport on three ranks (root may run MPI programs only with OpenMPI's consent
# variables; oversubscription lets three ranks share fewer cores).
if(SAILCONE_MPI)
  add_executable(sailcone_mpi_transport_test trade/mpi_transport_test.cpp)
  target_link_libraries(sailcone_mpi_transport_test PRIVATE sailcone GTest::gtest GTest::gtest_main sailcone_warnings)
  add_test(NAME MpiTransport.ThreeRanks
           COMMAND ${MPIEXEC_EXECUTABLE} -n 3 $<TARGET_FILE:sailcone_mpi_transport_test>)
  set_tests_properties(MpiTransport.ThreeRanks PROPERTIES TIMEOUT 120 ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()

# The installed package, used from a downstream CMake project (find_package(sailcone)).
# Not under the sanitizers: the downstream project links without their runtime.
if(NOT SAILCONE_SANITIZE)
add_test(NAME Package.InstallAndUseDownstream
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
set_tests_properties(Package.InstallAndUseDownstream PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# The integration tests that drive other programs (Chromium, Octave, the docs' shell examples)
# run once, in the plain build: under the sanitizers they would check those programs' inputs
# again, not sailcone's memory (each command they run has its own sanitized tests).
if(NOT SAILCONE_SANITIZE)
# The design report in headless Chromium (skipped, with the reason printed, without Chromium).
if(Python_EXECUTABLE)
  set(sailcone_test_python ${Python_EXECUTABLE})
else()
  set(sailcone_test_python python3)
endif()
add_test(NAME Report.RendersInChromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:sailcone_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/report_browser ${sailcone_test_python})
set_tests_properties(Report.RendersInChromium PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

# Every kind of figure looks the same in PNG and in SVG as Chromium draws it (skipped, with the
# reason printed, without Chromium or Pillow). Both run by the interpreter the Debian packages
# (Pillow) are installed for.
add_test(NAME Plot.PngAndSvgLookTheSame
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot/png_svg_test.sh $<TARGET_FILE:sailcone_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/png_svg ${sailcone_test_python})
# COST (seconds measured in CI): CTest starts the costliest tests first, so that on a clean
# clone, with no timings of an earlier run, the four half-minute scripts do not start last and
# leave one core idle at the end of the suite.
set_tests_properties(Plot.PngAndSvgLookTheSame PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 COST 35)

# linear.mat against GNU Octave's control package (skipped, with the reason, without Octave).
add_test(NAME Linear.OctavePeer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/linear/octave_peer_test.sh $<TARGET_FILE:sailcone_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/octave_peer)
set_tests_properties(Linear.OctavePeer PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# Every shell example of the README and the tutorial, run as written.
# The house style and the lint, once (in the plain build, not again under the sanitizers).
find_program(SAILCONE_CLANG_FORMAT clang-format)
find_program(SAILCONE_CLANG_TIDY clang-tidy)
if(SAILCONE_CLANG_FORMAT AND NOT SAILCONE_SANITIZE)
  add_test(NAME Lint.ClangFormat COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/clang_format.sh ${PROJECT_SOURCE_DIR})
endif()
if(SAILCONE_CLANG_TIDY AND NOT SAILCONE_SANITIZE)
  add_test(NAME Lint.ClangTidy COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/clang_tidy.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(Lint.ClangTidy PROPERTIES TIMEOUT 600 COST 60)
endif()

if(NOT SAILCONE_SANITIZE)
add_test(NAME Docs.ExamplesRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/examples_test.sh $<TARGET_FILE:sailcone_cli>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/docs_examples)
set_tests_properties(Docs.ExamplesRun PROPERTIES TIMEOUT 600 COST 34)
endif()
