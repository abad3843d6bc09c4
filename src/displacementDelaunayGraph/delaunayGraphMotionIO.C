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
    The input and output of displacementDelaunayGraphMotionSolver: the
    coefficients and the checks of a user's set-up, the log line, the graph
    as VTK.

\*---------------------------------------------------------------------------*/

#include "delaunayGraphMotion.H"
#include "foamCompat.H"
#include "delaunayGraphOptions.H"
#include "delaunayGraph.H"
#include "Enum.H"
#include "fixedValuePointPatchFields.H"
#include "calculatedPointPatchFields.H"
#include "zeroGradientPointPatchFields.H"
#include "wallPolyPatch.H"
#include "OFstream.H"
#include "OSspecific.H"

#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Seconds with three significant digits, whatever the stream precision
std::string formatSeconds(double t)
{
    std::ostringstream os;
    os.precision(3);
    os << t << " s";
    return os.str();
}


//- The value of an enumerated option, else its default (delaunayGraphOptions)
template<class EnumType>
EnumType readEnum
(
    const Foam::Enum<EnumType>& names,
    const Foam::dictionary& dict,
    const char* key
)
{
    using namespace Foam;
    return names.getOrDefault
    (
        key,
        dict,
        names[word(delaunayGraphOptions::find(key).defaultValue)]
    );
}


