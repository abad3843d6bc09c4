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

Application
    benchScaling

Description
    Scaling of the Delaunay graph core with the number of mesh points, and
    this machine's memory bandwidth (STREAM triad), in the same run.

    The case: a body in a far field, meshed as an O-grid, the way a body's
    mesh is graded: a circle (2D) or a sphere (3D) of radius 0.5 inside a
    far field of radius 20, nr layers growing geometrically outwards, ns
    points on each layer (Fibonacci points on the sphere). The control
    points are the body's and the far field's points, the graph's vertices;
    every point is mapped. The motion: the body turns 2 degrees and moves by
    a 25th of its radius, the far field stays.

    For each size: the time to build the graph, to locate every point (walk
    over spatially sorted points), to check the moved graph (exact
    orientation of the occupied elements) and to map one step (gather and
    weighted sum), best of a few repetitions. The map reads, per point,
    dim+1 vertex indices (int) and weights (double) and updates dim
    displacements (read and write): its bandwidth bound is those bytes over
    the triad's rate.

    The points' numbering: -numbering layers (the default) numbers them
    layer by layer, each layer's points along the Fibonacci lattice, whose
    consecutive points are far apart (about as far as a gmsh mesh's: on the
    Table 1 mesh consecutive points are 30 edge lengths apart at the
    median, 49 in a random order); -numbering spatial numbers them along a
    Morton curve, as a mesh numbered cell by cell in space would be. The
    map's gathers and the locate's writes follow the numbering.

    Prints a table per dimension and a CSV line per size ("csv,").

    -controlPoints N instead: the graph's upkeep at N control points (3D;
    half on the body, half on the far field, one layer of mesh points
    between), as every processor pays it today (the control points are
    gathered to all and each builds the whole graph): the build's time,
    a located point's, the graph's memory kept (resident size after the
    build less before) and at the build's peak (high-water mark less the
    size before). CSV line "csv,controlPoints,...".

    -shares N: the same N control points with the mesh points filling
    the space between (8 graded layers), the graph distributed over 1, 2,
    4 and 8 processors (delaunayGraph::share; the space cut into halves,
    quadrants and octants about the body's centre, as a hierarchical
    decomposition would): each processor in a process of its own, one at a
    time, its share's vertices, build time, memory at its peak and kept,
    beside the whole graph's; the hull's blocks (hullPoints) timed apart;
    the halo a step of the largest share takes where the far field is at
    rest (the control points of its elements and its own, those in its
    part of the space) and the hull's size. CSV lines "csv,shares,...".

Usage
    \verbatim
    benchScaling [-max N] [-min N] [-streamMB M] [-numbering layers|spatial]
    benchScaling -controlPoints N
    benchScaling -shares N
    \endverbatim
    Sizes from -min (1e4) in steps of about sqrt(10), and -max (2e6);
    triad arrays of -streamMB (256) MB each.

\*---------------------------------------------------------------------------*/

#include "delaunayGraph.H"
#include "stopwatch.H"

#include <algorithm>
#include <fstream>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

