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
    Unit tests of the CGAL core, delaunayGraph: weights, affine invariance,
    zero displacement, inversion and sub-stepping, points outside the hull,
    degenerate control sets. No OpenFOAM.
\*---------------------------------------------------------------------------*/

#include "delaunayGraph.H"
#include "nearWall.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <random>
#include <set>
#include <thread>
#include <vector>

using namespace delaunayGraph;

namespace
{

//- A motion in positional form, for brevity here: adds its displacement to
//  disp and returns how it was reached
motionPath moveTo
(
    const graph& g,
    const pointWeights& w,
    const double* Y,
    const double* P,
    std::size_t n,
    double* disp,
    int maxLevels,
    motionStats& stats,
    const motionHooks& hooks = motionHooks(),
    const mapping& m = mapping(),
    bool validAtY = false
)
{
    motion mv(g, w, Y, P, n);
    mv.maxLevels = maxLevels;
    mv.hooks = hooks;
    mv.map = m;
    mv.validAtY = validAtY;
    const motionResult result(move(mv, disp, stats));
    std::copy(result.disp.begin(), result.disp.end(), disp);
    return result.path;
}


typedef std::vector<double> field;

//- Control points: box corners, points on the box faces and a "body" of
//  points on a sphere (3D) or circle (2D) of radius 0.3 inside [-1, 1]^dim
field controlPoints(int dim, int nBody, std::mt19937& rng)
{
    field x;
    // Box corners
    for (int c = 0; c < (1 << dim); ++c)
    {
        for (int k = 0; k < dim; ++k)
        {
            x.push_back(((c >> k) & 1) ? 1.0 : -1.0);
        }
    }
    // Body points
    std::normal_distribution<double> normal;
    for (int i = 0; i < nBody; ++i)
    {
        double v[3] = {normal(rng), normal(rng), dim == 3 ? normal(rng) : 0};
        const double r = std::sqrt(v[0]*v[0] + v[1]*v[1] + v[2]*v[2]);
        for (int k = 0; k < dim; ++k)
        {
            x.push_back(0.3*v[k]/r);
        }
    }
    return x;
}


//- Mesh points: random in the box, outside the body (radius 0.35)
field meshPoints(int dim, int n, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-0.999, 0.999);
    field p;
    while (int(p.size()) < dim*n)
    {
        double v[3] = {u(rng), u(rng), dim == 3 ? u(rng) : 0};
        if (v[0]*v[0] + v[1]*v[1] + v[2]*v[2] > 0.35*0.35)
        {
            p.insert(p.end(), v, v + dim);
        }
    }
    return p;
}


//- y = A x + b for every point
field affine(int dim, const field& x, const double A[3][3], const double b[3])
{
    field y(x.size());
    for (std::size_t i = 0; i < x.size()/dim; ++i)
    {
        for (int r = 0; r < dim; ++r)
        {
            double s = b[r];
            for (int c = 0; c < dim; ++c)
            {
                s += A[r][c]*x[dim*i + c];
            }
            y[dim*i + r] = s;
        }
    }
    return y;
}


//- Rotation about z (2D and 3D) by angle a
void rotation(double a, double A[3][3])
{
    const double c = std::cos(a), s = std::sin(a);
    const double R[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    std::copy(&R[0][0], &R[0][0] + 9, &A[0][0]);
}


//- The control points of controlPoints with the body turned about z by
//  angle a and the box (its first 2^dim points) fixed
field bodyTurned(int dim, const field& X, double a)
{
    double R[3][3];
    rotation(a, R);
    const double zero[3] = {0, 0, 0};
    field Y = affine(dim, X, R, zero);
    std::copy(X.begin(), X.begin() + dim*(1 << dim), Y.begin());
    return Y;
}


//- A body of 60 control points in a box and 3000 mesh points located in
//  their graph
struct locatedBody
{
    const field X, P;
    const std::size_t n;
    const graph g;
    pointWeights w;

    locatedBody(int dim, std::mt19937& rng)
    :
        X(controlPoints(dim, 60, rng)),
        P(meshPoints(dim, 3000, rng)),
        n(P.size()/dim),
        g(dim, X.data(), X.size()/dim)
    {
        g.locate(P.data(), n, w);
    }
};


//- Control points X and mesh points P located by buildAndLocate, the
//  triangulation released as the solver has it
struct builtAndLocated
{
    const field X, P;
    const std::size_t nc, n;
    pointWeights w;
    motionStats stats;
    const std::unique_ptr<graph> g;

    builtAndLocated(int dim, const field& X, const field& P)
    :
        X(X),
        P(P),
        nc(X.size()/dim),
        n(P.size()/dim),
        g(buildAndLocate(dim, X.data(), nc, P.data(), n, w, stats))
    {}
};


//- An affine motion x -> A x + b, named
struct affineMotion
{
    const char* name;
    double A[3][3];
    double b[3];
};


//- The affine motions the maps must reproduce exactly: a translation, a
//  rotation, a stretch and a shear with a translation
std::vector<affineMotion> affineMotions()
{
    std::vector<affineMotion> motions
    ({
        {"translation", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0.3, -0.2, 0.1}},
        {"rotation", {}, {0, 0, 0}},
        {"scaling", {{1.5, 0, 0}, {0, 0.6, 0}, {0, 0, 1.2}}, {0, 0, 0}},
        {"shear", {{1, 0.4, 0.1}, {0, 1, 0.3}, {0, 0, 1}}, {0.3, -0.2, 0.1}},
    });
    rotation(0.7, motions[1].A);
    return motions;
}


class coreTest
:
    public ::testing::TestWithParam<int>
{
protected:
    std::mt19937 rng{12345};
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * Tests * * * * * * * * * * * * * * * * //

TEST_P(coreTest, weightsSumToOneAndReproduceThePoint)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 200, rng);
    const field P = meshPoints(dim, 5000, rng);

    const graph g(dim, X.data(), X.size()/dim);
    EXPECT_EQ(g.nVertices(), X.size()/dim);
    EXPECT_EQ(g.nInverted(X.data()), 0u) << "elements not positive at build";

    pointWeights w;
    g.locate(P.data(), P.size()/dim, w);
    ASSERT_EQ(w.size(), P.size()/dim);
    EXPECT_EQ(w.nOutside, 0u);

    for (std::size_t i = 0; i < w.size(); ++i)
    {
        double sum = 0;
        double x[3] = {0, 0, 0};
        for (int j = 0; j <= dim; ++j)
        {
            const double e = w.weights[(dim + 1)*i + j];
            const int v = w.vertices[(dim + 1)*i + j];
            ASSERT_GE(e, -1e-12) << "point " << i << " not in its element";
            sum += e;
            for (int k = 0; k < dim; ++k)
            {
                x[k] += e*X[dim*v + k];
            }
        }
        ASSERT_NEAR(sum, 1.0, 1e-14);
        for (int k = 0; k < dim; ++k)
        {
            // 5e-14 of the domain: thin elements amplify round-off
            ASSERT_NEAR(x[k], P[dim*i + k], 1e-13);
        }
    }
}


TEST_P(coreTest, affineMotionsAreReproducedExactly)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 200, rng);
    const field P = meshPoints(dim, 5000, rng);
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);

    for (const affineMotion& m : affineMotions())
    {
        const field Y = affine(dim, X, m.A, m.b);
        const field expected = affine(dim, P, m.A, m.b);

        field disp(P.size(), 0.0);
        motionStats stats;
        moveTo(g, w, Y.data(), P.data(), n, disp.data(), 6, stats);
        EXPECT_EQ(stats.nSubSteps, 1) << m.name;

        double maxErr = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            maxErr = std::max(maxErr, std::abs(P[i] + disp[i] - expected[i]));
        }
        // Domain size 2: 1e-12 relative
        EXPECT_LT(maxErr, 2e-12) << m.name << " in " << dim << "D";
    }
}


TEST_P(coreTest, zeroDisplacementReturnsEveryPointBitForBit)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 100, rng);
    const field P = meshPoints(dim, 2000, rng);
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);

    field disp(P.size(), 0.0);
    motionStats stats;
    moveTo(g, w, X.data(), P.data(), n, disp.data(), 6, stats);

    for (std::size_t i = 0; i < P.size(); ++i)
    {
        ASSERT_EQ(disp[i], 0.0);
        ASSERT_EQ(P[i] + disp[i], P[i]);
    }
}


TEST_P(coreTest, rotationAwareMapIsTheSameOnAnyNumberOfThreads)
{
    // The body turned: the rotation-aware map (its gradient fits and its
    // points on threads) on 2 and 3 threads equals the map on one to the
    // bit, and moves the points. Enough control points for the fits to
    // hand out several chunks
    const int dim = GetParam();
    const field X = controlPoints(dim, 600, rng);
    const field P = meshPoints(dim, 3000, rng);
    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), P.size()/dim, w);
    const field Y = bodyTurned(dim, X, 10*M_PI/180);
    mapping m;
    m.kind = mapping::type::rotationAware;
    field one(P.size(), 0.0);
    mapIncrement(g, w, Y.data(), P.data(), one.data(), m);
    double moved = 0;
    for (const double d : one) moved = std::max(moved, std::abs(d));
    EXPECT_GT(moved, 1e-3);
    for (const int threads : {2, 3})
    {
        m.threads = threads;
        field disp(P.size(), 0.0);
        mapIncrement(g, w, Y.data(), P.data(), disp.data(), m);
        EXPECT_TRUE(disp == one) << threads << " threads";
        EXPECT_TRUE
        (
            fitGradients(g, Y.data(), nullptr, threads)
         == fitGradients(g, Y.data())
        ) << threads << " threads";
    }
}


TEST_P(coreTest, firstInvertedFindsAnElementNInvertedCounts)
{
    const int dim = GetParam();
    const locatedBody L(dim, rng);
    const graph& g = L.g;
    const std::size_t nElem = g.nElements();
    EXPECT_EQ(g.firstInverted(L.X.data(), &L.w, 0), nElem) << "valid at build";

    // The body turned by 150 degrees, the box fixed: inverted
    field Y = bodyTurned(dim, L.X, 150*M_PI/180);
    ASSERT_GT(g.nInverted(Y.data(), &L.w), 0u);

    // Whatever element is tried first: that one if nInverted counts it,
    // else the first in order that it counts
    const std::size_t first = g.firstInverted(Y.data(), &L.w, nElem);
    ASSERT_LT(first, nElem);

    // On threads, each a block of the elements: the same first element
    // (the lowest of all the blocks'), valid where it is valid
    for (const int threads : {2, 3})
    {
        EXPECT_EQ(g.firstInverted(Y.data(), &L.w, nElem, threads), first)
            << threads << " threads";
        EXPECT_EQ(g.firstInverted(L.X.data(), &L.w, nElem, threads), nElem)
            << threads << " threads, valid";
    }
    pointWeights one(L.w);
    std::size_t nCounted = 0;
    for (std::size_t e = 0; e < nElem; ++e)
    {
        std::fill(one.occupied.begin(), one.occupied.end(), 0);
        one.occupied[e] = L.w.occupied[e];
        const bool counted = g.nInverted(Y.data(), &one) == 1;
        nCounted += counted;
        if (e < first)
        {
            ASSERT_FALSE(counted) << "element " << e << " before the first";
        }
        ASSERT_EQ(g.firstInverted(Y.data(), &L.w, e), counted ? e : first)
            << "element " << e << " tried first";
    }
    EXPECT_EQ(nCounted, g.nInverted(Y.data(), &L.w));

    // A motion the caller has found valid moves the points as one it has
    // not: the same bits
    Y = bodyTurned(dim, L.X, 2*M_PI/180);
    ASSERT_EQ(g.firstInverted(Y.data(), &L.w, 0), nElem);
    field counted(L.P.size(), 0.0), known(L.P.size(), 0.0);
    motionStats stats;
    moveTo(g, L.w, Y.data(), L.P.data(), L.n, counted.data(), 4, stats);
    moveTo
    (
        g, L.w, Y.data(), L.P.data(), L.n, known.data(), 4, stats,
        motionHooks(), mapping(), true
    );
    EXPECT_EQ(counted, known);
}


