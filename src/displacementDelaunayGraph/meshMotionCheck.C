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
#include "processorPolyPatch.H"
#include "foamCompat.H"

#include <cstdlib>
#include <limits>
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


void Foam::meshMotionCheck::vouchCoupled(const pointField& newPoints) const
{
    // Each side sends the points of each processor face, NaN where its cell
    // does not vouch for it (NaN equals nothing). A face whose points come
    // back as the same values, in the reverse order from some point (the
    // other side's copy of the face, reversed), is vouched for by both: it
    // is then a face between two cells that pass their own tests as an
    // internal face is (but that each side computes it from its own order
    // of the points: the same to round-off, far inside the tests'
    // margins), so its orthogonality holds as there (the class
    // description) and neither side needs the other's centre. A point
    // moved apart on the two sides vouches for nothing: the exact path,
    // with the centres exchanged, decides as before
    const faceList& faces = mesh_.faces();
    const label nInternal = mesh_.nInternalFaces();
    const point none =
        point::uniform(std::numeric_limits<scalar>::quiet_NaN());

    // Non-empty processor patches only, as syncTools exchanges them (an
    // empty one may have no partner), in the patches' order on both sides
    auto exchanged = [](const polyPatch& pp)
    {
        return isA<processorPolyPatch>(pp) && !pp.empty();
    };
    auto nPatchPoints = [&](const polyPatch& pp)
    {
        label n = 0;
        forAll(pp, i)
        {
            n += faces[pp.start() + i].size();
        }
        return n;
    };
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (const polyPatch& pp : foamCompat::boundary(mesh_))
    {
        if (!exchanged(pp))
        {
            continue;
        }
        pointField sent(nPatchPoints(pp));
        label n = 0;
        forAll(pp, i)
        {
            const label b = pp.start() + i - nInternal;
            for (const label pointi : faces[pp.start() + i])
            {
                sent[n++] = coupledVouch_[b] ? newPoints[pointi] : none;
            }
        }
        UOPstream toOther
        (
            refCast<const processorPolyPatch>(pp).neighbProcNo(), buffers
        );
        toOther << sent;
    }
    buffers.finishedSends();

    // Equal values, not within OpenFOAM's VSMALL (its ==), and quietly: a
    // NaN equals nothing, without the floating-point trap that an ordered
    // comparison of it raises
    auto same = [](const point& x, const point& y)
    {
        return x.x() == y.x() && x.y() == y.y() && x.z() == y.z();
    };
    coupledValid_ = false;
    for (const polyPatch& pp : foamCompat::boundary(mesh_))
    {
        if (!exchanged(pp))
        {
            continue;
        }
        UIPstream fromOther
        (
            refCast<const processorPolyPatch>(pp).neighbProcNo(), buffers
        );
        const pointField got(fromOther);
        if (got.size() != nPatchPoints(pp))
        {
            // Not the faces of this patch: nothing vouched for on it
            continue;
        }
        label n = 0;
        forAll(pp, i)
        {
            const label b = pp.start() + i - nInternal;
            const face& f = faces[pp.start() + i];
            const label np = f.size();
            const point* other = got.cdata() + n;
            n += np;
            if (!coupledVouch_[b])
            {
                continue;
            }
            bool found = false;
            for (label r = 0; !found && r < np; ++r)
            {
                found = true;
                for (label j = 0; found && j < np; ++j)
                {
                    found =
                        same(other[j], newPoints[f[(r - j + np) % np]]);
                }
            }
            coupledValid_[b] = found;
        }
    }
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
    // a neighbour outside it), those with a coupled face not on a
    // processor patch, and those with a processor face not vouched for
    const label* tetPoints = tetPoints_.cdata();
    const label nMargin = marginCells_.size();
    const label nInner = nMarginInner_;
    DynamicList<label>& exact = exactList_;
    exact.clear();
    const label nFast = fastCells_.size();
    label nPassed = 0, nFailed = 0;
    #pragma omp parallel num_threads(threadsFor(nInner + nFast))
    {
    DynamicList<label> failed;
    #pragma omp for schedule(static) nowait reduction(+:nPassed, nFailed)
    for (label i = 0; i < nInner; ++i)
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
        if
        (
            !fastValid(newPoints, tetPoints + 4*cellTet_[celli])
         || !neighboursFast(celli, newPoints, cells)
        )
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

    // The cells with processor faces: each vouches for its faces if it
    // passes its own test (whatever the given cells: the other side's may
    // be given), and passes if the other side vouches for each of them too
    if (coupledExchange_ && vouchTest_)
    {
        const label nInternal = mesh_.nInternalFaces();
        auto vouch = [&](const label celli, const bool valid)
        {
            const label e = cellFaceStart_[celli + 1];
            for (label k = cellFaceStart_[celli]; k < e; ++k)
            {
                const label b = cellFaces_[k] - nInternal;
                if (b >= 0 && coupled_[b])
                {
                    coupledVouch_[b] = valid;
                }
            }
        };
        auto vouched = [&](const label celli)
        {
            const label e = cellFaceStart_[celli + 1];
            for (label k = cellFaceStart_[celli]; k < e; ++k)
            {
                const label b = cellFaces_[k] - nInternal;
                if (b >= 0 && coupled_[b] && !coupledValid_[b])
                {
                    return false;
                }
            }
            return true;
        };

        List<bool> tetValid(coupledTets_.size());
        List<bool> marginValidity(nMargin - nInner);
        forAll(coupledTets_, i)
        {
            const label celli = coupledTets_[i];
            tetValid[i] =
                fastValid(newPoints, tetPoints + 4*cellTet_[celli]);
            vouch(celli, tetValid[i]);
        }
        for (label i = nInner; i < nMargin; ++i)
        {
            marginValidity[i - nInner] =
                margins && marginValid(newPoints, i);
            vouch(marginCells_[i], marginValidity[i - nInner]);
        }

        vouchCoupled(newPoints);

        forAll(coupledTets_, i)
        {
            const label celli = coupledTets_[i];
            if (cells && !cells->test(celli))
            {
                continue;
            }
            if
            (
                !tetValid[i]
             || !vouched(celli)
             || !neighboursFast(celli, newPoints, cells)
            )
            {
                exact.append(celli);
            }
        }
        for (label i = nInner; i < nMargin; ++i)
        {
            const label celli = marginCells_[i];
            if (cells && !cells->test(celli))
            {
                continue;
            }
            const bool own =
                marginValidity[i - nInner]
             && (!cells || neighboursIn(celli, *cells));
            if (own && vouched(celli))
            {
                ++nPassed;
            }
            else
            {
                // A failure of the margin test's own (which moves its
                // reference), not of the other side's
                nFailed += !own;
                exact.append(celli);
            }
        }
    }
    else
    {
        // Nothing vouched for: all on the exact path
        coupledValid_ = false;
        for (const label celli : coupledTets_)
        {
            if (!cells || cells->test(celli))
            {
                exact.append(celli);
            }
        }
        for (label i = nInner; i < nMargin; ++i)
        {
            if (!cells || cells->test(marginCells_[i]))
            {
                ++nFailed;
                exact.append(marginCells_[i]);
            }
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

    // The exact path where any processor has cells on it: every processor
    // takes part in its exchange of centres
    if (!returnReduce(exactList_.size() > 0, orOp<bool>()))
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
    nMarginInner_(0),
    coupledExchange_(false),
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
    vouchTest_(true),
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
