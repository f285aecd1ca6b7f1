# A program outside rendu's tree that uses the installed package (tests/scripts/cmake_package.sh builds it).
cmake_minimum_required(VERSION 3.20)
project(rendu_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(rendu CONFIG REQUIRED)
add_executable(depth_and_ids main.cpp)
target_link_libraries(depth_and_ids PRIVATE rendu::rendu)