TEST_P(coreTest, invertingMotionIsSubSteppedAndValid)
{
    const int dim = GetParam();
    const locatedBody located(dim, rng);
    const field& X = located.X;
    const field& P = located.P;
    const std::size_t nc = X.size()/dim, n = located.n;
    const graph& g = located.g;
    const pointWeights& w = located.w;

    // Rotate the body by 150 degrees in one step, box fixed
    const field Y = bodyTurned(dim, X, 150*M_PI/180);

    ASSERT_GT(g.nInverted(Y.data()), 0u) << "the motion should invert";

    // Without halving: a clear error, disp untouched
    {
        field disp(P.size(), 0.0);
        motionStats stats;
        EXPECT_THROW
        (
            moveTo(g, w, Y.data(), P.data(), n, disp.data(), 0, stats),
            error
        );
        EXPECT_TRUE(std::all_of(disp.begin(), disp.end(),
            [](double d){ return d == 0; }));
    }

    field disp(P.size(), 0.0);
    motionStats stats;
    moveTo(g, w, Y.data(), P.data(), n, disp.data(), 8, stats);
    EXPECT_GT(stats.nSubSteps, 1);
    EXPECT_GT(stats.nGraphBuilds, 0);


    // Points are not crossed by the body: every moved point is outside the
    // hull of the moved body (locating them in the body's own graph finds
    // each outside) and inside the fixed box
    field moved(P);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        moved[i] += disp[i];
        ASSERT_LE(std::abs(moved[i]), 1.0 + 1e-12);
    }
    const std::size_t nBox = 1 << dim;
    const graph body(dim, Y.data() + dim*nBox, nc - nBox);
    pointWeights inBody;
    body.locate(moved.data(), n, inBody);
    EXPECT_EQ(inBody.nOutside, n);

}


TEST_P(coreTest, subStepsAreHalvesWithTheGraphRebuiltBetween)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 60, rng);
    const field P = meshPoints(dim, 2000, rng);
    const std::size_t nc = X.size()/dim, n = P.size()/dim;
    const std::size_t nBox = 1 << dim;

    const graph g(dim, X.data(), nc);
    pointWeights w;
    g.locate(P.data(), n, w);

    // The smallest body rotation that needs exactly one halving
    const double zero[3] = {0, 0, 0};
    field Y;
    bool found = false;
    for (int deg = 5; deg <= 90 && !found; deg += 5)
    {
        double R[3][3];
        rotation(deg*M_PI/180, R);
        Y = affine(dim, X, R, zero);
        std::copy(X.begin(), X.begin() + dim*nBox, Y.begin());

        field disp(P.size(), 0.0);
        motionStats stats;
        const motionPath path =
            moveTo(g, w, Y.data(), P.data(), n, disp.data(), 8, stats);
        EXPECT_EQ
        (
            path,
            stats.nSubSteps == 1 && stats.nGraphBuilds == 0
          ? motionPath::singleMap : motionPath::subSteps
        );
        if (stats.nSubSteps != 2) continue;
        found = true;
        EXPECT_EQ(stats.nGraphBuilds, 2);
        EXPECT_EQ(stats.maxLevel, 1);

        // By hand: the graph at X nudged towards Y (the first answer to an
        // inversion), half way with it, rebuild there (nudged), the rest
        const graph gN(dim, X.data(), nc, Y.data());
        ASSERT_TRUE(gN.nudged());
        ASSERT_GT(gN.nInverted(Y.data()), 0u);
        pointWeights wN;
        gN.locate(P.data(), n, wN);

        field M(X.size());
        for (std::size_t i = 0; i < X.size(); ++i)
        {
            M[i] = 0.5*(X[i] + Y[i]);
        }
        ASSERT_EQ(gN.nInverted(M.data()), 0u);
        field byHand(P.size(), 0.0);
        mapIncrement(gN, wN, M.data(), byHand.data());

        field PM(P);
        for (std::size_t i = 0; i < P.size(); ++i) PM[i] += byHand[i];
        const graph gM(dim, M.data(), nc, Y.data());
        ASSERT_EQ(gM.nInverted(Y.data()), 0u);
        pointWeights wM;
        gM.locate(PM.data(), n, wM);
        mapIncrement(gM, wM, Y.data(), byHand.data());

        for (std::size_t i = 0; i < P.size(); ++i)
        {
            ASSERT_NEAR(disp[i], byHand[i], 1e-14);
        }
    }
    EXPECT_TRUE(found) << "no rotation up to 90 degrees needs one halving";
}


TEST_P(coreTest, pointsOutsideTheHullAreExtrapolatedAndCounted)
{
    const int dim = GetParam();
    field X;
    for (int c = 0; c < (1 << dim); ++c)
    {
        for (int k = 0; k < dim; ++k)
        {
            X.push_back(((c >> k) & 1) ? 1.0 : 0.0);
        }
    }
    // Inside, on the hull, outside
    field P(dim, 0.5);
    P.insert(P.end(), dim, 1.0);
    field out(dim, 0.5);
    out[0] = 1.5;
    P.insert(P.end(), out.begin(), out.end());
    out[0] = -0.25;
    out[1] = 2;
    P.insert(P.end(), out.begin(), out.end());
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);
    EXPECT_EQ(w.nOutside, 2u);

    // Affine motion: extrapolated points follow it too
    const double H[3][3] = {{1.2, 0.3, 0}, {-0.1, 0.9, 0.2}, {0, 0.1, 1}};
    const double b[3] = {0.1, 0.2, 0.3};
    const field Y = affine(dim, X, H, b);
    const field expected = affine(dim, P, H, b);
    field disp(P.size(), 0.0);
    motionStats stats;
    moveTo(g, w, Y.data(), P.data(), n, disp.data(), 4, stats);
    EXPECT_EQ(stats.nOutside, 2u);
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        EXPECT_NEAR(P[i] + disp[i], expected[i], 1e-14);
    }
}


TEST_P(coreTest, degenerateControlSetsAreClearErrors)
{
    const int dim = GetParam();

    // Too few points
    const field few(dim*dim, 0.0);
    EXPECT_THROW(graph(dim, few.data(), dim), error);

    // All on a line (2D) or a plane (3D)
    field flat;
    for (int i = 0; i < 20; ++i)
    {
        flat.push_back(0.1*i);
        flat.push_back(dim == 2 ? 0.2*i : 0.3*(i % 5));
        if (dim == 3) flat.push_back(0.5);
    }
    try
    {
        const graph g(dim, flat.data(), 20);
        FAIL() << "a flat control set must throw";
    }
    catch (const error& e)
    {
        EXPECT_NE(std::string(e.what()).find("control points"),
            std::string::npos) << e.what();
    }
}


TEST_P(coreTest, duplicateControlPointsAreMerged)
{
    const int dim = GetParam();
    field X = controlPoints(dim, 50, rng);
    const std::size_t n0 = X.size()/dim;
    X.insert(X.end(), X.begin(), X.begin() + dim*10);

    const graph g(dim, X.data(), X.size()/dim);
    EXPECT_EQ(g.nVertices(), n0);

    // Every vertex is in an element, a duplicate's copy in none
    const std::set<int> used(g.elements().begin(), g.elements().end());
    EXPECT_EQ(used.size(), n0 + (std::size_t(1) << dim));
    for (std::size_t i = 0; i < 10; ++i)
    {
        EXPECT_NE(used.count(int(i)), used.count(int(n0 + i))) << i;
    }
}


TEST_P(coreTest, flatBoundariesNeitherSliverNorDisconnect)
{
    const int dim = GetParam();

    // A box whose faces carry a structured grid of points computed the way
    // mesh generators do, so nearly (not exactly) collinear or coplanar
    const int m = 12;
    field X;
    std::vector<int> bottom;
    for (int i = 0; i <= m; ++i)
    {
        for (int j = 0; j <= m; ++j)
        {
            for (int k = 0; k <= (dim == 3 ? m : 0); ++k)
            {
                const int ijk[3] = {i, j, k};
                bool onFace = false;
                for (int d = 0; d < dim; ++d)
                {
                    onFace = onFace || ijk[d] == 0 || ijk[d] == m;
                }
                if (!onFace) continue;
                if (ijk[dim - 1] == 0) bottom.push_back(int(X.size())/dim);
                for (int d = 0; d < dim; ++d)
                {
                    // Graded, with round-off
                    const double t = double(ijk[d])/m;
                    X.push_back(-0.7 + 1.4*(0.1*t + 0.9*t*t)/1.0);
                }
            }
        }
    }
    const std::size_t nc = X.size()/dim;
    const graph g(dim, X.data(), nc);

    // A rigid rotation inverts nothing, whatever round-off does to slivers
    double R[3][3];
    rotation(0.6, R);
    const double zero[3] = {0, 0, 0};
    const field Y = affine(dim, X, R, zero);
    EXPECT_EQ(g.nInverted(Y.data()), 0u);

    // A bump pushed into the flat bottom: points above it follow
    field B(X);
    for (const int i : bottom)
    {
        double r2 = 0;
        for (int d = 0; d < dim - 1; ++d) r2 += X[dim*i + d]*X[dim*i + d];
        B[dim*i + dim - 1] += 0.2*std::exp(-r2/0.05);
    }
    field P(dim, 0.0);
    P[dim - 1] = -0.6;          // above the bump's centre
    pointWeights w;
    g.locate(P.data(), 1, w);
    field disp(dim, 0.0);
    motionStats stats;
    moveTo(g, w, B.data(), P.data(), 1, disp.data(), 6, stats);
    EXPECT_LE(stats.nSubSteps, 4);
    EXPECT_GT(disp[dim - 1], 0.05) << "the point does not follow the wall";
}


TEST_P(coreTest, meshPointsOnControlPointsFollowThemExactly)
{
    const int dim = GetParam();

    // Two cospherical (cocircular) sets, a body and a far field, as a
    // body's O-grid has: the graph between and inside them is full of
    // slivers, and every body point is a vertex of some
    const int ns = dim == 2 ? 200 : 1500;
    field X;
    for (const double r : {0.5, 20.0})
    {
        for (int k = 0; k < ns; ++k)
        {
            double d[3];
            if (dim == 2)
            {
                const double t = 2*M_PI*(k + 0.5)/ns;
                d[0] = std::cos(t);
                d[1] = std::sin(t);
            }
            else
            {
                const double z = 1 - 2*(k + 0.5)/ns;
                const double a = M_PI*(3 - std::sqrt(5.0))*k;
                d[0] = std::sqrt(1 - z*z)*std::cos(a);
                d[1] = std::sqrt(1 - z*z)*std::sin(a);
                d[2] = z;
            }
            for (int c = 0; c < dim; ++c) X.push_back(r*d[c]);
        }
    }
    const std::size_t nc = X.size()/dim;
    const graph g(dim, X.data(), nc);

    // The body turns and moves, the far field stays: not affine
    field Y(X);
    double R[3][3];
    rotation(0.03, R);
    for (int k = 0; k < ns; ++k)
    {
        double* y = &Y[dim*k];
        const double x0 = y[0], x1 = y[1];
        y[0] = R[0][0]*x0 + R[0][1]*x1 + 0.01;
        y[1] = R[1][0]*x0 + R[1][1]*x1;
    }

    // The mesh points on the control points (every boundary point of a
    // mesh) move with their own control point alone
    pointWeights w;
    g.locate(X.data(), nc, w);
    field disp(X.size(), 0.0);
    mapIncrement(g, w, Y.data(), disp.data());
    double maxErr = 0;
    for (std::size_t i = 0; i < X.size(); ++i)
    {
        maxErr = std::max(maxErr, std::abs(X[i] + disp[i] - Y[i]));
    }
    EXPECT_LT(maxErr, 1e-14) << "a control point's own mesh point does not follow it";
}


