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
#include <cstring>
#include "meshMotionCheck.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::locatedDelaunayGraph::locatedDelaunayGraph
(
    const delaunayGraphSpace& space,
    const std::vector<double>& X,
    const pointField& points0,
    const vectorField* D,
    const word& timeName,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::buildOptions& options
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
    timeName_(timeName),
    distributed_(options.distributed)
{
    const label nd = space.nDim();

    graph_ = delaunayGraph::buildAndLocate
    (
        nd, X.data(), X.size()/nd, points_.data(), points_.size()/nd,
        weights_, stats, nullptr, options
    );
}


Foam::locatedDelaunayGraph::locatedDelaunayGraph
(
    const locatedDelaunayGraph& base,
    const std::vector<double>& X,
    const pointField& points0,
    const vectorField& D,
    const std::vector<double>& Y,
    const word& timeName,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::buildOptions& options
)
:
    space_(base.space_),
    points_(base.points_),
    disp_(base.disp_),
    timeName_(base.timeName_),
    patchTime_(timeName),
    distributed_(options.distributed)
{
    const label nd = space_.nDim();

    // The elements that invert: told alike on every processor (the
    // occupancy is combined), or each processor's own of its share
    const std::vector<std::size_t> inverted
    (
        base.graph().invertedElements(Y.data(), &base.weights())
    );

    const std::vector<double> P(space_.projectMapped(points0 + D));
    const std::vector<double> dC(space_.projectMapped(D));
    std::vector<std::size_t> which;
    graph_ = delaunayGraph::patchGraph
    (
        base.graph(), base.weights(), inverted, P.data(), X.data(),
        weights_, which, stats, options
    );

    // The re-located points move from there
    for (const std::size_t p : which)
    {
        for (label k = 0; k < nd; ++k)
        {
            points_[nd*p + k] = P[nd*p + k];
            disp_[nd*p + k] = dC[nd*p + k];
        }
    }
    nPatched_ = label(which.size());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::locatedDelaunayGraph::valid(const std::vector<double>& Y) const
{
    // The same bits (a halo's targets are NaN where not taken, which ==
    // would tell apart from themselves); a distributed graph's processors
    // each have their own targets (a halo's), so all or none take the
    // answer kept: the test below is a reduction
    bool same =
        Y.size() == validAt_.size()
     && std::memcmp(Y.data(), validAt_.data(), Y.size()*sizeof(double)) == 0;
    if (distributed_)
    {
        same = returnReduce(same, andOp<bool>());
    }
    if (same)
    {
        return true;
    }
    const std::size_t e = graph_->firstInverted
    (
        Y.data(), &weights_, witness_,
        meshMotionCheck::threadsFor(label(graph_->nElements()))
    );
    const bool inverts = e < graph_->nElements();
    if (inverts)
    {
        witness_ = e;
    }
    if (distributed_ ? returnReduce(inverts, orOp<bool>()) : inverts)
    {
        return false;
    }
    validAt_ = Y;
    return true;
}


const Foam::bitSet& Foam::locatedDelaunayGraph::straddlingCells
(
    const polyMesh& mesh
) const
{
    if (!straddling_)
    {
        // A cell is inside one element if every point of every face is:
        // from the faces alone (no cellPoints, pointCells: their addressing
        // costs more than this whole pass and stays in memory)
        const labelList& pointToMapped = space_.pointToMapped();
        const faceList& faces = mesh.faces();
        const labelList& own = mesh.faceOwner();
        const labelList& nei = mesh.faceNeighbour();

        // Per cell: -2 none yet, -1 straddling, else its element
        labelList cellElement(mesh.nCells(), -2);
        auto add = [&](const label celli, const label e)
        {
            label& ce = cellElement[celli];
            ce = (ce == -2 || ce == e) ? e : -1;
        };
        forAll(faces, facei)
        {
            // A point not mapped (outside a zone or region): no element
            auto element = [&](const label pointi)
            {
                const label i = pointToMapped[pointi];
                return i < 0 ? label(-1) : label(weights_.elements[i]);
            };
            const face& f = faces[facei];
            label e = element(f[0]);
            if (e < 0 || !weights_.occupied[e])
            {
                e = -1;
            }
            for (label k = 1; e >= 0 && k < f.size(); ++k)
            {
                if (element(f[k]) != e)
                {
                    e = -1;
                }
            }
            add(own[facei], e);
            if (facei < nei.size())
            {
                add(nei[facei], e);
            }
        }

        straddling_.reset(new bitSet(mesh.nCells()));
        forAll(cellElement, celli)
        {
            if (cellElement[celli] < 0)
            {
                straddling_->set(celli);
            }
        }
    }
    return *straddling_;
}


// ************************************************************************* //
