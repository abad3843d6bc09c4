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

// First: the Foundation's transformer templates call Foam::transform
// qualified, so transform(tensor, pointConstraint) is declared before them
#include "pointConstraint.H"
#include "displacementConstraints.H"
#include "pointConstraints.H"
#include "syncTools.H"
#include "valuePointPatchFields.H"
#include "fixedNormalSlipPointPatchField.H"
#include "basicSymmetryPointPatchField.H"
#include "zeroGradientPointPatchField.H"
#include "wallPolyPatch.H"
#include "wedgePolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "processorPolyPatch.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "foamCompat.H"

#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The normal of a fixedNormalSlip condition: v1912 has no accessor, but
//  writes it
Foam::vector fixedNormal(const Foam::pointPatchField<Foam::vector>& ppf)
{
    using namespace Foam;

    OStringStream os;
    ppf.write(os);
    IStringStream is(os.str());
    const dictionary dict(is);
    const vector n(foamCompat::get<vector>(dict, "n"));
    return n/mag(n);
}

//- The lexicographically smallest (or largest) of the points marked in
//  alive over all processors, one coordinate at a time: exact, the same on
//  any decomposition. A reduction.
Foam::point lexicographicExtreme
(
    const Foam::pointField& points0,
    const Foam::labelList& pointLabels,
    std::vector<char> alive,
    const bool largest
)
{
    using namespace Foam;

    point extreme;
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        scalar v = largest ? -GREAT : GREAT;
        forAll(pointLabels, i)
        {
            if (alive[i])
            {
                const scalar c = points0[pointLabels[i]][k];
                v = largest ? max(v, c) : min(v, c);
            }
        }
        v = largest
          ? returnReduce(v, maxOp<scalar>()) : returnReduce(v, minOp<scalar>());
        forAll(pointLabels, i)
        {
            alive[i] = alive[i] && points0[pointLabels[i]][k] == v;
        }
        extreme[k] = v;
    }
    return extreme;
}


