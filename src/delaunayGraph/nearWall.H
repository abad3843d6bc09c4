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

Class
    delaunayGraph::nearWall

Description
    The near-wall blend: points near a wall that deforms follow the wall's
    local rigid motion, faded into the graph's map by the graph's own
    weights.

    Any map that combines the control points' displacements convexly keeps
    the cells above a wall that moves along one direction (a terrain's
    floor raised vertically) aligned with that direction, and the cells
    beside its slopes as skewed as the slopes are steep. An elastic solver
    (displacementSBRStress) instead moves the first layers rigidly with the
    floor beneath them: they turn with the floor's local slope.

    For a mesh point x and each wall W (control group) that it has a
    weight on and whose motion is not affine, with foot f (W's nearest
    point at the blend's build configuration: that of the graph it is made
    with, kept for the graphs built after it) at distance d: W's points
    around f, weighted over a radius of 3 sigma (sigma = scale d, at least
    0.6 of W's spacing there), give a rigid motion (R, c, t) of their
    displacements (Horn's quaternion fit; c the weighted centroid, t the
    weighted mean displacement). The point's displacement is

        (1 - s) u  +  s (R (x - c) + c + t - x)

    with u the graph's map and s, the blend's share, the square of the
    point's barycentric weight on W's vertices, faded to zero where a wall
    of another motion (a fixed or rigid patch's control points, not a
    sliding one's) is nearer than 3 d: there W's local motion is not the
    motion beside it (a wing's root on a fixed body). A point with weights
    on two such walls takes both shares. The fits are made at anchors
    (voxels a quarter of the radius wide, on levels of sigma a factor
    sqrt(2) apart) and interpolated to the point.

    A wall moving affinely (rigidly) has no residual from its affine
    least-squares fit (to round-off, or below 1e-4 of its displacement:
    treated as zero) and is not blended: the blend changes nothing for
    zero motion, for rigid bodies and for an affine motion of the whole
    boundary. Plain C++, no CGAL, no OpenFOAM.

SourceFiles
    nearWall.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphNearWall_H
#define delaunayGraphNearWall_H

#include "delaunayGraph.H"

#include <functional>
#include <limits>
#include <vector>

namespace delaunayGraph
{

//- A k-d tree of points, for nearest searches whatever their spread (a
//  finely graded wing inside a far field)
class pointTree
{
    //- A node: its points (begin to end of the order), children (-1: a
    //  leaf) and bounding box
    struct node
    {
        int begin, end;
        int left, right;
        double lo[3], hi[3];
    };

    //- Squared distance from x to node i's box
    double boxDistance2(const double* x, const int i) const;

    int dim_ = 3;

    //- The points in the tree's order (dim each) and their indices
    std::vector<double> P_;
    std::vector<int> ids_;

    std::vector<node> nodes_;

    //- The order being split while building
    std::vector<int>* order_ = nullptr;

    //- The node of order_'s points from begin to end, split at medians
    int build(int begin, int end);

public:

    //- Of the points X (dim each) listed in ids (n of them)
    void build(int dim, const double* X, const int* ids, std::size_t n);

    //- Visit (index, squared distance) each point nearer x than sqrt(r2)
    template<class Visit>
    void within(const double* x, const double r2, const Visit& visit) const
    {
        if (nodes_.empty()) return;
        int stack[128];
        int top = 0;
        stack[top++] = 0;
        while (top)
        {
            const node& nd = nodes_[stack[--top]];
            if (boxDistance2(x, int(&nd - nodes_.data())) >= r2) continue;
            if (nd.left >= 0)
            {
                stack[top++] = nd.right;
                stack[top++] = nd.left;
                continue;
            }
            for (int i = nd.begin; i < nd.end; ++i)
            {
                double e2 = 0;
                for (int a = 0; a < dim_; ++a)
                {
                    const double e = x[a] - P_[dim_*i + a];
                    e2 += e*e;
                }
                if (e2 < r2) visit(ids_[i], e2);
            }
        }
    }

    //- Visit (index, squared distance) the points nearer x than the
    //  bound, nearer nodes first; visit returns the bound from then on
    //  (starting from max2, never larger): a search that narrows as it
    //  finds what it wants
    template<class Visit>
    void withinNarrowing
    (
        const double* x,
        double max2,
        const Visit& visit
    ) const
    {
        if (nodes_.empty()) return;
        struct pending
        {
            int node;
            double bound;
        };
        pending stack[128];
        int top = 0;
        stack[top++] = {0, boxDistance2(x, 0)};
        while (top)
        {
            const pending q = stack[--top];
            if (q.bound >= max2) continue;
            const node& nd = nodes_[q.node];
            if (nd.left >= 0)
            {
                const double bl = boxDistance2(x, nd.left);
                const double br = boxDistance2(x, nd.right);
                if (bl <= br)
                {
                    stack[top++] = {nd.right, br};
                    stack[top++] = {nd.left, bl};
                }
                else
                {
                    stack[top++] = {nd.left, bl};
                    stack[top++] = {nd.right, br};
                }
                continue;
            }
            for (int i = nd.begin; i < nd.end; ++i)
            {
                double e2 = 0;
                for (int a = 0; a < dim_; ++a)
                {
                    const double e = x[a] - P_[dim_*i + a];
                    e2 += e*e;
                }
                if (e2 < max2) max2 = visit(ids_[i], e2);
            }
        }
    }

    //- The k (at most 3) nearest points to x other than exclude, out to
    //  the distance sqrt(max2): their squared distances (ascending) and
    //  indices; how many there are
    int nearest
    (
        const double* x,
        const int k,
        const int exclude,
        double d2[3],
        int j[3],
        const double max2 = std::numeric_limits<double>::infinity()
    ) const;
};


/*---------------------------------------------------------------------------*\
                          Class nearWall Declaration
\*---------------------------------------------------------------------------*/

class nearWall
{
    // Private Data

        int dim_;

        //- Control points before it are the walls' own, those after it
        //  mirror images (fitted with their originals; whether a wall
        //  deforms is told by its own)
        std::size_t nOwn_;

        //- Wall group of each control point (-1: none, e.g. an image)
        std::vector<int> groups_;

        //- Wall points (control indices) and their positions at build
        std::vector<int> walls_;
        std::vector<double> X_;

        //- The blended (point, wall) pairs: the point, its foot on the
        //  wall (a wall index) and the blend's share
        std::vector<int> points_;
        std::vector<int> foot_;
        std::vector<double> share_;

        //- Their positions relative to their feet, dim each
        std::vector<double> xRel_;

        //- Their points' displacements at build, dim each (the blend's
        //  motions add to them): a blend outlives the graph it was made
        //  with
        std::vector<double> disp0_;

        //- Anchors: the voxels (a quarter of 3 sigma of their level) of
        //  each wall's points, each carrying a rigid fit of the wall's motion
        //  over 3 sigma: its first wall point (the origin of its moments)
        std::vector<int> anchorWall_;

        //- The anchors fitted (those a point uses) and the anchors their
        //  fits sum (each a slot of the moments made at each step), the
        //  others are of no use after the set-up
        std::vector<int> fitted_;
        std::vector<int> summed_;

        //- Each summed anchor's members (wall indices), CSR
        std::vector<int> memberStart_;
        std::vector<int> members_;

        //- Each fitted anchor's neighbours within 3 sigma (summed slots,
        //  CSR), with the weights of their centroids
        std::vector<int> nbrStart_;
        std::vector<int> nbr_;
        std::vector<double> nbrWeight_;

        //- Each fitted anchor's static moments (its neighbours' about its
        //  origin, by their weights: sum w, sum w a, sum w a a^T), made
        //  once
        std::vector<double> fitW_;
        std::vector<double> fitSa_;
        std::vector<double> fitSaa_;

        //- The feet's anchors at a level (fitted slots: a partition of
        //  unity over the anchors near the foot, CSR): the points of a
        //  foot share them, and their rigid motions combine into one
        //  affine map of the foot's points at each step
        std::vector<int> footLevelFoot_;
        std::vector<int> footLevelStart_;
        std::vector<int> footLevelAnchor_;
        std::vector<double> footLevelWeight_;

        //- Each blended point's two (foot, level) records, interpolated
        //  between the levels around its sigma (-1: none), and their
        //  weights
        std::vector<int> blendFootLevel_;
        std::vector<double> blendLevelWeight_;

        //- A tree of each wall group's points (wall indices), the walls'
        //  lowest corner, and their bounding box's centre (the origin of
        //  the moments summed each step)
        std::vector<pointTree> trees_;
        double lo_[3] = {0, 0, 0};
        double centre_[3] = {0, 0, 0};

        double scale_;

        //- Each step's work space (the slots' moments, the fits, the feet's
        //  maps: megabytes on a large case), kept from step to step
        mutable std::vector<double> slotWork_;
        mutable std::vector<double> fitsWork_;
        mutable std::vector<double> footMapWork_;


    // Private Member Functions

        //- apply() in Dim dimensions
        template<int Dim>
        bool applyDim
        (
            const double* Y,
            double* target,
            double* share,
            int threads
        ) const;


public:

    // Constructors

        //- From the graph's control points at build (nc, dim each; those
        //  from nOwn on mirror images), their wall groups (-1: not
        //  blended), the control points of the walls of other motions (a
        //  flag each, or nullptr: none), the n mesh points P located in w
        //  and their displacements disp0 (dim each, or nullptr: zero). The
        //  points' feet are found on threads OpenMP threads (the same
        //  blend whatever their number)
        nearWall
        (
            int dim,
            const double* X,
            std::size_t nc,
            std::size_t nOwn,
            const int* groups,
            const char* obstacles,
            const pointWeights& w,
            const double* P,
            std::size_t n,
            double scale = 2,
            const double* disp0 = nullptr,
            int threads = 1
        );


    // Member Functions

        //- Which groups' motion from X to Y (nc control points, dim each)
        //  has a residual: a flag per group. The blend needs only those
        //  walls (the others' groups given as -1)
        static std::vector<char> moving
        (
            int dim,
            const double* X,
            std::size_t nc,
            const int* groups,
            const double* Y
        );

        //- A list combined over the processors of a decomposed run,
        //  element by element, on every one
        typedef std::function<void(std::vector<double>&)> combineList;

        //- As moving, over the control points of all processors, each
        //  holding Y only at its own (own, sorted: every control point
        //  one processor's) and combining the fits' sums (sum) and
        //  extremes (max) with the others': the same fits from sums in
        //  another order, so the same flags but where a residual is within
        //  round-off of moving's tolerances. A reduction (sum and max are)
        static std::vector<char> moving
        (
            int dim,
            const double* X,
            std::size_t nc,
            const int* groups,
            const double* Y,
            const std::vector<int>& own,
            const combineList& sum,
            const combineList& max
        );

        //- Number of (point, wall) pairs blended
        std::size_t size() const
        {
            return points_.size();
        }

        //- The control points of the walls blended (apply reads Y at
        //  these alone)
        const std::vector<int>& walls() const
        {
            return walls_;
        }

        //- The blend for control points at Y (nc, dim each): for each
        //  point, its share (added to share, n) and the walls' rigid
        //  motions of it by their shares (added to target, n points, dim
        //  each), as displacements: from the build configuration, plus
        //  the points' disp0 there. Y may be any later configuration of
        //  the same control points, whatever graph maps them. The blended
        //  displacement is (1 - share) times the graph's plus target.
        //  False (nothing added) where no wall's motion has a residual.
        //  The anchors' sums and fits and the feet's maps run on threads
        //  OpenMP threads (each result is one thread's, summed in the
        //  same order: the same to the bit whatever their number)
        bool apply
        (
            const double* Y,
            double* target,
            double* share,
            int threads = 1
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraph

#endif

// ************************************************************************* //
