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
    Foam::affineMotionDisplacementPointPatchVectorField

Group
    grpMeshMotion

Description
    Point displacement of an affine motion prescribed in time: a stretch
    along the global axes, a rotation and a translation, about an origin
    that moves with the translation:

        x(t) = origin + T(t) + R(t) S(t) (x0 - origin)

    with R(t) the rotation by angle(t) (degrees) about axis, S(t) the
    diagonal stretch diag(scale(t)), T(t) the translation and x0 the patch
    points at the start (p0). Any of angle, scale and translation may be
    left out (no rotation, no stretch, no translation). All three are
    Function1s of time: constant, table, sine, polynomial, ...

    Pitching, flap deployment (rotation and translation), a body that moves
    and elongates (stretch and translation), and the affine motions under
    which a mesh-motion solver must move the interior exactly.

Usage
    Example of the boundary condition specification in pointDisplacement:
    \verbatim
    flap
    {
        type            affineMotionDisplacement;
        origin          (1.0 -0.05 0);
        axis            (0 0 -1);
        angle           table ((0 0) (1 30));
        translation     table ((0 (0 0 0)) (1 (0.1 -0.05 0)));
        scale           constant (1 1 1);
        value           uniform (0 0 0);
    }
    \endverbatim

    \table
        Property    | Description                       | Required | Default
        origin      | Centre of rotation and stretch at t = 0 | yes |
        axis        | Rotation axis                      | if angle |
        angle       | Rotation angle (degrees), Function1 | no  | 0
        scale       | Stretch factors along x y z, Function1 | no | (1 1 1)
        translation | Translation, Function1              | no  | (0 0 0)
        p0          | Patch points at the start (for restarts) | no | points
    \endtable

See also
    Foam::prescribedDisplacementPointPatchVectorField
    Foam::angularOscillatingDisplacementPointPatchVectorField
    Foam::Function1

SourceFiles
    affineMotionDisplacementPointPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef affineMotionDisplacementPointPatchVectorField_H
#define affineMotionDisplacementPointPatchVectorField_H

#include "prescribedDisplacementPointPatchVectorField.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
         Class affineMotionDisplacementPointPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class affineMotionDisplacementPointPatchVectorField
:
    public prescribedDisplacementPointPatchVectorField
{
    // Private data

        //- Centre of rotation and stretch at t = 0
        vector origin_;

        //- Rotation axis (unit)
        vector axis_;

        //- Rotation angle (degrees) against time
        autoPtr<Function1<scalar>> angle_;

        //- Stretch factors against time
        autoPtr<Function1<vector>> scale_;

        //- Translation against time
        autoPtr<Function1<vector>> translation_;


public:

    //- Runtime type information
    TypeName("affineMotionDisplacement");


    // Constructors

        //- Construct from patch and internal field
        affineMotionDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&
        );

        //- Construct from patch, internal field and dictionary
        affineMotionDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        affineMotionDisplacementPointPatchVectorField
        (
            const affineMotionDisplacementPointPatchVectorField&,
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const pointPatchFieldMapper&
        );

        //- Construct as copy setting internal field reference
        affineMotionDisplacementPointPatchVectorField
        (
            const affineMotionDisplacementPointPatchVectorField&,
            const DimensionedField<vector, pointMesh>&
        );

        #if !defined(OPENFOAM_ORG)
        //- Construct and return a clone
        virtual autoPtr<pointPatchField<vector>> clone() const
        {
            return autoPtr<pointPatchField<vector>>
            (
                new affineMotionDisplacementPointPatchVectorField(*this)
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
                new affineMotionDisplacementPointPatchVectorField(*this, iF)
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
