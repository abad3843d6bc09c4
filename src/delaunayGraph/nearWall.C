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

#ifdef _OPENMP
#include <omp.h>
#endif

namespace delaunayGraph
{

namespace
{

//- A wall whose residual stays below this fraction of its extent moves
//  affinely (a rigid body's fit leaves round-off): no blend, so that such
//  motions are mapped as without it, to the bit
constexpr double affineTolerance = 1e-9;

//- Nor below this fraction of its largest displacement: a wall moving
//  rigidly but for noise is a rigid wall, and a rigid wall's blend pushes
//  the cells between it and a fixed wall rigidly into them (movingCone's
//  cone, graphUpdate everyStep: each step's translation fitted to 7e-7 of
//  itself, blended and refused by the check in 285 of 295 steps)
constexpr double motionTolerance = 1e-4;

//- Voxels (anchors) per fit radius: the fits' weights are taken at the
//  voxels' centroids (SnakeRiverCanyon: 2 gives 34.3 degrees at worst, 3
//  28.6, 4 28.2)
constexpr int voxelsPerRadius = 4;

//- The gradient G (G[b][a] = d D_b/d x_a) of the affine least-squares fit
//  from its moments about the centroid, S = sum (x - c)(x - c)^T and
//  Sd = sum (x - c)(D - t)^T: a flat wall leaves its normal direction out
//  (S's pseudo-inverse)
void affineGradient
(
    int dim,
    const double S[3][3],
    const double Sd[3][3],
    double G[3][3]
)
{
    double V[3][3], l[3];
    double Sinv[3][3] = {{0}};
    if (dim == 3)
    {
        double S3[3][3];
        for (int a = 0; a < 3; ++a)
        {
            for (int b = 0; b < 3; ++b) S3[a][b] = S[a][b];
        }
        symmetricEigen<3>(S3, V, l);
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

    // G[b][a] = (Sinv Sd)[a][b]
    for (int a = 0; a < dim; ++a)
    {
        for (int b = 0; b < dim; ++b)
        {
            G[b][a] = 0;
            for (int k = 0; k < dim; ++k) G[b][a] += Sinv[a][k]*Sd[k][b];
        }
    }
}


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

    double G[3][3] = {{0}};
    affineGradient(dim, S, Sd, G);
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


//- Whether a group's residual rMax counts (is not round-off or noise) for
//  a wall of that extent and largest displacement dMax
inline bool hasResidual(double rMax, double extent, double dMax)
{
    return !(rMax <= affineTolerance*extent || rMax <= motionTolerance*dMax);
}


//- The residuals r (dim per point) of the points X with displacements D,
//  by the affine fit of each group (groups: one per point, -1 none); a
//  group's residual below affineTolerance of its extent or
//  motionTolerance of its displacement is zero. Which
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

        double lo[3], hi[3], rMax = 0, dMax = 0;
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
                dMax = std::max(dMax, std::abs(D[dim*j + a]));
            }
        }
        double extent = 0;
        for (int a = 0; a < dim; ++a) extent = std::max(extent, hi[a] - lo[a]);
        if (!hasResidual(rMax, extent, dMax))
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


//- The unit eigenvector v of the traceless symmetric 4 x 4 N's largest
//  eigenvalue: the eigenvalue by Newton's method on the characteristic
//  polynomial from above (as Theobald's QCP; monotone, as the polynomial
//  is convex beyond it), v from the adjugate of N - l I, about 5 times
//  cheaper than Jacobi's sweeps. False where the eigenvalue is not well
//  separated from the others or v not accurate: Jacobi's then
bool largestEigenvector(const double N[4][4], double v[4])
{
    double N2[4][4];
    double p2 = 0, p3 = 0;
    for (int i = 0; i < 4; ++i)
    {
        for (int j = 0; j < 4; ++j)
        {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += N[i][k]*N[k][j];
            N2[i][j] = s;
        }
        p2 += N2[i][i];
    }
    for (int i = 0; i < 4; ++i)
    {
        for (int j = 0; j < 4; ++j) p3 += N2[i][j]*N[j][i];
    }
    if (!(p2 > 0)) return false;

    // det(N - l I) = l^4 + c2 l^2 + c1 l + c0 (trace 0), by its minors
    const double m01 = N[2][0]*N[3][1] - N[2][1]*N[3][0];
    const double m02 = N[2][0]*N[3][2] - N[2][2]*N[3][0];
    const double m03 = N[2][0]*N[3][3] - N[2][3]*N[3][0];
    const double m12 = N[2][1]*N[3][2] - N[2][2]*N[3][1];
    const double m13 = N[2][1]*N[3][3] - N[2][3]*N[3][1];
    const double m23 = N[2][2]*N[3][3] - N[2][3]*N[3][2];
    const double c0 =
        (N[0][0]*N[1][1] - N[0][1]*N[1][0])*m23
      - (N[0][0]*N[1][2] - N[0][2]*N[1][0])*m13
      + (N[0][0]*N[1][3] - N[0][3]*N[1][0])*m12
      + (N[0][1]*N[1][2] - N[0][2]*N[1][1])*m03
      - (N[0][1]*N[1][3] - N[0][3]*N[1][1])*m02
      + (N[0][2]*N[1][3] - N[0][3]*N[1][2])*m01;
    const double c2 = -p2/2, c1 = -p3/3;

    // From the bound of a traceless spectrum of squared norm p2
    const double scale = std::sqrt(0.75*p2);
    double l = scale;
    for (int it = 0; it < 60; ++it)
    {
        const double l2 = l*l;
        const double P = (l2 + c2)*l2 + c1*l + c0;
        const double dP = (4*l2 + 2*c2)*l + c1;
        if (!(dP > 0)) break;
        const double step = P/dP;
        l -= step;
        if (std::abs(step) <= 1e-15*scale) break;
    }

    // adj(N - l I) = -(the product of the other eigenvalues' gaps) v v^T:
    // the column of its largest diagonal entry (in size) is v, scaled
    double B[4][4];
    for (int i = 0; i < 4; ++i)
    {
        for (int j = 0; j < 4; ++j) B[i][j] = N[i][j] - (i == j)*l;
    }
    auto cofactor = [&B](const int r, const int c)
    {
        int rr[3], cc[3];
        for (int i = 0, n = 0; i < 4; ++i) if (i != r) rr[n++] = i;
        for (int j = 0, n = 0; j < 4; ++j) if (j != c) cc[n++] = j;
        const double d =
            B[rr[0]][cc[0]]
           *(B[rr[1]][cc[1]]*B[rr[2]][cc[2]] - B[rr[1]][cc[2]]*B[rr[2]][cc[1]])
          - B[rr[0]][cc[1]]
           *(B[rr[1]][cc[0]]*B[rr[2]][cc[2]] - B[rr[1]][cc[2]]*B[rr[2]][cc[0]])
          + B[rr[0]][cc[2]]
           *(B[rr[1]][cc[0]]*B[rr[2]][cc[1]] - B[rr[1]][cc[1]]*B[rr[2]][cc[0]]);
        return (r + c) % 2 ? -d : d;
    };
    double diag[4], gaps = 0;
    int jMax = 0;
    for (int j = 0; j < 4; ++j)
    {
        diag[j] = cofactor(j, j);
        gaps -= diag[j];
        if (diag[j] < diag[jMax]) jMax = j;
    }
    // The gaps' product against the spectrum's scale: a (near) double
    // eigenvalue (a wall's points about on a line) is Jacobi's
    if (!(gaps > 1e-6*scale*scale*scale)) return false;

    double norm2 = 0;
    for (int i = 0; i < 4; ++i)
    {
        v[i] = i == jMax ? diag[jMax] : cofactor(jMax, i);
        norm2 += v[i]*v[i];
    }
    const double inv = 1/std::sqrt(norm2);
    for (int i = 0; i < 4; ++i) v[i] *= inv;

    // The residual |N v - l v|, against the scale
    double r2 = 0;
    for (int i = 0; i < 4; ++i)
    {
        double r = -l*v[i];
        for (int j = 0; j < 4; ++j) r += N[i][j]*v[j];
        r2 += r*r;
    }
    return r2 <= 1e-24*scale*scale;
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
    double q[4];
    if (!largestEigenvector(N, q))
    {
        double V[4][4], l[4];
        symmetricEigen<4>(N, V, l);
        int k = 0;
        for (int j = 1; j < 4; ++j) if (l[j] > l[k]) k = j;
        for (int i = 0; i < 4; ++i) q[i] = V[i][k];
    }
    const double w = q[0], x = q[1], y = q[2], z = q[3];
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


} // End anonymous namespace


// * * * * * * * * * * * * * * * * pointTree * * * * * * * * * * * * * * * * //

void pointTree::build
(
    const int dim,
    const double* X,
    const int* ids,
    const std::size_t n
)
{
    dim_ = dim;
    nodes_.clear();
    P_.resize(dim*n);
    ids_.assign(ids, ids + n);
    for (std::size_t i = 0; i < n; ++i)
    {
        for (int a = 0; a < dim; ++a) P_[dim*i + a] = X[dim*ids[i] + a];
    }
    if (!n) return;

    // Split the order at medians, then put the points in it
    std::vector<int> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = int(i);
    order_ = &order;
    build(0, int(n));
    order_ = nullptr;
    std::vector<double> P(dim*n);
    std::vector<int> I(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        I[i] = ids_[order[i]];
        for (int a = 0; a < dim; ++a) P[dim*i + a] = P_[dim*order[i] + a];
    }
    P_.swap(P);
    ids_.swap(I);
}


int pointTree::build(const int begin, const int end)
{
    constexpr int leafSize = 8;
    std::vector<int>& order = *order_;
    const int me = int(nodes_.size());
    nodes_.push_back(node());
    node& nd = nodes_.back();
    nd.begin = begin;
    nd.end = end;
    nd.left = nd.right = -1;
    for (int a = 0; a < 3; ++a)
    {
        nd.lo[a] = a < dim_ ? std::numeric_limits<double>::max() : 0;
        nd.hi[a] = a < dim_ ? -nd.lo[a] : 0;
    }
    for (int i = begin; i < end; ++i)
    {
        for (int a = 0; a < dim_; ++a)
        {
            const double c = P_[dim_*order[i] + a];
            nd.lo[a] = std::min(nd.lo[a], c);
            nd.hi[a] = std::max(nd.hi[a], c);
        }
    }
    if (end - begin <= leafSize) return me;

    // Across the widest extent
    int axis = 0;
    for (int a = 1; a < dim_; ++a)
    {
        if (nd.hi[a] - nd.lo[a] > nd.hi[axis] - nd.lo[axis]) axis = a;
    }
    const int mid = begin + (end - begin)/2;
    std::nth_element
    (
        order.begin() + begin, order.begin() + mid, order.begin() + end,
        [&](const int a, const int b)
        {
            const double ca = P_[dim_*a + axis], cb = P_[dim_*b + axis];
            return ca < cb || (ca == cb && a < b);
        }
    );
    const int left = build(begin, mid);
    const int right = build(mid, end);
    nodes_[me].left = left;
    nodes_[me].right = right;
    return me;
}


double pointTree::boxDistance2(const double* x, const int i) const
{
    const node& nd = nodes_[i];
    double d2 = 0;
    for (int a = 0; a < dim_; ++a)
    {
        const double e =
            x[a] < nd.lo[a] ? nd.lo[a] - x[a]
          : x[a] > nd.hi[a] ? x[a] - nd.hi[a]
          : 0;
        d2 += e*e;
    }
    return d2;
}


int pointTree::nearest
(
    const double* x,
    const int k,
    const int exclude,
    double d2[3],
    int j[3],
    const double max2
) const
{
    int found = 0;
    if (nodes_.empty()) return 0;
    const int dim = dim_;
    struct pending
    {
        int node;
        double bound;
    };
    // Median splits: depth log2(n/8) + 1, each level one pending node more
    pending stack[128];
    int top = 0;
    stack[top++] = {0, boxDistance2(x, 0)};
    while (top)
    {
        const pending q = stack[--top];
        if (q.bound >= max2 || (found == k && q.bound >= d2[k - 1])) continue;
        const node& nd = nodes_[q.node];
        if (nd.left < 0)
        {
            for (int i = nd.begin; i < nd.end; ++i)
            {
                if (ids_[i] == exclude) continue;
                double e2 = 0;
                for (int a = 0; a < dim; ++a)
                {
                    const double e = x[a] - P_[dim*i + a];
                    e2 += e*e;
                }
                // Insert, ascending; a tie keeps the lower index
                if
                (
                    found == k
                 && (e2 > d2[k - 1] || (e2 == d2[k - 1] && ids_[i] > j[k - 1]))
                )
                {
                    continue;
                }
                int s = found < k ? found++ : k - 1;
                for
                (
                    ;
                    s > 0
                 && (d2[s - 1] > e2 || (d2[s - 1] == e2 && j[s - 1] > ids_[i]));
                    --s
                )
                {
                    d2[s] = d2[s - 1];
                    j[s] = j[s - 1];
                }
                d2[s] = e2;
                j[s] = ids_[i];
            }
            continue;
        }
        // The nearer child first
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
    }
    return found;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

nearWall::nearWall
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
    double scale,
    const double* disp0,
    const int threads
)
:
    dim_(dim),
    nOwn_(nOwn),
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

