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

Description
    The constructor, the driver of a check (the four-point and margin
    tests select the cells of the exact path) and what follows an
    accepted one. The topology is in meshMotionCheckTopology.C, the margin
    test's margins and reference in meshMotionCheckMargins.C, the exact
    path in meshMotionCheckExact.C.

\*---------------------------------------------------------------------------*/

#include "meshMotionCheck.H"

#include <cstdlib>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "meshMotionCheckI.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

int Foam::meshMotionCheck::threads()
{
    #ifdef _OPENMP
    // A decomposed run has a processor a core: one thread each, unless
    // OMP_NUM_THREADS asks for more
    if (Pstream::parRun() && !std::getenv("OMP_NUM_THREADS"))
    {
        return 1;
    }
    return omp_get_max_threads();
    #else
    return 1;
    #endif
}


int Foam::meshMotionCheck::threadsFor(const label n)
{
    // Waking the threads costs more than a loop over a few thousand cells
    return n > 20000 ? threads() : 1;
}


Foam::label Foam::meshMotionCheck::selectExact
(
    const pointField& newPoints,
    const bitSet* cells,
    const bool margins
) const
{
    // The cells on the exact path: the fast tetrahedra that fail the
    // four-point test (in a subset, also those with a neighbour outside
    // it that fails: their shared face's orthogonality is not implied),
    // the others that fail the margin test (in a subset, also those with
    // a neighbour outside it) and those with a coupled face
    const label* tetPoints = tetPoints_.cdata();
    const label nMargin = marginCells_.size();
    DynamicList<label>& exact = exactList_;
    exact.clear();
    const label nFast = fastCells_.size();
    label nPassed = 0, nFailed = 0;
    #pragma omp parallel num_threads(threadsFor(nMargin + nFast))
    {
    DynamicList<label> failed;
    #pragma omp for schedule(static) nowait reduction(+:nPassed, nFailed)
    for (label i = 0; i < nMargin; ++i)
    {
        const label celli = marginCells_[i];
        if (cells && !cells->test(celli))
        {
            continue;
        }
        if
        (
            margins
         && marginValid(newPoints, i)
         && (!cells || neighboursIn(celli, *cells))
        )
        {
            ++nPassed;
        }
        else
        {
            ++nFailed;
            failed.append(celli);
        }
    }
    #pragma omp for schedule(static) nowait
    for (label fasti = 0; fasti < nFast; ++fasti)
    {
        const label celli = fastCells_[fasti];
        if (cells && !cells->test(celli))
        {
            continue;
        }
        bool fast = fastValid(newPoints, tetPoints + 4*cellTet_[celli]);
        for
        (
            label k = cellFaceStart_[celli];
            fast && cells && k < cellFaceStart_[celli+1];
            ++k
        )
        {
            const label other = otherCell(cellFaces_[k], celli);
            fast =
                other < 0
             || cells->test(other)
             || fastValid(newPoints, tetPoints + 4*cellTet_[other]);
        }
        if (!fast)
        {
            failed.append(celli);
        }
    }
    #pragma omp critical(meshMotionCheckFailed)
    exact.append(failed);
    }
    for (const label celli : exactCells_)
    {
        if (!cells || cells->test(celli))
        {
            exact.append(celli);
        }
    }
    nExact_ = exact.size();
    nMarginPassed_ = nPassed;

    return nFailed;
}


bool Foam::meshMotionCheck::check
(
    const pointField& newPoints,
    const bitSet* cells
) const
{
    build();

    // The margins at the reference points, at the first check after a
    // build
    const label nMargin = marginCells_.size();
    const bool margins = marginTest_ && nMargin && marginOff_ == 0;
    if (margins && !margins_)
    {
        startCycle();
    }

    // The cells on the exact path (meshMotionCheck.C), tested there
    // (meshMotionCheckExact.C)
    const label nFailed = selectExact(newPoints, cells, margins);

    // Every processor takes part in the exact path's exchange of centres
    if (exactList_.empty() && !anyCoupled_ && !Pstream::parRun())
    {
        accepted(newPoints, margins, nFailed);
        return false;
    }

    const bool bad = exactInvalid(newPoints);
    if (!bad)
    {
        accepted(newPoints, margins, nFailed);
    }
    return bad;
}


void Foam::meshMotionCheck::accepted
(
    const pointField& newPoints,
    const bool margins,
    const label nFailed
) const
{
    if (margins)
    {
        moveReference(newPoints, nFailed);
    }
    else if (marginOff_ > 0 && --marginOff_ == 0)
    {
        // The test on again, from these points
        refPoints_ = newPoints;
        margins_ = false;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::meshMotionCheck::meshMotionCheck(const polyMesh& mesh)
:
    mesh_(mesh),
    built_(false),
    anyCoupled_(false),
    marginPref_(0),
    margins_(false),
    marginBaseline_(-1),
    marginExcess_(0),
    marginCycleCost_(0),
    marginCycleSteps_(0),
    marginOff_(0),
    nMarginPassed_(0),
    nReferenceMoves_(0),
    marginTest_(true),
    marginScale_(1),
    mark_(0),
    nExact_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::meshMotionCheck::invalid(const pointField& newPoints) const
{
    return check(newPoints, nullptr);
}


bool Foam::meshMotionCheck::invalid
(
    const pointField& newPoints,
    const bitSet& cells
) const
{
    return check(newPoints, &cells);
}


// ************************************************************************* //
