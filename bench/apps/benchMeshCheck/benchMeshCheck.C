/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | delaunayGraphMotion
   \\    /   O peration     |
    \\  /    A nd           | Delaunay graph mapping for OpenFOAM
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Application
    benchMeshCheck

Description
    The mesh check's cost per step: runs the motion solver of
    constant/dynamicMeshDict over the case's time steps and, on each step's
    new points, times OpenFOAM's polyMesh::checkMeshMotion and
    meshMotionCheck::invalid, which must decide alike (exits non-zero
    otherwise): checkMeshMotion the median of -repeat calls, meshMotionCheck
    with and without its margin test the median of -repeat checks each
    called once a step (the margin test's reference follows the accepted
    steps, as in the solver). Prints one "benchMeshCheck:" line
    per step and the medians over the steps:

        checkMeshMotion     seconds of polyMesh::checkMeshMotion
        meshMotionCheck     seconds of meshMotionCheck::invalid
        exact               cells meshMotionCheck tested on the exact path
        margin test passed  cells it passed by the margin test
        exact path only     seconds of meshMotionCheck without margin test

    The motion solver's own split (its map) is in its log line.

Usage
    \verbatim
    benchMeshCheck [-case dir] [-repeat 5]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "motionSolver.H"
#include "meshMotionCheckTest.H"
#include "clockTime.H"

#include <algorithm>
#include <functional>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n/2] : 0.5*(v[n/2 - 1] + v[n/2]);
}

//- Median wall seconds of f over repeat calls, and its last result
double timed(const label repeat, const std::function<bool()>& f, bool& result)
{
    std::vector<double> t;
    for (label i = 0; i < repeat; ++i)
    {
        const clockTime watch;
        result = f();
        t.push_back(watch.elapsedTime());
    }
    return median(t);
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Times polyMesh::checkMeshMotion and meshMotionCheck on the new"
        " points of each time step of the case's motion solver"
    );
    argList::addOption("repeat", "N", "timings per step (median), 5");

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label repeat = args.getOrDefault<label>("repeat", 5);

    // The flat topology is built at the first use
    const meshMotionCheck check(mesh);
    const clockTime watch;
    const label nFast = meshMotionCheckTest::nFast(check);
    const double tBuild = watch.elapsedTime();
    Info<< "benchMeshCheck: cells " << mesh.nCells() << ", tetrahedra decided"
        << " from their points " << nFast << ", with the margin test "
        << meshMotionCheckTest::nMarginCells(check) << ", topology " << tBuild
        << " s"
        << endl;

    // The margin test's reference follows the accepted steps, so a second
    // call on the same points would find them at rest: repeat checks,
    // each called once a step as the solver calls its own; and as many
    // without the test, called alike (the same caches)
    PtrList<meshMotionCheck> checks(repeat), exactChecks(repeat);
    forAll(checks, i)
    {
        checks.set(i, new meshMotionCheck(mesh));
        meshMotionCheckTest::nFast(checks[i]);
        exactChecks.set(i, new meshMotionCheck(mesh));
        meshMotionCheckTest::marginTest(exactChecks[i], false);
        meshMotionCheckTest::nFast(exactChecks[i]);
    }

    autoPtr<motionSolver> motionPtr = motionSolver::New(mesh);

    std::vector<double> tOpenFOAM, tOurs, tExact, nExact, nPassed;
    label nDisagree = 0;
    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << endl;
        tmp<pointField> tnewPoints(motionPtr->newPoints());
        const pointField& newPoints = tnewPoints();

        bool theirs = false, ours = false, exact = false;
        tOpenFOAM.push_back
        (
            timed
            (
                repeat,
                [&](){ return mesh.checkMeshMotion(newPoints, false); },
                theirs
            )
        );
        std::vector<double> t, te;
        forAll(checks, i)
        {
            const clockTime watch;
            ours = checks[i].invalid(newPoints);
            t.push_back(watch.elapsedTime());
            nDisagree += (ours != theirs);

            const clockTime watchExact;
            exact = exactChecks[i].invalid(newPoints);
            te.push_back(watchExact.elapsedTime());
            nDisagree += (exact != theirs);
        }
        tOurs.push_back(median(t));
        tExact.push_back(median(te));
        nExact.push_back(checks[0].nExact());
        nPassed.push_back(checks[0].nMarginPassed());

        Info<< "benchMeshCheck: step " << label(tOurs.size())
            << " checkMeshMotion " << tOpenFOAM.back() << " s ("
            << (theirs ? "invalid" : "valid") << "), meshMotionCheck "
            << tOurs.back() << " s (" << (ours ? "invalid" : "valid")
            << "), exact " << label(nExact.back()) << ", margin test passed "
            << label(nPassed.back()) << ", exact path only "
            << tExact.back() << " s" << endl;

        mesh.movePoints(newPoints);
    }

    Info<< "benchMeshCheck: median checkMeshMotion " << median(tOpenFOAM)
        << " s, meshMotionCheck " << median(tOurs) << " s, exact path only "
        << median(tExact) << " s, exact " << median(nExact)
        << " cells, margin test passed " << median(nPassed)
        << " cells, reference moves "
        << meshMotionCheckTest::nReferenceMoves(checks[0])
        << ", disagree " << nDisagree << endl;

    Info<< "End\n" << endl;

    return nDisagree ? 1 : 0;
}


// ************************************************************************* //
