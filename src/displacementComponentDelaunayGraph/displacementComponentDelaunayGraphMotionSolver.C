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

#include "displacementComponentDelaunayGraphMotionSolver.H"
#include "addToRunTimeSelectionTable.H"

#if !defined(OPENFOAM_ORG)

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(displacementComponentDelaunayGraphMotionSolver, 0);

    addToRunTimeSelectionTable
    (
        motionSolver,
        displacementComponentDelaunayGraphMotionSolver,
        dictionary
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::displacementComponentDelaunayGraphMotionSolver::
displacementComponentDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    velocityDelaunayGraphMotionSolver(mesh, dict, "pointDisplacement")
{}


#endif // !OPENFOAM_ORG


// ************************************************************************* //
