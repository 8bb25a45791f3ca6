# A downstream application that finds the installed package with find_package(Sweep_mesher_3).
cmake_minimum_required(VERSION 3.14)
project(Sweep_mesher_3_consumer CXX)
find_package(Sweep_mesher_3 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Sweep_mesher_3)
