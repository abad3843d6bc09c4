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
    Foundation stand-in: no cyclicAMI patches there (non-conformal couplings
    instead); a type no patch has, so that isA<cyclicAMIPolyPatch> is false

    On the include path of the Foundation's family only (Make/options); in
    a folder named noLink, so never linked into lnInclude (ESI builds never
    see it). A prototype for the port of issue #25: compiled syntax-only
    (bin/foamSyntaxCheck), not yet built or run.

\*---------------------------------------------------------------------------*/

#ifndef foamCompat_cyclicAMIPolyPatch_H
#define foamCompat_cyclicAMIPolyPatch_H
#include "coupledPolyPatch.H"
namespace Foam
{
class cyclicAMIPolyPatch : public coupledPolyPatch
{
public:
    label neighbPatchID() const { return -1; }
};
}
#endif

// ************************************************************************* //
