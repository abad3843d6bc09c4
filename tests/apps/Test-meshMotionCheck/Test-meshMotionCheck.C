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
    Test-meshMotionCheck

Description
    meshMotionCheck against polyMesh::checkMeshMotion: random perturbations
    of a random third of the points, from harmless to tangling (a fraction
    of each point's shortest edge), checked on the whole mesh, on all cells
    as a subset and on the cells that hold a perturbed point. All must
    decide alike every time, and both outcomes must occur. Exits non-zero
    otherwise. Prints the cell types and how many cells took the exact
    path.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "meshMotionCheck.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const pointField& p0 = mesh.points();
    const edgeList& edges = mesh.edges();
    scalarField hMin(mesh.nPoints(), GREAT);
    for (const edge& e : edges)
    {
        const scalar l = e.mag(p0);
        hMin[e.start()] = min(hMin[e.start()], l);
        hMin[e.end()] = min(hMin[e.end()], l);
    }

    const meshMotionCheck check(mesh);
    Info<< "Cells " << mesh.nCells() << ", tetrahedra decided from their "
        << "points " << check.nFast() << endl;
    Random rnd(1234);
    label nAgree = 0, nValid = 0, nInvalid = 0, nDisagree = 0;
    label nExact = 0;
    for
    (
        const scalar amplitude
      : {0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.5}
    )
    {
        for (label trial = 0; trial < 8; ++trial)
        {
            pointField p(p0);
            bitSet moved(mesh.nPoints());
            forAll(p, pointi)
            {
                if (rnd.sample01<scalar>() < 1.0/3.0)
                {
                    vector d(rnd.sample01<vector>() - vector::uniform(0.5));
                    p[pointi] += amplitude*hMin[pointi]*d/(mag(d) + VSMALL);
                    moved.set(pointi);
                }
            }
            bitSet cells(mesh.nCells());
            forAll(mesh.cellPoints(), celli)
            {
                for (const label pointi : mesh.cellPoints()[celli])
                {
                    if (moved.test(pointi))
                    {
                        cells.set(celli);
                        break;
                    }
                }
            }

            const bool whole = mesh.checkMeshMotion(p, false);
            const bool some = check.invalid(p, cells);
            const bool all = check.invalid(p, bitSet(mesh.nCells(), true));
            const bool mine = check.invalid(p);
            nExact += check.nExact();
            if (whole == some && whole == all && whole == mine)
            {
                ++nAgree;
            }
            else
            {
                ++nDisagree;
                Info<< "Disagree at amplitude " << amplitude << " trial "
                    << trial << ": checkMeshMotion " << whole
                    << ", meshMotionCheck on the moved cells " << some
                    << ", on all " << all << ", on the mesh " << mine
                    << endl;
            }
            (whole ? nInvalid : nValid) += 1;
        }
    }

    Info<< "Agree " << nAgree << ", disagree " << nDisagree << "; "
        << nValid << " valid, " << nInvalid << " invalid; cells on the "
        << "exact path " << nExact/max(nAgree + nDisagree, 1)
        << " a perturbation" << endl;

    if (nDisagree || !nValid || !nInvalid)
    {
        Info<< "FAILED" << endl;
        return 1;
    }

    Info<< "OK" << nl << "End" << endl;
    return 0;
}


// ************************************************************************* //
