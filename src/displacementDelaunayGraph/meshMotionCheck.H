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
    polyMesh::checkMeshMotion's decision, faster: whether new points would
    give a cell a volume or a face area below VSMALL, a face pyramid below
    -SMALL or a face whose owner-neighbour vector is at 90 degrees or more
    to its normal (orthogonality <= SMALL), with checkMeshMotion's formulae
    (primitiveMesh::makeFaceCentresAndAreas, makeCellCentresAndVols, in
    the same order of operations, so the same bits).

    A function of the new points alone, exact for any map: nothing is
    assumed about how the points got there.

    - The topology is kept in flat arrays, built once: face points, cell
      faces in makeCellCentresAndVols' order of accumulation, owner and
      neighbour, and four oriented points per tetrahedron.
    - Tetrahedra whose face neighbours are all tetrahedra (no coupled face)
      are decided from their four points alone, without their faces: for
      a tetrahedron OpenFOAM's cell centre is the vertex centroid, every
      face pyramid is a quarter of the volume and the owner-neighbour
      vector of a face between two of them has d.S = 3/4 (V_o + V_n).
      With q = 6V/L^3 (L the longest edge) above 1e-3 and q^2 above
      1e4 eps P/L (P the largest coordinate, eps the machine epsilon: the
      round-off of OpenFOAM's formulae, of order eps P L^2 in a pyramid,
      cannot change a sign) every criterion holds. Other tetrahedra take
      the exact path.
    - The exact path computes face and cell geometry only for the cells
      that need it (the others and their face neighbours) and tests them
      with OpenFOAM's formulae. Square roots only where the squares cannot
      decide (face areas, orthogonality); a face pyramid from the face
      centre unless face::centre (which checkMeshMotion's pyramids use and
      which differs in the last bits) is near enough, by a bound on their
      distance, to change its sign: then with face::centre.

    The loops run on OpenMP threads (OMP_NUM_THREADS; one thread in a
    decomposed run unless it is set); the decision does not depend on them.
    The exact path's arrays are allocated when it is first needed: a mesh
    of tetrahedra that pass the four-point test never needs them.

    In a decomposed run every processor must call it (coupled faces
    exchange cell centres). After a topology change call updateMesh().

