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

#include "affineMotionDisplacementPointPatchVectorField.H"
#include "pointPatchFields.H"
#include "addToRunTimeSelectionTable.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::affineMotionDisplacementPointPatchVectorField::
affineMotionDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF
)
:
    prescribedDisplacementPointPatchVectorField(p, iF),
    origin_(Zero),
    axis_(0, 0, 1),
    angle_(),
    scale_(),
    translation_()
{}


Foam::affineMotionDisplacementPointPatchVectorField::
affineMotionDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const dictionary& dict
)
:
    prescribedDisplacementPointPatchVectorField(p, iF, dict),
    origin_(foamCompat::get<vector>(dict, "origin")),
    axis_
    (
        dict.found("angle")
      ? foamCompat::get<vector>(dict, "axis")
      : vector(0, 0, 1)
    ),
    angle_(optionalFunction1<scalar>("angle", dimless, dict)),
    scale_(optionalFunction1<vector>("scale", dimless, dict)),
    translation_(optionalFunction1<vector>("translation", dimLength, dict))
{
    if (mag(axis_) < VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "axis " << axis_ << " of patch " << p.name()
            << " has zero length" << exit(FatalIOError);
    }
    axis_ /= mag(axis_);

    initialise(dict);
}


Foam::affineMotionDisplacementPointPatchVectorField::
affineMotionDisplacementPointPatchVectorField
(
    const affineMotionDisplacementPointPatchVectorField& ptf,
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const pointPatchFieldMapper& mapper
)
:
    prescribedDisplacementPointPatchVectorField(ptf, p, iF, mapper),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    angle_(cloneFunction1(ptf.angle_)),
    scale_(cloneFunction1(ptf.scale_)),
    translation_(cloneFunction1(ptf.translation_))
{}


Foam::affineMotionDisplacementPointPatchVectorField::
affineMotionDisplacementPointPatchVectorField
(
    const affineMotionDisplacementPointPatchVectorField& ptf,
    const DimensionedField<vector, pointMesh>& iF
)
:
    prescribedDisplacementPointPatchVectorField(ptf, iF),
    origin_(ptf.origin_),
    axis_(ptf.axis_),
    angle_(cloneFunction1(ptf.angle_)),
    scale_(cloneFunction1(ptf.scale_)),
    translation_(cloneFunction1(ptf.translation_))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::affineMotionDisplacementPointPatchVectorField::displacement
(
    const pointField& x0,
    const scalar t
) const
{
    tmp<vectorField> tx(x0 - origin_);
    vectorField& x = tx.ref();

    if (scale_.valid())
    {
        const vector s(scale_->value(t));
        x = cmptMultiply(x, s);
    }

    if (angle_.valid())
    {
        // Rodrigues
        const scalar a = degToRad(angle_->value(t));
        const scalar c = cos(a), s = sin(a);
        x = x*c + (axis_ ^ x)*s + (axis_ & x)*(1 - c)*axis_;
    }

    x += origin_;

    if (translation_.valid())
    {
        x += translation_->value(t);
    }

    x -= x0;
    return tx;
}


void Foam::affineMotionDisplacementPointPatchVectorField::write
(
    Ostream& os
) const
{
    pointPatchField<vector>::write(os);
    foamCompat::writeEntry(os, "origin", origin_);
    if (angle_.valid())
    {
        foamCompat::writeEntry(os, "axis", axis_);
        foamCompat::writeFunction1(os, angle_());
    }
    if (scale_.valid())
    {
        foamCompat::writeFunction1(os, scale_());
    }
    if (translation_.valid())
    {
        foamCompat::writeFunction1(os, translation_());
    }
    prescribedDisplacementPointPatchVectorField::write(os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePointPatchTypeField
    (
        pointPatchVectorField,
        affineMotionDisplacementPointPatchVectorField
    );
}

// ************************************************************************* //
