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
       displacements. Near a wall whose motion is not affine (a terrain, a
       deforming body) points also follow the wall's local rigid motion,
       by the square of their weight on that wall, faded out beside walls
       of other motions (delaunayGraph::nearWall, nearWall 0 turns it off):
       the cells beside it turn with it, as an elastic solver's do. Walls
       moving affinely (rigid bodies) are mapped without it.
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
    with the motion beside them. A mesh of disconnected regions (an
    overset mesh and its background) is moved by a graph per region, of
    the region's own control patches (graphPerRegion; regions a cyclicAMI
    joins are one). graphScale triangulates the graph in
    scaled coordinates, which joins points across a direction as a
    directional diffusivity does; without it, a 'diffusivity directional
    (k)' left in the case gives the factors 1/sqrt(k). An affine motion of
    the whole boundary is exact inside (with mirror images, one symmetric
    about their planes), zero motion moves nothing (each option in full:
    docs/reference.md).

    Decomposed runs gather the control points on every processor (sorted
    and merged by coordinates), so that each builds the same graph as the
    serial run; each processor then locates and maps its own points. With
    distributedGraph each builds only its share of that graph: the
    elements that hold its points (and, for the rotation-aware map, those
    around their vertices), from the control points near them, grown until
    no control point is inside their circumspheres (CGAL's exact test):
    the serial graph's elements, vertex for vertex; a step of a kept graph
    then takes only the control points' values its share and the near-wall
    blend read (a halo), where the hull of the control points stays at
    rest and no wall starts to deform.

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
        // with it. 0: off
        nearWall            2;

        // Mirror the control points across the flat sliding patches that
        // bound the mesh: their points slide with the motion beside them
        // (exact for affine motions symmetric about them only)
        mirrorSlipPatches   true;

        // Decomposed runs: each processor builds only its share of the
        // graph (the elements holding its points), not the whole
        distributedGraph    false;

        // A mesh of disconnected regions (an overset mesh and its
        // background): a graph for each, of its own control patches
        graphPerRegion      true;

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
        nearWall           | Near-wall blend's scale (0: off) | no | 2
        mirrorSlipPatches  | Images across sliding planes | no | true
        distributedGraph   | Each processor its share of the graph | no | false
        graphPerRegion     | A graph per disconnected region | no | true
    \endtable

    The entries and their defaults are those of delaunayGraphOptions, the
    one list that the solver reads and checks them by (an unknown entry's
    FatalIOError prints it); the last five serve special set-ups.

    With graphUpdate fixed the graph is built once on points0 and each step
    maps the total displacement while that graph stays valid: the mesh is
    then a function of the boundary displacement alone, so an oscillation
    returns exactly to the original mesh. Where the graph on points0 would
    invert, the step starts from that graph repaired: the mesh points in
    the elements that would invert located anew at the current
    configuration, in a local Delaunay graph of the control points there
    (the elements that hold them those of a graph rebuilt whole), the other
    points mapped as before; where the repair does not map the step in one,
    from a graph rebuilt whole on the current configuration (always, with
    mapping rotationAware). Either is kept
    for the next steps while it stays valid (the log names its time; a
    restart starts from points0 again). With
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

    The solver is a thin adapter: the work is delaunayGraphMotion's (which
    derives from no OpenFOAM motion class); this class derives from it and
    from its OpenFOAM family's base, which owns the displacement field and
    points0: ESI's displacementMotionSolver (motionSolver and
    displacementMotionSolver selection), the Foundation's
    displacementMotionSolver (12, 13: motionSolver selection; topoChange,
    distribute and mapMesh make the graphs again) and its
    pointMeshMovers::displacement (14 on: pointMeshMover selection,
    newPoints). On the Foundation, the solver's entries are in the mover
    dictionary, the coefficients in its <type>Coeffs sub-dictionary.

See also
    Foam::delaunayGraphMotion
    Foam::displacementLaplacianFvMotionSolver
    Foam::pointConstraints
    Foam::meshMotionCheck
    Foam::delaunayGraphOptions

SourceFiles
    displacementDelaunayGraphMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef displacementDelaunayGraphMotionSolver_H
#define displacementDelaunayGraphMotionSolver_H

#if defined(OPENFOAM_ORG) && OPENFOAM_ORG >= 14
    #include "displacement_pointMeshMover.H"
