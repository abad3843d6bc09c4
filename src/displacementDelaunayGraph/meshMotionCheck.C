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

#include "meshMotionCheck.H"
#include "syncTools.H"
#include "pyramidPointFaceRef.H"

#include <cstdlib>
#include <limits>
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The average of a face's n points, as makeFaceCentresAndAreas sums them
template<class FaceType>
inline Foam::point vertexAverage
(
    const FaceType& f,
    const Foam::label n,
    const Foam::pointField& p
)
{
    Foam::point c = p[f[0]];
    for (Foam::label pi = 1; pi < n; ++pi)
    {
        c += p[f[pi]];
    }
    c /= n;
    return c;
}

} // End anonymous namespace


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


int Foam::meshMotionCheck::threadsFor(const label n) const
{
    // Waking the threads costs more than a loop over a few thousand cells
    return n > 20000 ? nThreads_ : 1;
}


void Foam::meshMotionCheck::build() const
{
    if (built_)
    {
        return;
    }
    built_ = true;

    const faceList& faces = mesh_.faces();
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const label nFaces = mesh_.nFaces();
    const label nCells = mesh_.nCells();
    const label nInternal = mesh_.nInternalFaces();

    owner_ = own;
    neighbour_.setSize(nFaces);
    neighbour_ = -1;
    SubList<label>(neighbour_, nInternal) = nei;

    // Cell faces as makeCellCentresAndVols accumulates them: the owned faces
    // in increasing order, then the neighboured ones
    cellFaceStart_.setSize(nCells + 1);
    cellFaceStart_ = 0;
    for (label facei = 0; facei < nFaces; ++facei)
    {
        ++cellFaceStart_[own[facei] + 1];
    }
    for (label facei = 0; facei < nInternal; ++facei)
    {
        ++cellFaceStart_[nei[facei] + 1];
    }
    for (label celli = 0; celli < nCells; ++celli)
    {
        cellFaceStart_[celli + 1] += cellFaceStart_[celli];
    }
    cellFaces_.setSize(cellFaceStart_[nCells]);
    labelList fill(SubList<label>(cellFaceStart_, nCells));
    for (label facei = 0; facei < nFaces; ++facei)
    {
        cellFaces_[fill[own[facei]]++] = facei;
    }
    for (label facei = 0; facei < nInternal; ++facei)
    {
        cellFaces_[fill[nei[facei]]++] = facei;
    }

    coupled_.setSize(mesh_.nBoundaryFaces());
    coupled_ = false;
    DynamicList<label> coupledOwners;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                coupled_[pp.start() + i - nInternal] = true;
                coupledOwners.append(own[pp.start() + i]);
            }
        }
    }
    anyCoupled_ = coupledOwners.size() > 0;
    coupledOwners_.transfer(coupledOwners);

    // Tetrahedra: four points, the apex last, ordered so that a positive
    // determinant is a positive OpenFOAM volume (the first face's normal
    // points out of its owner)
    cellTet_.setSize(nCells);
    cellTet_ = -1;
    DynamicList<label> tetPoints(4*nCells);
    for (label celli = 0; celli < nCells; ++celli)
    {
        const label s = cellFaceStart_[celli];
        if (cellFaceStart_[celli + 1] - s != 4)
        {
            continue;
        }
        bool tet = true;
        for (label k = s; k < s + 4; ++k)
        {
            tet = tet && faces[cellFaces_[k]].size() == 3;
        }
        const face& f0 = faces[cellFaces_[s]];
        const face& f1 = faces[cellFaces_[s + 1]];
        label apex = -1;
        for (const label pointi : f1)
        {
            if (!f0.found(pointi))
            {
                apex = pointi;
            }
        }
        if (!tet || apex < 0)
        {
            continue;
        }
        cellTet_[celli] = tetPoints.size()/4;
        if (own[cellFaces_[s]] == celli)
        {
            tetPoints.append({f0[0], f0[2], f0[1], apex});
        }
        else
        {
            tetPoints.append({f0[0], f0[1], f0[2], apex});
        }
    }
    tetPoints_.transfer(tetPoints);

    // Fast: tetrahedra whose internal faces are shared with tetrahedra and
    // with no coupled face (a boundary face needs only its area and its
    // owner pyramid)
    DynamicList<label> fastCells, otherCells;
    for (label celli = 0; celli < nCells; ++celli)
    {
        bool fast = cellTet_[celli] >= 0;
        const label e = cellFaceStart_[celli + 1];
        for (label k = cellFaceStart_[celli]; fast && k < e; ++k)
        {
            const label facei = cellFaces_[k];
            fast =
                facei < nInternal
              ? cellTet_[otherCell(facei, celli)] >= 0
              : !coupled_[facei - nInternal];
        }
        (fast ? fastCells : otherCells).append(celli);
    }
    fastCells_.transfer(fastCells);

    // Of the others, those with a coupled face stay exact (the other side
    // needs their centres); the rest get the margin test, with their
    // points from their faces
    DynamicList<label> coupledCells, marginCells;
    DynamicList<label> marginPoints;
    marginPointStart_.setSize(otherCells.size() + 1);
    marginPointStart_[0] = 0;
    for (const label celli : otherCells)
    {
        bool coupled = false;
        const label e = cellFaceStart_[celli + 1];
        for (label k = cellFaceStart_[celli]; k < e; ++k)
        {
            const label facei = cellFaces_[k];
            coupled = coupled
             || (facei >= nInternal && coupled_[facei - nInternal]);
        }
        if (coupled)
        {
            coupledCells.append(celli);
            continue;
        }
        const label s = marginPoints.size();
        for (label k = cellFaceStart_[celli]; k < e; ++k)
        {
            for (const label pointi : faces[cellFaces_[k]])
            {
                bool found = false;
                for (label j = s; !found && j < marginPoints.size(); ++j)
                {
                    found = marginPoints[j] == pointi;
                }
                if (!found)
                {
                    marginPoints.append(pointi);
                }
            }
        }
        marginCells.append(celli);
        marginPointStart_[marginCells.size()] = marginPoints.size();
    }
    exactCells_.transfer(coupledCells);
    marginCells_.transfer(marginCells);
    marginPoints_.transfer(marginPoints);
    marginPointStart_.setSize(marginCells_.size() + 1);
    marginEps_.setSize(marginCells_.size());
    marginTau_.setSize(marginCells_.size());
    marginE_.setSize(marginCells_.size());
    refPoints_ = mesh_.points();
    margins_ = false;
    marginBaseline_ = -1;
    marginExcess_ = 0;
    marginOff_ = 0;
    nMarginPassed_ = 0;

    // The exact path's arrays when first needed: a mesh of tetrahedra may
    // never need them
    facePointStart_.clear();
    facePoints_.clear();
    faceCentres_.clear();
    faceAreas_.clear();
    centreError_.clear();
    cellCentres_.clear();
    cellVolumes_.clear();
    faceMark_.clear();
    cellMark_.clear();
    exactMark_.clear();
    mark_ = 0;
    nExact_ = 0;
}


