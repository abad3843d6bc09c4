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

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

namespace delaunayGraph
{

namespace
{

//- A count not yet computed
constexpr std::size_t unknownCount = std::size_t(-1);


//- f(std::integral_constant<int, Dim>()) for Dim = dim (2 or 3): the
//  templates on the dimension are chosen here only
template<class Function>
void withDim(const int dim, Function&& f)
{
    if (dim == 2)
    {
        f(std::integral_constant<int, 2>());
    }
    else
    {
        f(std::integral_constant<int, 3>());
    }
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


//- A direction is in the span of a vertex's neighbours where the
//  eigenvalue of their (unit-weighted) moment matrix exceeds this fraction
//  of the largest: neighbours spread by less than about 2 degrees out of
//  a line or plane (a flat patch) leave that direction to the fit over
//  all neighbours
constexpr double spanTolerance = 1e-3;


//- Eigen-decomposition of the symmetric Dim x Dim matrix A (destroyed) by
//  cyclic Jacobi rotations: A = V diag(l) V^T, eigenvectors in V's columns
template<int Dim>
void symmetricEigen(double A[Dim][Dim], double V[Dim][Dim], double l[Dim])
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
    double* grad
)
{
    const std::vector<double>& x = g.points();
    const std::size_t nc = g.nControlPoints();
    const std::size_t nPoints = x.size()/Dim;
    const std::vector<double>& F = g.fitMoments(groups);
    constexpr std::size_t S = fitStride<Dim>;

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
        if (m.rotationAware())
        {
            mapIncrement(g, w, Y, P, disp, m);
        }
        else
        {
            mapIncrement(g, w, Y, disp);
        }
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
    const int* groups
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
            g, y, groups, hullGradient, grad.data()
        );
    });
    return grad;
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
