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

# Under AddressSanitizer Eigen stops trusting malloc's 16-byte alignment and allocates with its
# own offset blocks (Memory.h: EIGEN_GLIBC_MALLOC_ALREADY_ALIGNED needs !__SANITIZE_ADDRESS__).
# Ceres (Debian's libceres, built without the sanitizer) frees the vectors its inlined Eigen
# code shares with ours by plain free(): a bad free. ASan's malloc aligns to 16 bytes, as glibc's
# does, so the sanitized builds keep Eigen on malloc as every other build is.
set(THROWCAM_ASAN_EIGEN -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
if(THROWCAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
                      ${THROWCAM_ASAN_EIGEN})
  add_link_options(-fsanitize=address,undefined)
endif()
if(THROWCAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "THROWCAM_FUZZ needs clang (CXX=clang++); scripts/fuzz.sh sets it")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all ${THROWCAM_ASAN_EIGEN})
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

# throwcam_unity_sources(NAME OUT_VAR SOURCES...): the sources target NAME compiles. With
# THROWCAM_UNITY, the project's sources in batches of 8, each batch a generated file that
# includes them by their path from the source root: ccache's base_dir then keeps the batch's
# text and command line the same in every checkout folder, and a warm cache hits in any of them
# (CMake's UNITY_BUILD writes absolute paths). Generated sources, and a target's only source,
# stay as they are.
function(throwcam_unity_sources name out_var)
  set(sources ${ARGN})
  list(LENGTH sources count)
  if(NOT THROWCAM_UNITY OR count LESS 2)
    set(${out_var} ${sources} PARENT_SCOPE)
    return()
  endif()
  set(result "")
  set(batch "")
  set(size 0)
  set(index 0)
  foreach(src IN LISTS sources)
    get_filename_component(path "${src}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    file(RELATIVE_PATH rel "${PROJECT_SOURCE_DIR}" "${path}")
    string(FIND "${path}/" "${PROJECT_BINARY_DIR}/" in_binary)
    if(rel MATCHES "^[.][.]/" OR in_binary EQUAL 0)
      list(APPEND result "${path}")
      continue()
    endif()
    string(APPEND batch "#include \"${rel}\"\n")
    math(EXPR size "${size} + 1")
    if(size EQUAL 8)
      set(file "${CMAKE_CURRENT_BINARY_DIR}/unity/${name}_${index}.cc")
      file(CONFIGURE OUTPUT "${file}" CONTENT "${batch}" @ONLY)
      list(APPEND result "${file}")
      set(batch "")
      set(size 0)
      math(EXPR index "${index} + 1")
    endif()
  endforeach()
  if(size GREATER 0)
    set(file "${CMAKE_CURRENT_BINARY_DIR}/unity/${name}_${index}.cc")
    file(CONFIGURE OUTPUT "${file}" CONTENT "${batch}" @ONLY)
    list(APPEND result "${file}")
  endif()
  set(${out_var} ${result} PARENT_SCOPE)
endfunction()

# throwcam_add_library(NAME SOURCES ... DEPS ...) -> target throwcam_NAME, alias throwcam::NAME
function(throwcam_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  throwcam_unity_sources(${name} sources ${ARG_SOURCES})
  add_library(throwcam_${name} STATIC ${sources})
  add_library(throwcam::${name} ALIAS throwcam_${name})
  target_include_directories(throwcam_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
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
  throwcam_unity_sources(${name} sources ${ARG_SOURCES})
  add_executable(${name} ${sources})
  target_compile_options(${name} PRIVATE ${THROWCAM_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    THROWCAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    THROWCAM_EXE="$<TARGET_FILE:throwcam>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${ARG_COST})
endfunction()

include(GoogleTest)