#else
    #include "displacementMotionSolver.H"
#endif
#include "delaunayGraphMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The OpenFOAM base of the family: it owns pointDisplacement and points0
#if defined(OPENFOAM_ORG) && OPENFOAM_ORG >= 14
typedef pointMeshMovers::displacement delaunayGraphMotionBase;
#else
typedef displacementMotionSolver delaunayGraphMotionBase;
#endif

/*---------------------------------------------------------------------------*\
            Class displacementDelaunayGraphMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class displacementDelaunayGraphMotionSolver
:
    public delaunayGraphMotionBase,
    public delaunayGraphMotion
{
    // Private data

        #if defined(OPENFOAM_ORG)
        //- The solver's dictionary: the Foundation's motion solvers keep
        //  none
        const dictionary dict_;
        #endif


    // Private Member Functions

        #if defined(OPENFOAM_ORG)
        //- The solver's dictionary from the one it is given: the
        //  Foundation's selection gives its <type>Coeffs sub-dictionary
        //  where there is one (13's motionSolver::New, 14's
        //  pointMeshMover::New, also a sub-dictionary named <type>), whose
        //  parent is the solver's (the mover's) dictionary
        static const dictionary& solverDictOf
        (
            const dictionary& dict,
            const word& type
        );
        #endif

        //- No copy construct
        displacementDelaunayGraphMotionSolver
        (
            const displacementDelaunayGraphMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=(const displacementDelaunayGraphMotionSolver&) = delete;


protected:

    // Protected Member Functions

        // What delaunayGraphMotion is given

            //- The solver's dictionary
            virtual const dictionary& solverDict() const;

            //- The coefficients: <type>Coeffs, else the solver's dictionary
            virtual const dictionary& coeffDict() const;

            //- The solver's name in messages
            virtual word solverName() const;

            //- The displacement field
            virtual pointVectorField& pointDisplacement();

            //- The displacement field
            virtual const pointVectorField& pointDisplacement() const;

            //- The points the displacement is from
            virtual const pointField& points0() const;


    // Protected Constructors

        //- Construct for a derived solver of the given type, whose
        //  coefficients (<type>Coeffs) may hold extraEntries besides ours
        //  (and, with solidBodyMotionFunction among them, the function's
        //  <function>Coeffs)
        displacementDelaunayGraphMotionSolver
        (
            #if defined(OPENFOAM_ORG) && OPENFOAM_ORG < 14
            const word& name,
            #endif
            const polyMesh& mesh,
            #if defined(OPENFOAM_ORG)
            const dictionary& dict,
            #else
            const IOdictionary& dict,
            #endif
            const word& type,
            const wordList& extraEntries
        );


public:

    //- Runtime type information
    TypeName("displacementDelaunayGraph");


    // Constructors

        #if defined(OPENFOAM_ORG)
        //- Construct from the mover's name (12, 13), mesh and dictionary
        displacementDelaunayGraphMotionSolver
        (
            #if OPENFOAM_ORG < 14
            const word& name,
            #endif
            const polyMesh& mesh,
            const dictionary& dict
        );
        #else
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
        #endif


    //- Destructor
    virtual ~displacementDelaunayGraphMotionSolver();


    // Member Functions

        //- The mesh and its time (both bases have them)
        using delaunayGraphMotion::mesh;
        using delaunayGraphMotion::time;

        //- Return point location obtained from the current motion field
        virtual tmp<pointField> curPoints() const;

        //- Move the graph with the boundary and map the points
        virtual void solve();

        #if defined(OPENFOAM_ORG)
        //- Update for a topology change: the graphs are made again
        virtual void topoChange(const polyTopoChangeMap&);

        //- Update for a redistribution (load balancing): the graphs are
        //  made again
        virtual void distribute(const polyDistributionMap&);

        //- Update from another mesh: the graphs are made again
        virtual void mapMesh(const polyMeshMap&);

        #if OPENFOAM_ORG >= 14
        //- The moved points: solve, then curPoints
        virtual tmp<pointField> newPoints();
        #endif
        #else
        //- Update topology: the graph and the control set are rebuilt
        virtual void updateMesh(const mapPolyMesh&);

        //- Re-read the coefficients (e.g. a changed dynamicMeshDict)
        virtual bool read();
        #endif
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
