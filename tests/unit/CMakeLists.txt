# Unit tests of the CGAL core (no OpenFOAM): ctest from tests/unit/build
cmake_minimum_required(VERSION 3.16)
project(delaunayGraphTests CXX)

# The core as the library builds it (Make/options): C++17, CGAL's
# assertions off; -DDGM_CGAL_ASSERTIONS=ON keeps them (Alltest -sanitize)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# The near-wall blend's loops on OpenMP threads, as the library builds it
find_package(OpenMP REQUIRED)

set(coreDir ${CMAKE_CURRENT_SOURCE_DIR}/../../src/delaunayGraph)

# OpenFOAM's .C suffix: tell CMake these are C++
set(coreSources ${coreDir}/delaunayGraph.C ${coreDir}/delaunayGraphGradients.C
    ${coreDir}/hullFit.C ${coreDir}/nearWall.C ${coreDir}/delaunayGraphCGAL.C)
set(testSources testDelaunayGraph.C)
set_source_files_properties(${coreSources} ${testSources}
    PROPERTIES LANGUAGE CXX)

add_executable(testDelaunayGraph ${testSources} ${coreSources})
target_include_directories(testDelaunayGraph PRIVATE ${coreDir})
option(DGM_CGAL_ASSERTIONS "CGAL's assertions on" OFF)
if(NOT DGM_CGAL_ASSERTIONS)
    target_compile_definitions(testDelaunayGraph PRIVATE CGAL_NDEBUG)
endif()
target_compile_options(testDelaunayGraph PRIVATE -frounding-math -Wall -Wextra
    ${DGM_SANITIZE_FLAGS})
target_link_options(testDelaunayGraph PRIVATE ${DGM_SANITIZE_FLAGS})
target_link_libraries(testDelaunayGraph GTest::gtest GTest::gtest_main gmp
    Threads::Threads OpenMP::OpenMP_CXX)

include(GoogleTest)
enable_testing()
gtest_discover_tests(testDelaunayGraph)
