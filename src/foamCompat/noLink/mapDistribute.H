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
    Foundation stand-in for ESI's mapDistribute: the Foundation renamed it
    distributionMap (version 9), the same constructor from a globalIndex
    and the elements wanted, and the same distribute.

    On the include path of the Foundation's family only (Make/options); in
    a folder named noLink, so never linked into lnInclude (ESI builds never
    see it).

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_mapDistribute_H
#define foamCompat_mapDistribute_H

#include "distributionMap.H"

namespace Foam
{
    typedef distributionMap mapDistribute;
}

#endif

// ************************************************************************* //
