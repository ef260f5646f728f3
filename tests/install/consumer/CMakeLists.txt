# An outside project that uses an installed torslip (tests/install/check_install.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(torslip_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(torslip 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE torslip::torslip)
