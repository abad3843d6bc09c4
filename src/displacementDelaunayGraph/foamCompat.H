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

Namespace
    Foam::foamCompat

Description
    The parallel communication the library uses, in one place for every
    OpenFOAM version it builds against: ESI's v2206 brought
    Pstream::broadcast, allGatherList and listCombineReduce, and v2406
    deprecated the scatter calls they replace. ESI sets OPENFOAM to its API
    number (wmake/rules/General/general); v1912 gives 1912.

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_H
#define foamCompat_H

#include "Pstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace foamCompat
{

//- The master's value on every processor
template<class T>
inline void broadcast(T& value)
{
    #if defined(OPENFOAM) && (OPENFOAM >= 2206)
    Pstream::broadcast(value);
    #else
    Pstream::scatter(value);
    #endif
}


//- After Pstream::gatherList: every processor's entry on every processor
template<class T>
inline void scatterList(List<T>& values)
{
    #if defined(OPENFOAM) && (OPENFOAM >= 2206)
    Pstream::broadcast(values);
    #else
    Pstream::scatterList(values);
    #endif
}


//- The list combined element by element over all processors, everywhere
template<class T, class CombineOp>
inline void listCombineAll(List<T>& values, const CombineOp& cop)
{
    #if defined(OPENFOAM) && (OPENFOAM >= 2206)
    Pstream::listCombineReduce(values, cop);
    #else
    Pstream::listCombineGather(values, cop);
    Pstream::listCombineScatter(values);
    #endif
}

} // End namespace foamCompat
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
