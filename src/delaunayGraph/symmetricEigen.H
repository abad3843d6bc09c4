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
    The Jacobi eigen-solver of small symmetric matrices that the gradient
    fit and the near-wall blend share. Plain C++.

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphSymmetricEigen_H
#define delaunayGraphSymmetricEigen_H

#include <cmath>

namespace delaunayGraph
{

//- Eigen-decomposition of the symmetric Dim x Dim matrix A (destroyed) by
//  cyclic Jacobi rotations: A = V diag(l) V^T, eigenvectors in V's columns
template<int Dim>
inline void symmetricEigen
(
    double A[Dim][Dim],
    double V[Dim][Dim],
    double l[Dim]
)
{
    for (int a = 0; a < Dim; ++a)
    {
        for (int b = 0; b < Dim; ++b) V[a][b] = (a == b);
    }
    for (int sweep = 0; sweep < 50; ++sweep)
    {
        double off = 0, diag = 0;
        for (int a = 0; a < Dim; ++a)
        {
            diag += A[a][a]*A[a][a];
            for (int b = a + 1; b < Dim; ++b) off += A[a][b]*A[a][b];
        }
        // Off-diagonal below 1e-15 of the diagonal (squares): converged
        // (quadratically, a few sweeps; round-off would keep a tighter
        // bound from ever being met)
        if (off <= 1e-30*diag) break;

        for (int p = 0; p < Dim; ++p)
        {
            for (int q = p + 1; q < Dim; ++q)
            {
                if (A[p][q] == 0) continue;
                const double theta = 0.5*(A[q][q] - A[p][p])/A[p][q];
                const double t =
                    (theta >= 0 ? 1 : -1)
                   /(std::abs(theta) + std::sqrt(theta*theta + 1));
                const double c = 1/std::sqrt(t*t + 1), s = t*c;
                for (int k = 0; k < Dim; ++k)
                {
                    const double akp = A[k][p], akq = A[k][q];
                    A[k][p] = c*akp - s*akq;
                    A[k][q] = s*akp + c*akq;
                }
                for (int k = 0; k < Dim; ++k)
                {
                    const double apk = A[p][k], aqk = A[q][k];
                    A[p][k] = c*apk - s*aqk;
                    A[q][k] = s*apk + c*aqk;
                }
                for (int k = 0; k < Dim; ++k)
                {
                    const double vkp = V[k][p], vkq = V[k][q];
                    V[k][p] = c*vkp - s*vkq;
                    V[k][q] = s*vkp + c*vkq;
                }
            }
        }
    }
    for (int a = 0; a < Dim; ++a) l[a] = A[a][a];
}

} // End namespace delaunayGraph

#endif

// ************************************************************************* //
