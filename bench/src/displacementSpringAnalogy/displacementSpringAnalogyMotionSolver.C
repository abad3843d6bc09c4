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

#include "displacementSpringAnalogyMotionSolver.H"
#include "addToRunTimeSelectionTable.H"
#include "pointConstraints.H"
#include "pointConstraint.H"
#include "pointMesh.H"
#include "slipPointPatchField.H"
#include "mapPolyMesh.H"
#include "clockTime.H"

#include <algorithm>
#include <utility>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(displacementSpringAnalogyMotionSolver, 0);

    addToRunTimeSelectionTable
    (
        motionSolver,
        displacementSpringAnalogyMotionSolver,
        dictionary
    );

    addToRunTimeSelectionTable
    (
        displacementMotionSolver,
        displacementSpringAnalogyMotionSolver,
        displacement
    );
}


const Foam::Enum
<
    Foam::displacementSpringAnalogyMotionSolver::predictorType
>
Foam::displacementSpringAnalogyMotionSolver::predictorTypeNames
({
    { predictorType::NONE, "none" },
    { predictorType::PREVIOUS, "previous" },
    { predictorType::EXTRAPOLATE, "extrapolate" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::displacementSpringAnalogyMotionSolver::readCoeffs()
{
    if (Pstream::parRun())
    {
        FatalErrorInFunction
            << "The reference spring analogy is serial only: a parallel "
            << "version needs the springs across processor boundaries "
            << "(coupled edges) synchronised." << exit(FatalError);
    }

    const dictionary& dict = coeffDict();

    // A misspelt keyword is an error, not a silent default
    if (found(typeName + "Coeffs"))
    {
        const wordList valid({"maxIter", "tolerance", "predictor"});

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

    maxIter_ = dict.getOrDefault<label>("maxIter", 50);
    tolerance_ = dict.getOrDefault<scalar>("tolerance", 1e-6);
    predictor_ =
        predictorTypeNames.getOrDefault("predictor", dict, EXTRAPOLATE);

    if (maxIter_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "maxIter " << maxIter_ << " in " << dict.name()
            << " is negative." << exit(FatalIOError);
    }

    if (tolerance_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "tolerance " << tolerance_ << " in " << dict.name()
            << " is negative." << exit(FatalIOError);
    }
}


void Foam::displacementSpringAnalogyMotionSolver::calcAddressing()
{
    const pointBoundaryMesh& pbm = pointMesh::New(mesh()).boundary();

    // Springs across a coupled patch would need both sides' points
    forAll(pbm, patchi)
    {
        if (pbm[patchi].coupled())
        {
            FatalErrorInFunction
                << "Patch '" << pbm[patchi].name() << "' of mesh "
                << mesh().name() << " is coupled (" << pbm[patchi].type()
                << "): the reference spring analogy does not synchronise "
                << "the springs across coupled edges." << exit(FatalError);
        }
    }

    const label nPoints = mesh().nPoints();
    const edgeList& edges = mesh().edges();

    // CSR of the point-point graph: each edge in both rows
    offsets_.assign(nPoints + 1, 0);
    for (const edge& e : edges)
    {
        ++offsets_[e.first() + 1];
        ++offsets_[e.second() + 1];
    }
    for (label i = 0; i < nPoints; ++i)
    {
        offsets_[i + 1] += offsets_[i];
    }

    neighbours_.resize(offsets_[nPoints]);
    {
        std::vector<label> next(offsets_.begin(), offsets_.end() - 1);
        for (const edge& e : edges)
        {
            neighbours_[next[e.first()]++] = e.second();
            neighbours_[next[e.second()]++] = e.first();
        }
    }

    // Rows in increasing order: closer gathers in the sweep
    for (label i = 0; i < nPoints; ++i)
    {
        std::sort
        (
            neighbours_.begin() + offsets_[i],
            neighbours_.begin() + offsets_[i + 1]
        );
    }

    stiffness_.setSize(label(neighbours_.size()));
    stiffness_ = 0;
    invDiag_.setSize(nPoints);
    invDiag_ = 0;

    // Fixed: every point of a patch whose condition fixes the value
    boolList isFixed(nPoints, false);
    forAll(pbm, patchi)
    {
        if (pointDisplacement_.boundaryField()[patchi].fixesValue())
        {
            for (const label pointi : pbm[patchi].meshPoints())
            {
                isFixed[pointi] = true;
            }
        }
    }

    DynamicList<label> freePoints(nPoints);
    DynamicList<label> fixedPoints;
    forAll(isFixed, pointi)
    {
        if (isFixed[pointi])
        {
            fixedPoints.append(pointi);
        }
        else
        {
            freePoints.append(pointi);
        }
    }
    freePoints_.transfer(freePoints);
    fixedPoints_.transfer(fixedPoints);

    // Constraints of the free points, accumulated over their patches as
    // pointConstraints does for points on several patches. A slip condition
    // on a plain patch is the plane of its point normal, which its evaluate
    // imposes at the end: imposed in every sweep too, so that the
    // neighbours see the values that will be kept
    Map<pointConstraint> constraints;
    forAll(pbm, patchi)
    {
        const pointPatch& pp = pbm[patchi];
        const labelList& meshPoints = pp.meshPoints();
        const bool isSlip =
            isType<slipPointPatchField<vector>>
            (
                pointDisplacement_.boundaryField()[patchi]
            );

        forAll(meshPoints, i)
        {
            const label pointi = meshPoints[i];
            if (!isFixed[pointi])
            {
                pointConstraint pc;
                const auto iter = constraints.cfind(pointi);
                if (iter.found())
                {
                    pc = iter.val();
                }
                pp.applyConstraint(i, pc);
                if (isSlip)
                {
                    pc.applyConstraint(pp.pointNormals()[i]);
                }
                if (pc.first() > 0)
                {
                    constraints.set(pointi, pc);
                }
            }
        }
    }

    constraintIndex_.setSize(nPoints);
    constraintIndex_ = -1;
    constraintTensors_.setSize(constraints.size());
    label nc = 0;
    for (const label pointi : constraints.sortedToc())
    {
        constraintIndex_[pointi] = nc;
        constraintTensors_[nc] = constraints[pointi].constraintTransformation();
        ++nc;
    }

    Info<< typeName << ": " << edges.size() << " springs, "
        << freePoints_.size() << " free points (" << nc << " constrained), "
        << fixedPoints_.size() << " fixed points" << endl;

    addressingReady_ = true;
}


void Foam::displacementSpringAnalogyMotionSolver::calcStiffness
(
    const pointField& x
)
{
    const label* off = offsets_.data();
    const label* nbr = neighbours_.data();
    scalar* k = stiffness_.data();

    // Only the free rows are used
    for (const label i : freePoints_)
    {
        const vector& xi = x[i];
        scalar sum = 0;
        for (label c = off[i]; c < off[i + 1]; ++c)
        {
            // A collapsed edge would be an infinite spring
            const scalar kc = 1.0/max(mag(x[nbr[c]] - xi), VSMALL);
            k[c] = kc;
            sum += kc;
        }
        invDiag_[i] = (sum > 0 ? 1.0/sum : 0);
    }
}


bool Foam::displacementSpringAnalogyMotionSolver::updateHistory()
{
    const label nPoints = mesh().nPoints();
    const label timeIndex = time().timeIndex();

    if (timeIndex == curTimeIndex_)
    {
        // Solved again within the step (e.g. outer correctors)
        return false;
    }

    if (curTimeIndex_ >= 0)
    {
        increment2_.transfer(increment1_);
        increment1_.transfer(stepIncrement_);
        ++nHistory_;
    }

    stepIncrement_.setSize(nPoints);
    stepIncrement_ = Zero;
    curTimeIndex_ = timeIndex;

    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::displacementSpringAnalogyMotionSolver::
displacementSpringAnalogyMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict
)
:
    displacementMotionSolver(mesh, dict, typeName),
    maxIter_(50),
    tolerance_(1e-6),
    predictor_(EXTRAPOLATE),
    addressingReady_(false),
    curTimeIndex_(-1),
    nHistory_(0)
{
    readCoeffs();
}


Foam::displacementSpringAnalogyMotionSolver::
displacementSpringAnalogyMotionSolver
(
    const polyMesh& mesh,
    const IOdictionary& dict,
    const pointVectorField& pointDisplacement,
    const pointIOField& points0
)
:
    displacementMotionSolver(mesh, dict, pointDisplacement, points0, typeName),
    maxIter_(50),
    tolerance_(1e-6),
    predictor_(EXTRAPOLATE),
    addressingReady_(false),
    curTimeIndex_(-1),
    nHistory_(0)
{
    readCoeffs();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::displacementSpringAnalogyMotionSolver::
~displacementSpringAnalogyMotionSolver()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::pointField>
Foam::displacementSpringAnalogyMotionSolver::curPoints() const
{
    return points0() + pointDisplacement_.primitiveField();
}


void Foam::displacementSpringAnalogyMotionSolver::solve()
{
    const clockTime watch;

    if (!addressingReady_)
    {
        calcAddressing();
    }

    const bool newStep = updateHistory();

    vectorField& pd = pointDisplacement_.primitiveFieldRef();

    // Springs of the current configuration, before the update (Batina)
    const vectorField oldDisp(pd);
    calcStiffness(points0() + oldDisp);

    // Prescribed displacement into the fixed points
    pointDisplacement_.boundaryFieldRef().updateCoeffs();
    pointDisplacement_.correctBoundaryConditions();

    // Increments: a is the current iterate, b the next
    vectorField bufA(pd.size(), Zero);

    scalar maxBoundary = 0;
    for (const label i : fixedPoints_)
    {
        bufA[i] = pd[i] - oldDisp[i];
        maxBoundary = max(maxBoundary, magSqr(bufA[i]));
    }
    maxBoundary = Foam::sqrt(maxBoundary);

    label nIter = 0;
    scalar residual = 0;
    word predictorUsed("none");

    // No boundary motion: the increment is zero (the fixed point), whatever
    // the predictor says
    if (maxBoundary > VSMALL && freePoints_.size())
    {
        // Predictor on the first solve of a step; a repeated solve within
        // the step starts from the increment already made, i.e. zero
        if (newStep && predictor_ != NONE && nHistory_ > 0)
        {
            const bool extrapolate =
                (predictor_ == EXTRAPOLATE && nHistory_ > 1);
            predictorUsed =
                predictorTypeNames[extrapolate ? EXTRAPOLATE : PREVIOUS];

            for (const label i : freePoints_)
            {
                vector d =
                (
                    extrapolate
                  ? 2*increment1_[i] - increment2_[i]
                  : increment1_[i]
                );
                const label ci = constraintIndex_[i];
                if (ci >= 0)
                {
                    d = (constraintTensors_[ci] & d);
                }
                bufA[i] = d;
            }
        }

        vectorField bufB(bufA);

        const label* off = offsets_.data();
        const label* nbr = neighbours_.data();
        const scalar* k = stiffness_.data();
        const scalar* invDiag = invDiag_.data();
        const label* cIndex = constraintIndex_.cdata();
        const tensor* cTensor = constraintTensors_.cdata();
        const label* freeBegin = freePoints_.cdata();
        const label* freeEnd = freeBegin + freePoints_.size();

        // The fixed entries are equal in both buffers and never written
        vector* a = bufA.data();
        vector* b = bufB.data();

        const scalar stop = sqr(tolerance_*maxBoundary);

        while (nIter < maxIter_)
        {
            scalar maxChange = 0;

            for (const label* fp = freeBegin; fp != freeEnd; ++fp)
            {
                const label i = *fp;

                scalar sx = 0, sy = 0, sz = 0;
                for (label c = off[i]; c < off[i + 1]; ++c)
                {
                    const vector& dj = a[nbr[c]];
                    const scalar kc = k[c];
                    sx += kc*dj.x();
                    sy += kc*dj.y();
                    sz += kc*dj.z();
                }

                vector di(sx*invDiag[i], sy*invDiag[i], sz*invDiag[i]);

                // Stay on the symmetry plane, wedge or empty side
                if (cIndex[i] >= 0)
                {
                    di = (cTensor[cIndex[i]] & di);
                }

                maxChange = max(maxChange, magSqr(di - a[i]));
                b[i] = di;
            }

            std::swap(a, b);
            ++nIter;

            residual = Foam::sqrt(maxChange)/maxBoundary;
            if (maxChange < stop)
            {
                break;
            }
        }

        for (const label i : freePoints_)
        {
            pd[i] = oldDisp[i] + a[i];
        }
    }
    else
    {
        for (const label i : freePoints_)
        {
            pd[i] = oldDisp[i];
        }
    }

    // Prescribed values exactly, constraint patches as OpenFOAM does
    pointConstraints::New(pointMesh::New(mesh())).constrain
    (
        pointDisplacement_,
        false
    );

    stepIncrement_ += pd - oldDisp;

    const scalar seconds = watch.elapsedTime();

    Info<< typeName << ": " << nIter << " iteration(s), residual "
        << residual << ", max boundary increment " << maxBoundary
        << ", predictor " << predictorUsed << ", " << seconds << " s" << endl;
}


void Foam::displacementSpringAnalogyMotionSolver::updateMesh
(
    const mapPolyMesh& mpm
)
{
    displacementMotionSolver::updateMesh(mpm);

    // Point labels changed: no stale addressing or history
    addressingReady_ = false;
    curTimeIndex_ = -1;
    nHistory_ = 0;
    stepIncrement_.clear();
    increment1_.clear();
    increment2_.clear();
}


bool Foam::displacementSpringAnalogyMotionSolver::read()
{
    if (displacementMotionSolver::read())
    {
        readCoeffs();
        return true;
    }

    return false;
}


// ************************************************************************* //
