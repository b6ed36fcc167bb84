# A program of its own that uses lookout as any other would: find_package against an installed
# prefix (CMAKE_PREFIX_PATH), link lookout::lookout. Built and run by tests/consumer_test.cmake.
cmake_minimum_required(VERSION 3.25)
project(lookout_consumer LANGUAGES CXX)

find_package(lookout CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE lookout::lookout)
