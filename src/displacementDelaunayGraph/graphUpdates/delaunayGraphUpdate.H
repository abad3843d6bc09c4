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
    Foam::delaunayGraphUpdate

Description
    Abstract base of the graph policies of displacementDelaunayGraph (its
    graphUpdate entry): which located graph a step starts from. Selected at
    run time:

    - fixed (delaunayGraphUpdates::fixed): the graph on points0, or where
      it would invert the graph rebuilt last, or one rebuilt on the
      current configuration;
    - everyStep (delaunayGraphUpdates::everyStep): a graph on the current
      configuration at each step.

    A policy holds the graphs it builds; it is made again, with the control
    set, after a topology change.

Usage
    \verbatim
    autoPtr<delaunayGraphUpdate> update
    (
        delaunayGraphUpdate::New
        (
            "fixed", dict, space, controls, points0, time, writeGraph
        )
    );
    const locatedDelaunayGraph* from =
        update->start(Y, oldDisp, stats, options);
    \endverbatim

SourceFiles
    delaunayGraphUpdate.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphUpdate_H
#define delaunayGraphUpdate_H

#include "locatedDelaunayGraph.H"
#include "delaunayGraphControls.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "Time.H"

#include <functional>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class delaunayGraphUpdate Declaration
\*---------------------------------------------------------------------------*/

class delaunayGraphUpdate
{
public:

    // Public data types

        //- Writes a graph with its control points at y for a time
        //  (displacementDelaunayGraph's writeGraph), or is empty
        typedef std::function
        <
            void
            (
                const delaunayGraph::graph& g,
                const std::vector<double>& y,
                const word& timeName
            )
        > graphWriter;


protected:

    // Protected data

        //- The graph's space
        const delaunayGraphSpace& space_;

        //- The control points
        const delaunayGraphControls& controls_;

        //- The mesh points at rest
        const pointField& points0_;

        //- The run's time
        const Time& time_;

        //- Writes the graphs (writeGraph), if set
        const graphWriter writeGraph_;

        //- Whether a policy that repairs graphs where they would invert
        //  may (repairs)
        bool repairs_ = true;

        //- Number of graphs made: the kept ones change with it
        label nGraphs_ = 0;


    // Protected Member Functions

        //- No copy construct
        delaunayGraphUpdate(const delaunayGraphUpdate&) = delete;

        //- No copy assignment
        void operator=(const delaunayGraphUpdate&) = delete;


public:

    //- Runtime type information
    TypeName("delaunayGraphUpdate");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            delaunayGraphUpdate,
            components,
            (
                const delaunayGraphSpace& space,
                const delaunayGraphControls& controls,
                const pointField& points0,
                const Time& time,
                const graphWriter& writeGraph
            ),
            (space, controls, points0, time, writeGraph)
        );


    // Constructors

        //- Construct from components
        delaunayGraphUpdate
        (
            const delaunayGraphSpace& space,
            const delaunayGraphControls& controls,
            const pointField& points0,
            const Time& time,
            const graphWriter& writeGraph
        );


    // Selectors

        //- A FatalIOError (in dict) if no policy is called type
        static void check(const word& type, const dictionary& dict);

        //- The policy called type
        static autoPtr<delaunayGraphUpdate> New
        (
            const word& type,
            const delaunayGraphSpace& space,
            const delaunayGraphControls& controls,
            const pointField& points0,
            const Time& time,
            const graphWriter& writeGraph
        );


    //- Destructor
    virtual ~delaunayGraphUpdate() = default;


    // Member Functions

        //- The graph a step to the control positions Y starts from, from
        //  the current displacement oldDisp; null: nothing to map (the
        //  control points do not move). The times of what is built go to
        //  stats; every graph is built with options (the hull its corners
        //  follow, the processors of a decomposed run).
        virtual const locatedDelaunayGraph* start
        (
            const std::vector<double>& Y,
            const vectorField& oldDisp,
            delaunayGraph::motionStats& stats,
            const delaunayGraph::buildOptions& options
        ) = 0;

        //- Allow or forbid repairs (with the rotation-aware map alone a
        //  graph rebuilt on the turned configuration turns the mesh beside
        //  a body better than the graph on points0 kept for all but the
        //  repaired points: the case tests' wing3D at 30 degrees, 65.4
        //  degrees of non-orthogonality against 70.8 repaired)
        void repairs(const bool allowed)
        {
            repairs_ = allowed;
        }

        //- A graph rebuilt whole on the current configuration, for a step
        //  that a repaired graph start gave could not map in one (only a
        //  policy that repairs graphs gives those)
        virtual const locatedDelaunayGraph* rebuildWhole
        (
            const vectorField& oldDisp,
            delaunayGraph::motionStats& stats,
            const delaunayGraph::buildOptions& options
        );

        //- Whether g was rebuilt for a later time than the policy's own
        //  (the log names its time)
        virtual bool rebuilt(const locatedDelaunayGraph*) const
        {
            return false;
        }

        //- The graphs kept between steps, which start may return without
        //  building one (none for a policy that builds every step)
        virtual std::vector<const locatedDelaunayGraph*> kept() const
        {
            return std::vector<const locatedDelaunayGraph*>();
        }

        //- The kept graph start would return for Y without building one
        //  (valid at Y), else null: Y need hold only the kept graphs'
        //  vertices. A reduction where the graph is distributed
        virtual const locatedDelaunayGraph* keptFor
        (
            const std::vector<double>& Y
        ) const
        {
            return nullptr;
        }

        //- Number of graphs made so far: kept changes with it
        label nGraphs() const
        {
            return nGraphs_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
