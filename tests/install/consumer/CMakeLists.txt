# A project outside the tree that embeds the method through the installed package, as a user's
# tool would (tests/install/install_test.sh builds it against `cmake --install`'s prefix).
cmake_minimum_required(VERSION 3.25)
project(vectorcrowd_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(VectorCrowd 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE VectorCrowd::retarget VectorCrowd::assets VectorCrowd::acquire)
