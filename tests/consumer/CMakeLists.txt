# A project outside the unthrottled tree that uses the installed package the way a user
# would: find_package and the namespaced targets, no flags of its own.
cmake_minimum_required(VERSION 3.25)
project(unthrottled_consumer LANGUAGES CXX)
find_package(unthrottled 0.1 REQUIRED COMPONENTS mission)
add_executable(land land.cc)
target_link_libraries(land PRIVATE unthrottled::mission)
