find_package(benchmark REQUIRED)

add_executable(sailcone_bench closed_form_bench.cpp numeric_bench.cpp control_bench.cpp sim_bench.cpp season_bench.cpp
               trade_bench.cpp periodic_bench.cpp atmosphere_bench.cpp linear_bench.cpp)
target_link_libraries(sailcone_bench PRIVATE sailcone_command_line benchmark::benchmark
                      benchmark::benchmark_main sailcone_warnings)
target_compile_definitions(sailcone_bench PRIVATE SAILCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
