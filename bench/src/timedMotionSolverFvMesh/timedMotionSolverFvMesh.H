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
    Foam::timedMotionSolverFvMesh

Description
    dynamicMotionSolverFvMesh with stopwatches, for the benchmark: a flow
    solver's mesh update timed in two parts, the motion solver's own work
    (motionSolver::newPoints: the boundary conditions, a sixDoF body's
    integration included, the solve and the new points) and OpenFOAM's
    fvMesh::movePoints (geometry, mesh fluxes), each step in one log line:

        timedMotionSolverFvMesh: motion solver 0.0012 s, movePoints 0.0081 s

    (wall clock, the largest over the processors). Otherwise the same as
    dynamicMotionSolverFvMesh, so that a motion coupled to the flow (a body
    moved by its forces) is timed inside the flow run that couples it.

Usage
    In constant/dynamicMeshDict, with the library loaded by the
    controlDict (a dynamicFvMesh is selected before motionSolverLibs are
    read):
    \verbatim
    // system/controlDict
    libs            (timedMotionSolverFvMesh);

    // constant/dynamicMeshDict
    dynamicFvMesh   timedMotionSolverFvMesh;
    motionSolverLibs (sixDoFRigidBodyMotion);
    motionSolver    sixDoFRigidBodyMotion;
    ...             // the motion solver's entries, as for
                    // dynamicMotionSolverFvMesh
    \endverbatim

SourceFiles
    timedMotionSolverFvMesh.C

\*---------------------------------------------------------------------------*/

#ifndef timedMotionSolverFvMesh_H
#define timedMotionSolverFvMesh_H

#include "dynamicMotionSolverFvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class timedMotionSolverFvMesh Declaration
\*---------------------------------------------------------------------------*/

class timedMotionSolverFvMesh
:
    public dynamicMotionSolverFvMesh
{
public:

    //- Runtime type information
    TypeName("timedMotionSolverFvMesh");


    // Constructors

        //- Construct from IOobject
        explicit timedMotionSolverFvMesh(const IOobject& io);


    //- Destructor
    virtual ~timedMotionSolverFvMesh() = default;


    // Member Functions

        //- Move the mesh as dynamicMotionSolverFvMesh does, timed
        virtual bool update();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
