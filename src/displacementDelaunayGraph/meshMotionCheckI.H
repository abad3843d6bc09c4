/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | delaunayGraphMotion
   \\    /   O peration     |
    \\  /    A nd           | Delaunay graph mapping for OpenFOAM
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of delaunayGraphMotion, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

Description
    meshMotionCheck's inline functions used by more than one of its source
    files: the topology's lookups, the margin test and the four-point test
    of a cell. Included by those source files only (meshMotionCheck.H
    does not include it).

\*---------------------------------------------------------------------------*/

#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace meshMotionCheckTools
{

//- The average of a face's n points, as makeFaceCentresAndAreas sums them
template<class FaceType>
inline point vertexAverage
(
    const FaceType& f,
    const label n,
    const pointField& p
)
{
    point c = p[f[0]];
    for (label pi = 1; pi < n; ++pi)
    {
        c += p[f[pi]];
    }
    c /= n;
    return c;
}

} // End namespace meshMotionCheckTools
} // End namespace Foam


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::label Foam::meshMotionCheck::otherCell
(
    const label facei,
    const label celli
) const
{
    return owner_[facei] == celli ? neighbour_[facei] : owner_[facei];
}


inline bool Foam::meshMotionCheck::neighboursIn
(
    const label celli,
    const bitSet& cells
) const
{
    const label e = cellFaceStart_[celli + 1];
    for (label k = cellFaceStart_[celli]; k < e; ++k)
    {
        const label other = otherCell(cellFaces_[k], celli);
        if (other >= 0 && !cells.test(other))
        {
            return false;
        }
    }
    return true;
}


inline bool Foam::meshMotionCheck::neighboursFast
(
    const label celli,
    const pointField& p,
    const bitSet* cells
) const
{
    if (!cells)
    {
        return true;
    }
    const label e = cellFaceStart_[celli + 1];
    for (label k = cellFaceStart_[celli]; k < e; ++k)
    {
        const label other = otherCell(cellFaces_[k], celli);
        if
        (
            other >= 0
         && !cells->test(other)
         && !fastValid(p, tetPoints_.cdata() + 4*cellTet_[other])
        )
        {
            return false;
        }
    }
    return true;
}


inline Foam::scalar Foam::meshMotionCheck::allowedResidual
(
    const label i,
    const scalar pMax
) const
{
    const vector& tau = marginTau_[i];
    const scalar P = pMax + tau.z();
    return marginEps_[i] - tau.x()*std::sqrt(P) - tau.y()*P;
}


inline bool Foam::meshMotionCheck::marginValid
(
    const pointField& p,
    const label i
) const
{
    // The residual of the cell's points from refPoints_ to p after a rigid
    // motion, against the allowed one: the translation of its first point,
    // else with the turn of its frame (its first three points)
    if (!(marginEps_[i] > 0))
    {
        return false;
    }
    const label* pts = marginPoints_.cdata() + marginPointStart_[i];
    const label np = marginPointStart_[i + 1] - marginPointStart_[i];
    const pointField& X = refPoints_;
    const point& x0 = X[pts[0]];
    const point& y0 = p[pts[0]];

    // The residual allowed: at coordinates up to 2 marginPref_ (the
    // reference's largest) as computed, else at the cell's
    scalar e = marginE_[i];
    const scalar y0Max = cmptMax(cmptMag(y0));
    if (!(y0Max <= 2*marginPref_))
    {
        e = allowedResidual(i, y0Max);
    }
    if (!(e > 0))
    {
        return false;
    }

    // At rest or moved without turning: the displacements' differences
    const scalar e2 = e*e;
    {
        const vector d0 = y0 - x0;
        label k = 1;
        while (k < np && magSqr((p[pts[k]] - X[pts[k]]) - d0) <= e2)
        {
            ++k;
        }
        if (k == np)
        {
            return true;
        }
    }

    // Orthonormal frames (rows) of the three points at the reference and
    // now; R = FY^T FX
    tensor F[2];
    const point* Q[2][3] =
    {
        {&x0, &X[pts[1]], &X[pts[2]]},
        {&y0, &p[pts[1]], &p[pts[2]]}
    };
    for (label s = 0; s < 2; ++s)
    {
        vector t1 = *Q[s][1] - *Q[s][0];
        const scalar l1 = mag(t1);
        if (!(l1 > 0))
        {
            return false;
        }
        t1 /= l1;
        vector t2 = *Q[s][2] - *Q[s][0];
        t2 -= (t2 & t1)*t1;
        const scalar l2 = mag(t2);
        if (!(l2 > 0))
        {
            return false;
        }
        t2 /= l2;
        F[s] = tensor(t1, t2, t1 ^ t2);
    }
    const tensor R = F[1].T() & F[0];

    for (label k = 1; k < np; ++k)
    {
        const vector r = (p[pts[k]] - y0) - (R & (X[pts[k]] - x0));
        if (!(magSqr(r) <= e2))
        {
            return false;
        }
    }
    return true;
}


inline bool Foam::meshMotionCheck::fastValid
(
    const pointField& p,
    const label* tet
)
{
    // 6V against the longest edge L: q = 6V/L^3 > 1e-3 and
    // q^2 > 1e4 eps P/L make every sign of checkMeshMotion's formulae
    // certain for a tetrahedron (see the class description). NaN fails.
    const point& a = p[tet[0]];
    const vector e1 = p[tet[1]] - a;
    const vector e2 = p[tet[2]] - a;
    const vector e3 = p[tet[3]] - a;
    const scalar det = e1 & (e2 ^ e3);
    if (!(det > 0))
    {
        return false;
    }
    const scalar L2 = max
    (
        max(max(magSqr(e1), magSqr(e2)), max(magSqr(e3), magSqr(e2 - e1))),
        max(magSqr(e3 - e1), magSqr(e3 - e2))
    );
    const scalar L = std::sqrt(L2);
    const scalar P = cmptMax(cmptMag(a)) + L;
    return
        L > 1e-30
     && det > 1e-3*L2*L
     && sqr(det) > 1e4*std::numeric_limits<double>::epsilon()*P*sqr(L2)*L;
}


// ************************************************************************* //
