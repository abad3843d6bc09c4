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
    The per-step map and the sub-stepping of delaunayGraph: plain C++, no
    CGAL, no OpenFOAM.

\*---------------------------------------------------------------------------*/

#include "delaunayGraph.H"

#include <algorithm>
#include <chrono>
#include <sstream>

namespace delaunayGraph
{

namespace
{

typedef std::chrono::steady_clock clock;

double seconds(clock::time_point since)
{
    return std::chrono::duration<double>(clock::now() - since).count();
}


template<int Dim>
void mapIncrementDim
(
    const pointWeights& w,
    const double* inc,
    double* disp
)
{
    constexpr int nv = Dim + 1;
    const std::size_t n = w.size();
    const int* __restrict__ v = w.vertices.data();
    const double* __restrict__ e = w.weights.data();

    for (std::size_t i = 0; i < n; ++i, v += nv, e += nv)
    {
        double sum[Dim] = {};
        for (int j = 0; j < nv; ++j)
        {
            const double* __restrict__ d = inc + Dim*v[j];
            for (int k = 0; k < Dim; ++k)
            {
                sum[k] += e[j]*d[k];
            }
        }
        for (int k = 0; k < Dim; ++k)
        {
            disp[Dim*i + k] += sum[k];
        }
    }
}


//- Recursive halving: see move()
void moveLevel
(
    const graph& g,
    const pointWeights& w,
    const double* Y,
    const double* P,
    const std::size_t n,
    double* disp,
    const int level,
    const int maxLevels,
    const int forcedLevels,
    motionStats& stats,
    const combineFunction& combine
)
{
    const int dim = g.dim();
    const std::size_t nc = g.nControlPoints();
    const double* X = g.points().data();

    stats.maxLevel = std::max(stats.maxLevel, level);
    stats.nOutside = std::max(stats.nOutside, w.nOutside);

    // Moved graph valid: map and done
    auto t0 = clock::now();
    const std::size_t nBad = g.nInverted(Y, &w);
    stats.mapTime += seconds(t0);

    if (nBad == 0 && level >= forcedLevels)
    {
        t0 = clock::now();
        mapIncrement(g, w, Y, disp);
        stats.mapTime += seconds(t0);
        ++stats.nSubSteps;
        return;
    }

    // First the same configuration, triangulated nudged towards Y: the
    // inversions may be the graph's arbitrary choices among cocircular
    // points, which the motion then decides
    if (nBad && !g.nudged())
    {
        pointWeights wN;
        const std::unique_ptr<graph> gN
        (
            buildAndLocate(dim, X, nc, P, n, wN, stats, Y, combine)
        );
        moveLevel
        (
            *gN, wN, Y, P, n, disp, level, maxLevels, forcedLevels, stats,
            combine
        );
        return;
    }

    if (level >= maxLevels)
    {
        std::ostringstream os;
        os  << nBad << " of " << g.nElements()
            << " Delaunay graph elements invert even after " << maxLevels
            << " halvings of the step (" << (1 << maxLevels)
            << " sub-steps). The boundary motion of this step is too large "
            << "or folds the boundary onto itself: check the prescribed "
            << "displacement, take smaller time steps, or raise maxSubSteps.";
        throw error(os.str());
    }

    // Midway control configuration
    std::vector<double> M(dim*nc);
    for (std::size_t i = 0; i < M.size(); ++i)
    {
        M[i] = 0.5*(X[i] + Y[i]);
    }

    // First half with this graph (halving further as needed)
    std::vector<double> half(dim*n, 0.0);
    moveLevel
    (
        g, w, M.data(), P, n, half.data(), level + 1, maxLevels, forcedLevels,
        stats, combine
    );

    // Rebuild the graph at the midway configuration and locate the points
    // where the first half put them
    std::vector<double> PM(P, P + dim*n);
    for (std::size_t i = 0; i < PM.size(); ++i)
    {
        PM[i] += half[i];
    }

    pointWeights wM;
    const std::unique_ptr<graph> gM
    (
        buildAndLocate(dim, M.data(), nc, PM.data(), n, wM, stats, Y, combine)
    );

    // Second half from there
    moveLevel
    (
        *gM, wM, Y, PM.data(), n, half.data(), level + 1, maxLevels,
        forcedLevels, stats, combine
    );

    for (std::size_t i = 0; i < half.size(); ++i)
    {
        disp[i] += half[i];
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

std::unique_ptr<graph> buildAndLocate
(
    int dim,
    const double* X,
    std::size_t nc,
    const double* P,
    std::size_t n,
    pointWeights& w,
    motionStats& stats,
    const double* target,
    const combineFunction& combine
)
{
    auto t0 = clock::now();
    std::unique_ptr<graph> g(new graph(dim, X, nc, target));
    stats.buildTime += seconds(t0);
    ++stats.nGraphBuilds;

    t0 = clock::now();
    g->locate(P, n, w);
    if (combine)
    {
        combine(w.occupied);
    }

    stats.locateTime += seconds(t0);

    return g;
}


void mapIncrement
(
    const graph& g,
    const pointWeights& w,
    const double* Y,
    double* disp
)
{
    const int dim = g.dim();
    if (w.nVerts != dim + 1)
    {
        throw error("mapIncrement: weights and dimension do not match");
    }

    std::vector<double> inc(g.allPoints(Y));
    const std::vector<double>& x = g.points();
    for (std::size_t i = 0; i < inc.size(); ++i)
    {
        inc[i] -= x[i];
    }

    if (dim == 2)
    {
        mapIncrementDim<2>(w, inc.data(), disp);
    }
    else
    {
        mapIncrementDim<3>(w, inc.data(), disp);
    }
}


void move
(
    const graph& g,
    const pointWeights& w,
    const double* Y,
    const double* P,
    std::size_t n,
    double* disp,
    int maxLevels,
    motionStats& stats,
    const motionHooks& hooks
)
{
    if (w.size() != n)
    {
        throw error("move: the points were not located in this graph");
    }

    // Work on a copy so that disp is untouched when the motion fails
    const std::size_t nd = g.dim()*n;
    for (int forced = 0; forced <= maxLevels; ++forced)
    {
        std::vector<double> result(disp, disp + nd);
        const int nBuilds = stats.nGraphBuilds, nSubSteps = stats.nSubSteps;
        moveLevel
        (
            g, w, Y, P, n, result.data(), 0, maxLevels, forced, stats,
            hooks.combineOccupied
        );
        const bool single =
            stats.nGraphBuilds == nBuilds && stats.nSubSteps == nSubSteps + 1;

        const auto t0 = clock::now();
        const bool accepted =
            !hooks.accept || hooks.accept(result.data(), single ? &w : nullptr);
        stats.checkTime += seconds(t0);

        if (accepted)
        {
            std::copy(result.begin(), result.end(), disp);
            return;
        }
        ++stats.nRejected;
    }

    std::ostringstream os;
    os  << "the graph stays valid, but the motion inverts cells of the mesh "
        << "even in " << (1 << maxLevels) << " sub-steps with the graph "
        << "rebuilt at each. The boundary motion of this step is too large "
        << "for the mesh: take smaller time steps or raise maxSubSteps.";
    throw error(os.str());
}


} // End namespace delaunayGraph

// ************************************************************************* //