TEST_P(coreTest, randomLargeMotionsNeverTangleSilently)
{
    // A body (points on a circle or sphere of radius 0.3) in a box, and a
    // mesh around it: the cells of a structured grid (split into
    // triangles or tetrahedra) whose corners all lie outside radius 0.45.
    // Random large rigid motions of the body with a little jitter: every
    // accepted motion leaves every cell positive, every other one throws
    // and leaves the displacement as it was.
    const int dim = GetParam();
    const int nTrials = dim == 2 ? 2000 : 300;
    const int m = dim == 2 ? 24 : 10;
    std::uniform_real_distribution<double> u(-1, 1);

    // Grid points and cells (Kuhn split: 2 triangles or 6 tetrahedra)
    field P;
    std::vector<int> id((m + 1)*(m + 1)*(dim == 3 ? m + 1 : 1), -1);
    auto index = [&](int i, int j, int k)
    {
        return (k*(m + 1) + j)*(m + 1) + i;
    };
    auto coord = [&](int i) { return -0.95 + 1.9*i/m; };
    for (int k = 0; k <= (dim == 3 ? m : 0); ++k)
    for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i)
    {
        const double x[3] = {coord(i), coord(j), dim == 3 ? coord(k) : 0};
        if (x[0]*x[0] + x[1]*x[1] + x[2]*x[2] > 0.45*0.45)
        {
            id[index(i, j, k)] = int(P.size())/dim;
            P.insert(P.end(), x, x + dim);
        }
    }
    std::vector<int> cells;
    const int kuhn2[2][3] = {{0, 1, 3}, {0, 3, 2}};
    const int kuhn3[6][4] =
    {
        {0, 1, 3, 7}, {0, 1, 7, 5}, {0, 5, 7, 4},
        {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}
    };
    for (int k = 0; k < (dim == 3 ? m : 1); ++k)
    for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
    {
        int c[8];
        bool all = true;
        for (int q = 0; q < (1 << dim); ++q)
        {
            c[q] = id[index(i + (q & 1), j + ((q >> 1) & 1),
                k + (dim == 3 ? (q >> 2) & 1 : 0))];
            all = all && c[q] >= 0;
        }
        if (!all) continue;
        if (dim == 2)
        {
            for (const auto& t : kuhn2)
                for (int q : t) cells.push_back(c[q]);
        }
        else
        {
            for (const auto& t : kuhn3)
                for (int q : t) cells.push_back(c[q]);
        }
    }
    const std::size_t n = P.size()/dim;

    // The cells are positive to start with
    auto valid = [&](const double* d)
    {
        for (std::size_t c = 0; c < cells.size(); c += dim + 1)
        {
            field simplex;
            for (int j = 0; j <= dim; ++j)
            {
                for (int k = 0; k < dim; ++k)
                {
                    simplex.push_back(P[dim*cells[c + j] + k] + d[dim*cells[c + j] + k]);
                }
            }
            if (!positivelyOriented(dim, simplex.data())) return false;
        }
        return true;
    };
    const field zero(P.size(), 0.0);
    ASSERT_TRUE(valid(zero.data()));

    int nAccepted = 0, nRejected = 0, nSubStepped = 0;
    for (int trial = 0; trial < nTrials; ++trial)
    {
        const field X = controlPoints(dim, dim == 2 ? 24 : 60, rng);
        const std::size_t nc = X.size()/dim;
        const std::size_t nBox = 1 << dim;

        double R[3][3];
        rotation(u(rng)*M_PI, R);
        const double b[3] = {0.4*u(rng), 0.4*u(rng), dim == 3 ? 0.4*u(rng) : 0};
        field Y = affine(dim, X, R, b);
        std::copy(X.begin(), X.begin() + dim*nBox, Y.begin());
        for (std::size_t i = dim*nBox; i < Y.size(); ++i)
        {
            Y[i] += 0.01*u(rng);
        }

        const graph g(dim, X.data(), nc);
        pointWeights w;
        g.locate(P.data(), n, w);
        field disp(P.size(), 0.0);
        motionStats stats;
        try
        {
            // The accept hook is told when the result is one map of this
            // graph, valid where it holds points (and only then)
            const acceptFunction accept =
                [&](const double* d, const pointWeights* single)
            {
                if (single)
                {
                    EXPECT_EQ(single, &w);
                    EXPECT_EQ(g.nInverted(Y.data(), &w), 0u);
                }
                return valid(d);
            };
            moveTo
            (
                g, w, Y.data(), P.data(), n, disp.data(), 5, stats,
                {accept, {}}
            );
            ASSERT_TRUE(valid(disp.data())) << "trial " << trial;
            ++nAccepted;
            nSubStepped += stats.nSubSteps > 1;
        }
        catch (const error&)
        {
            ASSERT_TRUE(std::all_of(disp.begin(), disp.end(),
                [](double d){ return d == 0; })) << "trial " << trial;
            ++nRejected;
        }
    }
    std::printf
    (
        "%dD: %zu cells, %d trials: %d accepted (%d sub-stepped), "
        "%d rejected\n", dim, cells.size()/(dim + 1), nTrials, nAccepted,
        nSubStepped, nRejected
    );
    // Translations up to 0.4 push the body through a gap of 0.15: many of
    // these motions have no valid mesh, and must be refused
    EXPECT_GT(nAccepted, nTrials/4);
    EXPECT_GT(nRejected, 0);
    EXPECT_GT(nSubStepped, 0);
}


// * * * * * * * * * * * * * Rotation-aware map  * * * * * * * * * * * * * //

namespace
{

//- Groups of controlPoints(): the box 0, the body's halves x < 0 and
//  x >= 0 the groups 1 and 2 (several groups on one rigid motion)
std::vector<int> boxBodyGroups(int dim, const field& X)
{
    std::vector<int> groups(X.size()/dim, 0);
    for (std::size_t i = (1 << dim); i < groups.size(); ++i)
    {
        groups[i] = X[dim*i] < 0 ? 1 : 2;
    }
    return groups;
}


//- A slender body of chord 1 (x from -0.5 to 0.5), thickness 0.06 (y),
//  3D: span 1 (z), elliptic sections, sharp edges at x = +-0.5 in 2D (a
//  lens) and along them in 3D, inside a fixed box [-10, 10]^dim sampled on
//  its faces: the trailing edge's graph elements reach the far field
field slenderBodyInBox(int dim, std::vector<int>& groups)
{
    field x;
    groups.clear();
    const int nBox = 4;
    // Box faces: a coarse lattice on the boundary of [-10, 10]^dim
    for (int i = 0; i <= nBox; ++i)
    {
        for (int j = 0; j <= nBox; ++j)
        {
            for (int k = 0; k <= (dim == 3 ? nBox : 0); ++k)
            {
                const int ijk[3] = {i, j, k};
                bool onFace = false;
                for (int a = 0; a < dim; ++a)
                {
                    onFace = onFace || ijk[a] == 0 || ijk[a] == nBox;
                }
                if (!onFace) continue;
                for (int a = 0; a < dim; ++a)
                {
                    x.push_back(-10 + 20.0*ijk[a]/nBox);
                }
                groups.push_back(0);
            }
        }
    }
    // Body: a lens y = +-0.03 (1 - (2x)^2) in 2D, times a span in 3D
    const int nChord = 40, nSpan = dim == 3 ? 6 : 0;
    for (int s = 0; s <= nSpan; ++s)
    {
        for (int i = 0; i <= nChord; ++i)
        {
            const double xc = -0.5 + double(i)/nChord;
            const double t = 0.03*(1 - 4*xc*xc);
            for (const double sign : {1.0, -1.0})
            {
                if (sign < 0 && (i == 0 || i == nChord)) continue;
                x.push_back(xc);
                x.push_back(sign*t);
                if (dim == 3) x.push_back(-0.5 + double(s)/std::max(nSpan, 1));
                groups.push_back(1);
            }
        }
    }
    return x;
}


double maxError(const field& P, const field& disp, const field& expected)
{
    double err = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        err = std::max(err, std::abs(P[i] + disp[i] - expected[i]));
    }
    return err;
}

} // End anonymous namespace


TEST_P(coreTest, rotationAwareAffineMotionsAreExactWithSeveralGroups)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 200, rng);
    const field P = meshPoints(dim, 5000, rng);
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);

    mapping m;
    m.kind = mapping::type::rotationAware;
    m.groups = boxBodyGroups(dim, X);

    for (const affineMotion& mo : affineMotions())
    {
        const field Y = affine(dim, X, mo.A, mo.b);
        const field expected = affine(dim, P, mo.A, mo.b);

        // Every fitted gradient is the motion's, A - I
        const std::vector<double> G = fitGradients(g, Y.data(), m.groups.data());
        double gradErr = 0;
        for (std::size_t v = 0; v < G.size()/(dim*dim); ++v)
        {
            for (int a = 0; a < dim; ++a)
            {
                for (int c = 0; c < dim; ++c)
                {
                    gradErr = std::max
                    (
                        gradErr,
                        std::abs(G[dim*dim*v + dim*a + c] - mo.A[a][c] + (a == c))
                    );
                }
            }
        }
        EXPECT_LT(gradErr, 1e-11) << mo.name << " in " << dim << "D";

        field disp(P.size(), 0.0);
        motionStats stats;
        moveTo
        (
            g, w, Y.data(), P.data(), n, disp.data(), 6, stats,
            motionHooks(), m
        );
        EXPECT_EQ(stats.nSubSteps, 1) << mo.name;
        // Domain size 2: 1e-12 relative
        EXPECT_LT(maxError(P, disp, expected), 2e-12)
            << mo.name << " in " << dim << "D";
    }
}


TEST_P(coreTest, rotationAwareAffineMotionsAreExactWithAFlatPatch)
{
    // A flat plate (a segment in 2D, a square in 3D) as a group of its own:
    // its same-group neighbours span only its plane, the normal direction
    // comes from the fit over all neighbours
    const int dim = GetParam();
    field X = controlPoints(dim, 0, rng);
    std::vector<int> groups(X.size()/dim, 0);
    const int nPlate = 9;
    for (int i = 0; i < nPlate; ++i)
    {
        for (int j = 0; j < (dim == 3 ? nPlate : 1); ++j)
        {
            X.push_back(-0.4 + 0.8*i/(nPlate - 1));
            X.push_back(0.1);
            if (dim == 3) X.push_back(-0.4 + 0.8*j/(nPlate - 1));
            groups.push_back(1);
        }
    }
    const field P = meshPoints(dim, 3000, rng);
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);

    mapping m;
    m.kind = mapping::type::rotationAware;
    m.groups = groups;

    const double H[3][3] = {{1.1, 0.4, 0.1}, {-0.3, 0.9, 0.3}, {0.2, 0, 1}};
    const double b[3] = {0.3, -0.2, 0.1};
    const field Y = affine(dim, X, H, b);
    const field expected = affine(dim, P, H, b);

    // The plate's gradient needs the completion: without it (the group's
    // fit alone) its normal column would be missing
    const std::vector<double> G = fitGradients(g, Y.data(), groups.data());
    const std::size_t plate = X.size()/dim - 1;
    for (int a = 0; a < dim; ++a)
    {
        EXPECT_NEAR(G[dim*dim*plate + dim*a + 1], H[a][1] - (a == 1), 1e-12);
    }

    field disp(P.size(), 0.0);
    motionStats stats;
    moveTo
    (
        g, w, Y.data(), P.data(), n, disp.data(), 6, stats, motionHooks(), m
    );
    EXPECT_LT(maxError(P, disp, expected), 2e-12);
}


