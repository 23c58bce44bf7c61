# A C++ project that uses an installed throwcam (find_package(throwcam)): it loads a study and
# flies its first throw to the catch plane. scripts/package.sh builds and runs it against the
# installed .deb, as a user's project would.
cmake_minimum_required(VERSION 3.25)
project(throwcam_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(throwcam 0.1 REQUIRED)
add_executable(fly_first_throw fly_first_throw.cc)
target_link_libraries(fly_first_throw PRIVATE throwcam::studies)
