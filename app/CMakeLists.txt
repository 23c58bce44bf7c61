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

throwcam_unity_sources(throwcam sources
  main.cc command.cc output_dir.cc
  commands/simulate.cc commands/observe.cc commands/render.cc commands/track.cc
  commands/calibrate_noise.cc commands/check_model.cc commands/grid.cc commands/plan.cc
  commands/subsets.cc commands/prediction.cc commands/report.cc commands/params.cc
  commands/merge.cc commands/view.cc commands/export.cc ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc)
add_executable(throwcam ${sources})
target_include_directories(throwcam PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(throwcam PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam PRIVATE throwcam::workflows_prediction CLI11::CLI11
                      nlohmann_json::nlohmann_json)
