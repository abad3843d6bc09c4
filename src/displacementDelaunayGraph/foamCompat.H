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
    The few calls whose spelling differs between the OpenFOAM versions we
    build against (ESI v1912 and v2306 ... v2506, told apart by wmake's
    -DOPENFOAM=<api>), so that the rest of the sources is one text.

    From v2206 on Pstream has broadcast, allGatherList and
    listCombineAllGather; v2406 deprecates scatter and listCombineScatter,
    v2506 scatterList, which are all v1912 has. Every helper does the same
    communication either way: the master's value (or the combined list)
    ends up on every processor.

Usage
    \verbatim
    #include "foamCompat.H"

    foamCompat::broadcast(normal_);                  // master's value
    foamCompat::allGatherList(perProcessor);         // every slot filled
    foamCompat::listCombineAllGather(any, orEqOp<bool>());
    \endverbatim

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_H
#define foamCompat_H

#include "Pstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace foamCompat
{

//- The master's value on every processor (Pstream::broadcast from v2206,
//  Pstream::scatter before)
template<class T>
inline void broadcast(T& value)
{
    #if OPENFOAM >= 2206
    Pstream::broadcast(value);
    #else
    Pstream::scatter(value);
    #endif
}


//- Each processor's slot (values[myProcNo]) on every processor
template<class T>
inline void allGatherList(List<T>& values)
{
    #if OPENFOAM >= 2206
    Pstream::allGatherList(values);
    #else
    Pstream::gatherList(values);
    Pstream::scatterList(values);
    #endif
}


//- The element-wise combination (cop) of every processor's list on every
//  processor
template<class T, class CombineOp>
inline void listCombineAllGather(List<T>& values, const CombineOp& cop)
{
    #if OPENFOAM >= 2206
    Pstream::listCombineAllGather(values, cop);
    #else
    Pstream::listCombineGather(values, cop);
    Pstream::listCombineScatter(values);
    #endif
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace foamCompat
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
