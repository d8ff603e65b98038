cmake_minimum_required(VERSION 3.20)
project(ontogeny VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ONTOGENY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ONTOGENY_WERROR "Treat warnings in Ontogeny's own targets as errors" ON)
option(ONTOGENY_BUILD_TESTS "Build the unit and integration tests" ON)
option(ONTOGENY_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Every dependency comes from Debian; scripts/setup installs them.
find_package(mujoco REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_library(EGL_LIBRARY EGL REQUIRED)

include(cmake/OntogenyTargets.cmake)

# Where the MJCF models live; the program also honours $ONTOGENY_MODELS_DIR.
set(ONTOGENY_MODELS_DIR "${CMAKE_SOURCE_DIR}/models")
# The plotting library the HTML reports inline (Debian's libjs-chart.js).
set(ONTOGENY_CHARTJS_PATH "/usr/share/javascript/chart.js/chart.min.js")

if(ONTOGENY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # core, body, perception and learning never include sim/ or experiments/; only perception/
  # includes OpenCV, only sim/ MuJoCo (cmake/check_layering.cmake).
  add_test(NAME layering
           COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/src
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
endif()

# Modules, bottom layer first; each links only the layers below it.
add_subdirectory(src/core)
add_subdirectory(src/report)
add_subdirectory(src/body)
add_subdirectory(src/sim)
add_subdirectory(src/perception)
add_subdirectory(src/learning)
add_subdirectory(src/experiments)
add_subdirectory(src/sweep)
add_subdirectory(src/viewer)
add_subdirectory(src/app)

if(ONTOGENY_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
