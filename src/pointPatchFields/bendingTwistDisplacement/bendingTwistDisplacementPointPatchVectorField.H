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
    Foam::bendingTwistDisplacementPointPatchVectorField

Group
    grpMeshMotion

Description
    Point displacement of a wing (or any slender body) that twists and bends
    along a span direction, prescribed in time. With s the spanwise
    coordinate of a point from the root (origin), normalised by span and
    clipped to [0, 1]:

        twist angle   theta(s, t) = twist(t) s^twistExponent
        deflection    w(s, t) = tipDisplacement(t) s^bendingExponent

    each point turns by theta about the span axis through origin, then
    moves by w along bendingDirection. The root (s = 0) stays put.

Usage
    Example of the boundary condition specification in pointDisplacement:
    \verbatim
    wing
    {
        type            bendingTwistDisplacement;
        origin          (0.25 0 0);
        spanDirection   (0 0 1);
        bendingDirection (0 1 0);
        span            4;
        twist           table ((0 0) (1 20) (2 40));
        tipDisplacement table ((0 0) (1 2) (2 4));
        twistExponent   1;
        bendingExponent 2;
        value           uniform (0 0 0);
    }
    \endverbatim

    \table
        Property        | Description                    | Required | Default
        origin          | Root point of the twist axis   | yes |
        spanDirection   | Span direction                 | yes |
        bendingDirection | Deflection direction (normal to span) | yes |
        span            | Length from root to tip        | yes |
        twist           | Tip twist (degrees about span), Function1 | no | 0
        tipDisplacement | Tip deflection, Function1      | no  | 0
        twistExponent   | Spanwise law of the twist      | no  | 1
        bendingExponent | Spanwise law of the deflection | no  | 2
    \endtable

See also
    Foam::prescribedDisplacementPointPatchVectorField
    Foam::affineMotionDisplacementPointPatchVectorField

SourceFiles
    bendingTwistDisplacementPointPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef bendingTwistDisplacementPointPatchVectorField_H
#define bendingTwistDisplacementPointPatchVectorField_H

#include "prescribedDisplacementPointPatchVectorField.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
        Class bendingTwistDisplacementPointPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class bendingTwistDisplacementPointPatchVectorField
:
    public prescribedDisplacementPointPatchVectorField
{
    // Private data

        //- Root point of the twist axis
        vector origin_;

        //- Span direction (unit)
        vector spanDir_;

        //- Deflection direction (unit, normal to the span)
        vector bendDir_;

        //- Root-to-tip length
        scalar span_;

        //- Tip twist (degrees) against time
        autoPtr<Function1<scalar>> twist_;

        //- Tip deflection against time
        autoPtr<Function1<scalar>> tipDisplacement_;

        //- Spanwise exponents of twist and deflection
        scalar twistExponent_;
        scalar bendingExponent_;


public:

    //- Runtime type information
    TypeName("bendingTwistDisplacement");


    // Constructors

        //- Construct from patch and internal field
        bendingTwistDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&
        );

        //- Construct from patch, internal field and dictionary
        bendingTwistDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        bendingTwistDisplacementPointPatchVectorField
        (
            const bendingTwistDisplacementPointPatchVectorField&,
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const pointPatchFieldMapper&
        );

        //- Construct as copy setting internal field reference
        bendingTwistDisplacementPointPatchVectorField
        (
            const bendingTwistDisplacementPointPatchVectorField&,
            const DimensionedField<vector, pointMesh>&
        );

        #if !defined(OPENFOAM_ORG)
        //- Construct and return a clone
        virtual autoPtr<pointPatchField<vector>> clone() const
        {
            return autoPtr<pointPatchField<vector>>
            (
                new bendingTwistDisplacementPointPatchVectorField(*this)
            );
        }
        #endif

        //- Construct and return a clone setting internal field reference
        virtual autoPtr<pointPatchField<vector>> clone
        (
            const DimensionedField<vector, pointMesh>& iF
        ) const
        {
            return autoPtr<pointPatchField<vector>>
            (
                new bendingTwistDisplacementPointPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- The displacement of points x0 at time t
        virtual tmp<vectorField> displacement
        (
            const pointField& x0,
            scalar t
        ) const;

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
