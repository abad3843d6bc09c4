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
    Foam::sixDoFRigidBodyDisplacementPointPatchVectorField

Group
    grpMeshMotion

Description
    A body moved by the flow: the displacement of a patch as a rigid body of
    six degrees of freedom, integrated each time step from the pressure and
    viscous forces on the patch (functionObjects::forces), gravity, and the
    body's constraints and restraints (sixDoFRigidBodyMotion).

    ESI's OpenFOAM has this condition in its sixDoFRigidBodyMotion library;
    the Foundation's (openfoam.org 12, 13, 14) has the body's motion but no
    point condition (its sixDoFRigidBodyMotion motion solver moves the mesh
    by a distance blend itself). This one, compiled on the Foundation only,
    is ESI's for the Foundation's classes: the same entries, the same
    integration, so that a case of ESI's form runs on both with its motion
    solver's name the only change (displacementDelaunayGraph moves the mesh
    around the body).

Usage
    In 0/pointDisplacement, the body's entries as ESI's condition takes
    them (those of the Foundation's sixDoFRigidBodyMotion):
    \verbatim
    wing
    {
        type            sixDoFRigidBodyDisplacement;
        mass            0.5;
        centreOfMass    (0.4 0 0.025);
        momentOfInertia (0.001 0.03 0.03);
        velocity        (0 0.05 0);         // optional initial state
        angularMomentum (0 0 -0.006);
        rho             rhoInf;             // kinematic pressure
        rhoInf          1;
        report          on;
        solver          { type symplectic; }
        constraints
        {
            heave
            {
                sixDoFRigidBodyMotionConstraint line;
                centreOfRotation    (0.35 0 0.025);
                direction           (0 1 0);
            }
        }
        restraints
        {
            heaveSpring
            {
                sixDoFRigidBodyMotionRestraint linearSpring;
                anchor              (0.35 0 0.025);
                refAttachmentPt     (0.35 0 0.025);
                stiffness           2;
                damping             0;
                restLength          0;
            }
        }
        value           uniform (0 0 0);
    }
    \endverbatim
    with the library loaded by the mover (its libs), as every condition of
    ours. Also: g (gravity, when no constant/g), p0 (the patch points at
    the start, written for restarts as the body's state is).

SourceFiles
    sixDoFRigidBodyDisplacementPointPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef sixDoFRigidBodyDisplacementPointPatchVectorField_H
#define sixDoFRigidBodyDisplacementPointPatchVectorField_H

#if defined(OPENFOAM_ORG)

#include "prescribedDisplacementPointPatchVectorField.H"
#include "sixDoFRigidBodyMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
       Class sixDoFRigidBodyDisplacementPointPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class sixDoFRigidBodyDisplacementPointPatchVectorField
:
    public prescribedDisplacementPointPatchVectorField
{
    // Private Data

        //- The body's entries (mass, inertia, solver, constraints,
        //  restraints; the initial centre of mass and orientation made
        //  explicit), without its state. The Foundation's motion does not
        //  copy its solver and writes a moment of inertia it corrected
        //  (parallel axes), so copies and restarts are made from these
        //  entries and the state
        dictionary body_;

        //- The body's motion
        sixDoFRigidBodyMotion motion_;

        //- The density of the forces where the pressure is kinematic
        //  (rho rhoInf)
        scalar rhoInf_;

        //- The density field's name, or rhoInf
        word rhoName_;

        //- Gravity: -1 not looked up yet, -2 given here, 0 none in the
        //  database (g_ given or zero), 1 from the database
        label lookupGravity_;

        //- Gravity
        vector g_;

        //- The time step of the last update (the first of a step starts
        //  it from the state at the step's start)
        label curTimeIndex_;


    // Private Member Functions

        //- The body's entries of the condition's dictionary
        static dictionary bodyEntries(const dictionary& dict);

        //- A motion's state as a dictionary
        static dictionary stateOf(const sixDoFRigidBodyMotion& motion);


public:

    //- Runtime type information
    TypeName("sixDoFRigidBodyDisplacement");


    // Constructors

        //- Construct from patch and internal field
        sixDoFRigidBodyDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&
        );

        //- Construct from patch, internal field and dictionary
        sixDoFRigidBodyDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        sixDoFRigidBodyDisplacementPointPatchVectorField
        (
            const sixDoFRigidBodyDisplacementPointPatchVectorField&,
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const pointPatchFieldMapper&
        );

        //- Construct as copy setting internal field reference
        sixDoFRigidBodyDisplacementPointPatchVectorField
        (
            const sixDoFRigidBodyDisplacementPointPatchVectorField&,
            const DimensionedField<vector, pointMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual autoPtr<pointPatchField<vector>> clone
        (
            const DimensionedField<vector, pointMesh>& iF
        ) const
        {
            return autoPtr<pointPatchField<vector>>
            (
                new sixDoFRigidBodyDisplacementPointPatchVectorField
                (
                    *this,
                    iF
                )
            );
        }


    // Member Functions

        //- The body's motion
        const sixDoFRigidBodyMotion& motion() const
        {
            return motion_;
        }

        //- The displacement of points x0 by the body's current state
        virtual tmp<vectorField> displacement
        (
            const pointField& x0,
            scalar t
        ) const;

        //- Integrate the body's motion over the time step from the forces
        //  on the patch, and set the displacement
        virtual void updateCoeffs();

        //- Write, the body's state included
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

#endif

// ************************************************************************* //
