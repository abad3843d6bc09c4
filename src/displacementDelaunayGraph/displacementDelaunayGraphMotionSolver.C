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

\*---------------------------------------------------------------------------*/

#include "displacementDelaunayGraphMotionSolver.H"
#include "delaunayGraph.H"
#include "foamCompat.H"
#include "addToRunTimeSelectionTable.H"
#include "fixedValuePointPatchFields.H"
#include "pointConstraints.H"
#include "twoDPointCorrector.H"
#include "emptyPolyPatch.H"
#include "mapPolyMesh.H"
#include "OFstream.H"
#include "SubField.H"

#include <algorithm>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(displacementDelaunayGraphMotionSolver, 0);

    addToRunTimeSelectionTable
    (
        motionSolver,
        displacementDelaunayGraphMotionSolver,
        dictionary
    );

    addToRunTimeSelectionTable
    (
        displacementMotionSolver,
        displacementDelaunayGraphMotionSolver,
        displacement
    );
}


const Foam::Enum
<
    Foam::displacementDelaunayGraphMotionSolver::graphUpdateType
>
Foam::displacementDelaunayGraphMotionSolver::graphUpdateTypeNames
({
    { graphUpdateType::FIXED, "fixed" },
    { graphUpdateType::EVERY_STEP, "everyStep" },
});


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


//- Concatenation of every processor's list, in processor order
std::vector<double> gatherAll(const std::vector<double>& local)
{
    using namespace Foam;

    if (!Pstream::parRun())
    {
        return local;
    }

    List<scalarList> all(Pstream::nProcs());
    scalarList& mine = all[Pstream::myProcNo()];
    mine.setSize(label(local.size()));
    std::copy(local.begin(), local.end(), mine.begin());

    foamCompat::allGatherList(all);

    std::vector<double> result;
    for (const scalarList& l : all)
    {
        result.insert(result.end(), l.begin(), l.end());
    }
    return result;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::labelHashSet
Foam::displacementDelaunayGraphMotionSolver::readPatchSet
(
    const word& key
) const
{
    const dictionary& dict = coeffDict();
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    labelHashSet ids;

    if (!dict.found(key))
    {
        return ids;
    }

    const wordRes names(dict.get<wordRes>(key));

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
                 && !polyPatch::constraintType(pbm[patchi].type())
                )
                {
                    ids.insert(patchi);
                }
            }
            continue;
        }

        const label patchi = pbm.findPatchID(name);

        if (patchi < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Unknown patch '" << name << "' in '" << key
                << "'. The patches of this mesh are " << nl
                << "    " << flatOutput(pbm.names()) << nl
                << exit(FatalIOError);
        }

        if (polyPatch::constraintType(pbm[patchi].type()))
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


