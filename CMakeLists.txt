cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's PCL config pulls VTK, whose MPI targets need it.
project(landmarker VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LANDMARKER_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LANDMARKER_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(LANDMARKER_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
set(LANDMARKER_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
set(LANDMARKER_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the real test data (tests skip when it is absent; env LANDMARKER_DATA overrides)")

# Never -march=native: Debian's PCL is built without it and mixing the two crashes ESF.
if(LANDMARKER_SANITIZE)
  add_compile_options(-fsanitize=${LANDMARKER_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${LANDMARKER_SANITIZE})
endif()
# Fuzzing: coverage instrumentation in every library; tests/fuzz links libFuzzer's main.
if(LANDMARKER_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PCL 1.10 REQUIRED COMPONENTS common io kdtree search features filters segmentation)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ml)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
# Debian's GeographicLib ships no CMake config on the default path.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)

# Warnings are applied per target so that third-party code is not affected.
function(landmarker_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations)
endfunction()

# --- the library: one static library per module (src/<module>/), liblandmarker = all of them ---
set(LANDMARKER_THIRD_PARTY ${PCL_LIBRARIES} ${OpenCV_LIBS} yaml-cpp nlohmann_json::nlohmann_json
    OpenMP::OpenMP_CXX PkgConfig::GEOGRAPHICLIB)
set(LANDMARKER_MODULES "")
# landmarker_module(NAME [DEPS module...]): builds src/NAME/*.cpp into landmarker_NAME.
function(landmarker_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/${name}/*.cpp")
  if(NOT sources)
    return()
  endif()
  set(target landmarker_${name})
  add_library(${target} STATIC ${sources})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR}/include
                             PRIVATE ${CMAKE_SOURCE_DIR}/src)
  # PCL and OpenCV headers stay private: only implementation files include them.
  target_include_directories(${target} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(${target} PRIVATE ${PCL_DEFINITIONS}
      LANDMARKER_VERSION="${PROJECT_VERSION}" LANDMARKER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(deps "")
  foreach(dep ${M_DEPS})
    if(TARGET landmarker_${dep})
      list(APPEND deps landmarker_${dep})
    endif()
  endforeach()
  target_link_libraries(${target} PUBLIC ${deps} Eigen3::Eigen Threads::Threads fmt::fmt
                        PRIVATE ${LANDMARKER_THIRD_PARTY})
  landmarker_warnings(${target})
  set(LANDMARKER_MODULES ${LANDMARKER_MODULES} ${target} PARENT_SCOPE)
endfunction()

landmarker_module(core)
landmarker_module(config       DEPS core)
landmarker_module(geo          DEPS core config)
landmarker_module(io           DEPS core)
landmarker_module(dataset      DEPS core config io geo)
landmarker_module(mapping      DEPS core config io geo dataset)
landmarker_module(segmentation DEPS core)
landmarker_module(features     DEPS core segmentation)
landmarker_module(classify     DEPS core io features segmentation)
landmarker_module(export       DEPS core)
landmarker_module(projection   DEPS core io dataset export features)
landmarker_module(sim          DEPS core config io geo dataset export)
landmarker_module(batch        DEPS core config export)
landmarker_module(pipeline     DEPS core config io geo dataset mapping segmentation features classify
                               projection export)

add_library(landmarker_lib INTERFACE)
target_link_libraries(landmarker_lib INTERFACE ${LANDMARKER_MODULES})

# --- the command-line tool ----------------------------------------------------------
file(GLOB LANDMARKER_CLI_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_SOURCE_DIR}/tools/*.cpp" "${CMAKE_SOURCE_DIR}/tools/commands/*.cpp")
add_executable(landmarker ${LANDMARKER_CLI_SOURCES})
target_include_directories(landmarker PRIVATE ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(landmarker PRIVATE landmarker_lib fmt::fmt nlohmann_json::nlohmann_json)
landmarker_warnings(landmarker)

# --- benchmarks (run on demand, never in CI) ----------------------------------------
if(LANDMARKER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB LANDMARKER_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tools/bench/*.cpp")
  foreach(src ${LANDMARKER_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
    target_compile_definitions(${name} PRIVATE ${PCL_DEFINITIONS}
        LANDMARKER_DATA_DIR="${LANDMARKER_DATA}")
    target_link_libraries(${name} PRIVATE landmarker_lib benchmark::benchmark ${PCL_LIBRARIES}
        ${OpenCV_LIBS} fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
    landmarker_warnings(${name})
  endforeach()
endif()

# --- tests ------------------------------------------------------------------------
if(LANDMARKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(LANDMARKER_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
