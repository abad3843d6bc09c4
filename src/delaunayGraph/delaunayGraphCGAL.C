/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | delaunayGraphMotion
   \\    /   O peration     |
    \\  /    A nd           | Delaunay graph mapping for OpenFOAM
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    CGAL side of delaunayGraph::graph: Delaunay_triangulation_2 and
    Delaunay_triangulation_3 (Fast_location) with the control-point index
    as vertex info; walk location with a
    hint over spatially sorted queries; exact orientation checks.

    The only translation unit that includes CGAL. No OpenFOAM headers here.

\*---------------------------------------------------------------------------*/

#include "delaunayGraph.H"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>

#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

namespace delaunayGraph
{

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;


/*---------------------------------------------------------------------------*\
                         Class graph::impl Declaration
\*---------------------------------------------------------------------------*/

class graph::impl
{
public:

    //- Number of control points given
    std::size_t nControl_ = 0;

    //- Elements, (dim + 1) control-point indices each
    std::vector<int> elements_;

    virtual ~impl() = default;

    virtual int dim() const = 0;

    virtual std::size_t nVertices() const = 0;

    virtual void locate(const double*, std::size_t, pointWeights&) const = 0;

    virtual std::size_t nInverted(const double*) const = 0;
};


namespace
{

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


/*---------------------------------------------------------------------------*\
                           Class graph2D Declaration
\*---------------------------------------------------------------------------*/

class graph2D
:
    public graph::impl
{
    typedef CGAL::Triangulation_vertex_base_with_info_2<int, Kernel> Vb;
    typedef CGAL::Triangulation_face_base_2<Kernel> Fb;
    typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
    typedef CGAL::Delaunay_triangulation_2<Kernel, Tds> Triangulation;
    typedef Kernel::Point_2 Point;

    Triangulation dt_;

    //- Control point positions at build, for the weights
    std::vector<Point> points_;

public:

    graph2D(const double* p, std::size_t n)
    {
        nControl_ = n;
        points_.reserve(n);
        std::vector<std::pair<Point, int>> input;
        input.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            points_.emplace_back(p[2*i], p[2*i + 1]);
            input.emplace_back(points_.back(), int(i));
        }

        // Range insertion: spatially sorts, then inserts with hints
        dt_.insert(input.begin(), input.end());

        if (dt_.dimension() < 2)
        {
            throw error
            (
                degenerateMessage(2, n, dt_.number_of_vertices(),
                std::max(dt_.dimension(), 0))
            );
        }

        elements_.reserve(3*dt_.number_of_faces());
        for (auto f : dt_.finite_face_handles())
        {
            for (int j = 0; j < 3; ++j)
            {
                elements_.push_back(f->vertex(j)->info());
            }
        }
    }

    int dim() const { return 2; }

    std::size_t nVertices() const { return dt_.number_of_vertices(); }

    void locate(const double* q, std::size_t n, pointWeights& w) const
    {
        w.nVerts = 3;
        w.vertices.assign(3*n, 0);
        w.weights.assign(3*n, 0.0);
        w.nOutside = 0;

        std::vector<Point> pts;
        pts.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            pts.emplace_back(q[2*i], q[2*i + 1]);
        }

        // Walk over the queries in spatial-sort order
        std::vector<std::size_t> order(n);
        std::iota(order.begin(), order.end(), 0);
        typedef CGAL::Spatial_sort_traits_adapter_2
        <
            Kernel,
            CGAL::Pointer_property_map<Point>::type
        > SortTraits;
        CGAL::spatial_sort
        (
            order.begin(),
            order.end(),
            SortTraits(CGAL::make_property_map(pts))
        );

        Triangulation::Face_handle hint;
        Triangulation::Locate_type lt;
        int li;