TEST_P(coreTest, rotationAwareZeroMotionIsBitForBit)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 100, rng);
    const field P = meshPoints(dim, 2000, rng);
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);

    mapping m;
    m.kind = mapping::type::rotationAware;
    m.groups = boxBodyGroups(dim, X);

    const std::vector<double> G = fitGradients(g, X.data(), m.groups.data());
    for (const double Gi : G)
    {
        ASSERT_EQ(Gi, 0.0);
    }

    field disp(P.size(), 0.0);
    motionStats stats;
    moveTo
    (
        g, w, X.data(), P.data(), n, disp.data(), 6, stats, motionHooks(), m
    );
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        ASSERT_EQ(P[i] + disp[i], P[i]);
    }
}


TEST_P(coreTest, rotationAwareMapRotatesPointsBehindASharpEdge)
{
    // A slender body pitched 20 degrees in a fixed box: the mesh just
    // behind its trailing edge must turn with it (local Jacobian of the
    // map near R); the paper's map translates it (Jacobian near I)
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = slenderBodyInBox(dim, groups);
    const std::size_t nc = X.size()/dim;

    const double angle = 20*M_PI/180;
    double R[3][3];
    rotation(angle, R);
    const double zero[3] = {0, 0, 0};
    field Y = affine(dim, X, R, zero);
    for (std::size_t i = 0; i < nc; ++i)
    {
        if (groups[i] == 0)
        {
            std::copy(&X[dim*i], &X[dim*i] + dim, &Y[dim*i]);
        }
    }

    // Probes at 0.5 % to 2 % of the chord behind the trailing edge, each
    // with dim neighbours h apart for the Jacobian
    const double h = 1e-4;
    field P;
    int nProbes = 0;
    for (const double dx : {0.005, 0.01, 0.02})
    {
        for (const double dy : {-0.004, 0.0, 0.004})
        {
            for (int k = -1; k < dim; ++k)
            {
                double p[3] = {0.5 + dx, dy, 0.1};
                if (k >= 0) p[k] += h;
                P.insert(P.end(), p, p + dim);
            }
            ++nProbes;
        }
    }
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), nc);
    pointWeights w;
    g.locate(P.data(), n, w);
    ASSERT_EQ(g.nInverted(Y.data(), &w), 0u);

    // |J - R| (Frobenius) over |R - I|, the worst probe
    auto worstJacobianError = [&](const mapping& m)
    {
        field disp(P.size(), 0.0);
        motionStats stats;
        moveTo
        (
            g, w, Y.data(), P.data(), n, disp.data(), 0, stats,
            motionHooks(), m
        );
        double RI = 0;
        for (int a = 0; a < dim; ++a)
        {
            for (int c = 0; c < dim; ++c)
            {
                RI += std::pow(R[a][c] - (a == c), 2);
            }
        }
        double worst = 0;
        for (int pr = 0; pr < nProbes; ++pr)
        {
            const std::size_t p0 = (dim + 1)*pr;
            double err = 0;
            for (int c = 0; c < dim; ++c)
            {
                for (int a = 0; a < dim; ++a)
                {
                    const double J =
                        (a == c)
                      + (disp[dim*(p0 + 1 + c) + a] - disp[dim*p0 + a])/h;
                    err += std::pow(J - R[a][c], 2);
                }
            }
            worst = std::max(worst, std::sqrt(err/RI));
        }
        return worst;
    };

    mapping barycentric;
    mapping rotationAware;
    rotationAware.kind = mapping::type::rotationAware;
    rotationAware.groups = groups;

    const double errOld = worstJacobianError(barycentric);
    const double errNew = worstJacobianError(rotationAware);
    std::printf
    (
        "%dD: worst |J - R|/|R - I| behind the trailing edge: barycentric "
        "%.3f, rotation-aware %.3f\n", dim, errOld, errNew
    );
    EXPECT_GT(errOld, 0.5) << "the paper's map should not turn these points";
    EXPECT_LT(errNew, 0.1);
}


TEST_P(coreTest, rotationAwareSubStepsAreHalvesWithTheGraphRebuiltBetween)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 60, rng);
    const field P = meshPoints(dim, 2000, rng);
    const std::size_t nc = X.size()/dim, n = P.size()/dim;
    const std::size_t nBox = 1 << dim;

    mapping m;
    m.kind = mapping::type::rotationAware;
    m.groups = boxBodyGroups(dim, X);

    const graph g(dim, X.data(), nc);
    pointWeights w;
    g.locate(P.data(), n, w);

    // The smallest body rotation that needs exactly one halving
    const double zero[3] = {0, 0, 0};
    bool found = false;
    for (int deg = 5; deg <= 90 && !found; deg += 5)
    {
        double R[3][3];
        rotation(deg*M_PI/180, R);
        field Y = affine(dim, X, R, zero);
        std::copy(X.begin(), X.begin() + dim*nBox, Y.begin());

        field disp(P.size(), 0.0);
        motionStats stats;
        moveTo
        (
            g, w, Y.data(), P.data(), n, disp.data(), 8, stats,
            motionHooks(), m
        );
        if (stats.nSubSteps != 2) continue;
        found = true;

        // By hand, each half with the gradients fitted on its own graph
        // relative to its build configuration
        const graph gN(dim, X.data(), nc, Y.data());
        pointWeights wN;
        gN.locate(P.data(), n, wN);
        field M(X.size());
        for (std::size_t i = 0; i < X.size(); ++i)
        {
            M[i] = 0.5*(X[i] + Y[i]);
        }
        field byHand(P.size(), 0.0);
        mapIncrement(gN, wN, M.data(), P.data(), byHand.data(), m);

        field PM(P);
        for (std::size_t i = 0; i < P.size(); ++i) PM[i] += byHand[i];
        const graph gM(dim, M.data(), nc, Y.data());
        pointWeights wM;
        gM.locate(PM.data(), n, wM);
        mapIncrement(gM, wM, Y.data(), PM.data(), byHand.data(), m);

        for (std::size_t i = 0; i < P.size(); ++i)
        {
            ASSERT_NEAR(disp[i], byHand[i], 1e-14);
        }

        // Not the barycentric map's result: the fit is in use
        field bary(P.size(), 0.0);
        motionStats statsB;
        moveTo(g, w, Y.data(), P.data(), n, bary.data(), 8, statsB);
        double diff = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            diff = std::max(diff, std::abs(bary[i] - disp[i]));
        }
        EXPECT_GT(diff, 1e-3);
    }
    EXPECT_TRUE(found) << "no rotation up to 90 degrees needs one halving";
}


TEST_P(coreTest, rotationAwareAcceptHookGetsNoSingleLocation)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 60, rng);
    const field P = meshPoints(dim, 500, rng);
    const std::size_t n = P.size()/dim;

    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);

    const field Y = bodyTurned(dim, X, 0.05);

    for (const bool rotationAware : {false, true})
    {
        mapping m;
        m.kind =
            rotationAware
          ? mapping::type::rotationAware : mapping::type::barycentric;
        motionHooks hooks;
        int nCalls = 0;
        const pointWeights* got = &w;
        hooks.accept = [&](const double*, const pointWeights* single)
        {
            ++nCalls;
            got = single;
            return true;
        };
        field disp(P.size(), 0.0);
        motionStats stats;
        EXPECT_EQ
        (
            moveTo
            (
                g, w, Y.data(), P.data(), n, disp.data(), 6, stats, hooks, m
            ),
            motionPath::singleMap
        );
        ASSERT_EQ(stats.nSubSteps, 1);
        EXPECT_EQ(nCalls, 1);
        EXPECT_EQ(got, rotationAware ? nullptr : &w);
    }
}


TEST_P(coreTest, adaptiveMapIsRotationAwareOnlyWhereTheBarycentricIsRefused)
{
    // The slender body pitched 20 degrees: with the fallback, a check
    // that passes everything keeps the paper's map to the bit; one that
    // refuses the paper's result gets the rotation-aware one at the same
    // sub-steps (no halving); one that refuses both halves the step and
    // tries the paper's map first again
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = slenderBodyInBox(dim, groups);
    const std::size_t nc = X.size()/dim;
    double R[3][3];
    rotation(20*M_PI/180, R);
    const double zero[3] = {0, 0, 0};
    field Y = affine(dim, X, R, zero);
    for (std::size_t i = 0; i < nc; ++i)
    {
        if (groups[i] == 0)
        {
            std::copy(&X[dim*i], &X[dim*i] + dim, &Y[dim*i]);
        }
    }
    const field P = meshPoints(dim, 400, rng);
    const std::size_t n = P.size()/dim;
    const graph g(dim, X.data(), nc);
    pointWeights w;
    g.locate(P.data(), n, w);
    ASSERT_EQ(g.nInverted(Y.data(), &w), 0u);

    motionPath path = motionPath::singleMap;
    auto run = [&](const mapping& m, const acceptFunction& accept,
                   motionStats& stats)
    {
        motionHooks hooks;
        hooks.accept = accept;
        field disp(P.size(), 0.0);
        path = moveTo
        (
            g, w, Y.data(), P.data(), n, disp.data(), 2, stats, hooks, m
        );
        return disp;
    };
    const acceptFunction all = [](const double*, const pointWeights*)
    {
        return true;
    };

    mapping paper;
    mapping rotating;
    rotating.kind = mapping::type::rotationAware;
    rotating.groups = groups;
    mapping fallback;
    fallback.kind = mapping::type::adaptive;
    fallback.groups = groups;

    motionStats s0, s1, s2;
    const field dPaper = run(paper, all, s0);
    const field dRotating = run(rotating, all, s0);
    ASSERT_NE(dPaper, dRotating);

    // Everything passes: the paper's map
    EXPECT_EQ(run(fallback, all, s1), dPaper);
    EXPECT_EQ(s1.nRotationAware, 0);
    EXPECT_EQ(path, motionPath::singleMap);

    // The paper's result refused: the rotation-aware one, not halved
    const acceptFunction notPaper = [&](const double* d, const pointWeights*)
    {
        return !std::equal(dPaper.begin(), dPaper.end(), d);
    };
    EXPECT_EQ(run(fallback, notPaper, s2), dRotating);
    EXPECT_EQ(path, motionPath::rotationAware);
    EXPECT_EQ(s2.nRotationAware, 1);
    EXPECT_EQ(s2.nRejected, 0);
    EXPECT_EQ(s2.nGraphBuilds, 0);

    // Both refused at the full step: halved, the paper's map first
    int nCalls = 0;
    std::vector<bool> singles;
    const acceptFunction third = [&](const double*, const pointWeights* w1)
    {
        singles.push_back(w1 != nullptr);
        return ++nCalls == 3;
    };
    motionStats s3;
    run(fallback, third, s3);
    EXPECT_EQ(path, motionPath::subSteps);
    EXPECT_EQ(nCalls, 3);
    EXPECT_EQ(s3.nRejected, 1);
    EXPECT_EQ(s3.nRotationAware, 0);
    // The first call is the paper's full step (one affine map per element,
    // so a single location), the second the rotation-aware one (none)
    ASSERT_EQ(singles.size(), 3u);
    EXPECT_TRUE(singles[0]);
    EXPECT_FALSE(singles[1]);
}