using namespace delaunayGraph;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{

//- STREAM triad a = b + s c, best of nRep: bytes moved per second (24 per
//  element, STREAM's count, no write-allocate)
double triadBandwidth(const std::size_t n, const int nRep)
{
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    const double s = 3.0;
    double best = 1e30;
    for (int rep = 0; rep < nRep; ++rep)
    {
        const stopwatch watch;
        double* __restrict__ pa = a.data();
        const double* __restrict__ pb = b.data();
        const double* __restrict__ pc = c.data();
        for (std::size_t i = 0; i < n; ++i)
        {
            pa[i] = pb[i] + s*pc[i];
        }
        best = std::min(best, watch.seconds());
    }
    // Keep the result alive
    if (a[n/2] != 7.0)
    {
        std::fprintf(stderr, "triad: wrong result\n");
        std::exit(1);
    }
    return 24.0*n/best;
}


//- Unit direction k of ns (Fibonacci lattice on the sphere, or the circle)
void direction(const int dim, const std::size_t k, const std::size_t ns,
    double* d)
{
    if (dim == 2)
    {
        const double t = 2*M_PI*(k + 0.5)/ns;
        d[0] = std::cos(t);
        d[1] = std::sin(t);
        return;
    }
    const double golden = M_PI*(3 - std::sqrt(5.0));
    const double z = 1 - 2*(k + 0.5)/ns;
    const double r = std::sqrt(1 - z*z);
    d[0] = r*std::cos(golden*k);
    d[1] = r*std::sin(golden*k);
    d[2] = z;
}


struct oGrid
{
    int dim;
    std::size_t ns, nr;
    std::vector<double> points;     // all, in the numbering chosen
    std::vector<std::size_t> body;  // the index of body point k in points
    std::vector<double> control;    // body and far field
    std::vector<double> moved;      // control points moved
};


//- Renumber the grid's points along a Morton curve on their bounding box
void numberSpatially(oGrid& grid)
{
    const int dim = grid.dim;
    const std::size_t n = grid.points.size()/dim;
    double lo[3], hi[3];
    for (int c = 0; c < dim; ++c)
    {
        lo[c] = 1e300;
        hi[c] = -1e300;
        for (std::size_t i = 0; i < n; ++i)
        {
            lo[c] = std::min(lo[c], grid.points[dim*i + c]);
            hi[c] = std::max(hi[c], grid.points[dim*i + c]);
        }
    }
    const int bits = 63/dim;
    std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        std::uint64_t code = 0;
        std::uint64_t u[3];
        for (int c = 0; c < dim; ++c)
        {
            u[c] = std::uint64_t
            (
                (grid.points[dim*i + c] - lo[c])/(hi[c] - lo[c])
               *double((std::uint64_t(1) << bits) - 1)
            );
        }
        for (int b = bits - 1; b >= 0; --b)
        {
            for (int c = 0; c < dim; ++c)
            {
                code = code << 1 | ((u[c] >> b) & 1);
            }
        }
        key[i] = {code, i};
    }
    std::sort(key.begin(), key.end());

    std::vector<double> points(grid.points.size());
    std::vector<std::size_t> newIndex(n);
    for (std::size_t j = 0; j < n; ++j)
    {
        const std::size_t i = key[j].second;
        newIndex[i] = j;
        std::copy_n(&grid.points[dim*i], dim, &points[dim*j]);
    }
    grid.points.swap(points);
    for (std::size_t& k : grid.body)
    {
        k = newIndex[k];
    }
}


//- An O-grid of about n points: nr layers of ns points, cells of aspect
//  ratio about one at the body growing geometrically to the far field
oGrid makeGrid(const int dim, const double n)
{
    const double r0 = 0.5, r1 = 20;
    // Layers: growth g with ns points per layer such that the first cell
    // is about as thick as wide: nr ~ log(r1/r0)/log(g), g = 1 + h/r0 with
    // h the spacing on the body, h ~ 2 pi r0/ns (2D) or sqrt(4 pi/ns) r0
    oGrid grid;
    grid.dim = dim;
    std::size_t ns = 8;
    for (;; ns = std::size_t(ns*1.05) + 1)
    {
        const double h =
            dim == 2 ? 2*M_PI*r0/ns : r0*std::sqrt(4*M_PI/ns);
        const std::size_t nr =
            std::size_t(std::log(r1/r0)/std::log(1 + h/r0)) + 1;
        if (double(ns*nr) >= n)
        {
            grid.ns = ns;
            grid.nr = nr;
            break;
        }
    }

    const double g = std::pow(r1/r0, 1.0/(grid.nr - 1));
    double d[3];
    for (std::size_t j = 0; j < grid.nr; ++j)
    {
        const double r = (j == grid.nr - 1) ? r1 : r0*std::pow(g, double(j));
        // Each layer turned a little against the last, as a graded mesh's
        // points are: not all on the rays through the body's points (the
        // graph's edges), which would make every point degenerate
        const double a = 0.61*j, b = 0.37*j, ca = std::cos(a), sa = std::sin(a),
            cb = std::cos(b), sb = std::sin(b);
        for (std::size_t k = 0; k < grid.ns; ++k)
        {
            direction(dim, k, grid.ns, d);
            const double x = d[0], y = ca*d[1] - sa*d[2]*(dim == 3);
            const double z = dim == 3 ? sa*d[1] + ca*d[2] : 0;
            d[0] = cb*x - sb*y;
            d[1] = sb*x + cb*y;
            d[2] = z;
            if (j == 0)
            {
                grid.body.push_back(grid.points.size()/dim);
            }
            for (int c = 0; c < dim; ++c)
            {
                grid.points.push_back(r*d[c]);
            }
            if (j == 0 || j == grid.nr - 1)
            {
                for (int c = 0; c < dim; ++c)
                {
                    grid.control.push_back(r*d[c]);
                }
            }
        }
    }

    // The body turns 2 degrees about z and moves by 0.02 along x
    const double a = 2*M_PI/180, ca = std::cos(a), sa = std::sin(a);
    grid.moved = grid.control;
    for (std::size_t k = 0; k < grid.ns; ++k)
    {
        double* p = &grid.moved[dim*k];
        const double x = p[0], y = p[1];
        p[0] = ca*x - sa*y + 0.02;
        p[1] = sa*x + ca*y;
    }
    return grid;
}


