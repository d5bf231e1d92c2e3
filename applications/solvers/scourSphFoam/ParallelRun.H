#pragma once
// scourSphFoam -parallel (mpirun -np N scourSphFoam -parallel): rank 0 runs the usual SphRun
// (reading, writing, logging, function objects: output in the serial layout) on an engine that
// is distributed over all ranks (src/parallel DistributedEngine); the other ranks serve that
// engine, following rank 0's commands (init, step, gather, statistics, finish).

#include "SphRun.H"

#include <ArgList.H>

namespace scour
{

// Initialises MPI, runs the case on all ranks and finalises MPI; returns the exit code.
// FatalError when scourSphFoam was built without MPI.
int runParallel(const ArgList& args, SphRunOptions options, int& argc, char**& argv);

} // namespace scour
