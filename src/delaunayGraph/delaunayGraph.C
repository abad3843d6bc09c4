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
    double* disp,
    const int threads
)
{
    constexpr int nv = Dim + 1;
    const std::size_t n = w.size();

    // Each point's one thread's
    #pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        const int* __restrict__ v = w.vertices.data() + nv*i;
        const double* __restrict__ e = w.weights.data() + nv*i;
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
    const buildOptions& options,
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
        nInvertedAtY == unknownCount
      ? options.total(g.nInverted(Y, &w))
      : nInvertedAtY;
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
            buildAndLocate(dim, X, nc, P, n, wN, stats, Y, options)
        );
        moveLevel
        (
            *gN, wN, Y, P, n, disp, level, maxLevels, forcedLevels, stats,
            options, m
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
        stats, options, m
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
        buildAndLocate(dim, M.data(), nc, PM.data(), n, wM, stats, Y, options)
    );

    // Second half from there
    moveLevel
    (
        *gM, wM, Y, PM.data(), n, half.data(), level + 1, maxLevels,
        forcedLevels, stats, options, m
    );

    for (std::size_t i = 0; i < half.size(); ++i)
    {
        disp[i] += half[i];
    }
    return false;
}

inline double sqr(const double x)
{
    return x*x;
}


//- The circumsphere of a simplex (dim + 1 points, dim coordinates each):
//  centre c and squared radius; false if it is flat to round-off
bool circumsphere(const int dim, const double* const* v, double* c, double& r2)
{
    // 2 (v_k - v_0) . c' = |v_k - v_0|^2, c' = c - v_0: Cramer's rule
    double A[3][3] = {}, b[3] = {};
    for (int k = 0; k < dim; ++k)
    {
        for (int a = 0; a < dim; ++a)
        {
            A[k][a] = 2*(v[k + 1][a] - v[0][a]);
            b[k] += sqr(v[k + 1][a] - v[0][a]);
        }
    }
    auto det = [dim](const double M[3][3])
    {
        return
            dim == 2
          ? M[0][0]*M[1][1] - M[0][1]*M[1][0]
          : M[0][0]*(M[1][1]*M[2][2] - M[1][2]*M[2][1])
          - M[0][1]*(M[1][0]*M[2][2] - M[1][2]*M[2][0])
          + M[0][2]*(M[1][0]*M[2][1] - M[1][1]*M[2][0]);
    };
    const double d = det(A);
    // Flat to round-off: the rows' size to the power dim
    double L2 = 0;
    for (int k = 0; k < dim; ++k) L2 = std::max(L2, b[k]);
    if (!(std::abs(d) > 1e-12*std::pow(4*L2, 0.5*dim)))
    {
        return false;
    }
    r2 = 0;
    for (int a = 0; a < dim; ++a)
    {
        double M[3][3];
        for (int k = 0; k < 3; ++k)
        {
            for (int l = 0; l < 3; ++l) M[k][l] = A[k][l];
        }
        for (int k = 0; k < dim; ++k) M[k][a] = b[k];
        const double ca = det(M)/d;
        c[a] = v[0][a] + ca;
        r2 += ca*ca;
    }
    return true;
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
    const buildOptions& options
)
{
    stopwatch watch;
    std::unique_ptr<graph> g;
    if (options.distributed)
    {
        // The share of P: built and located together (the location tells
        // which elements it must hold)
        share s;
        s.points = P;
        s.nPoints = n;
        s.stars = options.stars;
        s.hull = options.hull;
        g.reset(new graph(dim, X, nc, target, s));
        w = std::move(s.located);
        stats.buildTime += watch.seconds();
        ++stats.nGraphBuilds;
        watch.restart();
    }
    else
    {
        g.reset(new graph(dim, X, nc, target, options.hull));
        stats.buildTime += watch.seconds();
        ++stats.nGraphBuilds;

        watch.restart();
        g->locate(P, n, w);
    }
    // Nothing locates in it again: the flat arrays serve the rest
    g->releaseTriangulation();
    options.combineOccupied(w.occupied);

    stats.locateTime += watch.seconds();

    return g;
}


