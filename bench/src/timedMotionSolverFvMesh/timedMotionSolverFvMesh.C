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

#include "timedMotionSolverFvMesh.H"
#include "addToRunTimeSelectionTable.H"
#include "motionSolver.H"
#include "volFields.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(timedMotionSolverFvMesh, 0);
    addToRunTimeSelectionTable(dynamicFvMesh, timedMotionSolverFvMesh, IOobject);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::timedMotionSolverFvMesh::timedMotionSolverFvMesh(const IOobject& io)
:
    dynamicMotionSolverFvMesh(io)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::timedMotionSolverFvMesh::update()
{
    // The base class keeps its motion solver private and gives it out
    // const; newPoints (solve, then the new points) is what its update
    // calls on it
    motionSolver& solver = const_cast<motionSolver&>(motion());

    const clockTime watch;
    tmp<pointField> newPoints(solver.newPoints());
    const scalar tSolver =
        returnReduce(watch.timeIncrement(), maxOp<scalar>());

    fvMesh::movePoints(newPoints);
    const scalar tMove =
        returnReduce(watch.timeIncrement(), maxOp<scalar>());

    // As dynamicMotionSolverFvMesh: the velocity on the moved walls
    volVectorField* Uptr = getObjectPtr<volVectorField>("U");
    if (Uptr)
    {
        Uptr->correctBoundaryConditions();
    }

    Info<< typeName << ": motion solver " << tSolver << " s, movePoints "
        << tMove << " s" << endl;

    return true;
}


// ************************************************************************* //
