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
    Foam::meshMotionCheckTest

Description
    Tests' and benchmarks' access to meshMotionCheck's private switches and
    counters (a friend of meshMotionCheck): the margin test on or off, its
    allowed residuals scaled, the cells it passes, the cells of each path
    and the reference's moves. Header only; for tests/apps and bench/apps,
    not for the library's users.

Usage
    \verbatim
    meshMotionCheck check(mesh);
    meshMotionCheckTest::marginTest(check, false);
    Info<< meshMotionCheckTest::nFast(check) << endl;
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef meshMotionCheckTest_H
#define meshMotionCheckTest_H

#include "meshMotionCheck.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class meshMotionCheckTest Declaration
\*---------------------------------------------------------------------------*/

class meshMotionCheckTest
{
public:

    // Static Member Functions

        //- Use the margin test (the default) or not
        static void marginTest(meshMotionCheck& check, const bool use)
        {
            check.marginTest(use);
        }

        //- Let processor faces be vouched for (the default) or not (the
        //  same on every processor)
        static void vouchTest(meshMotionCheck& check, const bool use)
        {
            check.vouchTest(use);
        }

        //- Multiply the allowed residuals (1, the default; above 1 the
        //  margin test may pass invalid cells)
        static void marginScale(meshMotionCheck& check, const scalar scale)
        {
            check.marginScale(scale);
        }

        //- Set in cells the cells the margin test passes at newPoints
        //  against the current reference
        static void marginPassedCells
        (
            const meshMotionCheck& check,
            const pointField& newPoints,
            bitSet& cells
        )
        {
            check.marginPassedCells(newPoints, cells);
        }

        //- Tetrahedra decided from their four points (builds the topology)
        static label nFast(const meshMotionCheck& check)
        {
            return check.nFast();
        }

        //- Cells with processor faces that may be vouched for (builds the
        //  topology)
        static label nProcessorCells(const meshMotionCheck& check)
        {
            return check.nProcessorCells();
        }

        //- Processor faces both sides vouched for in the last check
        static label nVouched(const meshMotionCheck& check)
        {
            return check.nVouched();
        }

        //- Cells that get the margin test (builds the topology)
        static label nMarginCells(const meshMotionCheck& check)
        {
            return check.nMarginCells();
        }

        //- How many times the reference moved
        static label nReferenceMoves(const meshMotionCheck& check)
        {
            return check.nReferenceMoves();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