void Foam::meshMotionCheck::buildExact() const
{
    if (facePointStart_.size())
    {
        return;
    }

    const faceList& faces = mesh_.faces();
    const label nFaces = mesh_.nFaces();
    const label nCells = mesh_.nCells();

    facePointStart_.setSize(nFaces + 1);
    label n = 0;
    forAll(faces, facei)
    {
        facePointStart_[facei] = n;
        n += faces[facei].size();
    }
    facePointStart_[nFaces] = n;
    facePoints_.setSize(n);
    forAll(faces, facei)
    {
        SubList<label>(facePoints_, faces[facei].size(), facePointStart_[facei])
            = faces[facei];
    }

    faceCentres_.setSize(nFaces, Zero);
    faceAreas_.setSize(nFaces, Zero);
    centreError_.setSize(nFaces, Zero);
    cellCentres_.setSize(nCells, Zero);
    cellVolumes_.setSize(nCells, Zero);
    faceMark_.setSize(nFaces, 0);
    cellMark_.setSize(nCells, 0);
    exactMark_.setSize(nCells, 0);
    mark_ = 0;
}


inline Foam::scalar Foam::meshMotionCheck::allowedResidual
(
    const label i,
    const scalar pMax
) const
{
    const vector& tau = marginTau_[i];
    const scalar P = pMax + tau.z();
    return marginEps_[i] - tau.x()*std::sqrt(P) - tau.y()*P;
}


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
            const point c = vertexAverage(f, n, X);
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


