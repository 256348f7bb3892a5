# The fuzz targets' parsers (fuzz_targets.cpp), used by the replay test of the ordinary build and,
# in the fuzz preset (AUTOSCAN_BUILD_FUZZ, clang with libFuzzer), by autoscan_fuzz, the libFuzzer
# executable that tools/fuzz.sh runs once per target over fuzz/corpus/NAME/.
add_library(autoscan_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(autoscan_fuzz_targets PUBLIC autoscan::trial autoscan::sim autoscan::core)
target_include_directories(autoscan_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
autoscan_set_compile_options(autoscan_fuzz_targets)

if(AUTOSCAN_BUILD_FUZZ)
  add_executable(autoscan_fuzz fuzz_main.cpp)
  target_link_libraries(autoscan_fuzz PRIVATE autoscan_fuzz_targets)
  target_link_options(autoscan_fuzz PRIVATE -fsanitize=fuzzer)
endif()
