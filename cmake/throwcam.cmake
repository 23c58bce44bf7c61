# Project-wide compile flags and the add-library / add-test helpers (one library per folder).

set(THROWCAM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict and -Wdangling-pointer in libstdc++ string code (PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND THROWCAM_WARNINGS -Wno-restrict)
endif()
if(THROWCAM_WERROR)
  list(APPEND THROWCAM_WARNINGS -Werror)
endif()

if(THROWCAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(THROWCAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "THROWCAM_FUZZ needs clang (CXX=clang++); scripts/fuzz.sh sets it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(THROWCAM_TSAN)
  # GCC 12's -Wmaybe-uninitialized misfires on std::optional<Eigen> under -fsanitize=thread.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND THROWCAM_WARNINGS -Wno-maybe-uninitialized)
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# throwcam_add_library(NAME SOURCES ... DEPS ...) -> target throwcam_NAME, alias throwcam::NAME
function(throwcam_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(throwcam_${name} STATIC ${ARG_SOURCES})
  add_library(throwcam::${name} ALIAS throwcam_${name})
  target_include_directories(throwcam_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(throwcam_${name} PRIVATE ${THROWCAM_WARNINGS})
  target_link_libraries(throwcam_${name} PUBLIC ${ARG_DEPS})
endfunction()

# throwcam_add_test(NAME SOURCES ... DEPS ... [COST c]) -> one GoogleTest binary registered
# with ctest. ctest -j starts the tests of higher cost first (until it has timed them once): the
# slow binaries' cost keeps their long tests off the end of a run.
function(throwcam_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${THROWCAM_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    THROWCAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    THROWCAM_EXE="$<TARGET_FILE:throwcam>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${ARG_COST})
endfunction()

include(GoogleTest)
