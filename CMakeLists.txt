cmake_minimum_required(VERSION 3.25)
project(throwcam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(THROWCAM_WERROR "Treat warnings as errors" ON)
option(THROWCAM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(THROWCAM_TSAN "Build with ThreadSanitizer" OFF)
option(THROWCAM_BENCH "Build the Google Benchmark programs" ON)
option(THROWCAM_FUZZ "Build the libFuzzer targets (clang; ASan + UBSan)" OFF)
option(THROWCAM_PYTHON "Build the Python module (pybind11) and its pytest suite" ON)
option(THROWCAM_TESTS "Build the test programs (off for the Debian package)" ON)
# A unity build compiles each target's sources in batches of 8 as one translation unit: the
# headers (CLI11, JSON, Eigen, OpenCV, GoogleTest) are parsed, and their inline code compiled,
# once per batch instead of once per file. It halves a full build (the sanitizer and CI
# builds); an incremental build recompiles the edited file's batch. (throwcam_unity_sources in
# cmake/throwcam.cmake, not CMake's UNITY_BUILD, whose batches include absolute paths.)
option(THROWCAM_UNITY "Unity build (batches of 8 sources per translation unit)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(cmake/throwcam.cmake)
# throwcam's private files (studies/private_files.h): the image-codecs module and the
# prediction commands' executable, found at run time in lib/throwcam/ of the build tree, as
# they are in that of the install.
set(THROWCAM_PRIVATE_BUILD_DIR "${PROJECT_BINARY_DIR}/lib/throwcam")

if(THROWCAM_PYTHON)
  # The module is a shared library over the static ones. Debian's interpreter, which has
  # python3-numpy and python3-pytest, unless another is named.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(Ceres 2.1 REQUIRED)  # bundle adjustment: calibrate-rig (workflows/calibrate_rig.cc)
find_package(Threads REQUIRED)
find_package(Torch REQUIRED)  # LibTorch: only the prediction_bilstm target uses it

if(THROWCAM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(dynamics)
add_subdirectory(world)
add_subdirectory(imaging)
add_subdirectory(prediction)
add_subdirectory(planner)
add_subdirectory(studies)
add_subdirectory(workflows)
add_subdirectory(app)
if(THROWCAM_PYTHON)
  add_subdirectory(python)
endif()
if(THROWCAM_TESTS)
  add_subdirectory(tests)
endif()
if(THROWCAM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(THROWCAM_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# The link lists of the library targets, for tests/architecture_test.cc: no library may link
# the command-line or JSON libraries, and each links only the layers below it.
set(THROWCAM_LAYER_TARGETS dynamics world imaging planner prediction prediction_bilstm studies workflows
    workflows_prediction)
set(THROWCAM_LINKS "core: $<TARGET_PROPERTY:throwcam_core,INTERFACE_LINK_LIBRARIES>\n")
foreach(lib IN LISTS THROWCAM_LAYER_TARGETS)
  string(APPEND THROWCAM_LINKS "${lib}: $<TARGET_PROPERTY:throwcam_${lib},LINK_LIBRARIES>\n")
endforeach()
# The throwcam executable and its commands' library link no LibTorch (app/prediction_commands.h).
string(APPEND THROWCAM_LINKS "app: $<TARGET_PROPERTY:throwcam_app,LINK_LIBRARIES>\n")
string(APPEND THROWCAM_LINKS "throwcam: $<TARGET_PROPERTY:throwcam,LINK_LIBRARIES>\n")
file(GENERATE OUTPUT "${PROJECT_BINARY_DIR}/library_links.txt" CONTENT "${THROWCAM_LINKS}")

# cmake --install, find_package(throwcam), the Debian package (cmake/install.cmake).
include(cmake/install.cmake)
