# The throwcam executable: the command table, per command its options, run and writers, the
# output folders and the report. The only folder that knows CLI11, JSON and the terminal.
# The 3-D page (throwcam view): its own files and three.js r111 with its orbit controls from
# Debian's libjs-three (scripts/setup.sh), built into the executable with .incbin.
find_file(THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(THREE_ORBIT_CONTROLS OrbitControls.js
          PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
find_file(THREE_LICENSE copyright PATHS /usr/share/doc/libjs-three NO_DEFAULT_PATH)
if(NOT THREE_JS OR NOT THREE_ORBIT_CONTROLS OR NOT THREE_LICENSE)
  message(FATAL_ERROR "three.js not found: install Debian's libjs-three (scripts/setup.sh)")
endif()
set(VIEW_DIR ${CMAKE_CURRENT_SOURCE_DIR}/view)
configure_file(view/view_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc PROPERTIES OBJECT_DEPENDS
  "${VIEW_DIR}/view.html;${VIEW_DIR}/view.css;${VIEW_DIR}/view.js;${THREE_JS};${THREE_ORBIT_CONTROLS};${THREE_LICENSE}")

# The version: `git describe` (v0.1.0-12-gabc1234 -> 0.1.0-12-gabc1234), or the project's
# version with the commit when no tag is reachable, or alone outside a git checkout.
find_package(Git QUIET)
set(THROWCAM_VERSION "${PROJECT_VERSION}")
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --tags --match "v[0-9]*" --always --dirty
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE describe
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE describe_status)
  if(describe_status EQUAL 0 AND describe MATCHES "^v([0-9].*)$")
    set(THROWCAM_VERSION "${CMAKE_MATCH_1}")
  elseif(describe_status EQUAL 0 AND NOT describe STREQUAL "")
    set(THROWCAM_VERSION "${PROJECT_VERSION}+g${describe}")
  endif()
  # A new commit reconfigures, so that an existing build folder does not keep an old version.
  if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/.git")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/.git/HEAD")
    file(READ "${PROJECT_SOURCE_DIR}/.git/HEAD" head)
    if(head MATCHES "^ref: ([^\n]+)" AND EXISTS "${PROJECT_SOURCE_DIR}/.git/${CMAKE_MATCH_1}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                   "${PROJECT_SOURCE_DIR}/.git/${CMAKE_MATCH_1}")
    endif()
  endif()
endif()
set(THROWCAM_VERSION "${THROWCAM_VERSION}" PARENT_SCOPE)
configure_file(version.cc.in ${CMAKE_CURRENT_BINARY_DIR}/version.cc @ONLY)

# The commands and what they share, but the prediction commands: every command of the throwcam
# executable, which links no LibTorch (app/prediction_commands.h).
throwcam_unity_sources(throwcam_app sources
  command.cc command_line.cc output_dir.cc spawn.cc
  commands/simulate.cc commands/observe.cc commands/render.cc commands/track.cc
  commands/calibrate_noise.cc commands/check_model.cc commands/grid.cc commands/plan.cc
  commands/subsets.cc commands/dataset.cc commands/params.cc commands/merge.cc
  commands/view.cc commands/export.cc commands/identify.cc commands/calibrate_rig.cc
  commands/network.cc
  ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
add_library(throwcam_app STATIC ${sources})
target_include_directories(throwcam_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(throwcam_app PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam_app PUBLIC throwcam::workflows CLI11::CLI11
                      nlohmann_json::nlohmann_json)

# throwcam-predict: the prediction commands, over LibTorch, in lib/throwcam/ beside the
# image-codecs module. `all` builds it; `ninja throwcam` alone does not (the quick start plans
# and never predicts), and a test program that runs the prediction commands depends on it.
throwcam_unity_sources(throwcam_predict sources
  predict_main.cc commands/prediction.cc commands/report.cc)
add_executable(throwcam_predict ${sources})
set_target_properties(throwcam_predict PROPERTIES OUTPUT_NAME throwcam-predict
                      RUNTIME_OUTPUT_DIRECTORY "${THROWCAM_PRIVATE_BUILD_DIR}")
target_compile_options(throwcam_predict PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam_predict PRIVATE throwcam_app throwcam::workflows_prediction)

add_executable(throwcam main.cc)
target_compile_options(throwcam PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam PRIVATE throwcam_app)
