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
    Foam::delaunayGraphMotion

Description
    The work of the Delaunay graph motion solvers, apart from any OpenFOAM
    motion class: the settings, the control points, the graphs, the step
    (the motion, its constraints and its check) and the log. The solvers
    (displacementDelaunayGraphMotionSolver and the classes derived from it)
    derive from it and from their family's OpenFOAM base, and give it the
    displacement field, points0 and the dictionaries by the pure virtual
    functions below; OpenFOAM's virtual functions (solve, curPoints, the
    topology changes, read) are theirs and call the ones here. So one text
    serves ESI's displacementMotionSolver, the Foundation's (12, 13) and
    its pointMeshMovers::displacement (14 on).

    The description of the method and of its settings is the solver's
    (displacementDelaunayGraphMotionSolver.H).

SourceFiles
    delaunayGraphMotion.C
    delaunayGraphMotionIO.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphMotion_H
#define delaunayGraphMotion_H

#include "pointFields.H"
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
                     Class delaunayGraphMotion Declaration
\*---------------------------------------------------------------------------*/

class delaunayGraphMotion
{
public:

    // Public data types

        //- Names of the maps (mapping)
        static const Enum<delaunayGraph::mapping::type> mappingTypeNames;

        //- The name in messages: the solvers' (displacementDelaunayGraph)
        static const word typeName;


private:

    // Private data

        //- The mesh
        const polyMesh& mesh_;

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

            //- In a decomposed run each processor builds its share of the
            //  graph alone (delaunayGraph::share)
            bool distributedGraph_;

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

            //- graphPerRegion: a mesh of disconnected regions (an overset
            //  mesh and its background) moves each by a graph of its own
            bool graphPerRegion_ = true;


        // A mesh of disconnected regions (graphPerRegion)

            //- A region's motion, made by the whole mesh's (regions_)
            class regionMotion;

            //- The regions' motions, else empty (one region, or the mesh's
            //  motion is a region's)
            std::vector<std::unique_ptr<delaunayGraphMotion>> regions_;

            //- A region's motion: its cells and its index, else empty, -1
            bitSet regionCells_;
            label regioni_ = -1;


        // Made at the first step, again after a topology change

            //- The graph's space: 2D plane or 3D, mapped points
            std::unique_ptr<delaunayGraphSpace> space_;

            //- The control points
            std::unique_ptr<delaunayGraphControls> controls_;

            //- The control points on the hull of points0 (found once for
            //  the control set), whose displacement the virtual corners of
            //  every graph follow
            std::vector<int> controlHull_;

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

            //- With distributedGraph: the policy's graphs the control
            //  points' halo is set for (their count then; -1 none), and
            //  whether this step took the halo's values alone
            label haloGraphs_ = -1;
            bool haloStep_ = false;

            //- Blends made (nearWall_), and the one the halo is set for
            label nBlends_ = 0;
            label haloBlends_ = -1;


        // The accepted motion of the step (checkMeshMotion)

            //- The motion's result that the check accepted (nDim per
            //  mapped point)
            std::vector<double> acceptedDisp_;

            //- That result constrained: the displacement that is used
            vectorField accepted_;


        // The near-wall blend (nearWall)

            //- Its scale (0: off)
            scalar nearWallScale_ = 0;

            //- The blend, made with the first graph that needs it (kept
            //  until a wall not blended starts to deform)
            std::unique_ptr<delaunayGraph::nearWall> nearWall_;

            //- The wall groups it blends (those found deforming)
            std::vector<char> nearWallGroups_;

            //- The blend of the step's mapped points (it depends on the
            //  control points' targets alone), the same for every
            //  candidate the motion tries: the walls' rigid motions by
            //  each point's share, and the shares; empty: no blend
            std::vector<double> nearWallStep_;
            std::vector<double> nearWallShare_;

            //- The blend's rigid motions by share for the points located
            //  in from and the control points at Y (nearWallShare_ set),
            //  or empty where it adds nothing
            std::vector<double> nearWallDisplacement
            (
                const locatedDelaunayGraph& from,
                const std::vector<double>& Y,
                const std::vector<char>* movingGroups = nullptr
            );

            //- The control points' wall groups for graph from (one each
            //  of its control points, an image its original's patch), and
            //  how many are no images (nOwn)
            std::vector<int> wallGroups
            (
                const locatedDelaunayGraph& from,
                label& nOwn
            ) const;

            //- Whether a blend is made for every wall that moving flags
            bool blendCovers(const std::vector<char>& moving) const;

            //- disp with the step's blend: (1 - share) disp + the rigid
            //  motions, or nullptr where there is none
            const double* blended
            (
                const double* disp,
                std::vector<double>& buffer
            ) const;


    // Private Member Functions

        // I/O (delaunayGraphMotionIO.C)

            //- The diffusivity entry a Laplacian solver would read, or
            //  nullptr
            const entry* findDiffusivity() const;

            //- graphScale from 'diffusivity directional (kx ky kz)':
            //  1/sqrt(k_i), relative; (1 1 1) without one
            vector directionalDiffusivityScale() const;

            //- Patch set from a coefficient entry, with checks
            labelHashSet readPatchSet(const word& key) const;

