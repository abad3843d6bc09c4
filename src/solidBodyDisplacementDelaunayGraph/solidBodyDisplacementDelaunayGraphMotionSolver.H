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
    Foam::solidBodyDisplacementDelaunayGraphMotionSolver

Group
    grpMeshMotionSolvers

Description
    displacementDelaunayGraph on top of a solid-body motion, as OpenFOAM's
    solidBodyDisplacementLaplacian: the points move to the solid-body
    transformation of points0 plus the mapped displacement,

        x = T(t) points0 + D

    with D mapped by the Delaunay graph on points0 from the pointDisplacement
    conditions, and the moved mesh checked as it is used (T applied).

    The solid-body motion function is read from
    solidBodyDisplacementDelaunayGraphCoeffs, or where it has none from
    solidBodyDisplacementLaplacianCoeffs, so that a case of
    solidBodyDisplacementLaplacian runs with only the solver's name changed
    (its diffusivity is not read). Usually the solver of one cell zone of
    dynamicMultiMotionSolverFvMesh: the zone is held where it ends (where it
    meets other cells, and on its cyclicAMI patches) and moves with T there.

Usage
    Example of the motion solver specification in dynamicMeshDict:
    \verbatim
    dynamicFvMesh   dynamicMultiMotionSolverFvMesh;

    dynamicMultiMotionSolverFvMeshCoeffs
    {
        wings
        {
            cellZone    wings;
            motionSolverLibs (delaunayGraphMotion);
            solver      solidBodyDisplacementDelaunayGraph;

            solidBodyDisplacementDelaunayGraphCoeffs
            {
                solidBodyMotionFunction  rotatingMotion;
                rotatingMotionCoeffs
                {
                    origin      (0 0 0);
                    axis        (0 0 1);
                    omega       10;
                }

                // And any entry of displacementDelaunayGraphCoeffs
            }
        }
    }
    \endverbatim

    \table
        Property    | Description                         | Required | Default
        solidBodyMotionFunction | The solid-body motion (and its Coeffs) | yes |
        (the rest)  | As displacementDelaunayGraph        | no |
    \endtable

See also
    Foam::displacementDelaunayGraphMotionSolver
    Foam::solidBodyDisplacementLaplacianFvMotionSolver

SourceFiles
    solidBodyDisplacementDelaunayGraphMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef solidBodyDisplacementDelaunayGraphMotionSolver_H
#define solidBodyDisplacementDelaunayGraphMotionSolver_H

#include "displacementDelaunayGraphMotionSolver.H"
#include "solidBodyMotionFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
         Class solidBodyDisplacementDelaunayGraphMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class solidBodyDisplacementDelaunayGraphMotionSolver
:
    public displacementDelaunayGraphMotionSolver
{
    // Private data

        //- The solid-body motion
        autoPtr<solidBodyMotionFunction> SBMFPtr_;


    // Private Member Functions

        //- The dictionary of the solid-body motion function: ours, else
        //  solidBodyDisplacementLaplacian's
        const dictionary& motionDict() const;

        //- No copy construct
        solidBodyDisplacementDelaunayGraphMotionSolver
        (
            const solidBodyDisplacementDelaunayGraphMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=
        (
            const solidBodyDisplacementDelaunayGraphMotionSolver&
        ) = delete;


protected:

    // Protected Member Functions

        //- The points moved by displacement D: T points0 + D
        virtual tmp<pointField> movedPoints(const vectorField& D) const;


public:

    //- Runtime type information
    TypeName("solidBodyDisplacementDelaunayGraph");


    // Constructors

        //- Construct from the mover's name (the Foundation's 12, 13), a
        //  polyMesh and the dictionary (ESI: the IOdictionary)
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
        );


    //- Destructor
    virtual ~solidBodyDisplacementDelaunayGraphMotionSolver();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
