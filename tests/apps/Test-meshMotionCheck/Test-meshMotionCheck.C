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
    exact path alone (no margin test, no processor face vouched for); the
    same with perturbations that are functions of the points' positions,
    so that a point shared by processors moves alike on each (as the
    solver's points do: processor faces can then be vouched for by the
    cells on both sides); each processor's points moved rigidly apart from
    the others' (invalid across their faces one way at least); the points
    of the cells with processor faces alone moved, alike on each side;
    then rigid motions (a random turn and shift) with noise on every point,
    each with a fresh reference; then a twist in 40 steps, the reference
    following the accepted steps. The cells with processor faces are
    checked as a subset too, against the exact path. All must decide alike
    every time, both outcomes must occur, every cell the margin test passes
    with its face neighbours must pass the exact path, nearly all cells
    (90 %) of a noise-free rigid motion must pass the margin test and the
    twist must move the reference; with the allowed residuals a hundred
    times too large, the exact path must catch invalid cells the margin
    test passed (the check above could fail); in a decomposed run some processor faces must be
    vouched for, and the processors apart, the cells with processor faces
    and (where some points are theirs alone) their points moved must each
    be invalid somewhere. Exits non-zero otherwise. Prints the cell types
    and how many cells took the exact path and passed the margin test.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "meshMotionCheckTest.H"
#include "Random.H"
#include "quaternion.H"
#include "unitConversion.H"
#include "boundBox.H"
#include "syncTools.H"
#include "processorPolyPatch.H"

