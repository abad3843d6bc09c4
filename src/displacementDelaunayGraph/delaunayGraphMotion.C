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
    The step driver: which graph a step starts from, the motion, the accept
    decision on the constrained displacement.

\*---------------------------------------------------------------------------*/

#include "delaunayGraphMotion.H"
#include "delaunayGraph.H"
#include "stopwatch.H"
#include "nearWall.H"
#include "foamCompat.H"
#include "cyclicAMIPolyPatch.H"
#include "valuePointPatchFields.H"
#include "syncTools.H"
#include "regionSplit.H"
#include "processorPolyPatch.H"

#include <algorithm>
#include <utility>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::delaunayGraphMotion::typeName
(
    "displacementDelaunayGraph"
);


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Flags set on any processor: the elements of a replicated graph that hold
//  points, so that every processor sub-steps alike (and as the serial run),
//  or control points a repair wants
void combineOverProcessors(std::vector<char>& flags)
{
    using namespace Foam;

    boolList any(label(flags.size()));
    std::copy(flags.begin(), flags.end(), any.begin());
    foamCompat::listCombineAllGather(any, orEqOp<bool>());
    std::copy(any.begin(), any.end(), flags.begin());
}

//- Every processor's list, concatenated in processor order
void gatherOverProcessors(std::vector<int>& values)
{
    using namespace Foam;

    List<labelList> all(Pstream::nProcs());
    labelList& mine = all[Pstream::myProcNo()];
    mine.setSize(label(values.size()));
    std::copy(values.begin(), values.end(), mine.begin());
    foamCompat::allGatherList(all);
    values.clear();
    for (const labelList& l : all)
    {
        values.insert(values.end(), l.begin(), l.end());
    }
}

//- Join the sets of a and b in the union-find root; whether they were two
bool joinSets(Foam::labelList& root, Foam::label a, Foam::label b)
{
    auto find = [&root](Foam::label c)
    {
        while (root[c] != c)
        {
            c = root[c] = root[root[c]];
        }
        return c;
    };
    a = find(a);
    b = find(b);
    if (a == b)
    {
        return false;
    }
    root[Foam::max(a, b)] = Foam::min(a, b);
    return true;
}

//- Whether the mesh is one region by its internal faces and the faces
//  between processors alone: each processor's cells joined by a union-find
//  over its internal faces, the processors by their processor patches. A
//  few milliseconds where regionSplit, which also joins across cyclics and
//  tells the regions apart, costs 0.1 s on 350,000 cells; false means only
//  that regionSplit must tell
bool connectedByFaces(const Foam::polyMesh& m)
{
    using namespace Foam;

    const labelList& own = m.faceOwner();
    const labelList& nbr = m.faceNeighbour();
    labelList root(foamCompat::identity(m.nCells()));
    label nComponents = m.nCells();
    forAll(nbr, facei)
    {
        nComponents -= joinSets(root, own[facei], nbr[facei]);
    }
    if (!returnReduce(nComponents == 1, andOp<bool>()))
    {
        return false;
    }
    if (!Pstream::parRun())
    {
        return true;
    }

    List<labelList> neighbours(Pstream::nProcs());
    DynamicList<label> mine;
    for (const polyPatch& pp : foamCompat::boundary(m))
    {
        if (isA<processorPolyPatch>(pp) && pp.size())
        {
            mine.append(refCast<const processorPolyPatch>(pp).neighbProcNo());
        }
    }
    neighbours[Pstream::myProcNo()] = mine;
    foamCompat::allGatherList(neighbours);
    labelList procRoot(foamCompat::identity(Pstream::nProcs()));
    label nJoined = Pstream::nProcs();
    forAll(neighbours, proci)
    {
        for (const label nbrProci : neighbours[proci])
        {
            nJoined -= joinSets(procRoot, proci, nbrProci);
        }
    }
    return nJoined == 1;
}

} // End anonymous namespace


/*---------------------------------------------------------------------------*\
               Class delaunayGraphMotion::regionMotion Declaration
\*---------------------------------------------------------------------------*/