TEST_P(coreTest, rotationAwareWrongGroupCountIsAnError)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 20, rng);
    const field P = meshPoints(dim, 10, rng);
    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), P.size()/dim, w);
    mapping m;
    m.kind = mapping::type::rotationAware;
    m.groups.assign(3, 0);
    field disp(P.size(), 0.0);
    motionStats stats;
    EXPECT_THROW
    (
        moveTo
        (
            g, w, X.data(), P.data(), P.size()/dim, disp.data(), 6, stats,
            motionHooks(), m
        ),
        error
    );
}


//- A floor (group 0) at the bottom of the unit box and its top (group 1):
//  nPer control points along each floor axis, the same on the top
field floorAndTop(int dim, int nPer, std::vector<int>& groups)
{
    field X;
    groups.clear();
    const int nj = dim == 3 ? nPer : 1;
    for (int top = 0; top < 2; ++top)
    {
        for (int j = 0; j < nj; ++j)
        {
            for (int i = 0; i < nPer; ++i)
            {
                X.push_back(i/(nPer - 1.0));
                if (dim == 3) X.push_back(j/(nPer - 1.0));
                X.push_back(top);
                groups.push_back(top);
            }
        }
    }
    return X;
}


//- Points of a column above (x, y) at the given heights (y unused in 2D),
//  located in g
field column
(
    int dim,
    const graph& g,
    double x,
    double y,
    const std::vector<double>& heights,
    pointWeights& w
)
{
    field P;
    for (const double h : heights)
    {
        P.push_back(x);
        if (dim == 3) P.push_back(y);
        P.push_back(h);
    }
    g.locate(P.data(), P.size()/dim, w);
    return P;
}


//- The floor of floorAndTop raised by a bump of height 0.05 centred at
//  (0.5, yc) (yc unused in 2D): the control points at the target
field raisedFloor
(
    int dim,
    const field& X,
    const std::vector<int>& groups,
    double yc = 0.5
)
{
    field Y(X);
    for (std::size_t i = 0; i < groups.size(); ++i)
    {
        if (groups[i] != 0) continue;
        double r2 = (X[dim*i] - 0.5)*(X[dim*i] - 0.5);
        if (dim == 3) r2 += (X[dim*i + 1] - yc)*(X[dim*i + 1] - yc);
        Y[dim*i + dim - 1] += 0.05*std::exp(-r2/0.02);
    }
    return Y;
}


TEST_P(coreTest, releasedTriangulationLeavesTheGraphAsItWas)
{
    // buildAndLocate frees CGAL's triangulation after the locate: what the
    // motion uses of the graph (its elements, neighbours, the virtual
    // corners' motion, the inversion counts) is the same to the bit, and
    // locating again is a clear error
    const int dim = GetParam();
    // In this order: the random draws of each
    const field controls = controlPoints(dim, 300, rng);
    const field points = meshPoints(dim, 2000, rng);
    const builtAndLocated built(dim, controls, points);
    const field& X = built.X;
    const field& P = built.P;
    const std::size_t nc = built.nc, n = built.n;
    const pointWeights& w = built.w;
    const std::unique_ptr<graph>& g = built.g;
    const graph kept(dim, X.data(), nc);
    pointWeights wKept;
    kept.locate(P.data(), n, wKept);

    EXPECT_EQ(w.vertices, wKept.vertices);
    EXPECT_EQ(w.weights, wKept.weights);
    EXPECT_EQ(g->nVertices(), kept.nVertices());
    EXPECT_EQ(g->elements(), kept.elements());
    EXPECT_EQ(g->neighbours(), kept.neighbours());

    // A motion that inverts some elements: the same counts and corners
    field Y(X);
    for (std::size_t i = 0; i < Y.size(); ++i) Y[i] += 0.3*std::sin(3.0*i);
    EXPECT_EQ(g->nInverted(Y.data(), &w), kept.nInverted(Y.data(), &wKept));
    EXPECT_GT(kept.nInverted(Y.data()), 0u);
    EXPECT_EQ(g->nInverted(Y.data()), kept.nInverted(Y.data()));
    EXPECT_EQ(g->allPoints(Y.data()), kept.allPoints(Y.data()));

    pointWeights again;
    EXPECT_THROW(g->locate(P.data(), n, again), error);
}


TEST_P(coreTest, patchLocatesTheInvertedElementsPointsInTheDelaunayGraphOfAll)
{
    // The graph on X, valid with the body turned 10 degrees (X1, the
    // points there P1), inverts in some occupied elements at 60. The
    // local repair re-locates their points at X1 in a graph of a subset of
    // the control points grown until each holding element is one of the
    // Delaunay graph of all: the same control points and weights as a
    // graph rebuilt whole at X1; the other points keep theirs, the
    // repaired elements hold none
    const int dim = GetParam();

    // The body, and the box's faces as a lattice (a far field as dense as
    // the body: the repair stays local)
    field X = controlPoints(dim, 300, rng);
    const int m = dim == 2 ? 40 : 12;
    for (int i = 0; i <= m; ++i)
    {
        for (int j = 0; j <= m; ++j)
        {
            for (int k = 0; k <= (dim == 3 ? m : 0); ++k)
            {
                const int idx[3] = {i, j, k};
                bool onFace = false, corner = true;
                double x[3];
                for (int a = 0; a < dim; ++a)
                {
                    onFace = onFace || idx[a] == 0 || idx[a] == m;
                    corner = corner && (idx[a] == 0 || idx[a] == m);
                    x[a] = -1 + 2.0*idx[a]/m;
                }
                if (onFace && !corner) X.insert(X.end(), x, x + dim);
            }
        }
    }
    const field P = meshPoints(dim, 4000, rng);
    const std::size_t nc = X.size()/dim, n = P.size()/dim;
    pointWeights w;
    motionStats stats;
    const std::unique_ptr<graph> g
    (
        buildAndLocate(dim, X.data(), nc, P.data(), n, w, stats)
    );

    // The body turned, the box (its corners first, then the lattice) fixed
    auto turned = [&](const double angle)
    {
        field Y = bodyTurned(dim, X, angle);
        const std::size_t nBody = (1 << dim) + 300;
        std::copy(X.begin() + dim*nBody, X.end(), Y.begin() + dim*nBody);
        return Y;
    };
    const field X1 = turned(10*M_PI/180);
    ASSERT_EQ(g->nInverted(X1.data(), &w), 0u);
    field P1(P);
    mapIncrement(*g, w, X1.data(), P1.data());

    const field Y = turned(60*M_PI/180);
    const std::vector<std::size_t> inverted(g->invertedElements(Y.data(), &w));
    ASSERT_FALSE(inverted.empty());
    EXPECT_EQ(inverted.size(), g->nInverted(Y.data(), &w));

    pointWeights wp;
    std::vector<std::size_t> which;
    motionStats patchStats;
    const std::unique_ptr<graph> patch
    (
        patchGraph
        (
            *g, w, inverted, P1.data(), X1.data(), wp, which, patchStats
        )
    );
    ASSERT_FALSE(which.empty());
    EXPECT_LT(patch->nElements() - g->nElements(), g->nElements())
        << "not local: the whole rebuild's";

    // Each re-located point in an element that holds it (its weights
    // reproduce it) and whose circumsphere holds no control point: an
    // element of the Delaunay graph of all at X1 (where that graph is
    // ambiguous, the lattice's cospherical points, perhaps another than a
    // whole rebuild's); most as the whole rebuild's
    const graph whole(dim, X1.data(), nc);
    pointWeights ww;
    whole.locate(P1.data(), n, ww);
    const int nv = dim + 1;
    const std::vector<double> xp(patch->points());
    std::vector<char> repaired(n, 0);
    std::size_t nAsWhole = 0;
    for (const std::size_t p : which)
    {
        repaired[p] = 1;
        const double* v[4];
        double at[3] = {0, 0, 0};
        for (int j = 0; j < nv; ++j)
        {
            v[j] = &xp[dim*wp.vertices[nv*p + j]];
            EXPECT_GE(wp.weights[nv*p + j], -1e-12) << "point " << p;
            EXPECT_GE(patch->controlOf(wp.vertices[nv*p + j]), 0)
                << "point " << p << " beside a virtual corner";
            for (int a = 0; a < dim; ++a)
            {
                at[a] += wp.weights[nv*p + j]*v[j][a];
            }
        }
        for (int a = 0; a < dim; ++a)
        {
            EXPECT_NEAR(at[a], P1[dim*p + a], 1e-12) << "point " << p;
        }

        // The circumsphere: |c - v_k|^2 alike for every vertex, by least
        // squares on 2 (v_k - v_0) c = |v_k|^2 - |v_0|^2 (dim equations)
        double A[3][3] = {}, b[3] = {};
        for (int k = 0; k < dim; ++k)
        {
            for (int a = 0; a < dim; ++a)
            {
                A[k][a] = 2*(v[k + 1][a] - v[0][a]);
                b[k] += v[k + 1][a]*v[k + 1][a] - v[0][a]*v[0][a];
            }
        }
        double c[3] = {0, 0, 0};
        // Gaussian elimination with partial pivoting
        int perm[3] = {0, 1, 2};
        for (int col = 0; col < dim; ++col)
        {
            int best = col;
            for (int r = col + 1; r < dim; ++r)
            {
                if (std::abs(A[perm[r]][col]) > std::abs(A[perm[best]][col]))
                {
                    best = r;
                }
            }
            std::swap(perm[col], perm[best]);
            for (int r = col + 1; r < dim; ++r)
            {
                const double f = A[perm[r]][col]/A[perm[col]][col];
                for (int a = col; a < dim; ++a) A[perm[r]][a] -= f*A[perm[col]][a];
                b[perm[r]] -= f*b[perm[col]];
            }
        }
        for (int col = dim - 1; col >= 0; --col)
        {
            double sum = b[perm[col]];
            for (int a = col + 1; a < dim; ++a) sum -= A[perm[col]][a]*c[a];
            c[col] = sum/A[perm[col]][col];
        }
        double r2 = 0;
        for (int a = 0; a < dim; ++a) r2 += (c[a] - v[0][a])*(c[a] - v[0][a]);
        std::size_t inside = 0;
        for (std::size_t i = 0; i < nc; ++i)
        {
            double d2 = 0;
            for (int a = 0; a < dim; ++a)
            {
                d2 += (X1[dim*i + a] - c[a])*(X1[dim*i + a] - c[a]);
            }
            inside += d2 < r2*(1 - 1e-8);
        }
        EXPECT_EQ(inside, 0u) << "point " << p;

        std::vector<int> a(nv), bw(nv);
        for (int j = 0; j < nv; ++j)
        {
            a[j] = patch->controlOf(wp.vertices[nv*p + j]);
            bw[j] = ww.vertices[nv*p + j];
        }
        std::sort(a.begin(), a.end());
        std::sort(bw.begin(), bw.end());
        nAsWhole += (a == bw);
    }
    EXPECT_GE(10*nAsWhole, 8*which.size())
        << nAsWhole << " of " << which.size() << " as the whole rebuild";
    for (std::size_t p = 0; p < n; ++p)
    {
        if (!repaired[p])
        {
            EXPECT_EQ(wp.elements[p], w.elements[p]);
        }
    }
    for (const std::size_t e : inverted)
    {
        EXPECT_EQ(wp.occupied[e], 0) << "element " << e;
    }
    EXPECT_LT(patch->nInverted(Y.data(), &wp), inverted.size());
}


