# libFuzzer targets (clang only): cmake --preset fuzz && cmake --build --preset fuzz
# Run (each at least 10 minutes; README: Hardening):
#   build/fuzz/fuzz/config_fuzz fuzz/corpus/config -max_total_time=600
#   build/fuzz/fuzz/cli_fuzz fuzz/corpus/cli -max_total_time=600
#   build/fuzz/fuzz/trade_config_fuzz fuzz/corpus/trade -max_total_time=600
#   build/fuzz/fuzz/simulation_config_fuzz fuzz/corpus/simulation -max_total_time=600
#   build/fuzz/fuzz/uncertainty_fuzz fuzz/corpus/uncertainty -max_total_time=600
#   build/fuzz/fuzz/trade_journal_fuzz fuzz/corpus/journal -max_total_time=600
#   build/fuzz/fuzz/solar_profile_fuzz fuzz/corpus/solar_profile -max_total_time=600
#   build/fuzz/fuzz/physical_box_fuzz fuzz/corpus/physical_box -max_total_time=600
foreach(target config_fuzz cli_fuzz trade_config_fuzz simulation_config_fuzz uncertainty_fuzz trade_journal_fuzz
               solar_profile_fuzz physical_box_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sailcone_command_line sailcone_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(cli_fuzz PRIVATE SAILCONE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
