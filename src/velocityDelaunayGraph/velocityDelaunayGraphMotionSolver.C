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

#include "velocityDelaunayGraphMotionSolver.H"
#include "foamCompat.H"
#include "addToRunTimeSelectionTable.H"
#include "fixedValuePointPatchFields.H"
#include "valuePointPatchFields.H"
#include "IStringStream.H"
#include "OStringStream.H"

#if !defined(OPENFOAM_ORG)

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    // Selected by velocityVectorDelaunayGraphMotionSolver::New, which
    // takes the cases with pointMotionU itself
    defineTypeNameAndDebug(velocityDelaunayGraphMotionSolver, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The field of the case: <base> (a vector; pointMotionU only), or the one
//  of <base>x, y, z that exists (its component in cmpt), in the mesh's
//  time
Foam::word inputName
(
    const Foam::polyMesh& mesh,
    const Foam::word& base,
    Foam::direction& cmpt
)
{
    using namespace Foam;

    const word time(mesh.time().timeName());
    auto io = [&](const word& name)
    {
        return IOobject(name, time, mesh, IOobject::MUST_READ);
    };

    const bool velocity = (base == "pointMotionU");
    if (velocity && velocityDelaunayGraphMotionSolver::vectorVelocity(mesh))
    {
        cmpt = vector::nComponents;
        return base;
    }

    DynamicList<word> found;
    const char* names[] = {"x", "y", "z"};
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (io(base + names[d]).typeHeaderOk<pointScalarField>(true))
        {
            found.append(base + names[d]);
            cmpt = d;
        }
    }

    if (found.size() != 1)
    {
        FatalErrorInFunction
            << (
                   velocity
                 ? "velocityDelaunayGraph moves the mesh with the boundary "
                   "velocity of OpenFOAM's velocity solvers: it needs "
                   "pointMotionU (velocityLaplacian) or one of pointMotionUx, "
                   "pointMotionUy, pointMotionUz (velocityComponentLaplacian)"
                 : "displacementComponentDelaunayGraph moves the mesh with "
                   "the boundary displacement of one component, as "
                   "displacementComponentLaplacian: it needs one of "
                   "pointDisplacementx, pointDisplacementy, "
                   "pointDisplacementz"
               )
            << " in " << mesh.time().timePath() << ", and found "
            << flatOutput(found) << ". For a case with pointDisplacement use "
            << "displacementDelaunayGraph." << exit(FatalError);
    }
    return found[0];
}


//- A patch condition of the displacement for the velocity condition ppf:
//  fixedValue where the velocity prescribes a value, else the velocity's
//  own condition (slip, fixedNormalSlip, zeroGradient, wedge, ...) without
//  its values
template<class Type>
void displacementCondition
(
    const Foam::pointPatchField<Type>& ppf,
    Foam::Ostream& os
)
{
    using namespace Foam;

    os  << ppf.patch().name() << nl << token::BEGIN_BLOCK << nl;
    if (isA<valuePointPatchField<Type>>(ppf))
    {
        os  << "type fixedValue; value uniform (0 0 0);" << nl;
    }
    else
    {
        OStringStream written;
        ppf.write(written);
        IStringStream is(written.str());
        dictionary dict(is);
        dict.remove("value");
        dict.write(os, false);
    }
    os  << token::END_BLOCK << nl;
}


