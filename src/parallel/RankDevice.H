#pragma once
// Where each rank of a parallel run computes, and, with -device cuda, its GPU: one GPU per rank,
// chosen on each host by the rank's place among the ranks of that host (Communicator::localRank,
// from MPI_Comm_split_type with MPI_COMM_TYPE_SHARED, which any MPI-3 library provides; under
// Open MPI it equals OMPI_COMM_WORLD_LOCAL_RANK): cudaSetDevice(localRank % deviceCount), before
// the rank makes its CUDA backend.  More ranks than GPUs on a host share them round robin;
// CUDA_VISIBLE_DEVICES restricts the GPUs a rank sees, as usual.

#include "Communicator.H"

#include <string>
#include <vector>

namespace scour::parallel
{

// Collective.  Selects this rank's GPU when "cuda" and describes the rank: "rank R: host H,
// local rank L of N, <device>".  Returns true when every rank found its device; rank 0 then
// holds every rank's line in "lines".  When a rank found none, rank 0 throws FatalError naming
// the ranks and their reasons, and the other ranks return false.
bool placeRanks(Communicator& comm, bool cuda, std::vector<std::string>& lines);

} // namespace scour::parallel
