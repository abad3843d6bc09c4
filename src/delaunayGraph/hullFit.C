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

\*---------------------------------------------------------------------------*/

#include "hullFit.H"
#include "delaunayGraph.H"

#include <algorithm>
#include <cmath>
#include <utility>

namespace delaunayGraph
{

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool solveSmall(int n, double A[4][4], double b[4])
{
    for (int c = 0; c < n; ++c)
    {
        int p = c;
        for (int r = c + 1; r < n; ++r)
        {
            if (std::abs(A[r][c]) > std::abs(A[p][c])) p = r;
        }
        if (A[p][c] == 0) return false;
        std::swap(A[p], A[c]);
        std::swap(b[p], b[c]);
        for (int r = c + 1; r < n; ++r)
        {
            const double f = A[r][c]/A[c][c];
            for (int k = c; k < n; ++k) A[r][k] -= f*A[c][k];
            b[r] -= f*b[c];
        }
    }
    for (int c = n - 1; c >= 0; --c)
    {
        for (int k = c + 1; k < n; ++k) b[c] -= A[c][k]*b[k];
        b[c] /= A[c][c];
    }
    return true;
}


void hullAffineFit
(
    const int dim,
    const std::vector<double>& x,
    const double* y,
    const std::vector<int>& hull,
    double c[3],
    double coeffs[3][4]
)
{
    const std::vector<int>& h = hull;
    std::fill(c, c + 3, 0.0);
    for (const int i : h)
    {
        for (int k = 0; k < dim; ++k) c[k] += x[dim*i + k]/h.size();
    }

    double M[4][4] = {};
    double rhs[3][4] = {};
    for (const int i : h)
    {
        double r[4] = {0, 0, 0, 0};
        for (int k = 0; k < dim; ++k) r[k] = x[dim*i + k] - c[k];
        r[dim] = 1;
        for (int a = 0; a <= dim; ++a)
        {
            for (int b = 0; b <= dim; ++b) M[a][b] += r[a]*r[b];
            for (int k = 0; k < dim; ++k)
            {
                rhs[k][a] += r[a]*(y[dim*i + k] - x[dim*i + k]);
            }
        }
    }

    for (int k = 0; k < dim; ++k)
    {
        double A[4][4];
        std::copy(&M[0][0], &M[0][0] + 16, &A[0][0]);
        std::copy(rhs[k], rhs[k] + 4, coeffs[k]);
        if (!solveSmall(dim + 1, A, coeffs[k]))
        {
            throw error("the hull of the control points is degenerate");
        }
    }
}

} // End namespace delaunayGraph

// ************************************************************************* //
