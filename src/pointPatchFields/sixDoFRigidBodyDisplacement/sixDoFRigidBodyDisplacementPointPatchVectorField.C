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

// The Foundation's only: ESI's OpenFOAM has its own in sixDoFRigidBodyMotion
#if defined(OPENFOAM_ORG)

#include "sixDoFRigidBodyDisplacementPointPatchVectorField.H"
#include "pointPatchFields.H"
#include "addToRunTimeSelectionTable.H"
#include "Time.H"
#include "polyMesh.H"
#include "uniformDimensionedFields.H"
#include "forces.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace Foam
{
    // The entries of sixDoFRigidBodyMotionState
    static const wordList sixDoFStateKeys
    {
        "centreOfRotation", "orientation", "velocity", "acceleration",
        "angularMomentum", "torque"
    };
}


Foam::dictionary
Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::bodyEntries
(
    const dictionary& dict
)
{
    dictionary body(dict);
    for (const char* key : {"type", "value", "p0", "rho", "rhoInf", "g"})
    {
        body.remove(key);
    }
    // As the motion reads them, so that a state's 'orientation' is not
    // taken for the initial one on a restart
    if (!body.found("initialCentreOfMass"))
    {
        body.add
        (
            "initialCentreOfMass",
            foamCompat::get<vector>(dict, "centreOfMass")
        );
    }
    if (!body.found("initialOrientation"))
    {
        body.add
        (
            "initialOrientation",
            dict.lookupOrDefault<tensor>("orientation", tensor::I)
        );
    }
    for (const word& key : sixDoFStateKeys)
    {
        body.remove(key);
    }
    return body;
}


Foam::dictionary
Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::stateOf
(
    const sixDoFRigidBodyMotion& motion
)
{
    dictionary state;
    motion.state().write(state);
    return state;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::
sixDoFRigidBodyDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF
)
:
    prescribedDisplacementPointPatchVectorField(p, iF),
    body_(),
    motion_(),
    rhoInf_(1),
    rhoName_("rho"),
    lookupGravity_(-1),
    g_(Zero),
    curTimeIndex_(-1)
{}


Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::
sixDoFRigidBodyDisplacementPointPatchVectorField
(
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const dictionary& dict
)
:
    prescribedDisplacementPointPatchVectorField(p, iF, dict),
    body_(bodyEntries(dict)),
    // The state: the initial one given, or the one written at a restart
    motion_(body_, dict),
    rhoInf_(1),
    rhoName_(dict.lookupOrDefault<word>("rho", "rho")),
    lookupGravity_(-1),
    g_(Zero),
    curTimeIndex_(-1)
{
    if (rhoName_ == "rhoInf")
    {
        rhoInf_ = foamCompat::get<scalar>(dict, "rhoInf");
    }
    if (dict.found("g"))
    {
        g_ = foamCompat::get<vector>(dict, "g");
        lookupGravity_ = -2;
    }
    initialise(dict);
}


Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::
sixDoFRigidBodyDisplacementPointPatchVectorField
(
    const sixDoFRigidBodyDisplacementPointPatchVectorField& ptf,
    const pointPatch& p,
    const DimensionedField<vector, pointMesh>& iF,
    const pointPatchFieldMapper& mapper
)
:
    prescribedDisplacementPointPatchVectorField(ptf, p, iF, mapper),
    body_(ptf.body_),
    motion_(body_, stateOf(ptf.motion_)),
    rhoInf_(ptf.rhoInf_),
    rhoName_(ptf.rhoName_),
    lookupGravity_(ptf.lookupGravity_),
    g_(ptf.g_),
    curTimeIndex_(-1)
{}


Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::
sixDoFRigidBodyDisplacementPointPatchVectorField
(
    const sixDoFRigidBodyDisplacementPointPatchVectorField& ptf,
    const DimensionedField<vector, pointMesh>& iF
)
:
    prescribedDisplacementPointPatchVectorField(ptf, iF),
    body_(ptf.body_),
    motion_(body_, stateOf(ptf.motion_)),
    rhoInf_(ptf.rhoInf_),
    rhoName_(ptf.rhoName_),
    lookupGravity_(ptf.lookupGravity_),
    g_(ptf.g_),
    curTimeIndex_(-1)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::displacement
(
    const pointField& x0,
    scalar
) const
{
    // transform(point): the one form that 12, 13 and 14 all have
    tmp<vectorField> td(new vectorField(x0.size()));
    vectorField& d = td.ref();
    forAll(x0, i)
    {
        d[i] = motion_.transform(x0[i]) - x0[i];
    }
    return td;
}


void Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::updateCoeffs()
{
    if (this->updated())
    {
        return;
    }

    const polyMesh& mesh = this->internalField().mesh()();
    const Time& t = mesh.time();

    if (lookupGravity_ < 0)
    {
        if (mesh.foundObject<uniformDimensionedVectorField>("g"))
        {
            if (lookupGravity_ == -2)
            {
                FatalErrorInFunction
                    << "Patch " << this->patch().name() << ": g is given "
                    << "in this condition and in constant/g. Remove one "
                    << "(they could disagree)" << exit(FatalError);
            }
            lookupGravity_ = 1;
        }
        else
        {
            lookupGravity_ = 0;
        }
    }
    if (lookupGravity_ == 1)
    {
        g_ = mesh.lookupObject<uniformDimensionedVectorField>("g").value();
    }

    // The first call of a time step starts from the step's start; later
    // ones (outer correctors) iterate on it
    bool firstIter = false;
    if (curTimeIndex_ != t.timeIndex())
    {
        motion_.newTime();
        curTimeIndex_ = t.timeIndex();
        firstIter = true;
    }

    // The forces on the patch at its current position
    dictionary forcesDict;
    forcesDict.add("type", functionObjects::forces::typeName);
    forcesDict.add("patches", wordList(1, this->patch().name()));
    forcesDict.add("rhoInf", rhoInf_);
    forcesDict.add("rho", rhoName_);
    forcesDict.add("CofR", motion_.centreOfRotation());
    functionObjects::forces f
    (
        functionObjects::forces::typeName,
        mesh,
        forcesDict
    );
    f.calcForcesMoments();

    motion_.update
    (
        firstIter,
        f.forceEff() + motion_.mass()*g_,
        f.momentEff() + motion_.mass()*(motion_.momentArm() ^ g_),
        t.deltaTValue(),
        t.deltaT0Value()
    );

    prescribedDisplacementPointPatchVectorField::updateCoeffs();
}


void Foam::sixDoFRigidBodyDisplacementPointPatchVectorField::write
(
    Ostream& os
) const
{
    pointPatchField<vector>::write(os);
    foamCompat::writeEntry(os, "rho", rhoName_);
    if (rhoName_ == "rhoInf")
    {
        foamCompat::writeEntry(os, "rhoInf", rhoInf_);
    }
    if (lookupGravity_ == 0 || lookupGravity_ == -2)
    {
        foamCompat::writeEntry(os, "g", g_);
    }
    // The body's entries as given, then its current state
    for (const entry& e : body_)
    {
        os << e;
    }
    motion_.state().write(os);
    prescribedDisplacementPointPatchVectorField::write(os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePointPatchTypeField
    (
        pointPatchVectorField,
        sixDoFRigidBodyDisplacementPointPatchVectorField
    );
}

#endif

// ************************************************************************* //
