# A user's project: finds the installed OCE and builds a .oce program.
cmake_minimum_required(VERSION 3.25)
project(oce_consumer C CXX)
find_package(OCE 0.1 REQUIRED CONFIG)
oce_add_executable(consumer main.oce)
target_include_directories(consumer PRIVATE include)
target_link_libraries(consumer PRIVATE OCE::stdlib)
