# Robustness: random valid and bad inputs (Testing/Fuzz), the narrow-gap
# tests, and, with clang, libFuzzer targets (Testing/Fuzz/run_libfuzzer.sh).

add_library(FuzzCases STATIC Fuzz/FuzzDomains.cxx Fuzz/FuzzBadInputs.cxx Fuzz/FuzzCases.cxx)
target_link_libraries(FuzzCases PUBLIC MeshChecker AdaptiveRemeshingCore)
target_include_directories(FuzzCases PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz")

# A bounded sample (300 valid domains and 300 bad inputs, about 10 s in Release).
add_executable(FuzzSampleTests Fuzz/TestFuzzSample.cxx)
target_link_libraries(FuzzSampleTests PRIVATE FuzzCases GTest::gtest_main)
gtest_discover_tests(FuzzSampleTests DISCOVERY_MODE PRE_TEST)

# Any count from any seed, failing cases kept as files (Fuzz/run_fuzz.sh).
add_executable(fuzz_domains Fuzz/fuzz_domains.cxx)
target_link_libraries(fuzz_domains PRIVATE FuzzCases)

target_sources(CoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/TestMesherGaps.cxx")

# libFuzzer needs clang: configure with CXX=clang++ and this option on.
option(ADAPTIVE_REMESHING_LIBFUZZER "Build the libFuzzer targets (clang only)" OFF)
if (ADAPTIVE_REMESHING_LIBFUZZER)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ADAPTIVE_REMESHING_LIBFUZZER needs clang (CMAKE_CXX_COMPILER=clang++)")
  endif ()
  add_executable(fuzz_mesher_bytes Fuzz/FuzzMesherBytes.cxx)
  target_link_libraries(fuzz_mesher_bytes PRIVATE AdaptiveRemeshingCore)
  target_compile_options(fuzz_mesher_bytes PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_mesher_bytes PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_poly_reader Fuzz/FuzzPolyReader.cxx)
  target_link_libraries(fuzz_poly_reader PRIVATE AdaptiveRemeshing::Filters VTK::CommonCore
    VTK::CommonDataModel)
  target_compile_options(fuzz_poly_reader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_poly_reader PRIVATE -fsanitize=fuzzer)
endif ()