Usage
    \verbatim
    meshMotionCheck check(mesh);        // flat topology, once
    ...
    if (check.invalid(newPoints))       // as mesh.checkMeshMotion(newPoints)
    {
        // refuse the motion
    }
    \endverbatim

    invalid(newPoints, cells) checks the given cells only (their faces,
    against their neighbours' centres), as the older interface did.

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

        //- OpenMP threads of the loops (1 in a decomposed run unless
        //  OMP_NUM_THREADS is set)
        const int nThreads_;

        //- Whether the flat topology is built (at the first check, after
        //  updateMesh)
        mutable bool built_;

        //- Face points: of face f, facePoints_[facePointStart_[f] ...
        //  facePointStart_[f+1]-1] (with the work space, at the first
        //  check that needs the exact path)
        mutable labelList facePointStart_;
        mutable labelList facePoints_;

        //- Cell faces, the faces it owns then those it neighbours, each in
        //  increasing order (makeCellCentresAndVols' order of accumulation)
        mutable labelList cellFaceStart_;
        mutable labelList cellFaces_;

        //- Owner and neighbour (-1 on boundary faces)
        mutable labelList owner_;
        mutable labelList neighbour_;

        //- Whether a boundary face is on a coupled patch, per boundary face
        mutable List<bool> coupled_;

        //- Whether the mesh has coupled faces
        mutable bool anyCoupled_;

        //- Per cell its index in tetPoints_ (-1: not a tetrahedron)
        mutable labelList cellTet_;

        //- Four points per tetrahedron, ordered so that a positive
        //  determinant of (b - a, c - a, d - a) is a positive volume
        mutable labelList tetPoints_;

        //- Tetrahedra whose faces are all shared with tetrahedra: decided
        //  from their four points when they pass the test
        mutable labelList fastCells_;

        //- The other cells: always on the exact path
        mutable labelList exactCells_;

        //- Owners of coupled faces: their centres go to the other side
        mutable labelList coupledOwners_;

        //- Work space: face centres and areas (makeFaceCentresAndAreas),
        //  a bound on the distance from face::centre (0 on triangles),
        //  cell centres and volumes
        mutable vectorField faceCentres_;
        mutable vectorField faceAreas_;
        mutable scalarField centreError_;
        mutable vectorField cellCentres_;
        mutable scalarField cellVolumes_;

        //- Work space: the call that last computed a face or a cell, or
        //  tested a cell on the exact path
        mutable labelList faceMark_;
        mutable labelList cellMark_;
        mutable labelList exactMark_;
        mutable label mark_;

        //- Work space: the cells on the exact path, the cells whose
        //  centres they need
        mutable DynamicList<label> exactList_;
        mutable DynamicList<label> centredList_;

        //- Work space: the faces whose geometry the exact path needs
        mutable DynamicList<label> faceList_;

        //- Cells on the exact path in the last call
        mutable label nExact_;

        //- The cells of each boundary point (made at the first
        //  addPointCells): of boundary point i (boundaryPoint_, -1 for an
        //  internal point) boundaryPointCells_[boundaryPointStart_[i] ...
        //  boundaryPointStart_[i+1]-1]
        mutable labelList boundaryPoint_;
        mutable labelList boundaryPointStart_;
        mutable labelList boundaryPointCells_;


    // Private Member Functions

        //- The threads to use
        static int threads();

        //- Build the flat topology
        void build() const;

        //- Build the exact path's face points and work space
        void buildExact() const;

        //- Start a new call's marks
        void nextMark() const;

        //- Geometry of facei as makeFaceCentresAndAreas
        inline void makeFace(const label facei, const pointField& p) const;

        //- Centre and volume of celli as makeCellCentresAndVols
        inline void makeCell(const label celli) const;

        //- Whether a fast tetrahedron passes (its points, in order)
        inline static bool fastValid
        (
            const pointField& p,
            const label* tet
        );

        //- Whether celli (with the geometry computed) fails a criterion;
        //  neiCentres across coupled faces
        bool cellInvalid
        (
            const label celli,
            const pointField& p,
            const UList<point>& neiCentres
        ) const;

        //- The check of all cells (cells null) or of the given ones
        bool check
        (
            const pointField& newPoints,
            const bitSet* cells
        ) const;


public:

    // Constructors

        //- Construct for a mesh (the flat topology is built at the first
        //  check)
        explicit meshMotionCheck(const polyMesh& mesh);

        //- No copy construct
        meshMotionCheck(const meshMotionCheck&) = delete;

        //- No copy assignment
        void operator=(const meshMotionCheck&) = delete;


    // Member Functions

        //- The topology changed (points, faces or cells renumbered, added
        //  or removed): the flat arrays are built again at the next check
        void updateMesh();

        //- Whether newPoints make the mesh invalid by checkMeshMotion's
        //  criteria (the decision of mesh.checkMeshMotion(newPoints)), over
        //  all processors
        bool invalid(const pointField& newPoints) const;

        //- Whether newPoints make one of the given cells invalid (their
        //  volumes, faces and pyramids, the orthogonality of their faces),
        //  over all processors
        bool invalid(const pointField& newPoints, const bitSet& cells) const;

        //- Set in cells the cells of the given points (the constraints
        //  move boundary points: their cells are kept, other points' are
        //  found from the faces)
        void addPointCells(const bitSet& points, bitSet& cells) const;

        //- Cells the last call tested on the exact path (this processor)
        label nExact() const
        {
            return nExact_;
        }

        //- Tetrahedra that may be decided from their four points
        label nFast() const
        {
            build();
            return fastCells_.size();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