//- The motion of one region of a mesh of disconnected regions: the whole
//  mesh's settings, displacement field, points0 and dictionaries, its own
//  control points, graphs, constraints and check
class Foam::delaunayGraphMotion::regionMotion
:
    public delaunayGraphMotion
{
    //- The whole mesh's motion
    const delaunayGraphMotion& whole_;

    //- Its displacement field (solveRegions gives each region the step's
    //  start in it)
    pointVectorField& pointDisplacement_;


protected:

    const dictionary& solverDict() const override
    {
        return whole_.solverDict();
    }

    const dictionary& coeffDict() const override
    {
        return whole_.coeffDict();
    }

    word solverName() const override
    {
        return whole_.solverName();
    }

    pointVectorField& pointDisplacement() override
    {
        return pointDisplacement_;
    }

    const pointVectorField& pointDisplacement() const override
    {
        return pointDisplacement_;
    }

    const pointField& points0() const override
    {
        return whole_.points0();
    }

    tmp<pointField> movedPoints(const vectorField& D) const override
    {
        return whole_.movedPoints(D);
    }


public:

    regionMotion
    (
        delaunayGraphMotion& whole,
        const bitSet& cells,
        const label regioni
    )
    :
        delaunayGraphMotion(whole, cells, regioni),
        whole_(whole),
        pointDisplacement_(whole.pointDisplacement())
    {}
};


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::delaunayGraphMotion::makeZone
(
    DynamicList<label>& heldPoints
)
{
    zoneCells_.clear();
    zonePoints_.clear();
    heldAtRest_.clear();
    if (cellZoneName_.empty() && regionCells_.empty())
    {
        return;
    }

    const polyMesh& m = mesh();
    if (regionCells_.size())
    {
        zoneCells_ = regionCells_;
    }
    else
    {
        const label zonei =
            foamCompat::findZone(m.cellZones(), cellZoneName_);
        if (zonei < 0)
        {
            FatalIOErrorInFunction(solverDict())
                << "Unknown cellZone '" << cellZoneName_ << "' in "
                << solverName()
                << ". The cell zones of this mesh are "
                << flatOutput(foamCompat::zoneNames(m.cellZones()))
                << exit(FatalIOError);
        }
        zoneCells_.resize(m.nCells());
        zoneCells_.set(m.cellZones()[zonei]);
    }

    // The zone's points as dynamicMultiMotionSolverFvMesh takes them (of
    // its cells' faces), and those of the other cells
    zonePoints_.resize(m.nPoints());
    bitSet others(m.nPoints());
    const cellList& cells = m.cells();
    forAll(cells, celli)
    {
        bitSet& points = zoneCells_.test(celli) ? zonePoints_ : others;
        for (const label facei : cells[celli])
        {
            points.set(m.faces()[facei]);
        }
    }

    syncTools::syncPointList(m, zonePoints_, orEqOp<unsigned int>(), 0u);
    syncTools::syncPointList(m, others, orEqOp<unsigned int>(), 0u);

    // Held: where the zone meets other cells, and a zone's points on
    // cyclicAMI patches (not point-coupled: the other side moves with
    // another zone; a region holds both sides)
    bitSet held(m.nPoints());
    forAll(others, pointi)
    {
        if (others.test(pointi) && zonePoints_.test(pointi))
        {
            held.set(pointi);
        }
    }
    for (const polyPatch& pp : foamCompat::boundary(m))
    {
        if (regionCells_.empty() && isA<cyclicAMIPolyPatch>(pp))
        {
            for (const label pointi : pp.meshPoints())
            {
                if (zonePoints_.test(pointi))
                {
                    held.set(pointi);
                }
            }
        }
    }
    syncTools::syncPointList(m, held, orEqOp<unsigned int>(), 0u);

    // At rest unless a condition prescribes them
    bitSet prescribed(m.nPoints());
    for
    (
        const pointPatchField<vector>& ppf
      : pointDisplacement().boundaryField()
    )
    {
        if (isA<valuePointPatchField<vector>>(ppf))
        {
            prescribed.set(ppf.patch().meshPoints());
        }
    }
    DynamicList<label> atRest;
    for (const label pointi : held)
    {
        heldPoints.append(pointi);
        if (!prescribed.test(pointi))
        {
            atRest.append(pointi);
        }
    }
    heldAtRest_.transfer(atRest);

    // Counted once (a point on processor faces is on each side's list)
    const auto master = syncTools::getMasterPoints(m);
    auto nUnique = [&master](const auto& points)
    {
        label n = 0;
        for (const label pointi : points)
        {
            n += bool(master[pointi]);
        }
        return returnReduce(n, sumOp<label>());
    };
    if (regionCells_.size())
    {
        Info<< typeName << regionTag() << ": "
            << returnReduce(label(zoneCells_.count()), sumOp<label>())
            << " cells, " << nUnique(zonePoints_) << " points" << endl;
        return;
    }
    Info<< typeName << ": cellZone " << cellZoneName_ << ", "
        << nUnique(zonePoints_) << " points, " << nUnique(heldPoints)
        << " of them held where it ends" << endl;
}


Foam::word Foam::delaunayGraphMotion::regionTag() const
{
    return regioni_ < 0 ? word::null : word(" region " + Foam::name(regioni_));
}


