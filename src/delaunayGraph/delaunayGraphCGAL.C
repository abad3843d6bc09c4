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
    CGAL side of delaunayGraph::graph: Delaunay_triangulation_2 and
    Delaunay_triangulation_3 with the control-point index as vertex info and
    the element index as cell info; walk location with a hint over spatially
    sorted queries; exact orientation checks. No location hierarchy
    (Fast_location): a hinted locate bypasses it, and it adds to every
    build.

    The only translation unit that includes CGAL. No OpenFOAM headers here.

\*---------------------------------------------------------------------------*/

#include "delaunayGraph.H"
#include "hullFit.H"
#include "mortonOrder.H"
#include "nearWall.H"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

namespace delaunayGraph
{

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;

//- Exact rational constructions (GMP), for a circumcentre that the
//  inexact one does not give to round-off (an element nearly flat)
typedef CGAL::Simple_cartesian<CGAL::Gmpq> ExactKernel;

//- What a graph's triangulation keeps per element: its index, and (a
//  share's) the vertices, sorted, it had when its circumsphere was tested
//  (a 2D insertion flips edges, which keeps a face and changes its
//  vertices)
struct cellInfo
{
    int index = -1;
    int tested[4] = {-1, -1, -1, -1};
};


/*---------------------------------------------------------------------------*\
                         Class graph::impl Declaration
\*---------------------------------------------------------------------------*/

class graph::impl
{
public:

    //- Number of control points given
    std::size_t nControl_ = 0;

    //- Elements, (dim + 1) point indices each (virtual corners after the
    //  control points)
    std::vector<int> elements_;

    //- Elements flat to round-off at build: their sign at a target counts
    //  only when they are significantly inverted
    std::vector<char> flat_;

    //- Elements thinner than thinTolerance: slivers, which points leave
    std::vector<char> thin_;

    //- Whether the triangulation was built nudged towards a target
    bool nudged_ = false;

    //- Positions at build: control points, then virtual corners
    std::vector<double> points_;

    //- Control points on the hull of the control points
    std::vector<int> hull_;

    //- Graph neighbours, CSR (made on first use)
    mutable std::vector<int> neighbourStart_;
    mutable std::vector<int> neighbours_;

    //- A patch: the graph patched, the other graph, the control points
    //  the other's are (empty: the same), and the number of the former's
    //  points and elements (the first of the other's)
    const graph* base_ = nullptr;
    std::unique_ptr<graph> other_;
    std::vector<int> otherControls_;
    std::size_t nBasePoints_ = 0;
    std::size_t nBaseElements_ = 0;

    //- Make the graph neighbours from the elements: each element's other
    //  vertices in flat rows (counted, then filled), each row's repeats
    //  dropped (a vector a point, sorted with its repeats, took 0.25 s on
    //  the Table 1 graph; this about 0.08)
    void makeNeighbours(int dim) const
    {
        const int nv = dim + 1;
        const std::size_t nPoints = points_.size()/dim;
        std::vector<int> start(nPoints + 1, 0);
        for (const int v : elements_)
        {
            start[v + 1] += nv - 1;
        }
        for (std::size_t i = 0; i < nPoints; ++i)
        {
            start[i + 1] += start[i];
        }
        std::vector<int> all(start[nPoints]);
        std::vector<int> fill(start.begin(), start.end() - 1);
        for (std::size_t e = 0; e < elements_.size(); e += nv)
        {
            for (int a = 0; a < nv; ++a)
            {
                int& at = fill[elements_[e + a]];
                for (int b = 0; b < nv; ++b)
                {
                    if (a != b) all[at++] = elements_[e + b];
                }
            }
        }
        // Each row's repeats dropped by a stamp per point, then sorted
        std::vector<int> stamp(nPoints, -1);
        neighbourStart_.assign(1, 0);
        neighbourStart_.reserve(nPoints + 1);
        neighbours_.clear();
        neighbours_.reserve(all.size()/3);
        for (std::size_t i = 0; i < nPoints; ++i)
        {
            for (int k = start[i]; k < start[i + 1]; ++k)
            {
                if (stamp[all[k]] != int(i))
                {
                    stamp[all[k]] = int(i);
                    neighbours_.push_back(all[k]);
                }
            }
            // Sorted: the same rows whatever the elements' order (a share's
            // are the whole graph's, and so are its gradient fits' sums)
            std::sort
            (
                neighbours_.begin() + neighbourStart_.back(),
                neighbours_.end()
            );
            neighbourStart_.push_back(int(neighbours_.size()));
        }
    }

    virtual ~impl() = default;

    virtual int dim() const = 0;

    virtual std::size_t nVertices() const = 0;

    virtual void locate(const double*, std::size_t, pointWeights&) const = 0;

