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
    point at the graph's build configuration) at distance d: W's points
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
    least-squares fit (to round-off, treated as zero) and is not blended:
    the blend changes nothing for zero motion, for rigid bodies and for an
    affine motion of the whole boundary. Plain C++, no CGAL, no OpenFOAM.

SourceFiles
    nearWall.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphNearWall_H
#define delaunayGraphNearWall_H

#include "delaunayGraph.H"

#include <vector>

namespace delaunayGraph
{

//- A uniform grid of points (a few a cell on a surface), for nearest
//  searches by rings of cells
struct pointGrid
{
    int dim = 3;

    //- Cell size, the points' lowest corner and extent, cells per axis
    double h = 1;
    double lo[3] = {0, 0, 0};
    double extent = 0;
    int n[3] = {1, 1, 1};

    //- The points of each cell (CSR)
    std::vector<int> cellStart;
    std::vector<int> items;

    //- Grid the np points X (dim each)
    void build(int dim, const double* X, std::size_t np);

    //- The cell of x, clamped to the grid, and its index
    long cellIndex(const double* x, int c[3]) const;
};


/*---------------------------------------------------------------------------*\
                          Class nearWall Declaration
\*---------------------------------------------------------------------------*/

class nearWall
{
    // Private Data

        int dim_;
        std::size_t nc_;

        //- Wall group of each control point (-1: none, e.g. an image)
        std::vector<int> groups_;

        //- Wall points (control indices) and their positions at build
        std::vector<int> walls_;
        std::vector<double> X_;

        //- The blended (point, wall) pairs: the point, its foot on the
        //  wall (a wall index), the distance and the blend's share
        std::vector<int> points_;
        std::vector<int> foot_;
        std::vector<double> dist_;
        std::vector<double> share_;

        //- Their positions relative to their feet, dim each
        std::vector<double> xRel_;

        //- Anchors: the voxels (a quarter of 3 sigma of their level) of
        //  each wall's points, each carrying a rigid fit of the wall's motion
        //  over 3 sigma. Its first wall point (the origin of its moments)
        //  and its members, CSR
        std::vector<int> anchorWall_;
        std::vector<int> memberStart_;
        std::vector<int> members_;

        //- Each anchor's static moments about its origin: sum 1, sum a,
        //  sum a a^T (a = X - origin)
        std::vector<double> anchorW_;
        std::vector<double> anchorSa_;
        std::vector<double> anchorSaa_;

        //- Each anchor's neighbour anchors within 3 sigma (CSR), with the
        //  weights of their centroids
        std::vector<int> nbrStart_;
        std::vector<int> nbr_;
        std::vector<double> nbrWeight_;

        //- Each blended point's anchors (CSR) and their weights: a
        //  partition of unity over the anchors of the two levels around
        //  its sigma, interpolated between them
        std::vector<int> blendStart_;
        std::vector<int> blendAnchor_;
        std::vector<double> blendWeight_;

        //- Grid of the wall points
        pointGrid grid_;

        double scale_;


    // Private Member Functions

        //- The k (at most 3) nearest points of wall g to x, other than
        //  the wall point exclude: their squared distances (ascending) and
        //  wall indices; how many there are
        int nearest
        (
            const double* x,
            const int g,
            const int k,
            const int exclude,
            double d2[3],
            int j[3]
        ) const;



public:

    // Constructors

        //- From the graph's control points at build (nc, dim each), their
        //  wall groups (-1: not blended), the control points of the walls
        //  of other motions (a flag each, or nullptr: none), the n mesh
        //  points P located in w
        nearWall
        (
            int dim,
            const double* X,
            std::size_t nc,
            const int* groups,
            const char* obstacles,
            const pointWeights& w,
            const double* P,
            std::size_t n,
            double scale = 2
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

        //- Number of (point, wall) pairs blended
        std::size_t size() const
        {
            return points_.size();
        }

        //- The blend for control points at Y (nc, dim each): for each
        //  point, its share (added to share, n) and the walls' rigid
        //  motions of it by their shares (added to target, n points, dim
        //  each), as displacements from the build configuration plus
        //  disp0 (the points' there, or nullptr: zero). The blended
        //  displacement is (1 - share) times the graph's plus target.
        //  False (nothing added) where no wall's motion has a residual.
        bool apply
        (
            const double* Y,
            const double* disp0,
            double* target,
            double* share
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraph

#endif

// ************************************************************************* //
