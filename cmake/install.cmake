# What `cmake --install` puts where, the CMake package a consumer finds (find_package(throwcam)),
# and the Debian package CPack makes (`cpack -G DEB` in the build folder).
#   bin/throwcam                       the command line
#   lib/throwcam/                      its private files: throwcam-predict (the prediction
#                                      commands, LibTorch), libthrowcam_image_codecs.so
#   lib/libthrowcam_*.a, include/throwcam/, lib/cmake/throwcam/   the libraries for C++
#   lib/python3/dist-packages/         the Python module (import throwcam)
#   share/throwcam/studies/            the study files (the paper's, the plant, the fisheye)
#   share/doc/throwcam/                README, CHANGELOG, CITATION.cff
include(CMakePackageConfigHelpers)

install(TARGETS throwcam RUNTIME DESTINATION bin COMPONENT runtime)
install(TARGETS throwcam_predict RUNTIME DESTINATION lib/throwcam COMPONENT runtime)
install(TARGETS throwcam_image_codecs LIBRARY DESTINATION lib/throwcam COMPONENT runtime)

# The libraries: throwcam::core ... throwcam::workflows, and, in the `prediction` component
# (LibTorch), throwcam::prediction_bilstm and throwcam::workflows_prediction.
set(THROWCAM_EXPORTED core dynamics world imaging prediction planner studies workflows)
set(THROWCAM_EXPORTED_PREDICTION prediction_bilstm workflows_prediction)
foreach(lib IN LISTS THROWCAM_EXPORTED THROWCAM_EXPORTED_PREDICTION)
  set_target_properties(throwcam_${lib} PROPERTIES EXPORT_NAME ${lib})
endforeach()
list(TRANSFORM THROWCAM_EXPORTED PREPEND throwcam_ OUTPUT_VARIABLE exported)
list(TRANSFORM THROWCAM_EXPORTED_PREDICTION PREPEND throwcam_ OUTPUT_VARIABLE exported_prediction)
install(TARGETS ${exported} EXPORT throwcamTargets ARCHIVE DESTINATION lib COMPONENT dev
        INCLUDES DESTINATION include/throwcam)
install(TARGETS ${exported_prediction} EXPORT throwcamPredictionTargets ARCHIVE DESTINATION lib
        COMPONENT dev INCLUDES DESTINATION include/throwcam)
install(EXPORT throwcamTargets NAMESPACE throwcam:: DESTINATION lib/cmake/throwcam COMPONENT dev)
install(EXPORT throwcamPredictionTargets NAMESPACE throwcam:: DESTINATION lib/cmake/throwcam
        COMPONENT dev)
foreach(folder core dynamics world imaging prediction planner studies workflows)
  install(DIRECTORY ${folder} DESTINATION include/throwcam COMPONENT dev
          FILES_MATCHING PATTERN "*.h")
endforeach()
configure_package_config_file(cmake/throwcamConfig.cmake.in
  ${PROJECT_BINARY_DIR}/throwcamConfig.cmake INSTALL_DESTINATION lib/cmake/throwcam)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/throwcamConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/throwcamConfig.cmake
              ${PROJECT_BINARY_DIR}/throwcamConfigVersion.cmake
        DESTINATION lib/cmake/throwcam COMPONENT dev)

if(THROWCAM_PYTHON)
  install(TARGETS throwcam_python LIBRARY DESTINATION lib/python3/dist-packages COMPONENT runtime)
endif()
install(DIRECTORY studies/ DESTINATION share/throwcam/studies COMPONENT runtime
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.yml" PATTERN "*.obj" PATTERN "*.png"
                       PATTERN "*.md" PATTERN "CMakeLists.txt" EXCLUDE)
install(FILES README.md CHANGELOG.md CITATION.cff DESTINATION share/doc/throwcam
        COMPONENT runtime)

# The Debian package: Debian's runtime packages only (dpkg-shlibdeps finds them from the
# executables and modules).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME throwcam)
set(CPACK_PACKAGE_VERSION "${THROWCAM_VERSION}")
set(CPACK_PACKAGE_CONTACT "throwcam developers <throwcam@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "plans camera networks for catching robots")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox, python3, python3-numpy")
include(CPack)
