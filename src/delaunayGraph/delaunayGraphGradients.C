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
    The displacement gradients of the rotation-aware map (fitGradients): a
    least-squares fit over each graph point's neighbours of its group, the
    directions they do not span completed over all neighbours, with a
    Jacobi eigen-solver for the moment matrices' span. Plain C++, no CGAL,
    no OpenFOAM.

\*---------------------------------------------------------------------------*/

#include "delaunayGraph.H"
#include "delaunayGraphDim.H"
#include "symmetricEigen.H"

#include <algorithm>
#include <cmath>

namespace delaunayGraph
{

namespace
{

//- A direction is in the span of a vertex's neighbours where the
//  eigenvalue of their (unit-weighted) moment matrix exceeds this fraction
//  of the largest: neighbours spread by less than about 2 degrees out of
//  a line or plane (a flat patch) leave that direction to the fit over
//  all neighbours
constexpr double spanTolerance = 1e-3;




//- The least-squares gradient from the moments M = sum w dx dx^T and
//  B = sum w dd dx^T is G = B Mp, Mp the pseudo-inverse of M on its span
//  (eigenvalues above spanTolerance of the largest), whose projector goes
//  to Pr. Where M spans nothing, Mp and Pr are zero. M alone: made once
//  per graph (fitMoments).
template<int Dim>
void pseudoInverseOnSpan
(
    const double M[Dim][Dim],
    double Mp[Dim][Dim],
    double Pr[Dim][Dim]
)
{
    double A[Dim][Dim], V[Dim][Dim], l[Dim];
    std::copy(&M[0][0], &M[0][0] + Dim*Dim, &A[0][0]);
    symmetricEigen<Dim>(A, V, l);
    const double lMax = *std::max_element(l, l + Dim);

    for (int a = 0; a < Dim; ++a)
    {
        for (int b = 0; b < Dim; ++b) Mp[a][b] = Pr[a][b] = 0;
    }
    for (int e = 0; e < Dim; ++e)
    {
        if (!(lMax > 0) || l[e] <= spanTolerance*lMax) continue;
        for (int a = 0; a < Dim; ++a)
        {
            for (int b = 0; b < Dim; ++b)
            {
                Mp[a][b] += V[a][e]*V[b][e]/l[e];
                Pr[a][b] += V[a][e]*V[b][e];
            }
        }
    }
}


//- G = B Mp (Mp row-major, Dim*Dim)
template<int Dim>
void multiply(const double B[Dim][Dim], const double* Mp, double G[Dim][Dim])
{
    for (int a = 0; a < Dim; ++a)
    {
        for (int b = 0; b < Dim; ++b)
        {
            double sum = 0;
            for (int k = 0; k < Dim; ++k) sum += B[a][k]*Mp[Dim*k + b];
            G[a][b] = sum;
        }
    }
}


//- Per control point of fitMoments: Mp (same group), P (its projector),
//  Mp (all neighbours), the flag that the group spans every direction
template<int Dim>
constexpr std::size_t fitStride = 3*Dim*Dim + 1;


//- Visit the graph neighbours j of control point i apart from it at the
//  build positions: visit(j, dx = x_j - x_i, |dx|^2, whether j is a control
//  point of i's group)
template<int Dim, class Visit>
inline void forEachNeighbour
(
    const graph& g,
    const int* groups,
    const std::size_t i,
    const Visit& visit
)
{
    const std::vector<double>& x = g.points();
    const std::vector<int>& start = g.neighbourStart();
    const std::vector<int>& nbrs = g.neighbours();
    const std::size_t nc = g.nControlPoints();
    for (int n = start[i]; n < start[i + 1]; ++n)
    {
        const std::size_t j = nbrs[n];
        double dx[Dim], l2 = 0;
        for (int k = 0; k < Dim; ++k)
        {
            dx[k] = x[Dim*j + k] - x[Dim*i + k];
            l2 += dx[k]*dx[k];
        }
        if (!(l2 > 0)) continue;
        visit(j, dx, l2, j < nc && (!groups || groups[j] == groups[i]));
    }
}


template<int Dim>
void fitMomentsDim
(
    const graph& g,
    const int* groups,
    std::vector<double>& F
)
{
    const std::size_t nc = g.nControlPoints();
    constexpr std::size_t S = fitStride<Dim>;
    F.assign(S*nc, 0.0);

    for (std::size_t i = 0; i < nc; ++i)
    {
        double Mg[Dim][Dim] = {}, Ma[Dim][Dim] = {};
        forEachNeighbour<Dim>
        (
            g, groups, i,
            [&](std::size_t, const double* dx, double l2, bool same)
            {
                for (int a = 0; a < Dim; ++a)
                {
                    for (int b = 0; b < Dim; ++b)
                    {
                        const double m = dx[a]*dx[b]/l2;
                        Ma[a][b] += m;
                        if (same) Mg[a][b] += m;
                    }
                }
            }
        );

        double* f = &F[S*i];
        double (*Mpg)[Dim] = reinterpret_cast<double (*)[Dim]>(f);
        double (*Pg)[Dim] = reinterpret_cast<double (*)[Dim]>(f + Dim*Dim);
        double (*Mpa)[Dim] = reinterpret_cast<double (*)[Dim]>(f + 2*Dim*Dim);
        double Pa[Dim][Dim];
        pseudoInverseOnSpan<Dim>(Mg, Mpg, Pg);
        double trace = 0;
        for (int a = 0; a < Dim; ++a) trace += Pg[a][a];
        f[S - 1] = trace > Dim - 0.5;
        if (!f[S - 1])
        {
            pseudoInverseOnSpan<Dim>(Ma, Mpa, Pa);
        }
    }
}


template<int Dim>
void fitGradientsDim
(
    const graph& g,
    const std::vector<double>& y,
    const int* groups,
    const double* hullGradient,
    double* grad,
    const int threads
)
{
    const std::vector<double>& x = g.points();
    const std::size_t nc = g.nControlPoints();
    const std::size_t nPoints = x.size()/Dim;
    const std::vector<double>& F = g.fitMoments(groups);
    constexpr std::size_t S = fitStride<Dim>;

    // The neighbour lists made (lazily) before the threads read them;
    // each point's gradient is one thread's
    g.neighbourStart();
    #pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
    for (std::size_t i = 0; i < nPoints; ++i)
    {
        double* Gi = grad + Dim*Dim*i;
        if (i >= nc)
        {
            std::copy(hullGradient, hullGradient + Dim*Dim, Gi);
            continue;
        }
        const double* f = &F[S*i];
        const bool full = f[S - 1] != 0;

        // Moments over the same-group neighbours and over all
        double Bg[Dim][Dim] = {}, Ba[Dim][Dim] = {};
        forEachNeighbour<Dim>
        (
            g, groups, i,
            [&](std::size_t j, const double* dx, double l2, bool same)
            {
                double dd[Dim];
                for (int k = 0; k < Dim; ++k)
                {
                    dd[k] =
                        (y[Dim*j + k] - x[Dim*j + k])
                      - (y[Dim*i + k] - x[Dim*i + k]);
                }
                for (int a = 0; a < Dim; ++a)
                {
                    for (int b = 0; b < Dim; ++b)
                    {
                        const double d = dd[a]*dx[b]/l2;
                        Ba[a][b] += d;
                        if (same) Bg[a][b] += d;
                    }
                }
            }
        );

        // G = G_group P + G_all (I - P), P the projector onto the group's
        // span (G_group = G_group P already); G_group = B_group Mp_group
        double Gg[Dim][Dim], Ga[Dim][Dim];
        multiply<Dim>(Bg, f, Gg);

        // The group spans every direction (a closed body, a box): done
        if (full)
        {
            for (int a = 0; a < Dim; ++a)
            {
                for (int b = 0; b < Dim; ++b) Gi[Dim*a + b] = Gg[a][b];
            }
            continue;
        }

        const double* Pg = f + Dim*Dim;
        multiply<Dim>(Ba, f + 2*Dim*Dim, Ga);
        for (int a = 0; a < Dim; ++a)
        {
            for (int b = 0; b < Dim; ++b)
            {
                double sum = Gg[a][b] + Ga[a][b];
                for (int k = 0; k < Dim; ++k) sum -= Ga[a][k]*Pg[Dim*k + b];
                Gi[Dim*a + b] = sum;
            }
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * Member and Global Functions  * * * * * * * * * * * //

const std::vector<double>& graph::fitMoments(const int* groups) const
{
    // Compared in place: a step's fit allocates nothing here
    const std::size_t nc = nControlPoints();
    const bool same =
        groups
      ? fitGroups_.size() == nc
     && std::equal(fitGroups_.begin(), fitGroups_.end(), groups)
      : fitGroups_.empty();
    if (fitMoments_.empty() || !same)
    {
        withDim(dim(), [&](auto d)
        {
            fitMomentsDim<decltype(d)::value>(*this, groups, fitMoments_);
        });
        fitGroups_.assign(groups, groups ? groups + nc : groups);
    }
    return fitMoments_;
}


std::vector<double> fitGradients
(
    const graph& g,
    const double* Y,
    const int* groups,
    const int threads
)
{
    const int dim = g.dim();
    double hullGradient[9];
    const std::vector<double> y(g.allPoints(Y, hullGradient));
    std::vector<double> grad(dim*dim*(y.size()/dim));
    withDim(dim, [&](auto d)
    {
        fitGradientsDim<decltype(d)::value>
        (
            g, y, groups, hullGradient, grad.data(), threads
        );
    });
    return grad;
}


} // End namespace delaunayGraph

// ************************************************************************* //
