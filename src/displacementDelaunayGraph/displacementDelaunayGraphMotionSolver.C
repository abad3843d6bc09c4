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

Description
    The adapter of delaunayGraphMotion to the family's OpenFOAM base:
    selection, construction, and OpenFOAM's virtual functions.

\*---------------------------------------------------------------------------*/

#include "displacementDelaunayGraphMotionSolver.H"
#include "addToRunTimeSelectionTable.H"
#if !defined(OPENFOAM_ORG)
    #include "mapPolyMesh.H"
#else
    #include "polyTopoChangeMap.H"
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(displacementDelaunayGraphMotionSolver, 0);

    #if defined(OPENFOAM_ORG) && OPENFOAM_ORG >= 14
    addToRunTimeSelectionTable
    (
        pointMeshMover,
        displacementDelaunayGraphMotionSolver,
        dictionary
    );
    #else
    addToRunTimeSelectionTable
    (
        motionSolver,
        displacementDelaunayGraphMotionSolver,
        dictionary
    );
    #endif

    #if !defined(OPENFOAM_ORG)
    addToRunTimeSelectionTable
    (
        displacementMotionSolver,
        displacementDelaunayGraphMotionSolver,
        displacement
    );
    #endif
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

const Foam::dictionary&
Foam::displacementDelaunayGraphMotionSolver::solverDict() const
{
    #if defined(OPENFOAM_ORG)
    return dict_;
    #else
    return *this;
    #endif
}


const Foam::dictionary&
Foam::displacementDelaunayGraphMotionSolver::coeffDict() const
{
    #if defined(OPENFOAM_ORG)
    // As ESI's and the Foundation 12's motionSolver::coeffDict
    return dict_.optionalSubDict(coeffsName());
    #else
    return delaunayGraphMotionBase::coeffDict();
    #endif
}


Foam::word
Foam::displacementDelaunayGraphMotionSolver::solverName() const
{
    #if defined(OPENFOAM_ORG) && OPENFOAM_ORG >= 14
    // No name of its own: its dictionary's (a word, written unquoted)
    return dict_.name().name();
    #else
    return delaunayGraphMotionBase::name();
    #endif
}


Foam::pointVectorField&
Foam::displacementDelaunayGraphMotionSolver::pointDisplacement()
{
    return pointDisplacement_;
}


const Foam::pointVectorField&
Foam::displacementDelaunayGraphMotionSolver::pointDisplacement() const
{
    return pointDisplacement_;
}


const Foam::pointField&
Foam::displacementDelaunayGraphMotionSolver::points0() const
{
    return delaunayGraphMotionBase::points0();
}


#if defined(OPENFOAM_ORG)
const Foam::dictionary&
Foam::displacementDelaunayGraphMotionSolver::solverDictOf
(
    const dictionary& dict,
    const word& type
)
{
    const word name(dict.dictName());
    if
    (
        (name == type + "Coeffs" || name == type)
     && &dict.parent() != &dictionary::null
    )
    {
        return dict.parent();
    }
    return dict;
}
#endif


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

#if defined(OPENFOAM_ORG)

Foam::displacementDelaunayGraphMotionSolver::
displacementDelaunayGraphMotionSolver
(
    #if OPENFOAM_ORG < 14
    const word& name,
    #endif
    const polyMesh& mesh,
    const dictionary& dict
)
:
    displacementDelaunayGraphMotionSolver
    (
        #if OPENFOAM_ORG < 14
        name,
        #endif
        mesh,
        dict,
        typeName,
        wordList()
    )
{}


Foam::displacementDelaunayGraphMotionSolver::
displacementDelaunayGraphMotionSolver
(
    #if OPENFOAM_ORG < 14
    const word& name,
    #endif
    const polyMesh& mesh,
    const dictionary& dict,
    const word& type,
    const wordList& extraEntries
)
:
    delaunayGraphMotionBase
    (
        #if OPENFOAM_ORG < 14
        name,
        #endif
        mesh,
        withDisplacement(mesh, dict),
        type
    ),
    delaunayGraphMotion(mesh, type, extraEntries),
    dict_(solverDictOf(dict, type))
{
    // The settings, with their defaults
    readCoeffs();
}

#else

Foam::displacementDelaunayGraphMotionSolver::
displacementDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    displacementDelaunayGraphMotionSolver(mesh, dict, typeName, wordList())
{}


Foam::displacementDelaunayGraphMotionSolver::
displacementDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict,
    const word& type,
    const wordList& extraEntries
)
:
    delaunayGraphMotionBase(mesh, withDisplacement(mesh, dict), type),
    delaunayGraphMotion(mesh, type, extraEntries)
{
    // The settings, with their defaults
    readCoeffs();
}


Foam::displacementDelaunayGraphMotionSolver::
displacementDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict,
    const pointVectorField& pointDisplacement,
    const pointIOField& points0
)
:
    delaunayGraphMotionBase
    (
        mesh, dict, pointDisplacement, points0, typeName
    ),
    delaunayGraphMotion(mesh, typeName, wordList())
{
    // The settings, with their defaults
    readCoeffs();
}

#endif


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::displacementDelaunayGraphMotionSolver::
~displacementDelaunayGraphMotionSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::displacementDelaunayGraphMotionSolver::curPoints() const
{
    return delaunayGraphMotion::curPoints();
}


void Foam::displacementDelaunayGraphMotionSolver::solve()
{
    delaunayGraphMotion::solve();
}


#if defined(OPENFOAM_ORG)

void Foam::displacementDelaunayGraphMotionSolver::topoChange
(
    const polyTopoChangeMap& map
)
{
    #if OPENFOAM_ORG < 14
    // 12 and 13's points0MotionSolver::topoChange is NotImplemented (an
    // abort with a stack): no rest position for the points a change adds,
    // for any of their displacement motion solvers. Said plainly instead
    FatalErrorInFunction
        << typeName << ": the mesh's topology changed (" << map.nOldPoints()
        << " points before, " << mesh().nPoints() << " now: a refiner or "
        << "another topoChanger), which OpenFOAM " << OPENFOAM_ORG
        << "'s displacement motion solvers do not support "
        << "(points0MotionSolver::topoChange is not implemented there: no "
        << "rest position, points0, for the points a change adds). Use "
        << "the topoChanger with 'mover none', or ESI's OpenFOAM, whose "
        << "points0 follow refinement." << exit(FatalError);
    #endif
    delaunayGraphMotionBase::topoChange(map);
    topologyChanged();
}


void Foam::displacementDelaunayGraphMotionSolver::distribute
(
    const polyDistributionMap& map
)
{
    // Another processor's points: its control points and graphs are
    // gathered again
    delaunayGraphMotionBase::distribute(map);
    topologyChanged();
}


void Foam::displacementDelaunayGraphMotionSolver::mapMesh
(
    const polyMeshMap& map
)
{
    delaunayGraphMotionBase::mapMesh(map);
    topologyChanged();
}


#if OPENFOAM_ORG >= 14
Foam::tmp<Foam::pointField>
Foam::displacementDelaunayGraphMotionSolver::newPoints()
{
    solve();
    return curPoints();
}
#endif

#else

void Foam::displacementDelaunayGraphMotionSolver::updateMesh
(
    const mapPolyMesh& mpm
)
{
    delaunayGraphMotionBase::updateMesh(mpm);
    topologyChanged();
}


bool Foam::displacementDelaunayGraphMotionSolver::read()
{
    if (delaunayGraphMotionBase::read())
    {
        readCoeffs();
        return true;
    }

    return false;
}

#endif


// ************************************************************************* //