inline bool Foam::meshMotionCheck::marginValid
(
    const pointField& p,
    const label i
) const
{
    // The residual of the cell's points from refPoints_ to p after a rigid
    // motion, against the allowed one: the translation of its first point,
    // else with the turn of its frame (its first three points)
    if (!(marginEps_[i] > 0))
    {
        return false;
    }
    const label* pts = marginPoints_.cdata() + marginPointStart_[i];
    const label np = marginPointStart_[i + 1] - marginPointStart_[i];
    const pointField& X = refPoints_;
    const point& x0 = X[pts[0]];
    const point& y0 = p[pts[0]];

    // The residual allowed: at coordinates up to 2 marginPref_ (the
    // reference's largest) as computed, else at the cell's
    scalar e = marginE_[i];
    const scalar y0Max = cmptMax(cmptMag(y0));
    if (!(y0Max <= 2*marginPref_))
    {
        e = allowedResidual(i, y0Max);
    }
    if (!(e > 0))
    {
        return false;
    }

    // At rest or moved without turning: the displacements' differences
    const scalar e2 = e*e;
    {
        const vector d0 = y0 - x0;
        label k = 1;
        while (k < np && magSqr((p[pts[k]] - X[pts[k]]) - d0) <= e2)
        {
            ++k;
        }
        if (k == np)
        {
            return true;
        }
    }

    // Orthonormal frames (rows) of the three points at the reference and
    // now; R = FY^T FX
    tensor F[2];
    const point* Q[2][3] =
    {
        {&x0, &X[pts[1]], &X[pts[2]]},
        {&y0, &p[pts[1]], &p[pts[2]]}
    };
    for (label s = 0; s < 2; ++s)
    {
        vector t1 = *Q[s][1] - *Q[s][0];
        const scalar l1 = mag(t1);
        if (!(l1 > 0))
        {
            return false;
        }
        t1 /= l1;
        vector t2 = *Q[s][2] - *Q[s][0];
        t2 -= (t2 & t1)*t1;
        const scalar l2 = mag(t2);
        if (!(l2 > 0))
        {
            return false;
        }
        t2 /= l2;
        F[s] = tensor(t1, t2, t1 ^ t2);
    }
    const tensor R = F[1].T() & F[0];

    for (label k = 1; k < np; ++k)
    {
        const vector r = (p[pts[k]] - y0) - (R & (X[pts[k]] - x0));
        if (!(magSqr(r) <= e2))
        {
            return false;
        }
    }
    return true;
}


inline Foam::label Foam::meshMotionCheck::otherCell
(
    const label facei,
    const label celli
) const
{
    return owner_[facei] == celli ? neighbour_[facei] : owner_[facei];
}


inline bool Foam::meshMotionCheck::neighboursIn
(
    const label celli,
    const bitSet& cells
) const
{
    const label e = cellFaceStart_[celli + 1];
    for (label k = cellFaceStart_[celli]; k < e; ++k)
    {
        const label other = otherCell(cellFaces_[k], celli);
        if (other >= 0 && !cells.test(other))
        {
            return false;
        }
    }
    return true;
}