void Foam::displacementDelaunayGraphMotionSolver::readCoeffs()
{
    const dictionary& dict = coeffDict();

    // A misspelt keyword is an error, not a silent default
    if (found(typeName + "Coeffs"))
    {
        const wordList valid
        ({
            "patches", "cornerPointPatches", "graphUpdate", "maxSubSteps",
            "writeGraph", "checkMeshMotion"
        });

        for (const entry& e : dict)
        {
            if (!valid.found(e.keyword()))
            {
                FatalIOErrorInFunction(dict)
                    << "Unknown entry '" << e.keyword() << "' in "
                    << dict.name() << nl
                    << "    Valid entries: " << flatOutput(valid) << nl
                    << exit(FatalIOError);
            }
        }
    }

    graphUpdate_ =
        graphUpdateTypeNames.getOrDefault("graphUpdate", dict, FIXED);

    maxSubSteps_ = dict.getOrDefault<label>("maxSubSteps", 6);

    if (maxSubSteps_ < 0 || maxSubSteps_ > 20)
    {
        FatalIOErrorInFunction(dict)
            << "maxSubSteps " << maxSubSteps_ << " in " << dict.name()
            << " is out of range: it counts halvings of a step (2^n "
            << "sub-steps), from 0 to 20." << exit(FatalIOError);
    }

    writeGraph_ = dict.getOrDefault<bool>("writeGraph", false);
    checkMeshMotion_ = dict.getOrDefault<bool>("checkMeshMotion", true);

    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    cornerPatches_ = readPatchSet("cornerPointPatches");

    if (dict.found("patches"))
    {
        controlPatches_ = readPatchSet("patches");
    }
    else
    {
        // Default: every non-constraint patch whose displacement is given
        controlPatches_.clear();
        forAll(pbm, patchi)
        {
            if
            (
                !polyPatch::constraintType(pbm[patchi].type())
             && isA<fixedValuePointPatchField<vector>>
                (
                    pointDisplacement_.boundaryField()[patchi]
                )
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
                pointDisplacement_.boundaryField()[patchi];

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

    controlReady_ = false;
    clearGraphs();
}


void Foam::displacementDelaunayGraphMotionSolver::calcGeometry()
{
    // 2D: empty patches, all faces parallel (any direction: OpenFOAM's own
    // nGeometricD() counts only axis-aligned ones)
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    bool hasEmpty = false;
    for (const polyPatch& pp : pbm)
    {
        hasEmpty = hasEmpty || (isA<emptyPolyPatch>(pp) && pp.size());
    }
    reduce(hasEmpty, orOp<bool>());

    nDim_ = hasEmpty ? 2 : 3;

    if (nDim_ == 2)
    {
        normal_ = twoDPointCorrector::New(mesh()).planeNormal();

        // Same plane on every processor, to the bit
        foamCompat::broadcast(normal_);

        scalar worst = 1;
        for (const polyPatch& pp : pbm)
        {
            if (!isA<emptyPolyPatch>(pp)) continue;
            for (const vector& sf : pp.faceAreas())
            {
                worst = min(worst, mag(sf & normal_)/(mag(sf) + VSMALL));
            }
        }
        reduce(worst, minOp<scalar>());

        if (worst < 1 - 1e-6)
        {
            FatalErrorInFunction
                << "Mesh " << mesh().name() << " has empty patches whose "
                << "faces are not all parallel (normal " << normal_
                << "): Delaunay graph motion works for 2D cases one cell "
                << "thick between two parallel empty patches, and for 3D."
                << exit(FatalError);
        }

        // e1 from the axis least aligned with the normal: exact for
        // axis-aligned cases
        const direction d = findMin(cmptMag(normal_));
        vector axis(Zero);
        axis[d] = 1;
        e1_ = axis - (axis & normal_)*normal_;
        e1_ /= mag(e1_);
        e2_ = normal_ ^ e1_;
    }
}


inline void Foam::displacementDelaunayGraphMotionSolver::project
(
    const vector& v,
    double* x
) const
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


std::vector<double>
Foam::displacementDelaunayGraphMotionSolver::projectMapped
(
    const UList<vector>& pf
) const
{
    std::vector<double> x(nDim_*mappedPoints_.size());
    forAll(mappedPoints_, i)
    {
        project(pf[mappedPoints_[i]], &x[nDim_*i]);
    }
    return x;
}


void Foam::displacementDelaunayGraphMotionSolver::unproject
(
    const std::vector<double>& disp,
    vectorField& D
) const
{
    const label nd = nDim_;
    D.setSize(mesh().nPoints());
    forAll(D, pointi)
    {
        const double* d = &disp[nd*pointToMapped_[pointi]];
        D[pointi] =
        (
            nd == 2
          ? d[0]*e1_ + d[1]*e2_
          : vector(d[0], d[1], d[2])
        );
    }
}


bool Foam::displacementDelaunayGraphMotionSolver::pairLayers
(
    const boolList& inFront
)
{
    const edgeList& edges = mesh().edges();
    const labelList& normalEdges =
        twoDPointCorrector::New(mesh()).normalEdgeIndices();

    if (2*normalEdges.size() != mesh().nPoints())
    {
        return false;
    }

    pointToMapped_.setSize(mesh().nPoints());
    pointToMapped_ = -1;
    DynamicList<label> front(normalEdges.size());

    for (const label edgei : normalEdges)
    {
        const edge& e = edges[edgei];
        if (inFront[e.start()] == inFront[e.end()])
        {
            return false;
        }
        const label fronti = inFront[e.start()] ? e.start() : e.end();
        const label backi = e.otherVertex(fronti);
        if (pointToMapped_[fronti] != -1 || pointToMapped_[backi] != -1)
        {
            return false;
        }
        pointToMapped_[fronti] = front.size();
        pointToMapped_[backi] = front.size();
        front.append(fronti);
    }

    mappedPoints_.transfer(front);
    return true;
}


void Foam::displacementDelaunayGraphMotionSolver::calcControlPoints()
{
    calcGeometry();

    const pointField& p0 = points0();
    const polyBoundaryMesh& pbm = mesh().boundaryMesh();

    // 2D: the graph lives in the front layer's plane
    boolList inLayer(p0.size(), true);
    if (nDim_ == 2)
    {
        const scalarField h(p0 & normal_);
        const scalar mid = 0.5*(gMin(h) + gMax(h));
        forAll(h, pointi)
        {
            inLayer[pointi] = (h[pointi] < mid);
        }
    }

    // Mapped points: the front layer with its back partners, else all
    if (nDim_ != 2 || !pairLayers(inLayer))
    {
        mappedPoints_ = identity(mesh().nPoints());
        pointToMapped_ = identity(mesh().nPoints());
    }

    // Points of the control patches, once each
    boolList isCandidate(p0.size(), false);
    for (const label patchi : controlPatches_.sortedToc())
    {
        for (const label pointi : pbm[patchi].meshPoints())
        {
            isCandidate[pointi] = inLayer[pointi];
        }
    }

    DynamicList<label> sources;
    std::vector<double> positions;
    double x[3];

    forAll(isCandidate, pointi)
    {
        if (isCandidate[pointi])
        {
            sources.append(pointi);
            project(p0[pointi], x);
            positions.insert(positions.end(), x, x + nDim_);
        }
    }

    // Corner patches: the corners of the bounding box, each moving with the
    // patch point nearest to it (found over all processors)
    for (const label patchi : cornerPatches_.sortedToc())
    {
        const labelList& meshPoints = pbm[patchi].meshPoints();

        FixedList<scalar, 3> lo(GREAT), hi(-GREAT);
        label nPatchPoints = 0;
        for (const label pointi : meshPoints)
        {
            if (!inLayer[pointi]) continue;
            project(p0[pointi], x);
            for (label k = 0; k < nDim_; ++k)
            {
                lo[k] = min(lo[k], x[k]);
                hi[k] = max(hi[k], x[k]);
            }
            ++nPatchPoints;
        }
        for (label k = 0; k < nDim_; ++k)
        {
            reduce(lo[k], minOp<scalar>());
            reduce(hi[k], maxOp<scalar>());
        }
        if (returnReduce(nPatchPoints, sumOp<label>()) == 0)
        {
            FatalIOErrorInFunction(coeffDict())
                << "Patch '" << pbm[patchi].name() << "' in "
                << "'cornerPointPatches' has no points." << exit(FatalIOError);
        }

        for (label c = 0; c < (1 << nDim_); ++c)
        {
            double corner[3];
            for (label k = 0; k < nDim_; ++k)
            {
                corner[k] = ((c >> k) & 1) ? hi[k] : lo[k];
            }

            scalar best = GREAT;
            label bestPoint = -1;
            for (const label pointi : meshPoints)
            {
                if (!inLayer[pointi]) continue;
                project(p0[pointi], x);
                scalar d2 = 0;
                for (label k = 0; k < nDim_; ++k)
                {
                    d2 += sqr(x[k] - corner[k]);
                }
                if (d2 < best)
                {
                    best = d2;
                    bestPoint = pointi;
                }
            }

            // The nearest over all processors; lowest processor on a tie
            const scalar globalBest = returnReduce(best, minOp<scalar>());
            const label owner = returnReduce
            (
                (bestPoint >= 0 && best == globalBest)
              ? Pstream::myProcNo() : Pstream::nProcs(),
                minOp<label>()
            );

            if (owner == Pstream::myProcNo())
            {
                sources.append(bestPoint);
                positions.insert(positions.end(), corner, corner + nDim_);
            }
        }
    }

    controlSources_.transfer(sources);

    // Every processor: all candidates, sorted by coordinates, merged where
    // they coincide (points shared by patches or processors), so that the
    // graph is the serial one
    const std::vector<double> gathered = gatherAll(positions);
    const label nGathered = label(gathered.size())/nDim_;
    const label nd = nDim_;

    labelList order(identity(nGathered));
    std::stable_sort
    (
        order.begin(),
        order.end(),
        [&](const label a, const label b)
        {
            return std::lexicographical_compare
            (
                &gathered[nd*a], &gathered[nd*a] + nd,
                &gathered[nd*b], &gathered[nd*b] + nd
            );
        }
    );

    DynamicList<label> unique(nGathered);
    for (const label i : order)
    {
        if
        (
            unique.empty()
         || !std::equal
            (
                &gathered[nd*i], &gathered[nd*i] + nd,
                &gathered[nd*unique.last()]
            )
        )
        {
            unique.append(i);
        }
    }
    controlGathered_.transfer(unique);

    controlPoints0_.resize(nd*controlGathered_.size());
    forAll(controlGathered_, k)
    {
        std::copy
        (
            &gathered[nd*controlGathered_[k]],
            &gathered[nd*controlGathered_[k]] + nd,
            &controlPoints0_[nd*k]
        );
    }

    Info<< typeName << ": " << nDim_ << "D graph of "
        << controlGathered_.size() << " control points from patches "
        << flatOutput(wordList(pbm.names(), controlPatches_.sortedToc()));
    if (cornerPatches_.size())
    {
        Info<< ", corners of "
            << flatOutput(wordList(pbm.names(), cornerPatches_.sortedToc()));
    }
    Info<< ", graphUpdate " << graphUpdateTypeNames[graphUpdate_] << endl;

    controlReady_ = true;
    clearGraphs();
}


void Foam::displacementDelaunayGraphMotionSolver::clearGraphs()
{
    graph0_.reset();
    weights0_.reset();
    points0Mapped_.clear();
    checkCells_.clear();
    checkCellsOf_ = nullptr;
    graphB_.reset();
    weightsB_.reset();
    pointsB_.clear();
    dispB_.clear();
    timeB_.clear();
}


Foam::bitSet Foam::displacementDelaunayGraphMotionSolver::cellsToCheck
(
    const delaunayGraph::pointWeights& w
) const
{
    const labelListList& cellPoints = mesh().cellPoints();
    bitSet check(mesh().nCells());
    forAll(cellPoints, celli)
    {
        const labelList& cp = cellPoints[celli];
        const int e = w.elements[pointToMapped_[cp[0]]];
        bool inOne = e >= 0 && w.occupied[e];
        for (label k = 1; inOne && k < cp.size(); ++k)
        {
            inOne = w.elements[pointToMapped_[cp[k]]] == e;
        }
        if (!inOne)
        {
            check.set(celli);
        }
    }
    return check;
}


std::vector<double>
Foam::displacementDelaunayGraphMotionSolver::controlValues
(
    const UList<vector>& pf
) const
{
    std::vector<double> local(nDim_*controlSources_.size());
    forAll(controlSources_, i)
    {
        project(pf[controlSources_[i]], &local[nDim_*i]);
    }

    const std::vector<double> gathered = gatherAll(local);

    std::vector<double> values(nDim_*controlGathered_.size());
    forAll(controlGathered_, k)
    {
        std::copy
        (
            &gathered[nDim_*controlGathered_[k]],
            &gathered[nDim_*controlGathered_[k]] + nDim_,
            &values[nDim_*k]
        );
    }
    return values;
}


std::vector<double>
Foam::displacementDelaunayGraphMotionSolver::controlPositions
(
    const UList<vector>& disp
) const
{
    std::vector<double> x(controlValues(disp));
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        x[i] += controlPoints0_[i];
    }
    return x;
}


void Foam::displacementDelaunayGraphMotionSolver::writeLog
(
    const delaunayGraph::motionStats& stats
) const
{
    const label nOutside =
        returnReduce(label(stats.nOutside), sumOp<label>());
    const scalar tBuild = returnReduce(stats.buildTime, maxOp<scalar>());
    const scalar tLocate = returnReduce(stats.locateTime, maxOp<scalar>());
    const scalar tMap = returnReduce(stats.mapTime, maxOp<scalar>());
    const scalar tCheck = returnReduce(stats.checkTime, maxOp<scalar>());

    const delaunayGraph::graph* g = graph0_.get();

    Info<< typeName << ": graph ";
    if (graphB_ && !timeB_.empty())
    {
        g = graphB_.get();
        Info<< "of time " << timeB_ << ", ";
    }
    if (g)
    {
        Info<< g->nVertices() << " vertices "
            << g->nElements() << (nDim_ == 2 ? " triangles" : " tetrahedra")
            << " (" << g->nFlatElements() << " flat)";
    }
    else
    {
        Info<< controlGathered_.size() << " control points";
    }
    Info<< ", " << stats.nSubSteps << " sub-step(s)"
        << " (" << stats.nGraphBuilds << " build(s), "
        << stats.nRejected << " rejected)"
        << ", " << nOutside << " point(s) outside the hull"
        << "; build " << formatSeconds(tBuild).c_str()
        << ", locate " << formatSeconds(tLocate).c_str()
        << ", map " << formatSeconds(tMap).c_str();
    if (checkMeshMotion_)
    {
        Info<< ", mesh check " << formatSeconds(tCheck).c_str();
    }
    Info<< endl;
}


void Foam::displacementDelaunayGraphMotionSolver::writeGraphVTK
(
    const delaunayGraph::graph& g,
    const std::vector<double>& y,
    const word& timeName
) const
{
    // 2D graphs live in the front layer's plane (a reduction: all call it)
    const scalar h0 =
        nDim_ == 2 ? gMin(scalarField(points0() & normal_)) : scalar(0);

    if (!Pstream::master())
    {
        return;
    }

    const fileName dir
    (
        time().globalPath()/"postProcessing"/"delaunayGraph"/timeName
    );
    mkDir(dir);
    OFstream os(dir/"graph.vtk");
    os.precision(12);

    const std::vector<double> x(g.allPoints(y.data()));
    const label nd = nDim_;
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
        const vector p =
        (
            nd == 2
          ? x[2*i]*e1_ + x[2*i + 1]*e2_ + h0*normal_
          : vector(x[3*i], x[3*i + 1], x[3*i + 2])
        );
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
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::displacementDelaunayGraphMotionSolver::
displacementDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    displacementMotionSolver(mesh, dict, typeName),
    graphUpdate_(FIXED),
    maxSubSteps_(6),
    writeGraph_(false),
    checkMeshMotion_(true),
    nDim_(3),
    e1_(1, 0, 0),
    e2_(0, 1, 0),
    normal_(0, 0, 1),
    controlReady_(false),
    checkCellsOf_(nullptr),
    motionCheck_(mesh)
{
    readCoeffs();
}


Foam::displacementDelaunayGraphMotionSolver::
displacementDelaunayGraphMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict,
    const pointVectorField& pointDisplacement,
    const pointIOField& points0
)
:
    displacementMotionSolver(mesh, dict, pointDisplacement, points0, typeName),
    graphUpdate_(FIXED),
    maxSubSteps_(6),
    writeGraph_(false),
    checkMeshMotion_(true),
    nDim_(3),
    e1_(1, 0, 0),
    e2_(0, 1, 0),
    normal_(0, 0, 1),
    controlReady_(false),
    checkCellsOf_(nullptr),
    motionCheck_(mesh)
{
    readCoeffs();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::displacementDelaunayGraphMotionSolver::
~displacementDelaunayGraphMotionSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::displacementDelaunayGraphMotionSolver::curPoints() const
{
    // No twoDCorrectPoints: see solve()
    return points0() + pointDisplacement_.primitiveField();
}


void Foam::displacementDelaunayGraphMotionSolver::solve()
{
    if (!controlReady_)
    {
        calcControlPoints();
    }

    const label nMapped = mappedPoints_.size();
    const label nd = nDim_;

    // Displacement at the current configuration, before the update
    const vectorField oldDisp(pointDisplacement_.primitiveField());

    // Prescribed displacement into the control points
    pointDisplacement_.boundaryFieldRef().updateCoeffs();
    pointDisplacement_.correctBoundaryConditions();

    const std::vector<double> Y
    (
        controlPositions(pointDisplacement_.primitiveField())
    );

    delaunayGraph::motionStats stats;
    std::vector<double> disp;

    delaunayGraph::motionHooks hooks;

    // Decomposed: the elements that hold points on any processor, so that
    // every processor sub-steps alike (and as the serial run)
    if (Pstream::parRun())
    {
        hooks.combineOccupied = [](std::vector<char>& occupied)
        {
            boolList any(label(occupied.size()));
            std::copy(occupied.begin(), occupied.end(), any.begin());
            foamCompat::listCombineAllGather(any, orEqOp<bool>());
            std::copy(any.begin(), any.end(), occupied.begin());
        };
    }

    // The moved mesh must have no inverted cell: a motion that would invert
    // some is done again in more sub-steps
    if (checkMeshMotion_)
    {
        hooks.accept =
            [this](const double* d, const delaunayGraph::pointWeights* single)
        {
            vectorField D;
            unproject
            (
                std::vector<double>(d, d + nDim_*mappedPoints_.size()), D
            );
            const pointField newPoints(points0() + D);

            // One map of one valid graph: only the cells that straddle its
            // elements can invert. OpenFOAM's whole-mesh check is the
            // faster where most do (a graph as fine as the mesh)
            bitSet straddling;
            const bitSet* cells = nullptr;
            if
            (
                single
             && (single == weights0_.get() || single == weightsB_.get())
            )
            {
                // A fixed graph's: once
                if (checkCellsOf_ != single)
                {
                    checkCells_ = cellsToCheck(*single);
                    checkCellsOf_ = single;
                }
                cells = &checkCells_;
            }
            else if (single)
            {
                straddling = cellsToCheck(*single);
                cells = &straddling;
            }
            if
            (
                !cells
             || returnReduce(label(cells->count()), sumOp<label>())
              > returnReduce(mesh().nCells(), sumOp<label>())/3
            )
            {
                return !mesh().checkMeshMotion(newPoints, false);
            }
            return !motionCheck_.invalid(newPoints, *cells);
        };
    }

    try
    {
        if (graphUpdate_ == FIXED)
        {
            // Graph on points0 once; each step maps the total displacement
            if (!graph0_)
            {
                points0Mapped_ = projectMapped(points0());
                weights0_.reset(new delaunayGraph::pointWeights);
                graph0_ = delaunayGraph::buildAndLocate
                (
                    nd, controlPoints0_.data(), controlGathered_.size(),
                    points0Mapped_.data(), nMapped, *weights0_, stats,
                    nullptr, hooks.combineOccupied
                );

                if (writeGraph_)
                {
                    writeGraphVTK
                    (
                        *graph0_,
                        controlPoints0_,
                        time().timeName(time().startTime().value())
                    );
                }
            }

            if (writeGraph_ && time().writeTime())
            {
                writeGraphVTK(*graph0_, Y, time().timeName());
            }

            const delaunayGraph::graph* g = graph0_.get();
            const delaunayGraph::pointWeights* w = weights0_.get();
            const std::vector<double>* P = &points0Mapped_;
            disp.assign(nd*nMapped, 0.0);

            // Where the graph on points0 would invert: the graph rebuilt
            // last, or one rebuilt on the current configuration, and the
            // step from there (unless that is points0: the graph on points0
            // then sub-steps)
            if
            (
                graph0_->nInverted(Y.data(), weights0_.get())
             && returnReduce(gMax(mag(oldDisp)) > 0, orOp<bool>())
            )
            {
                if (!graphB_ || graphB_->nInverted(Y.data(), weightsB_.get()))
                {
                    const std::vector<double> X(controlPositions(oldDisp));
                    pointsB_ = projectMapped(points0() + oldDisp);
                    dispB_ = projectMapped(oldDisp);
                    if (checkCellsOf_ == weightsB_.get())
                    {
                        checkCellsOf_ = nullptr;
                    }
                    weightsB_.reset(new delaunayGraph::pointWeights);
                    graphB_ = delaunayGraph::buildAndLocate
                    (
                        nd, X.data(), controlGathered_.size(),
                        pointsB_.data(), nMapped, *weightsB_, stats,
                        nullptr, hooks.combineOccupied
                    );
                    timeB_ = time().timeName
                    (
                        time().value() - time().deltaTValue()
                    );
                }
                g = graphB_.get();
                w = weightsB_.get();
                P = &pointsB_;
                disp = dispB_;
            }
            else
            {
                timeB_.clear();
            }

            delaunayGraph::move
            (
                *g, *w, Y.data(), P->data(), nMapped, disp.data(),
                maxSubSteps_, stats, hooks
            );
        }
        else
        {
            // Graph on the current configuration; maps the increment
            const std::vector<double> X(controlPositions(oldDisp));

            disp = projectMapped(oldDisp);

            if (X != Y)
            {
                const std::vector<double> P
                (
                    projectMapped(points0() + oldDisp)
                );

                delaunayGraph::pointWeights w;
                const std::unique_ptr<delaunayGraph::graph> g
                (
                    delaunayGraph::buildAndLocate
                    (
                        nd, X.data(), controlGathered_.size(), P.data(),
                        nMapped, w, stats, nullptr, hooks.combineOccupied
                    )
                );

                if (writeGraph_ && time().writeTime())
                {
                    writeGraphVTK(*g, X, time().timeName() + "-before");
                    writeGraphVTK(*g, Y, time().timeName());
                }

                delaunayGraph::move
                (
                    *g, w, Y.data(), P.data(), nMapped, disp.data(),
                    maxSubSteps_, stats, hooks
                );
            }
        }
    }
    catch (const delaunayGraph::error& err)
    {
        FatalErrorInFunction
            << "Delaunay graph motion of mesh " << mesh().name()
            << " at time " << time().timeName() << ":" << nl
            << "    " << err.what() << nl
            << "    Nothing was written for this time."
            << exit(FatalError);
    }

    // Back to 3D
    unproject(disp, pointDisplacement_.primitiveFieldRef());

    // Prescribed values exactly, constraint patches as OpenFOAM does. Not
    // OpenFOAM's 2D correction: it averages the layers, which changes a
    // mesh whose layers differ in the last bit even with no motion, where
    // the map above moves both layers alike and keeps them in their planes
    pointConstraints::New(pointMesh::New(mesh())).constrain
    (
        pointDisplacement_,
        false
    );

    writeLog(stats);
}


void Foam::displacementDelaunayGraphMotionSolver::updateMesh
(
    const mapPolyMesh& mpm
)
{
    displacementMotionSolver::updateMesh(mpm);

    // Point labels and points0 changed: no stale indices
    controlReady_ = false;
    clearGraphs();
}


bool Foam::displacementDelaunayGraphMotionSolver::read()
{
    if (displacementMotionSolver::read())
    {
        readCoeffs();
        return true;
    }

    return false;
}


// ************************************************************************* //
