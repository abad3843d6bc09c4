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

#include "delaunayGraphControls.H"
#include "foamCompat.H"

#include <algorithm>
#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Concatenation of every processor's list, in processor order
std::vector<double> gatherAll(const std::vector<double>& local)
{
    using namespace Foam;

    if (!Pstream::parRun())
    {
        return local;
    }

    List<scalarList> all(Pstream::nProcs());
    scalarList& mine = all[Pstream::myProcNo()];
    mine.setSize(label(local.size()));
    std::copy(local.begin(), local.end(), mine.begin());

    foamCompat::allGatherList(all);

    std::vector<double> result;
    for (const scalarList& l : all)
    {
        result.insert(result.end(), l.begin(), l.end());
    }
    return result;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::delaunayGraphControls::delaunayGraphControls
(
    const polyMesh& mesh,
    const delaunayGraphSpace& space,
    const pointField& points0,
    const labelHashSet& controlPatches,
    const labelHashSet& cornerPatches,
    const std::vector<plane>& mirrorPlanes,
    const dictionary& dict,
    const bitSet* zone,
    const labelUList& heldPoints
)
:
    space_(space)
{
    const polyBoundaryMesh& pbm = foamCompat::boundary(mesh);
    const label nd = space.nDim();

    // Points of the control patches (in the zone), once each, with the
    // lowest patch; then the zone's held points
    labelList patchOf(points0.size(), -1);
    for (const label patchi : controlPatches.sortedToc())
    {
        for (const label pointi : pbm[patchi].meshPoints())
        {
            if
            (
                patchOf[pointi] < 0 && space.inLayer(pointi)
             && (!zone || zone->test(pointi))
            )
            {
                patchOf[pointi] = patchi;
            }
        }
    }
    for (const label pointi : heldPoints)
    {
        if (patchOf[pointi] < 0 && space.inLayer(pointi))
        {
            patchOf[pointi] = pbm.size();
        }
    }

    DynamicList<label> sources;
    std::vector<double> positions, groups;
    double x[3];

    forAll(patchOf, pointi)
    {
        if (patchOf[pointi] >= 0)
        {
            sources.append(pointi);
            space.project(points0[pointi], x);
            positions.insert(positions.end(), x, x + nd);
            groups.push_back(patchOf[pointi]);
        }
    }

    // Corner patches: the corners of the bounding box, each moving with the
    // patch point nearest to it (found over all processors)
    for (const label patchi : cornerPatches.sortedToc())
    {
        const labelList& meshPoints = pbm[patchi].meshPoints();

        FixedList<scalar, 3> lo(GREAT), hi(-GREAT);
        label nPatchPoints = 0;
        for (const label pointi : meshPoints)
        {
            if (!space.inLayer(pointi)) continue;
            space.project(points0[pointi], x);
            for (label k = 0; k < nd; ++k)
            {
                lo[k] = min(lo[k], x[k]);
                hi[k] = max(hi[k], x[k]);
            }
            ++nPatchPoints;
        }
        for (label k = 0; k < nd; ++k)
        {
            reduce(lo[k], minOp<scalar>());
            reduce(hi[k], maxOp<scalar>());
        }
        if (returnReduce(nPatchPoints, sumOp<label>()) == 0)
        {
            FatalIOErrorInFunction(dict)
                << "Patch '" << pbm[patchi].name() << "' in "
                << "'cornerPointPatches' has no points." << exit(FatalIOError);
        }

        for (label c = 0; c < (1 << nd); ++c)
        {
            double corner[3];
            for (label k = 0; k < nd; ++k)
            {
                corner[k] = ((c >> k) & 1) ? hi[k] : lo[k];
            }

            scalar best = GREAT;
            label bestPoint = -1;
            for (const label pointi : meshPoints)
            {
                if (!space.inLayer(pointi)) continue;
                space.project(points0[pointi], x);
                scalar d2 = 0;
                for (label k = 0; k < nd; ++k)
                {
                    d2 += sqr(x[k] - corner[k]);
                }
                if (d2 < best)
                {
                    best = d2;
                    bestPoint = pointi;
                }
            }

            // The nearest over all processors; lowest processor on a tie
            const scalar globalBest = returnReduce(best, minOp<scalar>());
            const label owner = returnReduce
            (
                (bestPoint >= 0 && best == globalBest)
              ? Pstream::myProcNo() : Pstream::nProcs(),
                minOp<label>()
            );

            if (owner == Pstream::myProcNo())
            {
                sources.append(bestPoint);
                positions.insert(positions.end(), corner, corner + nd);
                groups.push_back(patchi);
            }
        }
    }

    sources_.transfer(sources);

    // Every processor: all candidates, sorted by coordinates, merged where
    // they coincide (points shared by patches or processors) with the
    // lowest patch, so that the graph and its groups are the serial ones
    const std::vector<double> all = gatherAll(positions);
    const std::vector<double> allGroups = gatherAll(groups);
    const label nAll = label(allGroups.size());

    labelList order(foamCompat::identity(nAll));
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&](const label a, const label b)
        {
            return std::lexicographical_compare
            (
                &all[nd*a], &all[nd*a] + nd,
                &all[nd*b], &all[nd*b] + nd
            );
        }
    );

    DynamicList<label> unique(nAll);
    DynamicList<label> uniqueGroups(nAll);
    for (const label i : order)
    {
        if
        (
            unique.size()
         && std::equal(&all[nd*i], &all[nd*i] + nd, &all[nd*unique.last()])
        )
        {
            uniqueGroups.last() =
                min(uniqueGroups.last(), label(allGroups[i]));
        }
        else
        {
            unique.append(i);
            uniqueGroups.append(label(allGroups[i]));
        }
    }
    gathered_.transfer(unique);
    groups_.transfer(uniqueGroups);

    points0_.resize(nd*gathered_.size());
    forAll(gathered_, k)
    {
        std::copy
        (
            &all[nd*gathered_[k]],
            &all[nd*gathered_[k]] + nd,
            &points0_[nd*k]
        );
    }

    // Mirror images across the bounding planes, of every control point
    // off the plane (one on it is its own image); the same on every
    // processor, as the merged set is
    const scalar tol =
        1e-6*boundBox(points0, true).mag();
    const label nControls = gathered_.size();
    DynamicList<label> imageSources, imagePlanes, imageGroups;
    mirrorNormals_.resize(nd*mirrorPlanes.size());
    mirrorDirections_.resize(nd*mirrorPlanes.size());
    for (label m = 0; m < label(mirrorPlanes.size()); ++m)
    {
        double* n = &mirrorNormals_[nd*m];
        double* a = &mirrorDirections_[nd*m];
        double o[3];
        space.projectNormal(mirrorPlanes[m].normal(), n);
        space.project(mirrorPlanes[m].normal(), a);
        space.project(foamCompat::origin(mirrorPlanes[m]), o);

        // n.a: the square of the normal's part in the graph's plane
        double na = 0;
        for (label k = 0; k < nd; ++k) na += n[k]*a[k];
        if (!(na > 0.25))
        {
            // Not a plane of the graph's space (parallel to a 2D case's
            // plane): nothing to mirror across
            for (label k = 0; k < nd; ++k) n[k] = a[k] = 0;
            continue;
        }
        const double magN = std::sqrt(na);
        for (label k = 0; k < nd; ++k)
        {
            n[k] /= magN;
            a[k] /= magN;
        }

        for (label i = 0; i < nControls; ++i)
        {
            // A copy: the push_backs below may move points0_
            double xi[3];
            std::copy(&points0_[nd*i], &points0_[nd*i] + nd, xi);
            double s = 0;
            for (label k = 0; k < nd; ++k) s += (xi[k] - o[k])*n[k];
            if (s < -tol)
            {
                for (label k = 0; k < nd; ++k)
                {
                    points0_.push_back(xi[k] - 2*s*a[k]);
                }
                imageSources.append(i);
                imagePlanes.append(m);
                imageGroups.append(groups_[i]);
            }
        }
    }
    imageSources_.transfer(imageSources);
    imagePlanes_.transfer(imagePlanes);
    groups_.append(imageGroups);

    // This processor's own: those whose candidate is, the candidates
    // numbered processor by processor (gatherAll)
    candidates_ = globalIndex(sources_.size());
    DynamicList<label> own;
    forAll(gathered_, k)
    {
        if (candidates_.isLocal(gathered_[k]))
        {
            own.append(k);
        }
    }
    ownControls_.transfer(own);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::List<Foam::vector> Foam::delaunayGraphControls::localValues
