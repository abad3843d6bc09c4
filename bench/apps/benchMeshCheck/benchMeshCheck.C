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
    meshMotionCheck::invalid (the median of -repeat runs each), which must
    decide alike (exits non-zero otherwise). Prints one "benchMeshCheck:"
    line per step and the medians over the steps:

        checkMeshMotion     seconds of polyMesh::checkMeshMotion
        meshMotionCheck     seconds of meshMotionCheck::invalid
        exact               cells meshMotionCheck tested on the exact path

    The motion solver's own split (its map) is in its log line.

Usage
    \verbatim
    benchMeshCheck [-case dir] [-repeat 5]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "motionSolver.H"
#include "meshMotionCheck.H"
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
    const label nFast = check.nFast();
    const double tBuild = watch.elapsedTime();
    Info<< "benchMeshCheck: cells " << mesh.nCells() << ", tetrahedra decided"
        << " from their points " << nFast << ", topology "
        << tBuild << " s" << endl;

    autoPtr<motionSolver> motionPtr = motionSolver::New(mesh);

    std::vector<double> tOpenFOAM, tOurs, nExact;
    label nDisagree = 0;
    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << endl;
        tmp<pointField> tnewPoints(motionPtr->newPoints());
        const pointField& newPoints = tnewPoints();

        bool theirs = false, ours = false;
        tOpenFOAM.push_back
        (
            timed
            (
                repeat,
                [&](){ return mesh.checkMeshMotion(newPoints, false); },
                theirs
            )
        );
        tOurs.push_back
        (
            timed(repeat, [&](){ return check.invalid(newPoints); }, ours)
        );
        nExact.push_back(check.nExact());
        if (theirs != ours)
        {
            ++nDisagree;
        }

        Info<< "benchMeshCheck: step " << label(tOurs.size())
            << " checkMeshMotion " << tOpenFOAM.back() << " s ("
            << (theirs ? "invalid" : "valid") << "), meshMotionCheck "
            << tOurs.back() << " s (" << (ours ? "invalid" : "valid")
            << "), exact " << label(nExact.back()) << endl;

        mesh.movePoints(newPoints);
    }

    Info<< "benchMeshCheck: median checkMeshMotion " << median(tOpenFOAM)
        << " s, meshMotionCheck " << median(tOurs) << " s, exact "
        << median(nExact) << " cells, disagree " << nDisagree << endl;

    Info<< "End\n" << endl;

    return nDisagree ? 1 : 0;
}


// ************************************************************************* //
