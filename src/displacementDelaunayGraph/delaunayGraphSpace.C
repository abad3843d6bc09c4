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

#include "delaunayGraphSpace.H"
#include "OStringStream.H"
#include "emptyPolyPatch.H"
#include "twoDPointCorrector.H"
#include "SubField.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * * * Local Constants * * * * * * * * * * * * * * //

namespace
{
    //- Empty patches count as parallel when the cosine of every face
    //  normal with the plane normal is at least 1 - this: a mesh extruded
    //  by a mesher is parallel to about 1e-12, a tilted one to 1e-16
    const Foam::scalar parallelTol = 1e-6;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::delaunayGraphSpace::unprojectVector(const double* x) const
{
    return
    (
        nDim_ == 2
      ? x[0]*e1_ + x[1]*e2_
      : vector(x[0], x[1], x[2])
    );
}


Foam::string Foam::delaunayGraphSpace::scaleProblem() const
{
    // Factors far apart would leave the graph's predicates only round-off
    // to decide by
    const scalar lo = cmptMin(scale_);
    const scalar hi = cmptMax(scale_);
    if (!(lo > 0) || !(hi < GREAT) || hi > 1e6*lo)
    {
        return
            "the factors of the graph's coordinates along x, y and z must be "
            "positive and within a factor 1e6 of each other";
    }

    // 2D: the scaling must keep the plane (its normal an eigenvector)
    const vector sn(cmptMultiply(scale_, normal_));
    if (nDim_ == 2 && mag(sn ^ normal_) > 1e-12*mag(sn))
    {
        OStringStream os;
        os  << "the scaling does not keep the plane of this 2D case (normal "
            << normal_ << ")";
        return os.str();
    }
    return string();
}


void Foam::delaunayGraphSpace::calcPlane()
{
    const polyBoundaryMesh& pbm = foamCompat::boundary(mesh_);

    bool hasEmpty = false;
    for (const polyPatch& pp : pbm)
    {
        hasEmpty = hasEmpty || (isA<emptyPolyPatch>(pp) && pp.size());
    }
    reduce(hasEmpty, orOp<bool>());

    nDim_ = hasEmpty ? 2 : 3;

    if (nDim_ != 2)
    {
        return;
    }

    normal_ = twoDPointCorrector::New(mesh_).planeNormal();

    // Same plane on every processor, to the bit
    foamCompat::broadcast(normal_);

    scalar worst = 1;
    for (const polyPatch& pp : pbm)
    {
        if (!isA<emptyPolyPatch>(pp)) continue;
        for (const vector& sf : pp.faceAreas())
        {
            worst = min(worst, mag(sf & normal_)/(mag(sf) + VSMALL));
        }
    }
    reduce(worst, minOp<scalar>());

    if (worst < 1 - parallelTol)
    {
        FatalErrorInFunction
            << "Mesh " << mesh_.name() << " has empty patches whose "
            << "faces are not all parallel (normal " << normal_
            << "): Delaunay graph motion works for 2D cases one cell "
            << "thick between two parallel empty patches, and for 3D."
            << exit(FatalError);
    }

    // e1 from the axis least aligned with the normal: exact for
    // axis-aligned cases
    const direction d = findMin(cmptMag(normal_));
    vector axis(Zero);
    axis[d] = 1;
    e1_ = axis - (axis & normal_)*normal_;
    e1_ /= mag(e1_);
    e2_ = normal_ ^ e1_;
}


bool Foam::delaunayGraphSpace::pairLayers()
{
    const edgeList& edges = mesh_.edges();
    const labelList& normalEdges =
        twoDPointCorrector::New(mesh_).normalEdgeIndices();

    if (2*normalEdges.size() != mesh_.nPoints())
    {
        return false;
    }

    pointToMapped_.setSize(mesh_.nPoints());
    pointToMapped_ = -1;
    DynamicList<label> front(normalEdges.size());

    for (const label edgei : normalEdges)
    {
        const edge& e = edges[edgei];
        if (inLayer_[e.start()] == inLayer_[e.end()])
        {
            return false;
        }
        const label fronti = inLayer_[e.start()] ? e.start() : e.end();
        const label backi = e.otherVertex(fronti);
        if (pointToMapped_[fronti] != -1 || pointToMapped_[backi] != -1)
        {
            return false;
        }
        pointToMapped_[fronti] = front.size();
        pointToMapped_[backi] = front.size();
        front.append(fronti);
    }

    mappedPoints_.transfer(front);
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::delaunayGraphSpace::delaunayGraphSpace
(
    const polyMesh& mesh,
    const pointField& points0,
    const vector& scale,
    const dictionary& dict,
    const bool optionalScale,
    const bitSet* subset
)
:
    mesh_(mesh),
    nDim_(3),
    e1_(1, 0, 0),
    e2_(0, 1, 0),
    normal_(0, 0, 1),
    offset_(0),
    scale_(scale),
    inLayer_(points0.size(), true)
{
    calcPlane();

    const string problem(scaleProblem());
    if (problem.size() && optionalScale)
    {
        scaleDropped_ = problem;
        scale_ = vector::one;
    }
    else if (problem.size())
    {
        FatalIOErrorInFunction(dict)
            << "graphScale " << scale_ << " in " << dict.name() << ": "
            << problem.c_str() << ". Scale only along the plane's "
            << "coordinate axes in 2D (or give every axis of the normal the "
            << "same factor), e.g. graphScale (1 0.1 1) to join points "
            << "across y." << exit(FatalIOError);
    }

    // 2D: the graph lives in the front layer's plane
    if (nDim_ == 2)
    {
        const scalarField h(points0 & normal_);
        offset_ = gMin(h);
        const scalar mid = 0.5*(offset_ + gMax(h));
        forAll(h, pointi)
        {
            inLayer_[pointi] = (h[pointi] < mid);
        }
    }

    // Mapped points: the front layer with its back partners, else all
    if (nDim_ != 2 || !pairLayers())
    {
        mappedPoints_ = foamCompat::identity(mesh_.nPoints());
        pointToMapped_ = foamCompat::identity(mesh_.nPoints());
    }

    // A zone's or a region's: the others are neither located nor mapped
    if (subset)
    {
        labelList index(mappedPoints_.size(), -1);
        DynamicList<label> kept(mappedPoints_.size());
        forAll(mappedPoints_, i)
        {
            if (subset->test(mappedPoints_[i]))
            {
                index[i] = kept.size();
                kept.append(mappedPoints_[i]);
            }
        }
        for (label& i : pointToMapped_)
        {
            i = index[i];
        }
        mappedPoints_.transfer(kept);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<double> Foam::delaunayGraphSpace::projectMapped
(
    const UList<vector>& pf
) const
{
    std::vector<double> x(nDim_*mappedPoints_.size());
    forAll(mappedPoints_, i)
    {
        project(pf[mappedPoints_[i]], &x[nDim_*i]);
    }
    return x;
}


void Foam::delaunayGraphSpace::unproject
(
    const double* disp,
    vectorField& D
) const
{
    const label nd = nDim_;
    D.setSize(mesh_.nPoints());
    forAll(D, pointi)
    {
        const label i = pointToMapped_[pointi];
        D[pointi] =
            i < 0
          ? Zero
          : cmptDivide(unprojectVector(&disp[nd*i]), scale_);
    }
}


Foam::vector Foam::delaunayGraphSpace::position(const double* x) const
{
    const vector p(cmptDivide(unprojectVector(x), scale_));
    return nDim_ == 2 ? p + offset_*normal_ : p;
}


// ************************************************************************* //