    virtual void release() = 0;
};


namespace
{

// The flatness of an element is its measure over its longest edge^dim
// (signedFlatness): a triangle of height h over its longest edge L has
// h/(2L), a tetrahedron of thickness h over a base of diameter L (a
// sliver) about h/(6L) to h/(12L). A flatness tolerance t thus means a
// thickness of 2t L in 2D and 6t to 12t L in 3D: the same shape within a
// factor of a few, which the tolerances below leave decades to spare.

//- Elements flatter than this are flat to round-off (a thickness of about
//  1e-10 of their size, where double coordinates carry 1e-16): four
//  coplanar, cocircular points of a structured face whose sign is noise.
//  At a target they count as inverted only below minus this.
constexpr double flatTolerance = 1e-10;

//- Elements thinner than this (slivers: a thickness of about 1e-5 of
//  their size) invert under the slightest motion: a point located in one
//  goes to a neighbour (leaveSliver)
constexpr double thinTolerance = 1e-5;

//- How far (barycentric) outside a sliver's neighbour a point of the
//  sliver may be to go to that neighbour
constexpr double sliverReach = 1e-3;

//- A graph nudged towards a target is triangulated at X + nudge (Y - X)
constexpr double nudge = 1e-6;

//- Virtual corners: the bounding box grown by this fraction of its size
constexpr double virtualMargin = 0.5;

//- A point is strictly inside its element (holds it) when every weight is
//  above this: one on a face, an edge or a vertex to round-off is not
constexpr double insideTolerance = 1e-12;

//- A point counts as mapped with virtual corners when its weights on them
//  add up to more than this: one on a hull face of a mesh written with 8
//  digits (weights of 1e-10) does not
constexpr double outsideTolerance = 1e-6;


std::string degenerateMessage
(
    int dim,
    std::size_t nPoints,
    std::size_t nDistinct,
    int spanned
)
{
    std::ostringstream os;
    os  << "the " << nPoints << " control points (" << nDistinct
        << " distinct) span " << spanned << " dimension(s), but a "
        << dim << "D Delaunay graph needs at least " << dim + 1
        << " points that are not all "
        << (dim == 2 ? "collinear" : "coplanar")
        << ". Select more control patches, or check the patch names.";
    return os.str();
}


//- Signed area (2D, times 2) or volume (3D, times 6) of a simplex relative
//  to point p: the vertices a, b(, c) with p as the first vertex
inline double measure(const double* p, const double* a, const double* b)
{
    return (a[0] - p[0])*(b[1] - p[1]) - (a[1] - p[1])*(b[0] - p[0]);
}

inline double measure
(
    const double* p,
    const double* a,
    const double* b,
    const double* c
)
{
    const double ax = a[0] - p[0], ay = a[1] - p[1], az = a[2] - p[2];
    const double bx = b[0] - p[0], by = b[1] - p[1], bz = b[2] - p[2];
    const double cx = c[0] - p[0], cy = c[1] - p[1], cz = c[2] - p[2];
    return
        ax*(by*cz - bz*cy)
      + ay*(bz*cx - bx*cz)
      + az*(bx*cy - by*cx);
}


//- Barycentric weights of p in the simplex v (positively oriented)
inline void weights2(const double* p, const double* const v[3], double* e)
{
    const double s0 = measure(p, v[1], v[2]);
    const double s1 = measure(p, v[2], v[0]);
    const double s2 = measure(p, v[0], v[1]);
    const double s = s0 + s1 + s2;
    e[0] = s0/s;
    e[1] = s1/s;
    e[2] = s2/s;
}

inline void weights3(const double* p, const double* const v[4], double* e)
{
    // Volumes with p in place of each vertex in turn
    const double s0 = measure(p, v[1], v[2], v[3]);
    const double s1 = -measure(p, v[0], v[2], v[3]);
    const double s2 = measure(p, v[0], v[1], v[3]);
    const double s3 = -measure(p, v[0], v[1], v[2]);
    const double s = s0 + s1 + s2 + s3;
    e[0] = s0/s;
    e[1] = s1/s;
    e[2] = s2/s;
    e[3] = s3/s;
}


//- Relative signed measure of a simplex: measure/(longest edge)^dim
template<int Dim>
double signedFlatness(const double* const v[Dim + 1])
{
    double l2 = 0;
    for (int i = 0; i <= Dim; ++i)
    {
        for (int j = i + 1; j <= Dim; ++j)
        {
            double d = 0;
            for (int k = 0; k < Dim; ++k)
            {
                d += (v[i][k] - v[j][k])*(v[i][k] - v[j][k]);
            }
            l2 = std::max(l2, d);
        }
    }
    const double m =
        Dim == 2
      ? measure(v[0], v[1], v[2])
      : measure(v[0], v[1], v[2], v[Dim == 3 ? 3 : 2]);
    return m/std::pow(l2, 0.5*Dim);
}


/*---------------------------------------------------------------------------*\
                         Struct cgal2/cgal3 Declaration
\*---------------------------------------------------------------------------*/

//- What differs between CGAL's 2D and 3D triangulations
struct cgal2
{
    typedef CGAL::Triangulation_vertex_base_with_info_2<int, Kernel> Vb;
    typedef CGAL::Triangulation_face_base_with_info_2<cellInfo, Kernel> Fb;
    typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
    typedef CGAL::Delaunay_triangulation_2<Kernel, Tds> Triangulation;
    typedef Kernel::Point_2 Point;
    typedef Triangulation::Face_handle Cell;

    static Point point(const double* x)
    {
        return Point(x[0], x[1]);
    }

    static auto cells(const Triangulation& dt)
    {
        return dt.finite_face_handles();
    }

    static Cell locate(const Triangulation& dt, const Point& p, Cell hint)
    {
        Triangulation::Locate_type lt;
        int li;
        return dt.locate(p, lt, li, hint);
    }

    static Cell incident(const Triangulation::Vertex_handle& v)
    {
        return v->face();
    }

    static void hull(const Triangulation& dt, std::vector<int>& h)
    {
        auto vc = dt.incident_vertices(dt.infinite_vertex()), done(vc);
        do
        {
            h.push_back(vc->info());
        } while (++vc != done);
    }

    static bool positive(const double* const v[3])
    {
        return sign(v) == CGAL::POSITIVE;
    }

    //- The orientation of a triangle (exact)
    static CGAL::Orientation sign(const double* const v[3])
    {
        return CGAL::orientation(point(v[0]), point(v[1]), point(v[2]));
    }

    //- Whether p is inside the circumcircle of f (exact, with CGAL's
    //  symbolic perturbation: never on it)
    static bool inSphere(const Triangulation& dt, Cell f, const Point& p)
    {
        return
            dt.side_of_oriented_circle(f, p, true) == CGAL::ON_POSITIVE_SIDE;
    }

    static Point circumcentre(const Cell& f)
    {
        return CGAL::circumcenter
        (
            f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()
        );
    }

    static Point exactCircumcentre(const Cell& f)
    {
        typedef ExactKernel::Point_2 P;
        auto e = [&f](int j)
        {
            return P(f->vertex(j)->point().x(), f->vertex(j)->point().y());
        };
        const P c(CGAL::circumcenter(e(0), e(1), e(2)));
        return Point(CGAL::to_double(c.x()), CGAL::to_double(c.y()));
    }

    //- The finite elements around vertex v
    template<class Visit>
    static void aroundVertex
    (
        const Triangulation& dt,
        const Triangulation::Vertex_handle& v,
        const Visit& visit
    )
    {
        auto fc = dt.incident_faces(v), done(fc);
        if (fc == nullptr) return;
        do
        {
            if (!dt.is_infinite(fc)) visit(Cell(fc));
        } while (++fc != done);
    }

    static void weights(const double* p, const double* const v[3], double* e)
    {
        weights2(p, v, e);
    }
};


struct cgal3
{
    typedef CGAL::Triangulation_vertex_base_with_info_3<int, Kernel> Vb;
    typedef CGAL::Delaunay_triangulation_cell_base_3<Kernel> Dcb;
    typedef CGAL::Triangulation_cell_base_with_info_3<cellInfo, Kernel, Dcb>
        Cb;
    typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
    typedef CGAL::Delaunay_triangulation_3<Kernel, Tds> Triangulation;
    typedef Kernel::Point_3 Point;
    typedef Triangulation::Cell_handle Cell;

    static Point point(const double* x)
    {
        return Point(x[0], x[1], x[2]);
    }

    static auto cells(const Triangulation& dt)
    {
        return dt.finite_cell_handles();
    }

    static Cell locate(const Triangulation& dt, const Point& p, Cell hint)
    {
        Triangulation::Locate_type lt;
        int li, lj;
        return dt.locate(p, lt, li, lj, hint);
    }

    static Cell incident(const Triangulation::Vertex_handle& v)
    {
        return v->cell();
    }

    static void hull(const Triangulation& dt, std::vector<int>& h)
    {
        std::vector<Triangulation::Vertex_handle> vs;
        dt.adjacent_vertices(dt.infinite_vertex(), std::back_inserter(vs));
        for (const auto& v : vs)
        {
            h.push_back(v->info());
        }
    }

    static bool positive(const double* const v[4])
    {
        return sign(v) == CGAL::POSITIVE;
    }

    //- The orientation of a tetrahedron (exact)
    static CGAL::Orientation sign(const double* const v[4])
    {
        return CGAL::orientation
        (
            point(v[0]), point(v[1]), point(v[2]), point(v[3])
        );
    }

    static bool inSphere(const Triangulation& dt, Cell c, const Point& p)
    {
        return dt.side_of_sphere(c, p, true) == CGAL::ON_BOUNDED_SIDE;
    }