    // The walls' lowest corner and extent, and a tree of each group's
    double hi[3] = {0, 0, 0};
    for (int a = 0; a < dim; ++a)
    {
        lo_[a] = std::numeric_limits<double>::max();
        hi[a] = -lo_[a];
    }
    std::vector<std::vector<int>> groupWalls;
    for (std::size_t j = 0; j < nw; ++j)
    {
        for (int a = 0; a < dim; ++a)
        {
            lo_[a] = std::min(lo_[a], X_[dim*j + a]);
            hi[a] = std::max(hi[a], X_[dim*j + a]);
        }
        const int g = groups[walls_[j]];
        if (g >= int(groupWalls.size())) groupWalls.resize(g + 1);
        groupWalls[g].push_back(int(j));
    }
    double L = 0;
    for (int a = 0; a < dim; ++a)
    {
        L = std::max(L, hi[a] - lo_[a]);
        centre_[a] = 0.5*(lo_[a] + hi[a]);
    }
    trees_.resize(groupWalls.size());
    for (std::size_t g = 0; g < groupWalls.size(); ++g)
    {
        trees_[g].build
        (
            dim, X_.data(), groupWalls[g].data(), groupWalls[g].size()
        );
    }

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
    std::vector<int> obstacleIds(nObstacles);
    for (std::size_t i = 0; i < nObstacles; ++i) obstacleIds[i] = int(i);
    pointTree obstacleTree;
    obstacleTree.build(dim, obstacleX.data(), obstacleIds.data(), nObstacles);

