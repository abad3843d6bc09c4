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
#include "stopwatch.H"
#include "delaunayGraphDim.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace delaunayGraph
{

namespace
{

//- A count not yet computed
constexpr std::size_t unknownCount = std::size_t(-1);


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


template<int Dim>
void mapRotationAwareDim
(
    const pointWeights& w,
    const double* x,
    const double* inc,
    const double* grad,
    const double* P,
    double* disp
)
{
    constexpr int nv = Dim + 1;
    const std::size_t n = w.size();
    const int* __restrict__ v = w.vertices.data();
    const double* __restrict__ e = w.weights.data();

    for (std::size_t i = 0; i < n; ++i, v += nv, e += nv)
    {
        const double* p = P + Dim*i;
        double sum[Dim] = {};
        for (int j = 0; j < nv; ++j)
        {
            const double* __restrict__ d = inc + Dim*v[j];
            const double* __restrict__ G = grad + Dim*Dim*v[j];
            const double* __restrict__ xj = x + Dim*v[j];
            double r[Dim];
            for (int k = 0; k < Dim; ++k) r[k] = p[k] - xj[k];
            for (int a = 0; a < Dim; ++a)
            {
                double s = d[a];
                for (int b = 0; b < Dim; ++b) s += G[Dim*a + b]*r[b];
                sum[a] += e[j]*s;
            }
        }
        for (int k = 0; k < Dim; ++k)
        {
            disp[Dim*i + k] += sum[k];
        }
    }
}


//- Recursive halving: see move(). Returns whether the motion was one map
//  of g
bool moveLevel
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
    const combineFunction& combine,
    const mapping& m,
    const std::size_t nInvertedAtY = unknownCount
)
{
    const int dim = g.dim();
    const std::size_t nc = g.nControlPoints();
    const double* X = g.points().data();

    stats.maxLevel = std::max(stats.maxLevel, level);
    stats.nOutside = std::max(stats.nOutside, w.nOutside);

    // Moved graph valid: map and done
    stopwatch watch;
    const std::size_t nBad =
        nInvertedAtY == unknownCount ? g.nInverted(Y, &w) : nInvertedAtY;
    stats.mapTime += watch.seconds();

    if (nBad == 0 && level >= forcedLevels)
    {
        watch.restart();
        mapIncrement(g, w, Y, P, disp, m);
        stats.mapTime += watch.seconds();
        ++stats.nSubSteps;
        return true;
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
            combine, m
        );
        return false;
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
        stats, combine, m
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
        forcedLevels, stats, combine, m
    );

    for (std::size_t i = 0; i < half.size(); ++i)
    {
        disp[i] += half[i];
    }
    return false;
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
    stopwatch watch;
    std::unique_ptr<graph> g(new graph(dim, X, nc, target));
    stats.buildTime += watch.seconds();
    ++stats.nGraphBuilds;

    watch.restart();
    g->locate(P, n, w);
    // Nothing locates in it again: the flat arrays serve the rest
    g->releaseTriangulation();
    if (combine)
    {
        combine(w.occupied);
    }

    stats.locateTime += watch.seconds();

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

    withDim(dim, [&](auto d)
    {
        mapIncrementDim<decltype(d)::value>(w, inc.data(), disp);
    });
}


void mapIncrement
(
    const graph& g,
    const pointWeights& w,
    const double* Y,
    const double* P,
    double* disp,
    const mapping& m
)
{
    if (!m.rotationAware())
    {
        mapIncrement(g, w, Y, disp);
        return;
    }
    const int dim = g.dim();
    if (w.nVerts != dim + 1)
    {
        throw error("mapIncrement: weights and dimension do not match");
    }
    if (!m.groups.empty() && m.groups.size() != g.nControlPoints())
    {
        throw error("mapIncrement: one group per control point is needed");
    }

    const std::vector<double> grad
    (
        fitGradients(g, Y, m.groups.empty() ? nullptr : m.groups.data())
    );
    std::vector<double> inc(g.allPoints(Y));
    const std::vector<double>& x = g.points();
    for (std::size_t i = 0; i < inc.size(); ++i)
    {
        inc[i] -= x[i];
    }

    withDim(dim, [&](auto d)
    {
        mapRotationAwareDim<decltype(d)::value>
        (
            w, x.data(), inc.data(), grad.data(), P, disp
        );
    });
}


motionResult move(const motion& mv, const double* disp0, motionStats& stats)
{
    const graph& g = mv.g;
    const mapping& m = mv.map;
    const motionHooks& hooks = mv.hooks;

    if (mv.w.size() != mv.n)
    {
        throw error("move: the points were not located in this graph");
    }
    if (!m.groups.empty() && m.groups.size() != g.nControlPoints())
    {
        throw error("move: one group per control point is needed");
    }

    // The graph's elements that hold points at Y, once for every attempt
    // (the caller may have checked them)
    std::size_t nInvertedAtY = 0;
    if (!mv.validAtY)
    {
        const stopwatch watch;
        nInvertedAtY = g.nInverted(mv.Y, &mv.w);
        stats.mapTime += watch.seconds();
    }

    // The rotation-aware map at the same sub-steps, before halving
    mapping rotating(m);
    rotating.kind = mapping::type::rotationAware;
    const bool fallback =
        m.kind == mapping::type::adaptive && bool(hooks.accept);

    const std::size_t nd = g.dim()*mv.n;
    motionResult result;
    for (int forced = 0; forced <= mv.maxLevels; ++forced)
    {
        result.disp.assign(disp0, disp0 + nd);
        const bool single =
            moveLevel
            (
                g, mv.w, mv.Y, mv.P, mv.n, result.disp.data(), 0,
                mv.maxLevels, forced, stats, hooks.combineOccupied, m,
                nInvertedAtY
            );

        // The rotation-aware map is not affine inside an element
        const stopwatch watch;
        const bool accepted =
            !hooks.accept
         || hooks.accept
            (
                result.disp.data(),
                single && !m.rotationAware() ? &mv.w : nullptr
            );
        stats.checkTime += watch.seconds();

        if (accepted)
        {
            result.path =
                single ? motionPath::singleMap : motionPath::subSteps;
            return result;
        }

        if (fallback)
        {
            result.disp.assign(disp0, disp0 + nd);
            moveLevel
            (
                g, mv.w, mv.Y, mv.P, mv.n, result.disp.data(), 0,
                mv.maxLevels, forced, stats, hooks.combineOccupied, rotating,
                nInvertedAtY
            );
            const stopwatch watchRotating;
            const bool acceptedRotating =
                hooks.accept(result.disp.data(), nullptr);
            stats.checkTime += watchRotating.seconds();
            if (acceptedRotating)
            {
                ++stats.nRotationAware;
                result.path = motionPath::rotationAware;
                return result;
            }
        }
        ++stats.nRejected;
    }

    std::ostringstream os;
    os  << "the graph stays valid, but the motion inverts cells of the mesh "
        << "even in " << (1 << mv.maxLevels) << " sub-steps with the graph "
        << "rebuilt at each. The boundary motion of this step is too large "
        << "for the mesh: take smaller time steps or raise maxSubSteps.";
    throw error(os.str());
}


} // End namespace delaunayGraph

// ************************************************************************* //
