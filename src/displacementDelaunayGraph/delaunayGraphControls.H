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

Class
    Foam::delaunayGraphControls

Description
    The control points of a Delaunay graph, the vertices that move with the
    boundary:

    - every point of the control patches (in 2D of their front layer);
    - for each corner patch the 2^d corners of its bounding box (the
      paper's far field of four corner points), each moving with the patch
      point nearest to it, found over all processors (the lowest processor
      on a tie);
    - gathered from every processor, sorted by coordinates and merged where
      they coincide (points shared by patches or processors are one control
      point), so that every processor has the serial run's control set in
      the serial order and builds the serial graph.

    Each control point carries the index of its patch (the lowest of the
    patches it is on), its group.

    Each step's values are gathered from every processor to every one
    (values), or, for a processor that reads only some (its share of a
    distributed graph), exchanged as a halo: each processor sends each
    other the values of its own control points that the other listed
    (setHalo, haloValues), the others NaN.

    Given planes that bound the mesh (flat slip and symmetry patches), the
    control set also holds the mirror images of the control points across
    each (all but those on the plane), moving with the mirrored
    displacement, in the group of their originals: the method of images,
    so that a sliding plane moves with the motion beside it (as a zero
    normal gradient would) instead of being held by the far field. The
    images lie outside the mesh: every mesh point is on the planes' inner
    side.

Usage
    \verbatim
    const delaunayGraphControls controls
    (
        mesh, space, points0, controlPatches, cornerPatches, planes,
        coeffDict
    );

    // Control points at points0 and at points0 + D, nDim per point
    const std::vector<double>& X0 = controls.points0();
    const std::vector<double> Y(controls.positions(D));

    // Only those listed (and the own ones), the others NaN
    controls.setHalo(needed);
    const std::vector<double> Yhalo(controls.haloPositions(D));
    \endverbatim

SourceFiles
    delaunayGraphControls.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphControls_H
#define delaunayGraphControls_H

#include "delaunayGraphSpace.H"
#include "HashSet.H"
#include "plane.H"
#include "bitSet.H"
#include "mapDistribute.H"
#include "globalIndex.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class delaunayGraphControls Declaration
\*---------------------------------------------------------------------------*/

class delaunayGraphControls
{
    // Private data

        //- The graph's space
        const delaunayGraphSpace& space_;

        //- Local mesh points whose values this processor sends, one per
        //  local candidate
        labelList sources_;

        //- For each control point (sorted, merged) its index in the
        //  gathered list of candidates of all processors
        labelList gathered_;

        //- Control points at points0, nDim per point
        std::vector<double> points0_;

        //- Patch index of each control point
        labelList groups_;

        //- For each mirror image (the control points after the first
        //  gathered_.size()) the control point it mirrors and its plane
        labelList imageSources_;
        labelList imagePlanes_;

        //- The mirror planes' unit normals in the graph's space as
        //  normals (n: n.(x - o) is the distance to the plane) and as
        //  vectors (a), nDim per plane: the reflection is
        //  x - 2 n.(x - o) a. They differ where the graph is scaled
        //  (graphScale), and n.a = 1.
        std::vector<double> mirrorNormals_;
        std::vector<double> mirrorDirections_;

        //- The candidates of all processors, numbered processor by
        //  processor (the gathered list's order)
        globalIndex candidates_;

        //- This processor's own control points (not images): those whose
        //  values it sends
        labelList ownControls_;

        //- The halo (setHalo): the control points (not images) whose
        //  values this processor takes, their slots in the exchanged list
        //  and the exchange's schedule
        labelList haloControls_;
        labelList haloSlots_;
        autoPtr<mapDistribute> haloMap_;


    // Private Member Functions

        //- This processor's candidates' values (nDim each, in a vector)
        List<vector> localValues(const UList<vector>& pf) const;

        //- The images' values from their originals' (a vector reflected)
        void mirror(std::vector<double>& result) const;

        //- Control point k itself, or the one it is the image of
        label original(const label k) const
        {
            const label nControls = gathered_.size();
            return k < nControls ? k : imageSources_[k - nControls];
        }

        //- Positions from values (nDim per control point): points0 added
        std::vector<double> atPoints0(std::vector<double> values) const;

        //- No copy construct
        delaunayGraphControls(const delaunayGraphControls&) = delete;

        //- No copy assignment
        void operator=(const delaunayGraphControls&) = delete;


public:

    // Constructors

        //- Select, gather, sort and merge the control points of the given
        //  patches, then add their images across the mirror planes (which
        //  must bound the mesh); dict (the coefficients) for the errors. A
        //  reduction: every processor constructs it.
        //  With zone (a motion solver of one cell zone), only the control
        //  patches' points in the zone, and the zone's held points too
        //  (its boundary where it ends), in a group after the patches'.
        delaunayGraphControls
        (
            const polyMesh& mesh,
            const delaunayGraphSpace& space,
            const pointField& points0,
            const labelHashSet& controlPatches,
            const labelHashSet& cornerPatches,
            const std::vector<plane>& mirrorPlanes,
            const dictionary& dict,
            const bitSet* zone = nullptr,
            const labelUList& heldPoints = labelList()
        );


    // Member Functions

        //- Number of control points, images included
        label size() const
        {
            return groups_.size();
        }

        //- Number of mirror images among them
        label nImages() const
        {
            return imageSources_.size();
        }

        //- Control points at points0, nDim per point
        const std::vector<double>& points0() const
        {
            return points0_;
        }

        //- Patch index of each control point
        const labelList& groups() const
        {
            return groups_;
        }

        //- Control-point values of a vector field (a displacement),
        //  gathered from all processors, in the graph's order (nDim per
        //  point); the images take their originals' values mirrored. A
        //  reduction.
        std::vector<double> values(const UList<vector>& pf) const;

        //- Control-point positions for a displacement field: points0()
        //  plus its values. A reduction.
        std::vector<double> positions(const UList<vector>& disp) const;

        //- This processor's own control points (not images): those whose
        //  values it sends, each control point one processor's (all in a
        //  serial run), sorted
        const labelList& ownControls() const
        {
            return ownControls_;
        }

        //- Take only the values of the control points listed (an image's:
        //  its original's) and of the own ones from now on, in haloValues:
        //  the exchange's schedule, made once for a graph. A reduction
        void setHalo(const labelUList& needed);

        //- Number of control points (not images) in the halo, own
        //  included
        label haloSize() const
        {
            return haloControls_.size();
        }

        //- As values, for the halo's control points and their images
        //  only, every other value NaN: each processor sends each other
        //  the values it takes (no gather of all). A reduction
        std::vector<double> haloValues(const UList<vector>& pf) const;

        //- As positions, from haloValues
        std::vector<double> haloPositions(const UList<vector>& disp) const;

        //- Whether the listed control points (an image's: its original)
        //  all have a zero value of pf (+0 or -0), over the processors,
        //  each testing its own: their positions are then points0's to
        //  the bit. A reduction
        bool atRest
        (
            const UList<vector>& pf,
            const std::vector<int>& controlPoints
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