        for (const std::size_t i : order)
        {
            const Point& p = pts[i];
            Triangulation::Face_handle f = dt_.locate(p, lt, li, hint);
            hint = f;

            if (dt_.is_infinite(f))
            {
                // Outside the hull: extrapolate from the hull element
                // across the finite edge of the infinite face
                ++w.nOutside;
                f = f->neighbor(f->index(dt_.infinite_vertex()));
            }

            const Point& a = points_[f->vertex(0)->info()];
            const Point& b = points_[f->vertex(1)->info()];
            const Point& c = points_[f->vertex(2)->info()];

            // Signed areas of the sub-triangles, relative to p
            const double ax = a.x() - p.x(), ay = a.y() - p.y();
            const double bx = b.x() - p.x(), by = b.y() - p.y();
            const double cx = c.x() - p.x(), cy = c.y() - p.y();
            const double s0 = bx*cy - by*cx;
            const double s1 = cx*ay - cy*ax;
            const double s2 = ax*by - ay*bx;
            const double s = s0 + s1 + s2;

            int* v = &w.vertices[3*i];
            double* e = &w.weights[3*i];
            for (int j = 0; j < 3; ++j)
            {
                v[j] = f->vertex(j)->info();
            }
            e[0] = s0/s;
            e[1] = s1/s;
            e[2] = s2/s;
        }
    }

    std::size_t nInverted(const double* x) const
    {
        std::size_t nBad = 0;
        const std::size_t nElem = elements_.size()/3;
        for (std::size_t ei = 0; ei < nElem; ++ei)
        {
            const int* v = &elements_[3*ei];
            const Point a(x[2*v[0]], x[2*v[0] + 1]);
            const Point b(x[2*v[1]], x[2*v[1] + 1]);
            const Point c(x[2*v[2]], x[2*v[2] + 1]);
            if (CGAL::orientation(a, b, c) != CGAL::POSITIVE)
            {
                ++nBad;
            }
        }
        return nBad;
    }
};


/*---------------------------------------------------------------------------*\
                           Class graph3D Declaration
\*---------------------------------------------------------------------------*/