void Foam::meshMotionCheck::nextMark() const
{
    if (mark_ == labelMax)
    {
        faceMark_ = 0;
        cellMark_ = 0;
        exactMark_ = 0;
        mark_ = 0;
    }
    ++mark_;
}


inline void Foam::meshMotionCheck::makeFace
(
    const label facei,
    const pointField& p
) const
{
    // As primitiveMesh::makeFaceCentresAndAreas, operation for operation;
    // and a bound on the distance to face::centre, which the pyramids use
    // (the same bits for a triangle)
    const label* f = facePoints_.cdata() + facePointStart_[facei];
    const label nPoints = facePointStart_[facei + 1] - facePointStart_[facei];

    if (nPoints == 3)
    {
        const point& a = p[f[0]];
        const point& b = p[f[1]];
        const point& c = p[f[2]];
        faceCentres_[facei] = (1.0/3.0)*(a + b + c);
        faceAreas_[facei] = 0.5*((b - a)^(c - a));
        centreError_[facei] = 0;
        return;
    }

    const vector fCentre = vertexAverage(f, nPoints, p);

    vector sumN = Zero;
    scalar sumA = 0.0;
    vector sumAc = Zero;
    scalar maxEdge1 = 0.0;
    for (label pi = 0; pi < nPoints; ++pi)
    {
        const point& thisPoint = p[f[pi]];
        const point& nextPoint = p[f[pi == nPoints - 1 ? 0 : pi + 1]];

        const vector c = thisPoint + nextPoint + fCentre;
        const vector edge = nextPoint - thisPoint;
        const vector n = edge^(fCentre - thisPoint);
        const scalar a = mag(n);
        sumN += n;
        sumA += a;
        sumAc += a*c;
        maxEdge1 = max(maxEdge1, cmptSum(cmptMag(edge)));
    }

    if (sumA < ROOTVSMALL)
    {
        faceCentres_[facei] = fCentre;
        faceAreas_[facei] = Zero;
        centreError_[facei] = GREAT;
    }
    else
    {
        faceCentres_[facei] = (1.0/3.0)*sumAc/sumA;
        faceAreas_[facei] = 0.5*sumN;

        // How far face::centre (the pyramids' face centre, its triangle
        // areas from other differences) can be from this one: the two
        // twice-areas of a triangle differ by at most 20 eps D^2 (D at least
        // the face's diameter: half the points times the longest edge's
        // 1-norm), which moves the weighted centre by at most
        // 40 n eps D^3/sumA; the sums' round-off adds 4 n eps P. Twice that.
        const scalar D = 0.5*nPoints*maxEdge1;
        const scalar P = cmptMax(cmptMag(fCentre)) + D;
        centreError_[facei] =
            std::numeric_limits<double>::epsilon()*nPoints
           *(100*D*D*D/sumA + 20*P);
    }
}


inline void Foam::meshMotionCheck::makeCell(const label celli) const
{
    // As primitiveMesh::makeCellCentresAndVols
    const label s = cellFaceStart_[celli];
    const label e = cellFaceStart_[celli + 1];

    vector cEst = Zero;
    for (label k = s; k < e; ++k)
    {
        cEst += faceCentres_[cellFaces_[k]];
    }
    cEst /= (e - s);

    vector cc = Zero;
    scalar vol = 0.0;
    for (label k = s; k < e; ++k)
    {
        const label facei = cellFaces_[k];
        const vector& fc = faceCentres_[facei];
        const vector& fA = faceAreas_[facei];
        const scalar pyr3Vol =
            owner_[facei] == celli ? (fA & (fc - cEst)) : (fA & (cEst - fc));
        const vector pc = (3.0/4.0)*fc + (1.0/4.0)*cEst;
        cc += pyr3Vol*pc;
        vol += pyr3Vol;
    }

    if (mag(vol) > VSMALL)
    {
        cc /= vol;
    }
    else
    {
        cc = cEst;
    }
    cellCentres_[celli] = cc;
    cellVolumes_[celli] = vol*(1.0/3.0);
}


