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
    Foam::displacementComponentDelaunayGraphMotionSolver

Group
    grpMeshMotionSolvers

Description
    displacementDelaunayGraph on the field of OpenFOAM's
    displacementComponentLaplacian: one component of the displacement in
    pointDisplacementx, pointDisplacementy or pointDisplacementz, with its
    conditions; only the solver's name changes. The patches where that
    component is prescribed are the control patches, the other conditions
    (slip, zeroGradient walls, the constraint types) keep their meaning,
    and the points move along the component (the constraints' projections
    aside). The coefficients are displacementDelaunayGraph's, read from
    displacementDelaunayGraphCoeffs.

Usage
    Example of the motion solver specification in dynamicMeshDict:
    \verbatim
    dynamicFvMesh       dynamicMotionSolverFvMesh;
    motionSolverLibs    (delaunayGraphMotion);
    motionSolver        displacementComponentDelaunayGraph;
    \endverbatim

    with 0/pointDisplacementy (a pointScalarField); the Laplacian's
    component and diffusivity entries are not read (a note names them).

    \table
        Property  | Description                          | Required | Default
        displacementDelaunayGraphCoeffs | As displacementDelaunayGraph | no |
    \endtable

See also
    Foam::velocityDelaunayGraphMotionSolver
    Foam::displacementComponentLaplacianFvMotionSolver

SourceFiles
    displacementComponentDelaunayGraphMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef displacementComponentDelaunayGraphMotionSolver_H
#define displacementComponentDelaunayGraphMotionSolver_H

#include "velocityDelaunayGraphMotionSolver.H"

// The Foundation's displacement bases (displacementMotionSolver,
// pointMeshMovers::displacement) read pointDisplacement from its file and
// take no displacement of their own: these solvers, which make it from the
// velocity's conditions, need an adapter of their own there (issue #25).
// ESI only so far.
#if !defined(OPENFOAM_ORG)

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
         Class displacementComponentDelaunayGraphMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class displacementComponentDelaunayGraphMotionSolver
:
    public velocityDelaunayGraphMotionSolver
{
    // Private Member Functions

        //- No copy construct
        displacementComponentDelaunayGraphMotionSolver
        (
            const displacementComponentDelaunayGraphMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=
        (
            const displacementComponentDelaunayGraphMotionSolver&
        ) = delete;


public:

    //- Runtime type information
    TypeName("displacementComponentDelaunayGraph");


    // Constructors

        //- Construct from a polyMesh and an IOdictionary
        displacementComponentDelaunayGraphMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict
        );


    //- Destructor
    virtual ~displacementComponentDelaunayGraphMotionSolver() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif // !OPENFOAM_ORG

#endif

// ************************************************************************* //
