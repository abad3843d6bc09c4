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
    Each time step:

    1. The control points (the points of the control patches at points0,
       delaunayGraphControls) are triangulated (2D) or tetrahedralised
       (3D): the Delaunay graph. Every mesh point is located in a graph
       element by a walk and keeps its barycentric weights
       (locatedDelaunayGraph). With graphUpdate fixed this is done once, on
       points0; with everyStep on the current configuration each step.
    2. The graph vertices move with the pointDisplacement boundary
       conditions.
    3. If a graph element that holds mesh points would invert, the graph is
       rebuilt nudged towards the target (cocircular ambiguities then follow
       the motion), then the step is halved (the graph rebuilt at the midway
       configuration), up to maxSubSteps levels.
    4. Every mesh point moves with the weighted sum of its element's vertex
       displacements. With nearWall above 0, near a wall whose motion is
       not affine (a terrain, a deforming body) points also follow the
       wall's local rigid motion, faded by their weight on that wall
       (delaunayGraph::nearWall): the cells beside it turn with it, as an
       elastic solver's do. Walls moving affinely are mapped without it.
    5. The displacement is constrained (displacementConstraints): OpenFOAM's
       pointConstraints (fixed values, slip, symmetry, wedge, cyclic,
       processor, corners), then the sliding points are put back on their
       planes with normals that do not move.
    6. The moved mesh, with the constrained displacement that is used, is
       checked with polyMesh::checkMeshMotion's criteria (checkMeshMotion):
       a motion that would invert a cell is done again, first with the
       rotation-aware map (below; mapping adaptive), then in more
       sub-steps, and if it still would, a FatalError stops the run before
       anything is written.

    A case one cell thick with empty front and back patches is 2D
    (delaunayGraphSpace). The graph has 2^d virtual corners beyond the
    control points' bounding box, moving with the affine fit of the hull's
    displacement (delaunayGraph.H). The maps (mapping): barycentric, the
    paper's; rotationAware, with displacement gradients fitted per patch,
    so that points beside a turning body turn with it; adaptive (the
    default), the barycentric map wherever the check passes it and the
    rotation-aware one for the steps it refuses. By default the control
    points' mirror images across the flat sliding patches that bound the
    mesh join the graph (mirrorSlipPatches), so that those patches slide
    with the motion beside them. graphScale triangulates the graph in
    scaled coordinates, which joins points across a direction as a
    directional diffusivity does; without it, a 'diffusivity directional
    (k)' left in the case gives the factors 1/sqrt(k). An affine motion of
    the whole boundary is exact inside (with mirror images, one symmetric
    about their planes), zero motion moves nothing (each option in full:
    docs/reference.md).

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

        // Write the graph that moves the mesh as VTK at write times:
        // postProcessing/delaunayGraph/<time>/graph.vtk
        writeGraph          false;

        // Check the moved mesh's cells; sub-step a motion that inverts any
        checkMeshMotion     true;

        // adaptive: the paper's barycentric map, and for a step the mesh
        // check refuses the rotation-aware one (points near a body turn
        // with it) before halving; barycentric or rotationAware: that map
        mapping             adaptive;

        // Points near a wall whose motion is not affine (a terrain, a
        // deforming body) follow its local rigid motion, fitted over 3
        // nearWall times their distance from it: the cells beside it turn
        // with it. 0: off; 2 serves OpenFOAM's SnakeRiverCanyon
        nearWall            0;

        // Mirror the control points across the flat sliding patches that
        // bound the mesh: their points slide with the motion beside them
        // (exact for affine motions symmetric about them only)
        mirrorSlipPatches   true;

        // Factors of the coordinates the graph is triangulated in, along
        // x, y and z: below 1 joins points across that direction
        graphScale          (1 1 1);
    }
    \endverbatim

    The coefficients dictionary is optional: with none, every patch with a
    fixed-value pointDisplacement condition is a control patch. A
    misspelt dictionary name (a sub-dictionary whose name begins with
    displacementDelaunayGraph but is not displacementDelaunayGraphCoeffs)
    is a FatalIOError; so is a wall patch whose condition is calculated (a
    body that would silently not move). A zeroGradient wall slides along
    itself, as slip; any other patch whose condition neither prescribes nor
    constrains the displacement is named in a warning. A case of the
    velocity solvers (pointMotionU...) is told to use velocityDelaunayGraph.

    \table
        Property        | Description                  | Required | Default
        patches         | Control patches              | no | the fixed-value patches
        graphUpdate     | fixed or everyStep           | no | fixed
        mapping         | adaptive, barycentric, rotationAware | no | adaptive
        checkMeshMotion | Check the moved mesh         | no | true
        maxSubSteps     | Halvings of a step allowed   | no | 6
        writeGraph      | Write the graph as VTK       | no | false
        graphScale      | Factors of the graph's axes  | no | a directional diffusivity's, else (1 1 1)
        cornerPointPatches | Patches by their corners  | no | ()
        nearWall           | Near-wall blend's scale (0: off) | no | 0
        mirrorSlipPatches  | Images across sliding planes | no | true
    \endtable

    The entries and their defaults are those of delaunayGraphOptions, the
    one list that the solver reads and checks them by (an unknown entry's
    FatalIOError prints it); the last three serve special set-ups.

    With graphUpdate fixed the graph is built once on points0 and each step
    maps the total displacement while that graph stays valid: the mesh is
    then a function of the boundary displacement alone, so an oscillation
    returns exactly to the original mesh. Where the graph on points0 would
    invert, the step starts from a graph rebuilt on the current
    configuration instead, kept for the next steps while it stays valid
    (the log names its time; a restart starts from points0 again). With
    everyStep the graph is rebuilt on the current configuration at each
    time step and maps the increment, as the paper does for flap
    deployment. writeGraph writes the graph the step started from: with
    fixed the graph on points0 at the start time and the graph in use at
    each write time; with everyStep the step's graph before
    (<time>-before) and after the motion.

    When a step is one map of one valid graph, only the cells that
    straddle graph elements, and those with a point that the constraints
    moved, are checked (a cell inside one element moves by one positive
    affine map: meshMotionCheck); where those are more than a third of the
    mesh, and after sub-stepping, the whole mesh is.