//- The plane of a patch at points0 if it is flat and bounds the mesh (every
//  mesh point on its inner side) to tol, else false. The plane is spanned
//  by three of the patch's points chosen by exact comparisons (the
//  lexicographically smallest and largest, and the one farthest from the
//  line through them), so that it is the same to the bit on any
//  decomposition: the mirror images, and so the graph, are the serial ones.
//  A reduction.
bool boundingPlane
(
    const Foam::polyPatch& pp,
    const Foam::pointField& points0,
    const Foam::scalar tol,
    Foam::vector& origin,
    Foam::vector& normal
)
{
    using namespace Foam;

    // Flat: the face normals all alike
    vector areaSum(Zero);
    scalar magSum = 0;
    for (const face& f : pp)
    {
        const vector a(foamCompat::areaNormal(f, points0));
        areaSum += a;
        magSum += mag(a);
    }
    reduce(areaSum, sumOp<vector>());
    reduce(magSum, sumOp<scalar>());
    if (magSum < VSMALL || mag(areaSum) < (1 - 1e-6)*magSum)
    {
        return false;
    }

    const labelList& meshPoints = pp.meshPoints();
    const std::vector<char> all(meshPoints.size(), true);
    const point a(lexicographicExtreme(points0, meshPoints, all, false));
    const point b(lexicographicExtreme(points0, meshPoints, all, true));

    scalar farthest = 0;
    for (const label pointi : meshPoints)
    {
        farthest = max(farthest, magSqr((points0[pointi] - a) ^ (b - a)));
    }
    reduce(farthest, maxOp<scalar>());
    std::vector<char> atFarthest(meshPoints.size());
    forAll(meshPoints, i)
    {
        atFarthest[i] =
            magSqr((points0[meshPoints[i]] - a) ^ (b - a)) == farthest;
    }
    const point c(lexicographicExtreme(points0, meshPoints, atFarthest, false));

    normal = (b - a) ^ (c - a);
    if (mag(normal) < VSMALL)
    {
        return false;
    }
    normal /= mag(normal);
    if ((normal & areaSum) < 0)
    {
        normal = -normal;
    }
    origin = a;

    scalar offPlane = 0;
    for (const label pointi : meshPoints)
    {
        offPlane = max(offPlane, mag((points0[pointi] - origin) & normal));
    }
    scalar outside = -GREAT;
    for (const point& p : points0)
    {
        outside = max(outside, (p - origin) & normal);
    }
    return
        returnReduce(offPlane, maxOp<scalar>()) <= tol
     && returnReduce(outside, maxOp<scalar>()) <= tol;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * //

bool Foam::displacementConstraints::slidesAlongItself
(
    const polyPatch& pp,
    const pointPatchField<vector>& ppf
)
{
    return
        isA<basicSymmetryPointPatchField<vector>>(ppf)
     || (
            isA<wallPolyPatch>(pp)
         && isA<zeroGradientPointPatchField<vector>>(ppf)
        );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::displacementConstraints::displacementConstraints
(
    const pointVectorField& pointDisplacement,
    const pointField& points0,
    const bool findBoundingPlanes
)
:
    mesh_(pointDisplacement.mesh()())
{
    const polyBoundaryMesh& pbm = foamCompat::boundary(mesh_);
    const label nPoints = mesh_.nPoints();

    // The normals of every sliding patch at each of its points; the patch
    // list is the same on every processor up to the processor patches, so
    // the reductions match
    List<pointConstraint> constraints(nPoints);
    DynamicList<word> names;
    std::vector<plane> planes;
    DynamicList<word> planeNames, otherNames;
    const scalar planeTol =
        findBoundingPlanes ? 1e-6*boundBox(points0, true).mag() : 0;

    // Flat sliding patches that bound the mesh, once per plane (every
    // processor alike: the flag and the patch order are the same)
    auto addBoundingPlane = [&](const polyPatch& pp)
    {
        if (!findBoundingPlanes) return;
        vector c, n;
        if (!boundingPlane(pp, points0, planeTol, c, n))
        {
            otherNames.append(pp.name());
            return;
        }
        planeNames.append(pp.name());
        for (const plane& pl : planes)
        {
            if
            (
                (pl.normal() & n) > 1 - 1e-10
             && mag((foamCompat::origin(pl) - c) & n) <= planeTol
            )
            {
                return;
            }
        }
        planes.push_back(plane(c, n));
    };

    forAll(pbm, patchi)
    {
        const polyPatch& pp = pbm[patchi];
        const pointPatchField<vector>& ppf =
            pointDisplacement.boundaryField()[patchi];
        const labelList& meshPoints = pp.meshPoints();

        if (pp.coupled() && !isA<processorPolyPatch>(pp))
        {
            names.append(pp.name());
        }

        if (isA<wedgePolyPatch>(pp) || isA<symmetryPlanePolyPatch>(pp))
        {
            names.append(pp.name());
            if (!isA<wedgePolyPatch>(pp))
            {
                addBoundingPlane(pp);
            }
            // A plane: the normal of all its faces at points0
            vector sum(Zero);
            for (const face& f : pp)
            {
                sum += foamCompat::areaNormal(f, points0);
            }
            sum = gSum(List<vector>(1, sum));
            if (mag(sum) > VSMALL)
            {
                const vector n(sum/mag(sum));
                for (const label pointi : meshPoints)
                {
                    constraints[pointi].applyConstraint(n);
                }
            }
        }
        else if (isA<fixedNormalSlipPointPatchField<vector>>(ppf))
        {
            names.append(pp.name());
            addBoundingPlane(pp);
            const vector n(fixedNormal(ppf));
            for (const label pointi : meshPoints)
            {
                constraints[pointi].applyConstraint(n);
            }
        }
        else if (slidesAlongItself(pp, ppf))
        {
            names.append(pp.name());
            addBoundingPlane(pp);
            // slip, symmetry, a zeroGradient wall: the point normals at
            // points0, summed over the processors that share a point
            vectorField sum(nPoints, Zero);
            for (const face& f : pp)
            {
                const vector a(foamCompat::areaNormal(f, points0));
                for (const label pointi : f)
                {
                    sum[pointi] += a;
                }
            }
            syncTools::syncPointList
            (
                mesh_, sum, plusEqOp<vector>(), vector::zero
            );
            for (const label pointi : meshPoints)
            {
                if (mag(sum[pointi]) > VSMALL)
                {
                    constraints[pointi].applyConstraint
                    (
                        sum[pointi]/mag(sum[pointi])
                    );
                }
            }
        }
    }

    // A point slides alike on every processor
    syncTools::syncPointList
    (
        mesh_, constraints, combineConstraintsEqOp(), pointConstraint()
    );

    DynamicList<label> sliding;
    DynamicList<FixedList<vector, 3>> directions;
    forAll(constraints, pointi)
    {
        if (constraints[pointi].first() > 0)
        {
            sliding.append(pointi);
            FixedList<vector, 3> dirs(vector::zero);
            const pointConstraint& pc = constraints[pointi];
            if (pc.first() == 1)
            {
                // The normal
                dirs[0] = pc.second();
            }
            else if (pc.first() == 2)
            {
                // Along a line: the two normals to it
                const vector& t = pc.second();
                const direction d = findMin(cmptMag(t));
                vector a(Zero);
                a[d] = 1;
                dirs[0] = a - (a & t)*t;
                dirs[0] /= mag(dirs[0]);
                dirs[1] = t ^ dirs[0];
            }
            else
            {
                // Fixed
                dirs[0] = vector(1, 0, 0);
                dirs[1] = vector(0, 1, 0);
                dirs[2] = vector(0, 0, 1);
            }
            directions.append(dirs);
        }
    }
    slidingPoints_.transfer(sliding);
    directions_.transfer(directions);
    patchNames_.transfer(names);
    boundingPlanes_ = std::move(planes);
    boundingPatchNames_.transfer(planeNames);
    unboundingPatchNames_.transfer(otherNames);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::displacementConstraints::prescribe
(
    const pointVectorField& pointDisplacement,
    vectorField& D
)
{
    for (const pointPatchField<vector>& ppf : pointDisplacement.boundaryField())
    {
        if (isA<valuePointPatchField<vector>>(ppf))
        {
            const Field<vector>& values =
                refCast<const valuePointPatchField<vector>>(ppf);
            const labelList& meshPoints = ppf.patch().meshPoints();
            forAll(meshPoints, i)
            {
                D[meshPoints[i]] = values[i];
            }
        }
    }
}


void Foam::displacementConstraints::apply
(
    pointVectorField& pointDisplacement,
    const vectorField& U
) const
{
    // OpenFOAM's constraints, as its displacement solvers apply them
    pointConstraints::New(pointDisplacement.mesh()).constrain
    (
        pointDisplacement,
        false
    );

    // The sliding points from their unconstrained displacement, projected
    // with normals that do not move, alike on every processor
    vectorField& D = pointDisplacement.primitiveFieldRef();
    forAll(slidingPoints_, i)
    {
        const label pointi = slidingPoints_[i];
        vector d(U[pointi]);
        for (const vector& n : directions_[i])
        {
            d -= (d & n)*n;
        }
        D[pointi] = d;
    }

    syncTools::syncPointList
    (
        mesh_, D, maxMagSqrEqOp<vector>(), vector::zero
    );
}


// ************************************************************************* //