bool Foam::delaunayGraphMotion::makeRegions()
{
    if (regionCells_.size() || cellZoneName_.size() || !graphPerRegion_)
    {
        return false;
    }

    const polyMesh& m = mesh();
    if (connectedByFaces(m))
    {
        return false;
    }
    const regionSplit cellRegion(m);
    const label nRegions = cellRegion.nRegions();
    if (nRegions < 2)
    {
        return false;
    }

    // Regions joined by a cyclicAMI (its two sides not point-coupled) are
    // one: mapped by one graph, the two sides of the interface alike
    const polyBoundaryMesh& pbm = foamCompat::boundary(m);
    const labelList& own = m.faceOwner();
    labelList group(foamCompat::identity(nRegions));
    auto root = [&group](label r)
    {
        while (group[r] != r)
        {
            r = group[r] = group[group[r]];
        }
        return r;
    };
    forAll(pbm, patchi)
    {
        if (!isA<cyclicAMIPolyPatch>(pbm[patchi]))
        {
            continue;
        }
        const label nbri =
            refCast<const cyclicAMIPolyPatch>(pbm[patchi]).neighbPatchID();
        boolList touched(nRegions, false);
        for (const label p : {patchi, nbri})
        {
            const polyPatch& pp = pbm[p];
            forAll(pp, i)
            {
                touched[cellRegion[own[pp.start() + i]]] = true;
            }
        }
        foamCompat::listCombineAllGather(touched, orEqOp<bool>());
        label first = -1;
        forAll(touched, r)
        {
            if (!touched[r])
            {
                continue;
            }
            const label rr = root(r);
            if (first < 0)
            {
                first = rr;
            }
            else if (rr != first)
            {
                group[rr] = first;
            }
        }
    }
    labelList groupIndex(nRegions, -1);
    label nGroups = 0;
    forAll(group, r)
    {
        label& gi = groupIndex[root(r)];
        if (gi < 0)
        {
            gi = nGroups++;
        }
    }
    if (nGroups < 2)
    {
        return false;
    }
    labelList cellGroup(m.nCells());
    forAll(cellGroup, celli)
    {
        cellGroup[celli] = groupIndex[root(cellRegion[celli])];
    }

    // Each region needs control points of its own; else one graph for all,
    // as before regions were told apart
    boolList controlled(nGroups, false);
    for (const labelHashSet* set : {&controlPatches_, &cornerPatches_})
    {
        for (const label patchi : set->toc())
        {
            const polyPatch& pp = pbm[patchi];
            forAll(pp, i)
            {
                controlled[cellGroup[own[pp.start() + i]]] = true;
            }
        }
    }
    foamCompat::listCombineAllGather(controlled, orEqOp<bool>());
    if (foamCompat::found(controlled, false))
    {
        Info<< typeName << ": " << nGroups << " disconnected mesh regions, "
            << "not all with a control patch of their own: one graph for "
            << "all of them" << endl;
        return false;
    }

    Info<< typeName << ": " << nGroups << " disconnected mesh regions "
        << "(graphPerRegion): a graph for each, of its own control patches"
        << endl;
    for (label gi = 0; gi < nGroups; ++gi)
    {
        bitSet cells(m.nCells());
        forAll(cellGroup, celli)
        {
            if (cellGroup[celli] == gi)
            {
                cells.set(celli);
            }
        }
        regions_.emplace_back(new regionMotion(*this, cells, gi));
    }
    return true;
}


void Foam::delaunayGraphMotion::holdAtRest
(
    vectorField& U
) const
{
    for (const label pointi : heldAtRest_)
    {
        U[pointi] = Zero;
    }
}


void Foam::delaunayGraphMotion::makeControls()
{
    clearGraphs();
    if (makeRegions())
    {
        return;
    }

    DynamicList<label> heldPoints;
    makeZone(heldPoints);

    // A scaling taken from a diffusivity that cannot serve this mesh is
    // dropped with a note (the user did not ask for it), a given one is an
    // error
    space_.reset
    (
        new delaunayGraphSpace
        (
            mesh(), points0(), graphScale_, coeffDict(),
            graphScaleFromDiffusivity_,
            zonePoints_.size() ? &zonePoints_ : nullptr
        )
    );
    if (space_->scaleDropped().size())
    {
        Info<< typeName << ": the diffusivity's directional factors give "
            << "the graph the scaling " << graphScale_ << ", which is not "
            << "used: " << space_->scaleDropped().c_str() << "." << endl;
        graphScale_ = space_->scale();
        graphScaleFromDiffusivity_ = false;
    }
    constraints_.reset
    (
        new displacementConstraints
        (
            pointDisplacement(), points0(), mirrorSlipPatches_
        )
    );
    controls_.reset
    (
        new delaunayGraphControls
        (
            mesh(), *space_, points0(), controlPatches_, cornerPatches_,
            constraints_->boundingPlanes(), coeffDict(),
            zonePoints_.size() ? &zonePoints_ : nullptr, heldPoints
        )
    );
    motionCheck_.reset(new meshMotionCheck(mesh()));

    // The graph policy, on this control set
    delaunayGraphUpdate::graphWriter writer;
    if (writeGraph_)
    {
        writer =
            [this]
            (
                const delaunayGraph::graph& g,
                const std::vector<double>& y,
                const word& timeName
            )
            {
                writeGraphVTK(g, y, timeName);
            };
    }
    graphUpdate_ = delaunayGraphUpdate::New
    (
        graphUpdateType_, *space_, *controls_, points0(), time(), writer
    );
    graphUpdate_->repairs
    (
        mapping_ != delaunayGraph::mapping::type::rotationAware
    );

    // Sliding patches that cannot be mirrored: named where the user asked
    // for images, they keep the constraint after the map
    const bool askedForImages =
        mirrorSlipPatches_ && coeffDict().found("mirrorSlipPatches");
    if (askedForImages && constraints_->boundingPlanes().empty())
    {
        WarningInFunction
            << "mirrorSlipPatches true in " << coeffDict().name()
            << ", but no symmetryPlane, symmetry, slip or fixedNormalSlip "
            << "patch is flat and bounds the mesh (every point on the "
            << "inner side of its plane): no patch is mirrored." << endl;
    }
    else if (askedForImages && constraints_->unboundingPatchNames().size())
    {
        WarningInFunction
            << "mirrorSlipPatches true in " << coeffDict().name()
            << ": the sliding patches "
            << flatOutput(constraints_->unboundingPatchNames())
            << " are not flat or do not bound the mesh (every point on "
            << "the inner side of their plane), so they have no images "
            << "and follow their constraints after the map." << endl;
    }

    const polyBoundaryMesh& pbm = foamCompat::boundary(mesh());

    // The control patches that give points (a zone's: those in it)
    DynamicList<word> patchNames;
    for (const label patchi : controlPatches_.sortedToc())
    {
        bool inZone = zonePoints_.empty();
        for (const label pointi : pbm[patchi].meshPoints())
        {
            inZone = inZone || zonePoints_.test(pointi);
        }
        if (returnReduce(inZone, orOp<bool>()))
        {
            patchNames.append(pbm[patchi].name());
        }
    }

    Info<< typeName << regionTag() << ": " << space_->nDim() << "D graph of "
        << controls_->size() << " control points from patches "
        << flatOutput(patchNames);
    if (cornerPatches_.size())
    {
        Info<< ", corners of "
            << flatOutput(wordList(pbm.names(), cornerPatches_.sortedToc()));
    }
    if (controls_->nImages())
    {
        Info<< ", " << controls_->nImages() << " of them images across "
            << "the plane(s) of "
            << flatOutput(constraints_->boundingPatchNames());
    }
    if (graphScale_ != vector::one)
    {
        Info<< ", coordinates scaled by " << graphScale_;
        if (graphScaleFromDiffusivity_)
        {
            Info<< " (1/sqrt of the diffusivity's directional factors)";
        }
    }
    Info<< ", graphUpdate " << graphUpdateType_
        << ", mapping " << mappingTypeNames[mapping_];
    if (mapping_ == delaunayGraph::mapping::type::adaptive)
    {
        Info<<
        (
            checkMeshMotion_
          ? " (barycentric; rotationAware where the mesh check refuses it)"
          : " (barycentric: no mesh check to refuse it)"
        );
    }
    Info<< endl;
}


