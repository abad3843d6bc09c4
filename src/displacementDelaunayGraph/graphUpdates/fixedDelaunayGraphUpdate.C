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

#include "fixedDelaunayGraphUpdate.H"
#include "addToRunTimeSelectionTable.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace delaunayGraphUpdates
{
    defineTypeNameAndDebug(fixed, 0);
    addToRunTimeSelectionTable(delaunayGraphUpdate, fixed, components);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::delaunayGraphUpdates::fixed::fixed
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

const Foam::locatedDelaunayGraph* Foam::delaunayGraphUpdates::fixed::start
(
    const std::vector<double>& Y,
    const vectorField& oldDisp,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::buildOptions& options
)
{
    if (!graph0_)
    {
        const word start(time_.timeName(time_.startTime().value()));
        ++nGraphs_;
        graph0_.reset
        (
            new locatedDelaunayGraph
            (
                space_, controls_.points0(), points0_, nullptr, start,
                stats, options
            )
        );
        if (writeGraph_)
        {
            writeGraph_(graph0_->graph(), controls_.points0(), start);
        }
    }

    // The graph on points0 while it stays valid, and at points0 itself
    // (where it then sub-steps)
    if
    (
        graph0_->valid(Y)
     || !returnReduce(gMax(mag(oldDisp)) > 0, orOp<bool>())
    )
    {
        return graph0_.get();
    }

    // Else the graph made last while valid; or the graph on points0
    // repaired where it inverts (its points there located anew at the
    // current configuration), if valid; or one rebuilt on the current
    // configuration
    if (!repairs_ && (!rebuilt_ || !rebuilt_->valid(Y)))
    {
        return rebuildWhole(oldDisp, stats, options);
    }
    if (!rebuilt_ || !rebuilt_->valid(Y))
    {
        const word current
        (
            time_.timeName(time_.value() - time_.deltaTValue())
        );
        const std::vector<double> X(controls_.positions(oldDisp));
        ++nGraphs_;
        rebuilt_.reset();
        rebuilt_.reset
        (
            new locatedDelaunayGraph
            (
                *graph0_, X, points0_, oldDisp, Y, current, stats, options
            )
        );
        if (!rebuilt_->valid(Y))
        {
            return rebuildWhole(oldDisp, stats, options);
        }
    }
    return rebuilt_.get();
}


const Foam::locatedDelaunayGraph*
Foam::delaunayGraphUpdates::fixed::rebuildWhole
(
    const vectorField& oldDisp,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::buildOptions& options
)
{
    ++nGraphs_;
    rebuilt_.reset();
    rebuilt_.reset
    (
        new locatedDelaunayGraph
        (
            space_, controls_.positions(oldDisp), points0_, &oldDisp,
            time_.timeName(time_.value() - time_.deltaTValue()),
            stats, options
        )
    );
    return rebuilt_.get();
}


std::vector<const Foam::locatedDelaunayGraph*>
Foam::delaunayGraphUpdates::fixed::kept() const
{
    std::vector<const locatedDelaunayGraph*> graphs;
    if (graph0_) graphs.push_back(graph0_.get());
    if (rebuilt_) graphs.push_back(rebuilt_.get());
    return graphs;
}


const Foam::locatedDelaunayGraph*
Foam::delaunayGraphUpdates::fixed::keptFor
(
    const std::vector<double>& Y
) const
{
    // start's choice where it builds nothing
    if (graph0_ && graph0_->valid(Y))
    {
        return graph0_.get();
    }
    if (graph0_ && rebuilt_ && rebuilt_->valid(Y))
    {
        return rebuilt_.get();
    }
    return nullptr;
}


// ************************************************************************* //