struct timings
{
    double build = 1e30, locate = 1e30, check = 1e30, map = 1e30;
    std::size_t nElements = 0, nInverted = 0, nOutside = 0;
    double maxError = 0;
};


timings run(const oGrid& grid, const int nRep)
{
    const int dim = grid.dim;
    const std::size_t n = grid.points.size()/dim;
    const std::size_t nc = grid.control.size()/dim;

    timings t;
    std::vector<double> disp(dim*n);
    for (int rep = 0; rep < nRep; ++rep)
    {
        stopwatch watch;
        const graph g(dim, grid.control.data(), nc);
        t.build = std::min(t.build, watch.seconds());

        pointWeights w;
        watch.restart();
        g.locate(grid.points.data(), n, w);
        t.locate = std::min(t.locate, watch.seconds());

        watch.restart();
        t.nInverted = g.nInverted(grid.moved.data(), &w);
        t.check = std::min(t.check, watch.seconds());

        // The map of one step, hot (as every step after the first)
        for (int k = 0; k < 3; ++k)
        {
            std::fill(disp.begin(), disp.end(), 0.0);
            watch.restart();
            mapIncrement(g, w, grid.moved.data(), disp.data());
            t.map = std::min(t.map, watch.seconds());
        }

        t.nElements = g.nElements();
        t.nOutside = w.nOutside;
    }

    // Sanity: the body's points (mapped) follow the body exactly
    for (std::size_t k = 0; k < grid.ns; ++k)
    {
        for (int c = 0; c < dim; ++c)
        {
            const double expected = grid.moved[dim*k + c] - grid.control[dim*k + c];
            t.maxError = std::max
            (
                t.maxError,
                std::abs(disp[dim*grid.body[k] + c] - expected)
            );
        }
    }
    return t;
}

//- VmRSS or VmHWM of this process (MB), from /proc/self/status
double statusMB(const char* key)
{
    std::ifstream is("/proc/self/status");
    std::string line;
    const std::size_t n = std::strlen(key);
    while (std::getline(is, line))
    {
        if (!line.compare(0, n, key))
        {
            return std::atof(line.c_str() + n + 1)/1024;
        }
    }
    return -1;
}


//- Control points: ns on a sphere of radius 0.5, ns on one of radius 20
std::vector<double> twoSpheres(const std::size_t ns)
{
    std::vector<double> control;
    double d[3];
    for (const double r : {0.5, 20.0})
    {
        for (std::size_t k = 0; k < ns; ++k)
        {
            direction(3, k, ns, d);
            for (int c = 0; c < 3; ++c) control.push_back(r*d[c]);
        }
    }
    return control;
}