    static Point circumcentre(const Cell& c)
    {
        return CGAL::circumcenter
        (
            c->vertex(0)->point(), c->vertex(1)->point(),
            c->vertex(2)->point(), c->vertex(3)->point()
        );
    }

    static Point exactCircumcentre(const Cell& c)
    {
        typedef ExactKernel::Point_3 P;
        auto e = [&c](int j)
        {
            const Point& p = c->vertex(j)->point();
            return P(p.x(), p.y(), p.z());
        };
        const P cc(CGAL::circumcenter(e(0), e(1), e(2), e(3)));
        return Point
        (
            CGAL::to_double(cc.x()), CGAL::to_double(cc.y()),
            CGAL::to_double(cc.z())
        );
    }

    template<class Visit>
    static void aroundVertex
    (
        const Triangulation& dt,
        const Triangulation::Vertex_handle& v,
        const Visit& visit
    )
    {
        std::vector<Cell> cells;
        dt.finite_incident_cells(v, std::back_inserter(cells));
        for (const Cell& c : cells) visit(c);
    }

    static void weights(const double* p, const double* const v[4], double* e)
    {
        weights3(p, v, e);
    }
};


//- How many points ahead the locate fetches a point's query and results
constexpr std::size_t prefetchDistance = 16;


/*---------------------------------------------------------------------------*\
                          Class graphDim Declaration
\*---------------------------------------------------------------------------*/

template<int Dim, class Cgal>
class graphDim
:
    public graph::impl
{
    typedef typename Cgal::Triangulation Triangulation;
    typedef typename Cgal::Point Point;
    typedef typename Cgal::Cell Cell;

    static constexpr int nv = Dim + 1;

    typedef typename Triangulation::Vertex_handle Vertex;

    Triangulation dt_;

    //- Graph vertices from control points, and whether dt_ was freed
    std::size_t nVertices_ = 0;
    bool released_ = false;

    //- The vertex of each control point, and a hash table of their
    //  coordinates (open addressing, -1 empty): a query at a control point
    //  (every boundary point of the mesh) takes an element of its vertex
    //  instead of a walk
    std::vector<Vertex> vertices_;
    std::vector<int> table_;
    std::size_t tableMask_ = 0;

    const double* x(int i) const
    {
        return &points_[Dim*i];
    }

    static std::size_t hashPoint(const double* q)
    {
        std::uint64_t h = 0;
        for (int k = 0; k < Dim; ++k)
        {
            // -0 and +0 alike
            const double c = q[k] + 0.0;
            std::uint64_t b;
            std::memcpy(&b, &c, sizeof b);
            h = (h ^ b)*0x9E3779B97F4A7C15ull;
            h ^= h >> 29;
        }
        return std::size_t(h);
    }

    //- The control point at exactly q, or -1
    int controlAt(const double* q) const
    {
        std::size_t s = hashPoint(q) & tableMask_;
        for (;; s = (s + 1) & tableMask_)
        {
            const int i = table_[s];
            if (i < 0 || std::equal(x(i), x(i) + Dim, q))
            {
                return i;
            }
        }
    }

    //- The triangulation's coordinates of control point i: x(i), or
    //  nudged a hair towards the target, so that where the Delaunay graph
    //  is ambiguous (cocircular points of structured or ruled surfaces) it
    //  is the one that the motion keeps valid
    void triangulationPoint(int i, const double* target, double* xn) const
    {
        for (int k = 0; k < Dim; ++k)
        {
            xn[k] =
                target
              ? x(i)[k] + nudge*(target[Dim*i + k] - x(i)[k])
              : x(i)[k];
        }
    }

    //- Virtual corners of the control points' bounding box grown: every
    //  control point is then inside the graph, so points on flat
    //  boundaries get elements on both sides (no hull slivers), and the
    //  mesh points that round-off puts just outside are inside. Appended
    //  to points_ and inserted
    void insertCorners()
    {
        const std::size_t n = nControl_;
        double lo[Dim], hi[Dim], size = 0;
        for (int k = 0; k < Dim; ++k)
        {
            lo[k] = std::numeric_limits<double>::max();
            hi[k] = -lo[k];
            for (std::size_t i = 0; i < n; ++i)
            {
                lo[k] = std::min(lo[k], x(i)[k]);
                hi[k] = std::max(hi[k], x(i)[k]);
            }
            size = std::max(size, hi[k] - lo[k]);
        }
        std::vector<std::pair<Point, int>> input;
        for (int c = 0; c < (1 << Dim); ++c)
        {
            for (int k = 0; k < Dim; ++k)
            {
                points_.push_back
                (
                    ((c >> k) & 1)
                  ? hi[k] + virtualMargin*size
                  : lo[k] - virtualMargin*size
                );
            }
            input.emplace_back(Cgal::point(x(n + c)), int(n + c));
        }
        dt_.insert(input.begin(), input.end());
    }

    //- The flat arrays of the triangulation's elements (each element's
    //  index its cell's info), and the vertices of the control points
    //  with the hash table of their coordinates
    void indexTriangulation()
    {
        const std::size_t n = nControl_;
        elements_.clear();
        flat_.clear();
        thin_.clear();
        for (auto c : Cgal::cells(dt_))
        {
            const double* v[nv];
            for (int j = 0; j < nv; ++j)
            {
                elements_.push_back(c->vertex(j)->info());
                v[j] = x(c->vertex(j)->info());
            }
            const double f = std::abs(signedFlatness<Dim>(v));
            c->info().index = int(flat_.size());
            thin_.push_back(f < thinTolerance);
            flat_.push_back(f < flatTolerance);
        }

        nVertices_ = dt_.number_of_vertices() - (1 << Dim);
        vertices_.assign(n, Vertex());
        std::size_t tableSize = 1;
        while (tableSize < 2*nVertices_)
        {
            tableSize <<= 1;
        }
        table_.assign(tableSize, -1);
        tableMask_ = tableSize - 1;
        for (const Vertex v : dt_.finite_vertex_handles())
        {
            const int i = v->info();
            if (i < int(n))
            {
                vertices_[i] = v;
                std::size_t s = hashPoint(x(i)) & tableMask_;
                while (table_[s] >= 0)
                {
                    s = (s + 1) & tableMask_;
                }
                table_[s] = i;
            }
        }
    }

public:

    graphDim
    (
        const double* p,
        std::size_t n,
        const double* target,
        const std::vector<int>* hull
    )
    {
        nControl_ = n;
        points_.assign(p, p + Dim*n);
        nudged_ = (target != nullptr);

        std::vector<std::pair<Point, int>> input;
        input.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            double xn[Dim];
            triangulationPoint(int(i), target, xn);
            input.emplace_back(Cgal::point(xn), int(i));
        }

        // Range insertion: spatially sorts, then inserts with hints
        dt_.insert(input.begin(), input.end());

        if (dt_.dimension() < Dim)
        {
            throw error
            (
                degenerateMessage(Dim, n, dt_.number_of_vertices(),
                std::max(dt_.dimension(), 0))
            );
        }

        if (hull)
        {
            hull_ = *hull;
        }
        else
        {
            Cgal::hull(dt_, hull_);
            std::sort(hull_.begin(), hull_.end());
        }

        insertCorners();
        indexTriangulation();
    }