inline bool Foam::meshMotionCheck::fastValid
(
    const pointField& p,
    const label* tet
)
{
    // 6V against the longest edge L: q = 6V/L^3 > 1e-3 and
    // q^2 > 1e4 eps P/L make every sign of checkMeshMotion's formulae
    // certain for a tetrahedron (see the class description). NaN fails.
    const point& a = p[tet[0]];
    const vector e1 = p[tet[1]] - a;
    const vector e2 = p[tet[2]] - a;
    const vector e3 = p[tet[3]] - a;
    const scalar det = e1 & (e2 ^ e3);
    if (!(det > 0))
    {
        return false;
    }
    const scalar L2 = max
    (
        max(max(magSqr(e1), magSqr(e2)), max(magSqr(e3), magSqr(e2 - e1))),
        max(magSqr(e3 - e1), magSqr(e3 - e2))
    );
    const scalar L = std::sqrt(L2);
    const scalar P = cmptMax(cmptMag(a)) + L;
    return
        L > 1e-30
     && det > 1e-3*L2*L
     && sqr(det) > 1e4*std::numeric_limits<double>::epsilon()*P*sqr(L2)*L;
}


bool Foam::meshMotionCheck::cellInvalid
(
    const label celli,
    const pointField& p,
    const UList<point>& neiCentres
) const
{
    // checkMeshMotion's tests and comparisons (a NaN passes as there); a
    // square root only where the square cannot decide
    if (cellVolumes_[celli] < VSMALL)
    {
        return true;
    }

    const scalar eps = std::numeric_limits<double>::epsilon();
    const label nInternal = mesh_.nInternalFaces();
    const point& cc = cellCentres_[celli];
    const label e = cellFaceStart_[celli + 1];
    for (label k = cellFaceStart_[celli]; k < e; ++k)
    {
        const label facei = cellFaces_[k];
        const vector& S = faceAreas_[facei];
        const scalar magSqrS = magSqr(S);
        if (!(magSqrS > 1e-200) && mag(S) < VSMALL)
        {
            return true;
        }

        // Face pyramids as primitiveMeshTools::facePyramidVolume:
        // pyramidPointFaceRef(f, cc).mag() = 1/3 S.(cc - face::centre),
        // from faceCentres_ unless face::centre could decide otherwise
        const bool owned = owner_[facei] == celli;
        const vector h = cc - faceCentres_[facei];
        scalar pyr = (1.0/3.0)*(S & h);
        const scalar dc = centreError_[facei];
        if (dc > 0)
        {
            const scalar tol =
                (1.0/3.0)*(dc + 32*eps*cmptMax(cmptMag(h)));
            if (!(sqr(pyr + (owned ? -SMALL : SMALL)) > sqr(tol)*magSqrS))
            {
                pyr = pyramidPointFaceRef(mesh_.faces()[facei], cc).mag(p);
            }
        }
        if ((owned ? -pyr : pyr) < -SMALL)
        {
            return true;
        }

        // Orthogonality as primitiveMeshTools::faceOrthogonality, owner
        // to neighbour: (d.S)/(|d||S| + ROOTVSMALL) <= SMALL fails
        point neiCc;
        if (facei < nInternal)
        {
            // Once per face: from its owner if both are tested here
            if (!owned && exactMark_[owner_[facei]] == mark_)
            {
                continue;
            }
            neiCc = cellCentres_[neighbour_[facei]];
        }
        else if (coupled_[facei - nInternal])
        {
            neiCc = neiCentres[facei - nInternal];
        }
        else
        {
            continue;
        }
        const point& ownCc = cellCentres_[owner_[facei]];
        const vector d = neiCc - ownCc;
        const scalar dS = d & S;
        if
        (
            dS > 1e-14*ROOTVSMALL
         && sqr(dS) > 1e-28*magSqr(d)*magSqrS
        )
        {
            // ortho > 1e-14/2: clear
            continue;
        }
        const scalar ortho = dS/(mag(d)*mag(S) + ROOTVSMALL);
        if (ortho <= SMALL)
        {
            return true;
        }
    }
    return false;
}