//- The graph's upkeep at nc control points (3D): build, locate, memory
int controlPointsRun(const double nc)
{
    const int dim = 3;
    const std::size_t ns = std::size_t(nc/2);
    const std::vector<double> control(twoSpheres(ns));
    std::vector<double> points;
    double d[3];
    // One layer of mesh points between, turned against the body's
    for (std::size_t k = 0; k < ns; ++k)
    {
        direction(dim, k, ns, d);
        const double r = 2.0, a = 0.61, ca = std::cos(a), sa = std::sin(a);
        points.push_back(r*(ca*d[0] - sa*d[1]));
        points.push_back(r*(sa*d[0] + ca*d[1]));
        points.push_back(r*d[2]);
    }
    const std::size_t n = points.size()/dim;

    const double before = statusMB("VmRSS:");
    stopwatch watch;
    graph g(dim, control.data(), 2*ns);
    const double build = watch.seconds();
    const double peak = statusMB("VmHWM:") - before;
    const double kept = statusMB("VmRSS:") - before;

    pointWeights w;
    watch.restart();
    g.locate(points.data(), n, w);
    const double locate = watch.seconds();
    // As the solver keeps it: the flat arrays, the triangulation released
    // (and handed back to the system, so that the resident size shows it)
    g.releaseTriangulation();
    malloc_trim(0);
    const double keptFlat = statusMB("VmRSS:") - before
        - double(w.vertices.size()*sizeof(int)
          + w.weights.size()*sizeof(double) + w.elements.size()*sizeof(int)
          + w.occupied.size())/(1024*1024);

    std::printf(
        "control points | elements | build (s) | build (us a point) | "
        "locate (us a point) | with the triangulation (MB) | kept: flat "
        "arrays (MB) | build's peak (MB) | kept (B a control point)\n"
        "---|---|---|---|---|---|---|---|---\n"
        "%zu | %zu | %.3f | %.2f | %.2f | %.0f | %.0f | %.0f | %.0f\n",
        2*ns, g.nElements(), build, build/(2*ns)*1e6, locate/n*1e6,
        kept, keptFlat, peak, keptFlat*1024*1024/(2*ns));
    std::printf("csv,controlPoints,%zu,%zu,%.6g,%.6g,%.6g,%.6g,%.6g\n",
        2*ns, g.nElements(), build, locate/n, kept, keptFlat, peak);
    return 0;
}

