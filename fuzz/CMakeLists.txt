# libFuzzer targets (clang only): cmake --preset fuzz && cmake --build --preset fuzz
# Run: build/fuzz/fuzz/config_fuzz fuzz/corpus/config -max_total_time=600
#      build/fuzz/fuzz/trade_config_fuzz fuzz/corpus/trade -max_total_time=600
foreach(target config_fuzz cli_fuzz trade_config_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sailcone_command_line sailcone_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
