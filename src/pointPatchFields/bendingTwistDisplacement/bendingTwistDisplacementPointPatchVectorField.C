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

#include "bendingTwistDisplacementPointPatchVectorField.H"
#include "pointPatchFields.H"
#include "addToRunTimeSelectionTable.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bendingTwistDisplacementPointPatchVectorField::
bendingTwistDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF
)
:
    prescribedDisplacementPointPatchVectorField(p, iF),
    origin_(Zero),
    spanDir_(0, 0, 1),
    bendDir_(0, 1, 0),
    span_(1),
    twist_(),
    tipDisplacement_(),
    twistExponent_(1),
    bendingExponent_(2)
{}


Foam::bendingTwistDisplacementPointPatchVectorField::
bendingTwistDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const dictionary& dict
)
:
    prescribedDisplacementPointPatchVectorField(p, iF, dict),
    origin_(foamCompat::get<vector>(dict, "origin")),
    spanDir_(foamCompat::get<vector>(dict, "spanDirection")),
    bendDir_(foamCompat::get<vector>(dict, "bendingDirection")),
    span_(foamCompat::get<scalar>(dict, "span")),
    twist_(optionalFunction1<scalar>("twist", dimless, dict)),
    tipDisplacement_
    (
        optionalFunction1<scalar>("tipDisplacement", dimLength, dict)
    ),
    twistExponent_
    (
        foamCompat::getOrDefault<scalar>(dict, "twistExponent", 1)
    ),
    bendingExponent_
    (
        foamCompat::getOrDefault<scalar>(dict, "bendingExponent", 2)
    )
{
    spanDir_ /= mag(spanDir_) + VSMALL;
    bendDir_ -= (bendDir_ & spanDir_)*spanDir_;

    if (mag(spanDir_) < 0.5 || mag(bendDir_) < SMALL || span_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Patch " << p.name() << ": spanDirection and "
            << "bendingDirection must be non-zero and not parallel, and "
            << "span positive (span " << span_ << ")" << exit(FatalIOError);
    }
    bendDir_ /= mag(bendDir_);

    initialise(dict);
}


Foam::bendingTwistDisplacementPointPatchVectorField::
bendingTwistDisplacementPointPatchVectorField
(
    const bendingTwistDisplacementPointPatchVectorField& ptf,
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const pointPatchFieldMapper& mapper
)
:
    prescribedDisplacementPointPatchVectorField(ptf, p, iF, mapper),
    origin_(ptf.origin_),
    spanDir_(ptf.spanDir_),
    bendDir_(ptf.bendDir_),
    span_(ptf.span_),
    twist_(cloneFunction1(ptf.twist_)),
    tipDisplacement_(cloneFunction1(ptf.tipDisplacement_)),
    twistExponent_(ptf.twistExponent_),
    bendingExponent_(ptf.bendingExponent_)
{}


Foam::bendingTwistDisplacementPointPatchVectorField::
bendingTwistDisplacementPointPatchVectorField
(
    const bendingTwistDisplacementPointPatchVectorField& ptf,
    const DimensionedField<vector, pointMesh>& iF
)
:
    prescribedDisplacementPointPatchVectorField(ptf, iF),
    origin_(ptf.origin_),
    spanDir_(ptf.spanDir_),
    bendDir_(ptf.bendDir_),
    span_(ptf.span_),
    twist_(cloneFunction1(ptf.twist_)),
    tipDisplacement_(cloneFunction1(ptf.tipDisplacement_)),
    twistExponent_(ptf.twistExponent_),
    bendingExponent_(ptf.bendingExponent_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::bendingTwistDisplacementPointPatchVectorField::displacement
(
    const pointField& x0,
    const scalar t
) const
{
    const scalar tipTwist =
        twist_.valid() ? degToRad(twist_->value(t)) : scalar(0);
    const scalar tip =
        tipDisplacement_.valid() ? tipDisplacement_->value(t) : scalar(0);

    tmp<vectorField> td(new vectorField(x0.size()));
    vectorField& d = td.ref();

    forAll(x0, i)
    {
        const vector rel(x0[i] - origin_);
        const scalar sAlong = rel & spanDir_;
        const scalar s = min(max(sAlong/span_, scalar(0)), scalar(1));

        // Twist about the span axis
        const vector r(rel - sAlong*spanDir_);
        const scalar a = tipTwist*pow(s, twistExponent_);
        const vector rTwisted
        (
            r*cos(a) + (spanDir_ ^ r)*sin(a)
        );

        d[i] = (rTwisted - r) + tip*pow(s, bendingExponent_)*bendDir_;
    }

    return td;
}


void Foam::bendingTwistDisplacementPointPatchVectorField::write
(
    Ostream& os
) const
{
    pointPatchField<vector>::write(os);
    foamCompat::writeEntry(os, "origin", origin_);
    foamCompat::writeEntry(os, "spanDirection", spanDir_);
    foamCompat::writeEntry(os, "bendingDirection", bendDir_);
    foamCompat::writeEntry(os, "span", span_);
    if (twist_.valid())
    {
        foamCompat::writeFunction1(os, twist_());
    }
    if (tipDisplacement_.valid())
    {
        foamCompat::writeFunction1(os, tipDisplacement_());
    }
    foamCompat::writeEntry(os, "twistExponent", twistExponent_);
    foamCompat::writeEntry(os, "bendingExponent", bendingExponent_);
    prescribedDisplacementPointPatchVectorField::write(os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePointPatchTypeField
    (
        pointPatchVectorField,
        bendingTwistDisplacementPointPatchVectorField
    );
}

// ************************************************************************* //
