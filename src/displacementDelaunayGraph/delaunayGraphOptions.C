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

#include "delaunayGraphOptions.H"
#include "error.H"
#include "FlatOutput.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * Local Data * * * * * * * * * * * * * * * * //

namespace
{

using option = Foam::delaunayGraphOptions::option;

const option options[] =
{
    {
        "patches", "patch names or regular expressions", "",
        "the fixed-value patches",
        "the control patches (every non-constraint patch whose condition "
        "prescribes the displacement by default, and every overset patch "
        "that prescribes it): their points are the graph's vertices",
        false
    },
    {
        "graphUpdate", "fixed or everyStep", "fixed", "fixed",
        "fixed: one graph on points0, repaired or rebuilt only where it would "
        "invert; "
        "everyStep: rebuilt on the current configuration each step",
        false
    },
    {
        "mapping", "adaptive, barycentric or rotationAware", "adaptive",
        "adaptive",
        "barycentric: the paper's map; rotationAware: points near a body "
        "turn with it; adaptive: barycentric, and rotationAware for a step "
        "the mesh check refuses",
        false
    },
    {
        "checkMeshMotion", "bool", "true", "true",
        "check the moved mesh (polyMesh::checkMeshMotion's criteria) and "
        "sub-step a motion that would invert a cell",
        false
    },
    {
        "maxSubSteps", "0 to 20", "6", "6",
        "how many times a step may be halved (2^n sub-steps)",
        false
    },
    {
        "writeGraph", "bool", "false", "false",
        "write the graph as VTK: postProcessing/delaunayGraph/<time>",
        false
    },
    {
        "graphScale", "vector", "",
        "a directional diffusivity's, else (1 1 1)",
        "factors of x, y and z in which the graph is triangulated: below 1 "
        "joins points across that direction. Default: 1/sqrt(k) of a "
        "'diffusivity directional (k)' left in the case, else none",
        false
    },
    {
        "cornerPointPatches", "patch names or regular expressions", "()",
        "()",
        "patches in the graph by the corners of their bounding box only "
        "(a far field)",
        true
    },
    {
        "nearWall", "a scale from 0 (off) to 10", "2", "2",
        "points near a wall whose motion is not affine (a terrain, a "
        "deforming body) follow the wall's local rigid motion, fitted over "
        "3 scale times their distance from it and faded into the graph's "
        "map, so that the cells beside it turn with it; 0: the graph's map "
        "alone",
        true
    },
    {
        "mirrorSlipPatches", "bool", "true", "true",
        "the control points mirrored across the flat sliding patches that "
        "bound the mesh, so that these slide with the motion beside them",
        true
    },
    {
        "distributedGraph", "bool", "false", "false",
        "in a decomposed run each processor builds only the elements of the "
        "graph of all control points that hold its own points (the same "
        "elements, from its control points and those near them), not the "
        "whole graph; a step of a kept graph takes only the control "
        "points' values its share and the blend read (the halo) where no "
        "wall starts to deform and the hull stays at rest, any other step "
        "gathers all",
        true
    },
    {
        "graphPerRegion", "bool", "true", "true",
        "a mesh of disconnected regions (an overset mesh and its "
        "background; regions a cyclicAMI joins count as one), each with "
        "control patches of its own, moves each region by a graph of its "
        "own control points",
        true
    },
};

} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

const Foam::UList<Foam::delaunayGraphOptions::option>&
Foam::delaunayGraphOptions::all()
{
    static const UList<option> list
    (
        const_cast<option*>(options),
        label(sizeof(options)/sizeof(options[0]))
    );
    return list;
}


const Foam::delaunayGraphOptions::option&
Foam::delaunayGraphOptions::find(const word& name)
{
    for (const option& o : all())
    {
        if (name == o.name)
        {
            return o;
        }
    }
    FatalErrorInFunction
        << "No coefficient '" << name << "' in the list of options"
        << abort(FatalError);
    return all()[0];
}


Foam::wordList Foam::delaunayGraphOptions::names()
{
    wordList list(all().size());
    forAll(list, i)
    {
        list[i] = all()[i].name;
    }
    return list;
}


void Foam::delaunayGraphOptions::checkEntries
(
    const dictionary& dict,
    const UList<word>& extraEntries
)
{
    const wordList ours(names());
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if
        (
            foamCompat::found(ours, key)
         || foamCompat::found(extraEntries, key)
        )
        {
            continue;
        }

        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << key << "' in " << dict.name() << nl;
        if (key == "rotationAwareFallback")
        {
            FatalIOError
                << "    rotationAwareFallback is now a map of its own: "
                << "'mapping adaptive' (the default) for true, "
                << "'mapping barycentric' for false." << nl;
        }
        else if (key == "graphInversion")
        {
            FatalIOError
                << "    graphInversion is gone: a fixed graph whose "
                << "elements would invert sub-steps (the former subStep). "
                << "Remove the entry." << nl;
        }
        FatalIOError
            << "    Valid entries: " << flatOutput(ours);
        if (extraEntries.size())
        {
            FatalIOError<< " and " << flatOutput(extraEntries);
        }
        FatalIOError<< nl << nl;
        writeTable(FatalIOError);
        FatalIOError<< exit(FatalIOError);
    }
}


void Foam::delaunayGraphOptions::writeTable(Ostream& os)
{
    os  << "    | entry | values | default | what |" << nl
        << "    |---|---|---|---|" << nl;
    for (const option& o : all())
    {
        os  << "    | " << o.name << " | " << o.type << " | "
            << o.defaultText << " | " << (o.advanced ? "(advanced) " : "")
            << o.help << " |" << nl;
    }
}


// ************************************************************************* //
