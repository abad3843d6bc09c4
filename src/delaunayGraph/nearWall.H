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
    The near-wall blend: points near a wall whose motion is not affine
    follow the wall's local rigid motion, faded into the graph's map by the
    graph's own weights.

    Any map that combines the control points' displacements convexly keeps
    the cells above a wall that moves along one direction (a terrain's
    floor raised vertically) aligned with that direction, and the cells
    beside its slopes as skewed as the slopes are steep. An elastic solver
    (displacementSBRStress) instead moves the first layers rigidly with the
    floor beneath them: they turn with the floor's local slope.

    Each wall's (control group's) motion is split into its affine
    least-squares fit and a residual r. For a mesh point x and each wall W
    it has a weight on, with foot f (W's nearest point at the graph's build
    configuration) at distance d, the residual of W's points around f,
    weighted over a radius of 3 sigma (sigma = scale d), gives a rigid
    motion (R, c, t) (Horn's quaternion fit; c the weighted centroid, t the
    weighted mean residual). The point's displacement gains

        lambda_W (R (x - c) + c + t - x  -  sum_k l_k r_k)

    with lambda_W the point's barycentric weight on W's vertices and
    sum_k l_k r_k W's residual as the graph maps it. The fits are made at
    anchors (voxels a quarter of the radius wide, on levels of sigma a
    factor sqrt(2) apart) and interpolated to the point.

    A wall moving affinely (rigidly) has r = 0 to round-off, treated as
    zero: the blend adds nothing, for zero motion and for an affine motion
    of the whole boundary in particular. Plain C++, no CGAL, no OpenFOAM.

SourceFiles
    nearWall.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphNearWall_H
#define delaunayGraphNearWall_H

#include "delaunayGraph.H"

#include <vector>

namespace delaunayGraph
{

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
        //  wall (a wall index), the distance and the point's weight on
        //  that wall
        std::vector<int> points_;
        std::vector<int> foot_;
        std::vector<double> dist_;
        std::vector<double> lambda_;

        //- Their positions relative to their feet, dim each
        std::vector<double> xRel_;

        //- Anchors: the voxels (a quarter of 3 sigma of their level) of
        //  each wall's points, each carrying a rigid fit of the residual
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

        //- Uniform grid of the wall points, cell size h_
        double h_ = 0;
        double lo_[3] = {0, 0, 0};
        int n_[3] = {1, 1, 1};
        std::vector<int> cellStart_;
        std::vector<int> cellWalls_;

        double scale_;


    // Private Member Functions

        long cellIndex(const double* x, int c[3]) const;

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
        //  wall groups (-1: not a wall), the n mesh points P located in w
        nearWall
        (
            int dim,
            const double* X,
            std::size_t nc,
            const int* groups,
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

        //- Add the blend to disp (n points, dim each; increments from the
        //  build configuration) for control points at Y; the points' weights
        //  w as at construction. False (disp untouched) where no wall's
        //  motion has a residual.
        bool apply
        (
            const double* Y,
            const pointWeights& w,
            double* disp
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraph

#endif

// ************************************************************************* //