#include <functional>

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
    // (and the cells with processor faces, nothing vouched for)
    meshMotionCheck exactOnly(mesh);
    meshMotionCheckTest::marginTest(exactOnly, false);
    meshMotionCheckTest::vouchTest(exactOnly, false);

    // The cells with processor faces: checked alone too, so that a wrong
    // vouch shows even where other cells are invalid
    bitSet processorCells(mesh.nCells());
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<processorPolyPatch>(pp))
        {
            for (const label celli : pp.faceCells())
            {
                processorCells.set(celli);
            }
        }
    }
    label nProcessorInvalid = 0, nVouched = 0;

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
        // Of them those whose face neighbours passed too: the test vouches
        // for a cell's own pyramids, and a face's orthogonality is the sum
        // of its two cells' (a passed cell beside a tangled one may fail
        // there)
        bitSet amongPassed(mesh.nCells());
        for (const label celli : passed)
        {
            bool all = true;
            for (const label other : mesh.cellCells()[celli])
            {
                all = all && passed.test(other);
            }
            amongPassed.set(celli, all);
        }
        const bool wrong = exactOnly.invalid(p, amongPassed);
        const bool processorSome = checker.invalid(p, processorCells);
        const bool processorExact = exactOnly.invalid(p, processorCells);
        nProcessorInvalid += processorExact;
        const bool mine = checker.invalid(p);
        // Each face counted on both its sides
        nVouched +=
            returnReduce
            (
                meshMotionCheckTest::nVouched(checker), sumOp<label>()
            )/2;
        nExact += checker.nExact();
        nPassed += n;
        if (wrong)
        {
            ++nWrongPass;
            Info<< "The margin test passed an invalid cell: " << what
                << endl;
        }
        if
        (
            whole == some && whole == all && whole == mine && whole == exact
         && processorSome == processorExact
        )
        {
            ++nAgree;
        }
        else
        {
            ++nDisagree;
            Info<< "Disagree at " << what << ": checkMeshMotion " << whole
                << ", meshMotionCheck on the moved cells " << some
                << ", on all " << all << ", on the mesh " << mine
                << ", exact path only " << exact << "; the cells with "
                << "processor faces " << processorSome << ", by the exact "
                << "path " << processorExact << endl;
        }
        (whole ? nInvalid : nValid) += 1;
        return n;
    };

    // The cells that hold a moved point
    auto cellsOf = [&](const bitSet& moved)
    {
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
        return cells;
    };

    // The points moved by amplitude h along the directions pick gives a
    // point (false: not moved), and those moved
    auto perturbed = [&]
    (
        const scalar amplitude,
        const scalarField& h,
        const std::function<bool(label, vector&)>& pick,
        bitSet& moved
    )
    {
        pointField p(p0);
        moved = bitSet(mesh.nPoints());
        vector d;
        forAll(p, pointi)
        {
            if (pick(pointi, d))
            {
                p[pointi] += amplitude*h[pointi]*d/(mag(d) + VSMALL);
                moved.set(pointi);
            }
        }
        return p;
    };
    const scalar amplitudes[] =
        {0.005, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.5};

    // Random perturbations of a third of the points
    Random rnd(1234);
    auto randomPick = [&](label, vector& d)
    {
        if (rnd.sample01<scalar>() < 1.0/3.0)
        {
            d = rnd.sample01<vector>() - vector::uniform(0.5);
            return true;
        }
        return false;
    };
    for (const scalar amplitude : amplitudes)
    {
        for (label trial = 0; trial < 8; ++trial)
        {
            bitSet moved;
            const pointField p(perturbed(amplitude, hMin, randomPick, moved));
            decide
            (
                check, p, cellsOf(moved),
                "amplitude " + name(amplitude) + " trial " + name(trial)
            );
        }
    }

    // Perturbations that are functions of a point's position and of the
    // shortest edge at it on any processor: a point on a processor face
    // moves alike on both sides, as the solver's points do, so that the
    // coupled tetrahedra's faces can be vouched for (the perturbations
    // above move each side's copy apart: the exact path decides there)
    const boundBox bb(p0, true);
    scalarField hShared(hMin);
    syncTools::syncPointList(mesh, hShared, minEqOp<scalar>(), GREAT);
    auto unit = [](const point& x, const label k)
    {
        const scalar s =
            43758.5453
           *std::sin(12.9898*x.x() + 78.233*x.y() + 37.719*x.z() + 1.618*k);
        return s - std::floor(s);
    };
    // The direction of a point from its position, from the k-th sample on
    auto sharedDirection = [&](const label pointi, const label k)
    {
        const point& x = p0[pointi];
        return vector
        (
            unit(x, k) - 0.5, unit(x, k + 1) - 0.5, unit(x, k + 2) - 0.5
        );
    };
    for (const scalar amplitude : amplitudes)
    {
        for (label trial = 0; trial < 4; ++trial)
        {
            auto sharedPick = [&](const label pointi, vector& d)
            {
                if (unit(p0[pointi], 4*trial) < 1.0/3.0)
                {
                    d = sharedDirection(pointi, 4*trial + 1);
                    return true;
                }
                return false;
            };
            bitSet moved;
            const pointField p
            (
                perturbed(amplitude, hShared, sharedPick, moved)
            );
            decide
            (
                check, p, cellsOf(moved),
                "shared amplitude " + name(amplitude) + " trial "
              + name(trial)
            );
        }
    }
    // Each processor's points moved rigidly apart from the others' (its
    // copies of the shared points are not theirs): every side valid alone,
    // the faces between them decided by the centres across them, and
    // invalid for at least one of the two directions (the vector between
    // centres turned against some faces' normals)
    label nApartInvalid = 0;
    if (Pstream::parRun())
    {
        for (const scalar sign : {1.0, -1.0})
        {
            const vector shift =
                sign*Pstream::myProcNo()*2*bb.mag()*vector(1, 0.7, 0.3);
            const meshMotionCheck fresh(mesh);
            const pointField p(p0 + shift);
            decide
            (
                fresh, p, bitSet(mesh.nCells(), true),
                "processors apart " + name(sign)
            );
            nApartInvalid += mesh.checkMeshMotion(p, false);
        }
    }

    // The points of cells with processor faces alone, on every side,
    // moved alike on each: only such cells change, so a wrong vouch for an
    // invalid one makes a valid mesh of an invalid one
    labelList onlyProcessor(mesh.nPoints(), 1);
    forAll(onlyProcessor, pointi)
    {
        for (const label celli : mesh.pointCells()[pointi])
        {
            if (!processorCells.test(celli))
            {
                onlyProcessor[pointi] = 0;
            }
        }
    }
    syncTools::syncPointList(mesh, onlyProcessor, minEqOp<label>(), label(1));
    label nOnly = 0;
    forAll(onlyProcessor, pointi)
    {
        nOnly += onlyProcessor[pointi] && Pstream::parRun();
    }
    reduce(nOnly, sumOp<label>());
    label nOnlyInvalid = 0;
    for (const scalar amplitude : {0.5, 1.0, 2.0})
    {
        for (label trial = 0; trial < 2; ++trial)
        {
            auto processorPick = [&](const label pointi, vector& d)
            {
                if (onlyProcessor[pointi] && Pstream::parRun())
                {
                    d = sharedDirection(pointi, 4*trial + 5);
                    return true;
                }
                return false;
            };
            bitSet moved;
            const pointField p
            (
                perturbed(amplitude, hShared, processorPick, moved)
            );
            decide
            (
                check, p, bitSet(mesh.nCells(), true),
                "processor cells' points amplitude " + name(amplitude)
              + " trial " + name(trial)
            );
            nOnlyInvalid += mesh.checkMeshMotion(p, false);
        }
    }

    const label nProcessorCells =
        returnReduce
        (
            meshMotionCheckTest::nProcessorCells(check), sumOp<label>()
        );

    // Rigid motions (turned about a random axis and point, moved), with
    // noise on every point: a turned cell passes the margin test as well
    // as one at rest, so without noise nearly all of them pass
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

    Info<< "Cells with processor faces " << nProcessorCells << ", faces "
        << "vouched for by both sides " << nVouched << " in the checks of "
        << "the mesh; processors apart invalid in " << nApartInvalid
        << " of 2 directions; the cells with processor faces invalid in "
        << nProcessorInvalid << " checks, their points alone (" << nOnly
        << ") moved invalid in " << nOnlyInvalid << " of 6" << endl;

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

    if (nProcessorCells && !nVouched)
    {
        Info<< "FAILED: no processor face was vouched for by both sides "
            << endl;
        return 1;
    }
    if
    (
        Pstream::parRun()
     && (!nApartInvalid || !nProcessorInvalid || (nOnly && !nOnlyInvalid))
    )
    {
        Info<< "FAILED: the processors moved apart were valid both ways, "
            << "or the cells with processor faces never invalid (their "
            << "points alone moved or not): nothing tested there" << endl;
        return 1;
    }

    Info<< "OK" << nl << "End" << endl;
    return 0;
}


// ************************************************************************* //
