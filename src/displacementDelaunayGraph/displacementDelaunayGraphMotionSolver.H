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
    Foam::displacementDelaunayGraphMotionSolver

Group
    grpMeshMotionSolvers

Description
    Mesh motion by Delaunay graph mapping (Liu, Qin & Xia, J. Comput. Phys.
    211 (2006) 405-423). Non-iterative and independent of the cell types.

    - The Delaunay graph is the triangulation (2D) or tetrahedralisation (3D)
      of the control points: the points of the control patches, at points0.
    - Every mesh point is located in a graph element by a walk and keeps its
      barycentric weights.
    - Each time step the graph vertices move with the pointDisplacement
      boundary conditions; if a graph element that holds mesh points would
      invert, the graph is rebuilt nudged towards the target (cocircular
      ambiguities then follow the motion), then the step is halved (the
      graph rebuilt at the midway configuration), up to maxSubSteps levels;
      the moved mesh is checked (checkMeshMotion) and a motion that would
      invert a cell is sub-stepped further; if nothing works a FatalError
      stops the run before anything is written.
    - Every mesh point moves with the weighted sum of its element's vertex
      displacements; then the boundary conditions and the constraint patches
      (empty, symmetryPlane, slip, wedge, cyclic, processor) are applied as
      OpenFOAM's own solvers do (pointConstraints).

    A case one cell thick with empty front and back patches is 2D: the graph
    is triangulated in the plane of the front layer, the front-layer points
    are mapped and each back-layer point takes the displacement of its front
    partner, so both layers move alike, to the bit. Points outside the convex hull of the control points (possible
    only with cornerPointPatches or a restricted patch list) are extrapolated
    linearly from the hull element the walk ends in, and counted in the log.

    With mapping rotationAware each control point carries a displacement
    gradient fitted to its graph neighbours on the same patch (a rigid
    body: its rotation; a fixed far field: zero), and a mesh point moves
    by the barycentric sum of its element's vertex displacements plus
    their gradients times its offset from each vertex: points behind a
    sharp trailing edge, whose elements reach the far field, turn with the
    body instead of translating. Affine motions stay exact and zero motion
    moves nothing; the map is not affine inside an element, so every cell
    is checked (delaunayGraph.H).

    Decomposed runs gather the control points on every processor (sorted
    and merged by coordinates), so that each builds the same graph as the
    serial run; each processor then locates and maps its own points.

Usage
    Example of the motion solver specification in dynamicMeshDict:
    \verbatim
    dynamicFvMesh       dynamicMotionSolverFvMesh;
    motionSolverLibs    (delaunayGraphMotion);
    motionSolver        displacementDelaunayGraph;

    displacementDelaunayGraphCoeffs
    {
        // Control patches: default all non-constraint patches whose
        // pointDisplacement condition prescribes the value
        patches             (aerofoil farField);

        // Patches represented by the corners of their bounding box only
        cornerPointPatches  (farField);

        // fixed: one graph on points0 (default); everyStep: rebuild
        graphUpdate         fixed;

        // Halvings of a step before giving up
        maxSubSteps         6;

        // Write the graph as VTK at write times (and at the start):
        // postProcessing/delaunayGraph/<time>/graph.vtk
        writeGraph          false;

        // Check the moved mesh's cells; sub-step a motion that inverts any
        checkMeshMotion     true;

        // barycentric: the paper's map; rotationAware: points near a
        // body turn with it (displacement gradients fitted per patch)
        mapping             barycentric;
    }
    \endverbatim

    The coefficients dictionary is optional: with none, every patch with a
    fixed-value pointDisplacement condition is a control patch.

    \table
        Property           | Description                   | Required | Default
        patches            | Control patches (names, regex) | no  | see above
        cornerPointPatches | Patches reduced to their 2^d bounding-box corners, each moving with the patch point nearest to it | no | ()
        graphUpdate        | fixed or everyStep             | no  | fixed
        maxSubSteps        | Maximum halving levels of a step | no  | 6
        writeGraph         | Write the graph (VTK) at write times | no | false
        checkMeshMotion    | Check the moved cells, sub-step if any inverts | no | true
        mapping            | barycentric or rotationAware   | no  | barycentric
    \endtable

    With graphUpdate fixed the graph is built once on points0 and each step
    maps the total displacement while that graph stays valid: the mesh is
    then a function of the boundary displacement alone, so an oscillation
    returns exactly to the original mesh. Where the graph on points0 would
    invert, the step starts from a graph rebuilt on the current
    configuration instead, kept for the next steps while it stays valid
    (the log names its time; a restart starts from points0 again). With
    everyStep the graph is rebuilt on the current configuration at each
    time step and maps the increment, as the paper does for flap
    deployment.

    The moved mesh is checked with polyMesh::checkMeshMotion's criteria,
    on the cells that straddle graph elements only when the step was one
    map of one valid graph (a cell inside one element moves by one positive
    affine map: meshMotionCheck), on the whole mesh otherwise.

See also
    Foam::displacementLaplacianFvMotionSolver
    Foam::pointConstraints
    Foam::meshMotionCheck

SourceFiles
    displacementDelaunayGraphMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef displacementDelaunayGraphMotionSolver_H
#define displacementDelaunayGraphMotionSolver_H

#include "displacementMotionSolver.H"
#include "Enum.H"
#include "HashSet.H"
#include "bitSet.H"
#include "meshMotionCheck.H"

#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace delaunayGraph
{
    class graph;
    struct pointWeights;
    struct motionStats;
}

