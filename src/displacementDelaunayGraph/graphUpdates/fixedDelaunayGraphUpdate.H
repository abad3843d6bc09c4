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

Class
    Foam::delaunayGraphUpdates::fixed

Description
    The graph policy graphUpdate fixed: the graph is built once on points0
    and each step maps the total displacement while that graph stays valid,
    so that the mesh is a function of the boundary displacement alone (an
    oscillation returns exactly to the original mesh). Where the graph on
    points0 would invert at a step's control positions, the step starts
    from that graph repaired where it inverts: the mesh points in the
    elements that would invert located anew, at the current configuration,
    in a local Delaunay graph of the control points there
    (delaunayGraph::patchGraph), the others mapped by the graph on points0
    as before. A repair is taken if it stays valid at the step's target and
    maps the step in one (no halving: its points are at two
    configurations); else the step starts from a graph rebuilt whole on the
    current configuration. Either is kept for the next steps while it stays
    valid (with repairs forbidden, delaunayGraphUpdate::repairs, always the
    latter). At points0 itself (no displacement yet) the graph on points0
    serves, and the motion sub-steps.

Usage
    In displacementDelaunayGraphCoeffs:
    \verbatim
    graphUpdate     fixed;
    \endverbatim

SourceFiles
    fixedDelaunayGraphUpdate.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphUpdates_fixed_H
#define delaunayGraphUpdates_fixed_H

#include "delaunayGraphUpdate.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace delaunayGraphUpdates
{

/*---------------------------------------------------------------------------*\
                          Class fixed Declaration
\*---------------------------------------------------------------------------*/

class fixed
:
    public delaunayGraphUpdate
{
    // Private data

        //- The graph on points0, made at the first step
        std::unique_ptr<locatedDelaunayGraph> graph0_;

        //- The graph repaired or rebuilt where graph0_ would invert, kept
        //  while it stays valid
        std::unique_ptr<locatedDelaunayGraph> rebuilt_;


public:

    //- Runtime type information
    TypeName("fixed");


    // Constructors

        //- Construct from components
        fixed
        (
            const delaunayGraphSpace& space,
            const delaunayGraphControls& controls,
            const pointField& points0,
            const Time& time,
            const graphWriter& writeGraph
        );


    //- Destructor
    virtual ~fixed() = default;


    // Member Functions

        //- The graph a step to Y starts from
        virtual const locatedDelaunayGraph* start
        (
            const std::vector<double>& Y,
            const vectorField& oldDisp,
            delaunayGraph::motionStats& stats,
            const delaunayGraph::buildOptions& options
        );

        //- The graph rebuilt whole on the current configuration (kept as
        //  the one rebuilt since points0)
        virtual const locatedDelaunayGraph* rebuildWhole
        (
            const vectorField& oldDisp,
            delaunayGraph::motionStats& stats,
            const delaunayGraph::buildOptions& options
        );

        //- Whether g is the graph rebuilt since points0
        virtual bool rebuilt(const locatedDelaunayGraph* g) const
        {
            return g && g == rebuilt_.get();
        }

        //- The graph on points0 and the one rebuilt since, if any
        virtual std::vector<const locatedDelaunayGraph*> kept() const;

        //- The graph on points0 if valid at Y, else the one rebuilt if
        //  valid, else null
        virtual const locatedDelaunayGraph* keptFor
        (
            const std::vector<double>& Y
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraphUpdates
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