//- The graph of nc control points distributed over 1, 2, 4 and 8
//  processors: each share built in a child process, one at a time
int sharesRun(const double nc)
{
    const int dim = 3;
    const std::size_t ns = std::size_t(nc/2);
    const std::vector<double> control(twoSpheres(ns));
    std::vector<double> points;
    double d[3];
    // 8 layers of mesh points graded between, each of ns/8 points
    const int nLayers = 8;
    const std::size_t perLayer = std::max<std::size_t>(ns/nLayers, 1);
    for (int l = 0; l < nLayers; ++l)
    {
        const double r = 0.5*std::pow(40.0, (l + 0.5)/nLayers);
        for (std::size_t k = 0; k < perLayer; ++k)
        {
            direction(dim, k, perLayer, d);
            for (int c = 0; c < dim; ++c) points.push_back(r*d[c]);
        }
    }
    const std::size_t nControl = 2*ns, n = points.size()/dim;

    std::printf(
        "processors | mesh points (largest) | share vertices (largest) | "
        "of its share nc/P | build (s, largest) | hull's block and union "
        "(s) | peak (MB, largest) | kept (MB, largest) | elements tested | "
        "growths | halo (largest) | hull\n"
        "---|---|---|---|---|---|---|---|---|---|---|---\n");
    std::fflush(stdout);

    for (const int nRanks : {1, 2, 4, 8})
    {
        // Processor of a point: halves in x, quadrants in x and y,
        // octants
        auto rankOf = [nRanks](const double* x)
        {
            int r = 0;
            for (int k = 0, bit = 1; bit < nRanks; ++k, bit <<= 1)
            {
                r += (x[k] >= 0)*bit;
            }
            return r;
        };

        // The hull as the processors make it: each its block's, the
        // union's on every one (timed: the largest block and the union)
        buildOptions options;
        options.nRanks = nRanks;
        std::vector<int> gathered;
        double hullTime = 0;
        for (int r = 0; r < nRanks; ++r)
        {
            std::vector<int> block;
            for (std::size_t i = r*nControl/nRanks;
                 i < (r + 1)*nControl/nRanks; ++i)
            {
                block.push_back(int(i));
            }
            const stopwatch watch;
            const std::vector<int> h(hullPoints(dim, control.data(), block));
            hullTime = std::max(hullTime, watch.seconds());
            gathered.insert(gathered.end(), h.begin(), h.end());
        }
        stopwatch watchUnion;
        const std::vector<int> hull
        (
            hullPoints(dim, control.data(), gathered)
        );
        hullTime += watchUnion.seconds();

        struct result
        {
            double build, peak, kept;
            std::size_t nPoints, nVertices, nCertified;
            int nGrowths;
            std::size_t nHalo;
        };
        result largest = {0, 0, 0, 0, 0, 0, 0, 0};
        for (int r = 0; r < nRanks; ++r)
        {
            int fd[2];
            if (pipe(fd)) return 1;
            std::fflush(stdout);
            const pid_t pid = fork();
            if (pid == 0)
            {
                close(fd[0]);
                std::vector<double> mine;
                for (std::size_t i = 0; i < n; ++i)
                {
                    if (rankOf(&points[dim*i]) == r)
                    {
                        mine.insert
                        (
                            mine.end(), &points[dim*i], &points[dim*i] + dim
                        );
                    }
                }
                result res;
                // The high-water mark from here (a child starts with its
                // parent's): 5 to clear_refs resets it to the resident size
                malloc_trim(0);
                std::ofstream("/proc/self/clear_refs") << "5";
                const double before = statusMB("VmRSS:");
                share sh;
                sh.points = mine.data();
                sh.nPoints = mine.size()/dim;
                sh.hull = &hull;
                const stopwatch watch;
                graph g(dim, control.data(), nControl, nullptr, sh);
                res.build = watch.seconds();
                res.peak = statusMB("VmHWM:") - before;
                g.releaseTriangulation();
                malloc_trim(0);
                res.kept = statusMB("VmRSS:") - before;
                res.nPoints = sh.nPoints;
                res.nVertices = g.nVertices();
                res.nCertified = sh.nCertified;
                res.nGrowths = sh.nGrowths;
                // The halo a step of this share takes (the far field at
                // rest, as the virtual corners' fit then needs none of
                // the hull's values): its vertices' values and its own
                // control points' (those in its part of the space)
                std::vector<char> taken(nControl, 0);
                for (const int v : g.elements())
                {
                    const int k = g.controlOf(v);
                    if (k >= 0) taken[k] = 1;
                }
                for (std::size_t k = 0; k < nControl; ++k)
                {
                    if (rankOf(&control[dim*k]) == r) taken[k] = 1;
                }
                res.nHalo =
                    std::size_t(std::count(taken.begin(), taken.end(), 1));
                if (write(fd[1], &res, sizeof res) != sizeof res) _exit(1);
                _exit(0);
            }
            close(fd[1]);
            result res;
            const bool got = read(fd[0], &res, sizeof res) == sizeof res;
            close(fd[0]);
            int status = 0;
            waitpid(pid, &status, 0);
            if (!got || status)
            {
                std::fprintf(stderr, "benchScaling: share %d of %d failed\n",
                    r, nRanks);
                return 1;
            }
            largest.nVertices = std::max(largest.nVertices, res.nVertices);
            largest.nPoints = std::max(largest.nPoints, res.nPoints);
            largest.build = std::max(largest.build, res.build);
            largest.peak = std::max(largest.peak, res.peak);
            largest.kept = std::max(largest.kept, res.kept);
            largest.nCertified = std::max(largest.nCertified, res.nCertified);
            largest.nGrowths = std::max(largest.nGrowths, res.nGrowths);
            largest.nHalo = std::max(largest.nHalo, res.nHalo);
        }
        std::printf("%d | %zu | %zu | %.2f | %.2f | %.2f | %.0f | %.0f | %zu "
            "| %d | %zu | %zu\n", nRanks, largest.nPoints, largest.nVertices,
            largest.nVertices/(double(nControl)/nRanks), largest.build,
            hullTime, largest.peak, largest.kept, largest.nCertified,
            largest.nGrowths, largest.nHalo, hull.size());
        std::printf
        (
            "csv,shares,%zu,%d,%zu,%zu,%.6g,%.6g,%.6g,%.6g,%zu,%d,%zu,%zu\n",
            nControl, nRanks, largest.nPoints, largest.nVertices,
            largest.build, hullTime, largest.peak, largest.kept,
            largest.nCertified, largest.nGrowths, largest.nHalo, hull.size()
        );
        std::fflush(stdout);
    }
    return 0;
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    double nMin = 1e4, nMax = 2e6, streamMB = 256;
    bool spatial = false;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        if (!std::strcmp(argv[i], "-min")) nMin = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "-max")) nMax = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "-controlPoints"))
        {
            return controlPointsRun(std::atof(argv[i + 1]));
        }
        else if (!std::strcmp(argv[i], "-shares"))
        {
            return sharesRun(std::atof(argv[i + 1]));
        }
        else if (!std::strcmp(argv[i], "-streamMB"))
            streamMB = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "-numbering"))
        {
            spatial = !std::strcmp(argv[i + 1], "spatial");
            if (!spatial && std::strcmp(argv[i + 1], "layers"))
            {
                std::fprintf(stderr, "benchScaling: -numbering %s: "
                    "layers or spatial\n", argv[i + 1]);
                return 1;
            }
        }
        else
        {
            std::fprintf(stderr, "benchScaling: unknown option %s\n", argv[i]);
            return 1;
        }
    }

    const double bw =
        triadBandwidth(std::size_t(streamMB*1024*1024/8), 10);
    std::printf("STREAM triad (one core): %.2f GB/s\n", bw/1e9);
    std::printf("points numbered %s\n\n",
        spatial ? "spatially (a Morton curve)" : "layer by layer");
    std::printf("csv,triad,%.6g\n", bw);

    int status = 0;
    for (const int dim : {2, 3})
    {
        std::printf(
            "%dD | points | control points | elements | build (s) | "
            "locate (s) | locate (s/Mpt) | check (s) | map (s) | "
            "map bound (s) | map/bound\n", dim);
        std::printf("---|---|---|---|---|---|---|---|---|---|---\n");
        // Steps of sqrt(10) from nMin, and nMax itself
        std::vector<double> sizes;
        for (double n = nMin; n < nMax*0.99; n *= std::sqrt(10.0))
        {
            sizes.push_back(n);
        }
        sizes.push_back(nMax);
        for (const double n : sizes)
        {
            oGrid grid(makeGrid(dim, n));
            if (spatial)
            {
                numberSpatially(grid);
            }
            const std::size_t np = grid.points.size()/dim;
            const std::size_t nc = grid.control.size()/dim;
            const int nRep = np < 300000 ? 3 : 1;
            const timings t(run(grid, nRep));

            // indices, weights; displacement read and written
            const double bytes = np*((dim + 1)*(4.0 + 8.0) + 2*dim*8.0);
            const double bound = bytes/bw;

            std::printf(
                "%dD | %zu | %zu | %zu | %.4f | %.4f | %.3f | %.5f | %.5f | "
                "%.5f | %.2f\n",
                dim, np, nc, t.nElements, t.build, t.locate, t.locate/np*1e6,
                t.check, t.map, bound, t.map/bound);
            std::printf("csv,%d,%zu,%zu,%zu,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                dim, np, nc, t.nElements, t.build, t.locate, t.check, t.map,
                bound);
            std::fflush(stdout);

            if (t.nInverted || t.maxError > 1e-12)
            {
                std::fprintf(stderr,
                    "benchScaling: %dD %zu points: %zu inverted elements, "
                    "body error %g\n", dim, np, t.nInverted, t.maxError);
                status = 1;
            }
        }
        std::printf("\n");
    }
    return status;
}


// ************************************************************************* //
