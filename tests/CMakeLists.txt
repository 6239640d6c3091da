# One GoogleTest binary per module folder: tests/<module>/*_test.cpp -> test_<module>.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB LANDMARKER_TEST_SUPPORT CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
add_library(landmarker_test_support STATIC ${LANDMARKER_TEST_SUPPORT})
target_include_directories(landmarker_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(landmarker_test_support PUBLIC
    LANDMARKER_DATA_DIR="${LANDMARKER_DATA}"
    LANDMARKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LANDMARKER_CLI="$<TARGET_FILE:landmarker>")
target_link_libraries(landmarker_test_support PUBLIC landmarker_core landmarker_config GTest::gtest GTest::gmock
    nlohmann_json::nlohmann_json fmt::fmt)
landmarker_warnings(landmarker_test_support)

file(GLOB LANDMARKER_TEST_DIRS LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir ${LANDMARKER_TEST_DIRS})
  get_filename_component(module ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR module STREQUAL "support" OR module STREQUAL "fuzz")
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS "${dir}/*_test.cpp")
  if(NOT sources)
    continue()
  endif()
  set(target test_${module})
  add_executable(${target} ${sources})
  # A suite links its own module (and through it, that module's dependencies); the suites of
  # tests/cli and tests/pipeline need everything.
  if(TARGET landmarker_${module})
    target_link_libraries(${target} PRIVATE landmarker_${module})
  else()
    target_link_libraries(${target} PRIVATE landmarker_lib)
  endif()
  # Tests may use PCL and OpenCV as independent reference implementations.
  target_include_directories(${target} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(${target} PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(${target} PRIVATE landmarker_test_support GTest::gtest_main
      ${PCL_LIBRARIES} ${OpenCV_LIBS} yaml-cpp OpenMP::OpenMP_CXX PkgConfig::GEOGRAPHICLIB)
  landmarker_warnings(${target})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
      PROPERTIES ENVIRONMENT "LANDMARKER_TEST_TMP=${CMAKE_BINARY_DIR}/test_tmp"
      DISCOVERY_TIMEOUT 60)
endforeach()