    //- A processor's share: the control points in the bounding box of its
    //  points, and every control point inside the circumsphere of an
    //  element that holds one of them (of the elements around their
    //  vertices too, with stars), until there is none: those elements are
    //  then the whole graph's (the Delaunay graph with CGAL's symbolic
    //  perturbation is unique, and the test is exact). Only the elements
    //  created since the last test are tested again: one that survives an
    //  insertion had the point outside its circumsphere.
    graphDim
    (
        const double* p,
        std::size_t n,
        const double* target,
        share& sh
    )
    {
        nControl_ = n;
        points_.assign(p, p + Dim*n);
        nudged_ = (target != nullptr);

        std::vector<double> xt(Dim*n);
        for (std::size_t i = 0; i < n; ++i)
        {
            triangulationPoint(int(i), target, &xt[Dim*i]);
        }
        if (sh.hull)
        {
            hull_ = *sh.hull;
        }
        else
        {
            std::vector<int> all(n);
            std::iota(all.begin(), all.end(), 0);
            hull_ = hullPoints(Dim, xt.data(), all);
        }

        // The control points in the box of the share's points, and the
        // nearest to each of them (a sample), so that a box with none in
        // it (a share of the far field) does not start from the corners
        // alone, whose circumspheres hold everything
        const double* q = sh.points;
        const std::size_t nq = sh.nPoints;
        double lo[Dim], hi[Dim];
        for (int k = 0; k < Dim; ++k)
        {
            lo[k] = std::numeric_limits<double>::max();
            hi[k] = -lo[k];
            for (std::size_t i = 0; i < nq; ++i)
            {
                lo[k] = std::min(lo[k], q[Dim*i + k]);
                hi[k] = std::max(hi[k], q[Dim*i + k]);
            }
        }
        std::vector<char> inShare(n, 0);
        for (std::size_t i = 0; i < n; ++i)
        {
            bool in = true;
            for (int k = 0; k < Dim; ++k)
            {
                in = in && xt[Dim*i + k] >= lo[k] && xt[Dim*i + k] <= hi[k];
            }
            inShare[i] = in;
        }
        // Every control point in the box is in the share: a circumsphere
        // inside it (to round-off) holds none outside
        double boxSize = 0;
        for (int k = 0; k < Dim; ++k)
        {
            boxSize = std::max(boxSize, hi[k] - lo[k]);
        }
        auto inBox = [&](const double* c, const double r2)
        {
            const double r = std::sqrt(r2) + 1e-9*boxSize;
            for (int k = 0; k < Dim; ++k)
            {
                if (c[k] - r < lo[k] || c[k] + r > hi[k]) return false;
            }
            return true;
        };
        // The control points outside the box at the triangulation's
        // coordinates, for the nearest and the circumsphere searches (one
        // the share takes later is skipped)
        pointTree tree;
        {
            std::vector<int> ids;
            for (std::size_t i = 0; i < n; ++i)
            {
                if (!inShare[i]) ids.push_back(int(i));
            }
            tree.build(Dim, xt.data(), ids.data(), ids.size());
        }
        {
            const std::size_t stride = std::max<std::size_t>(1, nq/65536);
            for (std::size_t i = 0; i < nq; i += stride)
            {
                double d2[3];
                int j[3];
                const int found = tree.nearest(&q[Dim*i], Dim, -1, d2, j);
                for (int k = 0; k < found; ++k) inShare[j[k]] = 1;
            }
        }
        std::vector<std::pair<Point, int>> input;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (inShare[i])
            {
                input.emplace_back(Cgal::point(&xt[Dim*i]), int(i));
            }
        }
        dt_.insert(input.begin(), input.end());
        insertCorners();
        std::size_t nShare = input.size();

