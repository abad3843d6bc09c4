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
    Foundation stand-in for ESI's flatOutput: a list on one line, N(a b c)

    On the include path of the Foundation's family only (Make/options); in
    a folder named noLink, so never linked into lnInclude (ESI builds never
    see it). A prototype for the port of issue #25: compiled syntax-only
    (bin/foamSyntaxCheck), not yet built or run.

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_FlatOutput_H
#define foamCompat_FlatOutput_H
#include "UList.H"
#include "Ostream.H"
namespace Foam
{
template<class T>
struct FlatOutputList { const UList<T>& list; };
template<class T>
inline FlatOutputList<T> flatOutput(const UList<T>& list) { return {list}; }
template<class T>
inline Ostream& operator<<(Ostream& os, const FlatOutputList<T>& f)
{
    // As ESI's: the size, then the list (N(a b c))
    os << f.list.size() << token::BEGIN_LIST;
    forAll(f.list, i) { if (i) os << token::SPACE; os << f.list[i]; }
    return os << token::END_LIST;
}
}
#endif

// ************************************************************************* //
