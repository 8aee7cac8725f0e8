# A project outside the tree that embeds the method through the installed package, as a user's
# tool would (tests/install/install_test.sh builds it against `cmake --install`'s prefix).
cmake_minimum_required(VERSION 3.25)
project(vectorcrowd_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(VectorCrowd 0.1 REQUIRED COMPONENTS retarget assets acquire)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE VectorCrowd::retarget VectorCrowd::assets VectorCrowd::acquire)

# Every installed header compiles on its own include paths: none names a library the package
# does not give the consumer.
get_target_property(include_dirs VectorCrowd::retarget INTERFACE_INCLUDE_DIRECTORIES)
list(GET include_dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE "${include_dir}" "${include_dir}/*.h")
set(source "")
foreach(header IN LISTS headers)
  string(APPEND source "#include \"${header}\"\n")
endforeach()
string(APPEND source "int main() { return 0; }\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/every_header.cpp" "${source}")
add_executable(every_header "${CMAKE_CURRENT_BINARY_DIR}/every_header.cpp")
target_link_libraries(every_header PRIVATE VectorCrowd::retarget VectorCrowd::assets VectorCrowd::acquire)
