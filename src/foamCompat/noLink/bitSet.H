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
    Foundation stand-in for ESI's bitSet, on PackedBoolList.

    On the include path of the Foundation's family only (Make/options); in
    a folder named noLink, so never linked into lnInclude (ESI builds never
    see it). A prototype for the port of issue #25: compiled syntax-only
    (bin/foamSyntaxCheck), not yet built or run.

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_bitSet_H
#define foamCompat_bitSet_H
#include "PackedBoolList.H"
namespace Foam
{
class bitSet : public PackedBoolList
{
public:
    using PackedBoolList::PackedBoolList;
    bitSet() = default;
    bool test(const label i) const { return i >= 0 && i < size() && get(i); }
    bool any() const { return count() > 0; }
    bool none() const { return count() == 0; }
    labelList toc() const { return used(); }
};
}
#endif

// ************************************************************************* //