        constexpr int maxGrowths = 64;
        constexpr int maxAdds = 4;
        const std::size_t exactBudget = 4*n + 100000;
        std::size_t nExact = 0;
        sh.nGrowths = 0;
        sh.nCertified = 0;
        std::vector<int> walked;
        for (;;)
        {
            indexTriangulation();
            locateAll(q, nq, sh.located, &walked);

            // Every control point in the share: the whole graph, nothing
            // to test
            if (nShare == n)
            {
                break;
            }

            std::vector<Cell> cells(flat_.size());
            for (auto c : Cgal::cells(dt_))
            {
                cells[c->info().index] = c;
            }

            // The elements the share needs: those its points are in (not
            // a point on a vertex: that vertex alone moves it), a sliver
            // a point left and its neighbours, and with stars the elements
            // around their vertices
            std::vector<char> needed(flat_.size(), 0);
            const pointWeights& w = sh.located;
            for (std::size_t i = 0; i < nq; ++i)
            {
                const double* e = &w.weights[nv*i];
                if (std::count(e, e + nv, 1.0) == 1) continue;
                needed[w.elements[i]] = 1;
                if (walked[i] != w.elements[i])
                {
                    const Cell c = cells[walked[i]];
                    needed[walked[i]] = 1;
                    for (int f = 0; f < nv; ++f)
                    {
                        if (!dt_.is_infinite(c->neighbor(f)))
                        {
                            needed[c->neighbor(f)->info().index] = 1;
                        }
                    }
                }
            }
            if (sh.stars)
            {
                std::vector<char> seen(n, 0);
                const std::vector<char> own(needed);
                for (std::size_t e = 0; e < own.size(); ++e)
                {
                    if (!own[e]) continue;
                    for (int j = 0; j < nv; ++j)
                    {
                        const Vertex v = cells[e]->vertex(j);
                        if (v->info() >= int(n) || seen[v->info()]) continue;
                        seen[v->info()] = 1;
                        Cgal::aroundVertex(dt_, v, [&](const Cell& c)
                        {
                            needed[c->info().index] = 1;
                        });
                    }
                }
            }

            // Control points outside the share inside the circumsphere of
            // a needed element not yet tested: the floating-point sphere
            // (grown a little) finds the candidates, the exact predicate
            // decides; a sphere not known well to round-off (an element
            // flat to it) takes every control point as a candidate
            std::vector<int> add;
            std::vector<std::pair<double, int>> band;
            for (std::size_t e = 0; e < needed.size(); ++e)
            {
                if (nExact > exactBudget)
                {
                    // Points cospherical with elements by the thousand (a
                    // spherical far field's, each one degenerate to the
                    // exact test): the whole graph costs less
                    add.clear();
                    for (std::size_t i = 0; i < n; ++i)
                    {
                        if (!inShare[i]) add.push_back(int(i));
                    }
                    break;
                }
                if (!needed[e]) continue;
                const Cell c = cells[e];
                int tuple[4] = {-1, -1, -1, -1};
                for (int j = 0; j < nv; ++j)
                {
                    tuple[j] = c->vertex(j)->info();
                }
                std::sort(tuple, tuple + nv);
                int* tested = c->info().tested;
                if (std::equal(tuple, tuple + 4, tested)) continue;
                std::copy(tuple, tuple + 4, tested);
                ++sh.nCertified;
                // The circumsphere: the centre constructed in floating
                // point, or exactly (rounded) where that one is not known
                // to 1e-8 of the radius (an element nearly flat; one flat
                // to round-off may have a zero floating-point determinant)
                double centre[Dim], r2 = 0, spread = 0;
                auto sphere = [&](const Point& cc)
                {
                    r2 = spread = 0;
                    for (int k = 0; k < Dim; ++k) centre[k] = cc[k];
                    double d2[nv];
                    for (int j = 0; j < nv; ++j)
                    {
                        d2[j] = CGAL::to_double
                        (
                            CGAL::squared_distance(cc, c->vertex(j)->point())
                        );
                        r2 = std::max(r2, d2[j]);
                    }
                    for (int j = 0; j < nv; ++j)
                    {
                        spread = std::max(spread, r2 - d2[j]);
                    }
                };
                if (!flat_[e])
                {
                    sphere(Cgal::circumcentre(c));
                }
                if (flat_[e] || !std::isfinite(r2) || spread > 1e-8*r2)
                {
                    sphere(Cgal::exactCircumcentre(c));
                }
                // The deepest few inside (nearest the centre): more
                // would be points a large sphere of a graph of too few
                // holds, which the next graph need not have
                std::pair<double, int> deepest[maxAdds];
                int nDeep = 0;
                // Well inside to round-off (the centre is known to 1e-8 of
                // the radius), else the exact predicate
                const bool known = std::isfinite(r2) && spread <= 1e-8*r2;
                auto test = [&](const int i, const double e2)
                {
                    if
                    (
                        inShare[i]
                     || (nDeep == maxAdds && e2 >= deepest[nDeep - 1].first)
                     || (
                            !(known && e2 < r2*(1 - 1e-6))
                         && (
                                ++nExact,
                                !Cgal::inSphere(dt_, c, Cgal::point(&xt[Dim*i]))
                            )
                        )
                    )
                    {
                        return;
                    }
                    int k = nDeep < maxAdds ? nDeep++ : maxAdds - 1;
                    for (; k > 0 && deepest[k - 1].first > e2; --k)
                    {
                        deepest[k] = deepest[k - 1];
                    }
                    deepest[k] = {e2, i};
                };
                if (known && inBox(centre, r2*(1 + 1e-6)))
                {
                    continue;
                }
                if (known)
                {
                    // Those well inside first, with no exact test: an
                    // element with one is not the whole graph's, and the
                    // points on its sphere (a spherical far field's, by
                    // the million) need no test. One search, nearest
                    // first, narrowed to the fourth deepest found (a large
                    // sphere's points are not all visited) or to the
                    // sphere well inside once one is; the points of the
                    // band about the sphere kept for the exact test if
                    // none is
                    const double inner = r2*(1 - 1e-6);
                    double bound = r2*(1 + 1e-6);
                    band.clear();
                    tree.withinNarrowing
                    (
                        centre, bound,
                        [&](const int i, const double e2)
                        {
                            if (inShare[i]) return bound;
                            if (e2 >= inner)
                            {
                                band.emplace_back(e2, i);
                                return bound;
                            }
                            int k = nDeep < maxAdds ? nDeep++ : maxAdds - 1;
                            for (; k > 0 && deepest[k - 1].first > e2; --k)
                            {
                                deepest[k] = deepest[k - 1];
                            }
                            deepest[k] = {e2, i};
                            bound =
                                nDeep == maxAdds
                              ? deepest[maxAdds - 1].first
                              : inner;
                            return bound;
                        }
                    );
                    if (nDeep == 0)
                    {
                        std::sort(band.begin(), band.end());
                        for (const auto& b : band)
                        {
                            test(b.second, b.first);
                        }
                    }
                }
                else
                {
                    for (std::size_t i = 0; i < n; ++i) test(int(i), 0);
                }
                for (int k = 0; k < nDeep; ++k)
                {
                    inShare[deepest[k].second] = 2;
                    add.push_back(deepest[k].second);
                }
            }
            if (add.empty())
            {
                break;
            }
            if (++sh.nGrowths > maxGrowths)
            {
                // No share of so few: the whole graph
                for (std::size_t i = 0; i < n; ++i)
                {
                    if (!inShare[i]) add.push_back(int(i));
                }
            }
            input.clear();
            nShare += add.size();
            for (const int i : add)
            {
                inShare[i] = 1;
                input.emplace_back(Cgal::point(&xt[Dim*i]), i);
            }
            dt_.insert(input.begin(), input.end());
        }
    }

    //- A patch (graph(base, other)): both graphs' arrays, other's point
    //  indices after base's; no triangulation
    graphDim(const graph::impl& base, const graph::impl& other)
    {
        nControl_ = base.nControl_;
        nudged_ = true;
        released_ = true;
        nVertices_ = base.nVertices();
        hull_ = base.hull_;
        nBasePoints_ = base.points_.size()/Dim;
        nBaseElements_ = base.flat_.size();

        points_ = base.points_;
        points_.insert
        (
            points_.end(), other.points_.begin(), other.points_.end()
        );
        elements_ = base.elements_;
        elements_.reserve(base.elements_.size() + other.elements_.size());
        for (const int v : other.elements_)
        {
            elements_.push_back(v + int(nBasePoints_));
        }
        flat_ = base.flat_;
        flat_.insert(flat_.end(), other.flat_.begin(), other.flat_.end());
        thin_ = base.thin_;
        thin_.insert(thin_.end(), other.thin_.begin(), other.thin_.end());
    }

    int dim() const
    {
        return Dim;
    }

    std::size_t nVertices() const
    {
        return nVertices_;
    }

    void release()
    {
        dt_.clear();
        std::vector<Vertex>().swap(vertices_);
        std::vector<int>().swap(table_);
        released_ = true;
    }

    //- Move a point strictly inside sliver c (vertices v, weights e) to
    //  the neighbour that holds it best, if that one is no sliver and
    //  holds it to within sliverReach (barycentric; any, if c is flat to
    //  round-off): the point is then on their common facet to within the
    //  sliver's thickness. Returns whether it moved (c, v and e are then
    //  the neighbour's)
    bool leaveSliver
    (
        Cell& c,
        const double* p,
        const double* v[nv],
        double* e,
        const bool anyReach
    ) const
    {
        Cell best;
        double bestMin =
            anyReach ? -std::numeric_limits<double>::max() : -sliverReach;
        double eb[nv], en[nv];
        const double* vb[nv];
        for (int f = 0; f < nv; ++f)
        {
            const Cell nb = c->neighbor(f);
            if (dt_.is_infinite(nb) || thin_[nb->info().index]) continue;
            const double* vn[nv];
            for (int j = 0; j < nv; ++j)
            {
                vn[j] = x(nb->vertex(j)->info());
            }
            Cgal::weights(p, vn, en);
            const double m = *std::min_element(en, en + nv);
            if (m > bestMin)
            {
                bestMin = m;
                best = nb;
                std::copy(en, en + nv, eb);
                std::copy(vn, vn + nv, vb);
            }
        }
        if (best == Cell())
        {
            return false;
        }
        c = best;
        std::copy(vb, vb + nv, v);
        std::copy(eb, eb + nv, e);
        return true;
    }

    void locate(const double* q, std::size_t n, pointWeights& w) const
    {
        locateAll(q, n, w, nullptr);
    }

