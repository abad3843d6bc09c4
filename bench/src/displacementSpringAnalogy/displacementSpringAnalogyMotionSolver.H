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
    Foam::displacementSpringAnalogyMotionSolver

Group
    grpMeshMotionSolvers

Description
    Mesh motion by Batina's linear spring analogy (J.T. Batina, AIAA J. 28
    (1990) 1381-1388): the reference baseline of the benchmark.

    - Every mesh edge (polyMesh::edges()) is a linear spring of stiffness
      k_ij = 1/|x_i - x_j|, evaluated on the current points at the start of
      each time step.
    - Each step solves for the increment of the displacement: the points of
      the patches whose pointDisplacement condition fixes the value take the
      increment of their prescribed displacement; every other point solves
      sum_j k_ij (d_j - d_i) = 0 by Jacobi iterations
      d_i <- sum_j k_ij d_j / sum_j k_ij.
    - The iterations start from Batina's predictor, the increments of the
      two previous steps extrapolated linearly, 2 d^{n-1} - d^{n-2} (the
      previous increment alone on the second step, zero on the first), and
      stop when the largest change of a sweep over the largest boundary
      increment is below tolerance, or after maxIter sweeps (50 in the
      paper being reproduced).
    - Points on constraint patches (symmetryPlane, symmetry, wedge, empty)
      and on patches with a slip condition are iterated like interior points
      and projected on their constraint after every sweep
      (pointPatch::applyConstraint, as pointConstraints does; the point
      normal's plane for slip); at the end the boundary conditions and
      pointConstraints are applied as OpenFOAM's own solvers do.

    Serial only: a decomposed run, or a mesh with coupled (cyclic) patches,
    would need the springs across the coupled edges synchronised, which this
    reference implementation does not do; both are a FatalError.

Usage
    Example of the motion solver specification in dynamicMeshDict:
    \verbatim
    dynamicFvMesh       dynamicMotionSolverFvMesh;
    motionSolverLibs    (springAnalogyMotion);
    motionSolver        displacementSpringAnalogy;

    displacementSpringAnalogyCoeffs
    {
        // Jacobi sweeps per time step at most (Batina's cap in the paper)
        maxIter             50;

        // Largest change of a sweep over the largest boundary increment
        tolerance           1e-6;

        // Initial guess of the increment: extrapolate (2 d^{n-1} - d^{n-2}),
        // previous (d^{n-1}) or none (zero)
        predictor           extrapolate;
    }
    \endverbatim

    The coefficients dictionary is optional.

    \table
        Property  | Description                           | Required | Default
        maxIter   | Maximum Jacobi sweeps per time step   | no  | 50
        tolerance | Relative change that stops the sweeps | no  | 1e-6
        predictor | extrapolate, previous or none         | no  | extrapolate
    \endtable

    The stopping test is on the change of a sweep, not on the error, which
    is larger by about 1/(1 - rho) for a Jacobi spectral radius rho close
    to 1 on fine meshes. The predictor assumes a constant time step. Its
    history is not written: a restarted run starts again from a zero
    predictor.

    Linear springs do not stop cells from inverting: a convex corner moving
    diagonally can fold the cells next to it, converged or not (the reason
    for Farhat's torsional springs). The solver does not check the moved
    mesh.

See also
    Foam::displacementDelaunayGraphMotionSolver
    Foam::displacementLaplacianFvMotionSolver
    Foam::pointConstraints

SourceFiles
    displacementSpringAnalogyMotionSolver.C

\*---------------------------------------------------------------------------*/

#ifndef displacementSpringAnalogyMotionSolver_H
#define displacementSpringAnalogyMotionSolver_H

#include "displacementMotionSolver.H"
#include "Enum.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
            Class displacementSpringAnalogyMotionSolver Declaration
\*---------------------------------------------------------------------------*/

class displacementSpringAnalogyMotionSolver
:
    public displacementMotionSolver
{
public:

    // Public data types

        //- Initial guess of the increment of the free points
        enum predictorType
        {
            NONE,           //!< zero
            PREVIOUS,       //!< d^{n-1}
            EXTRAPOLATE     //!< 2 d^{n-1} - d^{n-2} (Batina)
        };

        //- Names of predictorType
        static const Enum<predictorType> predictorTypeNames;


private:

    // Private data

        // Settings

            //- Maximum Jacobi sweeps per time step
            label maxIter_;

            //- Relative change of a sweep that stops the iterations
            scalar tolerance_;

            //- Initial guess of the free points' increment
            predictorType predictor_;


        // Addressing, built on the first solve and after a topology change

            //- Whether the addressing below is up to date with the mesh
            bool addressingReady_;

            //- CSR offsets into neighbours_: point i's neighbours are
            //  neighbours_[offsets_[i]] .. neighbours_[offsets_[i+1] - 1]
            std::vector<label> offsets_;

            //- CSR neighbours: the other end of each edge of each point
            std::vector<label> neighbours_;

            //- Stiffness of each CSR entry, from the current points
            scalarList stiffness_;

            //- 1/sum_j k_ij for every point
            scalarList invDiag_;

            //- Points that are iterated: not on a fixed-value patch
            labelList freePoints_;

            //- Points whose prescribed increment is imposed
            labelList fixedPoints_;

            //- For every point, its index in constraintTensors_, or -1
            labelList constraintIndex_;

            //- Projection on the constraint (plane, line or zero) of the
            //  free points on constraint patches
            tensorField constraintTensors_;


        // Predictor history

            //- Time index of the step being solved
            label curTimeIndex_;

            //- Completed steps in the history (0, 1 or 2 matter)
            label nHistory_;

            //- Increment of the current step so far
            vectorField stepIncrement_;

            //- Increments of the two previous steps
            vectorField increment1_, increment2_;


    // Private Member Functions

        //- Read and check the coefficients, and that the run is serial
        void readCoeffs();

        //- Build the CSR graph, the fixed and free sets and the constraints
        void calcAddressing();

        //- Spring stiffnesses and the inverse diagonal on points x
        void calcStiffness(const pointField& x);

        //- Start a new step's history if the time index changed; true if
        //  this is the first solve of the step
        bool updateHistory();

        //- No copy construct
        displacementSpringAnalogyMotionSolver
        (
            const displacementSpringAnalogyMotionSolver&
        ) = delete;

        //- No copy assignment
        void operator=(const displacementSpringAnalogyMotionSolver&) = delete;


public:

    //- Runtime type information
    TypeName("displacementSpringAnalogy");


    // Constructors

        //- Construct from polyMesh and IOdictionary
        displacementSpringAnalogyMotionSolver
        (
            const polyMesh&,
            const IOdictionary&
        );

        //- Construct from components
        displacementSpringAnalogyMotionSolver
        (
            const polyMesh& mesh,
            const IOdictionary& dict,
            const pointVectorField& pointDisplacement,
            const pointIOField& points0
        );


    //- Destructor
    virtual ~displacementSpringAnalogyMotionSolver();


    // Member Functions

        //- Return point location obtained from the current motion field
        virtual tmp<pointField> curPoints() const;

        //- Solve the springs for this step's increment
        virtual void solve();

        //- Update topology: the addressing and the history are rebuilt
        virtual void updateMesh(const mapPolyMesh&);

        //- Re-read the coefficients (e.g. a changed dynamicMeshDict)
        virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
