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
    DynamicList<label> fastCells, exactCells;
    for (label celli = 0; celli < nCells; ++celli)
    {
        bool fast = cellTet_[celli] >= 0;
        const label e = cellFaceStart_[celli + 1];
        for (label k = cellFaceStart_[celli]; fast && k < e; ++k)
        {
            const label facei = cellFaces_[k];
            fast =
                facei < nInternal
              ? cellTet_[own[facei] == celli ? nei[facei] : own[facei]] >= 0
              : !coupled_[facei - nInternal];
        }
        (fast ? fastCells : exactCells).append(celli);
    }
    fastCells_.transfer(fastCells);
    exactCells_.transfer(exactCells);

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

    vector fCentre = p[f[0]];
    for (label pi = 1; pi < nPoints; ++pi)
    {
        fCentre += p[f[pi]];
    }
    fCentre /= nPoints;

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

    // The cells on the exact path: the fast tetrahedra that fail the
    // four-point test (in a subset, also those with a neighbour outside
    // it that fails: their shared face's orthogonality is not implied),
    // and the others
    DynamicList<label>& exact = exactList_;
    exact.clear();
    const int nThreads = nThreads_;
    const label nFast = fastCells_.size();
    #pragma omp parallel num_threads(nThreads)
    {
    DynamicList<label> failed;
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
            const label facei = cellFaces_[k];
            const label other =
                owner_[facei] == celli ? neighbour_[facei] : owner_[facei];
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

    // Every processor takes part in the exchange of centres below
    if (exact.empty() && !anyCoupled_ && !Pstream::parRun())
    {
        return false;
    }
    buildExact();
    nextMark();

    for (const label celli : exact)
    {
        exactMark_[celli] = mark_;
    }

    // Geometry of the exact cells, their face neighbours and the owners of
    // coupled faces (their centres go to the other side)
    if (exact.size() == nCells)
    {
        const label nFaces = mesh_.nFaces();
        #pragma omp parallel for num_threads(nThreads) schedule(static)
        for (label facei = 0; facei < nFaces; ++facei)
        {
            makeFace(facei, newPoints);
        }
        #pragma omp parallel for num_threads(nThreads) schedule(static)
        for (label celli = 0; celli < nCells; ++celli)
        {
            makeCell(celli);
        }
    }
    else
    {
        DynamicList<label>& centred = centredList_;
        centred.clear();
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
                    addCell
                    (
                        owner_[facei] == celli
                      ? neighbour_[facei]
                      : owner_[facei]
                    );
                }
            }
        }
        for (const label celli : coupledOwners_)
        {
            addCell(celli);
        }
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
        #pragma omp parallel for num_threads(nThreads) schedule(static)
        for (label i = 0; i < nf; ++i)
        {
            makeFace(faceList[i], newPoints);
        }
        const label nc = centred.size();
        #pragma omp parallel for num_threads(nThreads) schedule(static)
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
    #pragma omp parallel for num_threads(nThreads) schedule(static)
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

    return returnReduce(bad, orOp<bool>());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::meshMotionCheck::meshMotionCheck(const polyMesh& mesh)
:
    mesh_(mesh),
    nThreads_(threads()),
    built_(false),
    anyCoupled_(false),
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
