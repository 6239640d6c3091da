# libFuzzer targets, one per parser of outside input: tests/fuzz/fuzz_<name>.cpp -> fuzz_<name>.
# Configured by tools/fuzz.sh (clang, -DLANDMARKER_BUILD_FUZZERS=ON, ASan+UBSan); `cmake --build
# . --target fuzzers` builds them all. The top CMakeLists adds -fsanitize=fuzzer-no-link to every
# library so the fuzzer sees coverage of our parsers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LANDMARKER_BUILD_FUZZERS needs clang (libFuzzer): "
                      "configure with -DCMAKE_CXX_COMPILER=clang++ (see tools/fuzz.sh)")
endif()

add_custom_target(fuzzers)
file(GLOB LANDMARKER_FUZZ_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
foreach(src ${LANDMARKER_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE landmarker_io landmarker_dataset landmarker_config
      landmarker_export ${LANDMARKER_THIRD_PARTY})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  landmarker_warnings(${name})
  add_dependencies(fuzzers ${name})
endforeach()
