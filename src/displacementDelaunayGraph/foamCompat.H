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
    build against, so that the rest of the sources is one text: ESI v1912
    and v2306 ... v2506 (told apart by wmake's -DOPENFOAM=<api>) and the
    Foundation's 12, 13 and 14 (-DOPENFOAM_ORG=<version> from our
    Make/options). Each helper's ESI branch is the call it replaces.

    From v2206 on Pstream has broadcast, allGatherList and
    listCombineAllGather; v2406 deprecates scatter and listCombineScatter,
    v2506 scatterList, which are all v1912 and the Foundation have. Every
    helper does the same communication either way: the master's value (or
    the combined list) ends up on every processor.

    The Foundation's dictionary has lookup<T> and lookupOrDefault<T> (ESI:
    get<T>, getOrDefault<T>), a literal match is (key, false, false) (ESI:
    keyType::LITERAL); its Time::name() is ESI's timeName(), 14's
    polyMesh::boundary() and polyPatch::constraint() the boundaryMesh() and
    polyPatch::constraintType(type()); identityMap, findIndex,
    face::area and plane::refPoint are ESI's identity, found,
    face::areaNormal and plane::origin; a Function1 takes the units of its
    argument (the user's time) and of its value from 12 on and is written
    by writeEntry; a header is checked through typeIOobject<Type>; a point
    patch field is mapped by a fieldMapper.

Usage
    \verbatim
    #include "foamCompat.H"

    foamCompat::broadcast(normal_);                  // master's value
    foamCompat::allGatherList(perProcessor);         // every slot filled
    foamCompat::listCombineAllGather(any, orEqOp<bool>());
    const vector n(foamCompat::get<vector>(dict, "n"));
    Info<< foamCompat::timeName(mesh.time());
    \endverbatim

SourceFiles
    (inline only)

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_H
#define foamCompat_H

#include "Pstream.H"
#include "dictionary.H"
#include "Time.H"
#include "ListOps.H"
#include "face.H"
#include "plane.H"
#include "polyMesh.H"
#include "Function1.H"
#include "FlatOutput.H"

#if defined(OPENFOAM_ORG)
    #include "fieldMapper.H"
    #if OPENFOAM_ORG >= 14
        #include "units.H"
    #else
        #include "unitConversions.H"
    #endif
#else
    #include "unitConversion.H"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

#if defined(OPENFOAM_ORG)
//- ESI's name of the point patch fields' mapper (12 and 13 have it too, 14
//  only fieldMapper)
typedef fieldMapper pointPatchFieldMapper;
#endif

namespace foamCompat
{

// Communication

//- The master's value on every processor (Pstream::broadcast from v2206,
//  Pstream::scatter before)
template<class T>
inline void broadcast(T& value)
{
    #if defined(OPENFOAM) && OPENFOAM >= 2206
    Pstream::broadcast(value);
    #else
    Pstream::scatter(value);
    #endif
}


//- Each processor's slot (values[myProcNo]) on every processor
template<class T>
inline void allGatherList(List<T>& values)
{
    #if defined(OPENFOAM) && OPENFOAM >= 2206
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
    #if defined(OPENFOAM) && OPENFOAM >= 2206
    Pstream::listCombineAllGather(values, cop);
    #else
    Pstream::listCombineGather(values, cop);
    Pstream::listCombineScatter(values);
    #endif
}


// Dictionaries

//- The entry key of dict as a T; a FatalIOError without it
template<class T>
inline T get(const dictionary& dict, const word& key)
{
    #if defined(OPENFOAM_ORG)
    return dict.lookup<T>(key);
    #else
    return dict.get<T>(key);
    #endif
}


//- The entry key of dict as a T, or deflt without it
template<class T>
inline T getOrDefault(const dictionary& dict, const word& key, const T& deflt)
{
    #if defined(OPENFOAM_ORG)
    return dict.lookupOrDefault<T>(key, deflt);
    #else
    return dict.getOrDefault<T>(key, deflt);
    #endif
}


//- Whether dict itself has the entry key (no pattern, not in the parents)
inline bool foundLiteral(const dictionary& dict, const word& key)
{
    #if defined(OPENFOAM_ORG)
    return dict.found(key, false, false);
    #else
    return dict.found(key, keyType::LITERAL);
    #endif
}


//- The entry key of dict itself (no pattern, not in the parents), or
//  nullptr
inline const entry* findEntryLiteral(const dictionary& dict, const word& key)
{
    #if defined(OPENFOAM_ORG)
    return dict.lookupEntryPtr(key, false, false);
    #else
    return dict.findEntry(key, keyType::LITERAL);
    #endif
}


//- The entry key of dict itself as a T (no pattern, not in the parents)
template<class T>
inline T getLiteral(const dictionary& dict, const word& key)
{
    #if defined(OPENFOAM_ORG)
    return dict.lookup<T>(key, false, false);
    #else
    return dict.get<T>(key, keyType::LITERAL);
    #endif
}


// Names and lists

//- The name of the time (its folder)
inline word timeName(const Time& time)
{
    #if defined(OPENFOAM_ORG)
    return time.name();
    #else
    return time.timeName();
    #endif
}


//- 0, 1, ... n-1
inline labelList identity(const label n)
{
    #if defined(OPENFOAM_ORG)
    return identityMap(n);
    #else
    return Foam::identity(n);
    #endif
}


//- Whether list holds value
template<class ListType, class T>
inline bool found(const ListType& list, const T& value)
{
    #if defined(OPENFOAM_ORG)
    return findIndex(list, value) >= 0;
    #else
    return list.found(value);
    #endif
}


// Mesh

//- The patches of mesh (boundary() from the Foundation's 14)
inline const polyBoundaryMesh& boundary(const polyMesh& mesh)
{
    #if defined(OPENFOAM_ORG) && OPENFOAM_ORG >= 14
    return mesh.boundary();
    #else
    return mesh.boundaryMesh();
    #endif
}


//- Whether pp is of a constraint type (wedge, empty, cyclic, processor,
//  symmetry...; a virtual of the patch from the Foundation's 14)
inline bool constraint(const polyPatch& pp)
{
    #if defined(OPENFOAM_ORG) && OPENFOAM_ORG >= 14
    return pp.constraint();
    #else
    return polyPatch::constraintType(pp.type());
    #endif
}


//- The number of boundary faces
inline label nBoundaryFaces(const primitiveMesh& mesh)
{
    return mesh.nFaces() - mesh.nInternalFaces();
}


//- The index of the patch called name, or -1
inline label findPatch(const polyBoundaryMesh& pbm, const word& name)
{
    #if defined(OPENFOAM_ORG)
    return pbm.findIndex(name);
    #else
    return pbm.findPatchID(name);
    #endif
}


//- The index of the zone called name in zones (a zone list), or -1
template<class ZoneList>
inline label findZone(const ZoneList& zones, const word& name)
{
    #if defined(OPENFOAM_ORG)
    return zones.findIndex(name);
    #else
    return zones.findZoneID(name);
    #endif
}


//- The names of the zones (a zone list)
template<class ZoneList>
inline wordList zoneNames(const ZoneList& zones)
{
    #if defined(OPENFOAM_ORG)
    return zones.toc();
    #else
    return zones.names();
    #endif
}


//- The area vector of face f
inline vector areaNormal(const face& f, const pointField& points)
{
    #if defined(OPENFOAM_ORG)
    return f.area(points);
    #else
    return f.areaNormal(points);
    #endif
}


//- A point of the plane
inline const point& origin(const plane& pl)
{
    #if defined(OPENFOAM_ORG)
    return pl.refPoint();
    #else
    return pl.origin();
    #endif
}


//- Whether the file of io exists, with a header of Type if checkType
template<class Type>
inline bool headerOk(const IOobject& io, const bool checkType)
{
    #if defined(OPENFOAM_ORG)
    return
        checkType
      ? typeIOobject<Type>(io).headerOk()
      : IOobject(io).headerOk();
    #else
    return IOobject(io).typeHeaderOk<Type>(checkType);
    #endif
}


// Entries and functions

//- Write 'key value;'
template<class T>
inline void writeEntry(Ostream& os, const word& key, const T& value)
{
    #if defined(OPENFOAM_ORG)
    Foam::writeEntry(os, key, value);
    #else
    os.writeEntry(key, value);
    #endif
}


//- Write a field's entry: 'key uniform v;' or 'key nonuniform List<..>'
template<class Type>
inline void writeFieldEntry
(
    Ostream& os,
    const word& key,
    const Field<Type>& f
)
{
    #if defined(OPENFOAM_ORG)
    Foam::writeEntry(os, key, f);
    #else
    f.writeEntry(key, os);
    #endif
}


//- The Function1 entry key of dict, a function of the time (the user's
//  time on the Foundation) whose values have dimensions dims
template<class Type>
inline autoPtr<Function1<Type>> newFunction1
(
    const word& key,
    const Time& time,
    const dimensionSet& dims,
    const dictionary& dict
)
{
    #if defined(OPENFOAM_ORG)
    return Function1<Type>::New(key, time.userUnits(), dims, dict);
    #else
    return Function1<Type>::New(key, dict);
    #endif
}


//- Write a Function1's entry
template<class Type>
inline void writeFunction1(Ostream& os, const Function1<Type>& f)
{
    #if defined(OPENFOAM_ORG)
    Foam::writeEntry(os, f);
    #else
    f.writeData(os);
    #endif
}


//- The field f mapped by mapper (a point patch field's mapping
//  constructor)
template<class Type, class Mapper>
inline tmp<Field<Type>> mapField(const Field<Type>& f, const Mapper& mapper)
{
    #if defined(OPENFOAM_ORG)
    return mapper(f);
    #else
    return tmp<Field<Type>>(new Field<Type>(f, mapper));
    #endif
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace foamCompat
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