class graph3D
:
    public graph::impl
{
    typedef CGAL::Triangulation_vertex_base_with_info_3<int, Kernel> Vb;
    typedef CGAL::Delaunay_triangulation_cell_base_3<Kernel> Cb;
    typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
    typedef CGAL::Delaunay_triangulation_3<Kernel, Tds, CGAL::Fast_location>
        Triangulation;
    typedef Kernel::Point_3 Point;

    Triangulation dt_;

    std::vector<Point> points_;

public:

    graph3D(const double* p, std::size_t n)
    {
        nControl_ = n;
        points_.reserve(n);
        std::vector<std::pair<Point, int>> input;
        input.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            points_.emplace_back(p[3*i], p[3*i + 1], p[3*i + 2]);
            input.emplace_back(points_.back(), int(i));
        }

        dt_.insert(input.begin(), input.end());

        if (dt_.dimension() < 3)
        {
            throw error
            (
                degenerateMessage(3, n, dt_.number_of_vertices(),
                std::max(dt_.dimension(), 0))
            );
        }

        elements_.reserve(4*dt_.number_of_finite_cells());
        for (auto c : dt_.finite_cell_handles())
        {
            for (int j = 0; j < 4; ++j)
            {
                elements_.push_back(c->vertex(j)->info());
            }
        }
    }

    int dim() const { return 3; }

    std::size_t nVertices() const { return dt_.number_of_vertices(); }

    //- Signed volume (times 6) of the tetrahedron (p, a, b, c)
    static double vol
    (
        const double* p,
        const Point& a,
        const Point& b,
        const Point& c
    )
    {
        const double ax = a.x() - p[0], ay = a.y() - p[1], az = a.z() - p[2];
        const double bx = b.x() - p[0], by = b.y() - p[1], bz = b.z() - p[2];
        const double cx = c.x() - p[0], cy = c.y() - p[1], cz = c.z() - p[2];
        return
            ax*(by*cz - bz*cy)
          + ay*(bz*cx - bx*cz)
          + az*(bx*cy - by*cx);
    }

    void locate(const double* q, std::size_t n, pointWeights& w) const
    {
        w.nVerts = 4;
        w.vertices.assign(4*n, 0);
        w.weights.assign(4*n, 0.0);
        w.nOutside = 0;

        std::vector<Point> pts;
        pts.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            pts.emplace_back(q[3*i], q[3*i + 1], q[3*i + 2]);
        }

        std::vector<std::size_t> order(n);
        std::iota(order.begin(), order.end(), 0);
        typedef CGAL::Spatial_sort_traits_adapter_3
        <
            Kernel,
            CGAL::Pointer_property_map<Point>::type
        > SortTraits;
        CGAL::spatial_sort
        (
            order.begin(),
            order.end(),
            SortTraits(CGAL::make_property_map(pts))
        );

        Triangulation::Cell_handle hint;
        Triangulation::Locate_type lt;
        int li, lj;

        for (const std::size_t i : order)
        {
            Triangulation::Cell_handle c =
                dt_.locate(pts[i], lt, li, lj, hint);
            hint = c;

            if (dt_.is_infinite(c))
            {
                ++w.nOutside;
                c = c->neighbor(c->index(dt_.infinite_vertex()));
            }

            const double* p = &q[3*i];
            const Point& a = points_[c->vertex(0)->info()];
            const Point& b = points_[c->vertex(1)->info()];
            const Point& cc = points_[c->vertex(2)->info()];
            const Point& d = points_[c->vertex(3)->info()];

            // Volumes with p in place of each vertex in turn
            const double v0 = vol(p, b, cc, d);
            const double v1 = -vol(p, a, cc, d);
            const double v2 = vol(p, a, b, d);
            const double v3 = -vol(p, a, b, cc);
            const double v = v0 + v1 + v2 + v3;

            int* vi = &w.vertices[4*i];
            double* e = &w.weights[4*i];
            for (int j = 0; j < 4; ++j)
            {
                vi[j] = c->vertex(j)->info();
            }
            e[0] = v0/v;
            e[1] = v1/v;
            e[2] = v2/v;
            e[3] = v3/v;
        }
    }

    std::size_t nInverted(const double* x) const
    {
        std::size_t nBad = 0;
        const std::size_t nElem = elements_.size()/4;
        for (std::size_t ei = 0; ei < nElem; ++ei)
        {
            const int* v = &elements_[4*ei];
            const Point a(x[3*v[0]], x[3*v[0] + 1], x[3*v[0] + 2]);
            const Point b(x[3*v[1]], x[3*v[1] + 1], x[3*v[1] + 2]);
            const Point c(x[3*v[2]], x[3*v[2] + 1], x[3*v[2] + 2]);
            const Point d(x[3*v[3]], x[3*v[3] + 1], x[3*v[3] + 2]);
            if (CGAL::orientation(a, b, c, d) != CGAL::POSITIVE)
            {
                ++nBad;
            }
        }
        return nBad;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

graph::graph(int dim, const double* points, std::size_t nPoints)
{
    if (dim != 2 && dim != 3)
    {
        throw error
        (
            "a Delaunay graph is 2D or 3D, not "
          + std::to_string(dim) + "D"
        );
    }
    if (nPoints > std::size_t(std::numeric_limits<int>::max()))
    {
        throw error("too many control points for 32-bit indices");
    }
    if (dim == 2)
    {
        impl_.reset(new graph2D(points, nPoints));
    }
    else
    {
        impl_.reset(new graph3D(points, nPoints));
    }
}


graph::~graph() = default;


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

int graph::dim() const
{
    return impl_->dim();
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
    return impl_->elements_.size()/(impl_->dim() + 1);
}


const std::vector<int>& graph::elements() const
{
    return impl_->elements_;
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


std::size_t graph::nInverted(const double* controlPoints) const
{
    return impl_->nInverted(controlPoints);
}


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool positivelyOriented(int dim, const double* x)
{
    if (dim == 2)
    {
        typedef Kernel::Point_2 Point;
        return
            CGAL::orientation
            (
                Point(x[0], x[1]), Point(x[2], x[3]), Point(x[4], x[5])
            ) == CGAL::POSITIVE;
    }

    typedef Kernel::Point_3 Point;
    return
        CGAL::orientation
        (
            Point(x[0], x[1], x[2]),
            Point(x[3], x[4], x[5]),
            Point(x[6], x[7], x[8]),
            Point(x[9], x[10], x[11])
        ) == CGAL::POSITIVE;
}


} // End namespace delaunayGraph

// ************************************************************************* //