std::unique_ptr<graph> patchGraph
(
    const graph& g,
    const pointWeights& w,
    const std::vector<std::size_t>& elements,
    const double* P,
    const double* X,
    pointWeights& wPatched,
    std::vector<std::size_t>& which,
    motionStats& stats,
    const buildOptions& options
)
{
    const int dim = g.dim();
    const int nv = dim + 1;
    const std::size_t nc = g.nControlPoints();
    if (w.nVerts != nv || w.occupied.size() != g.nElements())
    {
        throw error("patchGraph: the points were not located in this graph");
    }

    // The points of the repaired elements, at the other configuration
    std::vector<char> repaired(g.nElements(), 0);
    for (const std::size_t e : elements)
    {
        repaired[e] = 1;
    }
    which.clear();
    std::vector<double> Pw;
    for (std::size_t p = 0; p < w.size(); ++p)
    {
        if (repaired[w.elements[p]])
        {
            which.push_back(p);
            Pw.insert(Pw.end(), P + dim*p, P + dim*(p + 1));
        }
    }
    const std::size_t nw = which.size();

    // The other graph: of the control points near the repaired elements
    // (their vertices and those vertices' graph neighbours), grown until
    // every element that holds a re-located point is an element of the
    // Delaunay graph of all control points at X (no control point inside
    // its circumsphere) with no virtual corner: those points are then
    // located as in a graph rebuilt whole at X. The additions are combined
    // over the processors, so that every one grows the same subset
    // A ring: the control points that share an element of g with those
    // given, by one pass over its elements (the graph's neighbour lists
    // cost some 30 times more, made for the few a repair needs)
    const std::vector<int>& gElements = g.elements();
    std::vector<char> inSubset(nc, 0);
    std::vector<char> ringOf(g.points().size()/dim, 0);
    auto addRing = [&](const std::vector<int>& of)
    {
        std::fill(ringOf.begin(), ringOf.end(), 0);
        for (const int v : of)
        {
            ringOf[v] = 1;
        }
        for (std::size_t e = 0; e < gElements.size(); e += nv)
        {
            bool near = false;
            for (int j = 0; j < nv; ++j)
            {
                near = near || ringOf[gElements[e + j]];
            }
            for (int j = 0; near && j < nv; ++j)
            {
                if (std::size_t(gElements[e + j]) < nc)
                {
                    inSubset[gElements[e + j]] = 1;
                }
            }
        }
    };
    {
        std::vector<int> seeds;
        for (const std::size_t e : elements)
        {
            for (int j = 0; j < nv; ++j)
            {
                const int v = g.elements()[nv*e + j];
                seeds.push_back(v);
                if (std::size_t(v) < nc) inSubset[v] = 1;
            }
        }
        addRing(seeds);
    }
    // Each processor's repaired elements, if the graph is distributed
    if (options.distributed && options.combine)
    {
        options.combine(inSubset);
    }

    // The other graph is whole on every processor (its control points are
    // combined), so its occupancy is combined, distributed or not; it is
    // of a subset, with corners and hull of its own
    buildOptions local(options);
    local.distributed = false;
    local.hull = nullptr;

    constexpr int maxGrowths = 8;
    std::unique_ptr<graph> other;
    std::vector<int> subset;
    pointWeights wOther;
    for (int growth = 0; ; ++growth)
    {
        subset.clear();
        std::vector<double> XS;
        for (std::size_t i = 0; i < nc; ++i)
        {
            if (inSubset[i])
            {
                subset.push_back(int(i));
                XS.insert(XS.end(), X + dim*i, X + dim*(i + 1));
            }
        }
        wOther = pointWeights();
        other = buildAndLocate
        (
            dim, XS.data(), subset.size(), Pw.data(), nw, wOther, stats,
            nullptr, local
        );

        // What the subset lacks: control points inside the circumsphere of
        // an element that holds a point (the elements tested once each),
        // and a ring more where a point is in one with a virtual corner
        std::vector<char> add(nc + 1, 0);
        std::vector<char> tested(other->nElements(), 0);
        const std::vector<double>& xo = other->points();
        for (std::size_t k = 0; k < nw; ++k)
        {
            const int e = wOther.elements[k];
            if (tested[e]) continue;
            tested[e] = 1;
            const double* v[4];
            bool corner = false;
            for (int j = 0; j < nv; ++j)
            {
                const int vi = other->elements()[nv*e + j];
                corner = corner || std::size_t(vi) >= subset.size();
                v[j] = &xo[dim*vi];
            }
            double c[3], r2;
            if (corner || !circumsphere(dim, v, c, r2))
            {
                add[nc] = 1;
                continue;
            }
            for (std::size_t i = 0; i < nc; ++i)
            {
                if (inSubset[i]) continue;
                double d2 = 0;
                for (int a = 0; a < dim; ++a) d2 += sqr(X[dim*i + a] - c[a]);
                if (d2 < r2*(1 - 1e-10)) add[i] = 1;
            }
        }
        if (options.combine)
        {
            options.combine(add);
        }
        if (std::find(add.begin(), add.end(), 1) == add.end())
        {
            break;
        }
        if (growth == maxGrowths)
        {
            // No local graph of so few: the whole rebuild's locations,
            // its corners following the hull a whole rebuild's follow
            subset.clear();
            wOther = pointWeights();
            buildOptions whole(local);
            whole.hull = options.hull;
            other = buildAndLocate
            (
                dim, X, nc, Pw.data(), nw, wOther, stats, nullptr, whole
            );
            break;
        }
        if (add[nc])
        {
            addRing(subset);
        }
        for (std::size_t i = 0; i < nc; ++i)
        {
            inSubset[i] = inSubset[i] || add[i];
        }
    }

    std::unique_ptr<graph> patch(new graph(g, std::move(other), subset));

    const int pointStart = int(patch->patchPointStart());
    const int elementStart = int(patch->patchElementStart());
    wPatched = w;
    for (const std::size_t e : elements)
    {
        wPatched.occupied[e] = 0;
    }
    wPatched.occupied.insert
    (
        wPatched.occupied.end(), wOther.occupied.begin(), wOther.occupied.end()
    );
    for (std::size_t k = 0; k < nw; ++k)
    {
        const std::size_t p = which[k];
        for (int j = 0; j < nv; ++j)
        {
            wPatched.vertices[nv*p + j] = wOther.vertices[nv*k + j] + pointStart;
            wPatched.weights[nv*p + j] = wOther.weights[nv*k + j];
        }
        wPatched.elements[p] = wOther.elements[k] + elementStart;
    }

    // Mapped with virtual corners: counted again (a repaired point may
    // have been, and may be)
    wPatched.nOutside = 0;
    for (std::size_t p = 0; p < wPatched.size(); ++p)
    {
        double virtualWeight = 0;
        for (int j = 0; j < nv; ++j)
        {
            if (patch->controlOf(wPatched.vertices[nv*p + j]) < 0)
            {
                virtualWeight += std::abs(wPatched.weights[nv*p + j]);
            }
        }
        wPatched.nOutside += (virtualWeight > 1e-6);
    }
    return patch;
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
        fitGradients
        (
            g, Y, m.groups.empty() ? nullptr : m.groups.data(), m.threads
        )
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
            w, x.data(), inc.data(), grad.data(), P, disp, m.threads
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
        nInvertedAtY = hooks.options.total(g.nInverted(mv.Y, &mv.w));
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
                mv.maxLevels, forced, stats, hooks.options, m,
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
                mv.maxLevels, forced, stats, hooks.options, rotating,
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