namespace Foam
{

/*---------------------------------------------------------------------------*\
            Class displacementDelaunayGraphMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class displacementDelaunayGraphMotionSolver
:
    public displacementMotionSolver
{
public:

    // Public data types

        //- When the graph is built
        enum graphUpdateType
        {
            FIXED,          //!< once, on points0
            EVERY_STEP      //!< on the current configuration, each step
        };

        //- Names of graphUpdateType
        static const Enum<graphUpdateType> graphUpdateTypeNames;


private:

    // Private data

        // Settings

            //- Control patches with all their points
            labelHashSet controlPatches_;

            //- Control patches reduced to their bounding-box corners
            labelHashSet cornerPatches_;

            //- Graph policy
            graphUpdateType graphUpdate_;

            //- Maximum halving levels of a step
            label maxSubSteps_;

            //- Write the graph (VTK) at write times
            bool writeGraph_;

            //- Check the moved mesh (polyMesh::checkMeshMotion) and sub-step
            //  a motion that would invert cells
            bool checkMeshMotion_;

            //- The map: rotationAware (else barycentric)
            bool rotationAware_;

            //- The group (lowest patch index) of each graph control point,
            //  for the rotation-aware gradient fit
            std::vector<int> controlGroups_;


        // Geometry

            //- Dimension of the graph: 2 for one-cell-thick (empty) cases
            label nDim_;

            //- In-plane basis of a 2D case (e1, e2, normal)
            vector e1_, e2_, normal_;


        // Control points and mapped points

            //- Whether the sets below are up to date with the mesh
            bool controlReady_;

            //- Mesh points that are located and mapped: all in 3D, the
            //  front layer in 2D
            labelList mappedPoints_;

            //- For every mesh point its index in mappedPoints_: in 2D a
            //  back-layer point takes its front partner's displacement
            labelList pointToMapped_;

            //- Local mesh points whose displacement this processor sends,
            //  one per local control candidate
            labelList controlSources_;

            //- For each graph control point (sorted, merged) its index in
            //  the gathered list of candidates of all processors
            labelList controlGathered_;

            //- Graph control points at points0, nDim_ per point
            std::vector<double> controlPoints0_;


        // Fixed graph (graphUpdate fixed)

            //- The graph on points0
            std::unique_ptr<delaunayGraph::graph> graph0_;

            //- Location of points0 in graph0_
            std::unique_ptr<delaunayGraph::pointWeights> weights0_;

            //- points0 projected, nDim_ per mapped point
            std::vector<double> points0Mapped_;

            //- Cells that straddle the elements of a fixed graph (graph0_
            //  or graphB_), and the location they are for
            bitSet checkCells_;
            const delaunayGraph::pointWeights* checkCellsOf_;

            //- The graph rebuilt where graph0_ would invert, its points'
            //  location, positions and displacement (projected) and time
            std::unique_ptr<delaunayGraph::graph> graphB_;
            std::unique_ptr<delaunayGraph::pointWeights> weightsB_;
            std::vector<double> pointsB_;
            std::vector<double> dispB_;
            word timeB_;


        //- The check of the moved mesh
        meshMotionCheck motionCheck_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs();

        //- Patch set from a coefficient entry, with checks
        labelHashSet readPatchSet(const word& key) const;

        //- Find the 2D plane, if any
        void calcGeometry();

        //- Select, gather, sort and merge the control points
        void calcControlPoints();

        //- Projection of a point or vector on the graph's space
        inline void project(const vector& v, double* x) const;

        //- Projection of the mapped points' entries of a point field,
        //  nDim_ per entry
        std::vector<double> projectMapped(const UList<vector>& pf) const;

        //- Displacement of every mesh point from that of the mapped points
        //  (nDim_ per point); a 2D graph has no normal displacement
        void unproject(const std::vector<double>& disp, vectorField& D) const;

        //- Pair the two layers of a 2D mesh (false: they do not pair)
        bool pairLayers(const boolList& inFront);

        //- Graph control-point values of a point field: gathered from all
        //  processors, in the graph's order
        std::vector<double> controlValues(const UList<vector>& pf) const;

        //- Graph control-point positions for a displacement field:
        //  controlPoints0_ plus its control values
        std::vector<double> controlPositions(const UList<vector>& disp) const;

        //- Forget the graphs (fixed) and what depends on them
        void clearGraphs();

        //- The cells whose points are not all in one graph element that
        //  holds points (in the elements of w)
        bitSet cellsToCheck(const delaunayGraph::pointWeights& w) const;

        //- Write the log line of a step
        void writeLog(const delaunayGraph::motionStats& stats) const;

        //- Write graph g with its control points at y as legacy VTK under
        //  postProcessing/delaunayGraph/<time>/graph.vtk (master only)
        void writeGraphVTK
        (
            const delaunayGraph::graph& g,
            const std::vector<double>& y,
            const word& timeName
        ) const;

        //- No copy construct
        displacementDelaunayGraphMotionSolver
        (
            const displacementDelaunayGraphMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=(const displacementDelaunayGraphMotionSolver&) = delete;


public:

    //- Runtime type information
    TypeName("displacementDelaunayGraph");


    // Constructors

        //- Construct from polyMesh and IOdictionary
        displacementDelaunayGraphMotionSolver
        (
            const polyMesh&,
            const IOdictionary&
        );

        //- Construct from components
        displacementDelaunayGraphMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict,
            const pointVectorField& pointDisplacement,
            const pointIOField& points0
        );


    //- Destructor
    virtual ~displacementDelaunayGraphMotionSolver();


    // Member Functions

        //- Return point location obtained from the current motion field
        virtual tmp<pointField> curPoints() const;

        //- Move the graph with the boundary and map the points
        virtual void solve();

        //- Update topology: the graph and the control set are rebuilt
        virtual void updateMesh(const mapPolyMesh&);

        //- Re-read the coefficients (e.g. a changed dynamicMeshDict)
        virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