TEST_P(coreTest, patchMapsAnAffineMotionExactly)
{
    // Points re-located at an affine configuration X1 of X (any elements
    // repaired) and mapped on to another affine motion Y of X: every point
    // at its affine image, those re-located from X1 as the others from X
    const int dim = GetParam();
    // In this order: the random draws of each
    const field controls = controlPoints(dim, 200, rng);
    const field points = meshPoints(dim, 2000, rng);
    builtAndLocated built(dim, controls, points);
    const field& X = built.X;
    const field& P = built.P;
    const pointWeights& w = built.w;
    motionStats& stats = built.stats;
    const std::unique_ptr<graph>& g = built.g;
    const std::vector<affineMotion> motions(affineMotions());
    const affineMotion& first = motions[1];
    const field X1 = affine(dim, X, first.A, first.b);
    const field P1 = affine(dim, P, first.A, first.b);

    std::vector<std::size_t> elements;
    for (std::size_t e = 0; e < g->nElements() && elements.size() < 12; ++e)
    {
        if (w.occupied[e]) elements.push_back(e);
    }
    pointWeights wp;
    std::vector<std::size_t> which;
    const std::unique_ptr<graph> patch
    (
        patchGraph(*g, w, elements, P1.data(), X1.data(), wp, which, stats)
    );
    ASSERT_FALSE(which.empty());

    for (const affineMotion& m : motions)
    {
        const field Y = affine(dim, X, m.A, m.b);
        const field expected = affine(dim, P, m.A, m.b);
        field disp(P.size(), 0.0);
        for (const std::size_t p : which)
        {
            for (int k = 0; k < dim; ++k)
            {
                disp[dim*p + k] = P1[dim*p + k] - P[dim*p + k];
            }
        }
        // The barycentric map and the rotation-aware one (each part's
        // gradients relative to its own configuration)
        field dispR(disp);
        mapIncrement(*patch, wp, Y.data(), disp.data());
        field at(P);
        for (const std::size_t p : which)
        {
            for (int k = 0; k < dim; ++k)
            {
                at[dim*p + k] = P1[dim*p + k];
            }
        }
        mapping rotationAware;
        rotationAware.kind = mapping::type::rotationAware;
        mapIncrement(*patch, wp, Y.data(), at.data(), dispR.data(), rotationAware);
        double worst = 0, worstR = 0;
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            worst = std::max(worst, std::abs(P[i] + disp[i] - expected[i]));
            worstR = std::max(worstR, std::abs(P[i] + dispR[i] - expected[i]));
        }
        EXPECT_LT(worst, 1e-12) << m.name;
        EXPECT_LT(worstR, 1e-12) << m.name << " rotation-aware";
    }
}


TEST_P(coreTest, nearWallAddsNothingForAffineOrZeroMotions)
{
    const int dim = GetParam();
    const field X = controlPoints(dim, 200, rng);
    const field P = meshPoints(dim, 3000, rng);
    const std::size_t n = P.size()/dim;
    const graph g(dim, X.data(), X.size()/dim);
    pointWeights w;
    g.locate(P.data(), n, w);
    const std::vector<int> groups = boxBodyGroups(dim, X);
    const nearWall blend
    (
        dim, X.data(), X.size()/dim, X.size()/dim, groups.data(), nullptr, w,
        P.data(), n
    );
    ASSERT_GT(blend.size(), 0u);

    for (const affineMotion& mo : affineMotions())
    {
        const field Y = affine(dim, X, mo.A, mo.b);
        field target(P.size(), 0.25), share(n, 0.5);
        const field before(target), shareBefore(share);
        EXPECT_FALSE
        (
            blend.apply(Y.data(), target.data(), share.data())
        ) << mo.name;
        EXPECT_TRUE(target == before && share == shareBefore) << mo.name;
    }
    field target(P.size(), 0.0), share(n, 0.0);
    EXPECT_FALSE(blend.apply(X.data(), target.data(), share.data()));
    EXPECT_TRUE(target == field(P.size(), 0.0) && share == field(n, 0.0));
}


TEST_P(coreTest, nearWallTurnsTheCellsAboveARaisedFloorWithIt)
{
    // A bump raised on the floor, the top fixed: the barycentric map moves
    // the points above the bump's flank vertically only; the blend turns
    // the column there towards the floor's new normal (outwards, down the
    // flank), most near the floor, and leaves points on the floor alone
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = floorAndTop(dim, 41, groups);
    const std::size_t nc = X.size()/dim;
    const double xc = 0.7, amp = 0.05, s2 = 0.02;
    auto bump = [&](const double* x)
    {
        double r2 = (x[0] - 0.5)*(x[0] - 0.5);
        if (dim == 3) r2 += (x[1] - 0.5)*(x[1] - 0.5);
        return amp*std::exp(-r2/s2);
    };
    field Y(X);
    for (std::size_t i = 0; i < nc; ++i)
    {
        if (groups[i] == 0) Y[dim*i + dim - 1] += bump(&X[dim*i]);
    }

    // A column above x = xc (y = 0.5), from the floor up
    const std::vector<double> heights({0, 0.01, 0.02, 0.04, 0.08, 0.5, 0.95});
    const graph g(dim, X.data(), nc);
    pointWeights w;
    const field P = column(dim, g, xc, 0.5, heights, w);
    const std::size_t n = P.size()/dim;

    field disp(P.size(), 0.0);
    mapIncrement(g, w, Y.data(), disp.data());
    const field plain(disp);
    const nearWall blend
    (
        dim, X.data(), nc, nc, groups.data(), nullptr, w, P.data(), n
    );
    field target(P.size(), 0.0), share(n, 0.0);
    ASSERT_TRUE(blend.apply(Y.data(), target.data(), share.data()));
    for (std::size_t p = 0; p < n; ++p)
    {
        EXPECT_GE(share[p], 0);
        EXPECT_LE(share[p], 1);
        for (int a = 0; a < dim; ++a)
        {
            disp[dim*p + a] = (1 - share[p])*disp[dim*p + a] + target[dim*p + a];
        }
    }

    // The floor's slope at xc: the normal's tilt, outwards
    const double slope =
        -amp*2*(xc - 0.5)/s2*std::exp(-(xc - 0.5)*(xc - 0.5)/s2);
    ASSERT_LT(slope, -0.1);

    // The point on the floor: untouched
    for (int a = 0; a < dim; ++a) EXPECT_EQ(disp[a], plain[a]);

    // Near the floor the column leans outwards, by about the slope
    const double lean = (disp[2*dim] - disp[dim])/(heights[2] - heights[1]);
    EXPECT_GT(lean, 0.3*(-slope)) << "slope " << slope;
    EXPECT_LT(lean, 1.5*(-slope)) << "slope " << slope;

    // The blend fades: near the top it is a small fraction of that
    const double nearFloor = std::abs(disp[dim*4] - plain[dim*4]);
    const double nearTop = std::abs(disp[dim*6] - plain[dim*6]);
    EXPECT_GT(nearFloor, 0);
    EXPECT_LT(nearTop, 0.2*nearFloor);
}


TEST_P(coreTest, nearWallTurnsWithARigidMotionOfTheWholeConfiguration)
{
    // The blend is of the walls' local rigid motions, so a rigid motion
    // (Q, c) of the whole deformed configuration moves its points with it:
    // share x + target_Q = Q (share x + target) + share c. A large turn, so
    // that the fits' rotations are far from the identity. A blend made
    // with the points' displacements disp0 adds share disp0: it outlives
    // the graph it was made with
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = floorAndTop(dim, 21, groups);
    const std::size_t nc = X.size()/dim;
    const field Y = raisedFloor(dim, X, groups, 0.4);
    const double th = 70*M_PI/180;
    const double Q[3][3] =
    {
        {std::cos(th), -std::sin(th)*0.6, -std::sin(th)*0.8},
        {std::sin(th), std::cos(th)*0.6, std::cos(th)*0.8},
        {0, dim == 3 ? -0.8 : 0, dim == 3 ? 0.6 : 0}
    };
    const double Q2[2][2] =
        {{std::cos(th), -std::sin(th)}, {std::sin(th), std::cos(th)}};
    const double c[3] = {0.3, -0.2, 0.1};
    auto turn = [&](const double* x, double* y, const double s)
    {
        for (int a = 0; a < dim; ++a)
        {
            y[a] = s*c[a];
            for (int b = 0; b < dim; ++b)
            {
                y[a] += (dim == 3 ? Q[a][b] : Q2[a][b])*x[b];
            }
        }
    };
    field YQ(Y.size());
    for (std::size_t i = 0; i < nc; ++i) turn(&Y[dim*i], &YQ[dim*i], 1);

    const graph g(dim, X.data(), nc);
    pointWeights w;
    const field P = meshPoints(dim, 400, rng);
    const std::size_t n = P.size()/dim;
    g.locate(P.data(), n, w);
    field disp0(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) disp0[i] = 0.01*std::sin(7.0*i);

    const nearWall blend
    (
        dim, X.data(), nc, nc, groups.data(), nullptr, w, P.data(), n
    );
    const nearWall blend0
    (
        dim, X.data(), nc, nc, groups.data(), nullptr, w, P.data(), n, 2,
        disp0.data()
    );
    field target(P.size(), 0.0), share(n, 0.0);
    field targetQ(P.size(), 0.0), shareQ(n, 0.0);
    field target0(P.size(), 0.0), share0(n, 0.0);
    ASSERT_TRUE(blend.apply(Y.data(), target.data(), share.data()));
    ASSERT_TRUE(blend.apply(YQ.data(), targetQ.data(), shareQ.data()));
    ASSERT_TRUE(blend0.apply(Y.data(), target0.data(), share0.data()));

    std::size_t nBlended = 0;
    double worst = 0, worst0 = 0;
    for (std::size_t p = 0; p < n; ++p)
    {
        EXPECT_EQ(share[p], shareQ[p]);
        EXPECT_EQ(share[p], share0[p]);
        if (share[p] <= 0) continue;
        ++nBlended;
        double moved[3], expected[3];
        for (int a = 0; a < dim; ++a)
        {
            moved[a] = share[p]*P[dim*p + a] + target[dim*p + a];
        }
        turn(moved, expected, share[p]);
        for (int a = 0; a < dim; ++a)
        {
            const double got = share[p]*P[dim*p + a] + targetQ[dim*p + a];
            worst = std::max(worst, std::abs(got - expected[a]));
            worst0 =
                std::max
                (
                    worst0,
                    std::abs
                    (
                        target0[dim*p + a] - target[dim*p + a]
                      - share[p]*disp0[dim*p + a]
                    )
                );
        }
    }
    EXPECT_GT(nBlended, 20u);
    EXPECT_LT(worst, 1e-12);
    EXPECT_LT(worst0, 1e-15);
}


