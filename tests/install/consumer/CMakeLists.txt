# A program outside the Versor tree, built against an installed Versor package: what an
# application embedding Versor writes (see docs/embedding.md).
cmake_minimum_required(VERSION 3.25)
project(VersorConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Versor 0.6 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Versor::engine)
