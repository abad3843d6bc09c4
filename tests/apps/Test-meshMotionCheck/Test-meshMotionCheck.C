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
    as a subset and on the cells that hold a perturbed point, and by the
    exact path alone (no margin test); then rigid motions (a random turn
    and shift) with noise on every point, each with a fresh reference; then
    a twist in 40 steps, the reference following the accepted steps. All
    must decide alike every time, both outcomes must occur, every cell the
    margin test passes must pass the exact path, nearly all cells (90 %)
    of a noise-free rigid motion must pass the margin test and the twist
    must move the reference; and with the allowed residuals a hundred
    times too large, the exact path must catch invalid cells the margin
    test passed (the check above could fail). Exits non-zero otherwise. Prints the cell
    types and how many cells took the exact path and passed the margin
    test.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "meshMotionCheckTest.H"
#include "Random.H"
#include "quaternion.H"
#include "unitConversion.H"
#include "boundBox.H"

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
        << "points " << meshMotionCheckTest::nFast(check)
        << ", with the margin test " << meshMotionCheckTest::nMarginCells(check)
        << endl;

    // The exact path alone: the cells the margin test passes must pass it
    meshMotionCheck exactOnly(mesh);
    meshMotionCheckTest::marginTest(exactOnly, false);

    label nAgree = 0, nValid = 0, nInvalid = 0, nDisagree = 0;
    label nExact = 0, nPassed = 0, nWrongPass = 0;

    // One set of new points: every check decides as checkMeshMotion, and
    // the margin test of checker passes only cells the exact path passes
    auto decide = [&]
    (
        const meshMotionCheck& checker,
        const pointField& p,
        const bitSet& cells,
        const word& what
    )
    {
        const bool whole = mesh.checkMeshMotion(p, false);
        const bool some = checker.invalid(p, cells);
        const bool all = checker.invalid(p, bitSet(mesh.nCells(), true));
        const bool exact = exactOnly.invalid(p);
        bitSet passed(mesh.nCells());
        meshMotionCheckTest::marginPassedCells(checker, p, passed);
        const label n = returnReduce(label(passed.count()), sumOp<label>());
        const bool wrong = exactOnly.invalid(p, passed);
        const bool mine = checker.invalid(p);
        nExact += checker.nExact();
        nPassed += n;
        if (wrong)
        {
            ++nWrongPass;
            Info<< "The margin test passed an invalid cell: " << what
                << endl;
        }
        if (whole == some && whole == all && whole == mine && whole == exact)
        {
            ++nAgree;
        }
        else
        {
            ++nDisagree;
            Info<< "Disagree at " << what << ": checkMeshMotion " << whole
                << ", meshMotionCheck on the moved cells " << some
                << ", on all " << all << ", on the mesh " << mine
                << ", exact path only " << exact << endl;
        }
        (whole ? nInvalid : nValid) += 1;
        return n;
    };

    // Random perturbations of a third of the points
    Random rnd(1234);
    for
    (
        const scalar amplitude
      : {0.005, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.5}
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
            decide
            (
                check, p, cells,
                "amplitude " + name(amplitude) + " trial " + name(trial)
            );
        }
    }

    // Rigid motions (turned about a random axis and point, moved), with
    // noise on every point: a turned cell passes the margin test as well
    // as one at rest, so without noise nearly all of them pass
    const boundBox bb(p0, true);
    Random rigid(4321);
    const label nMargin =
        returnReduce
        (
            meshMotionCheckTest::nMarginCells(check), sumOp<label>()
        );
    label nRigidPassed = 0, nRigid = 0;
    for (label trial = 0; trial < 6; ++trial)
    {
        const vector axis(rigid.sample01<vector>() - vector::uniform(0.5));
        const scalar angle = degToRad(10 + 160*rigid.sample01<scalar>());
        const point centre =
            bb.min() + cmptMultiply(rigid.sample01<vector>(), bb.span());
        const vector shift = bb.mag()*rigid.sample01<vector>();
        const tensor R = quaternion(axis/mag(axis), angle).R();
        for (const scalar noise : {0.0, 0.002, 0.01, 0.03})
        {
            const meshMotionCheck fresh(mesh);
            pointField p(p0);
            forAll(p, pointi)
            {
                vector d(rnd.sample01<vector>() - vector::uniform(0.5));
                p[pointi] =
                    centre + shift + (R & (p0[pointi] - centre))
                  + noise*hMin[pointi]*d/(mag(d) + VSMALL);
            }
            const label n = decide
            (
                fresh, p, bitSet(mesh.nCells(), true),
                "rigid motion " + name(trial) + " noise " + name(noise)
            );
            if (noise == 0)
            {
                nRigidPassed += n;
                nRigid += nMargin;
            }
        }
    }

    // A sequence: the mesh twisted about z, more at larger x, in 40
    // steps to 80 deg; the reference moves as cells fail the test
    const meshMotionCheck stepped(mesh);
    for (label step = 1; step <= 40; ++step)
    {
        pointField p(p0);
        forAll(p, pointi)
        {
            const vector r = p0[pointi] - bb.centre();
            const scalar angle = degToRad(2.0*step)
               *(p0[pointi].x() - bb.min().x())/(bb.span().x() + VSMALL);
            const scalar c = std::cos(angle), s = std::sin(angle);
            p[pointi] = bb.centre()
              + vector(c*r.x() - s*r.y(), s*r.x() + c*r.y(), r.z());
        }
        decide
        (
            stepped, p, bitSet(mesh.nCells(), true),
            "twist step " + name(step)
        );
    }
    const label nMoves =
        returnReduce
        (
            meshMotionCheckTest::nReferenceMoves(stepped), maxOp<label>()
        );

    // The check of the passed cells has teeth: with the residuals allowed
    // a hundred times too large, the margin test passes invalid cells
    // that the exact path catches
    label nCaught = 0;
    {
        meshMotionCheck loose(mesh);
        meshMotionCheckTest::marginScale(loose, 100);
        Random rnd2(99);
        for (const scalar amplitude : {0.3, 0.6, 1.0})
        {
            for (label trial = 0; trial < 4; ++trial)
            {
                pointField p(p0);
                forAll(p, pointi)
                {
                    vector d(rnd2.sample01<vector>() - vector::uniform(0.5));
                    p[pointi] += amplitude*hMin[pointi]*d/(mag(d) + VSMALL);
                }
                bitSet passed(mesh.nCells());
                meshMotionCheckTest::marginPassedCells(loose, p, passed);
                nCaught += exactOnly.invalid(p, passed);
            }
        }
    }

    const label nTrials = max(nAgree + nDisagree, 1);
    Info<< "Agree " << nAgree << ", disagree " << nDisagree << "; "
        << nValid << " valid, " << nInvalid << " invalid; cells on the "
        << "exact path " << nExact/nTrials << " a perturbation" << endl;
    Info<< "Margin test: " << nMargin << " cells, " << nPassed/nTrials
        << " passed a perturbation, none invalid: " << (nWrongPass == 0)
        << "; rigid motions passed " << nRigidPassed << " of " << nRigid
        << "; twist: the reference moved " << nMoves << " times; "
        << "allowed 100 times too much, it passed invalid cells in "
        << nCaught << " of 12 tangling perturbations" << endl;

    if (nDisagree || !nValid || !nInvalid || nWrongPass)
    {
        Info<< "FAILED" << endl;
        return 1;
    }
    if (nMargin && (nRigidPassed < 0.9*nRigid || nMoves < 1 || !nCaught))
    {
        Info<< "FAILED: the margin test passed too few cells of a rigid "
            << "motion, never moved its reference, or the exact path "
            << "caught no cell of a bound a hundred times too loose"
            << endl;
        return 1;
    }

    Info<< "OK" << nl << "End" << endl;
    return 0;
}


// ************************************************************************* //
