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
    Foam::delaunayGraphOptions

Description
    The one list of the coefficients of displacementDelaunayGraph: each
    entry's name, type, default and help. It drives the solver's reading
    (the defaults are read from it), the check of a user's dictionary (an
    unknown entry is a FatalIOError that prints this list), and the tables
    of the solver's header, README.md and docs/reference.md, which a case
    test compares with it.

    The essential entries come first; the advanced ones (advanced = true)
    serve special set-ups and are documented as such.

Usage
    \verbatim
    const label n = delaunayGraphOptions::get<label>(dict, "maxSubSteps");
    delaunayGraphOptions::checkEntries(dict, extraEntries);
    \endverbatim

SourceFiles
    delaunayGraphOptions.C

\*---------------------------------------------------------------------------*/

#ifndef delaunayGraphOptions_H
#define delaunayGraphOptions_H

#include "dictionary.H"
#include "IStringStream.H"
#include "foamCompat.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class delaunayGraphOptions Declaration
\*---------------------------------------------------------------------------*/

class delaunayGraphOptions
{
public:

    // Public data types

        //- One entry of the coefficients
        struct option
        {
            //- Keyword
            const char* name;

            //- Its values: a type, or the words allowed
            const char* type;

            //- The default, as a dictionary would give it; empty if it is
            //  found from the case (then said in defaultText)
            const char* defaultValue;

            //- The default for the documentation
            const char* defaultText;

            //- What it does, in one line
            const char* help;

            //- Serves special set-ups, not needed by most users
            bool advanced;
        };


    // Static Member Functions

        //- The entries, essential first
        static const UList<option>& all();

        //- The entry of name (a FatalError if there is none: a
        //  programming error)
        static const option& find(const word& name);

        //- The keywords
        static wordList names();

        //- The value of name in dict, else its default
        template<class Type>
        static Type get(const dictionary& dict, const word& name)
        {
            if (foamCompat::foundLiteral(dict, name))
            {
                return foamCompat::getLiteral<Type>(dict, name);
            }
            IStringStream is(find(name).defaultValue);
            Type value;
            is >> value;
            return value;
        }

        //- A FatalIOError, with the table, on an entry of dict that is
        //  neither ours nor in extraEntries
        static void checkEntries
        (
            const dictionary& dict,
            const UList<word>& extraEntries
        );

        //- Write the entries as a table: keyword | values | default | help
        static void writeTable(Ostream& os);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
