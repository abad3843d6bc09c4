/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | delaunayGraphMotion
   \\    /   O peration     |
    \\  /    A nd           | Delaunay graph mapping for OpenFOAM
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of delaunayGraphMotion.

    delaunayGraphMotion is free software: you can redistribute it and/or
    modify it under the terms of the GNU General Public License as published
    by the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

Class
    delaunayGraph::stopwatch

Description
    Wall-clock seconds since construction or the last restart, for the
    core's timings and its benchmark (the OpenFOAM side uses clockTime).

Usage
    \verbatim
    delaunayGraph::stopwatch watch;
    ...
    stats.mapTime += watch.seconds();
    watch.restart();
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraph_stopwatch_H
#define delaunayGraph_stopwatch_H

#include <chrono>

namespace delaunayGraph
{

class stopwatch
{
    //- When started
    std::chrono::steady_clock::time_point start_;

public:

    //- Started now
    stopwatch()
    :
        start_(std::chrono::steady_clock::now())
    {}

    //- Start again now
    void restart()
    {
        start_ = std::chrono::steady_clock::now();
    }

    //- Seconds since started
    double seconds() const
    {
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start_
        ).count();
    }
};

} // End namespace delaunayGraph

#endif

// ************************************************************************* //