TEST_P(coreTest, nearWallTellsADeformingWallByItsOwnPoints)
{
    // The floor moved affinely, its mirror images across x = 0 (after the
    // own points, in the floor's group) mirrored: floor and images
    // together do not move affinely, the floor alone does, so nothing is
    // blended; counted as the floor's own points, they would be
    const int dim = GetParam();
    std::vector<int> groups;
    field X = floorAndTop(dim, 11, groups);
    const std::size_t nOwn = X.size()/dim;
    for (std::size_t i = 0; i < nOwn; ++i)
    {
        if (groups[i] != 0 || X[dim*i] == 0) continue;
        X.push_back(-X[dim*i]);
        for (int a = 1; a < dim; ++a) X.push_back(X[dim*i + a]);
        groups.push_back(0);
    }
    const std::size_t nc = X.size()/dim;
    field Y(X);
    for (std::size_t i = 0; i < nc; ++i)
    {
        if (groups[i] != 0) continue;
        const double x = i < nOwn ? X[dim*i] : -X[dim*i];
        const double sign = i < nOwn ? 1 : -1;
        Y[dim*i] += sign*0.1*x;
        Y[dim*i + dim - 1] += 0.05*x;
    }
    const graph g(dim, X.data(), nc);
    pointWeights w;
    const field P = column(dim, g, 0.3, 0.5, {0.02, 0.1, 0.4}, w);
    const std::size_t n = P.size()/dim;
    for (const std::size_t own : {nOwn, nc})
    {
        const nearWall blend
        (
            dim, X.data(), nc, own, groups.data(), nullptr, w, P.data(), n
        );
        field target(P.size(), 0.0), share(n, 0.0);
        EXPECT_EQ
        (
            blend.apply(Y.data(), target.data(), share.data()),
            own == nc
        ) << own << " own points of " << nc;
    }
}


TEST_P(coreTest, nearWallTellsARigidWallByItsMotionNotItsNoise)
{
    // The floor translated by 0.01 of the domain, each point off the
    // translation by 1e-6 of it (the noise of constraints and round-off:
    // 1e-8 of the floor's extent, far above round-off of it): a rigid
    // wall, not blended. Off by 1e-2 of it, the floor deforms
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = floorAndTop(dim, 11, groups);
    const std::size_t nc = X.size()/dim;
    for (const double noise : {1e-6, 1e-2})
    {
        field Y(X);
        for (std::size_t i = 0; i < nc; ++i)
        {
            if (groups[i] != 0) continue;
            for (int a = 0; a < dim; ++a)
            {
                Y[dim*i + a] +=
                    0.01*(1 + noise*std::sin(7.0*double(i) + a));
            }
        }
        const std::vector<char> moving =
            nearWall::moving(dim, X.data(), nc, groups.data(), Y.data());
        ASSERT_FALSE(moving.empty());
        EXPECT_EQ(moving[0], noise > 1e-4) << "noise " << noise;
    }
}


//- Two "processors" (threads) that combine lists as a decomposed run's
//  reductions do: each's list, then every one the elementwise sum or max
class twoParts
{
    std::mutex mutex_;
    std::condition_variable turn_;
    int arrived_ = 0, generation_ = 0;
    std::vector<double> lists_[2];

    void wait(std::unique_lock<std::mutex>& lock)
    {
        const int g = generation_;
        if (++arrived_ == 2)
        {
            arrived_ = 0;
            ++generation_;
            turn_.notify_all();
        }
        else
        {
            turn_.wait(lock, [&]{ return generation_ != g; });
        }
    }

public:

    nearWall::combineList combine(int part, bool sum)
    {
        return [this, part, sum](std::vector<double>& values)
        {
            std::unique_lock<std::mutex> lock(mutex_);
            lists_[part] = values;
            wait(lock);
            for (std::size_t i = 0; i < values.size(); ++i)
            {
                values[i] =
                    sum
                  ? lists_[0][i] + lists_[1][i]
                  : std::max(lists_[0][i], lists_[1][i]);
            }
            wait(lock);
        };
    }
};


TEST_P(coreTest, nearWallTellsDeformingWallsOverProcessorsAsAlone)
{
    // The walls' affinity test of a decomposed run from the sums of each
    // processor's own control points (holding no value of the others':
    // NaN there) flags the walls the test of all does: a floor turned and
    // moved (rigid), moved with noise of 1e-6 of it (rigid), of 1e-2, raised
    // by a bump and moved rigidly apart where each processor's points are
    // (deforming); alone (one processor) and on two
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = floorAndTop(dim, 11, groups);
    const std::size_t nc = X.size()/dim;
    std::vector<field> motions;
    for (const double noise : {0.0, 1e-6, 1e-2})
    {
        field Y(X);
        for (std::size_t i = 0; i < nc; ++i)
        {
            if (groups[i] != 0) continue;
            // A turn by 0.1 rad in the (0, dim - 1) plane, a translation
            const double c = std::cos(0.1), s = std::sin(0.1);
            const double x = X[dim*i], z = X[dim*i + dim - 1];
            Y[dim*i] = c*x - s*z + 0.01;
            Y[dim*i + dim - 1] = s*x + c*z - 0.02;
            for (int a = 0; a < dim; ++a)
            {
                Y[dim*i + a] += 0.01*noise*std::sin(7.0*double(i) + a);
            }
        }
        motions.push_back(Y);
    }
    motions.push_back(raisedFloor(dim, X, groups));
    {
        // Each processor's points translated alike, the two apart: rigid
        // on each, not together
        field Y(X);
        for (std::size_t i = 0; i < nc; ++i)
        {
            if (groups[i] == 0) Y[dim*i + dim - 1] += i % 3 ? -0.01 : 0.01;
        }
        motions.push_back(Y);
    }

    for (std::size_t m = 0; m < motions.size(); ++m)
    {
        const field& Y = motions[m];
        const std::vector<char> alone =
            nearWall::moving(dim, X.data(), nc, groups.data(), Y.data());
        ASSERT_EQ(alone.size(), 2u);
        EXPECT_EQ(alone[0], m >= 2) << "motion " << m;
        EXPECT_EQ(alone[1], 0) << "motion " << m;

        std::vector<int> all(nc);
        std::iota(all.begin(), all.end(), 0);
        const nearWall::combineList same = [](std::vector<double>&) {};
        EXPECT_EQ
        (
            nearWall::moving
            (
                dim, X.data(), nc, groups.data(), Y.data(), all, same, same
            ),
            alone
        ) << "one processor, motion " << m;

        // Every third point the first's, the others the second's
        twoParts parts;
        std::vector<char> flags[2];
        std::vector<std::thread> processors;
        for (int part = 0; part < 2; ++part)
        {
            processors.emplace_back
            (
                [&, part]()
                {
                    std::vector<int> own;
                    field mine(Y.size(), std::nan(""));
                    for (std::size_t i = 0; i < nc; ++i)
                    {
                        if ((i % 3 == 0) == (part == 0))
                        {
                            own.push_back(int(i));
                            for (int a = 0; a < dim; ++a)
                            {
                                mine[dim*i + a] = Y[dim*i + a];
                            }
                        }
                    }
                    flags[part] = nearWall::moving
                    (
                        dim, X.data(), nc, groups.data(), mine.data(), own,
                        parts.combine(part, true), parts.combine(part, false)
                    );
                }
            );
        }
        for (std::thread& t : processors) t.join();
        EXPECT_EQ(flags[0], alone) << "two processors, motion " << m;
        EXPECT_EQ(flags[1], alone) << "two processors, motion " << m;
    }
}


TEST_P(coreTest, nearWallIsTheSameOnAnyNumberOfThreads)
{
    // The floor's bump under points all over the box: the blend set up
    // and applied on 2 and 3 threads equals the blend on one to the bit
    // (the feet's blocks listed in order; each anchor's sums, fit and foot
    // map one thread's, in the serial order). A fine floor, so that the
    // loops have many chunks to hand out
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = floorAndTop(dim, dim == 3 ? 41 : 1601, groups);
    const std::size_t nc = X.size()/dim;
    const field Y = raisedFloor(dim, X, groups);
    std::uniform_real_distribution<double> u(0.001, 0.999);
    field P;
    for (int i = 0; i < dim*4000; ++i) P.push_back(u(rng));
    const std::size_t n = P.size()/dim;
    const graph g(dim, X.data(), nc);
    pointWeights w;
    g.locate(P.data(), n, w);
    const nearWall blend
    (
        dim, X.data(), nc, nc, groups.data(), nullptr, w, P.data(), n
    );
    ASSERT_GT(blend.size(), 1000u);

    field target1(P.size(), 0.0), share1(n, 0.0);
    ASSERT_TRUE(blend.apply(Y.data(), target1.data(), share1.data(), 1));
    double moved = 0;
    for (const double t : target1) moved = std::max(moved, std::abs(t));
    EXPECT_GT(moved, 1e-3);
    for (const int threads : {2, 3})
    {
        const nearWall blendOn
        (
            dim, X.data(), nc, nc, groups.data(), nullptr, w, P.data(), n,
            2, nullptr, threads
        );
        EXPECT_EQ(blendOn.size(), blend.size()) << threads << " threads";
        for (const nearWall* b : {&blend, &blendOn})
        {
            field target(P.size(), 0.0), share(n, 0.0);
            ASSERT_TRUE
            (
                b->apply(Y.data(), target.data(), share.data(), threads)
            );
            EXPECT_TRUE(target == target1) << threads << " threads";
            EXPECT_TRUE(share == share1) << threads << " threads";
        }
    }
}


TEST_P(coreTest, nearWallFadesOutBesideAWallOfAnotherMotion)
{
    // The floor's bump as above, the fixed top now a wall of another
    // motion: points nearer the top than the floor keep the graph's map
    // exactly (share 0), points near the floor blend as without it
    const int dim = GetParam();
    std::vector<int> groups;
    const field X = floorAndTop(dim, 21, groups);
    const std::size_t nc = X.size()/dim;
    const field Y = raisedFloor(dim, X, groups);
    std::vector<int> floorOnly(groups);
    std::vector<char> top(nc, 0);
    for (std::size_t i = 0; i < nc; ++i)
    {
        if (groups[i] == 1)
        {
            floorOnly[i] = -1;
            top[i] = 1;
        }
    }

    const std::vector<double> heights({0.01, 0.04, 0.08, 0.55, 0.7, 0.95});
    const graph g(dim, X.data(), nc);
    pointWeights w;
    const field P = column(dim, g, 0.63, 0.47, heights, w);
    const std::size_t n = P.size()/dim;

    field shares[2], targets[2];
    for (int withTop = 0; withTop < 2; ++withTop)
    {
        const nearWall blend
        (
            dim, X.data(), nc, nc, floorOnly.data(),
            withTop ? top.data() : nullptr, w, P.data(), n
        );
        shares[withTop].assign(n, 0.0);
        targets[withTop].assign(P.size(), 0.0);
        ASSERT_TRUE
        (
            blend.apply
            (
                Y.data(), targets[withTop].data(),
                shares[withTop].data()
            )
        );
    }
    for (std::size_t p = 0; p < n; ++p)
    {
        if (heights[p] < 0.25)
        {
            EXPECT_GT(shares[1][p], 0) << "height " << heights[p];
            EXPECT_EQ(shares[1][p], shares[0][p]) << "height " << heights[p];
        }
        else if (heights[p] > 0.5)
        {
            EXPECT_GT(shares[0][p], 0) << "height " << heights[p];
            EXPECT_EQ(shares[1][p], 0) << "height " << heights[p];
            for (int a = 0; a < dim; ++a)
            {
                EXPECT_EQ(targets[1][dim*p + a], 0);
            }
        }
    }
}


//- Control points with many cocircular sets: the box's faces on a
//  structured m-grid, and the body's points of controlPoints
field structuredControls(int dim, int m, std::mt19937& rng)
{
    field x;
    const int nGrid = dim == 3 ? m*m*m : m*m;
    for (int g = 0; g < nGrid; ++g)
    {
        const int idx[3] = {g % m, (g/m) % m, dim == 3 ? g/(m*m) : 0};
        bool onFace = false;
        for (int k = 0; k < dim; ++k)
        {
            onFace = onFace || idx[k] == 0 || idx[k] == m - 1;
        }
        if (!onFace) continue;
        for (int k = 0; k < dim; ++k)
        {
            x.push_back(-1 + 2.0*idx[k]/(m - 1));
        }
    }
    const field body(controlPoints(dim, 150, rng));
    x.insert(x.end(), body.begin() + dim*(1 << dim), body.end());
    return x;
}


