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
#include "pyramidPointFaceRef.H"
#include "primitiveMeshTools.H"
#include "syncTools.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::meshMotionCheck::makeCell(const label celli) const
{
    // As primitiveMesh::makeCellCentresAndVols
    const cell& c = mesh_.cells()[celli];
    const labelList& own = mesh_.faceOwner();

    vector cEst(Zero);
    for (const label facei : c)
    {
        cEst += faceCentres_[facei];
    }
    cEst /= c.size();

    vector cc(Zero);
    scalar vol = 0;
    for (const label facei : c)
    {
        const vector& fc = faceCentres_[facei];
        const vector& fA = faceAreas_[facei];
        const scalar pyr3Vol =
            own[facei] == celli ? (fA & (fc - cEst)) : (fA & (cEst - fc));
        cc += pyr3Vol*((3.0/4.0)*fc + (1.0/4.0)*cEst);
        vol += pyr3Vol;
    }

    cellCentres_[celli] = mag(vol) > VSMALL ? cc/vol : cEst;
    cellVolumes_[celli] = vol/3.0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::meshMotionCheck::meshMotionCheck(const polyMesh& mesh)
:
    mesh_(mesh)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::meshMotionCheck::invalid
(
    const pointField& newPoints,
    const bitSet& cells
) const
{
    const faceList& faces = mesh_.faces();
    const cellList& meshCells = mesh_.cells();
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const label nInternal = mesh_.nInternalFaces();

    faceCentres_.setSize(mesh_.nFaces());
    faceAreas_.setSize(mesh_.nFaces());
    cellCentres_.setSize(mesh_.nCells());
    cellVolumes_.setSize(mesh_.nCells());

    // The cells whose centres the checks need: the checked ones, their
    // face neighbours and the owners of coupled faces (their centres go to
    // the other side)
    bitSet centred(cells);
    for (const label celli : cells)
    {
        for (const label facei : meshCells[celli])
        {
            if (facei < nInternal)
            {
                centred.set(own[facei]);
                centred.set(nei[facei]);
            }
        }
    }
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (pp.coupled())
        {
            forAll(pp, i)
            {
                centred.set(own[pp.start() + i]);
            }
        }
    }

    bitSet faced(mesh_.nFaces());
    for (const label celli : centred)
    {
        for (const label facei : meshCells[celli])
        {
            if (faced.set(facei))
            {
                faceCentres_[facei] = faces[facei].centre(newPoints);
                faceAreas_[facei] = faces[facei].areaNormal(newPoints);
            }
        }
    }
    for (const label celli : centred)
    {
        makeCell(celli);
    }

    // Centres across coupled faces
    pointField neiCentres;
    syncTools::swapBoundaryCellPositions(mesh_, cellCentres_, neiCentres);

    bool bad = false;
    for (const label celli : cells)
    {
        if (cellVolumes_[celli] < VSMALL)
        {
            bad = true;
            break;
        }

        for (const label facei : meshCells[celli])
        {
            const face& f = faces[facei];
            const vector& S = faceAreas_[facei];
            if (mag(S) < VSMALL)
            {
                bad = true;
                break;
            }

            // Face pyramids: as primitiveMeshTools::facePyramidVolume,
            // checkMeshMotion's -SMALL limit
            const label o = own[facei];
            if (-pyramidPointFaceRef(f, cellCentres_[o]).mag(newPoints) < -SMALL)
            {
                bad = true;
                break;
            }

            point neiCc;
            if (facei < nInternal)
            {
                neiCc = cellCentres_[nei[facei]];
                if (pyramidPointFaceRef(f, neiCc).mag(newPoints) < -SMALL)
                {
                    bad = true;
                    break;
                }
            }
            else
            {
                const label patchi =
                    mesh_.boundaryMesh().whichPatch(facei);
                if (!mesh_.boundaryMesh()[patchi].coupled())
                {
                    continue;
                }
                neiCc = neiCentres[facei - nInternal];
            }

            // Owner-neighbour vector at 90 degrees or more to the normal
            if
            (
                primitiveMeshTools::faceOrthogonality
                (
                    cellCentres_[o],
                    neiCc,
                    S
                ) <= SMALL
            )
            {
                bad = true;
                break;
            }
        }
        if (bad)
        {
            break;
        }
    }

    return returnReduce(bad, orOp<bool>());
}


// ************************************************************************* //
