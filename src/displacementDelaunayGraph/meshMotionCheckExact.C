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
    meshMotionCheck's exact path: face and cell geometry as OpenFOAM
    computes it, for the cells that need it, and checkMeshMotion's
    criteria on them.

\*---------------------------------------------------------------------------*/

#include "meshMotionCheck.H"
#include "syncTools.H"
#include "pyramidPointFaceRef.H"

#include <limits>

#include "meshMotionCheckI.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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

    const vector fCentre = meshMotionCheckTools::vertexAverage(f, nPoints, p);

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
            // A face both sides vouched for holds (vouchCoupled), and the
            // other side has not computed its centre
            if (coupledValid_[facei - nInternal])
            {
                continue;
            }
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


bool Foam::meshMotionCheck::exactInvalid
(
    const pointField& newPoints
) const
{
    // The cells of exactList_ with OpenFOAM's formulae
    const label nCells = mesh_.nCells();
    const label nInternal = mesh_.nInternalFaces();
    const DynamicList<label>& exact = exactList_;

    buildExact();
    nextMark();

    for (const label celli : exact)
    {
        exactMark_[celli] = mark_;
    }

    // Geometry of the exact cells, their face neighbours and the owners of
    // coupled faces not vouched for (their centres go to the other side,
    // whose cells there are on the exact path): of them only, or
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
        const label nBoundary = coupled_.size();
        for (label b = 0; b < nBoundary; ++b)
        {
            if (coupled_[b] && !coupledValid_[b])
            {
                addCell(owner_[nInternal + b]);
            }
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

    return returnReduce(bad, orOp<bool>());
}


// ************************************************************************* //
