/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | delaunayGraphMotion
   \\    /   O peration     |
    \\  /    A nd           | Delaunay graph mapping for OpenFOAM
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of delaunayGraphMotion.

    delaunayGraphMotion is free software: you can redistribute it and/or
    modify it under the terms of the GNU General Public License as published
    by the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

Description
    The least-squares affine fit of the displacement of the control points
    on the hull, d = A (x - c) + b about the hull's centroid c, by which
    the graph's virtual corners move: exact for an affine motion, zero for
    a fixed hull. Plain C++ (internal to the core).

SourceFiles
    hullFit.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraph_hullFit_H
#define delaunayGraph_hullFit_H

#include <vector>

namespace delaunayGraph
{

//- Solve the n x n system A x = b (n <= 4) by Gaussian elimination with
//  partial pivoting (A destroyed, x in b); false if singular
bool solveSmall(int n, double A[4][4], double b[4]);

//- The fit over the hull points h (indices) of the control points x at
//  rest and y moved (dim per point): the centroid c, and for each
//  component k the coefficients[k] = (row k of A, b[k]). Throws error if
//  the hull is degenerate.
void hullAffineFit
(
    int dim,
    const std::vector<double>& x,
    const double* y,
    const std::vector<int>& hull,
    double c[3],
    double coeffs[3][4]
);

} // End namespace delaunayGraph

#endif

// ************************************************************************* //
