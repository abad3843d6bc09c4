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
    Foam::delaunayGraphUpdates::everyStep

Description
    The graph policy graphUpdate everyStep: a graph is built on the
    current configuration at each step and maps the increment, as the
    paper does for flap deployment (the mesh then depends on the path).
    A step whose control points do not move maps nothing.

Usage
    In displacementDelaunayGraphCoeffs:
    \verbatim
    graphUpdate     everyStep;
    \endverbatim

SourceFiles
    everyStepDelaunayGraphUpdate.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphUpdates_everyStep_H
#define delaunayGraphUpdates_everyStep_H

#include "delaunayGraphUpdate.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace delaunayGraphUpdates
{

/*---------------------------------------------------------------------------*\
                          Class everyStep Declaration
\*---------------------------------------------------------------------------*/

class everyStep
:
    public delaunayGraphUpdate
{
    // Private data

        //- The step's graph
        std::unique_ptr<locatedDelaunayGraph> graph_;


public:

    //- Runtime type information
    TypeName("everyStep");


    // Constructors

        //- Construct from components
        everyStep
        (
            const delaunayGraphSpace& space,
            const delaunayGraphControls& controls,
            const pointField& points0,
            const Time& time,
            const graphWriter& writeGraph
        );


    //- Destructor
    virtual ~everyStep() = default;


    // Member Functions

        //- The graph a step to Y starts from
        virtual const locatedDelaunayGraph* start
        (
            const std::vector<double>& Y,
            const vectorField& oldDisp,
            delaunayGraph::motionStats& stats,
            const delaunayGraph::buildOptions& options
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraphUpdates
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
