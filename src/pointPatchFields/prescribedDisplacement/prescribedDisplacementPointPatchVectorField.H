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
    Foam::prescribedDisplacementPointPatchVectorField

Group
    grpMeshMotion

Description
    Abstract base of point displacement conditions that are a function of
    the patch points at the start (p0) and of time: keeps p0 (read back on
    restart), maps it with the mesh, and sets the value each time step from
    the derived class's displacement(p0, t).

Usage
    Derived conditions (affineMotionDisplacement, bendingTwistDisplacement)
    take, besides their own entries:
    \table
        Property    | Description                       | Required | Default
        p0          | Patch points at the start         | no  | current points
        value       | Displacement at the current time  | no  | computed
    \endtable

SourceFiles
    prescribedDisplacementPointPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef prescribedDisplacementPointPatchVectorField_H
#define prescribedDisplacementPointPatchVectorField_H

#include "fixedValuePointPatchField.H"
#include "Function1.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
       Class prescribedDisplacementPointPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class prescribedDisplacementPointPatchVectorField
:
    public fixedValuePointPatchField<vector>
{
    // Private data

        //- Patch points at the start
        pointField p0_;


protected:

    // Protected Member Functions

        //- The Function1 entry key of dict, if there is one, of the time
        //  with values of dimensions dims (the Foundation's units)
        template<class Type>
        autoPtr<Function1<Type>> optionalFunction1
        (
            const word& key,
            const dimensionSet& dims,
            const dictionary& dict
        ) const
        {
            return
                dict.found(key)
              ? foamCompat::newFunction1<Type>
                (
                    key,
                    this->internalField().mesh()().time(),
                    dims,
                    dict
                )
              : autoPtr<Function1<Type>>();
        }

        //- A copy of an optional Function1
        template<class Type>
        static autoPtr<Function1<Type>> cloneFunction1
        (
            const autoPtr<Function1<Type>>& f
        )
        {
            return autoPtr<Function1<Type>>
            (
                f.valid() ? f->clone().ptr() : nullptr
            );
        }

        //- Set the value from p0, or read it, once the derived class is
        //  constructed from a dictionary
        void initialise(const dictionary& dict);


public:

    // Constructors

        //- Construct from patch and internal field
        prescribedDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&
        );

        //- Construct from patch, internal field and dictionary (reads p0;
        //  the derived constructor calls initialise(dict))
        prescribedDisplacementPointPatchVectorField
        (
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        prescribedDisplacementPointPatchVectorField
        (
            const prescribedDisplacementPointPatchVectorField&,
            const pointPatch&,
            const DimensionedField<vector, pointMesh>&,
            const pointPatchFieldMapper&
        );

        //- Construct as copy setting internal field reference
        prescribedDisplacementPointPatchVectorField
        (
            const prescribedDisplacementPointPatchVectorField&,
            const DimensionedField<vector, pointMesh>&
        );


    // Member Functions

        //- The displacement of the points x0 at time t
        virtual tmp<vectorField> displacement
        (
            const pointField& x0,
            scalar t
        ) const = 0;

        //- Patch points at the start
        const pointField& p0() const
        {
            return p0_;
        }

        #if defined(OPENFOAM_ORG)
        //- Map the given pointPatchField onto this
        virtual void map
        (
            const pointPatchField<vector>&,
            const fieldMapper&
        );

        //- Reset the pointPatchField to the given pointPatchField
        virtual void reset(const pointPatchField<vector>&);
        #else
        //- Map (and resize as needed) from self given a mapping object
        virtual void autoMap(const pointPatchFieldMapper&);

        //- Reverse map the given pointPatchField onto this
        virtual void rmap(const pointPatchField<vector>&, const labelList&);
        #endif

        //- Update the coefficients associated with the patch field
        virtual void updateCoeffs();

        //- Write p0 and value (derived classes write their entries first)
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
