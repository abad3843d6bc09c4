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
    meshMotionCheck's margin test: the margins computed at the reference
    points, and the cost model that moves the reference to accepted
    points or turns the test off a while (see meshMotionCheck.H).

\*---------------------------------------------------------------------------*/

#include "meshMotionCheck.H"

#include <limits>

#include "meshMotionCheckI.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::meshMotionCheck::computeMargins() const
{
    // The margin test's distances at refPoints_ (the class description).
    // Per face: its vertex average fC, area vector S (out of its owner),
    // rho = sum |p - fC| and its centroids C (its triangles' about fC as in
    // makeFaceCentresAndAreas, or fC itself for a triangle). Per pair of a
    // cell's faces, u_f = s_f/|s_f| outward: mu_fj = min u_f.C_f -
    // max u_f.C_j. For a residual e <= kappa D (D the cell's diameter) and
    // |delta s_f| <= e b_f |s_f|, b_f = (rho_f + n_f kappa D/2)/|s_f|:
    //     s'_f.(fc'_f - fc'_j)/|s_f| >= mu_fj - 2e - e b_f (1 + 2 kappa) D
    // whose mean over j (with 0 for j = f) bounds v'_f = s'_f.(fc'_f -
    // cEst') and 3x + v'_f the pyramid about each pyramid centre.
    const faceList& faces = mesh_.faces();
    const pointField& X = refPoints_;
    const scalar eps = std::numeric_limits<double>::epsilon();
    const scalar kappa = 1.0/16.0;
    const label nMargin = marginCells_.size();

    // Per cell, its faces' data in small work arrays (face data for the
    // whole mesh would raise the peak memory by a quarter of a mesh)
    const int nt = threadsFor(nMargin);
    #pragma omp parallel num_threads(nt)
    {
    DynamicList<vector> unit;
    DynamicList<scalar> area, rho;
    DynamicList<label> nFacePoints, centroidStart;
    DynamicList<point> centroids;
    #pragma omp for schedule(static)
    for (label i = 0; i < nMargin; ++i)
    {
        const label celli = marginCells_[i];
        label* pts = marginPoints_.data() + marginPointStart_[i];
        const label np = marginPointStart_[i + 1] - marginPointStart_[i];
        marginEps_[i] = -1;
        marginTau_[i] = Zero;
        marginE_[i] = -1;
        if (np < 4)
        {
            continue;
        }

        // The frame: the point farthest from the first, then the one
        // farthest from their line; and the diameter
        const point& a = X[pts[0]];
        scalar D2 = 0;
        label far1 = 1;
        for (label k = 1; k < np; ++k)
        {
            const scalar d2 = magSqr(X[pts[k]] - a);
            if (d2 > D2)
            {
                D2 = d2;
                far1 = k;
            }
        }
        std::swap(pts[1], pts[far1]);
        if (!(D2 > 0))
        {
            continue;
        }
        const vector e1 = (X[pts[1]] - a)/std::sqrt(D2);
        scalar w2 = 0;
        label far2 = 2;
        for (label k = 2; k < np; ++k)
        {
            const vector d = X[pts[k]] - a;
            const scalar d2 = magSqr(d - (d & e1)*e1);
            if (d2 > w2)
            {
                w2 = d2;
                far2 = k;
            }
        }
        std::swap(pts[2], pts[far2]);
        for (label k = 1; k < np; ++k)
        {
            for (label j = k + 1; j < np; ++j)
            {
                D2 = max(D2, magSqr(X[pts[k]] - X[pts[j]]));
            }
        }
        const scalar D = (1 + 1e-12)*std::sqrt(D2);

        // The faces, out of the cell
        unit.clear();
        area.clear();
        rho.clear();
        nFacePoints.clear();
        centroidStart.clear();
        centroids.clear();
        bool degenerate = false;
        const label e = cellFaceStart_[celli + 1];
        for (label k = cellFaceStart_[celli]; !degenerate && k < e; ++k)
        {
            const label facei = cellFaces_[k];
            const face& f = faces[facei];
            const label n = f.size();
            const point c = meshMotionCheckTools::vertexAverage(f, n, X);
            vector S = Zero;
            scalar r = 0;
            centroidStart.append(centroids.size());
            for (label pi = 0; pi < n; ++pi)
            {
                const point& pa = X[f[pi]];
                const point& pb = X[f[pi == n - 1 ? 0 : pi + 1]];
                S += (pa - c)^(pb - c);
                r += mag(pa - c);
                if (n > 3)
                {
                    centroids.append((1.0/3.0)*(pa + pb + c));
                }
            }
            if (n <= 3)
            {
                centroids.append(c);
            }
            S *= (owner_[facei] == celli ? 0.5 : -0.5);
            const scalar magS = mag(S);
            degenerate = !(magS > 1e-60);
            if (!degenerate)
            {
                unit.append(S/magS);
                area.append(magS);
                rho.append(r);
                nFacePoints.append(n);
            }
        }
        if (degenerate || unit.size() < 4)
        {
            continue;
        }
        centroidStart.append(centroids.size());

        const label N = unit.size();
        scalar hMin = GREAT;
        for (label fi = 0; fi < N; ++fi)
        {
            hMin = min(hMin, area[fi]/(rho[fi] + D));
        }
        const scalar q = scalar(N - 1)/N;
        scalar eStar = kappa*D;
        scalar Bmin = GREAT;
        for (label fi = 0; fi < N; ++fi)
        {
            const vector& u = unit[fi];
            scalar hi = GREAT;
            const label cEnd = centroidStart[fi + 1];
            for (label c = centroidStart[fi]; c < cEnd; ++c)
            {
                hi = min(hi, u & centroids[c]);
            }
            scalar M = 0, muMin = GREAT;
            for (label fj = 0; fj < N; ++fj)
            {
                if (fj == fi)
                {
                    continue;
                }
                scalar lo = -GREAT;
                for
                (
                    label c = centroidStart[fj];
                    c < centroidStart[fj + 1];
                    ++c
                )
                {
                    lo = max(lo, u & centroids[c]);
                }
                M += hi - lo;
                muMin = min(muMin, hi - lo);
            }
            const scalar bD =
                (rho[fi] + nFacePoints[fi]*kappa*D/2)/area[fi]
               *(1 + 2*kappa)*D;
            // v'_f and the pyramids about the pyramid centres: A - e B
            const scalar AV = M/N;
            const scalar BV = (2 + bD)*q;
            const scalar AP = 3*muMin + M/N;
            const scalar BP = 6 + 2*q + bD*(3 + q);
            eStar = min(eStar, min(AV/BV, AP/BP));
            Bmin = min(Bmin, min(BV, BP));
        }

        // The round-off margin for coordinates up to P: the bounds must
        // exceed 4 tau(P) (the pyramid distance is a quarter of them),
        // tau(P) = sqrt(1e6 eps P D) + 1e4 eps P D/h, and the residual's
        // own round-off is 64 eps P. With Bmin the smallest rate,
        // min (A - 4 tau)/B >= min A/B - 4 tau/Bmin
        if (eStar > 0 && hMin > 0)
        {
            marginEps_[i] = marginScale_*eStar;
            marginTau_[i] = vector
            (
                4*std::sqrt(1e6*eps*D)/Bmin,
                4e4*eps*D/(hMin*Bmin) + 64*eps,
                2*D
            );
        }
    }
    }

    // The residual allowed at coordinates up to twice the reference's
    // largest, once
    marginPref_ = 0;
    for (const point& x : X)
    {
        marginPref_ = max(marginPref_, cmptMax(cmptMag(x)));
    }
    forAll(marginE_, i)
    {
        if (marginEps_[i] > 0)
        {
            marginE_[i] = allowedResidual(i, 2*marginPref_);
        }
    }

    margins_ = true;
}