//- Whether key names a coefficients dictionary (<name>Coeffs)
bool isCoeffsName(const Foam::word& key)
{
    return key.size() > 6 && key.compare(key.size() - 6, 6, "Coeffs") == 0;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<delaunayGraph::mapping::type>
Foam::delaunayGraphMotion::mappingTypeNames
({
    { delaunayGraph::mapping::type::barycentric, "barycentric" },
    { delaunayGraph::mapping::type::rotationAware, "rotationAware" },
    { delaunayGraph::mapping::type::adaptive, "adaptive" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::delaunayGraphMotion::prescribedOverset(const label patchi) const
{
    return
        foamCompat::boundary(mesh())[patchi].type() == "overset"
     && isA<fixedValuePointPatchField<vector>>
        (
            pointDisplacement().boundaryField()[patchi]
        );
}


Foam::labelHashSet
Foam::delaunayGraphMotion::readPatchSet
(
    const word& key
) const
{
    const dictionary& dict = coeffDict();
    const polyBoundaryMesh& pbm = foamCompat::boundary(mesh());

    labelHashSet ids;

    if (!dict.found(key))
    {
        return ids;
    }

    const List<wordRe> names(foamCompat::get<List<wordRe>>(dict, key));

    for (const wordRe& name : names)
    {
        if (name.isPattern())
        {
            // A pattern selects what it matches, constraint patches aside
            forAll(pbm, patchi)
            {
                if
                (
                    name.match(pbm[patchi].name())
                 && !foamCompat::constraint(pbm[patchi])
                )
                {
                    ids.insert(patchi);
                }
            }
            continue;
        }

        const label patchi = foamCompat::findPatch(pbm, name);

        if (patchi < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Unknown patch '" << name << "' in '" << key
                << "'. The patches of this mesh are " << nl
                << "    " << flatOutput(pbm.names()) << nl
                << exit(FatalIOError);
        }

        if (foamCompat::constraint(pbm[patchi]) && !prescribedOverset(patchi))
        {
            FatalIOErrorInFunction(dict)
                << "Patch '" << name << "' in '" << key << "' is of "
                << "constraint type '" << pbm[patchi].type() << "': its "
                << "points follow the constraint, they cannot be control "
                << "points. Remove it from '" << key << "'."
                << exit(FatalIOError);
        }

        ids.insert(patchi);
    }

    if (ids.empty())
    {
        FatalIOErrorInFunction(dict)
            << "'" << key << " " << flatOutput(names) << "' selects no "
            << "patch. The patches of this mesh are " << nl
            << "    " << flatOutput(pbm.names()) << nl
            << exit(FatalIOError);
    }

    return ids;
}


const Foam::entry*
Foam::delaunayGraphMotion::findDiffusivity() const
{
    // Where the Laplacian solvers read it: their coefficients (the top
    // level, or an old <solver>Coeffs dictionary left in the case)
    const entry* ep = foamCompat::findEntryLiteral(coeffDict(), "diffusivity");
    if (!ep)
    {
        ep = foamCompat::findEntryLiteral(solverDict(), "diffusivity");
    }
    for (const entry& e : solverDict())
    {
        if (ep) break;
        const word& key = e.keyword();
        if (e.isDict() && key != coeffsName_ && isCoeffsName(key))
        {
            ep = foamCompat::findEntryLiteral(e.dict(), "diffusivity");
        }
    }
    return ep;
}


Foam::vector
Foam::delaunayGraphMotion::directionalDiffusivityScale()
const
{
    // A directional diffusivity left by a Laplacian solver is the user's
    // anisotropy (OpenFOAM's movingCone: directional (1 200 0), columns of
    // cells moved as one). The Laplacian with diffusivity diag(k) is the
    // isotropic one in the coordinates x_i/sqrt(k_i): the graph is
    // triangulated in those. A zero k_i has no faces to act on (a wedge's
    // or a 2D case's normal) and takes the factor of the largest k, which
    // keeps a wedge's plane
    const entry* ep = findDiffusivity();
    if (!ep || !ep->isStream())
    {
        return vector::one;
    }

    // A copy: the entry's own stream stays at its start for other readers
    ITstream is(ep->stream());
    is.rewind();
    const word type(is);
    if (type != "directional")
    {
        return vector::one;
    }

    const vector k(is);
    if (cmptMin(k) < 0 || !(cmptMax(k) > 0))
    {
        return vector::one;
    }

    const scalar kMax = cmptMax(k);
    scalar kMin = kMax;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (k[d] > 0) kMin = min(kMin, k[d]);
    }

    vector scale;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        scale[d] = Foam::sqrt(kMin/(k[d] > 0 ? k[d] : kMax));
    }
    return scale;
}


void Foam::delaunayGraphMotion::readCoeffs()
{
    const dictionary& dict = coeffDict();

    // A misspelt keyword is an error, not a silent default
    if (solverDict().found(coeffsName_))
    {
        DynamicList<word> extra(extraEntries_);
        if
        (
            foamCompat::found(extraEntries_, "solidBodyMotionFunction")
         && dict.found("solidBodyMotionFunction")
        )
        {
            extra.append
            (
                foamCompat::get<word>(dict, "solidBodyMotionFunction")
              + "Coeffs"
            );
        }
        delaunayGraphOptions::checkEntries(dict, extra);
    }

    // The values, and the defaults of the one list of options
    graphUpdateType_ = delaunayGraphOptions::get<word>(dict, "graphUpdate");
    delaunayGraphUpdate::check(graphUpdateType_, dict);
    mapping_ = readEnum(mappingTypeNames, dict, "mapping");
    checkMeshMotion_ =
        delaunayGraphOptions::get<bool>(dict, "checkMeshMotion");
    maxSubSteps_ = delaunayGraphOptions::get<label>(dict, "maxSubSteps");
    writeGraph_ = delaunayGraphOptions::get<bool>(dict, "writeGraph");
    nearWallScale_ = delaunayGraphOptions::get<scalar>(dict, "nearWall");
    mirrorSlipPatches_ =
        delaunayGraphOptions::get<bool>(dict, "mirrorSlipPatches");
    graphPerRegion_ =
        delaunayGraphOptions::get<bool>(dict, "graphPerRegion");
    distributedGraph_ =
        delaunayGraphOptions::get<bool>(dict, "distributedGraph");

    if (nearWallScale_ < 0 || nearWallScale_ > 10)
    {
        FatalIOErrorInFunction(dict)
            << "nearWall " << nearWallScale_ << " in " << dict.name()
            << " is out of range: it is the radius of the walls' rigid fit "
            << "in distances from the wall over 3, from 0 (off) to 10 "
            << "(default 2)." << exit(FatalIOError);
    }
    if (maxSubSteps_ < 0 || maxSubSteps_ > 20)
    {
        FatalIOErrorInFunction(dict)
            << "maxSubSteps " << maxSubSteps_ << " in " << dict.name()
            << " is out of range: it counts halvings of a step (2^n "
            << "sub-steps), from 0 to 20." << exit(FatalIOError);
    }

    // dynamicMultiMotionSolverFvMesh's zone: in the solver's dictionary,
    // beside motionSolver
    cellZoneName_ =
        foamCompat::getOrDefault<word>(solverDict(), "cellZone", word::null);

    // Checked with the graph's space (delaunayGraphSpace), which knows a
    // 2D case's plane. Without it, a directional diffusivity's
    graphScaleFromDiffusivity_ = !dict.found("graphScale");
    graphScale_ =
        graphScaleFromDiffusivity_
      ? directionalDiffusivityScale()
      : foamCompat::get<vector>(dict, "graphScale");
    graphScaleFromDiffusivity_ =
        graphScaleFromDiffusivity_ && graphScale_ != vector::one;

    const polyBoundaryMesh& pbm = foamCompat::boundary(mesh());

    cornerPatches_ = readPatchSet("cornerPointPatches");

    if (dict.found("patches"))
    {
        controlPatches_ = readPatchSet("patches");
    }
    else
    {
        // Default: every non-constraint patch whose displacement is given,
        // and every overset patch whose displacement is given (an overset
        // mesh's moving boundary: uniformFixedValue with patchType overset)
        controlPatches_.clear();
        forAll(pbm, patchi)
        {
            if
            (
                (
                    !foamCompat::constraint(pbm[patchi])
                 && isA<fixedValuePointPatchField<vector>>
                    (
                        pointDisplacement().boundaryField()[patchi]
                    )
                )
             || prescribedOverset(patchi)
            )
            {
                controlPatches_.insert(patchi);
            }
        }
    }

    controlPatches_ -= cornerPatches_;

    // Control points move as prescribed, so their condition must prescribe
    for (const labelHashSet* set : {&controlPatches_, &cornerPatches_})
    {
        for (const label patchi : set->sortedToc())
        {
            const pointPatchField<vector>& ppf =
                pointDisplacement().boundaryField()[patchi];

            if (!isA<fixedValuePointPatchField<vector>>(ppf))
            {
                FatalIOErrorInFunction(dict)
                    << "Control patch '" << pbm[patchi].name()
                    << "' has pointDisplacement condition '" << ppf.type()
                    << "', which does not prescribe the displacement. "
                    << "Control patches need a fixed-value condition "
                    << "(fixedValue, uniformFixedValue, "
                    << "angularOscillatingDisplacement, ...); leave other "
                    << "patches out of 'patches'." << exit(FatalIOError);
            }
        }
    }

    if (controlPatches_.empty() && cornerPatches_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No control patch: no patch of " << flatOutput(pbm.names())
            << " has a fixed-value pointDisplacement condition. Give the "
            << "moving and the fixed boundaries fixed-value conditions, or "
            << "name them in 'patches'." << exit(FatalIOError);
    }

    checkUserMistakes();

    // Made anew at the next step
    controls_.reset();
    clearGraphs();
}


void Foam::delaunayGraphMotion::checkUserMistakes() const
{
    // A misspelt coefficients dictionary would run the defaults silently
    const word& coeffsName = coeffsName_;
    for (const entry& e : solverDict())
    {
        if
        (
            e.isDict()
         && e.keyword() != coeffsName
         && word(e.keyword()).find("elaunay") != std::string::npos
        )
        {
            FatalIOErrorInFunction(solverDict())
                << "Dictionary '" << e.keyword() << "' in " << solverName()
                << " is not read: the coefficients are read from '"
                << coeffsName << "' only. Rename it "
                << "'" << coeffsName << "' (or remove it for the defaults)."
                << exit(FatalIOError);
        }
    }

    // What another solver's set-up left in the case has no effect: a note,
    // so that a user who changed only the solver's name knows
    DynamicList<word> unread;
    const word meshCoeffs
    (
        foamCompat::getOrDefault<word>(solverDict(), "dynamicFvMesh", "")
      + "Coeffs"
    );
    for (const entry& e : solverDict())
    {
        const word& key = e.keyword();
        if
        (
            (
                e.isDict()
             && key != coeffsName
             && !(
                    // A derived solver's solid-body motion read from there
                    foamCompat::found(extraEntries_, "solidBodyMotionFunction")
                 && e.dict().found("solidBodyMotionFunction")
                 )
             && isCoeffsName(key)
             && key != meshCoeffs
            )
         || (key == "diffusivity" && !graphScaleFromDiffusivity_)
         || key == "regions" || key == "component"
         || key == "distancePatches" || key == "frozenPointsZone"
        )
        {
            unread.append(key);
        }
    }
    if (unread.size())
    {
        Info<< typeName << ": " << flatOutput(unread) << " in "
            << solverName()
            << " belong to other motion solvers and have no effect" << endl;
    }

    // Patches that neither prescribe nor constrain the displacement (a
    // calculated or zeroGradient condition) follow the map: right for a
    // free boundary, never for a body, whose points would silently not
    // move. A zeroGradient wall slides along itself (displacementConstraints)
    // as displacementLaplacian's users expect; a calculated one is a body
    // moved by something else (a sixDoF solver's patch)
    const polyBoundaryMesh& pbm = foamCompat::boundary(mesh());
    DynamicList<word> slidingWalls;

    // An overset mesh's prescribed boundary is a control patch: of its own
    // region's graph (graphPerRegion), else of the one graph of every
    // region, where displacementLaplacian solves each apart: the mesh it
    // overlaps would deform there
    DynamicList<word> oversetControls;
    for (const label patchi : controlPatches_.sortedToc())
    {
        if (prescribedOverset(patchi))
        {
            oversetControls.append(pbm[patchi].name());
        }
    }
    if (oversetControls.size())
    {
        Info<< typeName << ": the overset patch(es) "
            << flatOutput(oversetControls) << " prescribe the displacement: "
            << "control points";
        if (graphPerRegion_)
        {
            Info<< " of their region's graph" << endl;
        }
        else
        {
            Info<< ". graphPerRegion false: one graph maps every mesh "
                << "region, so the mesh they overlap deforms near them "
                << "(displacementLaplacian moves each region apart)" << endl;
        }
    }
    forAll(pbm, patchi)
    {
        const pointPatchField<vector>& ppf =
            pointDisplacement().boundaryField()[patchi];

        if
        (
            controlPatches_.found(patchi)
         || cornerPatches_.found(patchi)
         || !(
                isA<calculatedPointPatchField<vector>>(ppf)
             || isA<zeroGradientPointPatchField<vector>>(ppf)
             )
        )
        {
            continue;
        }

        if (displacementConstraints::slidesAlongItself(pbm[patchi], ppf))
        {
            slidingWalls.append(pbm[patchi].name());
            continue;
        }

        if (isA<wallPolyPatch>(pbm[patchi]))
        {
            FatalIOErrorInFunction(coeffDict())
                << "Wall patch '" << pbm[patchi].name() << "' has "
                << "pointDisplacement condition '" << ppf.type() << "': "
                << "it is no control point of the Delaunay graph, its points "
                << "follow the far field's motion and it would not move as a "
                << "body. Give it a condition that prescribes its "
                << "displacement (fixedValue for a fixed wall, "
                << "uniformFixedValue, angularOscillatingDisplacement, "
                << "sixDoFRigidBodyDisplacement for a body moved by the "
                << "flow, ...), or slip or zeroGradient if its points should "
                << "slide along it."
                << exit(FatalIOError);
        }

        // An overset patch's points follow the mesh they bound: what its
        // zeroGradient means for displacementLaplacian too
        if (pbm[patchi].type() == "overset")
        {
            Info<< typeName << ": overset patch '"
                << pbm[patchi].name() << "' follows the map" << endl;
            continue;
        }

        WarningInFunction
            << "Patch '" << pbm[patchi].name() << "' has pointDisplacement "
            << "condition '" << ppf.type() << "': its points are no control "
            << "points and follow the map. If the patch moves or stays "
            << "fixed, give it a fixed-value condition." << endl;
    }

    if (slidingWalls.size())
    {
        Info<< typeName << ": the zeroGradient wall(s) "
            << flatOutput(slidingWalls) << " slide along themselves (their "
            << "points follow the map, less its normal part); give them "
            << "fixedValue if they should stay fixed" << endl;
    }
}


void Foam::delaunayGraphMotion::writeLog
(
    const delaunayGraph::motionStats& stats,
    const locatedDelaunayGraph* g
) const
{
    const label nOutside =
        returnReduce(label(stats.nOutside), sumOp<label>());
    const scalar tBuild = returnReduce(stats.buildTime, maxOp<scalar>());
    const scalar tLocate = returnReduce(stats.locateTime, maxOp<scalar>());
    const scalar tMap = returnReduce(stats.mapTime, maxOp<scalar>());
    const scalar tCheck = returnReduce(stats.checkTime, maxOp<scalar>());
    const scalar tBlend = returnReduce(stats.blendTime, maxOp<scalar>());
    const scalar tGather = returnReduce(stats.gatherTime, maxOp<scalar>());

    Info<< typeName << regionTag() << ": graph ";
    if (graphUpdate_.valid() && graphUpdate_->rebuilt(g))
    {
        Info<< "of time " << g->timeName();
        if (g->patchTime().size())
        {
            Info<< " repaired at time " << g->patchTime() << " ("
                << returnReduce(g->nPatched(), sumOp<label>())
                << " points located anew)";
        }
        Info<< ", ";
    }
    if (g)
    {
        const delaunayGraph::graph& dg = g->graph();
        if (distributedGraph_ && Pstream::parRun())
        {
            // Each processor's share: the largest
            Info<< "distributed, largest share "
                << returnReduce(label(dg.nVertices()), maxOp<label>())
                << " vertices "
                << returnReduce(label(dg.nElements()), maxOp<label>())
                << (space_->nDim() == 2 ? " triangles" : " tetrahedra")
                << " (of " << controls_->size() << " control points)";
        }
        else
        {
            Info<< dg.nVertices() << " vertices " << dg.nElements()
                << (space_->nDim() == 2 ? " triangles" : " tetrahedra")
                << " (" << dg.nFlatElements() << " flat)";
        }
    }
    else
    {
        Info<< controls_->size() << " control points";
    }
    if (stats.nRotationAware)
    {
        Info<< ", " << stats.nRotationAware << " rotation-aware (the "
            << "barycentric map refused)";
    }
    Info<< ", " << stats.nSubSteps << " sub-step(s)"
        << " (" << stats.nGraphBuilds << " build(s), "
        << stats.nRejected << " rejected)"
        << ", " << nOutside << " point(s) mapped with virtual corners"
        << "; build " << formatSeconds(tBuild).c_str()
        << ", locate " << formatSeconds(tLocate).c_str()
        << ", map " << formatSeconds(tMap).c_str();
    if (nearWall_)
    {
        Info<< ", near-wall blend " << formatSeconds(tBlend).c_str();
    }
    if (Pstream::parRun() && haloStep_)
    {
        // The values a processor took (the most), of all it would gather
        Info<< ", control halo " << formatSeconds(tGather).c_str() << " ("
            << returnReduce(controls_->haloSize(), maxOp<label>()) << " of "
            << controls_->size() - controls_->nImages() << " values)";
    }
    else if (Pstream::parRun())
    {
        Info<< ", control gather " << formatSeconds(tGather).c_str();
    }
    if (checkMeshMotion_)
    {
        Info<< ", mesh check " << formatSeconds(tCheck).c_str();
        if (motionCheck_)
        {
            // The last check's cells decided by their margins (cheap) and
            // on the exact path
            const label nPassed = returnReduce
            (
                motionCheck_->nMarginPassed(), sumOp<label>()
            );
            const label nExact = returnReduce
            (
                motionCheck_->nExact(), sumOp<label>()
            );
            Info<< " (" << nPassed << " cell(s) by their margins, "
                << nExact << " exact)";
        }
    }
    Info<< endl;
}


void Foam::delaunayGraphMotion::writeGraphVTK
(
    const delaunayGraph::graph& g,
    const std::vector<double>& y,
    const word& timeName
) const
{
    // A distributed graph: each processor's share (they overlap)
    const bool shares = distributedGraph_ && Pstream::parRun();
    if (!shares && !Pstream::master())
    {
        return;
    }
    word name("graph");
    if (regioni_ >= 0)
    {
        name += "_region" + Foam::name(regioni_);
    }
    if (shares)
    {
        name += "_processor" + Foam::name(Pstream::myProcNo());
    }

    const fileName dir
    (
        time().globalPath()/"postProcessing"/"delaunayGraph"/timeName
    );
    mkDir(dir);
    OFstream os(dir/(name + ".vtk"));
    os.precision(12);

    const std::vector<double> x(g.allPoints(y.data()));
    const label nd = space_->nDim();
    const label nPts = label(x.size())/nd;
    const label nv = nd + 1;
    const std::vector<int>& el = g.elements();
    const label nEl = label(g.nElements());
    const label nControl = label(g.nControlPoints());

    os  << "# vtk DataFile Version 2.0" << nl
        << "Delaunay graph of " << mesh().name() << " at time " << timeName
        << nl << "ASCII" << nl
        << "DATASET UNSTRUCTURED_GRID" << nl
        << "POINTS " << nPts << " double" << nl;
    for (label i = 0; i < nPts; ++i)
    {
        const vector p(space_->position(&x[nd*i]));
        os  << p.x() << ' ' << p.y() << ' ' << p.z() << nl;
    }

    os  << "CELLS " << nEl << ' ' << nEl*(nv + 1) << nl;
    for (label e = 0; e < nEl; ++e)
    {
        os  << nv;
        for (label j = 0; j < nv; ++j)
        {
            os  << ' ' << el[nv*e + j];
        }
        os  << nl;
    }
    os  << "CELL_TYPES " << nEl << nl;
    for (label e = 0; e < nEl; ++e)
    {
        os  << (nd == 2 ? 5 : 10) << nl;
    }

    // 1: an element with a virtual corner (outside the control points)
    os  << "CELL_DATA " << nEl << nl
        << "SCALARS virtualCorner int 1" << nl
        << "LOOKUP_TABLE default" << nl;
    for (label e = 0; e < nEl; ++e)
    {
        bool virt = false;
        for (label j = 0; j < nv; ++j)
        {
            virt = virt || el[nv*e + j] >= nControl;
        }
        os  << label(virt) << nl;
    }

    // 1: an element of a repair's local graph (graphUpdate fixed), which
    // overlaps the elements of the graph on points0 it repairs
    const label repairStart =
        g.patchElementStart() ? label(g.patchElementStart()) : nEl;
    os  << "SCALARS repair int 1" << nl
        << "LOOKUP_TABLE default" << nl;
    for (label e = 0; e < nEl; ++e)
    {
        os  << label(e >= repairStart) << nl;
    }
}



// ************************************************************************* //
