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
    Foam::delaunayGraphSpace

Description
    The space a Delaunay graph of a mesh lives in, and the mesh points that
    it maps.

    A mesh one cell thick between two parallel empty patches (of any
    direction: OpenFOAM's own nGeometricD() counts only axis-aligned ones)
    is 2D: the graph is triangulated in the plane of the front layer (the
    plane's normal from OpenFOAM's twoDPointCorrector, e1 and e2 in the
    plane), the front-layer points are mapped and each back-layer point
    takes the displacement of its front partner (paired along the mesh
    edges normal to the plane), so both layers move alike to the bit and
    stay in their planes. OpenFOAM's 2D correction is not applied on top: it
    averages the layers, which changes a mesh whose layers differ in the
    last bit even with no motion. Any other mesh, wedges included, is 3D
    and every point is mapped.

    The graph's coordinates may be scaled along the coordinate axes
    (graphScale): the graph is then the Delaunay graph of the scaled
    control points. Barycentric weights do not change under an affine map,
    so the scaling changes only which points the graph joins: a factor
    below 1 along a direction joins points across that direction, which
    then move together (the analogue of OpenFOAM's directional
    diffusivity). Vectors scale as points do, normals (covectors) by the
    inverse factors. In 2D the scaling must keep the plane: its normal
    along a coordinate axis, or one factor for every axis the normal has a
    component along.

    Coordinates in the graph's space are flat arrays of doubles, nDim() per
    point, the layout of the CGAL core (delaunayGraph).

Usage
    \verbatim
    const delaunayGraphSpace space(mesh, points0, graphScale, coeffDict);

    // nDim() coordinates per mapped point
    const std::vector<double> x(space.projectMapped(points0));
    ...
    // The displacement of every mesh point from that of the mapped points
    vectorField D;
    space.unproject(disp.data(), D);
    \endverbatim

SourceFiles
    delaunayGraphSpace.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphSpace_H
#define delaunayGraphSpace_H

#include "polyMesh.H"
#include "bitSet.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class delaunayGraphSpace Declaration
\*---------------------------------------------------------------------------*/

class delaunayGraphSpace
{
    // Private data

        //- The mesh
        const polyMesh& mesh_;

        //- 2 for a one-cell-thick case between empty patches, else 3
        label nDim_;

        //- In-plane basis and normal of a 2D case
        vector e1_, e2_, normal_;

        //- Offset of the front layer's plane along the normal (2D)
        scalar offset_;

        //- Factors of the graph's coordinates along the coordinate axes
        vector scale_;

        //- Why the factors given were not taken (an optional scale), else
        //  empty
        string scaleDropped_;

        //- Points in the graph's layer: the front layer in 2D, all in 3D
        boolList inLayer_;

        //- Mesh points that are located and mapped: all in 3D, the front
        //  layer in 2D (of a subset: those in it)
        labelList mappedPoints_;

        //- For every mesh point its index in mappedPoints_: in 2D a
        //  back-layer point takes its front partner's displacement; -1
        //  for a point outside the subset
        labelList pointToMapped_;


    // Private Member Functions

        //- The components of v in the graph's axes
        inline void projectUnscaled(const vector& v, double* x) const
        {
            if (nDim_ == 2)
            {
                x[0] = v & e1_;
                x[1] = v & e2_;
            }
            else
            {
                x[0] = v.x();
                x[1] = v.y();
                x[2] = v.z();
            }
        }

        //- A vector of the graph's space in 3D, unscaled (in 2D in the
        //  plane)
        vector unprojectVector(const double* x) const;

        //- What is wrong with the factors (not positive, too far apart,
        //  in 2D not keeping the plane), or empty
        string scaleProblem() const;

        //- Find the plane of a 2D case, if any
        void calcPlane();

        //- Pair the two layers of a 2D mesh (false: they do not pair)
        bool pairLayers();

        //- No copy construct
        delaunayGraphSpace(const delaunayGraphSpace&) = delete;

        //- No copy assignment
        void operator=(const delaunayGraphSpace&) = delete;


public:

    // Constructors

        //- Construct for a mesh at its reference points (points0), with
        //  the factors of the graph's coordinates (the entry graphScale of
        //  dict, named in its errors). Factors that cannot serve are a
        //  FatalIOError, or with optionalScale (factors the user did not
        //  give) none are used and scaleDropped() says why. With a subset
        //  (a zone's or a region's points, whole cells' in 2D) only its
        //  points are mapped. A reduction: every processor constructs it.
        delaunayGraphSpace
        (
            const polyMesh& mesh,
            const pointField& points0,
            const vector& scale,
            const dictionary& dict,
            const bool optionalScale = false,
            const bitSet* subset = nullptr
        );


    // Member Functions

        //- Why an optional scale was not used, or empty
        const string& scaleDropped() const
        {
            return scaleDropped_;
        }

        //- The factors of the graph's coordinates
        const vector& scale() const
        {
            return scale_;
        }

        //- Dimension of the graph
        label nDim() const
        {
            return nDim_;
        }

        //- Whether a mesh point is in the graph's layer
        bool inLayer(const label pointi) const
        {
            return inLayer_[pointi];
        }

        //- Mesh points that are mapped
        const labelList& mappedPoints() const
        {
            return mappedPoints_;
        }

        //- For every mesh point its index in mappedPoints(), -1 if it is
        //  not mapped (outside the subset)
        const labelList& pointToMapped() const
        {
            return pointToMapped_;
        }

        //- A point or vector in the graph's space (nDim() doubles)
        inline void project(const vector& v, double* x) const
        {
            projectUnscaled(cmptMultiply(scale_, v), x);
        }

        //- A normal (covector) in the graph's space: n.v is kept, for
        //  every vector v
        inline void projectNormal(const vector& n, double* x) const
        {
            projectUnscaled(cmptDivide(n, scale_), x);
        }

        //- The mapped points' entries of a point field in the graph's
        //  space, nDim() per entry
        std::vector<double> projectMapped(const UList<vector>& pf) const;

        //- The displacement of every mesh point from that of the mapped
        //  points (nDim() per point), zero where not mapped; a 2D graph has
        //  no normal displacement
        void unproject(const double* disp, vectorField& D) const;

        //- A position of the graph's space in 3D: in 2D on the front
        //  layer's plane
        vector position(const double* x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
