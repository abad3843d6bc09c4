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

#include "delaunayGraphUpdate.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(delaunayGraphUpdate, 0);
    defineRunTimeSelectionTable(delaunayGraphUpdate, components);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::delaunayGraphUpdate::delaunayGraphUpdate
(
    const delaunayGraphSpace& space,
    const delaunayGraphControls& controls,
    const pointField& points0,
    const Time& time,
    const graphWriter& writeGraph
)
:
    space_(space),
    controls_(controls),
    points0_(points0),
    time_(time),
    writeGraph_(writeGraph)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

void Foam::delaunayGraphUpdate::check
(
    const word& type,
    const dictionary& dict
)
{
    if (!componentsConstructorTablePtr_->found(type))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown graphUpdate " << type << " in " << dict.name()
            << nl << "    Valid graphUpdate types: "
            << flatOutput(componentsConstructorTablePtr_->sortedToc())
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::delaunayGraphUpdate> Foam::delaunayGraphUpdate::New
(
    const word& type,
    const delaunayGraphSpace& space,
    const delaunayGraphControls& controls,
    const pointField& points0,
    const Time& time,
    const graphWriter& writeGraph
)
{
    if (!componentsConstructorTablePtr_->found(type))
    {
        FatalErrorInFunction
            << "Unknown graphUpdate " << type << nl
            << "    Valid graphUpdate types: "
            << flatOutput(componentsConstructorTablePtr_->sortedToc())
            << exit(FatalError);
    }

    return (*componentsConstructorTablePtr_)[type]
    (
        space, controls, points0, time, writeGraph
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::locatedDelaunayGraph* Foam::delaunayGraphUpdate::rebuildWhole
(
    const vectorField&,
    delaunayGraph::motionStats&,
    const delaunayGraph::buildOptions&
)
{
    FatalErrorInFunction
        << "graphUpdate " << type() << " gave no repaired graph to rebuild"
        << abort(FatalError);
    return nullptr;
}


// ************************************************************************* //
