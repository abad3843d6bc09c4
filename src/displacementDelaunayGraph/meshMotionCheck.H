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

Class
    Foam::meshMotionCheck

Description
    polyMesh::checkMeshMotion on some of the cells: whether new points would
    give one of them a volume or a face area below VSMALL, a face pyramid
    of negative volume or a face with the owner-neighbour vector at 90
    degrees or more to its normal (checkMeshMotion's criteria, with the same
    formulae for the face and cell centres).

    Cells that a graph element moves by one positive affine map need no
    check: volumes, face areas and pyramids scale by the map's positive
    determinant, and the owner-neighbour vector of a face between two such
    cells of one element turns with the face normal. The check then costs
    what the cells that straddle graph elements cost, a fraction of the
    mesh. In a decomposed run every processor must call it (coupled faces
    exchange cell centres).

Usage
    \verbatim
    meshMotionCheck check(mesh);
    bitSet cells(mesh.nCells());    // the cells to check
    ...
    if (check.invalid(newPoints, cells)) ...
    \endverbatim

SourceFiles
    meshMotionCheck.C

\*---------------------------------------------------------------------------*/

#ifndef meshMotionCheck_H
#define meshMotionCheck_H

#include "polyMesh.H"
#include "bitSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class meshMotionCheck Declaration
\*---------------------------------------------------------------------------*/

class meshMotionCheck
{
    // Private Data

        //- The mesh
        const polyMesh& mesh_;

        //- Face centres and areas, cell centres and volumes: work space,
        //  filled where needed
        mutable vectorField faceCentres_;
        mutable vectorField faceAreas_;
        mutable vectorField cellCentres_;
        mutable scalarField cellVolumes_;


    // Private Member Functions

        //- Centre and volume of celli from its faces' centres and areas
        void makeCell(const label celli) const;


public:

    // Constructors

        //- Construct for a mesh
        explicit meshMotionCheck(const polyMesh& mesh);

        //- No copy construct
        meshMotionCheck(const meshMotionCheck&) = delete;

        //- No copy assignment
        void operator=(const meshMotionCheck&) = delete;


    // Member Functions

        //- Whether newPoints make one of the cells invalid, over all
        //  processors
        bool invalid(const pointField& newPoints, const bitSet& cells) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
