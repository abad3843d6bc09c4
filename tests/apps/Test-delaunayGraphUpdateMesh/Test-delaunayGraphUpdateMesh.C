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

Application
    Test-delaunayGraphUpdateMesh

Description
    A topology change under the motion solver of constant/dynamicMeshDict:
    move the mesh one time step, renumber its points and cells with
    polyTopoChange (a mapPolyMesh like any refinement's), pass the map to
    the solver's updateMesh, and solve the same time again. The solver must
    rebuild its graph and control set on the new numbering: every point
    must land where its old self did. Exits non-zero otherwise.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "motionSolver.H"
#include "polyTopoChange.H"
#include "mapPolyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    autoPtr<motionSolver> solver(motionSolver::New(mesh));

    ++runTime;
    Info<< "Time = " << runTime.timeName() << nl << endl;

    const pointField before(solver->newPoints());

    // Renumber points and cells: a topology change whose map every
    // point-indexed structure must follow
    polyTopoChange meshMod(mesh);
    autoPtr<mapPolyMesh> map = meshMod.changeMesh(mesh, false, true, true, true);
    mesh.updateMesh(map());
    solver->updateMesh(map());

    const labelList& pointMap = map().pointMap();
    label nMoved = 0;
    forAll(pointMap, pointi)
    {
        nMoved += (pointMap[pointi] != pointi);
    }
    Info<< "Renumbered " << returnReduce(nMoved, sumOp<label>())
        << " of " << returnReduce(pointMap.size(), sumOp<label>())
        << " points" << endl;

    const pointField after(solver->newPoints());

    scalar maxErr = 0;
    forAll(after, pointi)
    {
        maxErr = max(maxErr, mag(after[pointi] - before[pointMap[pointi]]));
    }
    reduce(maxErr, maxOp<scalar>());

    const scalar size = gMax(mag(before));
    Info<< "Largest difference from the points before the change: "
        << maxErr << " (domain size " << size << ")" << endl;

    if (nMoved == 0 || maxErr > 1e-12*size)
    {
        Info<< "FAILED" << endl;
        return 1;
    }

    Info<< "OK" << nl << "End" << endl;
    return 0;
}


// ************************************************************************* //
