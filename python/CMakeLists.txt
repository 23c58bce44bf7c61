# The Python module `throwcam` (pybind11 from Debian), importable from this build folder:
#   PYTHONPATH=build/release/python python3 -c "import throwcam"
# and its pytest suite, run by ctest.
# throwcam.__version__ is `throwcam --version`'s (app/version.h, generated in app/).
pybind11_add_module(throwcam_python NO_EXTRAS throwcam_module.cc
                    ${PROJECT_BINARY_DIR}/app/version.cc)
set_target_properties(throwcam_python PROPERTIES OUTPUT_NAME throwcam)
target_compile_options(throwcam_python PRIVATE ${THROWCAM_WARNINGS})
target_link_libraries(throwcam_python PRIVATE throwcam::workflows_prediction)

add_test(NAME python_tests
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python_tests PROPERTIES
  TIMEOUT 900
  ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:throwcam_python>;THROWCAM_EXE=$<TARGET_FILE:throwcam>;THROWCAM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