    //- locate; walked: the element each point's walk ended in, before a
    //  point left a sliver
    void locateAll
    (
        const double* q,
        std::size_t n,
        pointWeights& w,
        std::vector<int>* walked
    ) const
    {
        if (walked)
        {
            walked->assign(n, -1);
        }
        if (released_)
        {
            throw error
            (
                "graph::locate: the triangulation was released "
                "(releaseTriangulation)"
            );
        }
        w.nVerts = nv;
        w.vertices.assign(nv*n, 0);
        w.weights.assign(nv*n, 0.0);
        w.elements.assign(n, -1);
        w.occupied.assign(flat_.size(), 0);
        w.nOutside = 0;

        // Walk over the queries in spatial order, each walk starting
        // from the previous point's element
        const std::vector<std::uint32_t> order(mortonOrder<Dim>(q, n));

        Cell hint;
        for (std::size_t k = 0; k < n; ++k)
        {
            const std::size_t i = order[k];

            // The walk order is not the points' order: the query and the
            // results of a point some walks ahead are fetched now, so that
            // a mesh numbered far from space (gmsh's) locates as fast as
            // one numbered along it
            if (k + prefetchDistance < n)
            {
                const std::size_t a = order[k + prefetchDistance];
                __builtin_prefetch(&q[Dim*a]);
                __builtin_prefetch(&w.vertices[nv*a], 1);
                __builtin_prefetch(&w.weights[nv*a], 1);
                __builtin_prefetch(&w.weights[nv*a + nv - 1], 1);
                __builtin_prefetch(&w.elements[a], 1);
            }

            const int control = controlAt(&q[Dim*i]);
            Cell c;
            if (control >= 0)
            {
                c = Cgal::incident(vertices_[control]);
            }
            if (c == Cell() || dt_.is_infinite(c))
            {
                c = Cgal::locate(dt_, Cgal::point(&q[Dim*i]), hint);
            }
            hint = c;

            if (dt_.is_infinite(c))
            {
                // Beyond the virtual corners: extrapolate from the element
                // across the hull facet
                c = c->neighbor(c->index(dt_.infinite_vertex()));
            }

            const double* v[nv];
            int atVertex = -1;
            for (int j = 0; j < nv; ++j)
            {
                v[j] = x(c->vertex(j)->info());
                if (std::equal(v[j], v[j] + Dim, &q[Dim*i]))
                {
                    atVertex = j;
                }
            }

            int* vi = &w.vertices[nv*i];
            double* e = &w.weights[nv*i];
            bool holds = false;
            if (atVertex >= 0)
            {
                // On a vertex (every control point): that vertex alone
                // moves it, whichever element the walk returned
                std::fill(e, e + nv, 0.0);
                e[atVertex] = 1;
            }
            else
            {
                Cgal::weights(&q[Dim*i], v, e);

                // A point strictly inside holds its element: one on a
                // face or an edge moves with those alone, whichever
                // element the walk returned, so that the occupancy depends
                // on the points, not on the walk
                holds = *std::min_element(e, e + nv) > insideTolerance;

                // A sliver, whose inversion the slightest motion may
                // decide: a point in it goes to the neighbour it is on the
                // facet of, to within the sliver's thickness, if that one
                // is no sliver. Else it stays (its weights are exact but
                // in an element flat to round-off, where it always goes)
                const int ci = c->info().index;
                if (walked)
                {
                    (*walked)[i] = ci;
                }
                if (thin_[ci] && (holds || flat_[ci]))
                {
                    holds = leaveSliver(c, &q[Dim*i], v, e, flat_[ci]) || holds;
                }
            }

            w.elements[i] = c->info().index;
            if (walked && (*walked)[i] < 0)
            {
                (*walked)[i] = c->info().index;
            }
            if (holds)
            {
                w.occupied[c->info().index] = 1;
            }

            // The vertices in the order of their indices and the weights
            // computed in it: the same bits whichever order the element
            // has (a processor's share has its own)
            int order[nv];
            for (int j = 0; j < nv; ++j)
            {
                order[j] = c->vertex(j)->info();
            }
            std::sort(order, order + nv);
            const int atControl =
                atVertex < 0 ? -1 : c->vertex(atVertex)->info();
            double virtualWeight = 0;
            for (int j = 0; j < nv; ++j)
            {
                vi[j] = order[j];
                v[j] = x(order[j]);
            }
            if (atControl >= 0)
            {
                for (int j = 0; j < nv; ++j)
                {
                    e[j] = (vi[j] == atControl);
                }
            }
            else
            {
                Cgal::weights(&q[Dim*i], v, e);
            }
            for (int j = 0; j < nv; ++j)
            {
                if (vi[j] >= int(nControl_))
                {
                    virtualWeight += std::abs(e[j]);
                }
            }
            w.nOutside += (virtualWeight > outsideTolerance);
        }
    }

    //- Elements not positively oriented with the points at y; elements
    //  flat to round-off only if significantly inverted; with occupied,
    //  only the elements that hold points
    std::size_t nInverted
    (
        const std::vector<double>& y,
        const std::vector<char>* occupied
    ) const
    {
        std::size_t nBad = 0;
        const std::size_t nElem = flat_.size();
        for (std::size_t ei = 0; ei < nElem; ++ei)
        {
            nBad += inverted(y, occupied, ei);
        }
        return nBad;
    }

    //- The elements nInverted counts
    void invertedList
    (
        const std::vector<double>& y,
        const std::vector<char>* occupied,
        std::vector<std::size_t>& found
    ) const
    {
        const std::size_t nElem = flat_.size();
        for (std::size_t ei = 0; ei < nElem; ++ei)
        {
            if (inverted(y, occupied, ei))
            {
                found.push_back(ei);
            }
        }
    }

    //- The first element nInverted counts, element first tried first;
    //  nElements() if none. On threads: the lowest such element of all
    //  the threads' blocks, as on one
    std::size_t firstInverted
    (
        const std::vector<double>& y,
        const std::vector<char>* occupied,
        const std::size_t first,
        const int threads
    ) const
    {
        const std::size_t nElem = flat_.size();
        if (first < nElem && inverted(y, occupied, first))
        {
            return first;
        }
        if (threads > 1)
        {
            std::size_t found = nElem;
            #pragma omp parallel for num_threads(threads) schedule(static) \
                reduction(min: found)
            for (std::size_t ei = 0; ei < nElem; ++ei)
            {
                if (ei < found && inverted(y, occupied, ei)) found = ei;
            }
            return found;
        }
        for (std::size_t ei = 0; ei < nElem; ++ei)
        {
            if (inverted(y, occupied, ei))
            {
                return ei;
            }
        }
        return nElem;
    }

private:

    //- Whether nInverted counts element ei
    bool inverted
    (
        const std::vector<double>& y,
        const std::vector<char>* occupied,
        const std::size_t ei
    ) const
    {
        if (occupied && !(*occupied)[ei]) return false;
        const double* v[nv];
        for (int j = 0; j < nv; ++j)
        {
            v[j] = &y[Dim*elements_[nv*ei + j]];
        }
        return
            !Cgal::positive(v)
         && (!flat_[ei] || signedFlatness<Dim>(v) < -flatTolerance);
    }
};


