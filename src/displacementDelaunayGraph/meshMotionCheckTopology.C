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
    meshMotionCheck's flat topology, built at the first check: face
    points' and cells' faces in OpenFOAM's orders of accumulation, the
    tetrahedra and the cells of each path; and the cells of given points.

\*---------------------------------------------------------------------------*/

#include "meshMotionCheck.H"

#include "processorCyclicPolyPatch.H"

#include "meshMotionCheckI.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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

    // Coupled faces, and those on processor patches that join the same
    // points (not a cyclic's, whose sides are transformed)
    const label nBoundary = foamCompat::nBoundaryFaces(mesh_);
    coupled_.setSize(nBoundary);
    coupled_ = false;
    bitSet processorFace(nBoundary);
    anyCoupled_ = false;
    for (const polyPatch& pp : foamCompat::boundary(mesh_))
    {
        if (pp.coupled())
        {
            const bool processor =
                isA<processorPolyPatch>(pp)
             && !isA<processorCyclicPolyPatch>(pp);
            forAll(pp, i)
            {
                coupled_[pp.start() + i - nInternal] = true;
                processorFace.set(pp.start() + i - nInternal, processor);
            }
            anyCoupled_ = anyCoupled_ || pp.size() > 0;
        }
    }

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
            if (!foamCompat::found(f0, pointi))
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
            tetPoints.append(f0[0]);
            tetPoints.append(f0[2]);
            tetPoints.append(f0[1]);
            tetPoints.append(apex);
        }
        else
        {
            tetPoints.append(f0[0]);
            tetPoints.append(f0[1]);
            tetPoints.append(f0[2]);
            tetPoints.append(apex);
        }
    }
    tetPoints_.transfer(tetPoints);

    // Fast: tetrahedra whose internal faces are shared with tetrahedra and
    // with no coupled face (a boundary face needs only its area and its
    // owner pyramid); coupled tetrahedra: as fast but for faces on
    // processor patches
    DynamicList<label> fastCells, coupledTets, otherCells;
    for (label celli = 0; celli < nCells; ++celli)
    {
        bool fast = cellTet_[celli] >= 0;
        bool processor = false;
        const label e = cellFaceStart_[celli + 1];
        for (label k = cellFaceStart_[celli]; fast && k < e; ++k)
        {
            const label facei = cellFaces_[k];
            if (facei < nInternal)
            {
                fast = cellTet_[otherCell(facei, celli)] >= 0;
            }
            else if (coupled_[facei - nInternal])
            {
                fast = processorFace.test(facei - nInternal);
                processor = true;
            }
        }
        if (fast && processor)
        {
            coupledTets.append(celli);
        }
        else
        {
            (fast ? fastCells : otherCells).append(celli);
        }
    }
    fastCells_.transfer(fastCells);
    coupledTets_.transfer(coupledTets);

    // Of the others, those with a coupled face not on a processor patch
    // stay exact (the other side needs their centres); the rest get the
    // margin test, with their points from their faces: first those without
    // a coupled face, then those with processor faces (vouched for as a
    // coupled tetrahedron's)
    DynamicList<label> coupledCells, marginCells, processorCells;
    for (const label celli : otherCells)
    {
        bool coupled = false, processor = false;
        const label e = cellFaceStart_[celli + 1];
        for (label k = cellFaceStart_[celli]; k < e; ++k)
        {
            const label b = cellFaces_[k] - nInternal;
            if (b >= 0 && coupled_[b])
            {
                (processorFace.test(b) ? processor : coupled) = true;
            }
        }
        if (coupled)
        {
            coupledCells.append(celli);
        }
        else
        {
            (processor ? processorCells : marginCells).append(celli);
        }
    }
    nMarginInner_ = marginCells.size();
    marginCells.append(processorCells);

    DynamicList<label> marginPoints;
    marginPointStart_.setSize(marginCells.size() + 1);
    marginPointStart_[0] = 0;
    forAll(marginCells, i)
    {
        const label celli = marginCells[i];
        const label s = marginPoints.size();
        const label e = cellFaceStart_[celli + 1];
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
        marginPointStart_[i + 1] = marginPoints.size();
    }

    // Every processor exchanges the faces it vouches for if any has cells
    // that may
    coupledExchange_ =
        returnReduce
        (
            coupledTets_.size() + processorCells.size() > 0,
            orOp<bool>()
        );
    coupledVouch_.setSize(nBoundary);
    coupledVouch_ = false;
    coupledValid_.setSize(nBoundary);
    coupledValid_ = false;
    exactCells_.transfer(coupledCells);
    marginCells_.transfer(marginCells);
    marginPoints_.transfer(marginPoints);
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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


// ************************************************************************* //
