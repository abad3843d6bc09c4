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
    - The other cells without a coupled face are first given a margin
      test against reference points (the mesh's points at the first check,
      then those of a later accepted check): the residual of a cell's
      points after a rigid motion (the translation of its first point,
      else the turn of a frame of three of its points as well) against a
      distance eps* computed once at the reference. It passes only cells
      that checkMeshMotion passes, so the decision is unchanged. In exact
      arithmetic every criterion of a cell follows from the signs of
      S_f.(fc_f - fc_j) over its face pairs (the cell centre is a positive
      mix of the pyramid centres 3/4 fc + 1/4 cEst, cEst the mean of the
      face centres; the volume is the sum of the pyramids; the
      orthogonality of a face is the sum of its two cells' pyramids), and
      each face centre lies in the hull of its triangles' centroids, which
      move no more than the points. So from the reference's hull distances
      and a bound on the change of S (eps rho + n eps^2/2) follows the
      residual below which every sign holds, reduced by a round-off margin
      (of the pyramid distance: sqrt(1e6 eps P D) + 1e4 eps P D/h, D the
      cell's diameter, h its thinnest face's area over perimeter, P the
      largest coordinate; a first-order estimate of the round-off of
      OpenFOAM's formulae is about 1e3 times smaller). A rigid motion
      changes none of these in exact arithmetic, so a cell that turns with
      a body passes. The
      reference moves to the accepted points when the cells failing the
      test beyond those failing just after the last move have cost as much
      as a move (computing the margins: about two exact checks); if since
      the last move the test has cost more than the exact check of its
      cells would have (a motion too fast for the margins), it is left off
      for four times as many checks. Cells that fail go on the exact path;
      where they and their neighbours are a quarter of the mesh, its
      geometry is computed in one pass. In a check of given cells a cell
      passes the test only if its face neighbours are given too (the
      orthogonality of a face to an unchecked cell is not implied).
    - A cell with faces on processor patches (not a cyclic's) is decided
      by its own test (the four-point test of a tetrahedron whose other
      neighbours are tetrahedra, else the margin test) where the other
      side vouches for each such face: each side sends the face's points
      where its cell passes its own test (NaN where not), and a face whose
      points come back as the same values, in the reverse order, is a
      face between two cells that pass their tests, as an internal face
      is (but that each side computes the face from its own order of the
      points: the same to round-off of order eps P, about 1e3 times below
      the tests' margins): its orthogonality holds as there, and no centre
      need cross it.
      A face not vouched for (a cell failing, or a point whose two copies
      differ) puts the cells on both sides on the exact path, their
      centres exchanged. Without this every cell with a processor face
      took the exact path at every check: on the bench's Table 1 case on
      2 processors 5,546 of each one's 175,000 tetrahedra, the check a
      third dearer (bench/results/upkeep.md).

    The loops run on OpenMP threads (OMP_NUM_THREADS; one thread in a
    decomposed run unless it is set, and for loops of 20,000 items or
    fewer, where waking them costs more); the decision does not depend on
    them.
    The exact path's arrays are allocated when it is first needed: a mesh
    of tetrahedra that pass the four-point test never needs them.

    In a decomposed run every processor must call it (processor faces
    exchange their points, and coupled faces not vouched for cell
    centres). The topology is the mesh's at the first check:
    after a topology change construct a new one (the solver does, in its
    updateMesh).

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

    Tests and benchmarks reach the margin test's switches and counters
    (private) through the friend class meshMotionCheckTest
    (tests/apps/include/meshMotionCheckTest.H).

SourceFiles
    meshMotionCheck.C
    meshMotionCheckTopology.C
    meshMotionCheckMargins.C
    meshMotionCheckExact.C
    meshMotionCheckI.H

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
    // Private Static Data

        //- Costs in exact checks of a cell: the margin test of one, and
        //  computing its margins (measured on hexahedra)
        static constexpr scalar selectCost = 0.2;
        static constexpr scalar moveCost = 2.0;


    // Private Data

        //- The mesh
        const polyMesh& mesh_;

        //- Whether the flat topology is built (at the first check)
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

        //- Cells with a coupled face not on a processor patch (a cyclic's):
        //  always on the exact path
        mutable labelList exactCells_;

        //- Tetrahedra that would be fast but for their faces on processor
        //  patches: decided from their four points where the other side
        //  vouches for each such face too (vouchCoupled)
        mutable labelList coupledTets_;

        //- The other cells: on the exact path unless they pass the margin
        //  test; from nMarginInner_ on those with faces on processor
        //  patches, which must also be vouched for by the other side
        mutable labelList marginCells_;
        mutable label nMarginInner_;

        //- Whether any processor has cells with processor faces that may
        //  be vouched for (their exchange at every check, on every
        //  processor)
        mutable bool coupledExchange_;

        //- Per boundary face, at each check: whether this side's cell
        //  passes its own test (it vouches for the face), and whether both
        //  sides do with the face's points the same values on both
        mutable List<bool> coupledVouch_;
        mutable List<bool> coupledValid_;

        //- Points of the margin test's cells, of cell i
        //  marginPoints_[marginPointStart_[i] ...]: the frame's three first
        mutable labelList marginPointStart_;
        mutable labelList marginPoints_;

        //- The reference points of the margin test
        mutable pointField refPoints_;

        //- Per margin cell: the residual below which it passes in exact
        //  arithmetic (negative: never), and its round-off margin at
        //  coordinates up to P = |first point| + z, x sqrt(P) + y P
        mutable scalarField marginEps_;
        mutable vectorField marginTau_;

        //- The largest coordinate of the reference points, and per margin
        //  cell the residual allowed at coordinates up to twice it
        mutable scalar marginPref_;
        mutable scalarField marginE_;

        //- Whether the margins are computed for refPoints_
        mutable bool margins_;

        //- Margin cells that failed the test: at the first check after the
        //  reference moved (-1: none yet), beyond that since
        mutable label marginBaseline_;
        mutable label marginExcess_;

        //- Since the reference moved: the test's cost (in exact checks of
        //  a cell, the move included) and the accepted checks
        mutable scalar marginCycleCost_;
        mutable label marginCycleSteps_;

        //- Accepted checks left with the test off (it cost more than it
        //  saved)
        mutable label marginOff_;

        //- Margin cells passed by the last call
        mutable label nMarginPassed_;

        //- Times the reference moved
        mutable label nReferenceMoves_;

        //- Whether the margin test is used
        bool marginTest_;

        //- Whether processor faces may be vouched for (tests only: off,
        //  their cells take the exact path)
        bool vouchTest_;

        //- The allowed residuals' factor (1; tests only)
        scalar marginScale_;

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

        //- Build the flat topology
        void build() const;

        //- Build the exact path's face points and work space
        void buildExact() const;

        //- Start a new call's marks
        void nextMark() const;

        //- The cell on the other side of facei from celli (-1 on the
        //  boundary)
        inline label otherCell(const label facei, const label celli) const;

        //- Whether every face neighbour of celli is in cells
        inline bool neighboursIn
        (
            const label celli,
            const bitSet& cells
        ) const;

        //- Geometry of facei as makeFaceCentresAndAreas
        inline void makeFace(const label facei, const pointField& p) const;

        //- Centre and volume of celli as makeCellCentresAndVols
        inline void makeCell(const label celli) const;

        //- Whether every face neighbour of a tetrahedron outside the given
        //  cells (none: all given) passes the four-point test: their shared
        //  faces' orthogonality is implied only then
        inline bool neighboursFast
        (
            const label celli,
            const pointField& p,
            const bitSet* cells
        ) const;

        //- Whether a fast tetrahedron passes (its points, in order)
        inline static bool fastValid
        (
            const pointField& p,
            const label* tet
        );

        //- The residual margin cell i may take at coordinates up to pMax:
        //  its exact-arithmetic one less its round-off margin
        inline scalar allowedResidual(const label i, const scalar pMax)
            const;

        //- The margins of the margin test's cells at refPoints_
        void computeMargins() const;

        //- Compute the margins at refPoints_ and start counting their cost
        void startCycle() const;

        //- After an accepted check (with the margin test or not, nFailed
        //  margin cells failing it)
        void accepted
        (
            const pointField& newPoints,
            const bool margins,
            const label nFailed
        ) const;

        //- After an accepted check with the margin test: move the
        //  reference to newPoints if it pays, or turn the test off a while
        void moveReference
        (
            const pointField& newPoints,
            const label nFailed
        ) const;

        //- Whether margin cell i passes the margin test at p
        inline bool marginValid(const pointField& p, const label i) const;

        //- Whether celli (with the geometry computed) fails a criterion;
        //  neiCentres across coupled faces
        bool cellInvalid
        (
            const label celli,
            const pointField& p,
            const UList<point>& neiCentres
        ) const;

        //- Set coupledValid_ from coupledVouch_ and the faces' points at
        //  newPoints, exchanged with the other sides (every processor
        //  must call it)
        void vouchCoupled(const pointField& newPoints) const;

        //- Select the cells of the exact path into exactList_: the fast
        //  tetrahedra failing the four-point test, the margin cells
        //  failing the margin test (all, without margins), the cells with
        //  a coupled face not on a processor patch and those with a
        //  processor face not vouched for (the exchange: every processor
        //  must call it), of all cells (cells null) or the given ones.
        //  Returns the margin cells that failed their own test
        label selectExact
        (
            const pointField& newPoints,
            const bitSet* cells,
            const bool margins
        ) const;

        //- Whether a cell of exactList_ fails on the exact path, over all
        //  processors (every processor must call it)
        bool exactInvalid(const pointField& newPoints) const;

        //- The check of all cells (cells null) or of the given ones
        bool check
        (
            const pointField& newPoints,
            const bitSet* cells
        ) const;


    // Private Member Functions for tests and benchmarks
    // (through meshMotionCheckTest)

        //- Set in cells the cells the margin test passes at newPoints
        //  against the current reference, of those it decides alone (not
        //  those with processor faces): each must pass the exact path.
        //  Builds the topology (as nFast)
        void marginPassedCells
        (
            const pointField& newPoints,
            bitSet& cells
        ) const;

        //- How many times the reference moved
        label nReferenceMoves() const
        {
            return nReferenceMoves_;
        }

        //- Multiply the allowed residuals (1, the default). Only for a
        //  test's proof that it catches a wrong bound: above 1 the margin
        //  test may pass invalid cells
        void marginScale(const scalar scale)
        {
            marginScale_ = scale;
            margins_ = false;
        }

        //- Use the margin test (the default) or not: the same decisions,
        //  for measuring it
        void marginTest(const bool use)
        {
            marginTest_ = use;
        }

        //- Let processor faces be vouched for (the default) or not: the
        //  same decisions, for a reference that does not depend on it.
        //  The same on every processor
        void vouchTest(const bool use)
        {
            vouchTest_ = use;
        }

        //- Cells that the margin test decides alone (neither fast
        //  tetrahedra nor with a coupled face: not those with processor
        //  faces); builds the topology (as nFast)
        label nMarginCells() const
        {
            build();
            return nMarginInner_;
        }

        //- Tetrahedra that may be decided from their four points; builds
        //  the topology (every processor must call it first: the build
        //  reduces over them)
        label nFast() const
        {
            build();
            return fastCells_.size();
        }

        //- Cells with processor faces that may be vouched for (tetrahedra
        //  and margin cells); builds the topology (as nFast)
        label nProcessorCells() const
        {
            build();
            return coupledTets_.size() + marginCells_.size() - nMarginInner_;
        }

        //- Processor faces both sides vouched for in the last check
        label nVouched() const
        {
            label n = 0;
            for (const bool v : coupledValid_)
            {
                n += v;
            }
            return n;
        }


    // Friends

        //- Tests' and benchmarks' access to the functions above
        friend class meshMotionCheckTest;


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

        //- The OpenMP threads of the solver's long loops (the check's, the
        //  near-wall blend's, the rotation-aware map's, the graph's
        //  validity test): OMP_NUM_THREADS or all cores in a serial run, 1
        //  a processor in a decomposed one unless it is set
        static int threads();

        //- The threads of a loop over n items: threads() for more than
        //  20,000, else 1 (waking them costs more)
        static int threadsFor(const label n);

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

        //- Cells the last call passed by the margin test (this processor)
        label nMarginPassed() const
        {
            return nMarginPassed_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
