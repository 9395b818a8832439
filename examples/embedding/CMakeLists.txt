# A program of your own that plans with itplan, built against an installed
# itplan (cmake --install build --prefix PREFIX):
#   cmake -S examples/embedding -B build-embedding -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-embedding && build-embedding/embedding
cmake_minimum_required(VERSION 3.20)
project(itplan_embedding LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(itplan 0.1 REQUIRED)
add_executable(embedding main.cpp)
target_link_libraries(embedding PRIVATE itplan::itplan)
