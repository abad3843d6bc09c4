/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | delaunayGraphMotion
   \\    /   O peration     |
    \\  /    A nd           | Delaunay graph mapping for OpenFOAM
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of delaunayGraphMotion, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

\*---------------------------------------------------------------------------*/

#include "everyStepDelaunayGraphUpdate.H"
#include "addToRunTimeSelectionTable.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace delaunayGraphUpdates
{
    defineTypeNameAndDebug(everyStep, 0);
    addToRunTimeSelectionTable(delaunayGraphUpdate, everyStep, components);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::delaunayGraphUpdates::everyStep::everyStep
(
    const delaunayGraphSpace& space,
    const delaunayGraphControls& controls,
    const pointField& points0,
    const Time& time,
    const graphWriter& writeGraph
)
:
    delaunayGraphUpdate(space, controls, points0, time, writeGraph)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::locatedDelaunayGraph*
Foam::delaunayGraphUpdates::everyStep::start
(
    const std::vector<double>& Y,
    const vectorField& oldDisp,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::buildOptions& options
)
{
    graph_.reset();
    const std::vector<double> X(controls_.positions(oldDisp));
    if (X == Y)
    {
        return nullptr;
    }

    graph_.reset
    (
        new locatedDelaunayGraph
        (
            space_,
            X,
            points0_,
            &oldDisp,
            foamCompat::timeName(time_),
            stats,
            options
        )
    );
    if (writeGraph_ && time_.writeTime())
    {
        writeGraph_
        (
            graph_->graph(), X, foamCompat::timeName(time_) + "-before"
        );
    }
    return graph_.get();
}


// ************************************************************************* //