bool Foam::meshMotionCheck::check
(
    const pointField& newPoints,
    const bitSet* cells
) const
{
    build();

    const label nCells = mesh_.nCells();
    const label nInternal = mesh_.nInternalFaces();
    const label* tetPoints = tetPoints_.cdata();

    // The margins at the reference points, at the first check after a
    // build
    const label nMargin = marginCells_.size();
    const bool margins = marginTest_ && nMargin && marginOff_ == 0;
    if (margins && !margins_)
    {
        startCycle();
    }

    // The cells on the exact path: the fast tetrahedra that fail the
    // four-point test (in a subset, also those with a neighbour outside
    // it that fails: their shared face's orthogonality is not implied),
    // the others that fail the margin test (in a subset, also those with
    // a neighbour outside it) and those with a coupled face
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

    // Every processor takes part in the exchange of centres below
    if (exact.empty() && !anyCoupled_ && !Pstream::parRun())
    {
        accepted(newPoints, margins, nFailed);
        return false;
    }
    buildExact();
    nextMark();

    for (const label celli : exact)
    {
        exactMark_[celli] = mark_;
    }

    // Geometry of the exact cells, their face neighbours and the owners of
    // coupled faces (their centres go to the other side): of them only, or
    // of all where they are many (a pass in order is faster than one
    // gathered over a quarter of the mesh)
    DynamicList<label>& centred = centredList_;
    centred.clear();
    if (exact.size() < nCells)
    {
        auto addCell = [&](const label celli)
        {
            if (cellMark_[celli] != mark_)
            {
                cellMark_[celli] = mark_;
                centred.append(celli);
            }
        };
        for (const label celli : exact)
        {
            addCell(celli);
            const label e = cellFaceStart_[celli + 1];
            for (label k = cellFaceStart_[celli]; k < e; ++k)
            {
                const label facei = cellFaces_[k];
                if (facei < nInternal)
                {
                    addCell(otherCell(facei, celli));
                }
            }
        }
        for (const label celli : coupledOwners_)
        {
            addCell(celli);
        }
    }
    if (exact.size() == nCells || 4*centred.size() > nCells)
    {
        const label nFaces = mesh_.nFaces();
        const int ntFaces = threadsFor(nFaces);
        #pragma omp parallel for num_threads(ntFaces) schedule(static)
        for (label facei = 0; facei < nFaces; ++facei)
        {
            makeFace(facei, newPoints);
        }
        const int ntCells = threadsFor(nCells);
        #pragma omp parallel for num_threads(ntCells) schedule(static)
        for (label celli = 0; celli < nCells; ++celli)
        {
            makeCell(celli);
        }
    }
    else
    {
        DynamicList<label>& faceList = faceList_;
        faceList.clear();
        for (const label celli : centred)
        {
            const label e = cellFaceStart_[celli + 1];
            for (label k = cellFaceStart_[celli]; k < e; ++k)
            {
                const label facei = cellFaces_[k];
                if (faceMark_[facei] != mark_)
                {
                    faceMark_[facei] = mark_;
                    faceList.append(facei);
                }
            }
        }
        const label nf = faceList.size();
        const int ntFaces = threadsFor(nf);
        #pragma omp parallel for num_threads(ntFaces) schedule(static)
        for (label i = 0; i < nf; ++i)
        {
            makeFace(faceList[i], newPoints);
        }
        const label nc = centred.size();
        const int ntCells = threadsFor(nc);
        #pragma omp parallel for num_threads(ntCells) schedule(static)
        for (label i = 0; i < nc; ++i)
        {
            makeCell(centred[i]);
        }
    }

    // Centres across coupled faces; every processor takes part
    pointField neiCentres;
    if (anyCoupled_ || Pstream::parRun())
    {
        syncTools::swapBoundaryCellPositions(mesh_, cellCentres_, neiCentres);
    }

    // Any failing cell decides; the others stop at their next cell
    bool bad = false;
    const label ne = exact.size();
    const int ntTests = threadsFor(ne);
    #pragma omp parallel for num_threads(ntTests) schedule(static)
    for (label i = 0; i < ne; ++i)
    {
        bool stop;
        #pragma omp atomic read
        stop = bad;
        if (!stop && cellInvalid(exact[i], newPoints, neiCentres))
        {
            #pragma omp atomic write
            bad = true;
        }
    }

    bad = returnReduce(bad, orOp<bool>());
    if (!bad)
    {
        accepted(newPoints, margins, nFailed);
    }
    return bad;
}