void Foam::delaunayGraphMotion::clearGraphs()
{
    regions_.clear();
    graphUpdate_.clear();
    haloGraphs_ = -1;
    nearWall_.reset();
    nearWallGroups_.clear();
    controlHull_.clear();
}


delaunayGraph::mapping
Foam::delaunayGraphMotion::motionMapping() const
{
    delaunayGraph::mapping map;
    map.kind = mapping_;
    if (mapping_ != delaunayGraph::mapping::type::barycentric)
    {
        map.groups.assign
        (
            controls_->groups().begin(), controls_->groups().end()
        );
        map.threads = meshMotionCheck::threadsFor(mesh().nPoints());
    }
    return map;
}


std::vector<double> Foam::delaunayGraphMotion::moveFrom
(
    const locatedDelaunayGraph& from,
    const std::vector<double>& Y,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::mapping& map,
    const delaunayGraph::buildOptions& options,
    const bool oneMap
)
{
    delaunayGraph::motion mv
    (
        from.graph(), from.weights(), Y.data(), from.points().data(),
        space_->mappedPoints().size()
    );
    mv.maxLevels = oneMap ? 0 : maxSubSteps_;
    mv.map = map;
    mv.hooks.options = options;
    if (checkMeshMotion_)
    {
        mv.hooks.accept =
            [this, &from]
            (
                const double* d,
                const delaunayGraph::pointWeights* single
            )
            {
                return accept(d, single, from);
            };
    }

    // Whether the graph stays valid at Y, once: valid keeps the answer
    // the fixed policy found (everyStep's new graph is checked here), and
    // the motion does not count the inversions again
    mv.validAtY = from.valid(Y);

    try
    {
        return delaunayGraph::move(mv, from.disp().data(), stats).disp;
    }
    catch (const delaunayGraph::error& err)
    {
        if (oneMap)
        {
            throw;
        }
        FatalErrorInFunction
            << "Delaunay graph motion of mesh " << mesh().name()
            << " at time " << foamCompat::timeName(time()) << ":" << nl
            << "    " << err.what() << nl;
        if (checkMeshMotion_ && constraints_->patchNames().size())
        {
            FatalError
                << "    The points of the constraint patches "
                << flatOutput(constraints_->patchNames()) << " follow "
                << "their constraint after the map, which may squeeze the"
                << nl << "    cells beside them: give such a patch a "
                << "fixed-value condition (a control patch), or move the "
                << "body less." << nl;
        }
        FatalError
            << "    Nothing was written for this time."
            << exit(FatalError);
    }
    return std::vector<double>();
}


Foam::tmp<Foam::vectorField>
Foam::delaunayGraphMotion::constrain(const double* disp)
{
    tmp<vectorField> tmapped(new vectorField);
    space_->unproject(disp, tmapped.ref());

    vectorField U(tmapped());
    displacementConstraints::prescribe(pointDisplacement(), U);
    holdAtRest(U);
    pointDisplacement().primitiveFieldRef() = U;
    constraints_->apply(pointDisplacement(), U);

    return tmapped;
}


std::vector<int> Foam::delaunayGraphMotion::wallGroups
(
    const locatedDelaunayGraph& from,
    label& nOwn
) const
{
    // Every control point by its patch, the mirror images with their
    // originals' (so that the fits are symmetric about the sliding planes,
    // whose points then slide as the images do; SnakeRiverCanyon: 28.2
    // degrees at worst with them, 32.6 without)
    const label nc = from.graph().nControlPoints();
    const labelList& patchOf = controls_->groups();
    std::vector<int> groups(patchOf.begin(), patchOf.end());
    groups.resize(nc, -1);
    nOwn = min(nc, controls_->size() - controls_->nImages());
    return groups;
}


bool Foam::delaunayGraphMotion::blendCovers
(
    const std::vector<char>& moving
) const
{
    bool covered = bool(nearWall_);
    for (std::size_t g = 0; covered && g < moving.size(); ++g)
    {
        covered =
            !moving[g] || (g < nearWallGroups_.size() && nearWallGroups_[g]);
    }
    return covered;
}


