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
    Foam::displacementConstraints

Description
    The constraints on a mapped displacement, the last step of a motion:

    1. OpenFOAM's own, as its displacement solvers apply them
       (pointConstraints::constrain): the boundary conditions (fixed values,
       slip, fixedNormalSlip, symmetry, wedge, ...), processor and cyclic
       synchronisation, points on several constraint patches;
    2. then every point of a sliding patch (wedge, symmetryPlane, symmetry,
       slip, fixedNormalSlip, and a wall with zeroGradient: how users of
       displacementLaplacian let a wall's points follow the motion beside
       them) takes instead its unconstrained displacement
       (the prescribed value on a fixed-value patch, else the mapped one)
       without its normal components, with normals that do not move: the
       plane's normal at points0 for wedge and symmetryPlane patches, the
       given normal for fixedNormalSlip, the point normal at points0 for
       slip, symmetry and zeroGradient walls, all of a point's sliding patches
       together (OpenFOAM's pointConstraint); then the points shared by
       processors are synchronised.

    Why the second step: OpenFOAM's slip, symmetry and wedge conditions
    project the total displacement with the normals of the current mesh
    (wedge: the normal at the first point of the patch on each processor).
    A point moved off its plane by round-off tilts its faces, and the next
    step's projection with the tilted normals moves it further: on
    OpenFOAM's movingCone with slip top patches the top points leave their
    plane by 1e-11 at t = 0.00023, growing threefold a step, until cells
    invert at t = 0.0003. In a decomposed run the wedge's first point, and
    so the projection, differs per processor: points near the processor
    boundary left the wedge planes by 3.4e-8. With normals that do not move
    the sliding points stay on their planes to round-off, alike on every
    processor.

    The motion check then sees the displacement that is used.

Usage
    \verbatim
    const displacementConstraints constraints(pointDisplacement, points0);
    ...
    vectorField D(mappedDisplacement);
    constraints.prescribe(pointDisplacement, D);
    pointDisplacement.primitiveFieldRef() = D;
    constraints.apply(pointDisplacement, D);
    \endverbatim

SourceFiles
    displacementConstraints.C

\*---------------------------------------------------------------------------*/

#ifndef displacementConstraints_H
#define displacementConstraints_H

#include "pointFields.H"
#include "plane.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class displacementConstraints Declaration
\*---------------------------------------------------------------------------*/

class displacementConstraints
{
    // Private data

        //- The mesh
        const polyMesh& mesh_;

        //- Points of sliding patches
        labelList slidingPoints_;

        //- Their constrained directions, orthonormal, three per point
        //  (unused ones zero)
        List<FixedList<vector, 3>> directions_;

        //- Names of the patches whose constraints change a mapped
        //  displacement: sliding and coupled ones (processors aside)
        wordList patchNames_;

        //- The planes of the flat sliding patches that bound the mesh
        //  (every point on their inner side), one per plane, outward
        //  normals (a std::vector: the Foundation's plane has no null
        //  constructor for a List)
        std::vector<plane> boundingPlanes_;

        //- Names of the patches on those planes
        wordList boundingPatchNames_;

        //- Names of the other sliding patches but wedges: not flat, or
        //  not bounding the mesh
        wordList unboundingPatchNames_;


    // Private Member Functions

        //- No copy construct
        displacementConstraints(const displacementConstraints&) = delete;

        //- No copy assignment
        void operator=(const displacementConstraints&) = delete;


public:

    // Constructors

        //- Construct for a displacement field's conditions at points0,
        //  with findBoundingPlanes the planes of the flat sliding patches
        //  that bound the mesh (else none). A reduction: every processor
        //  constructs it.
        displacementConstraints
        (
            const pointVectorField& pointDisplacement,
            const pointField& points0,
            const bool findBoundingPlanes = false
        );


    // Static Member Functions

        //- Whether the points of a patch with this condition slide along
        //  the patch with their point normals at points0: slip, symmetry,
        //  and a wall with zeroGradient
        static bool slidesAlongItself
        (
            const polyPatch& pp,
            const pointPatchField<vector>& ppf
        );


    // Member Functions

        //- With findBoundingPlanes, the planes of the flat sliding patches
        //  (symmetryPlane, slip, symmetry, fixedNormalSlip; not wedge) at
        //  points0 that bound the mesh, one per plane (patches on the same
        //  plane merged), in patch order, outward normals
        const std::vector<plane>& boundingPlanes() const
        {
            return boundingPlanes_;
        }

        //- Names of the patches on those planes
        const wordList& boundingPatchNames() const
        {
            return boundingPatchNames_;
        }

        //- With findBoundingPlanes, the other sliding patches but wedges
        const wordList& unboundingPatchNames() const
        {
            return unboundingPatchNames_;
        }

        //- Names of the patches whose constraints change a mapped
        //  displacement: sliding and coupled ones (processors aside)
        const wordList& patchNames() const
        {
            return patchNames_;
        }

        //- Put the values of the fixed-value conditions into D, the last
        //  patch's where several meet (as OpenFOAM's evaluation does)
        static void prescribe
        (
            const pointVectorField& pointDisplacement,
            vectorField& D
        );

        //- Constrain the displacement field (whose values are U, with the
        //  prescribed ones in): OpenFOAM's constraints, then the sliding
        //  points from U. Every processor calls it.
        void apply
        (
            pointVectorField& pointDisplacement,
            const vectorField& U
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
