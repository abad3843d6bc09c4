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

#include "locatedDelaunayGraph.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::locatedDelaunayGraph::locatedDelaunayGraph
(
    const delaunayGraphSpace& space,
    const std::vector<double>& X,
    const pointField& points0,
    const vectorField* D,
    const word& timeName,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::combineFunction& combine
)
:
    space_(space),
    points_(space.projectMapped(D ? pointField(points0 + *D) : points0)),
    disp_
    (
        D
      ? space.projectMapped(*D)
      : std::vector<double>(points_.size(), 0.0)
    ),
    timeName_(timeName)
{
    const label nd = space.nDim();

    graph_ = delaunayGraph::buildAndLocate
    (
        nd, X.data(), X.size()/nd, points_.data(), points_.size()/nd,
        weights_, stats, nullptr, combine
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::locatedDelaunayGraph::valid(const std::vector<double>& Y) const
{
    return graph_->nInverted(Y.data(), &weights_) == 0;
}


const Foam::bitSet& Foam::locatedDelaunayGraph::straddlingCells
(
    const polyMesh& mesh
) const
{
    if (!straddling_)
    {
        const labelList& pointToMapped = space_.pointToMapped();
        const labelListList& cellPoints = mesh.cellPoints();

        straddling_.reset(new bitSet(mesh.nCells()));
        forAll(cellPoints, celli)
        {
            const labelList& cp = cellPoints[celli];
            const int e = weights_.elements[pointToMapped[cp[0]]];
            bool inOne = e >= 0 && weights_.occupied[e];
            for (label k = 1; inOne && k < cp.size(); ++k)
            {
                inOne = weights_.elements[pointToMapped[cp[k]]] == e;
            }
            if (!inOne)
            {
                straddling_->set(celli);
            }
        }
    }
    return *straddling_;
}


// ************************************************************************* //