See also
    Foam::displacementLaplacianFvMotionSolver
    Foam::pointConstraints
    Foam::meshMotionCheck
    Foam::delaunayGraphOptions

SourceFiles
    displacementDelaunayGraphMotionSolver.C
    displacementDelaunayGraphMotionSolverIO.C

\*---------------------------------------------------------------------------*/

#ifndef displacementDelaunayGraphMotionSolver_H
#define displacementDelaunayGraphMotionSolver_H

#include "displacementMotionSolver.H"
#include "Enum.H"
#include "HashSet.H"
#include "delaunayGraphSpace.H"
#include "delaunayGraphControls.H"
#include "locatedDelaunayGraph.H"
#include "delaunayGraphUpdate.H"
#include "displacementConstraints.H"
#include "meshMotionCheck.H"
#include "nearWall.H"

#include <memory>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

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

        //- Names of the maps (mapping)
        static const Enum<delaunayGraph::mapping::type> mappingTypeNames;


private:

    // Private data

        //- The coefficients' dictionary name: <type>Coeffs
        const word coeffsName_;

        //- Entries of a derived solver's coefficients beside ours
        const wordList extraEntries_;

        // Settings

            //- Control patches with all their points
            labelHashSet controlPatches_;

            //- Control patches reduced to their bounding-box corners
            labelHashSet cornerPatches_;

            //- Graph policy: a delaunayGraphUpdate type
            word graphUpdateType_;

            //- Maximum halving levels of a step
            label maxSubSteps_;

            //- Write the graph (VTK) at write times
            bool writeGraph_;

            //- Check the moved mesh (polyMesh::checkMeshMotion) and sub-step
            //  a motion that would invert cells
            bool checkMeshMotion_;

            //- The map: barycentric, rotationAware, or adaptive (the
            //  barycentric map, and rotation-aware where the mesh check
            //  refuses it)
            delaunayGraph::mapping::type mapping_;

            //- mirrorSlipPatches: the control points' images across the
            //  flat sliding patches that bound the mesh
            bool mirrorSlipPatches_;

            //- graphScale: factors of the graph's coordinates along x, y
            //  and z
            vector graphScale_;

            //- No graphScale given: the factors came from a directional
            //  diffusivity left by a Laplacian solver
            bool graphScaleFromDiffusivity_;

            //- The cell zone this solver moves (cellZone, as
            //  dynamicMultiMotionSolverFvMesh gives it), else empty: the
            //  whole mesh
            word cellZoneName_;


        // Made at the first step, again after a topology change

            //- The graph's space: 2D plane or 3D, mapped points
            std::unique_ptr<delaunayGraphSpace> space_;

            //- The control points
            std::unique_ptr<delaunayGraphControls> controls_;

            //- The constraints on the displacement
            std::unique_ptr<displacementConstraints> constraints_;

            //- The check of the moved mesh
            std::unique_ptr<meshMotionCheck> motionCheck_;

            //- With a cell zone: its cells (the check's), its points (the
            //  moved ones), and its held points that no condition
            //  prescribes (where it meets other cells or a cyclicAMI
            //  patch): control points that do not move
            bitSet zoneCells_;
            bitSet zonePoints_;
            labelList heldAtRest_;


            //- The graph policy (graphUpdate), with the graphs it built
            autoPtr<delaunayGraphUpdate> graphUpdate_;


        // The accepted motion of the step (checkMeshMotion)

            //- The motion's result that the check accepted (nDim per
            //  mapped point)
            std::vector<double> acceptedDisp_;

            //- That result constrained: the displacement that is used
            vectorField accepted_;


        // The near-wall blend (nearWall)

            //- Its scale (0: off)
            scalar nearWallScale_ = 0;

            //- The blend of the graph it was made for
            mutable std::unique_ptr<delaunayGraph::nearWall> nearWall_;
            mutable const delaunayGraph::graph* nearWallGraph_ = nullptr;

            //- The wall groups it blends (those found deforming)
            mutable std::vector<char> nearWallGroups_;

            //- The control points' targets of the step
            const std::vector<double>* stepTargets_ = nullptr;

            //- disp with the blend for the graph of from, or nullptr
            //  where it adds nothing
            const double* blended
            (
                const double* disp,
                const locatedDelaunayGraph& from,
                std::vector<double>& buffer
            ) const;


    // Private Member Functions

        // I/O (displacementDelaunayGraphMotionSolverIO.C)

            //- Read and check the coefficients
            void readCoeffs();

            //- The diffusivity entry a Laplacian solver would read, or
            //  nullptr
            const entry* findDiffusivity() const;

            //- graphScale from 'diffusivity directional (kx ky kz)':
            //  1/sqrt(k_i), relative; (1 1 1) without one
            vector directionalDiffusivityScale() const;

            //- Patch set from a coefficient entry, with checks
            labelHashSet readPatchSet(const word& key) const;

            //- Stop on a misspelt coefficients dictionary, and on patches
            //  that neither prescribe nor constrain the displacement
            void checkUserMistakes() const;

            //- Write the log line of a step that started from graph g
            void writeLog
            (
                const delaunayGraph::motionStats& stats,
                const locatedDelaunayGraph* g
            ) const;

            //- Write graph g with its control points at y as legacy VTK
            //  under postProcessing/delaunayGraph/<time>/graph.vtk (master
            //  only)
            void writeGraphVTK
            (
                const delaunayGraph::graph& g,
                const std::vector<double>& y,
                const word& timeName
            ) const;


        // The step

            //- Make the space, the control points, the constraints and the
            //  check, and forget the graphs (first step, topology change)
            void makeControls();

            //- Forget the graphs
            void clearGraphs();

            //- The map of the step (mapping), with the control points'
            //  groups where it fits gradients
            delaunayGraph::mapping motionMapping() const;

            //- The motion from graph from to the control positions Y: the
            //  mapped displacement it reaches, accepted by the check
            //  (checkMeshMotion). A FatalError if it cannot be made valid
            std::vector<double> moveFrom
            (
                const locatedDelaunayGraph& from,
                const std::vector<double>& Y,
                delaunayGraph::motionStats& stats,
                const delaunayGraph::mapping& map,
                const delaunayGraph::combineFunction& combine
            );

            //- With a cell zone: its cells, points and held points
            void makeZone(DynamicList<label>& heldPoints);

            //- The held points that no condition prescribes at rest in U
            void holdAtRest(vectorField& U) const;

            //- Put the mapped displacement (nDim per mapped point) into
            //  pointDisplacement_, back in 3D, with the prescribed values
            //  and constrained; returns it as mapped, back in 3D
            tmp<vectorField> constrain(const double* disp);

            //- The accept decision on a motion's result (the mapped
            //  displacement): whether the mesh moved by it, constrained,
            //  satisfies checkMeshMotion's criteria. pointDisplacement_ is
            //  its scratch space (OpenFOAM's constraints work on it); an
            //  accepted result and its constrained displacement are kept
            //  (acceptedDisp_, accepted_) for solve() to write. single: the
            //  location of the points if the result is one map of one valid
            //  graph (from), else null.
            bool accept
            (
                const double* disp,
                const delaunayGraph::pointWeights* single,
                const locatedDelaunayGraph& from
            );

            //- Whether the mesh moved by the constrained displacement D
            //  (mapped: before the constraints) is valid; single as for
            //  accept
            bool validMotion
            (
                const vectorField& D,
                const vectorField& mapped,
                const delaunayGraph::pointWeights* single,
                const locatedDelaunayGraph& from
            ) const;


        //- dict, after a check that the case gives a displacement: a case
        //  of OpenFOAM's velocity solvers (pointMotionU, pointMotionUx, ...
        //  and no pointDisplacement) is told to use velocityDelaunayGraph
        static const IOdictionary& withDisplacement
        (
            const polyMesh& mesh,
            const IOdictionary& dict
        );

        //- No copy construct
        displacementDelaunayGraphMotionSolver
        (
            const displacementDelaunayGraphMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=(const displacementDelaunayGraphMotionSolver&) = delete;


protected:

    // Protected Member Functions

        //- The points moved by displacement D: points0 + D
        virtual tmp<pointField> movedPoints(const vectorField& D) const;


    // Protected Constructors

        //- Construct for a derived solver of the given type, whose
        //  coefficients (<type>Coeffs) may hold extraEntries besides ours
        //  (and, with solidBodyMotionFunction among them, the function's
        //  <function>Coeffs)
        displacementDelaunayGraphMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict,
            const word& type,
            const wordList& extraEntries
        );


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