std::vector<double> Foam::delaunayGraphMotion::nearWallDisplacement
(
    const locatedDelaunayGraph& from,
    const std::vector<double>& Y,
    const std::vector<char>* movingGroups
)
{
    if (nearWallScale_ <= 0)
    {
        return std::vector<double>();
    }
    const label nc = from.graph().nControlPoints();
    label nOwn = 0;
    std::vector<int> groups(wallGroups(from, nOwn));

    // Only the walls whose own motion is not affine (their images'
    // aside: an affine wall's mirrored is not affine): none, no blend
    // (and no set-up); one that starts to deform later, a blend made anew
    const std::vector<char> moving
    (
        movingGroups
      ? *movingGroups
      : delaunayGraph::nearWall::moving
        (
            from.graph().dim(), from.graph().points().data(), nOwn,
            groups.data(), Y.data()
        )
    );
    if (std::find(moving.begin(), moving.end(), 1) == moving.end())
    {
        return std::vector<double>();
    }
    // The blend outlives the graph it is made with: its fits and shares
    // are of its own configuration, the same control points at Y (a
    // rebuild of the graph, at each step with everyStep, cost a set-up of
    // the blend each: 0.3 s of the Table 1 case's 0.69 s step)
    if (!blendCovers(moving))
    {
        nearWallGroups_.resize(max(nearWallGroups_.size(), moving.size()), 0);
        for (std::size_t g = 0; g < moving.size(); ++g)
        {
            nearWallGroups_[g] = nearWallGroups_[g] || moving[g];
        }
        // The walls of other motions: the control points (not images) of
        // the patches not blended that do not slide
        std::vector<char> obstacles(nc, 0);
        {
            labelHashSet sliding;
            for (const word& name : constraints_->patchNames())
            {
                const label patchi =
                    foamCompat::findPatch(foamCompat::boundary(mesh()), name);
                if (patchi >= 0) sliding.insert(patchi);
            }
            for (label i = 0; i < nOwn; ++i)
            {
                const label g = groups[i];
                obstacles[i] =
                    g >= 0 && !sliding.found(g)
                 && !(g < label(nearWallGroups_.size()) && nearWallGroups_[g]);
            }
        }
        for (int& g : groups)
        {
            if (g >= 0 && !nearWallGroups_[g]) g = -1;
        }
        // The old blend freed first: the two are not held at once
        ++nBlends_;
        nearWall_.reset();
        nearWall_.reset
        (
            new delaunayGraph::nearWall
            (
                from.graph().dim(), from.graph().points().data(), nc,
                nOwn, groups.data(), obstacles.data(), from.weights(),
                from.points().data(),
                from.weights().size(), nearWallScale_, from.disp().data(),
                meshMotionCheck::threadsFor(label(from.weights().size()))
            )
        );
        Info<< typeName << ": near-wall blend of "
            << returnReduce(label(nearWall_->size()), sumOp<label>())
            << " (point, wall) pairs (nearWall " << nearWallScale_ << ")"
            << endl;
    }
    // Displacements from points0, as the graph's map
    std::vector<double> target(from.disp().size(), 0.0);
    nearWallShare_.assign(from.weights().size(), 0.0);
    if
    (
        !nearWall_->apply
        (
            Y.data(), target.data(), nearWallShare_.data(),
            meshMotionCheck::threadsFor(label(nearWall_->size()))
        )
    )
    {
        target.clear();
        nearWallShare_.clear();
    }
    return target;
}


const double* Foam::delaunayGraphMotion::blended
(
    const double* disp,
    std::vector<double>& buffer
) const
{
    if (nearWallStep_.empty())
    {
        return nullptr;
    }
    buffer.resize(nearWallStep_.size());
    const std::size_t n = nearWallShare_.size();
    const std::size_t dim = nearWallStep_.size()/n;
    for (std::size_t p = 0; p < n; ++p)
    {
        const double s = nearWallShare_[p];
        for (std::size_t b = 0; b < dim; ++b)
        {
            const std::size_t i = dim*p + b;
            buffer[i] = s > 0 ? (1 - s)*disp[i] + nearWallStep_[i] : disp[i];
        }
    }
    return buffer.data();
}


bool Foam::delaunayGraphMotion::accept
(
    const double* disp,
    const delaunayGraph::pointWeights* single,
    const locatedDelaunayGraph& from
)
{
    // The displacement that would be used: mapped, back in 3D, constrained.
    // OpenFOAM's constraints work on pointDisplacement(), which serves as
    // the scratch space: solve() writes what is accepted
    std::vector<double> buffer;
    const double* withBlend = blended(disp, buffer);
    bool valid = false;

    // Decided by all processors together: one may hold no blended point
    // (its share of the mesh away from the deforming walls) and checks its
    // plain map with the others' blended ones
    if (returnReduce(withBlend != nullptr, orOp<bool>()))
    {
        // Not one affine map per element: the whole check
        const tmp<vectorField> tmapped(constrain(withBlend ? withBlend : disp));
        valid =
            validMotion
            (
                pointDisplacement().primitiveField(), tmapped(), nullptr, from
            );
        if (!valid)
        {
            Info<< typeName << ": the near-wall blend refused by the mesh "
                << "check: mapped without it" << endl;
        }
    }
    if (!valid)
    {
        const tmp<vectorField> tmapped(constrain(disp));
        if
        (
            !validMotion
            (
                pointDisplacement().primitiveField(), tmapped(), single, from
            )
        )
        {
            return false;
        }
    }
    const vectorField& D = pointDisplacement().primitiveField();

    // What solve() writes if this is the motion's result
    acceptedDisp_.assign(disp, disp + from.disp().size());
    accepted_ = D;
    return true;
}