//- Mesh points: random ones and a lattice (points on the graph's faces
//  and edges), outside the body
field latticeAndRandomPoints(int dim, std::mt19937& rng)
{
    field p(meshPoints(dim, 2000, rng));
    const int m = 13;
    const int nGrid = dim == 3 ? m*m*m : m*m;
    for (int g = 0; g < nGrid; ++g)
    {
        const int idx[3] = {g % m, (g/m) % m, dim == 3 ? g/(m*m) : 0};
        double v[3] = {0, 0, 0}, r2 = 0;
        for (int k = 0; k < dim; ++k)
        {
            v[k] = -0.96 + 1.92*idx[k]/(m - 1);
            r2 += v[k]*v[k];
        }
        if (r2 > 0.35*0.35) p.insert(p.end(), v, v + dim);
    }
    return p;
}


//- The points of P (dim each) of rank's slab in x of nRanks, equal counts
field slab(int dim, const field& P, int rank, int nRanks)
{
    const std::size_t n = P.size()/dim;
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](std::size_t a, std::size_t b) { return P[dim*a] < P[dim*b]; }
    );
    field mine;
    for (std::size_t k = rank*n/nRanks; k < (rank + 1)*n/nRanks; ++k)
    {
        mine.insert(mine.end(), &P[dim*order[k]], &P[dim*order[k]] + dim);
    }
    return mine;
}


//- The elements of g as sorted vertex tuples
std::set<std::vector<int>> elementSet(const graph& g)
{
    const int nv = g.dim() + 1;
    std::set<std::vector<int>> all;
    for (std::size_t e = 0; e < g.nElements(); ++e)
    {
        std::vector<int> t
        (
            g.elements().begin() + nv*e, g.elements().begin() + nv*(e + 1)
        );
        std::sort(t.begin(), t.end());
        all.insert(t);
    }
    return all;
}


TEST_P(coreTest, sharesHoldTheWholeGraphsElementsOfTheirPoints)
{
    // Each processor's share of the graph (share) holds, for its points,
    // the elements of the graph of all control points, vertex for vertex,
    // and locates them there to the bit: on structured control points full
    // of cocircular sets, nudged or not
    const int dim = GetParam();
    const int nv = dim + 1;
    const field X(structuredControls(dim, dim == 3 ? 9 : 17, rng));
    const std::size_t nc = X.size()/dim;
    const field Pall(latticeAndRandomPoints(dim, rng));
    const field Y(bodyTurned(dim, X, 0.2));

    for (const bool nudged : {false, true})
    {
        const double* target = nudged ? Y.data() : nullptr;
        const graph whole(dim, X.data(), nc, target);
        const std::set<std::vector<int>> wholeElements(elementSet(whole));

        for (const int nRanks : {1, 2, 4})
        {
            for (int rank = 0; rank < nRanks; ++rank)
            {
                SCOPED_TRACE
                (
                    std::string(nudged ? "nudged, " : "")
                  + "share " + std::to_string(rank) + " of "
                  + std::to_string(nRanks)
                );
                const field P(slab(dim, Pall, rank, nRanks));
                const std::size_t n = P.size()/dim;
                pointWeights w;
                whole.locate(P.data(), n, w);

                share s;
                s.points = P.data();
                s.nPoints = n;
                const graph part(dim, X.data(), nc, target, s);
                const pointWeights& ws = s.located;
                ASSERT_EQ(ws.size(), n);
                // The outer slabs of four leave out the far side's points
                // (the inner ones' elements reach across this coarse set)
                if (nRanks == 4 && (rank == 0 || rank == nRanks - 1))
                {
                    EXPECT_LT(part.nVertices(), whole.nVertices());
                }

                // Every element that holds a point is the whole graph's
                std::size_t nHolding = 0;
                for (std::size_t e = 0; e < part.nElements(); ++e)
                {
                    if (!ws.occupied[e]) continue;
                    ++nHolding;
                    std::vector<int> t
                    (
                        part.elements().begin() + nv*e,
                        part.elements().begin() + nv*(e + 1)
                    );
                    std::sort(t.begin(), t.end());
                    EXPECT_TRUE(wholeElements.count(t))
                        << "share element " << e << " is not the whole's";
                }
                EXPECT_GT(nHolding, 0u);

                // A point strictly inside: the same element, the same
                // weights to the bit
                std::size_t nSame = 0;
                for (std::size_t p = 0; p < n; ++p)
                {
                    const double* e = &w.weights[nv*p];
                    if (*std::min_element(e, e + nv) <= 1e-9) continue;
                    for (int j = 0; j < nv; ++j)
                    {
                        ASSERT_EQ(ws.vertices[nv*p + j], w.vertices[nv*p + j])
                            << "point " << p;
                        ASSERT_EQ(ws.weights[nv*p + j], w.weights[nv*p + j])
                            << "point " << p;
                    }
                    ++nSame;
                }
                EXPECT_GT(nSame, n/2);

                // Every point maps alike (one on a face to round-off)
                field d(dim*n, 0.0), ds(dim*n, 0.0);
                mapIncrement(whole, w, Y.data(), d.data());
                mapIncrement(part, ws, Y.data(), ds.data());
                for (std::size_t i = 0; i < d.size(); ++i)
                {
                    ASSERT_NEAR(ds[i], d[i], 1e-12) << "point " << i/dim;
                }
                EXPECT_EQ(ws.nOutside, w.nOutside);
            }
        }
    }
}


TEST_P(coreTest, shareStarsGiveTheWholeGraphsRotationAwareMap)
{
    // With stars a share holds every neighbour of its elements' vertices:
    // the rotation-aware map's gradient fits, and so the map, are the
    // whole graph's
    const int dim = GetParam();
    const field X(structuredControls(dim, dim == 3 ? 9 : 17, rng));
    const std::size_t nc = X.size()/dim;
    const field Pall(latticeAndRandomPoints(dim, rng));
    const field Y(bodyTurned(dim, X, 0.3));
    mapping m;
    m.kind = mapping::type::rotationAware;
    for (std::size_t i = 0; i < nc; ++i)
    {
        // The box's points one group, the body's another
        double r2 = 0;
        for (int k = 0; k < dim; ++k) r2 += X[dim*i + k]*X[dim*i + k];
        m.groups.push_back(r2 < 0.5);
    }

    const graph whole(dim, X.data(), nc);
    const int nRanks = 3;
    for (int rank = 0; rank < nRanks; ++rank)
    {
        SCOPED_TRACE("share " + std::to_string(rank));
        const field P(slab(dim, Pall, rank, nRanks));
        const std::size_t n = P.size()/dim;
        pointWeights w;
        whole.locate(P.data(), n, w);
        share s;
        s.points = P.data();
        s.nPoints = n;
        s.stars = true;
        const graph part(dim, X.data(), nc, nullptr, s);

        field d(dim*n, 0.0), ds(dim*n, 0.0);
        mapIncrement(whole, w, Y.data(), P.data(), d.data(), m);
        mapIncrement(part, s.located, Y.data(), P.data(), ds.data(), m);
        double dMax = 0;
        for (std::size_t i = 0; i < d.size(); ++i)
        {
            ASSERT_NEAR(ds[i], d[i], 1e-12) << "point " << i/dim;
            dMax = std::max(dMax, std::abs(d[i]));
        }
        EXPECT_GT(dMax, 0.01);
    }
}


TEST_P(coreTest, hullOfTheProcessorsBlocksIsTheHullOfAll)
{
    // hullPoints over processors: each takes its block's hull, all the
    // hull of the union; the gather is played here by each block's hull
    // computed beforehand
    const int dim = GetParam();
    const field X(structuredControls(dim, dim == 3 ? 7 : 11, rng));
    const std::size_t nc = X.size()/dim;
    std::vector<int> all(nc);
    for (std::size_t i = 0; i < nc; ++i) all[i] = int(i);
    const std::vector<int> hull(hullPoints(dim, X.data(), all));
    EXPECT_LT(hull.size(), nc);
    EXPECT_GT(hull.size(), std::size_t(1 << dim));

    const int nRanks = 3;
    std::vector<int> gathered;
    for (int r = 0; r < nRanks; ++r)
    {
        std::vector<int> block;
        for (std::size_t i = r*nc/nRanks; i < (r + 1)*nc/nRanks; ++i)
        {
            block.push_back(int(i));
        }
        const std::vector<int> h(hullPoints(dim, X.data(), block));
        gathered.insert(gathered.end(), h.begin(), h.end());
    }
    for (int r = 0; r < nRanks; ++r)
    {
        buildOptions options;
        options.rank = r;
        options.nRanks = nRanks;
        options.gather = [&](std::vector<int>& v) { v = gathered; };
        EXPECT_EQ(hullPoints(dim, X.data(), nc, options), hull);
    }

    // Control points that do not span dim dimensions (on a line): the
    // error a graph of them gives
    field line;
    for (int i = 0; i < 20; ++i)
    {
        for (int k = 0; k < dim; ++k) line.push_back(0.1*i*(k == 0));
    }
    EXPECT_THROW(hullPoints(dim, line.data(), 20, buildOptions()), error);
    EXPECT_THROW(graph(dim, line.data(), 20), error);
}


TEST_P(coreTest, hullPointsAreThoseOnTheHullsBoundary)
{
    // Every point on the boundary of the convex hull and no other, where
    // that is known without a hull: an integer grid sheared by integers
    // (exact in doubles: its faces' points coplanar to the bit) and points
    // on a sphere with others inside it; the filter of points inside the
    // extreme points' hull must drop none of the boundary's
    const int dim = GetParam();
    const int m = dim == 3 ? 9 : 25;
    field X;
    std::vector<int> boundary;
    for (int i = 0; i < (dim == 3 ? m*m*m : m*m); ++i)
    {
        const int c[3] = {i % m, (i/m) % m, dim == 3 ? i/(m*m) : 0};
        bool onFace = false;
        for (int k = 0; k < dim; ++k)
        {
            onFace = onFace || c[k] == 0 || c[k] == m - 1;
        }
        if (onFace) boundary.push_back(i);
        // Sheared: x + 2y - z, y + z, z
        X.push_back(c[0] + 2*c[1] - c[2]);
        X.push_back(c[1] + c[2]);
        if (dim == 3) X.push_back(c[2]);
    }
    std::size_t nc = X.size()/dim;
    std::vector<int> all(nc);
    std::iota(all.begin(), all.end(), 0);
    EXPECT_EQ(hullPoints(dim, X.data(), all), boundary);
    EXPECT_EQ(hullPoints(dim, X.data(), nc, buildOptions()), boundary);

    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> u(0, 0.9);
    field S;
    std::vector<int> shell;
    for (int i = 0; i < 2000; ++i)
    {
        double v[3] = {normal(rng), normal(rng), dim == 3 ? normal(rng) : 0};
        const double r = std::sqrt(v[0]*v[0] + v[1]*v[1] + v[2]*v[2]);
        const double scale = i % 3 ? u(rng)/r : 1/r;
        if (i % 3 == 0) shell.push_back(i);
        for (int k = 0; k < dim; ++k) S.push_back(scale*v[k]);
    }
    all.resize(2000);
    std::iota(all.begin(), all.end(), 0);
    EXPECT_EQ(hullPoints(dim, S.data(), all), shell);
}


INSTANTIATE_TEST_SUITE_P
(
    dimensions,
    coreTest,
    ::testing::Values(2, 3),
    [](const ::testing::TestParamInfo<int>& info)
    {
        return std::to_string(info.param) + "D";
    }
);


// ************************************************************************* //
