# A project that uses an installed capmob: cmake -S examples -B build-examples
# -DCMAKE_PREFIX_PATH=<capmob's prefix>, then run self and self_cpp.
cmake_minimum_required(VERSION 3.18)
project(capmob_examples LANGUAGES C CXX)
find_package(capmob 0.2 REQUIRED)
add_executable(self self.c)
target_link_libraries(self capmob::capmob)
set_target_properties(self PROPERTIES C_STANDARD 11)
add_executable(self_cpp self.cpp)
target_link_libraries(self_cpp capmob::capmob)
set_target_properties(self_cpp PROPERTIES CXX_STANDARD 17)