void Foam::meshMotionCheck::startCycle() const
{
    computeMargins();
    marginBaseline_ = -1;
    marginExcess_ = 0;
    marginCycleCost_ = moveCost*marginCells_.size();
    marginCycleSteps_ = 0;
}


void Foam::meshMotionCheck::moveReference
(
    const pointField& newPoints,
    const label nFailed
) const
{
    // Accepted points. Costs in exact checks of a cell: the test about
    // selectCost, computing the margins moveCost (measured on hexahedra).
    // Move the reference to them once the cells failing the test beyond
    // those failing just after the last move cost as much as a move; but
    // if since the last move the test has cost more than the exact check
    // of its cells would have (a motion too fast for the margins), leave
    // it off for four times as many steps
    const label nMargin = marginCells_.size();
    marginCycleCost_ += selectCost*nMargin + nFailed;
    ++marginCycleSteps_;
    if (marginBaseline_ < 0)
    {
        marginBaseline_ = nFailed;
        return;
    }
    marginExcess_ += max(nFailed - marginBaseline_, label(0));
    if (marginExcess_ > moveCost*nMargin)
    {
        if (marginCycleCost_ > marginCycleSteps_*scalar(nMargin))
        {
            marginOff_ = max(label(8), 4*marginCycleSteps_);
            margins_ = false;
        }
        else
        {
            refPoints_ = newPoints;
            startCycle();
            ++nReferenceMoves_;
        }
    }
}


void Foam::meshMotionCheck::marginPassedCells
(
    const pointField& newPoints,
    bitSet& cells
) const
{
    build();
    if (!margins_)
    {
        startCycle();
    }
    // Those it decides alone (a cell with processor faces needs the other
    // side's word too)
    for (label i = 0; i < nMarginInner_; ++i)
    {
        if (marginValid(newPoints, i))
        {
            cells.set(marginCells_[i]);
        }
    }
}


// ************************************************************************* //
