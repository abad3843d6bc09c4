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

#include "prescribedDisplacementPointPatchVectorField.H"
#include "Time.H"
#include "polyMesh.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::prescribedDisplacementPointPatchVectorField::
prescribedDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF
)
:
    fixedValuePointPatchField<vector>(p, iF),
    p0_(p.localPoints())
{}


Foam::prescribedDisplacementPointPatchVectorField::
prescribedDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const dictionary& dict
)
:
    fixedValuePointPatchField<vector>(p, iF, dict, false),
    p0_
    (
        dict.found("p0")
      ? pointField("p0", dict, p.size())
      : pointField(p.localPoints())
    )
{}


Foam::prescribedDisplacementPointPatchVectorField::
prescribedDisplacementPointPatchVectorField
(
    const prescribedDisplacementPointPatchVectorField& ptf,
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const pointPatchFieldMapper& mapper
)
:
    fixedValuePointPatchField<vector>(ptf, p, iF, mapper),
    p0_(foamCompat::mapField(ptf.p0_, mapper))
{}


Foam::prescribedDisplacementPointPatchVectorField::
prescribedDisplacementPointPatchVectorField
(
    const prescribedDisplacementPointPatchVectorField& ptf,
    const DimensionedField<vector, pointMesh>& iF
)
:
    fixedValuePointPatchField<vector>(ptf, iF),
    p0_(ptf.p0_)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::prescribedDisplacementPointPatchVectorField::initialise
(
    const dictionary& dict
)
{
    if (dict.found("value"))
    {
        // The Foundation's base read it already (12 to 14 read a value
        // given even where it is not required), and a list read twice
        // there is found moved out (a restart's nonuniform value)
        #if !defined(OPENFOAM_ORG)
        vectorField::operator=(vectorField("value", dict, p0_.size()));
        #endif
    }
    else
    {
        vectorField::operator=
        (
            displacement(p0_, this->internalField().mesh()().time().value())
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

#if defined(OPENFOAM_ORG)
void Foam::prescribedDisplacementPointPatchVectorField::map
(
    const pointPatchField<vector>& ptf,
    const fieldMapper& mapper
)
{
    fixedValuePointPatchField<vector>::map(ptf, mapper);
    mapper
    (
        p0_,
        refCast<const prescribedDisplacementPointPatchVectorField>(ptf).p0_
    );
}


void Foam::prescribedDisplacementPointPatchVectorField::reset
(
    const pointPatchField<vector>& ptf
)
{
    fixedValuePointPatchField<vector>::reset(ptf);
    p0_.reset
    (
        refCast<const prescribedDisplacementPointPatchVectorField>(ptf).p0_
    );
}
#else
void Foam::prescribedDisplacementPointPatchVectorField::autoMap
(
    const pointPatchFieldMapper& m
)
{
    fixedValuePointPatchField<vector>::autoMap(m);
    p0_.autoMap(m);
}


void Foam::prescribedDisplacementPointPatchVectorField::rmap
(
    const pointPatchField<vector>& ptf,
    const labelList& addr
)
{
    const prescribedDisplacementPointPatchVectorField& pptf =
        refCast<const prescribedDisplacementPointPatchVectorField>(ptf);

    fixedValuePointPatchField<vector>::rmap(pptf, addr);
    p0_.rmap(pptf.p0_, addr);
}
#endif


void Foam::prescribedDisplacementPointPatchVectorField::updateCoeffs()
{
    if (this->updated())
    {
        return;
    }

    vectorField::operator=
    (
        displacement(p0_, this->internalField().mesh()().time().value())
    );

    fixedValuePointPatchField<vector>::updateCoeffs();
}


void Foam::prescribedDisplacementPointPatchVectorField::write
(
    Ostream& os
) const
{
    foamCompat::writeFieldEntry(os, "p0", p0_);
    foamCompat::writeFieldEntry(os, "value", *this);
}


// ************************************************************************* //
