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

#include "solidBodyDisplacementDelaunayGraphMotionSolver.H"
#include "addToRunTimeSelectionTable.H"
#include "transformField.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solidBodyDisplacementDelaunayGraphMotionSolver, 0);

    #if defined(OPENFOAM_ORG) && OPENFOAM_ORG >= 14
    addToRunTimeSelectionTable
    (
        pointMeshMover,
        solidBodyDisplacementDelaunayGraphMotionSolver,
        dictionary
    );
    #else
    addToRunTimeSelectionTable
    (
        motionSolver,
        solidBodyDisplacementDelaunayGraphMotionSolver,
        dictionary
    );
    #endif
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary&
Foam::solidBodyDisplacementDelaunayGraphMotionSolver::motionDict() const
{
    if (coeffDict().found("solidBodyMotionFunction"))
    {
        return coeffDict();
    }

    const word laplacian("solidBodyDisplacementLaplacianCoeffs");
    const dictionary& dict = solverDict();
    if
    (
        dict.isDict(laplacian)
     && dict.subDict(laplacian).found("solidBodyMotionFunction")
    )
    {
        Info<< typeName << ": the solid-body motion of " << laplacian
            << endl;
        return dict.subDict(laplacian);
    }

    FatalIOErrorInFunction(dict)
        << "No solidBodyMotionFunction in " << typeName << "Coeffs (or in "
        << laplacian << ") of " << solverName() << ": give the solid-body "
        << "motion there (e.g. solidBodyMotionFunction rotatingMotion; "
        << "rotatingMotionCoeffs {...}), or use displacementDelaunayGraph "
        << "without one." << exit(FatalIOError);

    return coeffDict();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyDisplacementDelaunayGraphMotionSolver::
solidBodyDisplacementDelaunayGraphMotionSolver
(
    #if defined(OPENFOAM_ORG) && OPENFOAM_ORG < 14
    const word& name,
    #endif
    const polyMesh& mesh,
    #if defined(OPENFOAM_ORG)
    const dictionary& dict
    #else
    const IOdictionary& dict
    #endif
)
:
    displacementDelaunayGraphMotionSolver
    (
        #if defined(OPENFOAM_ORG) && OPENFOAM_ORG < 14
        name,
        #endif
        mesh,
        dict,
        typeName,
        wordList({"solidBodyMotionFunction"})
    ),
    SBMFPtr_(solidBodyMotionFunction::New(motionDict(), mesh.time()))
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::solidBodyDisplacementDelaunayGraphMotionSolver::
~solidBodyDisplacementDelaunayGraphMotionSolver()
{}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::solidBodyDisplacementDelaunayGraphMotionSolver::movedPoints
(
    const vectorField& D
) const
{
    // As solidBodyDisplacementLaplacian: the displacement is not turned
    return transformPoints(SBMFPtr_().transformation(), points0()) + D;
}


// ************************************************************************* //
