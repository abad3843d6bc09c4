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

Description
    withDim: the one place where the core's templates on the dimension are
    chosen from a run-time dimension (internal to the core).

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraph_delaunayGraphDim_H
#define delaunayGraph_delaunayGraphDim_H

#include <type_traits>

namespace delaunayGraph
{

//- f(std::integral_constant<int, Dim>()) for Dim = dim (2 or 3): the
//  templates on the dimension are chosen here only
template<class Function>
inline void withDim(const int dim, Function&& f)
{
    if (dim == 2)
    {
        f(std::integral_constant<int, 2>());
    }
    else
    {
        f(std::integral_constant<int, 3>());
    }
}

} // End namespace delaunayGraph

#endif

// ************************************************************************* //