    // Each point, for each wall it has a weight on: that wall's nearest
    // point (by the group's tree). A point between two walls follows
    // both, each by its weight, so that its motion is continuous where
    // the nearest wall changes. Each pair's distance from its wall sets
    // its fit's radius below. On threads, each a block of the points (a
    // static schedule) listing its pairs, the blocks then listed in the
    // threads' order: the serial lists whatever the threads
    struct pair
    {
        int point, foot;
        double dist, share;
    };
    std::vector<std::vector<pair>> threadPairs(std::max(threads, 1));
    const int nv = w.nVerts;
    #pragma omp parallel num_threads(threads)
    {
        #ifdef _OPENMP
        std::vector<pair>& pairs = threadPairs[omp_get_thread_num()];
        #else
        std::vector<pair>& pairs = threadPairs[0];
        #endif
        #pragma omp for schedule(static)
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
                if (!trees_[g].nearest(x, 1, -1, &best2, &bestJ)) continue;
                if (bestJ < 0 || best2 == 0) continue;

                // The nearest wall of another motion, searched only as far
                // as it matters: beyond 3 times the wall's distance the
                // share is not faded (3.0104 times: any o2 found beyond
                // that makes t = 1 exactly, as the nearest would). A wall
                // no nearer than it adds nothing
                double o2 = std::numeric_limits<double>::infinity();
                if (nObstacles)
                {
                    int oJ = -1;
                    obstacleTree.nearest(x, 1, -1, &o2, &oJ, 9.0625*best2);
                }
                if (best2 >= o2) continue;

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
                const double t =
                    std::min(1.0, std::max(0.0, (std::sqrt(o2)/d - 1)/2));
                const double share = lambda*lambda*t*t*(3 - 2*t);
                if (share <= 0) continue;

                pairs.push_back({int(p), bestJ, d, share});
            }
        }
    }
    std::vector<double> dist;
    for (const std::vector<pair>& pairs : threadPairs)
    {
        for (const pair& pr : pairs)
        {
            points_.push_back(pr.point);
            foot_.push_back(pr.foot);
            dist.push_back(pr.dist);
            share_.push_back(pr.share);
            for (int a = 0; a < dim; ++a)
            {
                xRel_.push_back(P[dim*pr.point + a] - X_[dim*pr.foot + a]);
                disp0_.push_back(disp0 ? disp0[dim*pr.point + a] : 0);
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
    // (each foot's once, on threads)
    std::vector<double> footSpacing(nw, -1);
    for (const int f : foot_) footSpacing[f] = 0;
    #pragma omp parallel for num_threads(threads) schedule(dynamic, 1024)
    for (std::size_t f = 0; f < nw; ++f)
    {
        if (footSpacing[f] < 0) continue;
        const int g = groups[walls_[f]];
        const double* xf = &X_[dim*f];
        double near[3];
        int nearJ[3];
        const int nNearest = trees_[g].nearest(xf, 3, int(f), near, nearJ);
        double mean = 0;
        for (int i = 0; i < nNearest; ++i) mean += std::sqrt(near[i]);
        footSpacing[f] = nNearest ? 0.6*mean/nNearest : 0;
    }

    std::vector<double> levelPos(points_.size());
    std::vector<char> used(nLevels + 1, 0);
    for (std::size_t q = 0; q < points_.size(); ++q)
    {
        const double sigma =
            std::max(scale_*dist[q], footSpacing[foot_[q]]);
        levelPos[q] =
            std::max
            (
                0.0,
                std::min(nLevels - 1.0, 2*std::log2(sigma/sigma0))
            );
        const int k = int(levelPos[q]);
        used[k] = used[k + 1] = 1;
    }

    // Per level: anchors by voxel (one a voxel and wall group, found by a
    // hash of the voxels), and trees of them to find a point's
    blendFootLevel_.assign(2*points_.size(), -1);
    blendLevelWeight_.assign(2*points_.size(), 0.0);
    footLevelStart_.assign(1, 0);
    memberStart_.assign(1, 0);
    nbrStart_.assign(1, 0);
    // Each anchor's static moments about its origin: sum 1, sum a, sum a
    // a^T (a = X - origin)
    std::vector<double> anchorW, anchorSa, anchorSaa;
    for (int k = 0; k <= nLevels; ++k)
    {
        if (!used[k]) continue;
        const double sigma = sigma0*std::pow(2.0, 0.5*k);
        const double R = 3*sigma, v = R/voxelsPerRadius;
        auto key = [&](const double* x, int g)
        {
            voxelKey c = {{0, 0, 0, g}};
            for (int a = 0; a < dim; ++a)
            {
                c[a] = long(std::floor((x[a] - lo_[a])/v));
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
                    key(&X_[dim*j], g), int(anchorWall_.size())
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
            anchorW.push_back(W);
            for (int b = 0; b < dim; ++b)
            {
                anchorSa.push_back(Sa[b]);
                for (int e = 0; e < dim; ++e) anchorSaa.push_back(Saa[b][e]);
            }
        }

        // Trees of the level's anchors by group: their origins (a foot's
        // anchors) and centroids (an anchor's neighbours)
        const std::size_t nLevel = anchorWall_.size() - first;
        std::vector<double> origins(dim*nLevel), centroids(dim*nLevel);
        std::vector<std::vector<int>> groupAnchors(trees_.size());
        for (std::size_t i = 0; i < nLevel; ++i)
        {
            const std::size_t an = first + i;
            const int j = anchorWall_[an];
            for (int b = 0; b < dim; ++b)
            {
                origins[dim*i + b] = X_[dim*j + b];
                centroids[dim*i + b] =
                    X_[dim*j + b] + anchorSa[dim*an + b]/anchorW[an];
            }
            groupAnchors[groups[walls_[j]]].push_back(int(i));
        }
        std::vector<pointTree> originTrees(trees_.size());
        std::vector<pointTree> centroidTrees(trees_.size());
        for (std::size_t g = 0; g < trees_.size(); ++g)
        {
            const std::vector<int>& ids = groupAnchors[g];
            originTrees[g].build(dim, origins.data(), ids.data(), ids.size());
            centroidTrees[g].build
            (
                dim, centroids.data(), ids.data(), ids.size()
            );
        }

        std::vector<char> referenced(nLevel, 0);

        // A point's anchors at this level: those within 2 voxels of its
        // foot, weighted by a compact bump (a partition of unity). Points
        // of one foot share them
        std::unordered_map<int, int> footLevel;
        for (std::size_t q = 0; q < points_.size(); ++q)
        {
            const int k0 = int(levelPos[q]);
            if (k != k0 && k != k0 + 1) continue;
            const double tau = levelPos[q] - k0;
            const double levelWeight = k == k0 ? 1 - tau : tau;
            if (levelWeight <= 0) continue;

            const int f = foot_[q];
            auto cached = footLevel.find(f);
            if (cached == footLevel.end())
            {
                const int g = groups[walls_[f]];
                const double* xf = &X_[dim*f];
                const std::size_t start = footLevelWeight_.size();
                double sum = 0;
                originTrees[g].within
                (
                    xf, 4*v*v,
                    [&](const int i, const double d2)
                    {
                        const double t = 1 - d2/(4*v*v);
                        if (t <= 0) return;
                        footLevelAnchor_.push_back(int(first) + i);
                        referenced[i] = 1;
                        footLevelWeight_.push_back(t*t);
                        sum += t*t;
                    }
                );
                for (std::size_t i = start; i < footLevelWeight_.size(); ++i)
                {
                    footLevelWeight_[i] /= sum;
                }
                footLevelFoot_.push_back(f);
                footLevelStart_.push_back(int(footLevelWeight_.size()));
                cached =
                    footLevel.emplace(f, int(footLevelFoot_.size()) - 1).first;
            }
            blendFootLevel_[2*q + (k - k0)] = cached->second;
            blendLevelWeight_[2*q + (k - k0)] = levelWeight;
        }

        // The neighbours within R (their centroids), weighted, of each
        // anchor a point uses (the others' lists are empty)
        for (std::size_t an = first; an < anchorWall_.size(); ++an)
        {
            if (!referenced[an - first])
            {
                nbrStart_.push_back(int(nbr_.size()));
                continue;
            }
            const double* o = &X_[dim*anchorWall_[an]];
            const int g = groups[walls_[anchorWall_[an]]];
            centroidTrees[g].within
            (
                o, R*R,
                [&](const int i, const double d2)
                {
                    const double t = 1 - d2/(R*R);
                    nbr_.push_back(int(first) + i);
                    nbrWeight_.push_back(t*t*t);
                }
            );
            nbrStart_.push_back(int(nbr_.size()));
        }
    }

    // The anchors fitted and those they sum, in slots; and the fits'
    // static moments: the neighbours' moments moved to each anchor's
    // origin (their displacements' each step are summed about the walls'
    // centre and the sum moved)
    const std::size_t na = anchorWall_.size();
    std::vector<int> fitSlot(na, -1), sumSlot(na, -1);
    std::vector<int> nbrStart(1, 0), nbr;
    nbr.reserve(nbr_.size());
    for (std::size_t an = 0; an < na; ++an)
    {
        if (nbrStart_[an] == nbrStart_[an + 1]) continue;
        fitSlot[an] = int(fitted_.size());
        fitted_.push_back(int(an));

        const double* o = &X_[dim*anchorWall_[an]];
        double W = 0, Sa[3] = {0, 0, 0}, Saa[3][3] = {{0}};
        for (int s = nbrStart_[an]; s < nbrStart_[an + 1]; ++s)
        {
            const int bn = nbr_[s];
            if (sumSlot[bn] < 0)
            {
                sumSlot[bn] = int(summed_.size());
                summed_.push_back(bn);
            }
            nbr.push_back(sumSlot[bn]);

            const double om = nbrWeight_[s];
            const double Wb = anchorW[bn];
            const double* Sab = &anchorSa[dim*bn];
            const double* Saab = &anchorSaa[dim*dim*bn];
            double dl[3];
            for (int b = 0; b < dim; ++b)
            {
                dl[b] = X_[dim*anchorWall_[bn] + b] - o[b];
            }
            W += om*Wb;
            for (int b = 0; b < dim; ++b)
            {
                Sa[b] += om*(Sab[b] + Wb*dl[b]);
                for (int e = 0; e < dim; ++e)
                {
                    Saa[b][e] +=
                        om
                       *(
                            Saab[dim*b + e] + Sab[b]*dl[e] + dl[b]*Sab[e]
                          + Wb*dl[b]*dl[e]
                        );
                }
            }
        }
        nbrStart.push_back(int(nbr.size()));
        fitW_.push_back(W);
        for (int b = 0; b < dim; ++b)
        {
            fitSa_.push_back(Sa[b]);
            for (int e = 0; e < dim; ++e) fitSaa_.push_back(Saa[b][e]);
        }
    }
    nbr_.swap(nbr);
    nbrStart_.swap(nbrStart);
    for (int& an : footLevelAnchor_) an = fitSlot[an];

    // The summed anchors' members
    std::vector<int> memberStart(1, 0), members;
    for (const int an : summed_)
    {
        members.insert
        (
            members.end(),
            members_.begin() + memberStart_[an],
            members_.begin() + memberStart_[an + 1]
        );
        memberStart.push_back(int(members.size()));
    }
    members_.swap(members);
    memberStart_.swap(memberStart);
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


std::vector<char> nearWall::moving
(
    int dim,
    const double* X,
    std::size_t nc,
    const int* groups,
    const double* Y,
    const std::vector<int>& own,
    const combineList& sum,
    const combineList& max
)
{
    // The groups: the same on every processor (the control set is)
    int nGroups = 0;
    for (std::size_t j = 0; j < nc; ++j)
    {
        nGroups = std::max(nGroups, groups[j] + 1);
    }
    std::vector<int> mine;
    for (const int j : own)
    {
        if (std::size_t(j) < nc && groups[j] >= 0) mine.push_back(j);
    }

    // The counts and the sums of x and D: the centroids
    const int n1 = 1 + 2*dim;
    std::vector<double> sums(n1*nGroups, 0.0);
    for (const int j : mine)
    {
        double* s = &sums[n1*groups[j]];
        s[0] += 1;
        for (int a = 0; a < dim; ++a)
        {
            s[1 + a] += X[dim*j + a];
            s[1 + dim + a] += Y[dim*j + a] - X[dim*j + a];
        }
    }
    sum(sums);
    std::vector<double> c(dim*nGroups, 0.0), t(dim*nGroups, 0.0);
    for (int g = 0; g < nGroups; ++g)
    {
        const double* s = &sums[n1*g];
        for (int a = 0; s[0] > 0 && a < dim; ++a)
        {
            c[dim*g + a] = s[1 + a]/s[0];
            t[dim*g + a] = s[1 + dim + a]/s[0];
        }
    }

    // The moments about them, the extents and the largest displacements
    const int n2 = 2*dim*dim, n3 = 2*dim + 1;
    std::vector<double> moments(n2*nGroups, 0.0);
    std::vector<double> extremes
    (
        n3*nGroups, -std::numeric_limits<double>::max()
    );
    for (const int j : mine)
    {
        const int g = groups[j];
        double* m = &moments[n2*g];
        double* e = &extremes[n3*g];
        for (int a = 0; a < dim; ++a)
        {
            const double xa = X[dim*j + a] - c[dim*g + a];
            for (int b = 0; b < dim; ++b)
            {
                const double db = Y[dim*j + b] - X[dim*j + b];
                m[dim*a + b] += xa*(X[dim*j + b] - c[dim*g + b]);
                m[dim*dim + dim*a + b] += xa*(db - t[dim*g + b]);
            }
            e[a] = std::max(e[a], -X[dim*j + a]);
            e[dim + a] = std::max(e[dim + a], X[dim*j + a]);
            e[2*dim] =
                std::max(e[2*dim], std::abs(Y[dim*j + a] - X[dim*j + a]));
        }
    }
    sum(moments);
    max(extremes);

    // Each group's fit, and its largest residual
    std::vector<double> G(9*nGroups, 0.0);
    for (int g = 0; g < nGroups; ++g)
    {
        double S[3][3] = {{0}}, Sd[3][3] = {{0}}, Gg[3][3] = {{0}};
        for (int a = 0; a < dim; ++a)
        {
            for (int b = 0; b < dim; ++b)
            {
                S[a][b] = moments[n2*g + dim*a + b];
                Sd[a][b] = moments[n2*g + dim*dim + dim*a + b];
            }
        }
        if (sums[n1*g] >= 2) affineGradient(dim, S, Sd, Gg);
        for (int a = 0; a < 3; ++a)
        {
            for (int b = 0; b < 3; ++b) G[9*g + 3*a + b] = Gg[a][b];
        }
    }
    std::vector<double> rMax(nGroups, 0.0);
    for (const int j : mine)
    {
        const int g = groups[j];
        for (int b = 0; b < dim; ++b)
        {
            double fit = t[dim*g + b];
            for (int a = 0; a < dim; ++a)
            {
                fit += G[9*g + 3*b + a]*(X[dim*j + a] - c[dim*g + a]);
            }
            rMax[g] = std::max
            (
                rMax[g], std::abs(Y[dim*j + b] - X[dim*j + b] - fit)
            );
        }
    }
    max(rMax);

    std::vector<char> flags(nGroups, 0);
    for (int g = 0; g < nGroups; ++g)
    {
        if (sums[n1*g] < 2) continue;
        double extent = 0;
        for (int a = 0; a < dim; ++a)
        {
            extent = std::max
            (
                extent,
                extremes[n3*g + dim + a] + extremes[n3*g + a]
            );
        }
        flags[g] = hasResidual(rMax[g], extent, extremes[n3*g + 2*dim]);
    }
    return flags;
}


bool nearWall::apply
(
    const double* Y,
    double* target,
    double* share,
    const int threads
) const
{
    return
        dim_ == 2
      ? applyDim<2>(Y, target, share, threads)
      : applyDim<3>(Y, target, share, threads);
}


template<int Dim>
bool nearWall::applyDim
(
    const double* Y,
    double* target,
    double* share,
    const int threads
) const
{
    // The dimension known to the compiler: the sums' loops unrolled and
    // kept in registers (the fits' sums over 1.4M neighbours a step on the
    // Table 1 case)
    constexpr int dim = Dim;
    const std::size_t nw = walls_.size();
    if (points_.empty()) return false;

    // The walls' motions, and which walls do not move affinely now (those
    // that do, at a neutral position for one, are not blended), by their
    // own points
    std::vector<double> D(dim*nw), r(dim*nw, 0.0);
    std::vector<int> wallGroups(nw);
    for (std::size_t j = 0; j < nw; ++j)
    {
        for (int a = 0; a < dim; ++a)
        {
            D[dim*j + a] = Y[dim*walls_[j] + a] - X_[dim*j + a];
        }
        wallGroups[j] =
            std::size_t(walls_[j]) < nOwn_ ? groups_[walls_[j]] : -1;
    }
    std::vector<char> deforming;
    if
    (
        !groupResiduals
        (
            dim, X_.data(), D.data(), wallGroups, r.data(), &deforming
        )
    )
    {
        return false;
    }

    // The rigid fit of the walls' motion at each anchor (rotation Rot, the
    // weighted centroid ca from the anchor's origin o, the mean
    // displacement cr), kept as the affine map it makes of a point x,
    // A (x - centre) + b: A = Rot - I, b = cr - A (o + ca - centre), which
    // the feet's maps sum as they are
    // An affine map's numbers (A, then b), a fit's and a foot's alike
    constexpr int nm = dim*dim + dim;
    const std::size_t nf = fitted_.size(), ns = summed_.size();
    std::vector<double>& fits = fitsWork_;
    fits.assign(nm*nf, 0.0);
    auto deformingAnchor = [&](const int an)
    {
        return bool(deforming[groups_[walls_[anchorWall_[an]]]]);
    };

    // The summed anchors' displacement moments about the walls' centre,
    // each slot's together (Sr, then Sar: one place a neighbour reads), so
    // that a fit sums its neighbours' as they are and moves the sum to its
    // origin once (a neighbour's own origin is not read). The price: the
    // moved sum's round-off relative to the walls' extent, not the fit's
    // radius (the Table 1 bending's points within 1e-13 of the motion of
    // the sums about each anchor's origin)
    constexpr int nS = dim + dim*dim;
    const double* c = centre_;
    std::vector<double>& S = slotWork_;
    S.assign(nS*ns, 0.0);
    // Each slot's, fit's and foot's result is one thread's, made in the
    // serial order; chunks handed out as threads finish (the anchors of
    // walls that do not deform are skipped). The slots in small chunks: the
    // coarse levels' few anchors, last, hold most of the members
    #pragma omp parallel for num_threads(threads) schedule(dynamic, 16)
    for (std::size_t sl = 0; sl < ns; ++sl)
    {
        if (!deformingAnchor(summed_[sl])) continue;
        // In registers, stored once: a slot's neighbours in S may be
        // another thread's
        double Sr[dim] = {}, Sar[dim*dim] = {};
        for (int s = memberStart_[sl]; s < memberStart_[sl + 1]; ++s)
        {
            const int j = members_[s];
            const double* Dj = &D[dim*j];
            for (int b = 0; b < dim; ++b)
            {
                const double a = X_[dim*j + b] - c[b];
                Sr[b] += Dj[b];
                for (int e = 0; e < dim; ++e)
                {
                    Sar[dim*b + e] += a*Dj[e];
                }
            }
        }
        std::copy(Sr, Sr + dim, &S[nS*sl]);
        std::copy(Sar, Sar + dim*dim, &S[nS*sl + dim]);
    }

    #pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
    for (std::size_t fs = 0; fs < nf; ++fs)
    {
        if (!deformingAnchor(fitted_[fs])) continue;
        const double* o = &X_[dim*anchorWall_[fitted_[fs]]];

        // The neighbours' moments about this anchor's origin: the static
        // ones made once, the displacements' summed about the centre and
        // moved
        const double W = fitW_[fs];
        double Sa[3] = {0, 0, 0}, Saa[3][3] = {{0}};
        for (int b = 0; b < dim; ++b)
        {
            Sa[b] = fitSa_[dim*fs + b];
            for (int e = 0; e < dim; ++e)
            {
                Saa[b][e] = fitSaa_[dim*dim*fs + dim*b + e];
            }
        }
        double Sr0[3] = {0, 0, 0}, Sar0[3][3] = {{0}};
        for (int s = nbrStart_[fs]; s < nbrStart_[fs + 1]; ++s)
        {
            const double om = nbrWeight_[s];
            const double* Srb = &S[nS*nbr_[s]];
            for (int b = 0; b < dim; ++b)
            {
                Sr0[b] += om*Srb[b];
                for (int e = 0; e < dim; ++e)
                {
                    Sar0[b][e] += om*Srb[dim + dim*b + e];
                }
            }
        }
        for (int b = 0; b < dim; ++b)
        {
            for (int e = 0; e < dim; ++e)
            {
                Sar0[b][e] -= (o[b] - c[b])*Sr0[e];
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
        double* fit = &fits[nm*fs];
        for (int b = 0; b < dim; ++b)
        {
            double m = cr[b];
            for (int e = 0; e < dim; ++e)
            {
                fit[dim*b + e] = Rot[b][e] - (b == e);
                m -= fit[dim*b + e]*(o[e] + ca[e] - c[e]);
            }
            fit[dim*dim + b] = m;
        }
    }

    // Each (foot, level)'s rigid motion of a point at xRel from the foot:
    // the anchors' maps combined, A xRel + b (A: dim x dim, b: dim), with
    // A the sum of theirs and b = A (X_f - centre) + the sum of theirs
    const std::size_t nfl = footLevelFoot_.size();
    std::vector<double>& footMaps = footMapWork_;
    footMaps.assign(nm*nfl, 0.0);
    #pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
    for (std::size_t fl = 0; fl < nfl; ++fl)
    {
        const int f = footLevelFoot_[fl];
        if (!deforming[groups_[walls_[f]]]) continue;
        // In registers, stored once (as the slots)
        double A[nm] = {};
        double* bf = A + dim*dim;
        for (int s = footLevelStart_[fl]; s < footLevelStart_[fl + 1]; ++s)
        {
            const double w = footLevelWeight_[s];
            const double* fit = &fits[nm*footLevelAnchor_[s]];
            for (int b = 0; b < nm; ++b) A[b] += w*fit[b];
        }
        for (int b = 0; b < dim; ++b)
        {
            for (int e = 0; e < dim; ++e)
            {
                bf[b] += A[dim*b + e]*(X_[dim*f + e] - c[e]);
            }
        }
        std::copy(A, A + nm, &footMaps[nm*fl]);
    }

    // A point of two walls adds both: one thread
    for (std::size_t q = 0; q < points_.size(); ++q)
    {
        const int f = foot_[q];
        if (!deforming[groups_[walls_[f]]]) continue;
        const int p = points_[q];

        // The feet's maps of x at its two levels, interpolated
        const double* xRel = &xRel_[dim*q];
        double rigid[3] = {0, 0, 0};
        for (int l = 0; l < 2; ++l)
        {
            const int fl = blendFootLevel_[2*q + l];
            if (fl < 0) continue;
            const double lw = blendLevelWeight_[2*q + l];
            const double* A = &footMaps[nm*fl];
            for (int b = 0; b < dim; ++b)
            {
                double m = A[dim*dim + b];
                for (int e = 0; e < dim; ++e) m += A[dim*b + e]*xRel[e];
                rigid[b] += lw*m;
            }
        }
        for (int b = 0; b < dim; ++b)
        {
            target[dim*p + b] += share_[q]*(rigid[b] + disp0_[dim*q + b]);
        }
        share[p] += share_[q];
    }
    return true;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace delaunayGraph

// ************************************************************************* //
