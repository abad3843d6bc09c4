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

Namespace
    delaunayGraph

Description
    The core of Delaunay graph mapping (Liu, Qin & Xia, J. Comput. Phys.
    211 (2006) 405-423), free of OpenFOAM and of CGAL types:

    - graph: the Delaunay triangulation (2D) or tetrahedralisation (3D) of a
      set of control points, built with CGAL behind a pimpl;
    - graph::locate: walk-through location of query points over spatially
      sorted queries, each walk starting from the previous point's element,
      into flat arrays of vertex indices and barycentric weights;
    - graph::nInverted: exact orientation check of every element at moved
      control-point positions;
    - move: maps points with the graph from one control configuration to
      another, halving the step and rebuilding the graph at the intermediate
      configuration wherever an element would invert;
    - patchGraph: the local repair of a graph whose elements that hold
      points would invert: those points located anew, at another
      configuration, in the Delaunay graph of a subset of the control
      points grown until their elements are those of the Delaunay graph of
      all (no control point in their circumspheres);
    - share: a processor's share of the graph (a distributed graph), the
      elements of the graph of all control points that hold its points,
      built from a subset of the control points grown the same way (CGAL's
      exact test), so that they are the whole graph's, vertex for vertex;
      hullPoints, the hull the virtual corners follow, found by the
      processors together.

    Coordinates are flat arrays of doubles, dim per point.

    The graph has 2^dim virtual corners besides the control points: the
    corners of their bounding box grown by half its size, moving with the
    least-squares affine fit of the displacement of the control points on
    the hull (exact for an affine motion, still for a fixed far field; the
    hull given, e.g. of the control points as first given, else the
    graph's own).
    Points on a flat boundary thus get elements on both sides, with no
    round-off slivers on the hull that would tie them to nothing, and mesh
    points that round-off puts just outside the hull are inside. Points in
    an element with a virtual corner are mapped with it, and counted in
    pointWeights::nOutside: those outside the hull of the control points,
    and those inside it in elements that reach across it (the Delaunay
    graph of control points and corners need not contain the hull's faces;
    a thin wedge's has many such elements).

    Structured and ruled surfaces (a wing's, a blockMesh face) give the
    graph hundreds of slivers: four coplanar, cocircular points, whose
    orientation under a non-rigid motion (a twist) depends only on which
    diagonal the triangulation happened to pick, so that halving the step
    would never help. Where an element would invert, the graph is first
    rebuilt at the same configuration nudged a hair (1e-6) towards the
    target: the ambiguous choices then follow the motion. Elements flat to
    round-off at build (measure below 1e-10 of the longest edge^dim) count
    as inverted only when significantly so. A point inside a sliver
    (thinner than 1e-5) goes to the neighbour that holds it to within 1e-3
    (barycentric), if that one is no sliver: the point is on their common
    facet to within the sliver's thickness. A point on a control point
    moves with it alone.

    Rotation-aware map (mapping::type::rotationAware): the barycentric map
    translates the points of an element that joins a rotating body's sharp
    edge to the far field without turning them, and the cells next to the
    edge fold. Each graph point i gets a displacement gradient G_i fitted
    to its graph neighbours of the same group (fitGradients), and a point x
    of an element with vertices k moves by sum_k l_k [d_k + G_k (x - x_k)]
    (x, x_k at the graph's build configuration). Since sum_k l_k (x - x_k)
    = 0 this is the barycentric map wherever the vertices share one G: an
    affine motion stays exact, zero motion gives G = 0 and no motion at
    all. It interpolates and is continuous, but not affine inside an
    element, so the mesh check must see every cell.

SourceFiles
    delaunayGraph.C (the map, the motion and its sub-steps)
    delaunayGraphGradients.C (the rotation-aware map's gradients)
    hullFit.C (the virtual corners' affine fit)
    delaunayGraphCGAL.C (the graph: the only CGAL translation unit)

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraph_H
#define delaunayGraph_H

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace delaunayGraph
{

/*---------------------------------------------------------------------------*\
                            Class error Declaration
\*---------------------------------------------------------------------------*/

//- Failure of the core: degenerate control set, motion that cannot be made
//  valid. The message says what and why; the caller turns it into its own
//  error (FatalError in OpenFOAM).
class error
:
    public std::runtime_error
{
public:

    using std::runtime_error::runtime_error;
};


/*---------------------------------------------------------------------------*\
                         Class pointWeights Declaration
\*---------------------------------------------------------------------------*/

//- Location of points in a graph: for each point the control-point indices
//  of its element and the barycentric weights, (dim + 1) of each per point
struct pointWeights
{
    //- Vertices per element: dim + 1
    int nVerts = 0;

    //- Control-point indices, nVerts per point
    std::vector<int> vertices;

    //- Barycentric weights, nVerts per point, summing to one
    std::vector<double> weights;

    //- Graph element of each point: points in one element move by one
    //  affine map
    std::vector<int> elements;

    //- Per graph element: whether a point is strictly inside it (not on
    //  a face, an edge or a vertex)
    std::vector<char> occupied;

    //- Number of points mapped with virtual corners (their weights on
    //  them over 1e-6): those outside the hull of the control points, and
    //  those inside it in elements that reach across it (the graph of a
    //  thin domain such as a wedge has many)
    std::size_t nOutside = 0;

    //- Number of points located
    std::size_t size() const
    {
        return nVerts ? vertices.size()/nVerts : 0;
    }
};


/*---------------------------------------------------------------------------*\
                           Struct share Declaration
\*---------------------------------------------------------------------------*/

//- A processor's share of the graph of all control points (a distributed
//  graph): the elements of the whole graph that hold its points, built
//  from the control points near them, grown until no control point is
//  inside the circumsphere of any of those elements (exact, with CGAL's
//  symbolic perturbation: the whole graph is unique, so they are its
//  elements, vertex for vertex)
struct share
{
    //- The processor's points (dim coordinates each)
    const double* points = nullptr;
    std::size_t nPoints = 0;

    //- Also the elements around every vertex of those elements, so that
    //  the rotation-aware map's gradient fits see all their neighbours
    bool stars = false;

    //- The control points on the hull of all (sorted, as hullPoints): the
    //  virtual corners' fit, which a share cannot tell alone; nullptr:
    //  found here from all of them
    const std::vector<int>* hull = nullptr;

    //- Out: the location of the points, growths of the control subset,
    //  and the elements certified (circumspheres tested)
    pointWeights located;
    int nGrowths = 0;
    std::size_t nCertified = 0;
};


/*---------------------------------------------------------------------------*\
                           Class graph Declaration
\*---------------------------------------------------------------------------*/

class graph
{
public:

    //- The CGAL side, opaque here (delaunayGraphCGAL.C)
    class impl;


private:

    // Private data

        //- The CGAL triangulation and the flat element list
        std::unique_ptr<impl> impl_;

        //- The gradient fit's per-vertex inverse moments (fitMoments),
        //  and the groups they were made for
        mutable std::vector<double> fitMoments_;
        mutable std::vector<int> fitGroups_;


public:

    // Constructors

        //- Build the Delaunay graph of nPoints control points in dim = 2
        //  or 3 dimensions; with a target, triangulated at the points
        //  nudged a hair towards it (weights and positions stay those of
        //  the points). Throws error for fewer than dim + 1 distinct points
        //  or points that do not span dim dimensions. hull: the control
        //  points the virtual corners' fit takes (sorted), if not those on
        //  the hull of these points
        graph
        (
            int dim,
            const double* points,
            std::size_t nPoints,
            const double* target = nullptr,
            const std::vector<int>* hull = nullptr
        );

        //- A processor's share (share) of the Delaunay graph of the
        //  nPoints control points (all of them, in the whole graph's
        //  numbering; those outside the share are no vertices), nudged
        //  towards target if given; the share's points located in it
        graph
        (
            int dim,
            const double* points,
            std::size_t nPoints,
            const double* target,
            share& s
        );

        //- A patch of base (patchGraph): its elements and those of other,
        //  a graph of the same control points at another configuration,
        //  whose points are numbered after base's (elements, points); each
        //  part moves its points to the control points y as it would alone
        //  (allPoints). Reports itself nudged (a patch is not re-built
        //  nudged: its points are at two configurations). base must
        //  outlive it; locate throws. otherControls: the control points
        //  (indices) other is of, if a subset
        graph
        (
            const graph& base,
            std::unique_ptr<graph> other,
            const std::vector<int>& otherControls = std::vector<int>()
        );

        //- No copy construct
        graph(const graph&) = delete;

        //- No copy assignment
        void operator=(const graph&) = delete;


    //- Destructor
    ~graph();


    // Member Functions

        //- Spatial dimension
        int dim() const;

        //- Number of control points given
        std::size_t nControlPoints() const;

        //- Whether triangulated nudged towards a target
        bool nudged() const;

        //- Number of graph vertices from control points (distinct ones)
        std::size_t nVertices() const;

        //- Number of graph elements (triangles or tetrahedra)
        std::size_t nElements() const;

        //- Number of elements flat to round-off
        std::size_t nFlatElements() const;

        //- Elements as point indices (virtual corners numbered after the
        //  control points), dim + 1 per element, each positively oriented
        //  at the build positions
        const std::vector<int>& elements() const;

        //- Positions at build: control points, then virtual corners
        const std::vector<double>& points() const;

        //- Positions of all graph points with the control points at y:
        //  y, then the virtual corners moved with the hull's affine fit.
        //  With gradient (dim*dim, row-major): that fit's displacement
        //  gradient
        std::vector<double> allPoints
        (
            const double* y,
            double* gradient = nullptr
        ) const;

        //- The control point graph point i moves with: i itself, the one
        //  a patch's copy is of, or -1 for a virtual corner
        int controlOf(std::size_t i) const;

        //- The number of base's points and elements of a patch (the first
        //  of its other graph's), else 0
        std::size_t patchPointStart() const;
        std::size_t patchElementStart() const;

        //- Graph neighbours of every graph point (control points, then
        //  virtual corners), CSR: those of point i are
        //  neighbours()[neighbourStart()[i] .. neighbourStart()[i + 1]).
        //  Made on first use.
        const std::vector<int>& neighbourStart() const;
        const std::vector<int>& neighbours() const;

        //- What the gradient fit (fitGradients) takes from the build
        //  positions alone, per control point: the inverse moments of its
        //  same-group and of all its neighbours on their spans, the
        //  projector onto the same-group span, whether that spans every
        //  direction. Made on first use for the given groups (nullptr:
        //  one group), so that a fit per step costs a pass over the
        //  neighbours and no eigen-decomposition.
        const std::vector<double>& fitMoments(const int* groups) const;

        //- Locate n points (dim coordinates each) and store their elements
        //  and weights. Walks from the previous point's element over the
        //  points in spatial-sort order.
        void locate
        (
            const double* points,
            std::size_t n,
            pointWeights& result
        ) const;

        //- Free CGAL's triangulation, which only locate needs (the flat
        //  elements serve everything else): about 80 bytes an element.
        //  locate throws error after it
        void releaseTriangulation();

        //- Number of elements that are not positively oriented with the
        //  control points at the given positions (exact predicate); those
        //  flat to round-off at build only when significantly inverted.
        //  With located points: only the elements that hold some.
        std::size_t nInverted
        (
            const double* controlPoints,
            const pointWeights* located = nullptr
        ) const;

        //- The elements nInverted counts, in order
        std::vector<std::size_t> invertedElements
        (
            const double* controlPoints,
            const pointWeights* located
        ) const;

        //- An element nInverted would count, nElements() if none: element
        //  first is tried first (the one found last time: an inverted
        //  graph is then known to be inverted at the cost of one element);
        //  the others on threads OpenMP threads (the same element)
        std::size_t firstInverted
        (
            const double* controlPoints,
            const pointWeights* located,
            std::size_t first,
            int threads = 1
        ) const;


private:

    // Private Member Functions

        //- The occupancy of located, checked against this graph
        const std::vector<char>* occupiedOf
        (
            const pointWeights* located,
            const char* caller
        ) const;
};


/*---------------------------------------------------------------------------*\
                          Class motionStats Declaration
\*---------------------------------------------------------------------------*/

//- What one motion did, for the log
struct motionStats
{
    //- Number of sub-steps (1: the motion was valid as it was)
    int nSubSteps = 0;

    //- Halvings forced because the result was rejected
    int nRejected = 0;

    //- Results of the barycentric map rejected and then accepted with the
    //  rotation-aware map (mapping::type::adaptive)
    int nRotationAware = 0;

    //- Deepest halving level reached
    int maxLevel = 0;

    //- Graphs built (rebuilds at intermediate configurations)
    int nGraphBuilds = 0;

    //- Points mapped with virtual corners, largest over the graphs used
    std::size_t nOutside = 0;

    //- Seconds spent building graphs, locating points, mapping (with the
    //  graph's orientation checks), in the accept hook (the mesh check)
    //  and on the near-wall blend (its set-up and fits)
    double buildTime = 0;
    double locateTime = 0;
    double mapTime = 0;
    double checkTime = 0;
    double blendTime = 0;

    //- Seconds spent gathering the control points' positions over the
    //  processors of a decomposed run (every processor all of them)
    double gatherTime = 0;
};


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

//- Whether the simplex of dim + 1 points (dim coordinates each) is
//  positively oriented (exact predicate)
bool positivelyOriented(int dim, const double* simplex);

//- The points (indices into x, dim coordinates each) on the boundary of
//  the convex hull of those given (every one on a facet, not only its
//  corners), sorted: the hull a graph of them fits its virtual corners'
//  motion to. All of them if they do not span dim dimensions
std::vector<int> hullPoints
(
    int dim,
    const double* x,
    const std::vector<int>& indices
);

//- disp[p] += sum_j w_pj (y[v_pj] - x[v_pj]) for every point located in w,
//  with x the graph's build positions and y its positions with the control
//  points at Y: the per-step map, a gather and a weighted sum
void mapIncrement
(
    const graph& g,
    const pointWeights& w,
    const double* Y,
    double* disp
);

//- A check of a motion's result (the points' displacements, dim per
//  point): false rejects it, e.g. a mesh whose cells it would invert.
//  single: the location of the points, if the result is one map of one
//  graph whose elements that hold points all stay positive (a cell whose
//  points are in one element then moves by one positive affine map and
//  needs no check), else nullptr
typedef std::function<bool(const double* disp, const pointWeights* single)>
    acceptFunction;

//- Combines flags (an OR) over the processors of a decomposed run: the
//  elements of a graph every processor holds whole that hold points
//  (pointWeights::occupied), or control points wanted, so that all decide
//  alike
typedef std::function<void(std::vector<char>& flags)> combineFunction;

//- What every graph a motion builds shares: the control points its
//  virtual corners' fit takes, and the processors of a decomposed run
//  (all empty in a serial run). With a replicated graph (every processor
//  the whole) they combine its occupancy; with a distributed one (each its
//  share) they add up the inverted elements each finds
struct buildOptions
{
    //- The control points the virtual corners' fit takes (sorted: those
    //  on the hull of the control points as first given, hullPoints);
    //  nullptr: each graph's own hull
    const std::vector<int>* hull = nullptr;

    //- Each processor holds its share of every graph (share), not all
    bool distributed = false;

    //- Its shares hold the stars of their vertices (share::stars)
    bool stars = false;

    //- This processor and how many there are
    int rank = 0;
    int nRanks = 1;

    //- OR of flags over the processors (combineFunction)
    combineFunction combine;

    //- Sum of a count over the processors
    std::function<std::size_t(std::size_t)> sum;

    //- Every processor's list, concatenated in processor order, on every
    //  processor
    std::function<void(std::vector<int>&)> gather;

    //- A count of inverted elements, of every processor's if distributed
    std::size_t total(const std::size_t n) const
    {
        return distributed && sum ? sum(n) : n;
    }

    //- The combination of a replicated graph's occupancy (nothing to
    //  combine in a distributed graph's, whose elements are its own)
    void combineOccupied(std::vector<char>& occupied) const
    {
        if (combine && !distributed) combine(occupied);
    }
};

//- The control points on the hull of all nc control points x, as
//  hullPoints, computed by the processors together: each takes the hull of
//  its block of them (a point on the hull of all is on its block's), and
//  every one the hull of the union of those gathered
std::vector<int> hullPoints
(
    int dim,
    const double* x,
    std::size_t nc,
    const buildOptions& options
);

//- How mesh points follow the control points
struct mapping
{
    //- The map
    enum class type
    {
        //- The paper's barycentric map, d = sum_k l_k d_k
        barycentric,

        //- The rotation-aware map, d = sum_k l_k [d_k + G_k (x - x_k)],
        //  with G_k the displacement gradient fitted at vertex k
        //  (fitGradients) and x, x_k the point and the vertex at the
        //  graph's build configuration
        rotationAware,

        //- The barycentric map; a result that the accept hook rejects is
        //  mapped again, at the same number of sub-steps, with the
        //  rotation-aware map before the step is halved. A motion the
        //  paper's map carries is unchanged to the bit; one whose cells it
        //  would fold (a body turning inside a fan of thin layers) takes
        //  the map that turns the cells beside the body with it. Without
        //  an accept hook it is the barycentric map.
        adaptive
    };

    type kind = type::barycentric;

    //- Group of each control point (e.g. its patch), for the fit; empty:
    //  one group
    std::vector<int> groups;

    //- OpenMP threads of the rotation-aware map's loops (the gradient
    //  fits, the points): each result one thread's, the same bits on any
    //  number
    int threads = 1;

    //- Whether points are mapped with fitted gradients
    bool rotationAware() const
    {
        return kind == type::rotationAware;
    }
};

//- Displacement gradient G_i (dim*dim per graph point, row-major,
//  G[a][b] = d d_a/d x_b) of every graph point for the control points at
//  Y, relative to the graph's build configuration X. G_i minimises
//  sum_j |(d_j - d_i) - G (x_j - x_i)|^2/|x_j - x_i|^2 over the graph
//  neighbours j of i in i's group (groups[i]; nullptr: one group); the
//  directions these do not span are completed by the same fit over all
//  neighbours. Virtual corners take the hull fit's gradient. Exact for an
//  affine motion, exactly zero for zero motion (fitted from displacement
//  differences), R - I on a body moving rigidly whose same-group
//  neighbours span the space. On threads OpenMP threads (the same bits)
std::vector<double> fitGradients
(
    const graph& g,
    const double* Y,
    const int* groups = nullptr,
    int threads = 1
);

//- The map of m: disp[p] += d(P_p) for every point located in w, P the
//  points at the graph's build configuration (rotation-aware only)
void mapIncrement
(
    const graph& g,
    const pointWeights& w,
    const double* Y,
    const double* P,
    double* disp,
    const mapping& m
);

//- The optional callbacks of a motion
struct motionHooks
{
    acceptFunction accept;
    buildOptions options;
};

//- Build the graph of nc control points X (triangulated nudged towards
//  target, if given) and locate the n points P in it; the times go to
//  stats. In a decomposed run (options) the occupancy of a replicated graph
//  is combined; a distributed one is the share of P
std::unique_ptr<graph> buildAndLocate
(
    int dim,
    const double* X,
    std::size_t nc,
    const double* P,
    std::size_t n,
    pointWeights& w,
    motionStats& stats,
    const double* target = nullptr,
    const buildOptions& options = buildOptions()
);

//- The local repair of graph g where its elements `elements` (those that
//  hold points of w and invert at a target: invertedElements) invert: the
//  points of w in them located anew, at their positions P (dim each, every
//  point of w: the configuration of X), in a graph of the nc control
//  points at X. Returns the patch (graph(g, other)) and sets wPatched: w
//  with those points in the other graph's elements, the repaired elements
//  no longer occupied, and which: the points re-located. In a decomposed
//  run every processor repairs its points of the same elements (told by
//  the combined occupancy; in a distributed graph each its own). The
//  other graph is the same on every processor (the control points it
//  takes combined); the times go to stats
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
    const buildOptions& options = buildOptions()
);

//- A motion to be made: n points P located (w) in graph g at its build
//  configuration, the control points moving to Y
struct motion
{
    motion
    (
        const graph& g,
        const pointWeights& w,
        const double* Y,
        const double* P,
        std::size_t n
    )
    :
        g(g), w(w), Y(Y), P(P), n(n)
    {}

    const graph& g;
    const pointWeights& w;
    const double* Y;
    const double* P;
    std::size_t n;

    //- Halvings of the step allowed (2^maxLevels sub-steps)
    int maxLevels = 6;

    //- The accept decision and the processors' combination
    motionHooks hooks;

    //- The map
    mapping map;

    //- The caller has found that no element of g that holds points
    //  inverts at Y (g.nInverted(Y, &w) is 0): not computed again
    bool validAtY = false;
};

//- How an accepted motion was reached
enum class motionPath
{
    //- One map of the graph, whose occupied elements stay positive (with
    //  the map asked for)
    singleMap,

    //- Sub-steps (the graph rebuilt at intermediate configurations), or
    //  one map of the graph rebuilt nudged towards Y
    subSteps,

    //- The rotation-aware map, the barycentric one having been rejected
    //  (mapping::type::adaptive)
    rotationAware
};

//- An accepted motion
struct motionResult
{
    //- The points' displacements (dim per point): the start's plus the
    //  motion's
    std::vector<double> disp;

    //- How it was reached
    motionPath path = motionPath::singleMap;
};

//- Make motion mv, from the points' displacements disp0 (dim per point).
//  Where an element of a graph that holds points would invert, the graph
//  is first rebuilt nudged towards Y, then the step is halved: the graph
//  moves to the midway configuration, is rebuilt there, the points are
//  located anew and the rest is done from there, up to maxLevels halvings.
//  If hooks.accept rejects the result, the motion is done again (first,
//  with the adaptive map, with the rotation-aware map at the same
//  halvings) with one more forced halving, up to maxLevels. Throws error if
//  the motion cannot be made valid. In a decomposed run (hooks.options) w
//  must hold the occupancy combined over the processors if the graph is
//  replicated; the graphs built here are of the same kind, and the
//  inverted elements counted over all. With the rotation-aware map the
//  gradients are fitted on each graph used, relative to its build
//  configuration, and hooks.accept gets no single location (the map is
//  not affine inside an element).
motionResult move(const motion& mv, const double* disp0, motionStats& stats);


} // End namespace delaunayGraph

#endif

// ************************************************************************* //
