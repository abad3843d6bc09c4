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

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

nearWall::nearWall
(
    int dim,
    const double* X,
    std::size_t nc,
    const int* groups,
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
    double hi[3] = {0, 0, 0};
    for (int a = 0; a < dim; ++a)
    {
        lo_[a] = std::numeric_limits<double>::max();
        hi[a] = -lo_[a];
    }
    for (std::size_t j = 0; j < nw; ++j)
    {
        for (int a = 0; a < dim; ++a)
        {
            lo_[a] = std::min(lo_[a], X_[dim*j + a]);
            hi[a] = std::max(hi[a], X_[dim*j + a]);
        }
    }
    double L = 0;
    for (int a = 0; a < dim; ++a) L = std::max(L, hi[a] - lo_[a]);
    h_ = L*std::pow(4.0/nw, 1.0/(dim - 1));
    long nCells = 1;
    for (;;)
    {
        nCells = 1;
        for (int a = 0; a < dim; ++a)
        {
            n_[a] = std::max(1, int((hi[a] - lo_[a])/h_) + 1);
            nCells *= n_[a];
        }
        if (nCells <= 8*long(nw) + 64) break;
        h_ *= 1.5;
    }
    cellStart_.assign(nCells + 1, 0);
    std::vector<long> cellOf(nw);
    int c[3];
    for (std::size_t j = 0; j < nw; ++j)
    {
        cellOf[j] = cellIndex(&X_[dim*j], c);
        ++cellStart_[cellOf[j] + 1];
    }
    for (long k = 0; k < nCells; ++k) cellStart_[k + 1] += cellStart_[k];
    cellWalls_.resize(nw);
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t j = 0; j < nw; ++j)
    {
        cellWalls_[fill[cellOf[j]]++] = int(j);
    }

    // Each point with a weight on a wall: its nearest wall point (ring
    // search of the grid)
    const int nv = w.nVerts;
    for (std::size_t p = 0; p < n; ++p)
    {
        double onWalls = 0;
        for (int k = 0; k < nv; ++k)
        {
            const int v = w.vertices[nv*p + k];
            if (v < int(nc) && groups[v] >= 0) onWalls += w.weights[nv*p + k];
        }
        if (onWalls <= 0) continue;

        const double* x = P + dim*p;
        int cp[3] = {0, 0, 0};
        cellIndex(x, cp);
        double best2 = std::numeric_limits<double>::max();
        int bestJ = -1;
        const int maxRing = std::max(n_[0], std::max(n_[1], n_[2]));
        for (int ring = 0; ring <= maxRing; ++ring)
        {
            int r0[3] = {0, 0, 0}, r1[3] = {0, 0, 0};
            for (int a = 0; a < dim; ++a)
            {
                r0[a] = std::max(0, cp[a] - ring);
                r1[a] = std::min(n_[a] - 1, cp[a] + ring);
            }
            for (int i2 = (dim == 3 ? r0[2] : 0); i2 <= (dim == 3 ? r1[2] : 0); ++i2)
            for (int i1 = r0[1]; i1 <= r1[1]; ++i1)
            for (int i0 = r0[0]; i0 <= r1[0]; ++i0)
            {
                // The ring's shell only
                const int m = std::max
                (
                    std::max(std::abs(i0 - cp[0]), std::abs(i1 - cp[1])),
                    dim == 3 ? std::abs(i2 - cp[2]) : 0
                );
                if (m != ring) continue;
                const long k = i0 + long(n_[0])*(i1 + long(n_[1])*i2);
                for (int s = cellStart_[k]; s < cellStart_[k + 1]; ++s)
                {
                    const int j = cellWalls_[s];
                    double d2 = 0;
                    for (int a = 0; a < dim; ++a)
                    {
                        const double e = x[a] - X_[dim*j + a];
                        d2 += e*e;
                    }
                    if (d2 < best2) { best2 = d2; bestJ = j; }
                }
            }
            if (bestJ >= 0 && std::sqrt(best2) <= ring*h_) break;
        }
        if (bestJ < 0 || best2 == 0) continue;

        const int g = groups[walls_[bestJ]];
        double lambda = 0;
        for (int k = 0; k < nv; ++k)
        {
            const int v = w.vertices[nv*p + k];
            if (v < int(nc) && groups[v] == g) lambda += w.weights[nv*p + k];
        }
        if (lambda <= 0) continue;

        points_.push_back(int(p));
        foot_.push_back(bestJ);
        dist_.push_back(std::sqrt(best2));
        lambda_.push_back(lambda);
        for (int a = 0; a < dim; ++a)
        {
            xRel_.push_back(x[a] - X_[dim*bestJ + a]);
        }
    }
    if (points_.empty()) return;

    // The levels of sigma, a factor sqrt(2) apart from 2^-20 of the walls'
    // extent: set by the walls alone, so that each processor of a
    // decomposed run has the serial run's levels
    const double sigma0 = L*std::pow(2.0, -20);
    const int nLevels = 2*(20 + 20);
    std::vector<double> levelPos(points_.size());
    std::vector<char> used(nLevels + 1, 0);
    for (std::size_t q = 0; q < points_.size(); ++q)
    {
        levelPos[q] =
            std::max
            (
                0.0,
                std::min(nLevels - 1.0, 2*std::log2(scale_*dist_[q]/sigma0))
            );
        const int k = int(levelPos[q]);
        used[k] = used[k + 1] = 1;
    }

    // Per level: anchors by voxel (one a voxel and wall group), and a hash
    // of them by voxel to find a point's
    std::vector<std::vector<int>> pointAnchors(2*points_.size());
    std::vector<std::vector<double>> pointWeights(2*points_.size());
    for (int k = 0; k <= nLevels; ++k)
    {
        if (!used[k]) continue;
        const double sigma = sigma0*std::pow(2.0, 0.5*k);
        const double R = 3*sigma, v = R/4;
        auto key = [&](const double* x, int g, int o0, int o1, int o2)
        {
            long c[3] = {0, 0, 0};
            const int o[3] = {o0, o1, o2};
            for (int a = 0; a < dim; ++a)
            {
                c[a] = long(std::floor((x[a] - lo_[a])/v)) + o[a];
            }
            // Wall groups and voxels folded into one key
            return
                ((c[0]*1000003L + c[1])*1000003L + c[2])*131L + g;
        };
        std::unordered_map<long, int> voxelAnchor;
        for (std::size_t j = 0; j < nw; ++j)
        {
            const int g = groups[walls_[j]];
            const long kv = key(&X_[dim*j], g, 0, 0, 0);
            if (voxelAnchor.emplace(kv, int(anchorWall_.size())).second)
            {
                anchorWall_.push_back(int(j));
                anchorRadius_.push_back(R);
            }
        }

        // A point's anchors at this level: those within 2 voxels of its
        // foot, weighted by a compact bump (a partition of unity)
        for (std::size_t q = 0; q < points_.size(); ++q)
        {
            const int k0 = int(levelPos[q]);
            if (k != k0 && k != k0 + 1) continue;
            const double tau = levelPos[q] - k0;
            const double levelWeight = k == k0 ? 1 - tau : tau;
            if (levelWeight <= 0) continue;

            const int f = foot_[q];
            const int g = groups[walls_[f]];
            const double* xf = &X_[dim*f];
            std::vector<int>& an = pointAnchors[2*q + (k - k0)];
            std::vector<double>& aw = pointWeights[2*q + (k - k0)];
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
                an.push_back(it->second);
                aw.push_back(t*t);
                sum += t*t;
            }
            for (double& wt : aw) wt *= levelWeight/sum;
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

long nearWall::cellIndex(const double* x, int c[3]) const
{
    long k = 0, stride = 1;
    for (int a = 0; a < dim_; ++a)
    {
        c[a] = std::min(n_[a] - 1, std::max(0, int((x[a] - lo_[a])/h_)));
        k += stride*c[a];
        stride *= n_[a];
    }
    return k;
}


template<class Func>
void nearWall::forWallsInBox(const double* x, double R, const Func& f) const
{
    int c0[3] = {0, 0, 0}, c1[3] = {0, 0, 0};
    double xlo[3], xhi[3];
    for (int a = 0; a < dim_; ++a)
    {
        xlo[a] = x[a] - R;
        xhi[a] = x[a] + R;
    }
    cellIndex(xlo, c0);
    cellIndex(xhi, c1);
    for (int i2 = c0[2]; i2 <= c1[2]; ++i2)
    for (int i1 = c0[1]; i1 <= c1[1]; ++i1)
    for (int i0 = c0[0]; i0 <= c1[0]; ++i0)
    {
        const long k = i0 + long(n_[0])*(i1 + long(n_[1])*i2);
        for (int s = cellStart_[k]; s < cellStart_[k + 1]; ++s)
        {
            f(cellWalls_[s]);
        }
    }
}


bool nearWall::apply
(
    const double* Y,
    const pointWeights& w,
    double* disp
) const
{
    const int dim = dim_;
    const std::size_t nw = walls_.size();
    if (points_.empty()) return false;

    // The walls' residuals, group by group
    std::vector<double> D(dim*nw), r(dim*nw, 0.0);
    int nGroups = 0;
    for (std::size_t j = 0; j < nw; ++j)
    {
        for (int a = 0; a < dim; ++a)
        {
            D[dim*j + a] = Y[dim*walls_[j] + a] - X_[dim*j + a];
        }
        nGroups = std::max(nGroups, groups_[walls_[j]] + 1);
    }
    std::vector<std::vector<int>> members(nGroups);
    for (std::size_t j = 0; j < nw; ++j)
    {
        members[groups_[walls_[j]]].push_back(int(j));
    }
    bool anyResidual = false;
    for (const auto& idx : members)
    {
        if (idx.size() < 2) continue;
        affineResidual(dim, idx, X_.data(), D.data(), r.data());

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
                lo[a] = std::min(lo[a], X_[dim*j + a]);
                hi[a] = std::max(hi[a], X_[dim*j + a]);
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
        }
    }
    if (!anyResidual) return false;

    // The residual of each control point (zero off the walls)
    std::vector<double> rc(dim*nc_, 0.0);
    for (std::size_t j = 0; j < nw; ++j)
    {
        for (int a = 0; a < dim; ++a) rc[dim*walls_[j] + a] = r[dim*j + a];
    }

    // The rigid fit of the residual at each anchor: rotation (dim x dim),
    // the weighted centroid relative to the anchor, the mean residual
    const std::size_t na = anchorWall_.size();
    const int np = dim*dim + 2*dim;
    std::vector<double> fits(np*na, 0.0);
    for (std::size_t an = 0; an < na; ++an)
    {
        const int f = anchorWall_[an];
        const int g = groups_[walls_[f]];
        const double R = anchorRadius_[an], R2 = R*R;
        const double* xf = &X_[dim*f];

        double W = 0, Sa[3] = {0, 0, 0}, Sr[3] = {0, 0, 0};
        double Saa[3][3] = {{0}}, Sar[3][3] = {{0}};
        forWallsInBox(xf, R, [&](const int j)
        {
            if (groups_[walls_[j]] != g) return;
            double a[3], d2 = 0;
            for (int b = 0; b < dim; ++b)
            {
                a[b] = X_[dim*j + b] - xf[b];
                d2 += a[b]*a[b];
            }
            if (d2 >= R2) return;
            const double t = 1 - d2/R2, om = t*t*t;
            const double* rj = &r[dim*j];
            W += om;
            for (int b = 0; b < dim; ++b)
            {
                Sa[b] += om*a[b];
                Sr[b] += om*rj[b];
                for (int e = 0; e < dim; ++e)
                {
                    Saa[b][e] += om*a[b]*a[e];
                    Sar[b][e] += om*a[b]*rj[e];
                }
            }
        });

        double* fit = &fits[np*an];
        double ca[3], cr[3], M[3][3] = {{0}}, Rot[3][3];
        for (int b = 0; b < dim; ++b)
        {
            ca[b] = Sa[b]/W;
            cr[b] = Sr[b]/W;
        }
        for (int b = 0; b < dim; ++b)
        {
            for (int e = 0; e < dim; ++e)
            {
                M[b][e] =
                    Saa[b][e] - W*ca[b]*ca[e] + Sar[b][e] - W*ca[b]*cr[e];
            }
        }
        rigidRotation(dim, M, Rot);
        for (int b = 0; b < dim; ++b)
        {
            for (int e = 0; e < dim; ++e) fit[dim*b + e] = Rot[b][e];
            fit[dim*dim + b] = ca[b];
            fit[dim*dim + dim + b] = cr[b];
        }
    }

    const int nv = w.nVerts;
    for (std::size_t q = 0; q < points_.size(); ++q)
    {
        const int f = foot_[q];
        const int g = groups_[walls_[f]];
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

        // Less the residual as the graph maps it
        for (int k = 0; k < nv; ++k)
        {
            const int v = w.vertices[nv*p + k];
            if (v >= int(nc_) || groups_[v] != g) continue;
            for (int b = 0; b < dim; ++b)
            {
                rigid[b] -= w.weights[nv*p + k]*rc[dim*v + b];
            }
        }
        for (int b = 0; b < dim; ++b)
        {
            disp[dim*p + b] += lambda_[q]*rigid[b];
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraph

// ************************************************************************* //