bool Foam::delaunayGraphMotion::validMotion
(
    const vectorField& D,
    const vectorField& mapped,
    const delaunayGraph::pointWeights* single,
    const locatedDelaunayGraph& from
) const
{
    const tmp<pointField> tnewPoints(movedPoints(D));
    const pointField& newPoints = tnewPoints();

    // One map of one valid graph (barycentric): a cell inside one element
    // moves by one positive affine map, unless the constraints moved one of
    // its points. The whole mesh's check is the faster where many cells
    // need one (a graph as fine as the mesh)
    const bitSet* straddling =
        single ? &from.straddlingCells(mesh()) : nullptr;
    const label nAll = returnReduce(mesh().nCells(), sumOp<label>());
    if
    (
        straddling
     && returnReduce(label(straddling->count()), sumOp<label>()) <= nAll/3
    )
    {
        // And the cells of the points the constraints moved (only where
        // the straddling cells alone leave the subset worth it)
        bitSet cells(*straddling);
        bitSet moved(D.size());
        forAll(D, pointi)
        {
            if (D[pointi] != mapped[pointi])
            {
                moved.set(pointi);
            }
        }
        if (moved.any())
        {
            motionCheck_->addPointCells(moved, cells);
        }

        if (zoneCells_.size())
        {
            cells &= zoneCells_;
        }
        if (returnReduce(label(cells.count()), sumOp<label>()) <= nAll/3)
        {
            return !motionCheck_->invalid(newPoints, cells);
        }
    }

    // A zone's solver: its cells alone (the others' points are not its)
    return
        zoneCells_.size()
      ? !motionCheck_->invalid(newPoints, zoneCells_)
      : !motionCheck_->invalid(newPoints);
}