template<class Type>
Foam::tmp<Foam::pointVectorField> displacementOf
(
    const Foam::polyMesh& mesh,
    const Foam::word& name
)
{
    using namespace Foam;

    // The velocity as read, not registered: its conditions' types
    const GeometricField<Type, pointPatchField, pointMesh> U
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        ),
        pointMesh::New(mesh)
    );

    OStringStream os;
    os  << "dimensions [0 1 0 0 0 0 0];" << nl
        << "internalField uniform (0 0 0);" << nl
        << "boundaryField" << nl << token::BEGIN_BLOCK << nl;
    for (const pointPatchField<Type>& ppf : U.boundaryField())
    {
        displacementCondition(ppf, os);
    }
    os  << token::END_BLOCK << nl;

    IStringStream is(os.str());
    const dictionary dict(is);

    return tmp<pointVectorField>::New
    (
        IOobject
        (
            "pointDisplacement",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        pointMesh::New(mesh),
        dict
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::pointVectorField>
Foam::velocityDelaunayGraphMotionSolver::initialDisplacement
(
    const polyMesh& mesh,
    const word& base
)
{
    direction cmpt = 0;
    const word name(inputName(mesh, base, cmpt));

    tmp<pointVectorField> tD
    (
        cmpt == vector::nComponents
      ? displacementOf<vector>(mesh, name)
      : displacementOf<scalar>(mesh, name)
    );
    pointVectorField& D = tD.ref();

    // Where the mesh is now: a restart continues the trajectory
    const pointIOField points0(points0MotionSolver::points0IO(mesh));
    D.primitiveFieldRef() = mesh.points() - points0;
    for (pointPatchField<vector>& ppf : D.boundaryFieldRef())
    {
        if (isA<fixedValuePointPatchField<vector>>(ppf))
        {
            refCast<fixedValuePointPatchField<vector>>(ppf) ==
                vectorField(D.primitiveField(), ppf.patch().meshPoints());
        }
    }
    return tD;
}


Foam::tmp<Foam::vectorField>
Foam::velocityDelaunayGraphMotionSolver::patchVelocity
(
    const label patchi
) const
{
    if (velocity_)
    {
        return refCast<const valuePointPatchField<vector>>
        (
            velocity_->boundaryField()[patchi]
        );
    }

    const scalarField& Uc = refCast<const valuePointPatchField<scalar>>
    (
        pointMotionUc_->boundaryField()[patchi]
    );
    tmp<vectorField> tU(new vectorField(Uc.size(), Zero));
    tU.ref().replace(component_, Uc);
    return tU;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::velocityDelaunayGraphMotionSolver::velocityDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    velocityDelaunayGraphMotionSolver(mesh, dict, "pointMotionU")
{}


Foam::velocityDelaunayGraphMotionSolver::velocityDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict,
    const word& base,
    pointVectorField* velocity
)
:
    displacementDelaunayGraphMotionSolver
    (
        mesh,
        dict,
        initialDisplacement(mesh, base)(),
        pointIOField(points0MotionSolver::points0IO(mesh))
    ),
    velocity_(velocity),
    integrate_(base == "pointMotionU"),
    component_(vector::nComponents),
    timeIndex_(mesh.time().timeIndex())
{
    const word name(inputName(mesh, base, component_));
    const IOobject io
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );
    if (component_ == vector::nComponents)
    {
        if (!velocity_)
        {
            pointMotionU_.reset
            (
                new pointVectorField(io, pointMesh::New(mesh))
            );
            velocity_ = pointMotionU_.get();
        }
    }
    else
    {
        pointMotionUc_.reset(new pointScalarField(io, pointMesh::New(mesh)));
    }

    // Named as the case selected it (the component solver is one of these)
    const word solverName
    (
        foamCompat::getOrDefault<word>
        (
            dict, "motionSolver",
            foamCompat::getOrDefault<word>(dict, "solver", typeName)
        )
    );
    Info<< solverName << ": the displacement "
        << (integrate_ ? "integrated from " : "of ") << name
        << " on the patches where it is prescribed" << endl;
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::velocityDelaunayGraphMotionSolver::~velocityDelaunayGraphMotionSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::velocityDelaunayGraphMotionSolver::vectorVelocity
(
    const polyMesh& mesh
)
{
    return
        IOobject
        (
            "pointMotionU",
            mesh.time().timeName(),
            mesh,
            IOobject::MUST_READ
        ).typeHeaderOk<pointVectorField>(true);
}


void Foam::velocityDelaunayGraphMotionSolver::solve()
{
    // A velocity at each call, as the velocity solvers move the points
    // (once a step, or at each outer corrector that moves the mesh: the
    // interface-tracking meshes set each corrector's velocity): its
    // conditions at the new time, times the step. A displacement once a
    // step
    if (integrate_ || timeIndex_ != time().timeIndex())
    {
        timeIndex_ = time().timeIndex();

        if (velocity_)
        {
            velocity_->correctBoundaryConditions();
        }
        else
        {
            pointMotionUc_->correctBoundaryConditions();
        }

        // A velocity: the step's displacement; a displacement: itself
        const scalar deltaT = time().deltaTValue();
        for (pointPatchField<vector>& ppf : pointDisplacement().boundaryFieldRef())
        {
            if (isA<fixedValuePointPatchField<vector>>(ppf))
            {
                fixedValuePointPatchField<vector>& D =
                    refCast<fixedValuePointPatchField<vector>>(ppf);
                const label patchi = ppf.patch().index();
                if (integrate_)
                {
                    D == D + deltaT*patchVelocity(patchi);
                }
                else
                {
                    D == patchVelocity(patchi);
                }
            }
        }
    }

    displacementDelaunayGraphMotionSolver::solve();
}


#endif // !OPENFOAM_ORG


// ************************************************************************* //
