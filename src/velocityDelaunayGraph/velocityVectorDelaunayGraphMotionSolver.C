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

#include "velocityVectorDelaunayGraphMotionSolver.H"

#if !defined(OPENFOAM_ORG)

#include "pointFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeName(velocityVectorDelaunayGraphMotionSolver);
}


namespace
{

//- velocityDelaunayGraph in motionSolver's table. Not by
//  addToRunTimeSelectionTable: the solver is a motionSolver twice over, and
//  the table's constructor would not know which to hand out
struct addVelocityDelaunayGraphToMotionSolverTable
{
    addVelocityDelaunayGraphToMotionSolverTable()
    {
        using namespace Foam;
        // The table made before it is filled by hand (ESI's helper was
        // renamed in v2112)
        #if defined(OPENFOAM) && OPENFOAM >= 2112
        motionSolver::dictionaryConstructorTablePtr_construct(true);
        #else
        motionSolver::constructdictionaryConstructorTables();
        #endif
        if
        (
            !motionSolver::dictionaryConstructorTablePtr_->insert
            (
                velocityVectorDelaunayGraphMotionSolver::typeName,
                velocityVectorDelaunayGraphMotionSolver::New
            )
        )
        {
            std::cerr
                << "Duplicate entry velocityDelaunayGraph in runtime "
                << "selection table motionSolver" << std::endl;
            error::safePrintStack(std::cerr);
        }
    }
} addVelocityDelaunayGraphToMotionSolverTable_;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::velocityVectorDelaunayGraphMotionSolver::
velocityVectorDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    velocityMotionSolver(mesh, dict, typeName),
    velocityDelaunayGraphMotionSolver
    (
        mesh,
        dict,
        "pointMotionU",
        &velocityMotionSolver::pointMotionU()
    )
{}


// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::motionSolver>
Foam::velocityVectorDelaunayGraphMotionSolver::New
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
{
    if (vectorVelocity(mesh))
    {
        // Handed out as its velocityMotionSolver
        velocityMotionSolver* solver =
            new velocityVectorDelaunayGraphMotionSolver(mesh, dict);
        return autoPtr<motionSolver>(solver);
    }
    return autoPtr<motionSolver>
    (
        new velocityDelaunayGraphMotionSolver(mesh, dict)
    );
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::velocityVectorDelaunayGraphMotionSolver::
~velocityVectorDelaunayGraphMotionSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::velocityVectorDelaunayGraphMotionSolver::curPoints() const
{
    return velocityDelaunayGraphMotionSolver::curPoints();
}


void Foam::velocityVectorDelaunayGraphMotionSolver::solve()
{
    velocityDelaunayGraphMotionSolver::solve();
}


void Foam::velocityVectorDelaunayGraphMotionSolver::movePoints
(
    const pointField& points
)
{
    velocityMotionSolver::movePoints(points);
    velocityDelaunayGraphMotionSolver::movePoints(points);
}


void Foam::velocityVectorDelaunayGraphMotionSolver::updateMesh
(
    const mapPolyMesh& mpm
)
{
    velocityMotionSolver::updateMesh(mpm);
    velocityDelaunayGraphMotionSolver::updateMesh(mpm);
}


#endif // !OPENFOAM_ORG

// ************************************************************************* //