(
    const UList<vector>& pf
) const
{
    const label nd = space_.nDim();
    List<vector> local(sources_.size(), Zero);
    forAll(sources_, i)
    {
        double x[3] = {0, 0, 0};
        space_.project(pf[sources_[i]], x);
        for (label k = 0; k < nd; ++k) local[i][k] = x[k];
    }
    return local;
}


std::vector<double> Foam::delaunayGraphControls::atPoints0
(
    std::vector<double> values
) const
{
    for (std::size_t i = 0; i < values.size(); ++i)
    {
        values[i] += points0_[i];
    }
    return values;
}


void Foam::delaunayGraphControls::mirror(std::vector<double>& result) const
{
    // An image takes its original's value mirrored (a vector reflected)
    const label nd = space_.nDim();
    forAll(imageSources_, j)
    {
        const double* v = &result[nd*imageSources_[j]];
        const double* n = &mirrorNormals_[nd*imagePlanes_[j]];
        const double* a = &mirrorDirections_[nd*imagePlanes_[j]];
        double* w = &result[nd*(gathered_.size() + j)];
        double vn = 0;
        for (label k = 0; k < nd; ++k) vn += v[k]*n[k];
        for (label k = 0; k < nd; ++k) w[k] = v[k] - 2*vn*a[k];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<double> Foam::delaunayGraphControls::values
(
    const UList<vector>& pf
) const
{
    const label nd = space_.nDim();

    std::vector<double> local(nd*sources_.size());
    forAll(sources_, i)
    {
        space_.project(pf[sources_[i]], &local[nd*i]);
    }

    const std::vector<double> all = gatherAll(local);

    std::vector<double> result(nd*size());
    forAll(gathered_, k)
    {
        std::copy
        (
            &all[nd*gathered_[k]],
            &all[nd*gathered_[k]] + nd,
            &result[nd*k]
        );
    }

    mirror(result);
    return result;
}


std::vector<double> Foam::delaunayGraphControls::positions
(
    const UList<vector>& disp
) const
{
    return atPoints0(values(disp));
}


void Foam::delaunayGraphControls::setHalo(const labelUList& needed)
{
    // The originals of the images listed, and the own control points
    bitSet taken(gathered_.size());
    for (const label k : needed)
    {
        taken.set(original(k));
    }
    for (const label k : ownControls_)
    {
        taken.set(k);
    }
    haloControls_ = taken.toc();

    // Their candidates in the numbering of all processors' (gatherAll's),
    // in the exchange's compact numbering after the schedule is made
    haloSlots_.setSize(haloControls_.size());
    forAll(haloControls_, i)
    {
        haloSlots_[i] = gathered_[haloControls_[i]];
    }
    List<Map<label>> compactMap;
    haloMap_.reset(new mapDistribute(candidates_, haloSlots_, compactMap));
}


std::vector<double> Foam::delaunayGraphControls::haloValues
(
    const UList<vector>& pf
) const
{
    if (!haloMap_.valid())
    {
        FatalErrorInFunction
            << "No halo set (setHalo)" << abort(FatalError);
    }
    const label nd = space_.nDim();
    List<vector> exchanged(localValues(pf));
    haloMap_->distribute(exchanged);

    std::vector<double> result
    (
        nd*size(), std::numeric_limits<double>::quiet_NaN()
    );
    forAll(haloControls_, i)
    {
        const vector& v = exchanged[haloSlots_[i]];
        for (label k = 0; k < nd; ++k)
        {
            result[nd*haloControls_[i] + k] = v[k];
        }
    }
    mirror(result);
    return result;
}


std::vector<double> Foam::delaunayGraphControls::haloPositions
(
    const UList<vector>& disp
) const
{
    return atPoints0(haloValues(disp));
}


bool Foam::delaunayGraphControls::atRest
(
    const UList<vector>& pf,
    const std::vector<int>& controlPoints
) const
{
    // Each control point's value is its candidate's (gathered_), tested
    // by the processor that holds that candidate
    bitSet listed(gathered_.size());
    for (const label k : controlPoints)
    {
        listed.set(original(k));
    }
    const label nd = space_.nDim();
    bool moves = false;
    for (const label k : ownControls_)
    {
        if (!listed.test(k)) continue;
        double x[3] = {0, 0, 0};
        space_.project(pf[sources_[candidates_.toLocal(gathered_[k])]], x);
        for (label a = 0; a < nd; ++a)
        {
            moves = moves || x[a] != 0;
        }
    }
    return !returnReduce(moves, orOp<bool>());
}


// ************************************************************************* //