//- A graph's dimension, its number of control points (32-bit indices)
//  and a hull given for the virtual corners' fit (of those points)
void checkInput
(
    const int dim,
    const std::size_t nPoints,
    const std::vector<int>* hull
)
{
    if (dim != 2 && dim != 3)
    {
        throw error
        (
            "a Delaunay graph is 2D or 3D, not "
          + std::to_string(dim) + "D"
        );
    }
    if (nPoints + 8 > std::size_t(std::numeric_limits<int>::max()))
    {
        throw error("too many control points for 32-bit indices");
    }
    if (!hull) return;
    for (const int i : *hull)
    {
        if (i < 0 || std::size_t(i) >= nPoints)
        {
            throw error("the hull given is not of these control points");
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

graph::graph
(
    int dim,
    const double* points,
    std::size_t nPoints,
    const double* target,
    const std::vector<int>* hull
)
{
    checkInput(dim, nPoints, hull);
    if (dim == 2)
    {
        impl_.reset(new graphDim<2, cgal2>(points, nPoints, target, hull));
    }
    else
    {
        impl_.reset(new graphDim<3, cgal3>(points, nPoints, target, hull));
    }
}


graph::graph
(
    int dim,
    const double* points,
    std::size_t nPoints,
    const double* target,
    share& s
)
{
    checkInput(dim, nPoints, s.hull);
    if (dim == 2)
    {
        impl_.reset(new graphDim<2, cgal2>(points, nPoints, target, s));
    }
    else
    {
        impl_.reset(new graphDim<3, cgal3>(points, nPoints, target, s));
    }
}


graph::graph
(
    const graph& base,
    std::unique_ptr<graph> other,
    const std::vector<int>& otherControls
)
{
    if (!other || other->dim() != base.dim())
    {
        throw error("a patch needs another graph of the same dimension");
    }
    if
    (
        otherControls.empty()
      ? other->nControlPoints() != base.nControlPoints()
      : other->nControlPoints() != otherControls.size()
    )
    {
        throw error("a patch's other graph is not of the control points given");
    }
    for (const int i : otherControls)
    {
        if (i < 0 || std::size_t(i) >= base.nControlPoints())
        {
            throw error("a patch's other graph's control point out of range");
        }
    }
    if (base.dim() == 2)
    {
        impl_.reset(new graphDim<2, cgal2>(*base.impl_, *other->impl_));
    }
    else
    {
        impl_.reset(new graphDim<3, cgal3>(*base.impl_, *other->impl_));
    }
    impl_->base_ = &base;
    impl_->other_ = std::move(other);
    impl_->otherControls_ = otherControls;
}


graph::~graph() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

int graph::dim() const
{
    return impl_->dim();
}


bool graph::nudged() const
{
    return impl_->nudged_;
}


std::size_t graph::nControlPoints() const
{
    return impl_->nControl_;
}


std::size_t graph::nVertices() const
{
    return impl_->nVertices();
}


std::size_t graph::nElements() const
{
    return impl_->flat_.size();
}


std::size_t graph::nFlatElements() const
{
    return std::count(impl_->flat_.begin(), impl_->flat_.end(), 1);
}


const std::vector<int>& graph::elements() const
{
    return impl_->elements_;
}


const std::vector<double>& graph::points() const
{
    return impl_->points_;
}


void graph::locate
(
    const double* points,
    std::size_t n,
    pointWeights& result
) const
{
    impl_->locate(points, n, result);
}


void graph::releaseTriangulation()
{
    impl_->release();
}


const std::vector<int>& graph::neighbourStart() const
{
    if (impl_->neighbourStart_.empty())
    {
        impl_->makeNeighbours(impl_->dim());
    }
    return impl_->neighbourStart_;
}


const std::vector<int>& graph::neighbours() const
{
    neighbourStart();
    return impl_->neighbours_;
}


int graph::controlOf(std::size_t i) const
{
    const std::size_t nc = impl_->nControl_;
    if (!impl_->other_)
    {
        return i < nc ? int(i) : -1;
    }
    if (i < impl_->nBasePoints_)
    {
        return impl_->base_->controlOf(i);
    }
    i -= impl_->nBasePoints_;
    const std::vector<int>& sub = impl_->otherControls_;
    if (sub.empty())
    {
        return i < nc ? int(i) : -1;
    }
    return i < sub.size() ? sub[i] : -1;
}


std::size_t graph::patchPointStart() const
{
    return impl_->nBasePoints_;
}


std::size_t graph::patchElementStart() const
{
    return impl_->nBaseElements_;
}


std::vector<std::size_t> graph::invertedElements
(
    const double* controlPoints,
    const pointWeights* located
) const
{
    const std::vector<double> y(allPoints(controlPoints));
    const std::vector<char>* occupied =
        occupiedOf(located, "invertedElements");
    std::vector<std::size_t> found;
    if (impl_->dim() == 2)
    {
        static_cast<const graphDim<2, cgal2>&>(*impl_)
            .invertedList(y, occupied, found);
    }
    else
    {
        static_cast<const graphDim<3, cgal3>&>(*impl_)
            .invertedList(y, occupied, found);
    }
    return found;
}


std::vector<double> graph::allPoints(const double* y, double* gradient) const
{
    if (impl_->other_)
    {
        // Each part as it alone would move
        std::vector<double> all(impl_->base_->allPoints(y, gradient));
        const std::vector<int>& sub = impl_->otherControls_;
        std::vector<double> ySub;
        if (sub.size())
        {
            const int dim = impl_->dim();
            ySub.reserve(dim*sub.size());
            for (const int i : sub)
            {
                ySub.insert(ySub.end(), y + dim*i, y + dim*(i + 1));
            }
        }
        const std::vector<double> other
        (
            impl_->other_->allPoints(sub.empty() ? y : ySub.data())
        );
        all.insert(all.end(), other.begin(), other.end());
        return all;
    }

    const int dim = impl_->dim();
    const std::size_t n = impl_->nControl_;
    const std::vector<double>& x = impl_->points_;

    std::vector<double> all(y, y + dim*n);
    all.resize(x.size());

    // Least-squares affine fit of the hull's displacement, d = A (x - c) + b
    // about the hull's centroid c: exact for an affine motion, zero for a
    // fixed hull
    double c[3] = {0, 0, 0};
    double coeffs[3][4] = {};
    hullAffineFit(dim, x, y, impl_->hull_, c, coeffs);

    if (gradient)
    {
        for (int k = 0; k < dim; ++k)
        {
            for (int a = 0; a < dim; ++a) gradient[dim*k + a] = coeffs[k][a];
        }
    }

    for (std::size_t v = n; v < x.size()/dim; ++v)
    {
        for (int k = 0; k < dim; ++k)
        {
            double d = coeffs[k][dim];
            for (int a = 0; a < dim; ++a)
            {
                d += coeffs[k][a]*(x[dim*v + a] - c[a]);
            }
            all[dim*v + k] = x[dim*v + k] + d;
        }
    }
    return all;
}


std::size_t graph::nInverted
(
    const double* controlPoints,
    const pointWeights* located
) const
{
    const std::vector<double> y(allPoints(controlPoints));
    const std::vector<char>* occupied = occupiedOf(located, "nInverted");
    if (impl_->dim() == 2)
    {
        return static_cast<const graphDim<2, cgal2>&>(*impl_)
            .nInverted(y, occupied);
    }
    return static_cast<const graphDim<3, cgal3>&>(*impl_)
        .nInverted(y, occupied);
}


std::size_t graph::firstInverted
(
    const double* controlPoints,
    const pointWeights* located,
    const std::size_t first,
    const int threads
) const
{
    const std::vector<double> y(allPoints(controlPoints));
    const std::vector<char>* occupied = occupiedOf(located, "firstInverted");
    if (impl_->dim() == 2)
    {
        return static_cast<const graphDim<2, cgal2>&>(*impl_)
            .firstInverted(y, occupied, first, threads);
    }
    return static_cast<const graphDim<3, cgal3>&>(*impl_)
        .firstInverted(y, occupied, first, threads);
}


const std::vector<char>* graph::occupiedOf
(
    const pointWeights* located,
    const char* caller
) const
{
    const std::vector<char>* occupied = located ? &located->occupied : nullptr;
    if (occupied && occupied->size() != impl_->flat_.size())
    {
        throw error
        (
            std::string(caller) + ": the points were not located in this graph"
        );
    }
    return occupied;
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool positivelyOriented(int dim, const double* x)
{
    if (dim == 2)
    {
        const double* v[3] = {x, x + 2, x + 4};
        return cgal2::positive(v);
    }
    const double* v[4] = {x, x + 3, x + 6, x + 9};
    return cgal3::positive(v);
}


namespace
{

//- The points of ids not strictly inside the convex hull of their extreme
//  points along a few directions (the axes and the diagonals): those
//  strictly inside it are strictly inside the hull of all, on none of its
//  facets, and the hull of the others is the hull of all. Exact (CGAL's
//  orientation); all of ids where the extreme points span no volume
template<class Cgal, int Dim>
std::vector<int> hullCandidates(const double* x, const std::vector<int>& ids)
{
    constexpr int nv = Dim + 1;
    constexpr int nDir = Dim == 2 ? 4 : 7;
    static const double dirs[7][3] =
    {
        {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
        {1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {-1, 1, 1}
    };
    static const double dirs2[4][3] =
    {
        {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, -1, 0}
    };
    if (ids.size() < 64)
    {
        // Too few to gain from it
        return ids;
    }
    std::vector<int> extreme;
    for (int d = 0; d < nDir; ++d)
    {
        const double* u = Dim == 2 ? dirs2[d] : dirs[d];
        int lo = ids[0], hi = ids[0];
        double sLo = std::numeric_limits<double>::max(), sHi = -sLo;
        for (const int i : ids)
        {
            double s = 0;
            for (int k = 0; k < Dim; ++k) s += u[k]*x[Dim*i + k];
            if (s < sLo)
            {
                sLo = s;
                lo = i;
            }
            if (s > sHi)
            {
                sHi = s;
                hi = i;
            }
        }
        extreme.push_back(lo);
        extreme.push_back(hi);
    }
    std::sort(extreme.begin(), extreme.end());
    extreme.erase(std::unique(extreme.begin(), extreme.end()), extreme.end());
    const int ne = int(extreme.size());

    // The facets: every Dim of them with all the others on one side (none
    // strictly outside), ordered so that the inside is negative
    std::vector<std::array<int, Dim>> facets;
    const double* v[nv];
    int f[Dim];
    for (int k = 0; k < Dim; ++k) f[k] = k;
    while (ne >= nv)
    {
        for (int k = 0; k < Dim; ++k) v[k] = x + Dim*extreme[f[k]];
        bool neg = false, pos = false;
        for (int e = 0; e < ne && !(neg && pos); ++e)
        {
            v[Dim] = x + Dim*extreme[e];
            const CGAL::Orientation o = Cgal::sign(v);
            neg = neg || o == CGAL::NEGATIVE;
            pos = pos || o == CGAL::POSITIVE;
        }
        if (neg != pos)
        {
            std::array<int, Dim> t;
            for (int k = 0; k < Dim; ++k) t[k] = extreme[f[k]];
            if (pos) std::swap(t[0], t[1]);
            facets.push_back(t);
        }
        // The next combination of Dim of the ne extreme points
        int k = Dim - 1;
        while (k >= 0 && f[k] == ne - Dim + k) --k;
        if (k < 0) break;
        ++f[k];
        for (int j = k + 1; j < Dim; ++j) f[j] = f[j - 1] + 1;
    }
    if (facets.empty())
    {
        return ids;
    }

    std::vector<int> candidates;
    for (const int i : ids)
    {
        v[Dim] = x + Dim*i;
        bool inside = true;
        for (std::size_t t = 0; t < facets.size() && inside; ++t)
        {
            for (int k = 0; k < Dim; ++k) v[k] = x + Dim*facets[t][k];
            inside = Cgal::sign(v) == CGAL::NEGATIVE;
        }
        if (!inside) candidates.push_back(i);
    }
    return candidates;
}


template<class Cgal, int Dim>
std::vector<int> hullPointsDim
(
    const double* x,
    const std::vector<int>& all,
    const std::size_t nAll = 0
)
{
    // The triangulation of those that may be on the hull alone
    const std::vector<int> ids(hullCandidates<Cgal, Dim>(x, all));
    std::vector<std::pair<typename Cgal::Point, int>> input;
    input.reserve(ids.size());
    for (const int i : ids)
    {
        input.emplace_back(Cgal::point(x + Dim*i), i);
    }
    typename Cgal::Triangulation dt(input.begin(), input.end());
    std::vector<int> h;
    if (dt.dimension() < Dim && nAll)
    {
        // The candidates hold every extreme point of all
        throw error
        (
            degenerateMessage(Dim, nAll, dt.number_of_vertices(),
            std::max(dt.dimension(), 0))
        );
    }
    if (dt.dimension() < Dim)
    {
        h = ids;
    }
    else
    {
        Cgal::hull(dt, h);
    }
    std::sort(h.begin(), h.end());
    h.erase(std::unique(h.begin(), h.end()), h.end());
    return h;
}

} // End anonymous namespace


std::vector<int> hullPoints
(
    int dim,
    const double* x,
    const std::vector<int>& indices
)
{
    return
        dim == 2
      ? hullPointsDim<cgal2, 2>(x, indices)
      : hullPointsDim<cgal3, 3>(x, indices);
}


std::vector<int> hullPoints
(
    int dim,
    const double* x,
    std::size_t nc,
    const buildOptions& options
)
{
    const std::size_t nRanks = std::max(options.nRanks, 1);
    const std::size_t rank = options.rank;
    std::vector<int> block;
    for (std::size_t i = rank*nc/nRanks; i < (rank + 1)*nc/nRanks; ++i)
    {
        block.push_back(int(i));
    }
    if (nRanks == 1)
    {
        // The block is all: its hull, with no second triangulation
        return
            dim == 2
          ? hullPointsDim<cgal2, 2>(x, block, nc)
          : hullPointsDim<cgal3, 3>(x, block, nc);
    }
    std::vector<int> candidates(hullPoints(dim, x, block));
    if (!options.gather)
    {
        throw error("hullPoints: the processors' gather is not given");
    }
    options.gather(candidates);
    return
        dim == 2
      ? hullPointsDim<cgal2, 2>(x, candidates, nc)
      : hullPointsDim<cgal3, 3>(x, candidates, nc);
}


} // End namespace delaunayGraph

// ************************************************************************* //
