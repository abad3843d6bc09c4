# Scaling benchmark of the CGAL core (no OpenFOAM), and a STREAM triad:
# configured and run by bench/run
cmake_minimum_required(VERSION 3.16)
project(delaunayGraphBench CXX)

set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

set(coreDir ${CMAKE_CURRENT_SOURCE_DIR}/../../src/delaunayGraph)
set(coreSources ${coreDir}/delaunayGraph.C ${coreDir}/delaunayGraphGradients.C
    ${coreDir}/hullFit.C ${coreDir}/nearWall.C ${coreDir}/delaunayGraphCGAL.C)

# OpenFOAM's .C suffix: tell CMake these are C++. -O3 as wmake's Opt, and
# CGAL's assertions off as in the library (Make/options)
set_source_files_properties(${coreSources} benchScaling.C
    PROPERTIES LANGUAGE CXX)

add_executable(benchScaling benchScaling.C ${coreSources})
target_include_directories(benchScaling PRIVATE ${coreDir})
target_compile_options(benchScaling PRIVATE -O3 -frounding-math -Wall)
target_compile_definitions(benchScaling PRIVATE CGAL_NDEBUG)
target_link_libraries(benchScaling gmp)