            //- Whether patch patchi is an overset patch whose displacement
            //  is prescribed (a fixed-value condition): the moving
            //  boundary of an overset mesh, a control patch
            bool prescribedOverset(const label patchi) const;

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
            //  (checkMeshMotion). A FatalError if it cannot be made valid;
            //  with oneMap, one map of from (no halving) or
            //  delaunayGraph::error
            std::vector<double> moveFrom
            (
                const locatedDelaunayGraph& from,
                const std::vector<double>& Y,
                delaunayGraph::motionStats& stats,
                const delaunayGraph::mapping& map,
                const delaunayGraph::buildOptions& options,
                const bool oneMap = false
            );

            //- A step of a decomposed run with distributedGraph from the
            //  values of the control points the kept graphs read (the
            //  halo; the own ones for the walls' affinity test) instead of
            //  all: the kept graph valid at the halo's targets Y that no
            //  deforming wall needs a blend for, mapped in one (disp,
            //  from), else false (the step needs them all). A reduction
            bool haloStep
            (
                const vectorField& prescribed,
                std::vector<double>& Y,
                std::vector<double>& disp,
                const locatedDelaunayGraph*& from,
                delaunayGraph::motionStats& stats,
                const delaunayGraph::mapping& map,
                const delaunayGraph::buildOptions& options
            );

            //- With a cell zone or as a region's motion: its cells, points
            //  and held points
            void makeZone(DynamicList<label>& heldPoints);

            //- With graphPerRegion, a mesh of several disconnected regions
            //  (those a cyclicAMI joins are one), each with control points
            //  of its own: a motion per region (regions_). Whether made
            bool makeRegions();

            //- The step of a mesh of regions: each region's motion from
            //  the displacement of the step's start, its points' result
            //  kept
            void solveRegions();

            //- The region's name in the log (" region <i>"), else empty
            word regionTag() const;

            //- The held points that no condition prescribes at rest in U
            void holdAtRest(vectorField& U) const;

            //- Put the mapped displacement (nDim per mapped point) into
            //  pointDisplacement(), back in 3D, with the prescribed values
            //  and constrained; returns it as mapped, back in 3D
            tmp<vectorField> constrain(const double* disp);

            //- The accept decision on a motion's result (the mapped
            //  displacement): whether the mesh moved by it, constrained,
            //  satisfies checkMeshMotion's criteria. pointDisplacement() is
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


        //- Construct a region's motion (regionMotion): the settings of
        //  the whole mesh's motion, the region's cells
        delaunayGraphMotion
        (
            const delaunayGraphMotion& whole,
            const bitSet& cells,
            const label regioni
        );

        //- No copy construct
        delaunayGraphMotion(const delaunayGraphMotion&) = delete;

        //- No copy assignment
        void operator=(const delaunayGraphMotion&) = delete;


protected:

    // Protected Member Functions

        // What the solver gives (its family's OpenFOAM base)

            //- The solver's dictionary (its top level: ESI's IOdictionary,
            //  the Foundation's mover dictionary)
            virtual const dictionary& solverDict() const = 0;

            //- The coefficients: <type>Coeffs of solverDict, else
            //  solverDict itself
            virtual const dictionary& coeffDict() const = 0;

            //- The solver's name in messages
            virtual word solverName() const = 0;

            //- The displacement field
            virtual pointVectorField& pointDisplacement() = 0;

            //- The displacement field
            virtual const pointVectorField& pointDisplacement() const = 0;

            //- The points the displacement is from
            virtual const pointField& points0() const = 0;


        //- The mesh
        const polyMesh& mesh() const
        {
            return mesh_;
        }

        //- The time
        const Time& time() const
        {
            return mesh_.time();
        }

        //- The coefficients' dictionary name: <type>Coeffs
        const word& coeffsName() const
        {
            return coeffsName_;
        }

        //- Stop if the case gives no pointDisplacement but the fields of
        //  OpenFOAM's velocity or component solvers (pointMotionU, ...): it
        //  is told to use velocityDelaunayGraph
        static void checkDisplacement(const polyMesh& mesh);

        //- dict, after checkDisplacement (for a base's constructor)
        template<class DictType>
        static const DictType& withDisplacement
        (
            const polyMesh& mesh,
            const DictType& dict
        )
        {
            checkDisplacement(mesh);
            return dict;
        }

        //- Read and check the coefficients (the solver's constructor, once
        //  its base is made, and its read())
        void readCoeffs();

        //- The points moved by displacement D: points0 + D
        virtual tmp<pointField> movedPoints(const vectorField& D) const;

        //- Return point location obtained from the current motion field
        tmp<pointField> curPoints() const;

        //- Move the graph with the boundary and map the points
        void solve();

        //- The points or their labels changed (a topology change, a
        //  redistribution, a mapped mesh): the control points, the check
        //  and the graphs are made again at the next step
        void topologyChanged();


    // Protected Constructors

        //- Construct for a solver of the given type, whose coefficients
        //  (<type>Coeffs) may hold extraEntries besides ours (and, with
        //  solidBodyMotionFunction among them, the function's
        //  <function>Coeffs). The solver calls readCoeffs() once made
        delaunayGraphMotion
        (
            const polyMesh& mesh,
            const word& type,
            const wordList& extraEntries
        );


public:

    //- Destructor
    virtual ~delaunayGraphMotion();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