void Foam::delaunayGraphMotion::checkDisplacement(const polyMesh& mesh)
{
    const word time(foamCompat::timeName(mesh.time()));
    auto found = [&](const word& name)
    {
        return foamCompat::headerOk<regIOobject>
        (
            IOobject(name, time, mesh, IOobject::MUST_READ),
            false
        );
    };

    // The fields of OpenFOAM's other displacement and velocity solvers, and
    // ours that read them
    const std::pair<const char*, const char*> inputs[] =
    {
        {"pointMotionU", "velocityDelaunayGraph"},
        {"pointMotionUx", "velocityDelaunayGraph"},
        {"pointMotionUy", "velocityDelaunayGraph"},
        {"pointMotionUz", "velocityDelaunayGraph"},
        {"pointDisplacementx", "displacementComponentDelaunayGraph"},
        {"pointDisplacementy", "displacementComponentDelaunayGraph"},
        {"pointDisplacementz", "displacementComponentDelaunayGraph"},
    };
    if (!found("pointDisplacement"))
    {
        for (const auto& input : inputs)
        {
            if (found(input.first))
            {
                FatalErrorInFunction
                    << "No pointDisplacement in " << mesh.time().timePath()
                    << ", but " << input.first << ": this case is set up "
                    << "for another of OpenFOAM's motion solvers. Use "
                    << "motionSolver " << input.second << ", which moves "
                    << "the mesh with that field and its conditions."
                    << exit(FatalError);
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::delaunayGraphMotion::delaunayGraphMotion
(
    const polyMesh& mesh,
    const word& type,
    const wordList& extraEntries
)
:
    mesh_(mesh),
    coeffsName_(type + "Coeffs"),
    extraEntries_(extraEntries)
{}


Foam::delaunayGraphMotion::delaunayGraphMotion
(
    const delaunayGraphMotion& whole,
    const bitSet& cells,
    const label regioni
)
:
    mesh_(whole.mesh_),
    coeffsName_(whole.coeffsName_),
    extraEntries_(whole.extraEntries_),
    controlPatches_(whole.controlPatches_),
    cornerPatches_(whole.cornerPatches_),
    graphUpdateType_(whole.graphUpdateType_),
    maxSubSteps_(whole.maxSubSteps_),
    writeGraph_(whole.writeGraph_),
    distributedGraph_(whole.distributedGraph_),
    checkMeshMotion_(whole.checkMeshMotion_),
    mapping_(whole.mapping_),
    mirrorSlipPatches_(whole.mirrorSlipPatches_),
    graphScale_(whole.graphScale_),
    graphScaleFromDiffusivity_(whole.graphScaleFromDiffusivity_),
    graphPerRegion_(false),
    regionCells_(cells),
    regioni_(regioni),
    nearWallScale_(whole.nearWallScale_)
{}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::delaunayGraphMotion::~delaunayGraphMotion()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::delaunayGraphMotion::movedPoints
(
    const vectorField& D
) const
{
    return points0() + D;
}


Foam::tmp<Foam::pointField>
Foam::delaunayGraphMotion::curPoints() const
{
    // No twoDCorrectPoints: delaunayGraphSpace moves both layers alike
    tmp<pointField> tnewPoints(movedPoints(pointDisplacement()));

    // A zone's solver moves its points only
    if (zonePoints_.size())
    {
        pointField& newPoints = tnewPoints.ref();
        const pointField& current = mesh().points();
        forAll(newPoints, pointi)
        {
            if (!zonePoints_.test(pointi))
            {
                newPoints[pointi] = current[pointi];
            }
        }
    }
    return tnewPoints;
}


bool Foam::delaunayGraphMotion::haloStep
(
    const vectorField& prescribed,
    std::vector<double>& Y,
    std::vector<double>& disp,
    const locatedDelaunayGraph*& from,
    delaunayGraph::motionStats& stats,
    const delaunayGraph::mapping& map,
    const delaunayGraph::buildOptions& options
)
{
    // Each processor's share of a kept graph reads its own vertices alone
    // (and a blend its walls'); not a graph written whole
    if
    (
        !Pstream::parRun() || !distributedGraph_ || !graphUpdate_.valid()
     || (writeGraph_ && time().writeTime())
    )
    {
        return false;
    }
    const std::vector<const locatedDelaunayGraph*> kept
    (
        graphUpdate_->kept()
    );
    if (kept.empty())
    {
        return false;
    }

    // The virtual corners' fit reads every control point on the hull of
    // points0: at rest (a fixed far field) they are at points0 to the bit,
    // else the step needs them all
    delaunayGraph::stopwatch gatherWatch;
    if (!controls_->atRest(prescribed, controlHull_))
    {
        stats.gatherTime += gatherWatch.seconds();
        return false;
    }

    // The halo, once for the kept graphs and the blend: the graphs'
    // vertices, the blend's walls
    if (haloGraphs_ != graphUpdate_->nGraphs() || haloBlends_ != nBlends_)
    {
        bitSet needed(controls_->size());
        for (const locatedDelaunayGraph* g : kept)
        {
            const delaunayGraph::graph& dg = g->graph();
            for (const int v : dg.elements())
            {
                const int k = dg.controlOf(v);
                if (k >= 0) needed.set(k);
            }
        }
        if (nearWall_)
        {
            for (const int k : nearWall_->walls())
            {
                needed.set(k);
            }
        }
        controls_->setHalo(needed.toc());
        haloGraphs_ = graphUpdate_->nGraphs();
        haloBlends_ = nBlends_;
    }
    Y = controls_->haloPositions(prescribed);
    const label nd = space_->nDim();
    const std::vector<double>& X0 = controls_->points0();
    for (const int k : controlHull_)
    {
        std::copy(&X0[nd*k], &X0[nd*k] + nd, &Y[nd*k]);
    }
    stats.gatherTime += gatherWatch.seconds();

    from = graphUpdate_->keptFor(Y);
    if (!from)
    {
        return false;
    }

    // The walls that deform: nearWallDisplacement's test, over every
    // processor's own control points; each blended already (its walls in
    // the halo), else the step makes a blend for it from all
    if (nearWallScale_ > 0)
    {
        label nOwn = 0;
        const std::vector<int> groups(wallGroups(*from, nOwn));
        const labelList& own = controls_->ownControls();

        const auto combine = [](const bool sum)
        {
            return [sum](std::vector<double>& values)
            {
                scalarList l(label(values.size()));
                std::copy(values.begin(), values.end(), l.begin());
                if (sum)
                {
                    foamCompat::listCombineAllGather(l, plusEqOp<scalar>());
                }
                else
                {
                    foamCompat::listCombineAllGather(l, maxEqOp<scalar>());
                }
                std::copy(l.begin(), l.end(), values.begin());
            };
        };
        const std::vector<char> moving
        (
            delaunayGraph::nearWall::moving
            (
                from->graph().dim(), from->graph().points().data(), nOwn,
                groups.data(), Y.data(),
                std::vector<int>(own.begin(), own.end()),
                combine(true), combine(false)
            )
        );
        if
        (
            std::find(moving.begin(), moving.end(), 1) != moving.end()
         && !blendCovers(moving)
        )
        {
            return false;
        }
        delaunayGraph::stopwatch watch;
        nearWallStep_ = nearWallDisplacement(*from, Y, &moving);
        stats.blendTime += watch.seconds();
    }

    // Mapped in one, else the step as it would be from all (the check's
    // refusal sub-steps, with graphs built on all control points)
    const delaunayGraph::motionStats before(stats);
    try
    {
        disp = moveFrom(*from, Y, stats, map, options, true);
    }
    catch (const delaunayGraph::error&)
    {
        const scalar tMap = stats.mapTime, tCheck = stats.checkTime;
        const scalar tBlend = stats.blendTime;
        stats = before;
        stats.mapTime = tMap;
        stats.checkTime = tCheck;
        stats.blendTime = tBlend;
        nearWallStep_.clear();
        nearWallShare_.clear();
        return false;
    }
    return true;
}


void Foam::delaunayGraphMotion::solve()
{
    if (!controls_ && regions_.empty())
    {
        makeControls();
    }
    if (regions_.size())
    {
        solveRegions();
        return;
    }

    // Displacement at the current configuration, before the update
    const vectorField oldDisp(pointDisplacement().primitiveField());

    // The prescribed displacement, once a step: the constraints' evaluation
    // inserts it (evaluating it here too computed a
    // sixDoFRigidBodyDisplacement body's forces and motion twice a step).
    // A region's motion: the whole mesh's did (solveRegions)
    if (regionCells_.empty())
    {
        pointDisplacement().boundaryFieldRef().updateCoeffs();
    }

    // The control points' targets: the prescribed values themselves, not
    // what OpenFOAM's constraint patches make of them where they meet
    vectorField prescribed(oldDisp);
    displacementConstraints::prescribe(pointDisplacement(), prescribed);
    holdAtRest(prescribed);
    delaunayGraph::motionStats stats;
    const delaunayGraph::mapping map(motionMapping());
    delaunayGraph::buildOptions options;
    if (Pstream::parRun())
    {
        options.combine = combineOverProcessors;
        options.distributed = distributedGraph_;
        options.stars = mapping_ != delaunayGraph::mapping::type::barycentric;
        options.rank = Pstream::myProcNo();
        options.nRanks = Pstream::nProcs();
        options.sum = [](const std::size_t n)
        {
            return std::size_t(returnReduce(label(n), sumOp<label>()));
        };
        options.gather = gatherOverProcessors;
    }
    acceptedDisp_.clear();

    // A step of the kept graph from the halo's values, else from all
    std::vector<double> Y, disp;
    const locatedDelaunayGraph* from = nullptr;
    haloStep_ = haloStep(prescribed, Y, disp, from, stats, map, options);
    if (!haloStep_)
    {
        delaunayGraph::stopwatch gatherWatch;
        Y = controls_->positions(prescribed);
        stats.gatherTime += gatherWatch.seconds();
        from = nullptr;
        disp.clear();
        acceptedDisp_.clear();
    }

    // 1. The graph the step starts from (none: nothing moves), its corners
    //    following the hull of points0 (found once, by the processors
    //    together)
    if (!haloStep_)
    {
        try
        {
            if (controlHull_.empty())
            {
                const std::vector<double>& X0 = controls_->points0();
                controlHull_ = delaunayGraph::hullPoints
                (
                    space_->nDim(), X0.data(), X0.size()/space_->nDim(),
                    options
                );
            }
            options.hull = &controlHull_;
            from = graphUpdate_->start(Y, oldDisp, stats, options);
        }
        catch (const delaunayGraph::error& err)
        {
            FatalErrorInFunction
                << "Delaunay graph of mesh " << mesh().name() << ": "
                << err.what() << exit(FatalError);
        }

        // The near-wall blend of this step, once for every candidate (none
        // in a halo's step: made there)
        delaunayGraph::stopwatch watch;
        nearWallStep_ =
            from ? nearWallDisplacement(*from, Y) : std::vector<double>();
        stats.blendTime += watch.seconds();
    }

    // 2. The motion to Y, sub-stepped where the graph would invert,
    //    accepted by the check of the constrained displacement
    //    A graph repaired where it inverts (graphUpdate fixed) maps the
    //    step in one map, or the step starts from a graph rebuilt whole
    //    (its points at two configurations, a repair is not sub-stepped;
    //    none with the rotation-aware map alone: makeControls)
    if (haloStep_)
    {
        // Mapped in one
    }
    else if (!from)
    {
        disp = space_->projectMapped(oldDisp);
    }
    else if (from->patchTime().size())
    {
        try
        {
            disp = moveFrom(*from, Y, stats, map, options, true);
        }
        catch (const delaunayGraph::error&)
        {
            Info<< typeName << regionTag() << ": the graph repaired where "
                << "it inverts does not map the step in one: rebuilt whole"
                << endl;
            acceptedDisp_.clear();
            from = graphUpdate_->rebuildWhole(oldDisp, stats, options);
            disp = moveFrom(*from, Y, stats, map, options);
        }
    }
    else
    {
        disp = moveFrom(*from, Y, stats, map, options);
    }
    if (from && writeGraph_ && time().writeTime())
    {
        writeGraphVTK(from->graph(), Y, foamCompat::timeName(time()));
    }

    // 3. The displacement that is used, written once: the accepted one as
    //    its check saw it, else the result constrained
    if (from && checkMeshMotion_)
    {
        if (disp != acceptedDisp_)
        {
            FatalErrorInFunction
                << "The motion's result is not the displacement its check "
                << "accepted" << abort(FatalError);
        }
        pointDisplacement().primitiveFieldRef().transfer(accepted_);
    }
    else
    {
        // Unchecked: the blend as it comes
        std::vector<double> buffer;
        const double* withBlend = blended(disp.data(), buffer);
        constrain(withBlend ? withBlend : disp.data());
    }
    nearWallStep_.clear();
    nearWallShare_.clear();

    writeLog(stats, from);
}


void Foam::delaunayGraphMotion::solveRegions()
{
    const vectorField oldDisp(pointDisplacement().primitiveField());
    pointDisplacement().boundaryFieldRef().updateCoeffs();

    // Each region's from the step's start (a region's motion uses the whole
    // field as its scratch space); its cells hold only its points, so that
    // the regions' accepted motions make a valid mesh together
    vectorField disp(oldDisp);
    for (const std::unique_ptr<delaunayGraphMotion>& region : regions_)
    {
        pointDisplacement().primitiveFieldRef() = oldDisp;
        region->solve();
        const vectorField& D = pointDisplacement().primitiveField();
        for (const label pointi : region->zonePoints_)
        {
            disp[pointi] = D[pointi];
        }
    }
    pointDisplacement().primitiveFieldRef().transfer(disp);
}


void Foam::delaunayGraphMotion::topologyChanged()
{
    // Point labels and points0 changed: no stale indices
    controls_.reset();
    motionCheck_.reset();
    clearGraphs();
}


// ************************************************************************* //
