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
    Foam::velocityVectorDelaunayGraphMotionSolver

Group
    grpMeshMotionSolvers

Description
    velocityDelaunayGraph on a velocityLaplacian case (pointMotionU), and an
    OpenFOAM velocityMotionSolver: meshes that drive their motion solver as
    a velocityMotionSolver (interfaceTrackingFvMesh sets the free surface's
    pointMotionU at each outer corrector) take it as they take
    velocityLaplacian. Its pointMotionU is velocityMotionSolver's, the field
    velocityDelaunayGraph reads.

    It is what motionSolver velocityDelaunayGraph selects where the case
    has 0/pointMotionU; with a component velocity (pointMotionUx, y or z)
    the selection is velocityDelaunayGraphMotionSolver itself.

    The two bases are both motion solvers (each a motionSolver, an
    IOdictionary): velocityMotionSolver's comes first and holds the
    registration of the mesh's dynamicMeshDict; the solver is handed to the
    mesh as that one.

Usage
    As velocityDelaunayGraph, in dynamicMeshDict:
    \verbatim
    dynamicFvMesh       interfaceTrackingFvMesh;
    motionSolverLibs    (fvMotionSolvers interfaceTrackingFvMesh
                         delaunayGraphMotion);
    motionSolver        velocityDelaunayGraph;

    // Optional, as for displacementDelaunayGraph
    displacementDelaunayGraphCoeffs
    {
        graphUpdate     fixed;
    }
    \endverbatim

See also
    Foam::velocityDelaunayGraphMotionSolver
    Foam::velocityMotionSolver

SourceFiles
    velocityVectorDelaunayGraphMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef velocityVectorDelaunayGraphMotionSolver_H
#define velocityVectorDelaunayGraphMotionSolver_H

#include "velocityDelaunayGraphMotionSolver.H"

#if !defined(OPENFOAM_ORG)

#include "velocityMotionSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
           Class velocityVectorDelaunayGraphMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class velocityVectorDelaunayGraphMotionSolver
:
    public velocityMotionSolver,
    public velocityDelaunayGraphMotionSolver
{
    // Private Member Functions

        //- No copy construct
        velocityVectorDelaunayGraphMotionSolver
        (
            const velocityVectorDelaunayGraphMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=(const velocityVectorDelaunayGraphMotionSolver&) = delete;


public:

    //- Runtime type information: velocityDelaunayGraph (its debug switch
    //  is velocityDelaunayGraphMotionSolver's)
    TypeNameNoDebug("velocityDelaunayGraph");


    // Constructors

        //- Construct from a polyMesh and an IOdictionary
        velocityVectorDelaunayGraphMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict
        );


    // Selectors

        //- velocityDelaunayGraph: this solver where the case has
        //  pointMotionU, else velocityDelaunayGraphMotionSolver (a
        //  component velocity)
        static autoPtr<motionSolver> New
        (
            const polyMesh& mesh,
            const IOdictionary& dict
        );


    //- Destructor
    virtual ~velocityVectorDelaunayGraphMotionSolver();


    // Member Functions

        //- The new points (velocityDelaunayGraph's)
        virtual tmp<pointField> curPoints() const;

        //- Integrate the boundary velocity over the step, then move
        virtual void solve();

        //- The mesh's points moved
        virtual void movePoints(const pointField& points);

        //- The mesh's topology changed
        virtual void updateMesh(const mapPolyMesh& mpm);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif // !OPENFOAM_ORG

#endif

// ************************************************************************* //
