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
    Foundation stand-in for ESI's Enum (names of an enumeration)

    On the include path of the Foundation's family only (Make/options); in
    a folder named noLink, so never linked into lnInclude (ESI builds never
    see it). A prototype for the port of issue #25: compiled syntax-only
    (bin/foamSyntaxCheck), not yet built or run.

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_Enum_H
#define foamCompat_Enum_H
#include "wordList.H"
#include "dictionary.H"
#include <initializer_list>
#include <utility>
namespace Foam
{
template<class EnumType>
class Enum
{
    List<int> keys_;
    wordList names_;
public:
    Enum(std::initializer_list<std::pair<EnumType, const char*>> list)
    :
        keys_(label(list.size())),
        names_(label(list.size()))
    {
        label i = 0;
        for (const auto& p : list)
        {
            keys_[i] = int(p.first);
            names_[i++] = p.second;
        }
    }
    const wordList& toc() const { return names_; }
    bool found(const word& name) const { return findIndex(names_, name) >= 0; }
    EnumType operator[](const word& name) const
    {
        const label i = findIndex(names_, name);
        if (i < 0)
        {
            FatalErrorInFunction << name << " is not one of " << names_
                << exit(FatalError);
        }
        return EnumType(keys_[i]);
    }
    const word& operator[](const EnumType e) const
    {
        return names_[findIndex(keys_, int(e))];
    }
    EnumType get(const word& key, const dictionary& dict) const
    {
        return operator[](dict.lookup<word>(key));
    }
    EnumType getOrDefault
    (
        const word& key,
        const dictionary& dict,
        const EnumType deflt
    ) const
    {
        return dict.found(key) ? get(key, dict) : deflt;
    }
};
}
#endif

// ************************************************************************* //
