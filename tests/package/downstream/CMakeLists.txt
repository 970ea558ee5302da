# A downstream project as a C++ user writes it: find the installed package, link, run.
cmake_minimum_required(VERSION 3.25)
project(sailcone_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(sailcone 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE sailcone::sailcone)
