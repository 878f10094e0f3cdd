# Robustness: the narrow-gap tests.

target_sources(CoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Cxx/TestMesherGaps.cxx")