void Foam::meshMotionCheck::startCycle() const
{
    computeMargins();
    marginBaseline_ = -1;
    marginExcess_ = 0;
    marginCycleCost_ = moveCost*marginCells_.size();
    marginCycleSteps_ = 0;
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::meshMotionCheck::meshMotionCheck(const polyMesh& mesh)
:
    mesh_(mesh),
    nThreads_(threads()),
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

void Foam::meshMotionCheck::updateMesh()
{
    built_ = false;
    boundaryPoint_.clear();
}


void Foam::meshMotionCheck::addPointCells
(
    const bitSet& points,
    bitSet& cells
) const
{
    const faceList& faces = mesh_.faces();
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();

    if (boundaryPoint_.empty())
    {
        // Boundary points numbered, then their cells from every face they
        // are on (a cell's points are its faces' points), each cell once
        boundaryPoint_.setSize(mesh_.nPoints(), -1);
        label n = 0;
        for (label facei = nInternal; facei < faces.size(); ++facei)
        {
            for (const label pointi : faces[facei])
            {
                if (boundaryPoint_[pointi] < 0)
                {
                    boundaryPoint_[pointi] = n++;
                }
            }
        }
        List<DynamicList<label>> pc(n);
        forAll(faces, facei)
        {
            for (const label pointi : faces[facei])
            {
                const label i = boundaryPoint_[pointi];
                if (i >= 0)
                {
                    pc[i].append(own[facei]);
                    if (facei < nInternal)
                    {
                        pc[i].append(nei[facei]);
                    }
                }
            }
        }
        boundaryPointStart_.setSize(n + 1);
        boundaryPointStart_[0] = 0;
        DynamicList<label> all;
        forAll(pc, i)
        {
            labelList c(pc[i]);
            Foam::sort(c);
            label prev = -1;
            for (const label celli : c)
            {
                if (celli != prev)
                {
                    all.append(celli);
                    prev = celli;
                }
            }
            boundaryPointStart_[i + 1] = all.size();
        }
        boundaryPointCells_.transfer(all);
    }

    bool internal = false;
    for (const label pointi : points)
    {
        const label i = boundaryPoint_[pointi];
        if (i < 0)
        {
            internal = true;
            continue;
        }
        const label e = boundaryPointStart_[i + 1];
        for (label k = boundaryPointStart_[i]; k < e; ++k)
        {
            cells.set(boundaryPointCells_[k]);
        }
    }

    if (internal)
    {
        forAll(faces, facei)
        {
            for (const label pointi : faces[facei])
            {
                if (boundaryPoint_[pointi] < 0 && points.test(pointi))
                {
                    cells.set(own[facei]);
                    if (facei < nInternal)
                    {
                        cells.set(nei[facei]);
                    }
                    break;
                }
            }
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
    forAll(marginCells_, i)
    {
        if (marginValid(newPoints, i))
        {
            cells.set(marginCells_[i]);
        }
    }
}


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
