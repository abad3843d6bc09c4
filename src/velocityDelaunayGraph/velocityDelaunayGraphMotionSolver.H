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
    Foam::velocityDelaunayGraphMotionSolver

Group
    grpMeshMotionSolvers

Description
    displacementDelaunayGraph driven by the boundary velocity of a case set
    up for OpenFOAM's velocity solvers (velocityLaplacian on pointMotionU,
    velocityComponentLaplacian on pointMotionUx, pointMotionUy or
    pointMotionUz): the same fields, the same conditions, only the solver's
    name changes.

    The boundary displacement is the velocity integrated as those solvers
    move points (at each motion, D += deltaT*U at the new time: once a
    step, or at each outer corrector with moveMeshOuterCorrectors) on the
    patches
    whose velocity condition prescribes a value; those patches are the
    control patches. Slip, fixedNormalSlip, zeroGradient walls and the
    constraint types keep their meaning for the displacement. A component
    velocity moves the points along its component: the map of a
    displacement with one non-zero component has that one alone (the
    constraints' projections aside). The displacement starts from the
    mesh's points less points0, so a restart continues the trajectory.

    The coefficients are displacementDelaunayGraph's, read from
    displacementDelaunayGraphCoeffs.

    On a pointMotionU case the solver selected is
    velocityVectorDelaunayGraphMotionSolver, this one and an OpenFOAM
    velocityMotionSolver (for meshes that set the velocity themselves,
    interfaceTrackingFvMesh); with a component it is this one.

Usage
    Example of the motion solver specification in dynamicMeshDict:
    \verbatim
    dynamicFvMesh       dynamicMotionSolverFvMesh;
    motionSolverLibs    (delaunayGraphMotion);
    motionSolver        velocityDelaunayGraph;

    // Optional, as for displacementDelaunayGraph
    displacementDelaunayGraphCoeffs
    {
        graphUpdate     fixed;
    }
    \endverbatim

    With the velocity in 0/pointMotionU (a pointVectorField) or in one of
    0/pointMotionUx, pointMotionUy, pointMotionUz (a pointScalarField); the
    velocity solvers' diffusivity and component entries are not read (a
    note names them).

    \table
        Property  | Description                          | Required | Default
        displacementDelaunayGraphCoeffs | As displacementDelaunayGraph | no |
    \endtable

See also
    Foam::displacementDelaunayGraphMotionSolver
    Foam::velocityComponentLaplacianFvMotionSolver

SourceFiles
    velocityDelaunayGraphMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef velocityDelaunayGraphMotionSolver_H
#define velocityDelaunayGraphMotionSolver_H

#include "displacementDelaunayGraphMotionSolver.H"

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
              Class velocityDelaunayGraphMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class velocityDelaunayGraphMotionSolver
:
    public displacementDelaunayGraphMotionSolver
{
    // Private data

        //- The velocity of a velocityLaplacian case (pointMotionU), if
        //  this solver reads it, else null
        autoPtr<pointVectorField> pointMotionU_;

        //- The velocity of a velocityLaplacian case, read here or by a
        //  derived solver's velocityMotionSolver, else null
        pointVectorField* velocity_;

        //- The component velocity of a velocityComponentLaplacian case
        //  (pointMotionUx, y or z), or the component displacement of a
        //  displacementComponentLaplacian case (pointDisplacementx, y or
        //  z), else null
        autoPtr<pointScalarField> pointMotionUc_;

        //- Integrate the field (a velocity), or take it (a displacement)
        const bool integrate_;

        //- Its component
        direction component_;

        //- The time index of the last update of the displacement
        label timeIndex_;


    // Private Member Functions

        //- The displacement field of the conditions of the field named
        //  base (pointMotionU, pointDisplacement) or base plus a
        //  component, at the mesh's points less points0
        static tmp<pointVectorField> initialDisplacement
        (
            const polyMesh&,
            const word& base
        );

        //- The velocity of a patch point field (vector), at the new time
        tmp<vectorField> patchVelocity(const label patchi) const;

        //- No copy construct
        velocityDelaunayGraphMotionSolver
        (
            const velocityDelaunayGraphMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=(const velocityDelaunayGraphMotionSolver&) = delete;


protected:

    // Protected Constructors

        //- Construct on the field named base (pointMotionU: a velocity,
        //  integrated; pointDisplacement: a component displacement), or on
        //  the velocity given (pointMotionU, read by the caller)
        velocityDelaunayGraphMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict,
            const word& base,
            pointVectorField* velocity = nullptr
        );


public:

    //- Runtime type information
    TypeName("velocityDelaunayGraph");


    // Constructors

        //- Construct from a polyMesh and an IOdictionary
        velocityDelaunayGraphMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict
        );


    //- Destructor
    virtual ~velocityDelaunayGraphMotionSolver();


    // Member Functions

        //- Whether the case gives pointMotionU (velocityLaplacian's
        //  field) in the mesh's time, rather than one of its components
        static bool vectorVelocity(const polyMesh& mesh);

        //- Integrate the boundary velocity over the step (at each call, as
        //  velocityLaplacian: each outer corrector that moves the mesh
        //  moves it by its own velocity), then move
        virtual void solve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif // !OPENFOAM_ORG

#endif

// ************************************************************************* //
