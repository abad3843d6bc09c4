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
    benchMotionSolver

Description
    moveMesh with stopwatches: runs the motion solver of
    constant/dynamicMeshDict over the case's time steps and times, apart,
    the motion solver's own work (motionSolver::newPoints: boundary
    conditions, solve, new points) and OpenFOAM's bookkeeping
    (fvMesh::movePoints: geometry, fluxes). No mesh check per step, unlike
    moveDynamicMesh. Writes the last time's mesh and prints one
    "benchMotionSolver:" line per figure, for bench/run to collect:

        solverTotal, solverFirst, solverMax   wall seconds of newPoints
        solverFirstFaults                     minor page faults in the
                                              first newPoints (the largest
                                              over the processors)
        firstTouch                            microseconds a 4 KB page of
                                              fresh memory costs at its
                                              first write (the kernel's
                                              page fault, which depends
                                              on the machine), measured on
                                              64 MB at start
        movePointsTotal                       wall seconds of movePoints
        steps                                 time steps run
        meshRSS, peakRSS                      MB: resident after reading the
                                              mesh, and the high-water mark
                                              (summed over processors)
        peakRSSLargest                        MB: the largest processor's
                                              high-water mark

    Times are the largest over the processors.

Usage
    \verbatim
    benchMotionSolver [-case dir] [-parallel]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "motionSolver.H"
#include "clockTime.H"

#include <sys/resource.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- A line of /proc/self/status in MB ("VmRSS", "VmHWM")
double statusMB(const std::string& key)
{
    std::ifstream is("/proc/self/status");
    std::string line;
    while (std::getline(is, line))
    {
        if (line.compare(0, key.size() + 1, key + ":") == 0)
        {
            return std::stod(line.substr(key.size() + 1))/1024.0;
        }
    }
    return 0;
}


//- Minor page faults of the process so far
long minorFaults()
{
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}


//- Microseconds per 4 KB page of the first write to fresh memory, less
//  that of writing it again: the page fault's cost
double firstTouchMicroseconds()
{
    const std::size_t n = std::size_t(64) << 20;
    std::unique_ptr<char[]> block(new char[n]);
    auto seconds = [&]()
    {
        const auto start = std::chrono::steady_clock::now();
        std::memset(block.get(), 1, n);
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - start
        ).count();
    };
    const double first = seconds();
    const double again = seconds();
    return 1e6*(first - again)/(n/4096);
}


void report(const char* key, const double value, const char* unit)
{
    Info<< "benchMotionSolver: " << key << " " << value << " " << unit
        << endl;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Times the motion solver of constant/dynamicMeshDict apart from"
        " the mesh's own bookkeeping, over the case's time steps"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const double meshRSS = returnReduce(statusMB("VmRSS"), sumOp<scalar>());
    const double firstTouch =
        returnReduce(firstTouchMicroseconds(), maxOp<scalar>());

    autoPtr<motionSolver> motionPtr = motionSolver::New(mesh);

    double solverTotal = 0, solverFirst = 0, solverMax = 0;
    label solverFirstFaults = 0;
    double movePointsTotal = 0;
    label nSteps = 0;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << endl;

        const long faults = minorFaults();
        const clockTime watch;
        tmp<pointField> newPoints(motionPtr->newPoints());
        const double tSolver =
            returnReduce(watch.timeIncrement(), maxOp<scalar>());
        const label stepFaults =
            returnReduce(label(minorFaults() - faults), maxOp<label>());

        mesh.movePoints(newPoints);
        const double tMove =
            returnReduce(watch.timeIncrement(), maxOp<scalar>());

        if (nSteps == 0)
        {
            solverFirst = tSolver;
            solverFirstFaults = stepFaults;
        }
        solverTotal += tSolver;
        solverMax = max(solverMax, tSolver);
        movePointsTotal += tMove;
        ++nSteps;

        Info<< "benchMotionSolver: step " << nSteps << " solver " << tSolver
            << " s, movePoints " << tMove << " s" << endl;
    }

    // The final points, for checkMesh (faces and cells stay in constant)
    pointIOField
    (
        IOobject
        (
            "points",
            runTime.timeName(),
            polyMesh::meshSubDir,
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh.points()
    ).write();

    report("steps", nSteps, "");
    report("solverTotal", solverTotal, "s");
    report("solverFirst", solverFirst, "s");
    report("solverMax", solverMax, "s");
    report("solverFirstFaults", solverFirstFaults, "");
    report("firstTouch", firstTouch, "us");
    report("movePointsTotal", movePointsTotal, "s");
    report("meshRSS", meshRSS, "MB");
    report("peakRSS", returnReduce(statusMB("VmHWM"), sumOp<scalar>()), "MB");
    report
    (
        "peakRSSLargest", returnReduce(statusMB("VmHWM"), maxOp<scalar>()), "MB"
    );

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
