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
    Foam::locatedDelaunayGraph

Description
    A Delaunay graph with the mesh points located in it: the graph of the
    control points at one configuration (points0, or points0 plus a
    displacement), the mapped points' positions and displacement there (in
    the graph's space), their location (elements and barycentric weights),
    the time it was built for, and, found once when first asked for, the
    cells that straddle its elements.

    A motion starts from it: delaunayGraph::move maps the mapped points
    from this configuration to the control points' target.

Usage
    \verbatim
    delaunayGraph::motionStats stats;
    const locatedDelaunayGraph located
    (
        space, controls.points0(), points0, nullptr, "0", stats,
        delaunayGraph::buildOptions()
    );

    delaunayGraph::motion mv
    (
        located.graph(), located.weights(), Y.data(),
        located.points().data(), space.mappedPoints().size()
    );
    mv.validAtY = located.valid(Y);
    const std::vector<double> disp
    (
        delaunayGraph::move(mv, located.disp().data(), stats).disp
    );
    \endverbatim

SourceFiles
    locatedDelaunayGraph.C

\*---------------------------------------------------------------------------*/

#ifndef locatedDelaunayGraph_H
#define locatedDelaunayGraph_H

#include "delaunayGraph.H"
#include "delaunayGraphSpace.H"
#include "bitSet.H"

#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class locatedDelaunayGraph Declaration
\*---------------------------------------------------------------------------*/

class locatedDelaunayGraph
{
    // Private data

        //- The graph's space
        const delaunayGraphSpace& space_;

        //- The graph
        std::unique_ptr<delaunayGraph::graph> graph_;

        //- Location of the mapped points
        delaunayGraph::pointWeights weights_;

        //- Mapped points at the graph's configuration, nDim per point
        std::vector<double> points_;

        //- Their displacement from points0 there, nDim per point
        std::vector<double> disp_;

        //- Time the graph was built for
        word timeName_;

        //- A patch (the repair of another graph): the time of the
        //  configuration it re-located points at, and how many (this
        //  processor's), else empty and 0
        word patchTime_;
        label nPatched_ = 0;

        //- Each processor holds its share of the graph (the processors'
        //  answers to valid are combined)
        bool distributed_ = false;

        //- Cells that straddle the elements holding points, once found
        mutable std::unique_ptr<bitSet> straddling_;

        //- The last control points found valid: a fixed graph's step asks
        //  twice for one Y (which graph, then the motion)
        mutable std::vector<double> validAt_;

        //- The inverted element valid found last, tried first next time
        mutable std::size_t witness_ = 0;


    // Private Member Functions

        //- No copy construct
        locatedDelaunayGraph(const locatedDelaunayGraph&) = delete;

        //- No copy assignment
        void operator=(const locatedDelaunayGraph&) = delete;


public:

    // Constructors

        //- Build the graph of the control points X (nDim per point) and
        //  locate the mapped points at points0 + D (points0 if D is null);
        //  the times go to stats; built with options (the hull its corners
        //  follow, the processors of a decomposed run)
        locatedDelaunayGraph
        (
            const delaunayGraphSpace& space,
            const std::vector<double>& X,
            const pointField& points0,
            const vectorField* D,
            const word& timeName,
            delaunayGraph::motionStats& stats,
            const delaunayGraph::buildOptions& options
        );


        //- The local repair of base, which must outlive it, where its
        //  elements that hold points invert with the control points at Y:
        //  the points they hold located anew, at the configuration points0
        //  + D, in a graph of the control points there, X
        //  (delaunayGraph::patchGraph); every other point as in base
        locatedDelaunayGraph
        (
            const locatedDelaunayGraph& base,
            const std::vector<double>& X,
            const pointField& points0,
            const vectorField& D,
            const std::vector<double>& Y,
            const word& timeName,
            delaunayGraph::motionStats& stats,
            const delaunayGraph::buildOptions& options
        );


    // Member Functions

        //- A patch's time (that of its re-located points' configuration)
        //  and number of points re-located here; else empty and 0
        const word& patchTime() const
        {
            return patchTime_;
        }

        label nPatched() const
        {
            return nPatched_;
        }

        //- The graph
        const delaunayGraph::graph& graph() const
        {
            return *graph_;
        }

        //- Location of the mapped points
        const delaunayGraph::pointWeights& weights() const
        {
            return weights_;
        }

        //- Mapped points at the graph's configuration
        const std::vector<double>& points() const
        {
            return points_;
        }

        //- Their displacement from points0 there
        const std::vector<double>& disp() const
        {
            return disp_;
        }

        //- Time the graph was built for
        const word& timeName() const
        {
            return timeName_;
        }

        //- Whether every element that holds points stays positive with the
        //  control points at Y. An inverted graph is known from one
        //  element, the last one found inverted, while it stays inverted
        //  (the graph on points0 after a rebuild)
        bool valid(const std::vector<double>& Y) const;

        //- The cells whose points are not all in one element that holds
        //  points: those the map may deform beyond an affine motion
        const bitSet& straddlingCells(const polyMesh& mesh) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
