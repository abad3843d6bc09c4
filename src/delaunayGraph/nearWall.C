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

\*---------------------------------------------------------------------------*/

#include "nearWall.H"
#include "symmetricEigen.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace delaunayGraph
{

namespace
{

//- A wall whose residual stays below this fraction of its extent moves
//  affinely (a rigid body's fit leaves round-off): no blend, so that such
//  motions are mapped as without it, to the bit
constexpr double affineTolerance = 1e-9;

//- Voxels (anchors) per fit radius: the fits' weights are taken at the
//  voxels' centroids (SnakeRiverCanyon: 2 gives 34.3 degrees at worst, 3
//  28.6, 4 28.2)
constexpr int voxelsPerRadius = 4;

//- Affine least-squares fit of the displacements D of the points X (dim
//  each) listed in idx, and the residual written to r (same indexing as X)
void affineResidual
(
    int dim,
    const std::vector<int>& idx,
    const double* X,
    const double* D,
    double* r
)
{
    double c[3] = {0, 0, 0}, t[3] = {0, 0, 0};
    const double n = idx.size();
    for (const int i : idx)
    {
        for (int a = 0; a < dim; ++a)
        {
            c[a] += X[dim*i + a]/n;
            t[a] += D[dim*i + a]/n;
        }
    }
    double S[3][3] = {{0}}, Sd[3][3] = {{0}};
    for (const int i : idx)
    {
        for (int a = 0; a < dim; ++a)
        {
            const double xa = X[dim*i + a] - c[a];
            for (int b = 0; b < dim; ++b)
            {
                S[a][b] += xa*(X[dim*i + b] - c[b]);
                Sd[a][b] += xa*(D[dim*i + b] - t[b]);
            }
        }
    }

    // Pseudo-inverse of S: a flat wall leaves its normal direction out
    double V[3][3], l[3];
    double Sinv[3][3] = {{0}};
    if (dim == 3)
    {
        symmetricEigen<3>(S, V, l);
    }
    else
    {
        double S2[2][2] = {{S[0][0], S[0][1]}, {S[1][0], S[1][1]}};
        double V2[2][2], l2[2];
        symmetricEigen<2>(S2, V2, l2);
        for (int a = 0; a < 2; ++a)
        {
            l[a] = l2[a];
            for (int b = 0; b < 2; ++b) V[a][b] = V2[a][b];
        }
    }
    double lMax = 0;
    for (int a = 0; a < dim; ++a) lMax = std::max(lMax, l[a]);
    for (int k = 0; k < dim; ++k)
    {
        if (l[k] <= 1e-10*lMax) continue;
        for (int a = 0; a < dim; ++a)
        {
            for (int b = 0; b < dim; ++b) Sinv[a][b] += V[a][k]*V[b][k]/l[k];
        }
    }

    // G[b][a] = d D_b/d x_a = (Sinv Sd)[a][b]
    double G[3][3] = {{0}};
    for (int a = 0; a < dim; ++a)
    {
        for (int b = 0; b < dim; ++b)
        {
            for (int k = 0; k < dim; ++k) G[b][a] += Sinv[a][k]*Sd[k][b];
        }
    }
    for (const int i : idx)
    {
        for (int b = 0; b < dim; ++b)
        {
            double fit = t[b];
            for (int a = 0; a < dim; ++a)
            {
                fit += G[b][a]*(X[dim*i + a] - c[a]);
            }
            r[dim*i + b] = D[dim*i + b] - fit;
        }
    }
}


//- The residuals r (dim per point) of the points X with displacements D,
//  by the affine fit of each group (groups: one per point, -1 none); a
//  group's residual below affineTolerance of its extent is zero. Which
//  groups have one, if flags is given; whether any has.
bool groupResiduals
(
    int dim,
    const double* X,
    const double* D,
    const std::vector<int>& groups,
    double* r,
    std::vector<char>* flags = nullptr
)
{
    int nGroups = 0;
    for (const int g : groups) nGroups = std::max(nGroups, g + 1);
    std::vector<std::vector<int>> members(nGroups);
    for (std::size_t j = 0; j < groups.size(); ++j)
    {
        if (groups[j] >= 0) members[groups[j]].push_back(int(j));
    }
    if (flags) flags->assign(nGroups, 0);

    bool anyResidual = false;
    for (int g = 0; g < nGroups; ++g)
    {
        const std::vector<int>& idx = members[g];
        if (idx.size() < 2) continue;
        affineResidual(dim, idx, X, D, r);

        double lo[3], hi[3], rMax = 0;
        for (int a = 0; a < dim; ++a)
        {
            lo[a] = std::numeric_limits<double>::max();
            hi[a] = -lo[a];
        }
        for (const int j : idx)
        {
            for (int a = 0; a < dim; ++a)
            {
                lo[a] = std::min(lo[a], X[dim*j + a]);
                hi[a] = std::max(hi[a], X[dim*j + a]);
                rMax = std::max(rMax, std::abs(r[dim*j + a]));
            }
        }
        double extent = 0;
        for (int a = 0; a < dim; ++a) extent = std::max(extent, hi[a] - lo[a]);
        if (rMax <= affineTolerance*extent)
        {
            for (const int j : idx)
            {
                for (int a = 0; a < dim; ++a) r[dim*j + a] = 0;
            }
        }
        else
        {
            anyResidual = true;
            if (flags) (*flags)[g] = 1;
        }
    }
    return anyResidual;
}


//- The rotation R (dim x dim) best taking the centred a' onto b' from
//  their cross-covariance M[a][b] = sum w a'_a b'_b (Horn's quaternion)
void rigidRotation(int dim, const double M[3][3], double R[3][3])
{
    if (dim == 2)
    {
        const double th = std::atan2(M[0][1] - M[1][0], M[0][0] + M[1][1]);
        const double c = std::cos(th), s = std::sin(th);
        R[0][0] = c; R[0][1] = -s;
        R[1][0] = s; R[1][1] = c;
        return;
    }
    const double
        Sxx = M[0][0], Sxy = M[0][1], Sxz = M[0][2],
        Syx = M[1][0], Syy = M[1][1], Syz = M[1][2],
        Szx = M[2][0], Szy = M[2][1], Szz = M[2][2];
    double N[4][4] =
    {
        {Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx},
        {Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz},
        {Szx - Sxz, Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy},
        {Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz}
    };
    double V[4][4], l[4];
    symmetricEigen<4>(N, V, l);
    int k = 0;
    for (int j = 1; j < 4; ++j) if (l[j] > l[k]) k = j;
    const double w = V[0][k], x = V[1][k], y = V[2][k], z = V[3][k];
    R[0][0] = w*w + x*x - y*y - z*z;
    R[0][1] = 2*(x*y - w*z);
    R[0][2] = 2*(x*z + w*y);
    R[1][0] = 2*(x*y + w*z);
    R[1][1] = w*w - x*x + y*y - z*z;
    R[1][2] = 2*(y*z - w*x);
    R[2][0] = 2*(x*z - w*y);
    R[2][1] = 2*(y*z + w*x);
    R[2][2] = w*w - x*x - y*y + z*z;
}

inline double sqr(const double x)
{
    return x*x;
}


//- A voxel of a level and a wall group
typedef std::array<long, 4> voxelKey;

struct voxelHash
{
    std::size_t operator()(const voxelKey& k) const
    {
        std::size_t h = 1469598103934665603ULL;
        for (const long c : k)
        {
            h = (h ^ std::size_t(c))*1099511628211ULL;
        }
        return h;
    }
};


//- The k (at most 3) nearest points of the grid's (positions X) to x that
//  accept takes: their squared distances (ascending) and indices; how
//  many there are
template<class Accept>
int ringNearest
(
    const pointGrid& grid,
    const double* X,
    const double* x,
    const int k,
    const Accept& accept,
    double d2[3],
    int j[3]
)
{
    const int dim = grid.dim;
    int found = 0;
    int cp[3] = {0, 0, 0};
    grid.cellIndex(x, cp);
    const int maxRing = std::max(grid.n[0], std::max(grid.n[1], grid.n[2]));
    for (int ring = 0; ring <= maxRing; ++ring)
    {
        int r0[3] = {0, 0, 0}, r1[3] = {0, 0, 0};
        for (int a = 0; a < dim; ++a)
        {
            r0[a] = std::max(0, cp[a] - ring);
            r1[a] = std::min(grid.n[a] - 1, cp[a] + ring);
        }
        for (int i2 = r0[2]; i2 <= r1[2]; ++i2)
        for (int i1 = r0[1]; i1 <= r1[1]; ++i1)
        for (int i0 = r0[0]; i0 <= r1[0]; ++i0)
        {
            // The ring's shell only
            const int m = std::max
            (
                std::max(std::abs(i0 - cp[0]), std::abs(i1 - cp[1])),
                std::abs(i2 - cp[2])
            );
            if (m != ring) continue;
            const long c = i0 + long(grid.n[0])*(i1 + long(grid.n[1])*i2);
            for (int s = grid.cellStart[c]; s < grid.cellStart[c + 1]; ++s)
            {
                const int w = grid.items[s];
                if (!accept(w)) continue;
                double e2 = 0;
                for (int a = 0; a < dim; ++a)
                {
                    const double e = x[a] - X[dim*w + a];
                    e2 += e*e;
                }
                // Insert, ascending; a tie keeps the first found
                if (found == k && e2 >= d2[k - 1]) continue;
                int i = found < k ? found++ : k - 1;
                for (; i > 0 && d2[i - 1] > e2; --i)
                {
                    d2[i] = d2[i - 1];
                    j[i] = j[i - 1];
                }
                d2[i] = e2;
                j[i] = w;
            }
        }
        // Every point beyond this ring is farther than ring*h
        if (found == k && d2[k - 1] <= sqr(ring*grid.h)) break;
    }
    return found;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * pointGrid * * * * * * * * * * * * * * * * //

void pointGrid::build(const int d, const double* X, const std::size_t np)
{
    dim = d;
    double hi[3] = {0, 0, 0};
    for (int a = 0; a < dim; ++a)
    {
        lo[a] = np ? std::numeric_limits<double>::max() : 0;
        hi[a] = np ? -lo[a] : 0;
    }
    for (std::size_t j = 0; j < np; ++j)
    {
        for (int a = 0; a < dim; ++a)
        {
            lo[a] = std::min(lo[a], X[dim*j + a]);
            hi[a] = std::max(hi[a], X[dim*j + a]);
        }
    }
    extent = 0;
    for (int a = 0; a < dim; ++a) extent = std::max(extent, hi[a] - lo[a]);
    h = np ? extent*std::pow(4.0/np, 1.0/(dim - 1)) : 1;
    if (!(h > 0)) h = 1;
    long nCells = 1;
    for (;;)
    {
        nCells = 1;
        for (int a = 0; a < dim; ++a)
        {
            n[a] = std::max(1, int((hi[a] - lo[a])/h) + 1);
            nCells *= n[a];
        }
        if (nCells <= 8*long(np) + 64) break;
        h *= 1.5;
    }
    cellStart.assign(nCells + 1, 0);
    std::vector<long> cellOf(np);
    int c[3];
    for (std::size_t j = 0; j < np; ++j)
    {
        cellOf[j] = cellIndex(&X[dim*j], c);
        ++cellStart[cellOf[j] + 1];
    }
    for (long k = 0; k < nCells; ++k) cellStart[k + 1] += cellStart[k];
    items.resize(np);
    std::vector<int> fill(cellStart.begin(), cellStart.end() - 1);
    for (std::size_t j = 0; j < np; ++j)
    {
        items[fill[cellOf[j]]++] = int(j);
    }
}


long pointGrid::cellIndex(const double* x, int c[3]) const
{
    long k = 0, stride = 1;
    for (int a = 0; a < dim; ++a)
    {
        c[a] = std::min(n[a] - 1, std::max(0, int((x[a] - lo[a])/h)));
        k += stride*c[a];
        stride *= n[a];
    }
    return k;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

nearWall::nearWall
(
    int dim,
    const double* X,
    std::size_t nc,
    const int* groups,
    const char* obstacles,
    const pointWeights& w,
    const double* P,
    std::size_t n,
    double scale
)
:
    dim_(dim),
    nc_(nc),
    groups_(groups, groups + nc),
    scale_(scale)
{
    for (std::size_t i = 0; i < nc; ++i)
    {
        if (groups[i] >= 0)
        {
            walls_.push_back(int(i));
            X_.insert(X_.end(), X + dim*i, X + dim*(i + 1));
        }
    }
    const std::size_t nw = walls_.size();
    if (!nw) return;

    // The grid: a few wall points a cell on a wall (a surface in 3D)
    grid_.build(dim, X_.data(), nw);
    const double L = grid_.extent;

    // The walls that hold another motion (the fixed or rigidly moving
    // patches, not the sliding ones), whose nearness fades the blend out
    std::vector<double> obstacleX;
    for (std::size_t i = 0; obstacles && i < nc; ++i)
    {
        if (obstacles[i])
        {
            obstacleX.insert(obstacleX.end(), X + dim*i, X + dim*(i + 1));
        }
    }
    const std::size_t nObstacles = obstacleX.size()/dim;
    pointGrid obstacleGrid;
    obstacleGrid.build(dim, obstacleX.data(), nObstacles);

    // Each point, for each wall it has a weight on: that wall's nearest
    // point (ring search of the grid). A point between two walls follows
    // both, each by its weight, so that its motion is continuous where
    // the nearest wall changes
    const int nv = w.nVerts;
    for (std::size_t p = 0; p < n; ++p)
    {
        int pointGroups[4] = {-1, -1, -1, -1};
        int nGroups = 0;
        for (int k = 0; k < nv; ++k)
        {
            const int v = w.vertices[nv*p + k];
            if (v >= int(nc) || groups[v] < 0 || w.weights[nv*p + k] <= 0)
            {
                continue;
            }
            if
            (
                std::find(pointGroups, pointGroups + nGroups, groups[v])
             == pointGroups + nGroups
            )
            {
                pointGroups[nGroups++] = groups[v];
            }
        }

        const double* x = P + dim*p;
        for (int gi = 0; gi < nGroups; ++gi)
        {
            const int g = pointGroups[gi];
            double best2 = 0;
            int bestJ = -1;
            if (!nearest(x, g, 1, -1, &best2, &bestJ)) continue;
            if (bestJ < 0 || best2 == 0) continue;

            double lambda = 0;
            for (int k = 0; k < nv; ++k)
            {
                const int v = w.vertices[nv*p + k];
                if (v < int(nc) && groups[v] == g)
                {
                    lambda += w.weights[nv*p + k];
                }
            }

            // The blend's share: the weight squared (SnakeRiverCanyon's
            // lowest determinant 0.0230 with the weight, 0.0276 squared),
            // faded out where another wall is as near as this one (from
            // 3 times this distance down to it): there the wall's local
            // motion is not the motion beside it (a wing's root on a
            // fixed body)
            const double d = std::sqrt(best2);
            double share = lambda*lambda;
            if (nObstacles)
            {
                double o2 = 0;
                int oJ = -1;
                ringNearest
                (
                    obstacleGrid, obstacleX.data(), x, 1,
                    [](int) { return true; }, &o2, &oJ
                );
                const double t =
                    std::min(1.0, std::max(0.0, (std::sqrt(o2)/d - 1)/2));
                share *= t*t*(3 - 2*t);
            }
            if (share <= 0) continue;

            points_.push_back(int(p));
            foot_.push_back(bestJ);
            dist_.push_back(d);
            share_.push_back(share);
            for (int a = 0; a < dim; ++a)
            {
                xRel_.push_back(x[a] - X_[dim*bestJ + a]);
            }
        }
    }
    if (points_.empty()) return;

    // The levels of sigma, a factor sqrt(2) apart from 2^-20 of the walls'
    // extent: set by the walls alone, so that each processor of a
    // decomposed run has the serial run's levels
    const double sigma0 = L*std::pow(2.0, -20);
    const int nLevels = 2*(20 + 20);

    // A fit needs the wall around the foot, not the foot alone: sigma at
    // least the wall's local spacing (twice the mean distance from a foot
    // to its 3 nearest points of the same wall), so that the points of a
    // thin layer turn with the wall patch beneath them
    std::unordered_map<int, double> footSpacing;
    auto spacing = [&](const int f)
    {
        const auto it = footSpacing.find(f);
        if (it != footSpacing.end()) return it->second;
        const int g = groups[walls_[f]];
        const double* xf = &X_[dim*f];
        double near[3];
        int nearJ[3];
        const int nNearest = nearest(xf, g, 3, f, near, nearJ);
        double mean = 0;
        for (int i = 0; i < nNearest; ++i) mean += std::sqrt(near[i]);
        const double sp = nNearest ? 0.6*mean/nNearest : 0;
        footSpacing.emplace(f, sp);
        return sp;
    };

    std::vector<double> levelPos(points_.size());
    std::vector<char> used(nLevels + 1, 0);
    for (std::size_t q = 0; q < points_.size(); ++q)
    {
        const double sigma =
            std::max(scale_*dist_[q], spacing(foot_[q]));
        levelPos[q] =
            std::max
            (
                0.0,
                std::min(nLevels - 1.0, 2*std::log2(sigma/sigma0))
            );
        const int k = int(levelPos[q]);
        used[k] = used[k + 1] = 1;
    }

    // Per level: anchors by voxel (one a voxel and wall group), and a hash
    // of them by voxel to find a point's
    std::vector<std::vector<int>> pointAnchors(2*points_.size());
    std::vector<std::vector<double>> pointWeights(2*points_.size());
    memberStart_.assign(1, 0);
    nbrStart_.assign(1, 0);
    for (int k = 0; k <= nLevels; ++k)
    {
        if (!used[k]) continue;
        const double sigma = sigma0*std::pow(2.0, 0.5*k);
        const double R = 3*sigma, v = R/voxelsPerRadius;
        auto key = [&](const double* x, int g, int o0, int o1, int o2)
        {
            voxelKey c = {{0, 0, 0, g}};
            const int o[3] = {o0, o1, o2};
            for (int a = 0; a < dim; ++a)
            {
                c[a] = long(std::floor((x[a] - grid_.lo[a])/v)) + o[a];
            }
            return c;
        };
        std::unordered_map<voxelKey, int, voxelHash> voxelAnchor;
        const std::size_t first = anchorWall_.size();
        std::vector<std::vector<int>> levelMembers;
        for (std::size_t j = 0; j < nw; ++j)
        {
            const int g = groups[walls_[j]];
            const auto ins =
                voxelAnchor.emplace
                (
                    key(&X_[dim*j], g, 0, 0, 0), int(anchorWall_.size())
                );
            if (ins.second)
            {
                anchorWall_.push_back(int(j));
                levelMembers.emplace_back();
            }
            levelMembers[ins.first->second - first].push_back(int(j));
        }

        // The anchors' members and static moments
        for (std::size_t an = first; an < anchorWall_.size(); ++an)
        {
            const double* o = &X_[dim*anchorWall_[an]];
            double W = 0, Sa[3] = {0, 0, 0}, Saa[3][3] = {{0}};
            for (const int j : levelMembers[an - first])
            {
                members_.push_back(j);
                double a[3];
                for (int b = 0; b < dim; ++b) a[b] = X_[dim*j + b] - o[b];
                W += 1;
                for (int b = 0; b < dim; ++b)
                {
                    Sa[b] += a[b];
                    for (int e = 0; e < dim; ++e) Saa[b][e] += a[b]*a[e];
                }
            }
            memberStart_.push_back(int(members_.size()));
            anchorW_.push_back(W);
            for (int b = 0; b < dim; ++b)
            {
                anchorSa_.push_back(Sa[b]);
                for (int e = 0; e < dim; ++e) anchorSaa_.push_back(Saa[b][e]);
            }
        }

        std::vector<char> referenced(anchorWall_.size() - first, 0);

        // A point's anchors at this level: those within 2 voxels of its
        // foot, weighted by a compact bump (a partition of unity). Points
        // of one foot share them
        std::unordered_map<int, std::pair<int, int>> footAnchors;
        std::vector<int> cachedAnchors;
        std::vector<double> cachedWeights;
        for (std::size_t q = 0; q < points_.size(); ++q)
        {
            const int k0 = int(levelPos[q]);
            if (k != k0 && k != k0 + 1) continue;
            const double tau = levelPos[q] - k0;
            const double levelWeight = k == k0 ? 1 - tau : tau;
            if (levelWeight <= 0) continue;

            const int f = foot_[q];
            auto cached = footAnchors.find(f);
            if (cached == footAnchors.end())
            {
                const int g = groups[walls_[f]];
                const double* xf = &X_[dim*f];
                const int start = int(cachedAnchors.size());
                double sum = 0;
                const int r2 = dim == 3 ? 2 : 0;
                for (int o2 = -r2; o2 <= r2; ++o2)
                for (int o1 = -2; o1 <= 2; ++o1)
                for (int o0 = -2; o0 <= 2; ++o0)
                {
                    const auto it = voxelAnchor.find(key(xf, g, o0, o1, o2));
                    if (it == voxelAnchor.end()) continue;
                    const int j = anchorWall_[it->second];
                    double d2 = 0;
                    for (int a = 0; a < dim; ++a)
                    {
                        const double e = X_[dim*j + a] - xf[a];
                        d2 += e*e;
                    }
                    const double t = 1 - d2/(4*v*v);
                    if (t <= 0) continue;
                    cachedAnchors.push_back(it->second);
                    referenced[it->second - first] = 1;
                    cachedWeights.push_back(t*t);
                    sum += t*t;
                }
                for (std::size_t i = start; i < cachedWeights.size(); ++i)
                {
                    cachedWeights[i] /= sum;
                }
                cached =
                    footAnchors.emplace
                    (
                        f,
                        std::make_pair(start, int(cachedAnchors.size()))
                    ).first;
            }
            std::vector<int>& an = pointAnchors[2*q + (k - k0)];
            std::vector<double>& aw = pointWeights[2*q + (k - k0)];
            for (int i = cached->second.first; i < cached->second.second; ++i)
            {
                an.push_back(cachedAnchors[i]);
                aw.push_back(levelWeight*cachedWeights[i]);
            }
        }

        // The neighbours within R (their centroids), weighted, of each
        // anchor a point uses (the others' lists are empty)
        const int rv = voxelsPerRadius, rz = dim == 3 ? rv : 0;
        for (std::size_t an = first; an < anchorWall_.size(); ++an)
        {
            if (!referenced[an - first])
            {
                nbrStart_.push_back(int(nbr_.size()));
                continue;
            }
            const double* o = &X_[dim*anchorWall_[an]];
            const int g = groups[walls_[anchorWall_[an]]];
            for (int o2 = -rz; o2 <= rz; ++o2)
            for (int o1 = -rv; o1 <= rv; ++o1)
            for (int o0 = -rv; o0 <= rv; ++o0)
            {
                // Voxels wholly outside R (with a voxel's margin) skipped
                const double m0 = std::max(0, std::abs(o0) - 1);
                const double m1 = std::max(0, std::abs(o1) - 1);
                const double m2 = std::max(0, std::abs(o2) - 1);
                if ((m0*m0 + m1*m1 + m2*m2)*v*v >= R*R) continue;
                const auto it = voxelAnchor.find(key(o, g, o0, o1, o2));
                if (it == voxelAnchor.end()) continue;
                const int bn = it->second;
                const double* ob = &X_[dim*anchorWall_[bn]];
                double d2 = 0;
                for (int b = 0; b < dim; ++b)
                {
                    const double e =
                        ob[b] + anchorSa_[dim*bn + b]/anchorW_[bn] - o[b];
                    d2 += e*e;
                }
                if (d2 >= R*R) continue;
                const double t = 1 - d2/(R*R);
                nbr_.push_back(bn);
                nbrWeight_.push_back(t*t*t);
            }
            nbrStart_.push_back(int(nbr_.size()));
        }

    }
    blendStart_.assign(1, 0);
    for (std::size_t q = 0; q < points_.size(); ++q)
    {
        for (int l = 0; l < 2; ++l)
        {
            blendAnchor_.insert
            (
                blendAnchor_.end(),
                pointAnchors[2*q + l].begin(), pointAnchors[2*q + l].end()
            );
            blendWeight_.insert
            (
                blendWeight_.end(),
                pointWeights[2*q + l].begin(), pointWeights[2*q + l].end()
            );
        }
        blendStart_.push_back(int(blendAnchor_.size()));
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<char> nearWall::moving
(
    int dim,
    const double* X,
    std::size_t nc,
    const int* groups,
    const double* Y
)
{
    std::vector<double> D(dim*nc), r(dim*nc, 0.0);
    for (std::size_t i = 0; i < dim*nc; ++i) D[i] = Y[i] - X[i];
    std::vector<char> flags;
    groupResiduals
    (
        dim, X, D.data(), std::vector<int>(groups, groups + nc), r.data(),
        &flags
    );
    return flags;
}


int nearWall::nearest
(
    const double* x,
    const int g,
    const int k,
    const int exclude,
    double d2[3],
    int j[3]
) const
{
    return
        ringNearest
        (
            grid_, X_.data(), x, k,
            [&](const int w)
            {
                return w != exclude && groups_[walls_[w]] == g;
            },
            d2, j
        );
}


bool nearWall::apply
(
    const double* Y,
    const double* disp0,
    double* target,
    double* share
) const
{
    const int dim = dim_;
    const std::size_t nw = walls_.size();
    if (points_.empty()) return false;

    // The walls' motions, and which walls do not move affinely now (those
    // that do, at a neutral position for one, are not blended)
    std::vector<double> D(dim*nw), r(dim*nw, 0.0);
    std::vector<int> wallGroups(nw);
    for (std::size_t j = 0; j < nw; ++j)
    {
        for (int a = 0; a < dim; ++a)
        {
            D[dim*j + a] = Y[dim*walls_[j] + a] - X_[dim*j + a];
        }
        wallGroups[j] = groups_[walls_[j]];
    }
    std::vector<char> deforming;
    if (!groupResiduals(dim, X_.data(), D.data(), wallGroups, r.data(), &deforming))
    {
        return false;
    }

    // The rigid fit of the walls' motion at each anchor: rotation (dim x
    // dim), the weighted centroid relative to the anchor, the mean
    // displacement
    const std::size_t na = anchorWall_.size();
    const int np = dim*dim + 2*dim;
    std::vector<double> fits(np*na, 0.0);
    // The anchors' displacement moments about their origins
    std::vector<double> Sr(dim*na, 0.0), Sar(dim*dim*na, 0.0);
    for (std::size_t an = 0; an < na; ++an)
    {
        const double* o = &X_[dim*anchorWall_[an]];
        for (int s = memberStart_[an]; s < memberStart_[an + 1]; ++s)
        {
            const int j = members_[s];
            const double* Dj = &D[dim*j];
            for (int b = 0; b < dim; ++b)
            {
                const double a = X_[dim*j + b] - o[b];
                Sr[dim*an + b] += Dj[b];
                for (int e = 0; e < dim; ++e)
                {
                    Sar[dim*dim*an + dim*b + e] += a*Dj[e];
                }
            }
        }
    }

    for (std::size_t an = 0; an < na; ++an)
    {
        const double* o = &X_[dim*anchorWall_[an]];

        if (nbrStart_[an] == nbrStart_[an + 1]) continue;

        // The neighbours' moments moved to this anchor's origin
        double W = 0, Sa[3] = {0, 0, 0}, Sr0[3] = {0, 0, 0};
        double Saa[3][3] = {{0}}, Sar0[3][3] = {{0}};
        for (int s = nbrStart_[an]; s < nbrStart_[an + 1]; ++s)
        {
            const int bn = nbr_[s];
            const double om = nbrWeight_[s];
            const double Wb = anchorW_[bn];
            const double* Sab = &anchorSa_[dim*bn];
            const double* Saab = &anchorSaa_[dim*dim*bn];
            const double* Srb = &Sr[dim*bn];
            const double* Sarb = &Sar[dim*dim*bn];
            double dl[3];
            for (int b = 0; b < dim; ++b)
            {
                dl[b] = X_[dim*anchorWall_[bn] + b] - o[b];
            }
            W += om*Wb;
            for (int b = 0; b < dim; ++b)
            {
                Sa[b] += om*(Sab[b] + Wb*dl[b]);
                Sr0[b] += om*Srb[b];
                for (int e = 0; e < dim; ++e)
                {
                    Saa[b][e] +=
                        om
                       *(
                            Saab[dim*b + e] + Sab[b]*dl[e] + dl[b]*Sab[e]
                          + Wb*dl[b]*dl[e]
                        );
                    Sar0[b][e] += om*(Sarb[dim*b + e] + dl[b]*Srb[e]);
                }
            }
        }

        double ca[3], cr[3], M[3][3] = {{0}}, Rot[3][3];
        for (int b = 0; b < dim; ++b)
        {
            ca[b] = Sa[b]/W;
            cr[b] = Sr0[b]/W;
        }
        for (int b = 0; b < dim; ++b)
        {
            for (int e = 0; e < dim; ++e)
            {
                M[b][e] =
                    Saa[b][e] - W*ca[b]*ca[e] + Sar0[b][e] - W*ca[b]*cr[e];
            }
        }
        rigidRotation(dim, M, Rot);
        double* fit = &fits[np*an];
        for (int b = 0; b < dim; ++b)
        {
            for (int e = 0; e < dim; ++e) fit[dim*b + e] = Rot[b][e];
            fit[dim*dim + b] = ca[b];
            fit[dim*dim + dim + b] = cr[b];
        }
    }

    for (std::size_t q = 0; q < points_.size(); ++q)
    {
        const int f = foot_[q];
        if (!deforming[groups_[walls_[f]]]) continue;
        const int p = points_[q];

        // The anchors' rigid motions of x, interpolated
        double rigid[3] = {0, 0, 0};
        for (int s = blendStart_[q]; s < blendStart_[q + 1]; ++s)
        {
            const int an = blendAnchor_[s];
            const double* fit = &fits[np*an];
            const int ja = anchorWall_[an];
            double y[3];
            for (int b = 0; b < dim; ++b)
            {
                y[b] =
                    xRel_[dim*q + b] + (X_[dim*f + b] - X_[dim*ja + b])
                  - fit[dim*dim + b];
            }
            for (int b = 0; b < dim; ++b)
            {
                double m = fit[dim*dim + dim + b] - y[b];
                for (int e = 0; e < dim; ++e) m += fit[dim*b + e]*y[e];
                rigid[b] += blendWeight_[s]*m;
            }
        }
        for (int b = 0; b < dim; ++b)
        {
            target[dim*p + b] +=
                share_[q]*(rigid[b] + (disp0 ? disp0[dim*p + b] : 0));
        }
        share[p] += share_[q];
    }
    return true;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraph

// ************************************************************************* //
